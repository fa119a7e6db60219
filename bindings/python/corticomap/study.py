"""Study store: subjects, sessions, head models, registrations, targets, stimulation records and maps of
a TMS study in one SQLite file (standard-library sqlite3), with arrays as .npy files next to it.

Frames and units (docs/study.md): mm; 4x4 row-major, ^A T_B maps B to A. A session's registration is
T_image_from_head (the ^I T_H of the thesis, section 3.3.3: head-marker frame H -> image frame I of the
subject's MRI/CT). Targets are stored in the image frame, so they outlive the session that defined them;
re-approaching in a new session uses that session's registration: q' = T2^-1 T1 q [Matthaeus2008]
(thesis section 5.3 and Table 6.2).

Integrity: WAL journal, foreign keys on, a busy timeout, and every write (one row or many) in one
`BEGIN IMMEDIATE ... COMMIT` transaction, so a killed writer leaves nothing half-written and two
processes may write at once (one waits for the other). Files the store refers to (head models,
stimulation records) are recorded as path + sha256 and checked on use; map arrays are content-addressed
(<store>.arrays/<sha256>.npy) and checked on load. Opening a store written by a newer schema is refused.

Computing maps into the store (serially or as Dask tasks): corticomap.study_map; group maps across
subjects: corticomap.group_map.
"""
from __future__ import annotations

import contextlib
import hashlib
import io
import json
import os
import sqlite3
import tempfile
import time

import numpy as np

# Ordered migrations: MIGRATIONS[i] brings the schema from version i to i + 1. Append, never edit.
MIGRATIONS = [
    [
        """CREATE TABLE subjects (
             id INTEGER PRIMARY KEY,
             name TEXT NOT NULL UNIQUE,
             created TEXT NOT NULL)""",
        """CREATE TABLE head_models (
             id INTEGER PRIMARY KEY,
             subject_id INTEGER NOT NULL REFERENCES subjects(id),
             path TEXT NOT NULL,
             sha256 TEXT NOT NULL,
             UNIQUE (subject_id, path))""",
        """CREATE TABLE sessions (
             id INTEGER PRIMARY KEY,
             subject_id INTEGER NOT NULL REFERENCES subjects(id),
             name TEXT NOT NULL,
             date TEXT NOT NULL DEFAULT '',
             head_model_id INTEGER REFERENCES head_models(id),
             created TEXT NOT NULL,
             UNIQUE (subject_id, name))""",
        """CREATE TABLE registrations (
             session_id INTEGER PRIMARY KEY REFERENCES sessions(id),
             T_image_from_head TEXT NOT NULL,
             residual_rms_mm REAL)""",
        """CREATE TABLE targets (
             id INTEGER PRIMARY KEY,
             session_id INTEGER NOT NULL REFERENCES sessions(id),
             name TEXT NOT NULL,
             T_image_from_coil TEXT NOT NULL,
             UNIQUE (session_id, name))""",
        """CREATE TABLE stimulations (
             id INTEGER PRIMARY KEY,
             session_id INTEGER NOT NULL REFERENCES sessions(id),
             path TEXT NOT NULL,
             sha256 TEXT NOT NULL)""",
        """CREATE TABLE maps (
             id INTEGER PRIMARY KEY,
             session_id INTEGER NOT NULL REFERENCES sessions(id),
             name TEXT NOT NULL,
             array_sha256 TEXT NOT NULL,
             shape TEXT NOT NULL,
             dtype TEXT NOT NULL,
             parameters TEXT NOT NULL,
             package_version TEXT NOT NULL,
             seconds REAL,
             created TEXT NOT NULL)""",
    ],
    [  # 1 -> 2: the cortex mesh a session is mapped on (path + sha256), for `study map`
        """CREATE TABLE cortex_meshes (
             id INTEGER PRIMARY KEY,
             subject_id INTEGER NOT NULL REFERENCES subjects(id),
             path TEXT NOT NULL,
             sha256 TEXT NOT NULL,
             UNIQUE (subject_id, path))""",
        "ALTER TABLE sessions ADD COLUMN cortex_id INTEGER REFERENCES cortex_meshes(id)",
    ],
    [  # 2 -> 3: the robot/tracker calibration a session ran with (`corticomap calibrate` output)
        """CREATE TABLE calibrations (
             session_id INTEGER PRIMARY KEY REFERENCES sessions(id),
             X TEXT NOT NULL,
             Y TEXT NOT NULL,
             Z TEXT NOT NULL,
             method TEXT NOT NULL,
             path TEXT NOT NULL,
             sha256 TEXT NOT NULL)""",
    ],
    [  # 3 -> 4: the cortex mesh's sphere registration (FreeSurfer ?h.sphere.reg), for group maps across cortices
        "ALTER TABLE cortex_meshes ADD COLUMN sphere_path TEXT",
        "ALTER TABLE cortex_meshes ADD COLUMN sphere_sha256 TEXT",
    ],
]
SCHEMA_VERSION = len(MIGRATIONS)


