"""The CWRU inner-race and ball recordings on their line families, and their place in ``run --cwru`` (issue 19).

References: the recordings themselves (``../shared/data/cwru``, 12 kHz, 0 hp, read where they live),
issue 19's quoted heights (measured by another pipeline: held loosely, with the difference said),
the published BPFI ratio 5.4152 and the geometry's pure-rolling kinematics, and McFadden and Smith's
(1984) load zone (ε = 0.5) beside the recordings' sidebands. The heights and ratios held here are
this pipeline's measured values (``comparisons.agreement.families``: envelope 2-5 kHz, the whole
10 s after 0.1 s, the recording's carrier searched within 1 %), at the digits quoted.

The model side in CI runs a stand-in model registered here (McFadden and Smith's signal: a 3.5 kHz
burst at every ball meeting, scaled by the load where the defect is): the report, the goal and the
refusal are checked without a simulation. The real models on these cases are the ``slow`` tests.
About 20 s of CPU in CI, most of it the recordings' carrier searches (1.2 s each, 14 of them: the four
recordings, the lumped model's eight cases, the stand-in's two); the lumped runs take 0.1 s each.
"""

from __future__ import annotations

import dataclasses
import json
import math

import numpy as np
import pytest

from cases import builtin_case, paper_6205
from cases.registry import ModelEntry, register, unregister
from cases.response import Response
from comparisons.agreement.families import case_family, envelope_families
from comparisons.agreement.load_zone import load_distribution, load_zone_sideband_ratios
from comparisons.agreement.sources import source_from_measured
from comparisons.runs.specs import ModelSpec
from comparisons.studies.cwru_parts import part_recordings
from comparisons.studies.cwru_parts_report import ISSUE_HEIGHTS, run_cwru_parts

GEOMETRY = paper_6205().geometry
GAMMA_0 = GEOMETRY.ball_diameter_m / GEOMETRY.pitch_diameter_m


@pytest.fixture(scope="module")
def recordings():
    return part_recordings()


@pytest.fixture(scope="module")
def families(recordings):
    """Each recording's envelope family as ``run --cwru`` measures it."""
    found = {}
    for name, recording in recordings.items():
        case = builtin_case(name)
        found[name] = envelope_families([source_from_measured(recording, case)], case_family(case), "x",
                                        case.simulation.transient_s)[0]
    return found


# measured with this pipeline (heights to the 3 digits quoted, rel 1 %; ratios to 3 decimals, abs 2e-3)
INNER_HEIGHTS = {
    "cwru-ir007": {(1, 0): 220.4, (2, 0): 95.9, (3, 0): 95.1, (1, -2): 86.0, (1, 2): 53.7, (1, -1): 16.8, (1, 1): 13.0},
    "cwru-ir021": {(1, 0): 183.5, (2, 0): 142.1, (3, 0): 109.1, (1, -2): 10.3, (1, 2): 41.1, (1, -1): 52.1, (1, 1): 78.0},
}
INNER_RATIOS = {"cwru-ir007": {(1, -2): 0.433, (1, -1): 0.082, (1, 1): 0.059, (1, 2): 0.205},
                "cwru-ir021": {(1, -2): 0.067, (1, -1): 0.296, (1, 1): 0.423, (1, 2): 0.242}}


@pytest.mark.parametrize("name", ["cwru-ir007", "cwru-ir021"])
def test_the_inner_race_recordings_family_heights_and_sideband_ratios(families, name):
    """BPFI, 2 and 3 BPFI and the -/+ f_r, -/+ 2 f_r sidebands over the local median, held at the measured values;
    beside issue 19's figures within 16 % (measured: IR007's BPFI 220 against 259, -15 %, 3 BPFI 95 against 104;
    IR021's BPFI - f_r 52 against 57; every other within 5 %: the issue's own pipeline, not given, differs)."""
    lines = families[name].lines
    for line, height in INNER_HEIGHTS[name].items():
        assert lines.height(line) == pytest.approx(height, rel=0.01), line
    for line, ratio in INNER_RATIOS[name].items():
        assert lines.sideband_ratio(line) == pytest.approx(ratio, abs=2e-3), line
    for line, quoted in ISSUE_HEIGHTS[name].items():
        assert lines.height(line) == pytest.approx(quoted, rel=0.16), line


