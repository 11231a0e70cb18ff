"""The command line: outputs, exit codes, and no partial output on bad input."""

import json
import subprocess
import sys

import numpy as np
import pytest

from comparisons.cli.commands import main


def test_cases_lists_the_builtin_cases(capsys):
    assert main(["cases"]) == 0
    listed = capsys.readouterr().out
    assert "two-defects-20deg" in listed and "interval-180deg" in listed


def test_lumped_writes_response_lines_and_figures(tmp_path):
    out = tmp_path / "run"
    out.mkdir()
    (out / "notes.txt").write_text("mine")  # a file the tool did not write must survive
    assert main(["lumped", "two-defects-20deg", "--out", str(out)]) == 0
    assert {p.name for p in out.iterdir()} == {
        "notes.txt", "response.npz", "lines.json", "time_spectrum.png", "phase_orbit.png",
    }
    lines = json.loads((out / "lines.json").read_text())
    assert lines["case"] == "two-defects-20deg" and lines["model"] == "lumped"
    assert lines["orders"] == [1, 2, 3, 4, 5]
    assert len(lines["amplitude_m_s2"]["x"]) == 5 and len(lines["amplitude_m_s2"]["y"]) == 5
    assert lines["dominant_order"]["x"] == 2
    assert abs(lines["f_o_hz"] - 107.54) < 0.01
    with np.load(out / "response.npz") as data:
        assert data["t_s"].shape == data["ax_m_s2"].shape
    assert (out / "notes.txt").read_text() == "mine"


def test_bad_case_file_exits_2_with_the_field_and_writes_nothing(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text('name = "bad"\nbase = "paper-6205"\n[operating]\nshaft_speed_rpm = -5\n')
    out = tmp_path / "out"
    assert main(["lumped", str(bad), "--out", str(out)]) == 2
    error = capsys.readouterr().err
    assert "operating.shaft_speed_rpm" in error and "Traceback" not in error
    assert not out.exists()


def test_unknown_case_exits_2(tmp_path, capsys):
    assert main(["lumped", "no-such-case", "--out", str(tmp_path / "o")]) == 2
    assert "unknown built-in case" in capsys.readouterr().err


def test_python_m_comparisons_is_the_same_cli():
    result = subprocess.run([sys.executable, "-m", "comparisons", "cases"], capture_output=True, text=True, check=False)
    assert result.returncode == 0 and "three-defects-13.33deg" in result.stdout


def test_main_job_writes_the_report(tmp_path, capsys):
    out = tmp_path / "xcheck-report"
    assert main(["run", "--out", str(out), "--models", "lumped"]) == 0  # with multibody: tests/test_crosscheck.py
    report = (out / "report.md").read_text()
    assert "two-defects-20deg" in report and "three-defects-13.33deg" in report
    for kind in ("spectra", "lines", "time", "phase"):
        assert (out / "figures" / f"two-defects-20deg-{kind}.png").stat().st_size > 10_000
    assert (out / "two-defects-20deg" / "lumped" / "response.npz").exists()
    assert (out / "report.html").exists() and (out / "summary.json").exists()
    assert str(out.resolve()) in capsys.readouterr().out


def test_check_baseline_round_trip_and_drift(tmp_path, capsys):
    baseline = tmp_path / "baseline.json"
    assert main(["check", "two-defects-20deg", "--models", "lumped", "--baseline", str(baseline), "--update-baseline"]) == 0
    assert baseline.exists()
    assert main(["check", "two-defects-20deg", "--models", "lumped", "--baseline", str(baseline)]) == 0
    capsys.readouterr()
    document = json.loads(baseline.read_text())
    document["cases"]["two-defects-20deg"]["lumped"]["x"]["amplitude_m_s2"][1] *= 1.5  # pretend 2f_o was larger
    baseline.write_text(json.dumps(document))
    assert main(["check", "two-defects-20deg", "--models", "lumped", "--baseline", str(baseline)]) == 1
    printed = capsys.readouterr().out
    assert "FAIL two-defects-20deg | lumped vs baseline | x | line 2 f_o | baseline_drift" in printed


def test_check_refuses_a_missing_baseline_file_before_simulating(tmp_path, capsys):
    assert main(["check", "healthy", "--baseline", str(tmp_path / "none.json")]) == 2
    assert "does not exist (write one with --update-baseline)" in capsys.readouterr().err
    assert main(["check", "healthy", "--update-baseline"]) == 2


def test_measured_recording_joins_the_main_job_against_the_single_defect_case(tmp_path):
    from pathlib import Path

    recording = Path(__file__).resolve().parents[2] / "shared/data/cwru/12k_Drive_End_OR007@6_0_130.mat"
    out = tmp_path / "r"
    assert main(["run", "--out", str(out), "--models", "lumped", "--measured", str(recording)]) == 0
    summary = json.loads((out / "summary.json").read_text())
    single = next(c for c in summary["cases"] if c["case"]["name"] == "single-defect")
    assert "measured" in single["sources"]
    assert single["case"]["shaft_speed_rpm"] == pytest.approx(1796, abs=1)  # run at the recording's speed
    assert any(m["metric"] == "envelope_dominant_order" for m in single["metrics"])

