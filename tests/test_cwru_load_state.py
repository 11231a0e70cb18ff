"""The CWRU cases with the identified load state (issue 17): which multibody settings refuse it and
which run it (mesh3d), the identification's pieces, the pits' axial position on the loaded track, the
built-in -axial cases against the recordings' f_o, and the clock-position table of ``run --cwru``
computed from the runs.

References: the recordings themselves (their f_o and f_o envelope lines through the comparison's
pipeline), the closed-form kinematics f_o / f_r = (Z/2)(1 - (d/D) cos α). CI: about 30 s in all
(the fixture: six lumped runs of 0.3 s against 2.5 s of three recordings, about 12 s; the f_o
test reads four whole recordings, about 6 s). The identification itself (34-49 s, up to 4 min on a
loaded machine) and mesh3d on the -axial cases (about 2 min) are ``slow``.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from cases import CaseError, builtin_case
from cases.builtin import BUILTIN_CASES, CWRU_LOAD_STATE, CWRU_LOAD_STATE_CASES, load_state_name
from cases.errors import SolverError
from cases.kinematics import outer_race_frequency_hz
from cases.registry import ModelEntry, register, unregister
from comparisons.runs.specs import ModelSpec
from comparisons.studies.assumptions import LUMPED_3DOF, identified_load_state, radial_only, variants
from comparisons.studies.cwru import (
    CWRU_CASES,
    LOAD_STATE_ORDERING_CASES,
    ORDERING_CASES,
    CwruRun,
    cross_check_cwru,
    cwru_recordings,
    cwru_specs,
    write_cwru_summary,
)
from comparisons.studies.cwru_positions import GOAL_F_O_PERCENT
from comparisons.studies.load_identification import (
    FIT_CASES,
    axial_load_for_angle,
    contact_angle_from_ratio,
    file_evidence,
    pit_axial_offset_m,
)

SHORT_S = 0.3
RECORDING_S = 2.5


def _short(name: str):
    case = builtin_case(name)
    return dataclasses.replace(case, simulation=dataclasses.replace(case.simulation, duration_s=SHORT_S))


def _short_recordings(names):
    recordings = cwru_recordings(names)
    return {name: dataclasses.replace(r, signal_m_s2=r.signal_m_s2[: int(RECORDING_S * r.sampling_rate_hz)])
            for name, r in recordings.items()}


@pytest.mark.parametrize(("outer", "cage"), [("planar", "kinematic"), ("torus3d", "kinematic"), ("torus", "kinematic"),
                                           ("mesh3d", "free")])
def test_multibody_refuses_an_axial_load_naming_the_key_and_the_model_that_carries_it(outer, cage):
    from multibody import MultibodySettings, simulate

    with pytest.raises(CaseError, match=r"operating\.axial_load_n: 18\.84 N is outside the allowed range \[0, 0\].*"
                                        r"--outer mesh3d with the kinematic cage"):
        simulate(builtin_case("cwru-or007-6-axial"), MultibodySettings(outer=outer, cage=cage))


@pytest.mark.parametrize("outer", ["planar", "torus"])
def test_multibody_refuses_a_diametral_clearance_naming_the_key(outer):
    from multibody import MultibodySettings, simulate

    case = builtin_case("healthy")
    cleared = dataclasses.replace(case, geometry=dataclasses.replace(case.geometry, diametral_clearance_m=8e-6))
    with pytest.raises(CaseError, match=r"geometry\.diametral_clearance_mm: 0\.008 mm is outside the allowed range"
                                        r".*--outer mesh3d"):
        simulate(cleared, MultibodySettings(outer=outer))


def test_the_axial_cases_run_the_3dof_variant_and_name_the_change():
    specs, notes = cwru_specs([ModelSpec("lumped")], axial=True)
    assert specs == [LUMPED_3DOF]
    assert notes == ["lumped: the cases carry an axial load; ran lumped-3 instead"]
    assert cwru_specs([ModelSpec("lumped")])[0] == [ModelSpec("lumped")]


def test_the_axial_cases_run_mesh3d():
    """The multibody default (mesh3d, kinematic cage) carries the axial load: kept as it is; a through-only
    outer becomes mesh3d as on the radial-only cases (a free cage is refused at run time and named)."""
    assert cwru_specs([ModelSpec("multibody")], axial=True) == ([ModelSpec("multibody")], [])
    specs, notes = cwru_specs([ModelSpec.of("multibody", outer="planar")], axial=True)
    assert [s.settings.outer for s in specs] == ["mesh3d"] and "ran multibody instead" in notes[0]


@dataclasses.dataclass(frozen=True)
class _PickySettings:
    """A model that fails on one named case (as mesh3d's solver can on one pit) and is lumped elsewhere."""

    fails_on: str = "cwru-or007-3"


def _picky(case, settings, progress=None):
    from lumped import simulate

    if case.name == settings.fails_on:
        raise SolverError(case.name, "picky", 0.01, "stagnated", "none")
    return simulate(case)


def test_a_model_that_fails_on_one_case_runs_on_the_others_and_the_case_is_named():
    """run --cwru keeps a model on the cases it runs on (two 0.3 s lumped runs per model, about 3 s)."""
    register(ModelEntry(name="picky", settings_type=_PickySettings, simulate=_picky, source_packages=()))
    try:
        names = ("cwru-or007-6", "cwru-or007-3")
        run = cross_check_cwru([_short(n) for n in names], [ModelSpec("lumped"), ModelSpec("picky")], workers=1,
                               recordings=_short_recordings(names))
    finally:
        unregister("picky")
    assert [set(r.envelope_lines) for r in run.results] == [{"lumped", "picky", "measured"}, {"lumped", "measured"}]
    assert any(note.startswith("picky did not run on cwru-or007-3: case 'cwru-or007-3', model picky") for note in run.notes)
    assert run.notes[-1] == "models run: lumped, picky"


def test_the_axial_cases_pits_lie_on_the_loaded_track_and_the_radial_only_pits_centred():
    """cases.builtin.CwruIdentifiedState: one axial position z_p for every pit of the -axial cases; each
    ball's outer contact centre at the pit (r_o sin α at its azimuth, lumped.deviation.contact_track_z_m)
    within 2.1 µm of it (measured 0.5-2.0 µm on OR007, 176 µm on OR021@6, whose own track runs at 0.512
    mm: inside its 267 µm radius), so the lumped 3-DOF model meets every pit over 99.9 % of its chord
    (OR007; 75 % for OR021@6)."""
    from lumped.deviation import contact_track_z_m

    for name in CWRU_CASES:
        assert builtin_case(name).defects[0].axial_offset_m == 0.0
        case = builtin_case(load_state_name(name))
        pit = case.defects[0]
        assert pit.axial_offset_m == CWRU_LOAD_STATE.pit_axial_offset_m
        off_m = abs(contact_track_z_m(case, pit) - pit.axial_offset_m)
        limit_m = 0.2e-3 if "or021" in name else 2.1e-6
        assert off_m < limit_m and pit.path_half_width_m(contact_track_z_m(case, pit)) > 0.74 * pit.radius_m


def test_the_contact_angle_from_f_o_inverts_the_kinematics():
    """α from f_o / f_r against the closed form evaluated forward (round trip to 1e-12)."""
    case = builtin_case("cwru-or007-6")
    for alpha_deg in (0.5, 6.99, 9.41, 12.0):
        ratio = outer_race_frequency_hz(case.geometry, 1.0, math.radians(alpha_deg))
        assert math.degrees(contact_angle_from_ratio(case, ratio)) == pytest.approx(alpha_deg, abs=1e-10)
    with pytest.raises(CaseError, match="implies no contact angle"):
        contact_angle_from_ratio(case, 3.5)


def test_the_axial_load_gives_the_contact_angle_asked_for():
    """The root F_a(α) on the case with the identified clearance: the case's own load-weighted α
    within 1e-9 rad of the target (brentq's tolerance 1e-9 N on ~19 N); more load, larger α."""
    case = builtin_case("cwru-or007-6")
    loads = [axial_load_for_angle(case, CWRU_LOAD_STATE.clearance_m, math.radians(a)) for a in (8.0, 9.41, 11.0)]
    assert loads == sorted(loads)
    assert loads[1] == pytest.approx(CWRU_LOAD_STATE.or007_axial_load_n, rel=5e-3)  # the built-in value, rounded to 4 digits
    assembled = builtin_case("cwru-or007-6-axial")
    loaded = dataclasses.replace(assembled, operating=dataclasses.replace(assembled.operating, axial_load_n=loads[1]))
    assert loaded.contact_angle_rad == pytest.approx(math.radians(9.41), abs=1e-9)


def test_the_axial_cases_put_f_o_within_the_goal_of_each_recording():
    """Each built-in -axial case's f_o against its recording's (the pipeline's estimate on the whole
    file): within 0.05 % (the goal). Measured: +0.023, -0.037, +0.013 (OR007 @6, @3, @12: one
    contact angle for the three, from their mean ratio) and 0.000 % (OR021@6, its own). The pits'
    axial position is that angle's track, r_o sin α = 0.6878 mm, from the f_o alone (to 1e-7 m: the
    built-in value's 4 digits)."""
    recordings = cwru_recordings(CWRU_CASES)
    offsets = {}
    for name in CWRU_CASES:
        evidence = file_evidence(builtin_case(name), recordings[name])
        case = builtin_case(load_state_name(name))
        offsets[name] = 100.0 * (case.outer_race_frequency_hz / evidence.f_o_hz - 1.0)
    assert all(abs(v) <= GOAL_F_O_PERCENT for v in offsets.values()), offsets
    assert np.mean([offsets[n] for n in FIT_CASES]) == pytest.approx(0.0, abs=0.005)  # the mean ratio's angle
    assert offsets["cwru-or021-6"] == pytest.approx(0.0, abs=0.005)  # its own F_a; 0.005 % = the 0.01 % search grid / 2
    six = builtin_case("cwru-or007-6")
    ratio = float(np.mean([file_evidence(builtin_case(n), recordings[n]).ratio for n in FIT_CASES]))
    z_p = pit_axial_offset_m(six, contact_angle_from_ratio(six, ratio))
    assert z_p == pytest.approx(CWRU_LOAD_STATE.pit_axial_offset_m, abs=1e-7)


@pytest.fixture(scope="module")
def both_sets():
    """The three 0.007 in positions radial-only (lumped 2-DOF) and with the identified load state
    (lumped, run as 3-DOF), 0.3 s each, against 2.5 s of the recordings (about 12 s)."""
    recordings = _short_recordings(ORDERING_CASES)
    runs = []
    for names in (ORDERING_CASES, LOAD_STATE_ORDERING_CASES):
        named = {name: recordings[name.removesuffix("-axial")] for name in names}
        runs.append(cross_check_cwru([_short(n) for n in names], [ModelSpec("lumped")], workers=1, recordings=named))
    return runs


def test_the_position_rows_are_computed_from_the_runs_lines(both_sets):
    """Each row's direction-blind line is sqrt(x² + y²) of that source's f_o envelope lines in its
    check, its ratios those lines' @3/@6, @12/@6, the recordings' their x lines'; f_o offsets from
    the sources' f_o (to 1e-12)."""
    for run in both_sets:
        by_case = {c.case.name: {s.name: s for s in c.envelope} for c in run.checks}
        for row in run.positions:
            names = {BUILTIN_CASES[name].clock_hour: name for name in by_case}
            for hour, name in names.items():
                lines = by_case[name][row.source].lines
                x = lines["x"].amplitudes[0]
                blind = math.hypot(x, lines["y"].amplitudes[0]) if "y" in lines else x
                assert row.along_x[hour] == pytest.approx(x, rel=1e-12)
                assert row.direction_blind[hour] == pytest.approx(blind, rel=1e-12)
                f_o = by_case[name][row.source].fundamental_hz["x"] / by_case[name]["measured"].fundamental_hz["x"]
                assert row.f_o_offset_percent[name] == pytest.approx(100.0 * (f_o - 1.0), abs=1e-12)
            assert row.ratios == pytest.approx((row.direction_blind[3] / row.direction_blind[6],
                                                row.direction_blind[12] / row.direction_blind[6]), rel=1e-12)


def test_radial_only_the_lumped_model_has_no_line_at_3_or_12(both_sets):
    """Without the load state the 2-DOF model's pits at 90 and 180 deg meet unloaded balls: their
    lines are a small fraction of its 6 o'clock line even direction-blind (measured 0.157 % and
    0.0084 %, held below 0.5 % and 0.03 %: 3.2 and 3.6 x; the pit at 3 o'clock alone would give
    several 10 %), goal missed. Its f_o is the contact-angle-free kinematics', 0.31-0.36 % below the
    recordings' (measured -0.309, -0.359, -0.319 % at 6, 3, 12: the axial load's contact angle is
    missing), held in [-0.40, -0.27] %."""
    row = next(r for r in both_sets[0].positions if r.source == "lumped")
    assert not row.lines_at_3_and_12 and not row.goal
    assert row.ratios[0] < 5e-3 and row.ratios[1] < 3e-4
    assert all(-0.40 <= v <= -0.27 for v in row.f_o_offset_percent.values()), row.f_o_offset_percent


def test_with_the_identified_load_state_the_lumped_model_reaches_the_goal(both_sets):
    """lumped 3-DOF on the -axial cases: lines at 3 and 12 o'clock, 6 > 3 > 12, both ratios within
    2 x of the recordings' and f_o within 0.05 %. The ratios are the identification's own fit
    (benchmarks/cwru_load_state.py, 0.5 s runs, the pits on the loaded track: 0.7209, 0.2009): the 0.3 s
    runs within 2e-3 of them (periodic model; measured 0.7207, 0.2010: 0.02 %, 0.05 %; 4 x the larger). The recordings' own
    ratios on the 2.5 s cuts: measured 0.7184-0.7185 and 0.1904 (README 0.718, 0.190), held at
    abs 2e-3 (4 x the 5e-4 of rounding and cut). Along x alone (the load line) a pit at 3 o'clock
    pushes across the sensor line: @3/@6 measured 0.0407 (README 0.041), held at abs 2e-3 (the
    README's last digit, 7 x the 3e-4 measured) and so far below the recordings' 0.718 (the goal is
    met direction-blind only). f_o: measured -0.020, +0.030, +0.020 % on the 2.5 s cuts (the
    search grid's 0.01 % steps)."""
    run = both_sets[1]
    assert "lumped: the cases carry an axial load; ran lumped-3 instead" in run.notes
    row = next(r for r in run.positions if r.source == "lumped-3")
    measured = next(r for r in run.positions if r.source == "measured")
    assert row.goal and row.order == measured.order == "6 > 3 > 12"
    assert row.ratios == pytest.approx((0.7209, 0.2009), rel=2e-3)
    assert measured.ratios == pytest.approx((0.718, 0.190), abs=2e-3)
    assert row.ratios_along_x[0] == pytest.approx(0.041, abs=2e-3)


def test_the_summary_shows_the_position_table(both_sets, tmp_path):
    run = CwruRun([c for r in both_sets for c in r.checks], [x for r in both_sets for x in r.results],
                  [o for r in both_sets for o in r.orderings], [], [p for r in both_sets for p in r.positions])
    write_cwru_summary(run, tmp_path)
    text = (tmp_path / "cwru.md").read_text()
    assert "The f_o line at every clock position beside the recordings'" in text
    assert "| identified load state | lumped-3 |" in text and "| reached |" in text
    assert "missed: no line at 3 or 12" in text


def test_assumptions_gain_the_load_state_rows_on_cwru_and_paper_cases():
    """No axial load (3-DOF) and the identified state; an -axial case is taken radial-only for
    every other row (the default 2-DOF model refuses an axial load)."""
    for name, axial_n in (("two-defects-20deg", CWRU_LOAD_STATE.or007_axial_load_n),
                          ("cwru-or021-6", CWRU_LOAD_STATE.or021_axial_load_n),
                          ("cwru-or007-3-axial", CWRU_LOAD_STATE.or007_axial_load_n)):
        found = variants(builtin_case(name), include_multibody=False)
        rows = [v for v in found if v.group == "load state"]
        assert [v.spec for v in rows] == [LUMPED_3DOF, LUMPED_3DOF]
        assert rows[0].case.operating.axial_load_n == 0.0
        assert rows[1].case.operating.axial_load_n == axial_n
        assert rows[1].case.geometry.diametral_clearance_m == CWRU_LOAD_STATE.clearance_m
        assert all(v.case.operating.axial_load_n == 0.0 for v in found if v.group != "load state")
    with_multibody = variants(builtin_case("cwru-or007-6"))
    first_multibody = next(v for v in with_multibody if v.spec.model != "lumped")
    assert first_multibody.label == "multibody" and first_multibody.case.operating.axial_load_n == 0.0  # the reference
    last = with_multibody[-1].spec.settings
    assert with_multibody[-1].group == "load state" and (last.outer, last.cage) == ("mesh3d", "kinematic")
    assert with_multibody[-1].case == builtin_case("cwru-or007-6-axial").with_defects(
        builtin_case("cwru-or007-6-axial").defects, name="cwru-or007-6")
    assert identified_load_state(builtin_case("cwru-or007-3")).defects == builtin_case("cwru-or007-3-axial").defects
    assert radial_only(builtin_case("cwru-or007-3-axial")) == builtin_case("cwru-or007-3")
    assert set(CWRU_LOAD_STATE_CASES) == {load_state_name(n) for n in CWRU_CASES}


@pytest.mark.slow
def test_the_identification_reproduces_the_built_in_load_state():
    """benchmarks/cwru_load_state.py's identification on the whole recordings (34-49 s measured, up to
    4 min on a loaded machine), the pits on the OR007 files' loaded track: P_d within 0.01 µm, θ_r within
    0.05 deg, F_a within 0.1 % of the built-in (rounded) values, the pits' axial position z_p = r_o sin α
    (0.6878 mm) within 0.1 µm. The README's ratios, measured 2026-12-18: recordings @3/@6, @12/@6
    0.7211, 0.2008, model at the fit 0.7209, 0.2009, held at abs 5e-4 (5 x the README's last digit); the
    fit's residual 2e-4, 1e-4, held below 5e-4 (the simplex stops at 0.05 µm, 0.05 deg). Held out,
    OR021@6's line over OR007@6's: model 1.3902, recordings 0.6236 (README 1.39, 0.62), held at abs 0.02
    (the last digit x 2)."""
    from comparisons.studies.load_identification import identify

    result = identify({n: builtin_case(n) for n in CWRU_CASES}, cwru_recordings(CWRU_CASES))
    assert result.clearance_m == pytest.approx(CWRU_LOAD_STATE.clearance_m, abs=1e-8)
    assert result.load_direction_deg == pytest.approx(CWRU_LOAD_STATE.load_direction_deg, abs=0.05)
    assert result.axial_load_n["cwru-or007-6"] == pytest.approx(CWRU_LOAD_STATE.or007_axial_load_n, rel=1e-3)
    assert result.axial_load_n["cwru-or021-6"] == pytest.approx(CWRU_LOAD_STATE.or021_axial_load_n, rel=1e-3)
    assert result.measured_ratios == pytest.approx((0.7211, 0.2008), abs=5e-4)
    assert result.model_ratios == pytest.approx((0.7209, 0.2009), abs=5e-4)
    assert result.model_ratios == pytest.approx(result.measured_ratios, abs=5e-4)
    assert result.pit_axial_offset_m == pytest.approx(CWRU_LOAD_STATE.pit_axial_offset_m, abs=1e-7)
    assert result.check_ratio == pytest.approx((1.39, 0.62), abs=0.02)


@pytest.mark.parametrize(("name", "changes_percent", "orders"), [
    ("two-defects-20deg", (669.0, -52.6, 157.0), (2, 1)),
    ("three-defects-13.33deg", (616.0, 578.0, -31.7), None),
])
def test_the_load_state_rows_change_the_paper_cases_lines_by_the_readme_figures(name, changes_percent, orders):
    """The README's assumptions rows (lumped, acceleration lines f_o, 2f_o, 3f_o along x against the
    default 2-DOF run): 3-DOF without an axial load the default to 2.3e-11 % (held 1e-10 %), with the identified
    CWRU state +669 / -52.6 / +157 % on two-defects-20deg (its dominant order 2 becomes 1) and
    +616 / +578 / -31.7 % on three-defects-13.33deg; held to 1 % of each change (the rows print 3
    digits). The rows are steep in F_a: 18.83 -> 18.84 N (the re-identification with the pits on the
    track) moved them from +662 / -50.5 / +151 and +610 / +558 / -31.6 (measured). Each run is a 0.4 s
    lumped run (0.1-0.4 s)."""
    from cases.lines import line_amplitudes
    from lumped import LumpedSettings, simulate

    def lines(case, settings):
        response = simulate(case, settings)
        return line_amplitudes(response.ax_m_s2, response.sampling_rate_hz, case.outer_race_frequency_hz, (1, 2, 3),
                               case.simulation.transient_s).amplitudes

    case = builtin_case(name)
    rows = [v for v in variants(case, include_multibody=False) if v.group == "load state"]
    default = lines(case, LumpedSettings())
    without_axial = lines(rows[0].case, LumpedSettings(degrees_of_freedom=3))
    identified = lines(rows[1].case, LumpedSettings(degrees_of_freedom=3))
    assert np.max(np.abs(without_axial / default - 1.0)) < 1e-12  # measured 2.3e-13 (3f_o), 4 x margin
    change = 100.0 * (identified / default - 1.0)
    np.testing.assert_allclose(change, changes_percent, rtol=0.01)
    if orders is not None:
        assert (int(np.argmax(default)) + 1, int(np.argmax(identified)) + 1) == orders


@pytest.mark.slow
def test_with_the_identified_load_state_mesh3d_reaches_the_goal_too():
    """mesh3d (kinematic cage) on the three OR007 -axial cases, 0.3 s runs against 2.5 s of the recordings
    (about 2 min): lines at 3 and 12 o'clock, 6 > 3 > 12, both ratios within 2 x of the recordings' and f_o
    within 0.05 %. Measured on these runs: ratios 0.6863, 0.2513 against the cuts' 0.718, 0.190 (both sets on
    0.5 s runs against the whole files: 0.690, 0.251, README), held at abs 0.01 (2.7 x the 0.3 s runs' 3.7e-3
    off the README's @3/@6); along x @3/@6 0.0352 (0.036 on 0.5 s runs, README), held at abs 2e-3; f_o
    -0.020 / +0.030 / +0.020 %."""
    recordings = _short_recordings(ORDERING_CASES)
    named = {name: recordings[name.removesuffix("-axial")] for name in LOAD_STATE_ORDERING_CASES}
    run = cross_check_cwru([_short(n) for n in LOAD_STATE_ORDERING_CASES], [ModelSpec("multibody")], workers=1,
                           recordings=named)
    row = next(r for r in run.positions if r.source == "multibody")
    assert row.goal and row.order == "6 > 3 > 12"
    assert row.ratios == pytest.approx((0.690, 0.251), abs=0.01)
    assert row.ratios_along_x[0] == pytest.approx(0.036, abs=2e-3)