def test_the_load_zone_of_mcfadden_and_smith_predicts_sidebands_above_every_recording(families):
    """ε = 0.5: BPFI -/+ f_r at 0.823 of BPFI and -/+ 2 f_r at 0.429; the recordings' -/+ f_r ratios are
    0.059-0.423 (measured), all below, by 1.9-14 x: the load zone the recordings carry is not the usual one.
    Their -/+ 2 f_r ratios straddle it (0.067-0.433)."""
    predicted = load_zone_sideband_ratios(0.5, (1, 2))
    first = [families[n].lines.sideband_ratio((1, k)) for n in ("cwru-ir007", "cwru-ir021") for k in (-1, 1)]
    second = [families[n].lines.sideband_ratio((1, k)) for n in ("cwru-ir007", "cwru-ir021") for k in (-2, 2)]
    assert predicted[1] == pytest.approx(0.8225, abs=1e-4) and predicted[2] == pytest.approx(3 / 7, abs=1e-4)
    assert max(first) < predicted[1] / 1.9 and min(first) > predicted[1] / 15
    assert min(second) < predicted[2] < max(second) * 1.01


def test_the_inner_race_recordings_bpfi_is_below_pure_rolling_at_a_loaded_contact_angle(families, recordings):
    """BPFI / f_r (the file's rpm): IR007 5.3984, IR021 5.4044 (measured, held to 2e-4: the search grid's
    1e-4 step), 0.31 % and 0.20 % below the published 5.4152 (issue 19 quotes 5.400-5.421). Pure rolling,
    BPFI / f_r = (Z / 2)(1 + (d / D) cos α), puts them at α = 11.0 and 8.8 deg (held to 0.3 deg), beside the
    outer-race files' 6.9-9.9 deg (README, Measured data): the same loaded contact angle, not slip."""
    expected = {"cwru-ir007": (5.3984, 11.0), "cwru-ir021": (5.4044, 8.8)}
    for name, (ratio, angle_deg) in expected.items():
        found = families[name].searched_carrier_hz / recordings[name].shaft_speed_hz
        assert found == pytest.approx(ratio, abs=2e-4)
        cos_angle = (2.0 * found / GEOMETRY.ball_count - 1.0) / GAMMA_0
        assert math.degrees(math.acos(cos_angle)) == pytest.approx(angle_deg, abs=0.3)
        assert families[name].lines.family.kinematic_carrier_hz / recordings[name].shaft_speed_hz == pytest.approx(5.4152,
                                                                                                                    abs=1e-4)


def test_the_ball_recordings_carry_2_bsf_weakly_or_not_at_all(families):
    """2 BSF, 4 BSF, 6 BSF over the local median (measured): B007 1.1, 4.9, 0.7 and B021 8.6, 3.0, 1.2
    (held to 0.2: one decimal quoted, and heights this low move with the searched carrier's grid step).
    Noise alone reads about 2, up to 5, at a searched carrier (tests/test_families.py): B007 shows no
    2 BSF line, B021 a weak one (8.6 x, the only one above noise's 5); the inner race's BPFI stands at 180-220 x."""
    expected = {"cwru-b007": (1.1, 4.9, 0.7), "cwru-b021": (8.6, 3.0, 1.2)}
    for name, heights in expected.items():
        found = [families[name].lines.height((m, 0)) for m in (1, 2, 3)]
        assert found == pytest.approx(heights, abs=0.2)
    assert max(families["cwru-b007"].lines.height((m, 0)) for m in (1, 2, 3)) < 5.0


@dataclasses.dataclass(frozen=True)
class _LoadZoneSettings:
    epsilon: float = 0.5


BURST_HZ, BURST_DECAY_S, RATE_HZ = 3500.0, 3e-4, 24_000.0


