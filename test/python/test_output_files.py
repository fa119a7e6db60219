"""What the CLI does with outputs that are not bad input (the refusals are in test_badinput.py):
a symlinked output is written through, "-" writes to stdout where a verb prints text, several
outputs all appear, and CSV exports with a BOM, quotes and CRLF read as plain CSV."""
import json
import os
import subprocess


from cli_support import ROOT, corticomap_cli

CORPUS = ROOT / "test" / "badinput"
COIL = ROOT / "coils" / "MagStim-70.json"


def run(*args, cwd=None):
    return subprocess.run([corticomap_cli(), *map(str, args)], capture_output=True, text=True, cwd=cwd, timeout=300)


def test_a_symlinked_output_is_written_through_and_stays_a_link(tmp_path):
    (tmp_path / "real").mkdir()
    (tmp_path / "real" / "E.csv").write_text("old\n")
    os.symlink("real/E.csv", tmp_path / "E.csv")
    r = run("field", "--coil", COIL, "--points", CORPUS / "common" / "points.csv", "--device", "cpu",
            "--out", tmp_path / "E.csv")
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "E.csv").is_symlink()
    assert (tmp_path / "real" / "E.csv").read_text().startswith("x,y,z,Ex,Ey,Ez\n")
    assert sorted(p.name for p in (tmp_path / "real").iterdir()) == ["E.csv"]


def test_dash_writes_the_text_output_to_stdout(tmp_path):
    r = run("field", "--coil", COIL, "--points", CORPUS / "common" / "points.csv", "--device", "cpu", "--out", "-")
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith("x,y,z,Ex,Ey,Ez\n") and len(r.stdout.splitlines()) == 4
    f = run("field", "--coil", COIL, "--points", CORPUS / "common" / "points.csv", "--device", "cpu",
            "--out", tmp_path / "E.csv")
    assert f.returncode == 0 and (tmp_path / "E.csv").read_text() == r.stdout
    r = run("plan", "fk", "--joints", "0,0,0,0,0,0", "--out", "-")
    assert r.returncode == 0 and json.loads(r.stdout)["robot"]


def test_all_outputs_of_a_run_appear_together(tmp_path):
    r = run("simulate", "digitization", "--surface", CORPUS / "common" / "head.obj",
            "--fiducials", CORPUS / "common" / "fiducials.json", "--n", 50, "--out-points", tmp_path / "p.csv",
            "--out-landmarks", tmp_path / "lm.csv", "--out-targets", tmp_path / "t.csv",
            "--truth", tmp_path / "truth.json")
    assert r.returncode == 0, r.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["lm.csv", "p.csv", "t.csv", "truth.json"]


def test_bom_quotes_and_crlf_read_as_plain_csv(tmp_path):
    """R's write.csv quotes every header field; Excel adds a BOM and CRLF."""
    plain = (CORPUS / "common" / "points.csv").read_text()
    lines = plain.splitlines()
    header = ",".join(f'"{c}"' for c in lines[0].split(","))
    (tmp_path / "r.csv").write_bytes(("\ufeff" + "\r\n".join([header] + lines[1:]) + "\r\n").encode("utf-8"))
    a = run("field", "--coil", COIL, "--points", CORPUS / "common" / "points.csv", "--device", "cpu", "--out", "-")
    b = run("field", "--coil", COIL, "--points", tmp_path / "r.csv", "--device", "cpu", "--out", "-")
    assert a.returncode == 0 and b.returncode == 0, b.stderr
    assert a.stdout == b.stdout


def test_quoted_landmark_names_keep_their_commas(tmp_path):
    lm = tmp_path / "lm.csv"
    lm.write_text('name,image_x,image_y,image_z,head_x,head_y,head_z\n"nasion, skin",0,80,0,1,81,0\n'
                  'lpa,-80,0,0,-79,1,0\n"rpa ""right""",80,0,0,81,1,0\n')
    r = run("register", "--surface", CORPUS / "common" / "head.obj", "--points", CORPUS / "common" / "scalp_points.csv",
            "--landmarks", lm, "--out", tmp_path / "reg.json")
    assert r.returncode == 0, r.stderr
    names = set(json.loads((tmp_path / "reg.json").read_text())["landmark_residuals_mm"])
    assert names == {"nasion, skin", "lpa", 'rpa "right"'}
