"""lumped (issue 19): inner-race and ball defects. Their drop against closed forms and a brute-force placement of
the rigid bodies, the schedule against the kinematics, and the run's lines at m BPFI + k f_r and 2 n BSF + k FTF.
Runs in about 4 s of CPU (CI; 10 s of wall time on the shared machine at load 8)."""

import dataclasses
import math

import numpy as np
import pytest

from cases import builtin_case
from cases.errors import CaseError
from cases.kinematics import line_family_hz
from lumped import LumpedSettings, simulate
from lumped.defect_table import defect_table, edge_drop_m, geometric_deviation_m, moving_deviation_m
from lumped.part_deviation import CONCAVE, CONVEX, model_shapes
from lumped.schedule import edge_crossing_times_s
from lumped.simulate import ball_schedule

INNER = builtin_case("cwru-ir021")
BALL = builtin_case("cwru-b021")
GEOMETRY = INNER.geometry
R_I, R_O, r = GEOMETRY.inner_raceway_radius_m, GEOMETRY.outer_raceway_radius_m, GEOMETRY.ball_radius_m


def sag(radius: float, half_width: float) -> float:
    """ρ - sqrt(ρ² - b²): the chord sag of eqs 9-10."""
    return radius - math.sqrt(radius**2 - half_width**2)


def only(shapes):
    (shape,) = shapes
    return shape


def deviation(shape, phase: float) -> float:
    return moving_deviation_m(defect_table([shape]), 0, phase)


def test_inner_race_max_deviation_is_the_convex_chord_drop():
    """λ_max = C_dr + C_di on the convex inner raceway (the outer's C_dr - C_do with the raceway's sag reversed),
    spanned by arcsin(b / R_i); the asymptotic law at an edge is C_dr exactly (R_i (1 - cos ΔΦ/2) = C_di)."""
    half = INNER.defects[0].path_half_width_m(0.0)
    expected = sag(r, half) + sag(R_I, half)
    shape = only(model_shapes(INNER, "asymptotic"))
    assert shape.half_span_rad == pytest.approx(math.asin(half / R_I), rel=1e-15)
    assert shape.max_deviation_m == pytest.approx(expected, rel=1e-14)  # rounding of two sags of 1e-6 m
    assert deviation(shape, 0.0) == pytest.approx(expected, rel=1e-14)
    assert deviation(shape, shape.half_span_rad) == pytest.approx(sag(r, half), rel=1e-13)  # measured 2.6e-14
    assert only(model_shapes(INNER, "literal")) == shape  # eqs 18-19 print R_i: on the inner race the same law
    rectangular = only(model_shapes(INNER, "rectangular"))
    assert deviation(rectangular, 0.99 * shape.half_span_rad) == pytest.approx(expected, rel=1e-14)
    geometric = only(model_shapes(INNER, "geometric"))
    assert deviation(geometric, 0.0) == pytest.approx(expected, rel=1e-13)  # measured 3.6e-14 (rounding)
    assert deviation(geometric, shape.half_span_rad) == pytest.approx(0.0, abs=1e-18)


def test_ball_defect_max_deviations_are_the_chord_drops_on_each_race():
    """Facing the concave outer race C_dr - C_do, the convex inner race C_dr + C_di, spanned by arcsin(b / r)."""
    half = BALL.defects[0].path_half_width_m(0.0)
    outer, inner = model_shapes(BALL, "asymptotic")
    assert outer.max_deviation_m == pytest.approx(sag(r, half) - sag(R_O, half), rel=1e-14)
    assert inner.max_deviation_m == pytest.approx(sag(r, half) + sag(R_I, half), rel=1e-14)
    assert outer.half_span_rad == pytest.approx(math.asin(half / r), rel=1e-15)
    # the asymptotic law on the ball's own radius: C_dr - C_dr - C_do < 0 at the outer edge, floored at 0
    assert deviation(outer, 0.999 * outer.half_span_rad) == 0.0
    assert deviation(inner, inner.half_span_rad) == pytest.approx(sag(R_I, half), rel=3e-13)  # measured 7.4e-14