def _load_zone_signal(case, settings, progress=None) -> Response:
    """McFadden and Smith's inner-race vibration on the case's kinematics: at every ball meeting
    t_n = n / BPFI a decaying 3.5 kHz burst scaled by q(θ) at the defect's angle θ = 2π f_r t_n."""
    family = case_family(case)
    t = np.arange(round(case.simulation.duration_s * RATE_HZ)) / RATE_HZ
    ax = np.zeros_like(t)
    for t_n in np.arange(0.0, t[-1], 1.0 / family.carrier_hz):
        load = float(load_distribution(np.array(2 * math.pi * family.modulation_hz * t_n), settings.epsilon))
        after = t >= t_n
        ax[after] += load * np.exp(-(t[after] - t_n) / BURST_DECAY_S) * np.sin(2 * math.pi * BURST_HZ * (t[after] - t_n))
    zero = np.zeros_like(t)
    return Response(t, zero, zero, zero, zero, ax, zero, case.name, "load-zone")


@pytest.fixture()
def load_zone_model():
    register(ModelEntry(name="load-zone", settings_type=_LoadZoneSettings, simulate=_load_zone_signal,
                        source_packages=(), supported_parts=("inner",)))
    yield ModelSpec("load-zone")
    unregister("load-zone")


def test_run_cwru_parts_reports_a_model_on_the_inner_race_and_its_refusal_of_a_ball(tmp_path, recordings, load_zone_model):
    """A stand-in model with McFadden and Smith's load zone on cwru-ir007, refusing cwru-b007 (its part): the
    report names the refusal per case and holds the goal row: the model's BPFI (kinematic, found by the same
    search within 1e-4) 0.31 % above the recording's (goal 0.5 %: met), its -/+ f_r ratios the load zone's
    0.8225 within 5 % (measured 0.845 and 0.800: the filtered burst's own envelope spectrum falls with
    frequency, +-2.7 % over +-f_r) against the recording's 0.082 / 0.059: factors 10.3 and 13.5 (goal 2: missed)."""
    written = run_cwru_parts(tmp_path, ([load_zone_model], ["a note"]), workers=1, names=("cwru-ir007", "cwru-b007"),
                             recordings={n: recordings[n] for n in ("cwru-ir007", "cwru-b007")})
    assert {p.name for p in written} >= {"cwru_parts.md", "cwru_parts.html", "cwru_parts.json",
                                         "cwru-parts-cwru-ir007.png", "cwru-parts-cwru-b007.png"}
    summary = json.loads((tmp_path / "cwru_parts.json").read_text())
    inner, ball = summary["cases"]
    assert ball["refused"]["load-zone"].startswith("defects[0].part: 'ball' is outside the allowed values ['inner']")
    assert summary["notes"] == ["radial only: a note",
                                "radial only: load-zone did not run on cwru-b007 (the reason per case below)"]
    model = inner["sources"]["load-zone"]
    assert model["searched_carrier_hz"] == pytest.approx(inner["kinematic_carrier_hz"], rel=1e-4)
    factors = {m["line"]: m for m in inner["metrics"] if m["metric"] == "sideband_ratio_factor"}
    for line, recording_ratio in (("BPFI - f_r", 0.082), ("BPFI + f_r", 0.059)):
        ours = factors[line]["value"] * factors[line]["reference_value"]
        assert ours == pytest.approx(0.8225, rel=0.05) and factors[line]["reference_value"] == pytest.approx(recording_ratio,
                                                                                                             abs=2e-3)
        assert not factors[line]["passed"]
    offset = next(m for m in inner["metrics"] if m["metric"] == "carrier_offset")
    assert offset["value"] == pytest.approx(0.0031, abs=2e-4) and offset["passed"]
    markdown = (tmp_path / "cwru_parts.md").read_text()
    assert "| radial only | cwru-ir007 | load-zone |" in markdown and "| no |" in markdown
    assert "not run: defects[0].part: 'ball'" in markdown


# issue 19's goal for the lumped model (measured; held to 3 digits, rel 1 %, so that the README's figures
# change only with the model): per set and case, BPFI's offset from the recording's and the factors of
# BPFI - 2 f_r, - f_r, + f_r, + 2 f_r over BPFI against the recording's ratios (goal 2)
LUMPED_GOAL = {
    "cwru-ir007": (0.00311, (1.32, 10.78, 14.10, 2.393)),
    "cwru-ir021": (0.00200, (11.25, 3.314, 1.902, 2.059)),
    "cwru-ir007-axial": (0.00080, (1.455, 8.194, 7.102, 1.076)),
    "cwru-ir021-axial": (-0.00030, (11.40, 2.918, 1.229, 1.072)),
}


