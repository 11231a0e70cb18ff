"""Bad input anywhere at the edges: a one-line CaseError (CLI exit 2), never a traceback."""

import subprocess
import sys

import numpy as np
import pytest

from cases import CaseError
from comparisons.agreement.baseline import read_baseline
from comparisons.agreement.sources import Source, process_sources
from comparisons.cli.commands import main
from comparisons.recordings.measured import load_measured
from comparisons.studies.sweep import load_sweep_file


def test_corrupt_mat_file_is_refused(tmp_path):
    path = tmp_path / "broken.mat"
    path.write_bytes(b"MATLAB 5.0 MAT-file" + b"\x00" * 50)
    with pytest.raises(CaseError, match="is not a readable Matlab file"):
        load_measured(path)


def test_csv_that_is_not_text_or_holds_nan_is_refused(tmp_path):
    binary = tmp_path / "binary.csv"
    binary.write_bytes(b"\xff\xfe\x00\x81" * 20)
    with pytest.raises(CaseError, match="not a UTF-8 CSV"):
        load_measured(binary, shaft_speed_rpm=1800, sampling_rate_hz=12000)
    nan = tmp_path / "nan.csv"
    nan.write_text("1.0\nnan\n2.0\n")
    with pytest.raises(CaseError, match="NaN or infinite"):
        load_measured(nan, shaft_speed_rpm=1800, sampling_rate_hz=12000)


def test_sweep_entry_that_is_not_a_table_is_named(tmp_path):
    path = tmp_path / "s.toml"
    path.write_text('name = "s"\nbase = "paper-6205"\nsweep = [1]\n')
    with pytest.raises(CaseError, match=r"sweep\[0\]: expected a \[\[sweep\]\] table"):
        load_sweep_file(path)


def test_baseline_without_cases_or_with_bad_tolerance_is_refused(tmp_path):
    path = tmp_path / "b.json"
    path.write_text('{"version": 1}')
    with pytest.raises(CaseError, match="baseline.cases"):
        read_baseline(path)
    path.write_text('{"version": 1, "cases": {}, "drift_tolerance": "big"}')
    with pytest.raises(CaseError, match="baseline.drift_tolerance"):
        read_baseline(path)


@pytest.mark.parametrize("workers", ["0", "-3", "two"])
def test_invalid_worker_count_exits_2(workers, capsys):
    with pytest.raises(SystemExit) as leaving:
        main(["compare", "healthy", "--out", "x", "--workers", workers])
    assert leaving.value.code == 2
    assert "workers:" in capsys.readouterr().err


@pytest.mark.parametrize(
    "arguments, message",
    [
        (["lumped", "{tmp}/bad.toml", "--out", "{tmp}/out"], "operating.radial_load_n"),
        (["lumped", "{tmp}", "--out", "{tmp}/out"], "cannot be read as a text file"),
        (["lumped", "healthy", "--out", "/proc/no-such-folder"], "/proc/no-such-folder"),
        (["compare", "healthy", "--out", "{tmp}/out", "--measured", "{tmp}/none.mat"], "does not exist"),
    ],
)
def test_cli_prints_one_line_and_exits_2_in_a_real_process(tmp_path, arguments, message):
    (tmp_path / "bad.toml").write_text('name = "b"\nbase = "paper-6205"\n[operating]\nradial_load_n = -1\n')
    command = [sys.executable, "-m", "comparisons", *[a.format(tmp=tmp_path) for a in arguments]]
    result = subprocess.run(command, capture_output=True, text=True, check=False)
    assert result.returncode == 2
    assert message in result.stderr and "Traceback" not in result.stderr
    assert not (tmp_path / "out").exists()


def test_case_slip_fraction_limits_the_search_for_a_measured_fundamental():
    rate, f_o = 12_000.0, 107.54
    t = np.arange(int(10 * rate)) / rate
    signal = np.cos(2 * np.pi * 1.003 * f_o * t)  # 0.3 % slip
    source = Source("measured", {"x": signal}, rate, f_o, 4.8, measured=True)
    wide = process_sources([source], (1, 2, 3), 0.1, slip_fraction=0.01)[0]
    narrow = process_sources([source], (1, 2, 3), 0.1, slip_fraction=0.001)[0]
    assert wide.lines["x"].amplitude(1) == pytest.approx(1.0, rel=0.02)
    assert narrow.lines["x"].amplitude(1) < 0.5  # held within 0.1 %, the line is missed


PIT = '[[defects]]\nshape = "pit"\nangle_deg = 0\ndiameter_mm = {diameter}\ndepth_mm = 0.2794\n'


@pytest.mark.parametrize(
    "command, options, diameter, message",
    [
        ("mesh", [], 7.0, "defects[0].diameter_mm: 7 is outside the allowed range (0, 6.58589]"),
        ("multibody", ["--outer", "planar"], 0.1778,
         "defects[0].shape: 'pit' is not a through-width notch; the planar outer raceway"),
    ],
    ids=["pit-wider-than-the-groove", "pit-on-the-planar-raceway"],
)
def test_a_bad_defect_shape_exits_2_naming_its_key(tmp_path, command, options, diameter, message):
    (tmp_path / "pit.toml").write_text('name = "p"\nbase = "paper-6205"\n' + PIT.format(diameter=diameter))
    out = tmp_path / "out"
    result = subprocess.run([sys.executable, "-m", "comparisons", command, str(tmp_path / "pit.toml"), "--out", str(out),
                             *options], capture_output=True, text=True, check=False)
    assert result.returncode == 2, result.stderr
    assert message in result.stderr and result.stderr.count("\n") == 1 and "Traceback" not in result.stderr
    if command == "multibody":
        assert "--outer mesh3d" in result.stderr
    assert not out.exists()