def clear_of(points: np.ndarray, centre: np.ndarray, radius: float) -> bool:
    return bool(np.min(np.linalg.norm(points - centre, axis=1)) >= radius)


def notched_circle(radius: float, half_span: float, depth: float, inward: bool) -> np.ndarray:
    """Points of a circle (radius ``radius`` about the origin) with a notch at angle 0: its arc outside ±half_span,
    radial walls and a bottom ``depth`` inside (``inward``: towards the centre, a convex part) or outside it."""
    outside = np.concatenate([np.linspace(-0.3, -half_span, 20000), np.linspace(half_span, 0.3, 20000)])
    bottom_radius = radius - depth if inward else radius + depth
    walls = [np.c_[np.linspace(radius, bottom_radius, 2000) * math.cos(e), np.linspace(radius, bottom_radius, 2000)
                   * math.sin(e)] for e in (-half_span, half_span)]
    bottom = np.linspace(-half_span, half_span, 4000)
    return np.vstack([np.c_[radius * np.cos(outside), radius * np.sin(outside)], *walls,
                      np.c_[bottom_radius * np.cos(bottom), bottom_radius * np.sin(bottom)]])


def brute_force_inner_race_drop_m(shape, phase: float) -> float:
    """Lower a ball of radius r along angle ``phase`` onto the notched convex raceway until it touches it."""
    points = notched_circle(R_I, shape.half_span_rad, shape.depth_m, inward=True)
    direction = np.array([math.cos(phase), math.sin(phase)])
    low, high = R_I - shape.depth_m + r - 1e-9, R_I + r  # touching at low, clear at high (over the notch)
    for _ in range(60):
        middle = 0.5 * (low + high)
        low, high = (low, middle) if clear_of(points, middle * direction, r) else (middle, high)
    return R_I + r - high


@pytest.mark.parametrize("fraction", [-0.95, -0.5, 0.0, 0.3, 0.8, 0.999])
def test_geometric_inner_race_drop_matches_brute_force_placement(fraction):
    # The nearest material points are the edges, sampled exactly, and the bisection ends at 2e-22 m: measured at
    # most 3.5e-18 m apart (one rounding of the 0.02 m radii) on drops up to 11.3 µm; held to 2e-17 m.
    shape = only(model_shapes(INNER, "geometric"))
    phase = fraction * shape.half_span_rad
    assert deviation(shape, phase) == pytest.approx(brute_force_inner_race_drop_m(shape, phase), abs=2e-17)


def brute_force_ball_drop_m(shape, phase: float, race_radius: float, concave: bool) -> float:
    """Move a ball with a pit at ``phase`` from its contact normal (+y) towards the race until it touches it."""
    points = notched_circle(r, shape.half_span_rad, shape.depth_m, inward=True)
    turn = 0.5 * math.pi + phase  # the pit's centre at angle phase from +y
    points = points @ np.array([[math.cos(turn), math.sin(turn)], [-math.sin(turn), math.cos(turn)]])

    def fits(drop: float) -> bool:
        if concave:  # the outer race around the ball, its centre behind it
            return bool(np.max(np.linalg.norm(points - [0.0, -(race_radius - r + drop)], axis=1)) <= race_radius)
        return clear_of(points, np.array([0.0, race_radius + r - drop]), race_radius)

    low, high = 0.0, shape.depth_m + 1e-9
    for _ in range(60):
        middle = 0.5 * (low + high)
        low, high = (middle, high) if fits(middle) else (low, middle)
    return low


@pytest.mark.parametrize("race", ["outer", "inner"])
@pytest.mark.parametrize("fraction", [-0.7, 0.0, 0.4, 0.95])
def test_geometric_ball_defect_drop_matches_brute_force_placement(race, fraction):
    # As above (edges sampled exactly): measured at most 6.5e-18 m apart on drops up to 11.3 µm; held to 2e-17 m.
    outer, inner = model_shapes(BALL, "geometric")
    shape, radius, concave = (outer, R_O, True) if race == "outer" else (inner, R_I, False)
    phase = fraction * shape.half_span_rad
    assert deviation(shape, phase) == pytest.approx(brute_force_ball_drop_m(shape, phase, radius, concave), abs=2e-17)