@pytest.fixture(scope="module")
def lumped_parts(recordings):
    """The lumped model on the four cases in both sets (2-DOF as built, 3-DOF under the identified load state)."""
    from comparisons.studies.cwru import cwru_specs
    from comparisons.studies.cwru_parts import cross_check_parts

    specs = [ModelSpec("lumped")]
    return cross_check_parts(cwru_specs(specs), cwru_specs(specs, axial=True), workers=1, recordings=recordings)[0]


def test_the_lumped_model_meets_the_bpfi_goal_and_misses_the_sideband_goal_by_the_load_zone(lumped_parts):
    """Issue 19's goal for the lumped model on 0.5 s runs (the built-in cases) against the whole recordings.

    BPFI within 0.5 % of the recording's: met, +0.31 / +0.20 % as built (the pure-rolling BPFI at 0 deg, the
    recordings' sit at 11.0 and 8.8 deg), +0.08 / -0.03 % under the identified load state (9.4 deg); offsets
    held to 1e-4 (the search grid's step); under the load state the inner pits sit on the loaded inner track
    (cases.builtin_cwru_parts), where the lumped chord is the pit's full diameter, as it was centred on z = 0
    before the track was followed (so the figures did not change). The sideband ratios within 2 x: missed on every case, worst at
    -/+ f_r of IR007 (10.8 and 14.1 x as built, 8.2 and 7.1 x under the load state). Why: as built the model's
    load zone is the zero-clearance, radial-only one, ε = 0.5, and its -/+ f_r ratios at IR007 (0.884 / 0.837)
    sit on McFadden and Smith's 0.823 (within 8 %: measured +7.4 %, +1.7 %), far above the recording's
    0.082 / 0.059, as the issue says of the formula. Both fidelities put BPFI first, as the recordings do."""
    predicted = load_zone_sideband_ratios(0.5, (1,))[1]
    for result in (r for r in lumped_parts if r.part == "inner"):
        measured, model = result.families
        offset, factors = LUMPED_GOAL[result.case]
        assert model.searched_carrier_hz / measured.searched_carrier_hz - 1.0 == pytest.approx(offset, abs=1e-4)
        found = [next(m.value for m in result.metrics if m.metric == "sideband_ratio_factor" and m.line == label)
                 for label in ("BPFI - 2 f_r", "BPFI - f_r", "BPFI + f_r", "BPFI + 2 f_r")]
        assert found == pytest.approx(factors, rel=0.01), result.case
        assert max(found[1:3]) > 2.0  # the goal is missed at -/+ f_r on every case
        assert next(m for m in result.metrics if m.metric == "family_dominant_line").passed  # BPFI leads in both
    as_built = next(r for r in lumped_parts if r.case == "cwru-ir007").families[1].lines
    assert [as_built.sideband_ratio((1, k)) for k in (-1, 1)] == pytest.approx([predicted, predicted], rel=0.08)


def test_the_lumped_model_predicts_a_strong_2_bsf_line_where_the_ball_recordings_carry_little(lumped_parts):
    """The lumped model's ball cases put 2 BSF first in their family, at 73.9 x (B007) and 23.2 x (B021) the
    recordings' 2 BSF envelope line as built, 266 x and 81.8 x under the identified load state (measured,
    held rel 2 %): the model states what it predicts, the recordings (1.1 x and 8.6 x their local median)
    do not carry it strongly."""
    expected = {"cwru-b007": 73.9, "cwru-b021": 23.2, "cwru-b007-axial": 266.0, "cwru-b021-axial": 81.8}
    balls = {r.case: r.families for r in lumped_parts if r.part == "ball"}
    assert set(balls) == set(expected)
    for name, (measured, model) in balls.items():
        assert model.lines.amplitude((1, 0)) / measured.lines.amplitude((1, 0)) == pytest.approx(expected[name], rel=0.02)
        assert model.lines.family.lines[int(np.argmax(model.lines.amplitudes))] == (1, 0)


