"""The Python API shares the CLI's readers and output checks: CSV exports with a BOM and quotes,
duplicated CSV columns and JSON keys, outputs that are special files or symlinks."""
import os

import numpy as np
import pytest

import corticomap
from cli_support import ROOT

CORPUS = ROOT / "test" / "badinput"


def test_read_stimuli_accepts_bom_quotes_and_crlf(tmp_path):
    plain = (CORPUS / "common" / "stimuli.csv").read_text().splitlines()
    header = ",".join(f'"{c}"' for c in plain[0].split(","))
    (tmp_path / "s.csv").write_bytes(("\ufeff" + "\r\n".join([header] + plain[1:]) + "\r\n").encode())
    a = corticomap.mapping.read_stimuli(str(CORPUS / "common" / "stimuli.csv"))
    b = corticomap.mapping.read_stimuli(str(tmp_path / "s.csv"))
    assert list(b.muscles) == ["APB"]
    np.testing.assert_array_equal(a.poses, b.poses)
    np.testing.assert_array_equal(a.responses, b.responses)


def test_duplicated_csv_column_is_a_value_error_naming_it():
    with pytest.raises(ValueError, match=r"stimuli-duplicated-apb\.csv:1: duplicated column name 'APB'"):
        corticomap.mapping.read_stimuli(str(CORPUS / "8-csv" / "stimuli-duplicated-apb.csv"))


def test_duplicated_json_key_is_a_value_error_naming_it():
    with pytest.raises(ValueError, match=r'coil-duplicated-key\.json:5: key "elements" appears twice'):
        corticomap.Coil.load(str(CORPUS / "10-smaller" / "coil-duplicated-key.json"))


def test_python_writers_refuse_special_files_and_write_through_symlinks(tmp_path):
    v, f, _ = corticomap.io.read_mesh(str(CORPUS / "common" / "cortex.obj"))
    os.mkfifo(tmp_path / "pipe.vtp")
    with pytest.raises(ValueError, match="FIFO"):
        corticomap.io.write_vtp(str(tmp_path / "pipe.vtp"), v, f, {})
    with pytest.raises(ValueError, match="does not exist"):
        corticomap.io.write_vtp(str(tmp_path / "no" / "m.vtp"), v, f, {})
    (tmp_path / "real").mkdir()
    os.symlink("real/m.vtp", tmp_path / "m.vtp")
    corticomap.io.write_vtp(str(tmp_path / "m.vtp"), v, f, {"a": np.arange(len(v), dtype=float)})
    assert (tmp_path / "m.vtp").is_symlink()
    assert list(corticomap.io.read_vtp_arrays(str(tmp_path / "real" / "m.vtp"))) == ["a"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.vtp", "pipe.vtp", "real"]
