"""comparisons: the paper's series, the assumption variants and sweep files (lumped model; the
multibody side of the same commands is exercised in tests/test_multibody*.py)."""

import json
import pathlib

import pytest

from cases import CaseError, builtin_case
from comparisons.cli.commands import main
from comparisons.reports.figures import phase_and_orbit_figure
from comparisons.runs.specs import ModelSpec
from comparisons.studies.assumptions import run_assumptions, write_assumptions_report
from comparisons.studies.series import run_study, write_study_report
from comparisons.studies.sweep import load_sweep_file

LUMPED = [ModelSpec("lumped")]


@pytest.fixture(scope="module")
def interval_rows():
    return run_study("interval", LUMPED)


def test_interval_study_states_agreement_and_physical_reasons(interval_rows):
    by_case = {row.case.name: row for row in interval_rows}
    assert by_case["interval-20deg"].verdict == "agree"  # paper: 2f_o main at 20 deg
    # The 90 and 180 deg defects sit outside the load zone: the model sees one defect there.
    assert by_case["interval-90deg"].lines["x"].amplitudes == pytest.approx(by_case["interval-180deg"].lines["x"].amplitudes)
    assert by_case["interval-180deg"].verdict == "disagree"
    from comparisons.agreement.explain import explain

    reason = explain(by_case["interval-180deg"].case, by_case["interval-180deg"].model_order, 2)
    assert "outside the load zone" in reason


def test_study_report_has_waterfall_table_and_every_phase_figure(interval_rows, tmp_path):
    written = write_study_report("interval", interval_rows, tmp_path)
    names = {path.name for path in written}
    assert "interval-lumped-waterfall.png" in names
    assert {f"interval-{a}deg-lumped-phase.png" for a in (10, 20, 30, 40, 90, 180)} <= names
    table = json.loads((tmp_path / "study.json").read_text())
    assert [row["verdict"] for row in table].count("agree") >= 1
    assert "data:image/png;base64," in (tmp_path / "study.html").read_text()


def test_study_report_keeps_foreign_files_and_a_failure_half_way_leaves_the_folder_as_it_was(
        interval_rows, tmp_path, monkeypatch):
    out = tmp_path / "study"
    out.mkdir()
    (out / "notes.txt").write_text("mine")
    write_study_report("interval", interval_rows, out)
    before = {p.relative_to(out): p.read_bytes() for p in out.rglob("*") if p.is_file()}
    assert before[pathlib.Path("notes.txt")] == b"mine" and len(before) > 5

    import comparisons.studies.series as studies

    drawn = []

    def failing_phase_figure(response, case):  # the third phase figure fails, after two were drawn
        if len(drawn) == 2:
            raise RuntimeError("figure failed")
        drawn.append(case.name)
        return phase_and_orbit_figure(response, case)

    monkeypatch.setattr(studies, "phase_and_orbit_figure", failing_phase_figure)
    with pytest.raises(RuntimeError, match="figure failed"):
        write_study_report("interval", interval_rows[:1] + interval_rows, out)
    after = {p.relative_to(out): p.read_bytes() for p in out.rglob("*") if p.is_file()}
    assert after == before  # no partial figure, nothing lost, nothing changed
    assert [p.name for p in tmp_path.iterdir()] == ["study"]  # no staging folder left beside it


def test_unknown_study_is_refused():
    with pytest.raises(CaseError, match="study: unknown study 'speed'"):
        run_study("speed", LUMPED)


def test_assumptions_cover_every_group_and_change_the_lines(tmp_path):
    case = builtin_case("two-defects-20deg")
    rows, reference = run_assumptions(case, include_multibody=False, workers=2)
    groups = {row.variant.group for row in rows}
    assert {"default", "deviation law", "contact law", "damping", "clearance"} <= groups
    by_label = {row.variant.label: row for row in rows}
    assert by_label["deviation_law = geometric"].change_percent[1] < -10  # smooth entry excites 2f_o less
    assert all(abs(c) > 0.1 for c in by_label["contact_law = linear"].change_percent)
    written = write_assumptions_report(case, rows, reference, tmp_path)
    assert (tmp_path / "assumptions.md").exists() and len(written) == 4


SWEEP = """
name = "grid"
base = "paper-6205"
[[defects]]
angle_deg = 0.0
width_mm = 0.2
depth_mm = 0.1
[[sweep]]
parameter = "radial_load_n"
values = [50, 100]
[[sweep]]
parameter = "defect_angles_deg"
values = [[0.0], [0.0, 20.0], [0.0, 13.33, 26.67]]
"""


