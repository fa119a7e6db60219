"""End-to-end targeting accuracy ([Matthaeus2008] Sec. 6.1.1.3, Table 6.4; issue 12): a Monte-Carlo chain
through the package's own calibration (qr36 on simulated data, [Wang2018]'s protocol), registration
(landmarks + ICP on simulated digitisation of the head) and tracker/robot noise. Per trial one
calibration and one registration ([Matthaeus2008] re-did the whole set-up per trial), then the coil is
commanded to each landmark (planning.target at the landmark with its yaw) and lands at

  ^I T_C(actual) = ^I T_H ^H T_T Z^-1 * [ Z' ^T T_H(reading) ^H T_I' ^I T_C(target) Y'^-1 ] * N_robot * Y

(primes: estimates; Z = ^R T_T, Y = ^E T_C the coil in the flange frame, from the calibration;
^T T_H(reading) the head-marker reading with jitter; N_robot the robot's pose noise). Reported per
landmark: the coil-centre error (mm), the orientation error (deg) and the shift of the |E| maximum on
the cortex (the cortex vertices within 40 mm of the target, dI/dt 1 A/us, CPU) between the planned
and the actual pose (mm): every trial, median and 95th percentile.

CLI: `corticomap simulate targeting` (bindings/python/corticomap/cli.py); Python:
`corticomap.targeting.simulate_targeting`. Units mm, degrees. Deterministic for a given seed."""

from __future__ import annotations

import math
import os
from dataclasses import dataclass

import numpy as np

from . import _corticomap

DEFAULT_LANDMARKS = (("C3", 45.0), ("Cz", 0.0), ("C4", -45.0), ("Fpz", 0.0), ("Oz", 0.0))
# [Matthaeus2008] Table 6.4, accuracy (mm, mean +- sd) per landmark
THESIS_TABLE_6_4 = {"Fpz": "2.5 ± 0.87", "Cz": "1.5 ± 0.61", "C3": "1.9 ± 0.65", "C4": "1.8 ± 1.20", "Oz": "2.5 ± 1.06"}
HEAD_IN_ROBOT_MM = (450.0, 0.0, 350.0)  # the head marker in the robot's working volume
FIELD_RADIUS_MM = 40.0
# the defaults of simulate_targeting and of `corticomap simulate targeting` (one place)
DEFAULTS = {
    "coil": "MagStim-70",
    "trials": 100,
    "seed": 1,
    "calibration_poses": 50,
    "digitized_points": 500,
    "head_jitter": (0.25, 0.15),  # mm, deg: Polaris, Sec. 3.4.4.3
    "robot_noise": (0.02, 0.01),  # mm, deg: the Viper's repeatability
}


def _rotation(rng, sigma_deg):
    axis = rng.normal(size=3)
    axis /= np.linalg.norm(axis)
    a = np.radians(sigma_deg * rng.normal())
    K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(a) * K + (1 - np.cos(a)) * K @ K


def _noisy(T, rng, mm, deg):
    """T N: N a rotation of N(0, deg) about a uniform axis and a translation N(0, mm^2 I)."""
    N = np.eye(4)
    N[:3, :3] = _rotation(rng, deg)
    N[:3, 3] = rng.normal(scale=mm, size=3)
    return T @ N


def _angle_deg(R):
    return float(np.degrees(np.arccos(np.clip((np.trace(R) - 1) / 2, -1, 1))))


def _pair(value, name):
    v = tuple(float(x) for x in value)
    if len(v) != 2 or not all(math.isfinite(x) and x >= 0 for x in v):
        raise ValueError(f"{name}: expected two finite numbers >= 0 (mm, deg), got {value!r}")
    return v


def _mesh(mesh, name):
    if isinstance(mesh, (str, os.PathLike)):
        v, f, _ = _corticomap.io.read_mesh(str(mesh))
        return np.asarray(v, float), np.asarray(f)
    try:
        v, f = mesh
    except (TypeError, ValueError):
        raise ValueError(f"{name}: expected a mesh file or (vertices, faces)") from None
    return np.asarray(v, float), np.asarray(f)


def _fiducials(fiducials):
    """{name: (3,)}: nasion, lpa, rpa and the landmarks; a JSON file is read by registration.read_fiducials
    (meshes/fsaverage_fiducials.json: the 10-20 positions under "landmarks_10_20"), a dict is taken as is."""
    if isinstance(fiducials, (str, os.PathLike)):
        return {k: np.asarray(v, float) for k, v in _corticomap.registration.read_fiducials(str(fiducials)).items()}
    out = {}
    for k, v in dict(fiducials).items():
        p = np.asarray(v, float)
        if p.shape != (3,) or not np.all(np.isfinite(p)):
            raise ValueError(f"fiducials: '{k}' must be 3 finite numbers (mm), got {v!r}")
        out[k] = p
    for k in ("nasion", "lpa", "rpa"):
        if k not in out:
            raise ValueError(f"fiducials: needs '{k}' (nasion, lpa, rpa for the registration)")
    return out