@pytest.mark.parametrize("fraction", [0.0, 0.4, 0.9])
def test_edge_drop_on_a_concave_defect_is_the_outer_race_geometric_law(fraction):
    """edge_drop_m with the outer race (concave) carrying the notch against the ball is the outer-race law."""
    shape = model_shapes(builtin_case("single-defect"), "geometric")[0]
    half, depth = shape.half_span_rad, 1.0  # deep: the edges decide
    offset = fraction * half
    outer_law = geometric_deviation_m(math.cos(offset + half), math.cos(offset - half), R_O, r, depth)
    drops = [edge_drop_m(offset - edge, R_O, CONCAVE, r, CONVEX) for edge in (-half, half)]
    assert min(drops) == pytest.approx(outer_law, abs=1e-17)  # two algebraic forms of one drop: measured 3.3e-18 m


def in_span(phases: np.ndarray, half_span: float) -> np.ndarray:
    return np.abs((phases + math.pi) % (2 * math.pi) - math.pi) < half_span


@pytest.mark.parametrize("name", ["cwru-ir021", "cwru-b021"])
def test_schedule_lands_on_every_edge_crossing_of_the_kinematics(name):
    """Inner race: ball j is in the defect where θ_j(t) - θ_d - ω_i t lies in ±ΔΦ_i/2; ball defect: where its
    azimuth ψ_0 - ω_b t faces a race within ±arcsin(b/r). Sampled every 1e-7 s over 0.05 s, every change of
    membership lies within one sample of a scheduled time and every scheduled time has one."""
    case = builtin_case(name)
    shapes = model_shapes(case, "asymptotic")
    duration, step = 0.05, 1e-7
    times = np.arange(0.0, duration, step)
    omega_c, omega_i = case.cage_speed_rad_s, case.operating.shaft_speed_rad_s
    if name == "cwru-ir021":
        angles = 2 * math.pi * np.arange(9)[:, None] / 9 + omega_c * times[None, :]
        inside = in_span(angles - case.defects[0].angle_rad - omega_i * times[None, :], shapes[0].half_span_rad)
    else:
        ratio = GEOMETRY.ball_diameter_m / GEOMETRY.pitch_diameter_m  # α = 0
        spin = 2 * math.pi * case.operating.shaft_speed_hz / (2 * ratio) * (1 - ratio**2)  # 2π BSF (Harris), about -z
        azimuth = case.defects[0].angle_rad - spin * times
        inside = np.vstack([in_span(azimuth - contact, shapes[0].half_span_rad) for contact in (0.0, math.pi)])
    changes = times[1:][np.any(inside[:, 1:] != inside[:, :-1], axis=0)]
    scheduled = edge_crossing_times_s(shapes, 9, omega_c, 0.0, duration)
    scheduled = scheduled[scheduled < times[-1]]
    assert len(changes) == len(scheduled) > 10
    assert np.max(np.abs(changes - scheduled)) <= step


def peak_frequencies_hz(signal: np.ndarray, rate_hz: float, expected_hz: dict) -> dict:
    """The peak near each expected line: Hann window, 8 x zero padding, the largest bin within 1 Hz, refined by a
    parabola through the log magnitudes of it and its neighbours."""
    signal = signal - signal.mean()
    padded = 8 * len(signal)
    spectrum = np.abs(np.fft.rfft(signal * np.hanning(len(signal)), padded))
    bin_hz = rate_hz / padded
    found = {}
    for key, line_hz in expected_hz.items():
        index = int(round(line_hz / bin_hz))
        window = np.arange(index - int(1.0 / bin_hz), index + int(1.0 / bin_hz) + 1)
        peak = window[np.argmax(spectrum[window])]
        low, mid, high = np.log(spectrum[peak - 1:peak + 2])
        found[key] = (peak + 0.5 * (low - high) / (low - 2 * mid + high)) * bin_hz
    return found


