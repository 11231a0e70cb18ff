"""The built-in CWRU cases (issue 11): their pits, speeds and recordings, and a short honest
cross-check of the lumped model against the recordings' envelope lines.

References: the data set's fault sizes (0.007 in and 0.021 in diameter, 0.011 in deep), the
shaft speed each .mat file stores (``X<nnn>RPM``, read here with scipy directly, not through the
project's reader), the recordings' own envelope lines. The recordings are read where they live
(``../shared/data/cwru`` beside the repository, or ``$BEARING_XCHECK_CWRU_DIR``).

Short runs: 0.3 s simulated (0.1 s start-up, 21 ball-pass periods). The lumped model is periodic
after its 3.3 ms decay time: its envelope lines of 0.4 s and 1 s runs agree to 1e-5
(benchmarks/cwru_clock_angles.py uses the built-in 0.5 s), so the short run is the full answer.
The recordings are cut to their first 2.5 s (see ``_short_recordings``); the whole job on the
whole recordings is the ``slow`` test at the end.
"""

from __future__ import annotations

import dataclasses
import math
import re

import numpy as np
import pytest
import scipy.io

from cases.builtin import (
    BUILTIN_CASES,
    CWRU_DIR_ENV,
    CWRU_LOAD_STATE_CASES,
    CWRU_RECORDINGS,
    builtin_case,
    clock_angle_deg,
    cwru_data_dir,
    recording_path,
)
from cases.defects import Pit
from cases.errors import CaseError
from cases.registry import ModelEntry, register, unregister
from cases.static import static_equilibrium
from comparisons.runs.specs import ModelSpec
from comparisons.studies.cwru import (
    CWRU_CASES,
    ORDERING_CASES,
    cross_check_cwru,
    cwru_recordings,
    cwru_specs,
    model_envelope_lines,
)

INCH_M = 25.4e-3
SHORT_S = 0.3
EXPECTED = {  # case: (file, diameter in, clock hour), from the data set's table
    "cwru-or007-3": ("12k_Drive_End_OR007@3_0_144.mat", 0.007, 3),
    "cwru-or007-6": ("12k_Drive_End_OR007@6_0_130.mat", 0.007, 6),
    "cwru-or007-12": ("12k_Drive_End_OR007@12_0_156.mat", 0.007, 12),
    "cwru-or021-6": ("12k_Drive_End_OR021@6_0_234.mat", 0.021, 6),
}


def _short(name: str):
    case = builtin_case(name)
    return dataclasses.replace(case, simulation=dataclasses.replace(case.simulation, duration_s=SHORT_S))


def _file_rpm(path) -> float:
    number = re.search(r"(\d+)$", path.stem).group(1)
    return float(np.ravel(scipy.io.loadmat(path, variable_names=[f"X{number}RPM"])[f"X{number}RPM"])[0])


def test_the_four_cases_hold_their_pits_the_files_speeds_and_recordings():
    assert set(CWRU_CASES) == set(EXPECTED)
    for name, (file_name, diameter_in, clock_hour) in EXPECTED.items():
        entry = BUILTIN_CASES[name]
        (pit,) = entry.case.defects
        assert isinstance(pit, Pit) and pit.axial_offset_m == 0.0
        assert pit.diameter_m == pytest.approx(diameter_in * INCH_M, rel=1e-12)
        assert pit.depth_m == pytest.approx(0.011 * INCH_M, rel=1e-12)
        assert entry.recording == file_name and entry.clock_hour == clock_hour
        path = recording_path(name)
        assert path.is_file() and path.parent == cwru_data_dir()
        assert entry.case.operating.shaft_speed_rpm == pytest.approx(_file_rpm(path), abs=1e-9)


def test_the_data_folder_comes_from_the_environment_when_set(monkeypatch, tmp_path):
    real = cwru_data_dir()
    monkeypatch.setenv(CWRU_DIR_ENV, str(tmp_path))
    with pytest.raises(CaseError, match=r"cwru-or007-6: recording .*12k_Drive_End_OR007@6_0_130\.mat.* does not exist"):
        recording_path("cwru-or007-6")
    monkeypatch.setenv(CWRU_DIR_ENV, str(real))
    assert recording_path("cwru-or007-6") == real / "12k_Drive_End_OR007@6_0_130.mat"
    monkeypatch.setenv(CWRU_DIR_ENV, str(tmp_path / "missing"))
    with pytest.raises(CaseError, match=CWRU_DIR_ENV):
        cwru_data_dir()
    with pytest.raises(CaseError, match="has no recording"):
        recording_path("two-defects-20deg")


def test_clock_positions_map_to_angles_from_the_load_direction():
    assert [clock_angle_deg(h) for h in (6, 3, 12, 9)] == [0.0, 90.0, 180.0, 270.0]
    for spec in CWRU_RECORDINGS:
        assert builtin_case(spec.name).defects[0].angle_deg == pytest.approx(clock_angle_deg(spec.clock_hour) % 360.0)