def _now():
    return time.strftime("%Y-%m-%dT%H:%M:%S", time.gmtime())


def _package_version():
    try:
        from importlib.metadata import version
        return version("corticomap")
    except Exception:  # not installed as a distribution (build tree): the project's version
        return "0.1.0+build"


def sha256_file(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def _checked_file(path, sha256, what):
    """Path of a referenced file after checking it exists and still has the recorded hash."""
    if not os.path.isfile(path):
        raise ValueError(f"{path}: {what} file is missing (recorded with sha256 {sha256[:12]}...)")
    actual = sha256_file(path)
    if actual != sha256:
        raise ValueError(f"{path}: {what} file changed since it was added to the study "
                         f"(sha256 {actual[:12]}..., recorded {sha256[:12]}...)")
    return path


def _matrix4(m, what):
    a = np.asarray(m, dtype=float)
    if a.shape != (4, 4) or not np.all(np.isfinite(a)):
        raise ValueError(f"{what}: expected a finite 4x4 matrix, got shape {a.shape}")
    R = a[:3, :3]
    if not np.allclose(a[3], [0, 0, 0, 1]) or not np.allclose(R @ R.T, np.eye(3), atol=1e-6) \
            or np.linalg.det(R) < 0:
        raise ValueError(f"{what}: expected a rigid transform (orthonormal rotation, last row 0 0 0 1)")
    return a


def _check_sphere_matches(sphere_path, cortex_path):
    """A sphere registration must hold the cortex mesh's vertices (same count) on a sphere."""
    from . import io as _io
    from . import sphere_resample

    sv, _, _ = _io.read_mesh(sphere_path)
    cv, _, _ = _io.read_mesh(cortex_path)
    if len(sv) != len(cv):
        raise ValueError(f"{sphere_path}: {len(sv)} vertices, but the cortex mesh {cortex_path} has {len(cv)} (a "
                         "sphere registration lists the same vertices)")
    sphere_resample.check_sphere(sv, sphere_path)


def _read_calibration(path):
    """X, Y, Z (rigid 4x4) and method of a `corticomap calibrate` JSON file, with its path and sha256."""
    if not os.path.isfile(path):
        raise ValueError(f"{path}: no such file")
    try:
        with open(path, encoding="utf-8") as f:
            doc = json.load(f)
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise ValueError(f"{path}: not a calibration JSON ({e})") from None
    if not isinstance(doc, dict) or not all(k in doc for k in ("X", "Y", "Z")):
        raise ValueError(f"{path}: expected the keys X, Y, Z (4x4 each; `corticomap calibrate` output)")
    cal = {k: _matrix4(doc[k], f"{path}: {k}") for k in "XYZ"}
    cal.update({"method": str(doc.get("method", "")), "path": os.path.abspath(path), "sha256": sha256_file(path)})
    return cal


def _parameters_text(parameters):
    """The canonical JSON text of map parameters: what add_map stores and maps_with_parameters compares."""
    return json.dumps(parameters, sort_keys=True)


def _json_matrix(a):
    return json.dumps([[float(x) for x in row] for row in np.asarray(a)])


class Store:
    """An open study store (one sqlite3 connection, autocommit; writes go through transaction())."""

    def __init__(self, path, create=False):
        self.path = os.path.abspath(path)
        if not create and not os.path.isfile(self.path):
            raise ValueError(f"{path}: no study store (create one with `corticomap study init {path}`)")
        try:
            uri = f"file:{self.path}?mode={'rwc' if create else 'rw'}"
            self.conn = sqlite3.connect(uri, uri=True, timeout=60.0, isolation_level=None)
            self.conn.execute("PRAGMA foreign_keys = ON")
            self.conn.execute("PRAGMA busy_timeout = 60000")
            version = self._version()
        except sqlite3.DatabaseError as e:
            raise ValueError(f"{path}: not a study store ({e})") from None
        if version > SCHEMA_VERSION:
            self.conn.close()
            raise ValueError(f"{path}: study store schema version {version} is newer than this corticomap's "
                             f"({SCHEMA_VERSION}); open it with a newer corticomap")
        if self.conn.execute("PRAGMA journal_mode").fetchone()[0].lower() != "wal":
            self.conn.execute("PRAGMA journal_mode = WAL")
        if version < SCHEMA_VERSION:
            self._migrate()

    def _version(self):
        has = self.conn.execute("SELECT 1 FROM sqlite_master WHERE type='table' AND name='schema_version'").fetchone()
        return int(self.conn.execute("SELECT version FROM schema_version").fetchone()[0]) if has else 0

    def _migrate(self):
        with self.transaction() as c:  # re-read inside the lock: another process may have migrated meanwhile
            c.execute("CREATE TABLE IF NOT EXISTS schema_version (version INTEGER NOT NULL)")
            if c.execute("SELECT COUNT(*) FROM schema_version").fetchone()[0] == 0:
                c.execute("INSERT INTO schema_version VALUES (0)")
            v = int(c.execute("SELECT version FROM schema_version").fetchone()[0])
            for steps in MIGRATIONS[v:]:
                for sql in steps:
                    c.execute(sql)
            c.execute("UPDATE schema_version SET version = ?", (SCHEMA_VERSION,))

    @contextlib.contextmanager
    def transaction(self):
        """BEGIN IMMEDIATE (takes the write lock up front, waiting for another writer) ... COMMIT, or
        ROLLBACK on any exception: all rows of one call are written or none."""
        self.conn.execute("BEGIN IMMEDIATE")
        try:
            yield self.conn
        except BaseException:
            self.conn.execute("ROLLBACK")
            raise
        self.conn.execute("COMMIT")

    def close(self):
        self.conn.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    @property
    def arrays_dir(self):
        return self.path + ".arrays"

    def schema_version(self):
        return self._version()

    # ---- look-ups --------------------------------------------------------------------------------
    def subject_id(self, name):
        row = self.conn.execute("SELECT id FROM subjects WHERE name = ?", (name,)).fetchone()
        if row is None:
            raise ValueError(f"{self.path}: no subject '{name}'")
        return row[0]

    def session_id(self, key):
        """Session id from 'SUBJECT/SESSION' (or an integer id)."""
        if isinstance(key, int):
            row = self.conn.execute("SELECT id FROM sessions WHERE id = ?", (key,)).fetchone()
        else:
            subject, sep, name = str(key).rpartition("/")
            if not sep:
                raise ValueError(f"session '{key}': expected SUBJECT/SESSION")
            row = self.conn.execute("SELECT s.id FROM sessions s JOIN subjects j ON j.id = s.subject_id "
                                    "WHERE j.name = ? AND s.name = ?", (subject, name)).fetchone()
        if row is None:
            raise ValueError(f"{self.path}: no session '{key}'")
        return row[0]

    def session_key(self, session_id):
        """'SUBJECT/SESSION' of a session id."""
        row = self.conn.execute("SELECT j.name, s.name FROM sessions s JOIN subjects j ON j.id = s.subject_id "
                                "WHERE s.id = ?", (session_id,)).fetchone()
        if row is None:
            raise ValueError(f"{self.path}: no session {session_id}")
        return f"{row[0]}/{row[1]}"

    def session_keys(self):
        """'SUBJECT/SESSION' of every session, in the order they were added."""
        rows = self.conn.execute("SELECT j.name, s.name FROM sessions s JOIN subjects j ON j.id = s.subject_id "
                                 "ORDER BY s.id").fetchall()
        return [f"{a}/{b}" for a, b in rows]

    def subject_of(self, session):
        """Name of the subject a session belongs to."""
        return self.session_key(self.session_id(session)).rpartition("/")[0]

    def registration(self, session):
        """(T_image_from_head 4x4, residual RMS mm) of a session."""
        sid = self.session_id(session)
        row = self.conn.execute("SELECT T_image_from_head, residual_rms_mm FROM registrations WHERE session_id = ?",
                                (sid,)).fetchone()
        if row is None:
            raise ValueError(f"{self.path}: session '{session}' has no registration (T_image_from_head)")
        return np.array(json.loads(row[0])), row[1]

    def head_model_path(self, session):
        """Path of the session's head model, checked against its recorded sha256."""
        sid = self.session_id(session)
        row = self.conn.execute("SELECT h.path, h.sha256 FROM sessions s JOIN head_models h ON h.id = s.head_model_id "
                                "WHERE s.id = ?", (sid,)).fetchone()
        if row is None:
            raise ValueError(f"{self.path}: session '{session}' has no head model")
        return _checked_file(row[0], row[1], "head model")

    def cortex(self, session):
        """(path, sha256) of the session's cortex mesh, the file checked against its hash; None if it has none."""
        sid = self.session_id(session)
        row = self.conn.execute("SELECT c.path, c.sha256 FROM sessions s JOIN cortex_meshes c ON c.id = s.cortex_id "
                                "WHERE s.id = ?", (sid,)).fetchone()
        return None if row is None else (_checked_file(row[0], row[1], "cortex mesh"), row[1])

    def sphere_registration(self, session):
        """(path, sha256) of the sphere registration of the session's cortex mesh (checked against its hash),
        or None when it has none."""
        sid = self.session_id(session)
        row = self.conn.execute("SELECT c.sphere_path, c.sphere_sha256 FROM sessions s JOIN cortex_meshes c ON "
                                "c.id = s.cortex_id WHERE s.id = ?", (sid,)).fetchone()
        if row is None or row[0] is None:
            return None
        return _checked_file(row[0], row[1], "sphere registration"), row[1]

    def stimulation_files(self, session):
        """[(path, sha256)] of the session's stimulation records, each checked against its hash."""
        sid = self.session_id(session)
        rows = self.conn.execute("SELECT path, sha256 FROM stimulations WHERE session_id = ? ORDER BY id", (sid,))
        return [(_checked_file(p, h, "stimulation records"), h) for p, h in rows.fetchall()]

    def maps_with_parameters(self, session, parameters):
        """{name: map id} of the session's maps computed with exactly these parameters (newest per name)."""
        sid = self.session_id(session)
        rows = self.conn.execute("SELECT name, MAX(id) FROM maps WHERE session_id = ? AND parameters = ? GROUP BY name",
                                 (sid, _parameters_text(parameters))).fetchall()
        return dict(rows)

    def maps(self, name=None):
        """[(map id, 'SUBJECT/SESSION', name)] of the stored maps (of one name), in the order they were added."""
        q = ("SELECT m.id, j.name || '/' || s.name, m.name FROM maps m JOIN sessions s ON s.id = m.session_id "
             "JOIN subjects j ON j.id = s.subject_id")
        rows = self.conn.execute(q + (" WHERE m.name = ? ORDER BY m.id" if name else " ORDER BY m.id"),
                                 (name,) if name else ()).fetchall()
        return [(i, k, n) for i, k, n in rows]

    def calibration(self, session):
        """{"X": ^E T_M, "Y": ^E T_P, "Z": ^R T_T (4x4, mm), "method", "path", "sha256"} of the session's
        calibration ([Wang2018]; `corticomap calibrate` output), or None if it has none."""
        sid = self.session_id(session)
        row = self.conn.execute("SELECT X, Y, Z, method, path, sha256 FROM calibrations WHERE session_id = ?",
                                (sid,)).fetchone()
        if row is None:
            return None
        return {"X": np.array(json.loads(row[0])), "Y": np.array(json.loads(row[1])),
                "Z": np.array(json.loads(row[2])), "method": row[3], "path": row[4], "sha256": row[5]}

    def stimulation_paths(self, session):
        """Paths of the session's stimulation records, each checked against its recorded sha256."""
        sid = self.session_id(session)
        rows = self.conn.execute("SELECT path, sha256 FROM stimulations WHERE session_id = ? ORDER BY id", (sid,))
        return [_checked_file(p, h, "stimulation records") for p, h in rows.fetchall()]

    def targets(self, session):
        """{name: T_image_from_coil 4x4} of the targets defined in a session (image frame)."""
        sid = self.session_id(session)
        rows = self.conn.execute("SELECT name, T_image_from_coil FROM targets WHERE session_id = ? ORDER BY id", (sid,))
        return {n: np.array(json.loads(t)) for n, t in rows.fetchall()}

    def load_map(self, map_id):
        """(array, metadata dict) of a stored map; the .npy file is checked against its sha256."""
        row = self.conn.execute("SELECT name, array_sha256, parameters, package_version, seconds, created, session_id "
                                "FROM maps WHERE id = ?", (map_id,)).fetchone()
        if row is None:
            raise ValueError(f"{self.path}: no map {map_id}")
        path = _checked_file(os.path.join(self.arrays_dir, row[1] + ".npy"), row[1], "map array")
        meta = dict(zip(("name", "sha256", "parameters", "package_version", "seconds", "created", "session_id"), row))
        meta["parameters"] = json.loads(meta["parameters"])
        return np.load(path, allow_pickle=False), meta

    def summary(self):
        """Subjects with their sessions and counts (what `corticomap study list` prints)."""
        out = {"store": self.path, "schema_version": self._version(), "subjects": []}
        for sid, name in self.conn.execute("SELECT id, name FROM subjects ORDER BY id").fetchall():
            sessions = []
            for row in self.conn.execute(
                    "SELECT s.id, s.name, s.date, r.residual_rms_mm, r.session_id IS NOT NULL, "
                    "(SELECT COUNT(*) FROM targets t WHERE t.session_id = s.id), "
                    "(SELECT COUNT(*) FROM stimulations t WHERE t.session_id = s.id), "
                    "(SELECT COUNT(*) FROM maps t WHERE t.session_id = s.id), h.path, c.path, "
                    "(SELECT COUNT(*) FROM calibrations t WHERE t.session_id = s.id) "
                    "FROM sessions s LEFT JOIN registrations r ON r.session_id = s.id "
                    "LEFT JOIN head_models h ON h.id = s.head_model_id "
                    "LEFT JOIN cortex_meshes c ON c.id = s.cortex_id WHERE s.subject_id = ? ORDER BY s.id",
                    (sid,)).fetchall():
                sessions.append({"id": row[0], "name": row[1], "date": row[2], "registered": bool(row[4]),
                                 "residual_rms_mm": row[3], "targets": row[5], "stimulations": row[6],
                                 "maps": row[7], "head_model": row[8], "cortex": row[9],
                                 "calibrated": bool(row[10])})
            out["subjects"].append({"name": name, "sessions": sessions})
        return out

    # ---- writes (each one transaction) ----------------------------------------------------------
    def add_subject(self, name):
        if not name or "/" in name:
            raise ValueError(f"subject name '{name}': expected a non-empty name without '/'")
        with self.transaction() as c:
            if c.execute("SELECT 1 FROM subjects WHERE name = ?", (name,)).fetchone():
                raise ValueError(f"{self.path}: subject '{name}' exists already")
            return c.execute("INSERT INTO subjects (name, created) VALUES (?, ?)", (name, _now())).lastrowid

    def add_session(self, subject, name, T_image_from_head=None, residual_rms_mm=None, head_model=None,
                    stimulations=(), date="", cortex=None, calibration=None, sphere_reg=None):
        """Adds a session with its registration, head model and cortex mesh references and stimulation
        records (path + sha256, hashed before the transaction) in one transaction; returns the session id.
        `calibration`: a `corticomap calibrate` JSON file (X, Y, Z and method are stored, with its hash).
        `sphere_reg`: the cortex mesh's sphere registration (FreeSurfer ?h.sphere.reg: the same vertices,
        on the registered sphere), recorded with the cortex mesh for group maps across cortices."""
        if not name or "/" in name:
            raise ValueError(f"session name '{name}': expected a non-empty name without '/'")
        T = None if T_image_from_head is None else _matrix4(T_image_from_head, f"session '{name}' T_image_from_head")
        if residual_rms_mm is not None and not (np.isfinite(residual_rms_mm) and residual_rms_mm >= 0):
            raise ValueError(f"session '{name}': residual RMS must be a finite number >= 0, got {residual_rms_mm}")
        cal = _read_calibration(calibration) if calibration else None
        if sphere_reg is not None and not cortex:
            raise ValueError(f"{sphere_reg}: a sphere registration needs the cortex mesh it registers (cortex=)")
        sphere = None
        if sphere_reg is not None:
            if not os.path.isfile(sphere_reg):
                raise ValueError(f"{sphere_reg}: no such file")
            _check_sphere_matches(sphere_reg, cortex)
            sphere = (os.path.abspath(sphere_reg), sha256_file(sphere_reg))
        files = []
        for p in ([head_model] if head_model else []) + ([cortex] if cortex else []) + list(stimulations):
            if not os.path.isfile(p):
                raise ValueError(f"{p}: no such file")
            files.append((os.path.abspath(p), sha256_file(p)))
        with self.transaction() as c:
            subject_id = self.subject_id(subject)
            if c.execute("SELECT 1 FROM sessions WHERE subject_id = ? AND name = ?", (subject_id, name)).fetchone():
                raise ValueError(f"{self.path}: session '{subject}/{name}' exists already")
            head_id = self._file_row(c, "head_models", "head model", subject, subject_id, files.pop(0)) \
                if head_model else None
            cortex_id = self._file_row(c, "cortex_meshes", "cortex mesh", subject, subject_id, files.pop(0)) \
                if cortex else None
            if sphere is not None:
                self._set_sphere(c, cortex_id, sphere)
            sid = c.execute("INSERT INTO sessions (subject_id, name, date, head_model_id, cortex_id, created) "
                            "VALUES (?, ?, ?, ?, ?, ?)", (subject_id, name, date, head_id, cortex_id, _now())).lastrowid
            if T is not None:
                c.execute("INSERT INTO registrations VALUES (?, ?, ?)", (sid, _json_matrix(T), residual_rms_mm))
            if cal is not None:
                c.execute("INSERT INTO calibrations VALUES (?, ?, ?, ?, ?, ?, ?)",
                          (sid, *(_json_matrix(cal[k]) for k in "XYZ"), cal["method"], cal["path"], cal["sha256"]))
            for path, digest in files:
                c.execute("INSERT INTO stimulations (session_id, path, sha256) VALUES (?, ?, ?)", (sid, path, digest))
            return sid

    @staticmethod
    def _set_sphere(c, cortex_id, sphere):
        """Records the sphere registration of a cortex mesh row; a different one already recorded is refused."""
        row = c.execute("SELECT path, sphere_path, sphere_sha256 FROM cortex_meshes WHERE id = ?",
                        (cortex_id,)).fetchone()
        if row[1] is not None and (row[1], row[2]) != sphere:
            raise ValueError(f"{sphere[0]}: the cortex mesh {row[0]} has the sphere registration {row[1]} "
                             f"(sha256 {row[2][:12]}...) already")
        c.execute("UPDATE cortex_meshes SET sphere_path = ?, sphere_sha256 = ? WHERE id = ?", (*sphere, cortex_id))

    @staticmethod
    def _file_row(c, table, what, subject, subject_id, file):
        """Id of the subject's (path, sha256) row in `table` (head_models, cortex_meshes), added if new; a
        known path whose content changed is refused."""
        path, digest = file
        row = c.execute(f"SELECT id, sha256 FROM {table} WHERE subject_id = ? AND path = ?",
                        (subject_id, path)).fetchone()
        if row and row[1] != digest:
            raise ValueError(f"{path}: {what} changed since it was added to subject '{subject}' "
                             f"(sha256 {digest[:12]}..., recorded {row[1][:12]}...)")
        return row[0] if row else c.execute(f"INSERT INTO {table} (subject_id, path, sha256) VALUES (?, ?, ?)",
                                            (subject_id, path, digest)).lastrowid

    def add_target(self, session, name, pose, frame="image"):
        """Stores a target pose (4x4 coil pose) defined in `session`: given in the image frame
        (T_image_from_coil), or with frame='head' in the session's head frame (then T_image_from_head
        of the session maps it to the image frame, q_image = T1 q). Returns the target id."""
        if frame not in ("image", "head"):
            raise ValueError(f"frame '{frame}': expected image or head")
        P = _matrix4(pose, f"target '{name}' pose")
        with self.transaction() as c:
            sid = self.session_id(session)
            if frame == "head":
                P = self.registration(sid)[0] @ P
            if c.execute("SELECT 1 FROM targets WHERE session_id = ? AND name = ?", (sid, name)).fetchone():
                raise ValueError(f"{self.path}: session '{session}' has a target '{name}' already")
            return c.execute("INSERT INTO targets (session_id, name, T_image_from_coil) VALUES (?, ?, ?)",
                             (sid, name, _json_matrix(P))).lastrowid

    def add_map(self, session, name, array, parameters, seconds=None):
        """Stores a map array as <store>.arrays/<sha256>.npy (written atomically before the row, so a
        killed writer leaves at most an unreferenced file) with its parameters (JSON), the package
        version and the computing time. Returns the map id."""
        a = np.ascontiguousarray(array)
        if a.dtype == object:
            raise ValueError(f"map '{name}': expected a numeric array")
        buf = io.BytesIO()
        np.save(buf, a, allow_pickle=False)
        data = buf.getvalue()
        digest = hashlib.sha256(data).hexdigest()
        params = _parameters_text(parameters)
        sid = self.session_id(session)
        os.makedirs(self.arrays_dir, exist_ok=True)
        target = os.path.join(self.arrays_dir, digest + ".npy")
        if not os.path.exists(target):
            fd, tmp = tempfile.mkstemp(dir=self.arrays_dir, suffix=".tmp")
            try:
                with os.fdopen(fd, "wb") as f:
                    f.write(data)
                    f.flush()
                    os.fsync(f.fileno())
                os.replace(tmp, target)
            except BaseException:
                with contextlib.suppress(OSError):
                    os.unlink(tmp)
                raise
        with self.transaction() as c:
            return c.execute("INSERT INTO maps (session_id, name, array_sha256, shape, dtype, parameters, "
                             "package_version, seconds, created) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)",
                             (sid, name, digest, json.dumps(list(a.shape)), a.dtype.str, params,
                              _package_version(), seconds, _now())).lastrowid


def open_store(path, create=False):
    """Opens (create=True: creates) a study store; a store from a newer schema raises ValueError."""
    return Store(path, create=create)


def targets_in_session(store, target_session, new_session):
    """The targets defined in `target_session`, as coil poses in `new_session`'s head frame:
    q' = T2^-1 (T1 q), with T1 q the stored image-frame pose and T2 = T_image_from_head of the new
    session (thesis section 5.3). Both sessions must belong to the same subject (same image frame)."""
    a, b = store.session_id(target_session), store.session_id(new_session)
    sa, sb = (store.conn.execute("SELECT subject_id FROM sessions WHERE id = ?", (i,)).fetchone()[0] for i in (a, b))
    if sa != sb:
        raise ValueError(f"sessions '{target_session}' and '{new_session}' belong to different subjects: "
                         "their image frames differ")
    T2_inv = np.linalg.inv(store.registration(b)[0])
    return {name: T2_inv @ P for name, P in store.targets(a).items()}


def repeatability(T1, T2, target):
    """Inter-session repeatability of a target (thesis Table 6.2): the target (a point, mm, or a 4x4
    coil pose in the head frame) stored with registration T1 and re-approached with T2 lands at
    q' = T2^-1 T1 q. Returns distance_mm = |q' - q| and, for a pose, angle_deg = the rotation angle
    between the two coil orientations (0 for a point)."""
    M = np.linalg.inv(_matrix4(T2, "T2")) @ _matrix4(T1, "T1")
    t = np.asarray(target, dtype=float)
    if t.shape == (3,):
        q = np.append(t, 1.0)
        return {"distance_mm": float(np.linalg.norm((M @ q)[:3] - t)), "angle_deg": 0.0}
    P = _matrix4(t, "target")
    Q = M @ P
    c = (np.trace(P[:3, :3].T @ Q[:3, :3]) - 1.0) / 2.0
    return {"distance_mm": float(np.linalg.norm(Q[:3, 3] - P[:3, 3])),
            "angle_deg": float(np.degrees(np.arccos(np.clip(c, -1.0, 1.0))))}