def test_the_load_state_inner_pits_sit_on_the_loaded_inner_track_and_the_ball_pits_on_the_equator():
    """Under the identified load state (cases.builtin_cwru_parts, its evidence there): each inner-race pit at
    z_p = -(r_i / r_o) 0.6878 mm = -0.6748 mm (the outer pits' α; rel 1e-12, arithmetic), 0.04 µm from the lumped
    model's inner track (lumped.part_deviation.inner_track_z_m; held at 0.1 µm against the pit's 89 µm radius), on
    the flank opposite the outer pits'; the ball pits unchanged (polar 90 deg, no axial offset); as built, centred."""
    from comparisons.studies.cwru_parts import load_state_part_case
    from lumped.part_deviation import inner_track_z_m

    outer_offset = builtin_case("cwru-or007-6-axial").defects[0].axial_offset_m
    for name in ("cwru-ir007", "cwru-ir021"):
        case = load_state_part_case(name)
        expected = -outer_offset * GEOMETRY.inner_groove_radius_m / GEOMETRY.outer_groove_radius_m
        assert case.defects[0].axial_offset_m == pytest.approx(expected, rel=1e-12)
        assert expected == pytest.approx(-0.6748e-3, abs=1e-7)
        assert abs(case.defects[0].axial_offset_m - inner_track_z_m(case)) < 1e-7
        assert builtin_case(name).defects[0].axial_offset_m == 0.0
    for name in ("cwru-b007", "cwru-b021"):
        pit = load_state_part_case(name).defects[0]
        assert pit.axial_offset_m == 0.0 and pit.polar_angle_rad == pytest.approx(math.pi / 2, abs=1e-15)


@pytest.mark.slow
def test_mesh3d_on_the_inner_race_agrees_with_the_lumped_model_as_built_and_under_the_load_state(recordings):
    """mesh3d (kinematic cage) on cwru-ir007, 0.5 s, as built, under the identified load state and with the pit
    centred under it (344 s on the shared machine).

    As built: every family metric against the lumped model passes (dominant line BPFI, signatures within 0.25,
    sideband ratios within 2 x, BPFI within 0.5 %), its sideband ratios within 0.06 of the lumped ones
    (measured 0.029 at most over the 12), and the goal against the recording as the lumped model's: BPFI
    +0.31 %, -/+ f_r factors 10.9 and 13.7 (rel 3 %). Under the load state (9.4 deg, the pit on the loaded inner
    track at -0.6748 mm) both fidelities meet it: every family metric of mesh3d against lumped 3-DOF passes
    (measured: signatures within 0.161, sideband factors 1.00-1.31), mesh3d's BPFI line 1.00 m/s² against lumped's
    5.20 (both held rel 5 %), BPFI +0.08 % of the recording's in both (goal 0.5 %: met; held to 1e-4, the search
    grid), mesh3d's factors at BPFI - 2 f_r, - f_r, + f_r, + 2 f_r 1.21, 6.25, 5.98, 1.12 (rel 3 %; goal 2: missed
    at -/+ f_r, as lumped's 8.19, 7.10). With the pit centred under the load state mesh3d's BPFI line is below 1e-3
    of its as-built 0.256 m/s² (measured 2.8e-4 of it, the run of the load state before its pit was moved; lumped:
    no deviation at all, tests/test_lumped_parts.py): the centred pit lies off the loaded inner contact in both."""
    from comparisons.agreement.families import family_agreement
    from comparisons.studies.cwru import cwru_specs
    from comparisons.studies.cwru_parts import LOAD_STATE, cross_check_parts, load_state_part_case, part_result

    specs = [ModelSpec("lumped"), ModelSpec("multibody")]
    results, _ = cross_check_parts(cwru_specs(specs), cwru_specs(specs, axial=True), workers=1, names=("cwru-ir007",),
                                   recordings=recordings)
    as_built, loaded = results
    assert not as_built.refused and not loaded.refused
    measured, lumped, mesh3d = as_built.families
    assert all(m.passed for m in family_agreement(as_built.case, lumped, mesh3d, 0.25))
    assert as_built.model_metrics and all(m.passed for m in as_built.model_metrics)  # the report's fidelity table
    ratios = [(lumped.lines.sideband_ratio(line), mesh3d.lines.sideband_ratio(line))
              for line in lumped.lines.family.lines if line[1]]
    assert max(abs(a - b) for a, b in ratios) < 0.06
    assert mesh3d.searched_carrier_hz / measured.searched_carrier_hz - 1.0 == pytest.approx(0.00311, abs=1e-4)
    factors = {m.line: m.value for m in as_built.metrics if m.source == mesh3d.name and m.metric == "sideband_ratio_factor"}
    assert [factors["BPFI - f_r"], factors["BPFI + f_r"]] == pytest.approx([10.9, 13.7], rel=0.03)
    measured_loaded, lumped_loaded, mesh3d_loaded = loaded.families
    assert loaded.model_metrics and all(m.passed for m in loaded.model_metrics)
    assert [lumped_loaded.lines.amplitude((1, 0)), mesh3d_loaded.lines.amplitude((1, 0))] == pytest.approx([5.20, 1.00],
                                                                                                           rel=0.05)
    for source in (lumped_loaded, mesh3d_loaded):
        assert source.searched_carrier_hz / measured_loaded.searched_carrier_hz - 1.0 == pytest.approx(0.0008, abs=1e-4)
    factors = [next(m.value for m in loaded.metrics if m.source == mesh3d_loaded.name and m.line == label
                    and m.metric == "sideband_ratio_factor")
               for label in ("BPFI - 2 f_r", "BPFI - f_r", "BPFI + f_r", "BPFI + 2 f_r")]
    assert factors == pytest.approx([1.21, 6.25, 5.98, 1.12], rel=0.03)
    case = load_state_part_case("cwru-ir007")
    centred = case.with_defects((dataclasses.replace(case.defects[0], axial_offset_m=0.0),))
    missed = part_result(centred, LOAD_STATE, cwru_specs([ModelSpec("multibody")], axial=True)[0],
                         recordings["cwru-ir007"], workers=1).families[1]
    assert missed.lines.amplitude((1, 0)) < 1e-3 * mesh3d.lines.amplitude((1, 0))