@pytest.mark.parametrize("name", ["cwru-ir021", "cwru-b021"])
def test_lines_sit_at_the_part_s_family(name):
    """The x acceleration's lines at m BPFI + k f_r (inner race) or 2 n BSF + k FTF (ball), m, n = 1..3,
    k = -2..2, against ``cases.kinematics.line_family_hz``. 2 s after a 0.1 s transient: 0.5 Hz bins (Hann main
    lobe ±1 Hz), the lines 30 Hz (f_r) or 12 Hz (FTF) apart. The issue's 5e-4 (0.05 %) is 0.05 Hz at the lowest
    line (102 Hz), a tenth of a bin: the parabola through the log magnitudes of the 8 x padded spectrum finds an
    isolated Hann line's centre to far better than that, and the peaks are measured within 1.2e-6 (inner race)
    and 2.3e-5 (ball: ±2 FTF, biased by their neighbours 12 Hz away) of the lines; held to 5e-6 and 1e-4 (about
    4 x the measured), inside the issue's 5e-4."""
    case = builtin_case(name)
    case = dataclasses.replace(case, simulation=dataclasses.replace(case.simulation, duration_s=2.1))
    response = simulate(case)
    steady = response.t_s >= case.simulation.transient_s
    family = line_family_hz(case.defects[0].part, case.geometry, case.operating.shaft_speed_hz, (1, 2, 3),
                            (-2, -1, 0, 1, 2), case.contact_angle_rad)
    found = peak_frequencies_hz(response.ax_m_s2[steady], response.sampling_rate_hz, family)
    for key, line_hz in family.items():
        assert found[key] == pytest.approx(line_hz, rel=5e-6 if name == "cwru-ir021" else 1e-4), key


@pytest.mark.parametrize("name", ["cwru-ir021", "cwru-b021"])
def test_the_3dof_variant_without_axial_load_is_the_2dof_model(name):
    """The parts ride the same kernel branch in both variants: z stays 0 and x, y agree to 6.4e-15 (inner race)
    and 1.0e-14 (ball) of their largest value (measured, 0.2 s; cwru-ir007 3.4e-14); held to 5e-14."""
    case = builtin_case(name)
    case = dataclasses.replace(case, simulation=dataclasses.replace(case.simulation, duration_s=0.2))
    planar = simulate(case)
    spatial = simulate(case, LumpedSettings(degrees_of_freedom=3))
    for a, b in ((planar.x_m, spatial.x_m), (planar.y_m, spatial.y_m)):
        np.testing.assert_allclose(b, a, rtol=0.0, atol=5e-14 * np.max(np.abs(a)))


def test_with_random_slip_every_inner_race_crossing_of_the_slipped_balls_is_a_breakpoint():
    """Random slip (``cases.slip``): ball j sits at ω_c t + (the interval's angle) + θ_1 in each interval between
    breakpoints. Sampled every 1e-7 s over 0.05 s with those angles, every change of any ball's membership of the
    inner-race defect lies within one sample of a breakpoint (none missed), and the run takes the schedule."""
    case = dataclasses.replace(INNER, operating=dataclasses.replace(INNER.operating, slip_jitter=0.05),
                               simulation=dataclasses.replace(INNER.simulation, duration_s=0.12, transient_s=0.01))
    shape = only(model_shapes(case, "asymptotic"))
    breakpoints, angles = ball_schedule(case, [shape])
    times = np.arange(0.0, 0.05, 1e-7)
    rows = angles[np.searchsorted(breakpoints, times, side="right")]  # each sample's interval
    phases = (rows + case.cage_speed_rad_s * times[:, None] - case.defects[0].angle_rad
              - case.operating.shaft_speed_rad_s * times[:, None])
    inside = in_span(phases, shape.half_span_rad)
    changes = times[1:][np.any(inside[1:] != inside[:-1], axis=1)]
    nearest = np.min(np.abs(changes[:, None] - breakpoints[None, :]), axis=1)
    assert len(changes) > 10 and np.max(nearest) <= 1e-7
    assert np.all(np.isfinite(simulate(case).x_m))