@pytest.mark.parametrize("load_n", [25.0, 50.0, 400.0])
def test_static_equilibrium_without_gravity_balances_the_load(load_n):
    """Gravity is folded into the radial load (0 on -y): Σ Q_j cos θ_j = F_r, Σ Q_j sin θ_j = 0,
    and the ball loads are symmetric about +x (Stribeck's Q_max ≈ 4.37 F_r / Z within 5 %)."""
    case = builtin_case("cwru-or007-6")
    case = dataclasses.replace(case, operating=dataclasses.replace(case.operating, radial_load_n=load_n))
    static = static_equilibrium(case)
    angles, loads = static.ball_angle_rad, static.ball_load_n
    assert loads @ np.cos(angles) == pytest.approx(load_n, rel=1e-9)
    assert abs(loads @ np.sin(angles)) < 1e-9 * load_n
    assert static.max_ball_load_n == pytest.approx(4.37 * load_n / 9, rel=0.05)


def test_the_lumped_model_is_symmetric_about_the_load_direction():
    """The sign given to 3 o'clock (the rig's sense of rotation on the clock face is not published)
    changes no x line: a pit at +60 and -60 deg gives envelope lines within 1 % (what remains is the
    balls' phase against the pit, which is not mirrored)."""
    case = _short("cwru-or007-6")
    pit = case.defects[0]
    plus, minus = (model_envelope_lines(ModelSpec("lumped"), case.with_defects((dataclasses.replace(pit, angle_rad=a),)))["x"]
                   for a in (math.radians(60.0), math.radians(-60.0)))
    np.testing.assert_allclose(plus, minus, rtol=0.01)


RECORDING_S = 2.5


def _short_recordings(names):
    """The first 2.5 s of each recording (268 ball-pass periods): the lines are the same, the noise
    floor sqrt(10.2 / 2.5) = 2 x higher than over the whole 10.2 s, so heights come out about half."""
    recordings = cwru_recordings(names)
    return {name: dataclasses.replace(r, signal_m_s2=r.signal_m_s2[: int(RECORDING_S * r.sampling_rate_hz)])
            for name, r in recordings.items()}


@pytest.fixture(scope="module")
def short_run():
    """The three 0.007 in positions, lumped (0.3 s) against 2.5 s of their recordings (about 5 s)."""
    return cross_check_cwru([_short(name) for name in ORDERING_CASES], [ModelSpec("lumped")], workers=1,
                            recordings=_short_recordings(ORDERING_CASES))


def test_lumped_reproduces_the_recordings_dominant_envelope_order_in_the_load_zone(short_run):
    """At 6 o'clock (0 deg, the centre of the load zone) the lumped envelope's largest line is f_o,
    as in the recording; the recording's envelope lines stand > 30 x above its median level (the
    CWRU reference of tests/test_measured.py)."""
    result = next(r for r in short_run.results if r.case == "cwru-or007-6")
    assert result.dominant == {"lumped": 1, "measured": 1}
    assert result.recording_height > 30.0
    assert set(result.signature_difference) == {"lumped vs measured"}
    # The metric is the largest difference of the normalised envelope signatures (each line over the
    # largest), recomputed here from the lines: lumped 1, 0.816, 0.720 against measured 1, 0.577,
    # 0.291. It is the README's 0.42 for OR007@6 (benchmarks/cwru_jitter.py, whole recording:
    # measured 0.420); on this 2.5 s cut 0.429, the cut moving it by 0.009: held to 0.42 ± 0.03.
    lines = result.envelope_lines
    signatures = {source: np.asarray(lines[source]) / max(lines[source]) for source in ("lumped", "measured")}
    difference = result.signature_difference["lumped vs measured"]
    assert difference == pytest.approx(np.max(np.abs(signatures["lumped"] - signatures["measured"])), abs=1e-12)
    assert difference == pytest.approx(0.42, abs=0.03)
    assert "models run: lumped" in short_run.notes


def test_line_height_ordering_recordings_and_lumped(short_run):
    """The recordings put the f_o lines in the order 6 > 3 > 12 o'clock, each > 30 x its median
    level. The lumped model puts 6 first but cannot order 3 and 12: without clearance its load
    zone ends at ±90 deg, so a pit at 90 or 180 deg meets only unloaded balls and its x lines are
    the healthy bearing's (below 1e-5 of the 0 deg line), which the ordering counts as no line."""
    by_source = {o.source: o for o in short_run.orderings}
    assert by_source["measured"].order == "6 > 3 > 12" and by_source["measured"].reproduces
    assert all(r.recording_height > 30.0 for r in short_run.results)
    lumped = by_source["lumped"]
    assert lumped.order == "6 > 3 = 12" and not lumped.reproduces
    healthy = model_envelope_lines(ModelSpec("lumped"), _short("cwru-or007-12").with_defects(()))["x"]
    opposite = next(r for r in short_run.results if r.case == "cwru-or007-12").envelope_lines["lumped"]
    np.testing.assert_allclose(opposite, healthy, rtol=1e-6)
    assert lumped.f_o_lines["cwru-or007-3"] < 1e-5 * lumped.f_o_lines["cwru-or007-6"]


