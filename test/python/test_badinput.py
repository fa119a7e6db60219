"""The bad-input corpus (test/badinput/, format in its README.md): every case of cases.txt runs the
CLI (cli_support.py: CORTICOMAP_CLI, so a sanitizer build can run the same cases) in a fresh
temporary folder and must exit with code 2, name the offending file or option, print no raw VTK
log or "internal error", finish within the time limit, and leave the folder exactly as it was:
no output, no temporary file, every pre-existing file (inputs copied there, outputs that existed)
byte-identical."""
import os
import re
import shlex
import shutil
import stat
import subprocess

import pytest

from cli_support import ROOT, corticomap_cli

CORPUS = ROOT / "test" / "badinput"
MANIFEST = CORPUS / "cases.txt"
TIMEOUT_S = float(os.environ.get("CORTICOMAP_BADINPUT_TIMEOUT", "120"))
SENTINEL = b"pre-existing output: must stay byte-identical\n"
PLACEHOLDER = re.compile(r"\{(corpus|repo|tmp)\}|\{(copy|existing|fifo|link|dir):([^}]*)\}")


def read_cases():
    cases = []
    for lineno, line in enumerate(MANIFEST.read_text().splitlines(), 1):
        text = line.strip()
        if not text or text.startswith("#"):
            continue
        fields = [f.strip() for f in text.split(" | ")]
        if len(fields) != 3 or not all(fields):
            raise ValueError(f"{MANIFEST}:{lineno}: expected 'id | expected message | command', got {line!r}")
        cases.append((lineno, *fields))
    return cases


CASES = read_cases()


def expand(command, tmp):
    """Substitutes the placeholders of one command (README.md); creates what they name in tmp."""
    def sub(m):
        if m.group(1) == "corpus":
            return str(CORPUS)
        if m.group(1) == "repo":
            return str(ROOT)
        if m.group(1) == "tmp":
            return str(tmp)
        kind, arg = m.group(2), m.group(3)
        if kind == "copy":  # {copy:REL}: a copy of the corpus file REL in tmp (an input that may be hit)
            src = CORPUS / arg
            dst = tmp / src.name
            if not dst.exists():
                shutil.copyfile(src, dst)
            return str(dst)
        if kind == "existing":  # {existing:NAME}: a pre-existing output file holding a sentinel
            dst = tmp / arg
            if not dst.exists():
                dst.write_bytes(SENTINEL)
            return str(dst)
        if kind == "fifo":  # {fifo:NAME}: a named pipe (opening it for writing would hang)
            dst = tmp / arg
            if not dst.exists():
                os.mkfifo(dst)
            return str(dst)
        if kind == "dir":  # {dir:NAME}: a folder
            (tmp / arg).mkdir(exist_ok=True)
            return str(tmp / arg)
        if kind == "link":  # {link:NAME->TARGET}: a symlink NAME in tmp pointing to TARGET (relative)
            name, target = arg.split("->")
            dst = tmp / name
            if not dst.is_symlink():
                os.symlink(target, dst)
            return str(dst)
        raise AssertionError(kind)

    return [PLACEHOLDER.sub(sub, word) for word in shlex.split(command)]


def snapshot(folder):
    """Every entry under folder: its type, link target or bytes (FIFOs are not opened)."""
    out = {}
    for path in sorted(folder.rglob("*")):
        st = path.lstat()
        rel = str(path.relative_to(folder))
        if stat.S_ISLNK(st.st_mode):
            out[rel] = ("link", os.readlink(path))
        elif stat.S_ISREG(st.st_mode):
            out[rel] = ("file", path.read_bytes())
        else:
            out[rel] = ("other", stat.S_IFMT(st.st_mode))
    return out


@pytest.mark.parametrize("lineno,case_id,expected,command", CASES, ids=[c[1] for c in CASES])
def test_bad_input_is_refused_cleanly(tmp_path, lineno, case_id, expected, command):
    cli = corticomap_cli()
    args = expand(command, tmp_path)
    before = snapshot(tmp_path)
    env = {k: v for k, v in os.environ.items() if k != "CORTICOMAP_PROGRESS"}
    try:
        r = subprocess.run([cli, *args], cwd=tmp_path, capture_output=True, text=True, errors="replace",
                           timeout=TIMEOUT_S, env=env)
    except subprocess.TimeoutExpired:
        pytest.fail(f"cases.txt:{lineno} {case_id}: no answer within {TIMEOUT_S} s (hang): {shlex.join(args)}")
    where = f"cases.txt:{lineno} {case_id}: {shlex.join(args)}\nstderr: {r.stderr}"
    assert r.returncode == 2, f"exit code {r.returncode}, expected 2; {where}"
    for part in expected.split(" && "):
        assert part in r.stderr, f"the message does not name {part!r}; {where}"
    assert "internal error" not in r.stderr, where
    assert "ERR|" not in r.stderr and "vtkOutputWindow" not in r.stderr, f"raw VTK log output; {where}"
    assert r.stderr.count("error:") == 1, f"expected one error message; {where}"
    assert r.stderr.count("usage:") <= 1, f"expected at most one usage line; {where}"
    after = snapshot(tmp_path)
    assert after.keys() == before.keys(), (
        f"files appeared or vanished: +{sorted(after.keys() - before.keys())} "
        f"-{sorted(before.keys() - after.keys())}; {where}")
    changed = [k for k in before if before[k] != after[k]]
    assert not changed, f"pre-existing files changed: {changed}; {where}"


def test_every_class_and_corpus_file_is_used():
    """Each class folder has a case, and each corpus file is used by a case (no dead files)."""
    text = MANIFEST.read_text()
    ids = [c[1] for c in CASES]
    assert len(ids) == len(set(ids)), "duplicate case ids in cases.txt"
    for folder in sorted(p for p in CORPUS.iterdir() if p.is_dir()):
        if folder.name != "common":
            assert any(i.startswith(folder.name + "/") for i in ids), f"no case for class folder {folder.name}"
        for f in sorted(folder.rglob("*")):
            if f.is_file() and f.suffix != ".md":
                rel = str(f.relative_to(CORPUS))
                assert rel in text, f"{rel} is used by no case in cases.txt"


def test_python_verb_usage_error_names_the_option_and_prints_usage_once(capsys):
    """A usage error of a Python verb (corticomap.cli's argparse parsers): exit 2, one "error:" naming the
    missing option, one "usage:" line (argparse's format_usage() already starts with "usage: ")."""
    from corticomap import cli

    assert cli.main(["emg", "recording.edf"]) == 2
    err = capsys.readouterr().err
    assert "corticomap emg: error: the following arguments are required: --out" in err, err
    assert err.count("usage:") == 1, err
    assert "\nusage: corticomap emg " in err, err