def test_sweep_file_is_the_product_of_its_grids(tmp_path):
    path = tmp_path / "grid.toml"
    path.write_text(SWEEP)
    cases = load_sweep_file(path)
    assert len(cases) == 6
    assert cases[1].name == "grid[radial_load_n=50,defect_angles_deg=0/20]"
    assert [len(c.defects) for c in cases] == [1, 2, 3, 1, 2, 3]
    assert cases[5].operating.radial_load_n == 100


def test_sweep_with_unknown_parameter_names_it(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text(SWEEP.replace('"radial_load_n"', '"load"'))
    with pytest.raises(CaseError, match="sweep.parameter: unknown parameter 'load'"):
        load_sweep_file(path)


@pytest.mark.parametrize(("parameter", "values", "message"), [
    ("width_mm", "[0.2, -1.0]", r"sweep \[width_mm=-1\]: defects\[0\].width_mm: -1 is outside the allowed range \(0, inf\)"),
    ("shaft_speed_rpm", "[1800, 0]", r"sweep \[shaft_speed_rpm=0\]: operating.shaft_speed_rpm: 0 is outside"),
    ("eccentricity_mm", "[0.5]", r"operating.eccentricity_mm: 0.5 is outside the allowed range \[-0.1, 0.1\]"),
])
def test_sweep_value_out_of_range_is_named_in_the_files_own_units(tmp_path, parameter, values, message):
    """A swept value is refused like the same value in a case file: the file's key and unit, and
    the combination it came from (not the SI field inside)."""
    path = tmp_path / "bad.toml"
    path.write_text(SWEEP.split("[[sweep]]")[0] + f'[[sweep]]\nparameter = "{parameter}"\nvalues = {values}\n')
    with pytest.raises(CaseError, match=message):
        load_sweep_file(path)


def test_sweep_command_computes_once_then_reads_the_cache(tmp_path, capsys):
    path = tmp_path / "grid.toml"
    path.write_text(SWEEP)
    arguments = ["sweep", str(path), "--out", str(tmp_path / "out"), "--models", "lumped"]
    assert main(arguments) == 0
    assert "6 computed" in capsys.readouterr().out
    assert main(arguments) == 0
    assert "0 computed, 6 from the cache" in capsys.readouterr().out


def test_sweeping_width_sets_each_shapes_own_extent_along_the_raceway(tmp_path):
    """``width_mm`` over a notch and a CWRU-like pit: the notch takes it as ``width_mm``, the pit as
    ``diameter_mm`` (its ``along_key``), so both span the same angle on R_o; a value the pit cannot
    hold is refused in the pit's own key."""
    from cases.defects import Notch, Pit

    path = tmp_path / "shapes.toml"
    path.write_text(
        'name = "shapes"\nbase = "paper-6205"\n'
        '[[defects]]\nangle_deg = 0.0\nwidth_mm = 0.2\ndepth_mm = 0.1\n'
        '[[defects]]\nshape = "pit"\nangle_deg = 90.0\ndiameter_mm = 0.1778\ndepth_mm = 0.2794\n'
        '[[sweep]]\nparameter = "width_mm"\nvalues = [0.1, 0.3]\n'
    )
    cases = load_sweep_file(path)
    assert [c.name for c in cases] == ["shapes[width_mm=0.1]", "shapes[width_mm=0.3]"]
    for case, width_m in zip(cases, (0.1e-3, 0.3e-3)):
        notch, pit = case.defects
        assert isinstance(notch, Notch) and notch.width_m == pytest.approx(width_m)
        assert isinstance(pit, Pit) and pit.diameter_m == pytest.approx(width_m) and pit.depth_m == pytest.approx(0.2794e-3)
        assert pit.half_width_m == pytest.approx(notch.half_width_m)
    pit_only = path.read_text().replace('[[defects]]\nangle_deg = 0.0\nwidth_mm = 0.2\ndepth_mm = 0.1\n', '')
    path.write_text(pit_only.replace("values = [0.1, 0.3]", "values = [9.0]"))
    with pytest.raises(CaseError, match=r"sweep \[width_mm=9\]: defects\[0\]\.diameter_mm: 9 is outside the allowed range"):
        load_sweep_file(path)