@dataclasses.dataclass(frozen=True)
class _RaceSettings:
    outer: str = dataclasses.field(default="planar", metadata={"choices": ("planar", "mesh3d")})
    refuse_mesh3d: bool = False

    def __post_init__(self):
        if self.refuse_mesh3d and self.outer == "mesh3d":
            raise CaseError("outer: 'mesh3d' is not available here")


def test_through_only_raceways_become_mesh3d_or_are_dropped_with_the_reason():
    """A model whose ``outer`` holds through-width notches only is run with ``outer = mesh3d``;
    where its settings refuse mesh3d it is dropped and the note says why."""
    register(ModelEntry(name="raceway", settings_type=_RaceSettings, simulate=_refuse, source_packages=()))
    try:
        specs, notes = cwru_specs([ModelSpec("lumped"), ModelSpec("raceway")])
        assert [s.label for s in specs] == ["lumped", "raceway-mesh3d"]
        assert notes == ["raceway: outer 'planar' holds through-width notches only; ran raceway-mesh3d instead"]
        specs, notes = cwru_specs([ModelSpec("lumped"), ModelSpec("raceway", (("refuse_mesh3d", True),))])
        assert [s.label for s in specs] == ["lumped"]
        assert "outer 'mesh3d' is refused (outer: 'mesh3d' is not available here); raceway not run" in notes[0]
    finally:
        unregister("raceway")


@dataclasses.dataclass(frozen=True)
class _RefusingSettings:
    outer: str = "mesh3d"


def _refuse(case, settings, progress=None):
    raise CaseError("defects[0].shape: 'pit' is not a through-width notch; refusing model represents through-width notches only")


def test_a_model_that_refuses_the_pits_is_dropped_and_named():
    register(ModelEntry(name="refusing", settings_type=_RefusingSettings, simulate=_refuse, source_packages=()))
    try:
        run = cross_check_cwru([_short("cwru-or007-6")], [ModelSpec("lumped"), ModelSpec("refusing")], workers=1,
                           recordings=_short_recordings(["cwru-or007-6"]))
    finally:
        unregister("refusing")
    assert any(note.startswith("refusing did not run on the CWRU cases: defects[0].shape") for note in run.notes)
    assert run.notes[-1] == "models run: lumped"
    assert set(run.results[0].envelope_lines) == {"lumped", "measured"}


@pytest.mark.slow
def test_run_cwru_writes_the_report_and_the_cwru_summary(tmp_path):
    """The whole job on the built-in 0.5 s cases, lumped only (about 40 s): the cross-check
    report and cwru.json with every case, the recordings' order 6 > 3 > 12 and the lumped f_o
    dominant at 6 o'clock for both pit sizes."""
    import json

    from comparisons.studies.cwru import run_cwru

    written = run_cwru(tmp_path, [ModelSpec("lumped")], workers=1)
    names = {path.name for path in written}
    assert {"report.html", "report.md", "summary.json", "cwru.html", "cwru.md", "cwru.json"} <= names
    summary = json.loads((tmp_path / "cwru.json").read_text())
    assert [c["case"] for c in summary["cases"]] == list(CWRU_CASES) + list(CWRU_LOAD_STATE_CASES)
    orderings = {o["source"]: o for o in summary["orderings"]}
    assert orderings["measured"]["order"] == "6 > 3 > 12" and orderings["lumped"]["order"] == "6 > 3 = 12"
    # the identified load state, run as 3-DOF: along x (the load line) a 3 o'clock pit pushes across
    # it, 6 > 12 > 3 (measured 10.8, 2.17, 0.447 m/s²); direction-blind 6 > 3 > 12 (tests/test_cwru_load_state.py)
    assert orderings["lumped-3"]["order"] == "6 > 12 > 3"
    # the README's signature differences (Measured data), each model against its recording: held to 0.005
    # (3 digits quoted; measured within 1e-3 of them)
    expected = {"cwru-or007-3": 0.685, "cwru-or007-6": 0.420, "cwru-or007-12": 0.500, "cwru-or021-6": 0.328,
                "cwru-or007-3-axial": 0.260, "cwru-or007-6-axial": 0.065, "cwru-or007-12-axial": 0.017,
                "cwru-or021-6-axial": 0.423}  # its pit on the OR007 track, 0.176 mm off its own (issue 17)
    found = {c["case"]: next(iter(c["signature_difference"].values())) for c in summary["cases"]}
    assert found == pytest.approx(expected, abs=0.005)
    # the load state's 6 o'clock f_o envelope line over the recording's: 1.65 x (OR007), 3.67 x (OR021)
    levels = {c["case"]: c["envelope_lines"]["lumped-3"][0] / c["envelope_lines"]["measured"][0]
              for c in summary["cases"] if c["case"] in ("cwru-or007-6-axial", "cwru-or021-6-axial")}
    assert levels == pytest.approx({"cwru-or007-6-axial": 1.65, "cwru-or021-6-axial": 3.67}, rel=0.02)
    for case in summary["cases"]:
        assert case["dominant"]["measured"] == 1
        if case["clock_hour"] == 6:
            assert case["dominant"].get("lumped", case["dominant"].get("lumped-3")) == 1