def parse_landmarks(text):
    """'C3:45,Cz:0' -> (("C3", 45.0), ("Cz", 0.0)): landmark names with the yaw (deg) to target them."""
    out = []
    for item in text.split(","):
        name, sep, yaw = item.partition(":")
        try:
            y = float(yaw)
        except ValueError:
            y = math.nan
        if not sep or not name.strip() or not math.isfinite(y):
            raise ValueError(f"--landmarks: expected 'name:yaw_deg,...' (e.g. C3:45,Cz:0), got '{text}'")
        out.append((name.strip(), y))
    return tuple(out)


def landmarks_name(landmarks):
    return ",".join(f"{n}:{y:g}" for n, y in landmarks)


@dataclass(frozen=True)
class LandmarkAccuracy:
    """One landmark: every trial's coil-centre error (mm), orientation error (deg) and field-maximum
    shift on the cortex (mm), and their medians and 95th percentiles."""

    name: str
    yaw_deg: float
    centre_error_mm: np.ndarray
    orientation_error_deg: np.ndarray
    field_shift_mm: np.ndarray

    def summary(self, key):
        x = getattr(self, key)
        return {"median": float(np.median(x)), "p95": float(np.percentile(x, 95))}

    def to_dict(self):
        keys = ("centre_error_mm", "orientation_error_deg", "field_shift_mm")
        d = {"name": self.name, "yaw_deg": self.yaw_deg}
        d.update({k: self.summary(k) for k in keys})
        d["trials"] = {k: getattr(self, k).tolist() for k in keys}
        return d


@dataclass(frozen=True)
class TargetingAccuracy:
    """The result of simulate_targeting: its settings and one LandmarkAccuracy per landmark."""

    trials: int
    seed: int
    calibration_poses: int
    digitized_points: int
    head_jitter: tuple
    robot_noise: tuple
    landmarks: tuple

    def to_dict(self):
        return {
            "trials": self.trials,
            "seed": self.seed,
            "calibration_poses": self.calibration_poses,
            "digitized_points": self.digitized_points,
            "head_jitter_mm_deg": list(self.head_jitter),
            "robot_noise_mm_deg": list(self.robot_noise),
            "landmarks": [m.to_dict() for m in self.landmarks],
        }

    def table(self):
        """The markdown table of docs/planning.md (median / 95th percentile next to Table 6.4)."""
        lines = [
            f"{self.trials} trials, seed {self.seed}; calibration qr36 on {self.calibration_poses} simulated poses,"
            f" registration {self.digitized_points} points + 3 landmarks, head jitter {self.head_jitter[0]:g} mm /"
            f" {self.head_jitter[1]:g} deg, robot {self.robot_noise[0]:g} mm / {self.robot_noise[1]:g} deg",
            "",
            "| landmark | coil centre error (mm) median / 95 % | orientation error (deg) median / 95 % | "
            "field-maximum shift on the cortex (mm) median / 95 % | [Matthaeus2008] Table 6.4 accuracy (mm) |",
            "|---|---|---|---|---|",
        ]
        for m in self.landmarks:
            c, g, f = (m.summary(k) for k in ("centre_error_mm", "orientation_error_deg", "field_shift_mm"))
            lines.append(
                f"| {m.name} | {c['median']:.2f} / {c['p95']:.2f} | {g['median']:.2f} / {g['p95']:.2f} | "
                f"{f['median']:.2f} / {f['p95']:.2f} | {THESIS_TABLE_6_4.get(m.name, '—')} |"
            )
        return "\n".join(lines)