def unloaded_in_the_middle_of_each_span(case, phases: np.ndarray, ball: int, half_span: float):
    """(ball's loads where its phase lies in the central half of the span, the healthy bearing's loads there)."""
    settings = LumpedSettings(ball_forces=True)
    run, healthy = simulate(case, settings), simulate(case.with_defects(()), settings)
    middle = in_span(phases, 0.5 * half_span) & (run.t_s > case.simulation.transient_s)
    return run.ball_force_n[middle, ball], healthy.ball_force_n[middle, ball]


def test_a_ball_defect_unloads_its_own_ball_where_it_faces_either_race():
    """cwru-b021's pit moved to ball 3: where its azimuth -ω_b t lies within half the span of 0 (outer race) or π
    (inner race), λ >= λ_max - r (1 - cos(ΔΦ/4)) = 5.2 µm (outer), 9.0 µm (inner), above the deflections here
    (3.6 µm would carry 60 N; the healthy ball 3 carries at most 20 N there), so ball 3 carries nothing there,
    while the healthy bearing's ball 3 is loaded at many of those samples (0.3 s). With the pit on ball 2 instead,
    ball 3 is loaded at 104 of them (measured): the test sees which ball carries the defect."""
    case = BALL.with_defects((dataclasses.replace(BALL.defects[0], ball_index=3),))
    case = dataclasses.replace(case, simulation=dataclasses.replace(case.simulation, duration_s=0.3))
    outer, _ = model_shapes(case, "asymptotic")
    ratio = GEOMETRY.ball_diameter_m / GEOMETRY.pitch_diameter_m
    spin = 2 * math.pi * case.operating.shaft_speed_hz / (2 * ratio) * (1 - ratio**2)  # 2π BSF (Harris)
    times = np.arange(int(round(0.3 * case.simulation.sampling_rate_hz)) + 1) / case.simulation.sampling_rate_hz
    for contact in (0.0, math.pi):
        loads, healthy = unloaded_in_the_middle_of_each_span(case, -spin * times - contact, 2, outer.half_span_rad)
        assert np.all(loads == 0.0) and np.sum(healthy > 5.0) >= 20, contact


def test_an_inner_race_defect_unloads_each_ball_that_meets_it():
    """cwru-ir021: where ball j's θ_j - θ_d - ω_i t lies within half the span, λ >= C_dr + C_di - R_i (1 -
    cos(ΔΦ/4)) = 10.7 µm, so the ball carries nothing, while the healthy bearing's ball is loaded at many of those
    samples (0.3 s, every ball)."""
    case = dataclasses.replace(INNER, simulation=dataclasses.replace(INNER.simulation, duration_s=0.3))
    shape = only(model_shapes(case, "asymptotic"))
    times = np.arange(int(round(0.3 * case.simulation.sampling_rate_hz)) + 1) / case.simulation.sampling_rate_hz
    loaded = 0
    for ball in range(9):
        phases = 2 * math.pi * ball / 9 + (case.cage_speed_rad_s - case.operating.shaft_speed_rad_s) * times
        loads, healthy = unloaded_in_the_middle_of_each_span(case, phases, ball, shape.half_span_rad)
        assert np.all(loads == 0.0), ball
        loaded += np.sum(healthy > 5.0)
    assert loaded >= 50


def loaded_inner_case(offset_m: float | None = None):
    """cwru-ir007 under the identified load state (cases.builtin_cwru_parts: the pit on the loaded inner track), or
    with the pit at ``offset_m`` across the groove."""
    from cases.builtin import CWRU_LOAD_STATE, CWRU_PIT_DEPTH_M, cwru_case
    from cases.builtin_cwru_parts import CWRU_PART_RECORDINGS, load_state_part_case

    spec = CWRU_PART_RECORDINGS[0]
    loaded = cwru_case("ir007-axial", 1e-4, 6, spec.file_speed_rpm, load_state=CWRU_LOAD_STATE.for_case("cwru-or007-6"))
    case = load_state_part_case(spec, loaded, CWRU_PIT_DEPTH_M)
    return case if offset_m is None else case.with_defects((dataclasses.replace(case.defects[0], axial_offset_m=offset_m),))