@pytest.mark.slow
def test_under_the_load_state_mesh3d_meets_the_first_sideband_goal_on_ir021_and_lumped_misses_it(recordings):
    """cwru-ir021 under the identified load state (the pit on the loaded inner track), lumped 3-DOF and mesh3d,
    0.5 s (2-3 min; 29 s with the runs cached). BPFI within 0.5 % of the recording's in both (measured -0.03 %
    lumped, -0.02 % mesh3d; held to 1e-4, the search grid). Factors at BPFI - 2 f_r, - f_r, + f_r, + 2 f_r
    (rel 3 %): mesh3d 7.86, 1.99, 1.09, 1.08 (goal 2: met at -/+ f_r and + 2 f_r, missed at - 2 f_r), lumped 11.4,
    2.92, 1.23, 1.07 (missed at - 2 f_r and - f_r). Between the fidelities every family metric passes but the
    signature at BPFI - f_r (measured 0.276 against the tolerance 0.25); BPFI 5.24 m/s² in mesh3d, 11.4 in lumped
    (rel 5 %)."""
    from comparisons.studies.cwru import cwru_specs
    from comparisons.studies.cwru_parts import LOAD_STATE, load_state_part_case, part_result

    specs = cwru_specs([ModelSpec("lumped"), ModelSpec("multibody")], axial=True)[0]
    result = part_result(load_state_part_case("cwru-ir021"), LOAD_STATE, specs, recordings["cwru-ir021"], workers=1)
    assert not result.refused
    measured, lumped, mesh3d = result.families
    expected = {lumped.name: (-0.0003, [11.4, 2.92, 1.23, 1.07], 11.4), mesh3d.name: (-0.0002, [7.86, 1.99, 1.09, 1.08],
                                                                                      5.24)}
    for source in (lumped, mesh3d):
        offset, factors, line = expected[source.name]
        assert source.searched_carrier_hz / measured.searched_carrier_hz - 1.0 == pytest.approx(offset, abs=1e-4)
        found = [next(m.value for m in result.metrics if m.source == source.name and m.line == label
                      and m.metric == "sideband_ratio_factor")
                 for label in ("BPFI - 2 f_r", "BPFI - f_r", "BPFI + f_r", "BPFI + 2 f_r")]
        assert found == pytest.approx(factors, rel=0.03), source.name
        assert source.lines.amplitude((1, 0)) == pytest.approx(line, rel=0.05)
    failed = [(m.metric, m.line) for m in result.model_metrics if not m.passed]
    assert failed == [("family_signature_difference", "BPFI - f_r")]