def simulate_targeting(
    head,
    fiducials,
    cortex,
    coil=DEFAULTS["coil"],
    trials=DEFAULTS["trials"],
    seed=DEFAULTS["seed"],
    landmarks=DEFAULT_LANDMARKS,
    calibration_poses=DEFAULTS["calibration_poses"],
    digitized_points=DEFAULTS["digitized_points"],
    head_jitter=DEFAULTS["head_jitter"],
    robot_noise=DEFAULTS["robot_noise"],
    calibration_noise=None,
    digitization_noise=None,
):
    """The Monte-Carlo chain of the module doc. head, cortex: mesh files or (vertices, faces) (mm, the
    image frame); fiducials: a JSON file or dict with nasion, lpa, rpa and the landmarks; coil: a coil
    file or a shipped coil's name; landmarks: ((name, yaw_deg), ...); head_jitter: the head-marker
    reading's noise (mm, deg; Polaris, Sec. 3.4.4.3); robot_noise: the robot's pose noise (mm, deg);
    calibration_noise: None (the [Wang2018] protocol's noise) or (point_sigma mm, robot_sigma_mm,
    robot_sigma_deg) of calibration.simulate; digitization_noise: None (simulate_digitization's
    defaults) or (point noise mm, landmark noise mm). Returns a TargetingAccuracy."""
    cal, reg, planning = _corticomap.calibration, _corticomap.registration, _corticomap.planning
    trials, seed = int(trials), int(seed)
    calibration_poses, digitized_points = int(calibration_poses), int(digitized_points)
    if trials < 1:
        raise ValueError(f"trials: expected >= 1, got {trials}")
    if seed < 0:
        raise ValueError(f"seed: expected >= 0, got {seed}")
    if calibration_poses < 3 or digitized_points < 10:
        raise ValueError("calibration_poses: expected >= 3; digitized_points: expected >= 10")
    head_jitter, robot_noise = _pair(head_jitter, "head_jitter"), _pair(robot_noise, "robot_noise")
    cal_kw = {}
    if calibration_noise is not None:
        p = tuple(float(x) for x in calibration_noise)
        if len(p) != 3 or not all(math.isfinite(x) and x >= 0 for x in p):
            raise ValueError(f"calibration_noise: expected three finite numbers >= 0, got {calibration_noise!r}")
        cal_kw = {"point_sigma": p[0], "robot_sigma_mm": p[1], "robot_sigma_deg": p[2]}
    dig_kw = {}
    if digitization_noise is not None:
        p = _pair(digitization_noise, "digitization_noise")
        dig_kw = {"noise": p[0], "landmark_noise": p[1]}
    landmarks = tuple((str(n), float(y)) for n, y in landmarks)
    if not landmarks:
        raise ValueError("landmarks: expected at least one (name, yaw_deg)")
    hv, hf = _mesh(head, "head")
    cv, cf = _mesh(cortex, "cortex")
    fid = _fiducials(fiducials)
    for n, _ in landmarks:
        if n not in fid:
            raise ValueError(f"landmark '{n}' is not in the fiducials (have: {', '.join(sorted(fid))})")
    coil_path = str(coil)
    if not os.path.isfile(coil_path):
        coil_path = _corticomap.core.data_directory() + f"/coils/{coil_path}.json"
    c = _corticomap.Coil.load(coil_path)
    surface = _corticomap.headsurface.HeadSurface(hv, hf)
    targets = {n: planning.target(surface, fid[n], yaw=y) for n, y in landmarks}
    near = {}
    for n, _ in landmarks:
        near[n] = cv[np.linalg.norm(cv - targets[n].surface_point, axis=1) < FIELD_RADIUS_MM]
        if len(near[n]) == 0:
            raise ValueError(f"landmark '{n}': no cortex vertex within {FIELD_RADIUS_MM:g} mm of its head point")

    def field_max(points, T):
        E = _corticomap.field.efield(c, points, pose=T, didt=1e6, device="cpu")
        return points[np.argmax(np.linalg.norm(E, axis=1))]

    planned_max = {n: field_max(near[n], targets[n].pose) for n, _ in landmarks}
    rng = np.random.default_rng(seed)
    fids = {k: fid[k] for k in ("nasion", "lpa", "rpa")}
    R_T_H = np.eye(4)
    R_T_H[:3, 3] = HEAD_IN_ROBOT_MM
    res = {n: ([], [], []) for n, _ in landmarks}
    for t in range(trials):
        s = cal.simulate(calibration_poses, seed=seed * 100003 + t, **cal_kw)
        est = cal.calibrate(s.A, s.B, s.C, "qr36")
        Z, Y, Ze, Ye = s.Z, s.Y, est.Z, est.Y  # ^R T_T and ^E T_C
        d = reg.simulate_digitization(hv, hf, fids, n=digitized_points, seed=seed * 7919 + t, **dig_kw)
        r = reg.register(hv, hf, d.points, d.landmarks.head, d.landmarks.image)
        H_T_I_est = np.linalg.inv(r.icp.T)
        I_T_H = np.linalg.inv(d.T_head_from_image)
        T_T_H = np.linalg.inv(Z) @ R_T_H  # where the tracker sees the head marker
        for n, _ in landmarks:
            reading = _noisy(T_T_H, rng, *head_jitter)
            flange = Ze @ reading @ H_T_I_est @ targets[n].pose @ np.linalg.inv(Ye)
            actual = I_T_H @ np.linalg.inv(T_T_H) @ np.linalg.inv(Z) @ _noisy(flange, rng, *robot_noise) @ Y
            T0 = targets[n].pose
            res[n][0].append(float(np.linalg.norm(actual[:3, 3] - T0[:3, 3])))
            res[n][1].append(_angle_deg(T0[:3, :3].T @ actual[:3, :3]))
            res[n][2].append(float(np.linalg.norm(field_max(near[n], actual) - planned_max[n])))
    per = tuple(LandmarkAccuracy(n, y, *(np.asarray(a, float) for a in res[n])) for n, y in landmarks)
    return TargetingAccuracy(trials, seed, calibration_poses, digitized_points, head_jitter, robot_noise, per)


__all__ = [
    "DEFAULTS",
    "DEFAULT_LANDMARKS",
    "LandmarkAccuracy",
    "TargetingAccuracy",
    "landmarks_name",
    "parse_landmarks",
    "simulate_targeting",
]