def test_under_an_axial_load_the_inner_track_is_the_inner_contact_of_the_line_of_centres():
    """Independent geometry of the load state (cases.load_state: the inner ring at (x, y, z_i)): for every loaded
    ball the line of centres n from the outer groove's curvature centre (z = 0) to the inner one's (at z_i), the ball
    centre r_o - r along it and the inner contact r short of the ball centre on -n; in the inner ring's frame its z
    is -r_i sin α_j, -0.6744 to -0.6768 mm (measured). inner_track_z_m (one track, at the load-weighted α) lies
    within 2.5 µm of each (measured 1.9 µm at most: α_j spans 9.397-9.434 deg), against the pit's 89 µm radius, and on
    the opposite side of the groove from the outer contacts' +r_o sin α (lumped.deviation.contact_track_z_m)."""
    from lumped.deviation import contact_track_z_m
    from lumped.part_deviation import inner_track_z_m

    case = loaded_inner_case()
    state, geometry = case.load_state, case.geometry
    r_o, r_i = geometry.outer_groove_radius_m, geometry.inner_groove_radius_m
    distance_a = r_o + r_i - 2 * r
    contacts = []
    for angle, load in zip(state.ball_angle_rad, state.ball_load_n):
        if load <= 0.0:
            continue
        radial = state.x_m * math.cos(angle) + state.y_m * math.sin(angle)
        between = np.array([distance_a - case.radial_clearance_m + radial, state.z_m])  # (radial, axial)
        normal = between / np.linalg.norm(between)
        ball_centre = (r_o - r) * normal  # from the outer centre
        contacts.append((ball_centre - r * normal)[1] - state.z_m)  # inner contact, the inner ring's frame
    track = inner_track_z_m(case)
    assert -0.68e-3 < min(contacts) and max(contacts) < -0.67e-3
    assert max(abs(np.array(contacts) - track)) < 2.5e-6
    assert contact_track_z_m(builtin_case("cwru-or007-6-axial"), builtin_case("cwru-or007-6-axial").defects[0]) > 0.0
    assert inner_track_z_m(INNER) == 0.0  # no axial load: the groove's centre plane


def test_under_an_axial_load_a_centred_inner_pit_is_missed_and_one_on_the_track_is_met():
    """cwru-ir007 under the load state: the pit on the loaded inner track (z_p = -0.6748 mm, 0.04 µm from the
    track) spans arcsin(b / R_i) with b its full radius (rel 1e-6: the 0.04 µm offset), λ_max the C_dr + C_di of
    its diameter; centred (z = 0, 0.675 mm off the track, its edge 0.59 mm from it) it gets a zero span and no
    deviation. Without an axial load the same off-centre pit is refused, naming the key."""
    on_track, centred = loaded_inner_case(), loaded_inner_case(0.0)
    radius = on_track.defects[0].half_width_m
    shape = only(model_shapes(on_track, "asymptotic"))
    assert shape.half_span_rad == pytest.approx(math.asin(radius / R_I), rel=1e-6)
    assert shape.max_deviation_m == pytest.approx(sag(r, radius) + sag(R_I, radius), rel=1e-6)
    missed = only(model_shapes(centred, "asymptotic"))
    assert missed.half_span_rad == 0.0 and missed.max_deviation_m == 0.0
    radial = dataclasses.replace(on_track, operating=dataclasses.replace(on_track.operating, axial_load_n=0.0))
    with pytest.raises(CaseError, match=r"defects\[0\]\.axial_offset_mm: -0\.674"):
        model_shapes(radial, "asymptotic")


def test_3dof_run_with_a_centred_inner_pit_under_axial_load_is_the_healthy_bearing():
    """0.11 s, 3-DOF (0.2 s of CPU): the centred pit's zero span touches no ball, so x equals the healthy bearing's
    within 1e-8 of its largest value (measured 1.3e-9: not bit for bit, as the schedule still lands on the zero
    span's crossings, which moves RK4's steps; 8 x margin); the pit on the track moves x by more than 1 % of it
    (measured 3.6 %)."""
    settings = LumpedSettings(degrees_of_freedom=3)
    short = dataclasses.replace(loaded_inner_case().simulation, duration_s=0.11, transient_s=0.01)
    on_track, centred = (dataclasses.replace(c, simulation=short) for c in (loaded_inner_case(), loaded_inner_case(0.0)))
    healthy = simulate(on_track.with_defects(()), settings)
    scale = np.max(np.abs(healthy.x_m))
    np.testing.assert_allclose(simulate(centred, settings).x_m, healthy.x_m, rtol=0.0, atol=1e-8 * scale)
    assert np.max(np.abs(simulate(on_track, settings).x_m - healthy.x_m)) > 0.01 * scale


@pytest.mark.parametrize("alpha_deg", [0.0, 9.41, 20.0])
def test_bsf_is_pure_rolling_at_both_contacts_about_an_axis_perpendicular_to_the_line_of_contact(alpha_deg):
    """Rigid-body kinematics in the cage frame (ball centre at R_m on x, contacts at ±r n, n = (cos α, 0, sin α)):
    the outer ring turns at -ω_c, the inner at ω_i - ω_c. About the axis a ⊥ n (a = (-sin α, 0, cos α), tilted by α)
    the rate that rolls without slip on the outer contact also rolls on the inner one (residual < 1e-12 of the
    speed) and is 2π BSF, the spin the ball defect follows (lumped.part_deviation.ball_spin_speed_rad_s; rel 1e-12,
    rounding), so both contacts stay on the equator about the spin axis. About z instead the rate would be 1/cos α
    larger (1.36 % at 9.41 deg): not the BSF of the kinematics."""
    from lumped.part_deviation import ball_spin_speed_rad_s

    alpha = math.radians(alpha_deg)
    geometry = dataclasses.replace(GEOMETRY, contact_angle_rad=alpha)
    case = dataclasses.replace(INNER, geometry=geometry)
    omega_c, omega_i = case.cage_speed_rad_s, case.operating.shaft_speed_rad_s
    pitch, normal = 0.5 * GEOMETRY.pitch_diameter_m, np.array([math.cos(alpha), 0.0, math.sin(alpha)])
    axis = np.array([-math.sin(alpha), 0.0, math.cos(alpha)])
    centre, z = np.array([pitch, 0.0, 0.0]), np.array([0.0, 0.0, 1.0])
    outer_velocity = np.cross(-omega_c * z, centre + r * normal)
    rate = outer_velocity[1] / np.cross(axis, r * normal)[1]  # Ω along a from the outer contact's no-slip
    inner_slip = np.cross(rate * axis, -r * normal) - np.cross((omega_i - omega_c) * z, centre - r * normal)
    assert np.max(np.abs(inner_slip)) < 1e-12 * np.linalg.norm(outer_velocity)
    assert abs(rate) == pytest.approx(ball_spin_speed_rad_s(case), rel=1e-12)
    about_z = outer_velocity[1] / np.cross(z, r * normal)[1]
    assert abs(about_z) == pytest.approx(abs(rate) / math.cos(alpha), rel=1e-12)


def test_the_outer_race_helpers_refuse_or_dispatch_other_parts():
    """lumped.deviation.deviation_shapes builds outer-race shapes only: an inner or ball defect is a CaseError naming
    defects[i].part. lumped.deviation_at dispatches an inner-race defect (at t = 0, its centre at θ_d): λ at the
    centre is λ_max (rel 1e-14) and 0 outside the span; it refuses a ball defect naming the key."""
    from lumped import deviation_at
    from lumped.deviation import deviation_shapes

    for case in (INNER, BALL):
        with pytest.raises(CaseError, match=rf"defects\[0\]\.part: '{case.defects[0].part}' is outside"):
            deviation_shapes(case)
    shape = only(model_shapes(INNER, "asymptotic"))
    centre = INNER.defects[0].angle_rad
    found = deviation_at(INNER, np.array([centre, centre + 1.5 * shape.half_span_rad]))
    assert found[0] == pytest.approx(shape.max_deviation_m, rel=1e-14) and found[1] == 0.0
    with pytest.raises(CaseError, match=r"defects\[0\]\.part: 'ball' is outside"):
        deviation_at(BALL, np.array([0.0]))
