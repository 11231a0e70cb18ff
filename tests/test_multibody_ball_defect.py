"""mesh3d with a ball defect (issue 19): the pit as a depth map of the ball's own surface in its body frame
(``multibody.ball_surface``), checked against the meshed ball; its healthy limit; a press test of the pitted
ball's rigid drop against the closed form; the ball's spin against the kinematics; the pit met when the
kinematics says, under short step and grid halving; (slow) the envelope's lines at 2 n BSF + k FTF, and under
step and grid halving. CI part about 12-25 s on the shared machine (numba compilation, two 0.01 s runs, three
0.014 s runs, the coarse field and the twice finer one)."""

import dataclasses
import math

import numpy as np
import pytest
from test_multibody_inner_race_runs import envelope_lines  # tests/ is on sys.path (pytest's rootdir-less test dir)

import multibody.assembly
import multibody.inner_field
import multibody.spatial
from cases import builtin_case
from cases.kinematics import ball_spin_frequency_hz, cage_frequency_hz, line_family_hz
from meshes.heightfield import HeightField
from meshes.solids import build_ball
from multibody import MultibodySettings
from multibody.ball_surface import ball_pit_table, depth_map_m, global_pits
from multibody.engine import exudyn as exu
from multibody.inner_field import inner_ring_law
from multibody.inner_raceway import connector_force_n, inner_contact_law, pitted_connector_force_n
from multibody.outer_contact import OuterContactLaw, single_ball_force_n
from multibody.solver import solve
from multibody.spatial import build_spatial_model, outer_contact_law

CASE = builtin_case("cwru-b007")  # the 0.1778 mm, 0.2794 mm deep pit on ball 1's equator, facing out at t = 0
COARSE = MultibodySettings(height_field_step_m=1e-5)  # CI: 10 µm around keeps the field's build to seconds
GEOMETRY = CASE.geometry
PIT = CASE.defects[0]


def _outermost_m(mesh, direction: np.ndarray) -> float:
    """Distance (m) from the ball's centre (the origin) of the outermost crossing of the ray along ``direction``
    with the mesh's triangles (the ray-plane parameter of each triangle its barycentric coordinates accept)."""
    corner, first, second = mesh.triangles[:, 0], mesh.triangles[:, 1], mesh.triangles[:, 2]
    normal = np.cross(first - corner, second - corner)
    facing = normal @ direction
    valid = np.abs(facing) > 1e-30
    distance = np.einsum("ij,ij->i", normal[valid], corner[valid]) / facing[valid]
    point = distance[:, None] * direction
    inside = np.ones(distance.size, dtype=bool)
    for a, b in ((corner, first), (first, second), (second, corner)):  # the point on the inner side of every edge
        share = np.einsum("ij,ij->i", np.cross(b[valid] - a[valid], point - a[valid]), normal[valid])
        inside &= share >= -1e-9 * np.einsum("ij,ij->i", normal[valid], normal[valid])  # its barycentric share
    return float(np.max(distance[inside & (distance > 0.0)]))


def test_the_depth_map_is_the_meshed_ball_s_pit():
    """The exact-shape depth map (a cap of angular radius β = arcsin(b / r), depth d') against the ball of
    ``meshes.solids`` with the pit cut in, ray cast from the ball's centre to its outermost surface, the depth
    taken below the intact meshed ball (their facets' own sag, up to 3 µm, cancels): on the pit's axis within 1e-6
    of d' (measured 7e-11 below the intact mesh); the cap's rim, found by bisection at four azimuths around the
    axis, within 0.8 % of β (measured -0.36 %: the cutter's polygon inscribed in its circle); inside the cap the
    depth within 3e-6 of d' (measured up to 2.0e-6: the pit bottom's facets against the intact ball's), outside
    (1.03, 1.5, 3 β) within 1e-9 of 0 (measured 1.5e-10)."""
    row = ball_pit_table(CASE)[0]
    mesh = build_ball(GEOMETRY, (PIT,), ball_angle_rad=0.0)  # ball 1 at θ = 0: its body frame is the case's at t = 0
    healthy = build_ball(GEOMETRY)
    axis = row[2:5]
    radius = GEOMETRY.ball_radius_m

    def depth_m(direction: np.ndarray) -> float:  # below the intact meshed ball's surface (its facets' own sag aside)
        return _outermost_m(healthy, direction) - _outermost_m(mesh, direction)

    assert radius - _outermost_m(mesh, axis) == pytest.approx(PIT.depth_m, abs=1e-6)
    beta = math.asin(PIT.half_width_m / radius)
    side = np.cross(axis, [0.0, 0.0, 1.0])
    side /= np.linalg.norm(side)
    other = np.cross(axis, side)
    for azimuth in np.arange(4) * 0.5 * math.pi + 0.3:
        turn = math.cos(azimuth) * side + math.sin(azimuth) * other

        def direction(angle: float, turn: np.ndarray = turn) -> np.ndarray:
            return math.cos(angle) * axis + math.sin(angle) * turn

        low, high = 0.5 * beta, 1.5 * beta  # inside, outside the cap
        for _ in range(30):
            middle = 0.5 * (low + high)
            inside = depth_m(direction(middle)) > 0.5 * PIT.depth_m
            low, high = (middle, high) if inside else (low, middle)
        assert 0.5 * (low + high) == pytest.approx(beta, rel=8e-3)
        for angle in np.array([0.0, 0.5, 0.97, 1.03, 1.5, 3.0]) * beta:
            mapped = depth_map_m(row, direction(angle)[None, :])[0]
            assert depth_m(direction(angle)) == pytest.approx(mapped, abs=3e-6 if angle < beta else 1e-9), angle


def _zero_field(centre_radius_m: float, groove_m: float, raceway_m: float, across_step_m: float) -> HeightField:
    """An intact groove as a field of zeros 0.2 mm either side of its centre, ``across_step_m`` between rows (m)."""
    rows = 2 * round(0.2e-3 / across_step_m) + 1
    columns = 1000
    return HeightField(np.zeros((rows, columns)), np.full((rows, columns), np.nan), 2.0 * math.pi / columns,
                       -0.5 * (rows - 1) * across_step_m / groove_m, across_step_m / groove_m, centre_radius_m, groove_m,
                       raceway_m, 1e-12, "zero")


def _pressed_force(race: str):
    """(groove radius r_g (m), groove-centre circle R_c (m), the pit's side s = ±1 (its axis s e_x), force(δ, pit)
    (N) on the ball at (R_c + s (r_g - r + δ), 0, 0) against that race's intact groove, rows 0.5 µm apart, cells
    on every row, the rigid footprint)."""
    radius, spacing = GEOMETRY.ball_radius_m, 0.5e-6
    if race == "outer":
        groove = GEOMETRY.outer_groove_radius_m
        circle = GEOMETRY.outer_raceway_radius_m - groove
        law = OuterContactLaw(_zero_field(circle, groove, GEOMETRY.outer_raceway_radius_m, spacing), radius,
                              CASE.outer_constant_n_m15, 10e-6, 1.0, 0.0, spacing)
        return groove, circle, 1.0, lambda centre, pit: single_ball_force_n(law, centre, pit=pit)
    inner = inner_contact_law(CASE, 0.0)
    field = _zero_field(inner.centre_radius_m, inner.groove_radius_m, GEOMETRY.inner_raceway_radius_m, spacing)
    law = dataclasses.replace(inner, field=field, across_spacing_m=spacing)
    return law.groove_radius_m, law.centre_radius_m, -1.0, lambda centre, pit: pitted_connector_force_n(
        law.parameters, law.grid_m, law.step_fraction, law.rough_prefix, np.asarray(centre, dtype=float), np.zeros(3),
        0.0, pit)


@pytest.mark.parametrize("race", ["outer", "inner"])
def test_the_pitted_ball_drops_onto_its_rim_across_the_groove(race):
    """Press test: the ball pressed into the race's intact groove by δ along its radius, its pit facing the race.
    The rigid ball first touches where its rim is lowest: across the groove, whose radius r_g nearly conforms,
    not along it. In the meridian plane the rim point r (cos β, ±sin β) reaches the groove circle when
    δ = C(r) - C(r_g), C(ρ) = ρ - sqrt(ρ² - b²) (the lumped model's relative sag, eqs 8-10, with the groove's
    radius in place of R_o or R_i: the round pit is narrower than the contact across); checked independently by
    placing the rim's points around the whole circle against the exact torus. The model's onset (the least δ
    with a force above 1e-12 N; below it the inner law's bracket is round-off, measured 2.9e-19 N at 0.9 of the
    drop, the outer's exactly 0) lies between that drop and the drop at the next row outside the rim, about
    1 + 2 Δy / b = 1.011 of it: held to [1, 1.012] (measured 1.0021 outer, 1.0021 inner); a centred pit carries
    no sideways force (1e-12 N held, measured 1.4e-14 N outer, 8.7e-20 N inner). The drop is 0.056 µm (outer),
    0.038 µm (inner), against the planar C(r) - C(R_o) = 0.83 µm (C(r) + C(R_i) = 1.25 µm) of the rolling
    direction that the lumped model's ball-defect law uses."""
    radius, half = GEOMETRY.ball_radius_m, PIT.half_width_m
    groove, circle, side, force_n = _pressed_force(race)
    drop = (radius - math.sqrt(radius**2 - half**2)) - (groove - math.sqrt(groove**2 - half**2))
    # independent: the rim's points around the circle against the exact torus, the least δ that makes one touch
    beta = math.asin(half / radius)
    phi = np.linspace(0.0, 2.0 * math.pi, 3601)
    rim = radius * np.column_stack((np.full_like(phi, side * math.cos(beta)), math.sin(beta) * np.cos(phi),
                                    math.sin(beta) * np.sin(phi)))  # from the ball's centre, axis s e_x

    def centre(delta: float) -> list[float]:
        return [circle + side * (groove - radius + delta), 0.0, 0.0]

    def touching(delta: float) -> bool:
        points = rim + centre(delta)
        distance = np.hypot(np.hypot(points[:, 0], points[:, 1]) - circle, points[:, 2])
        return bool(np.any(distance >= groove))

    low, high = 0.0, 5.0 * drop
    for _ in range(60):
        low, high = (low, 0.5 * (low + high)) if touching(0.5 * (low + high)) else (0.5 * (low + high), high)
    assert high == pytest.approx(drop, rel=1e-9)  # the rim's lowest points are the across ones (bisection to 4e-18)
    pit = ball_pit_table(CASE)[0]
    pit[2:5] = [side, 0.0, 0.0]
    low, high = 0.0, 5.0 * drop
    for _ in range(50):
        middle = 0.5 * (low + high)
        low, high = (low, middle) if np.max(np.abs(force_n(centre(middle), pit))) > 1e-12 else (middle, high)
    assert 1.0 <= high / drop <= 1.012
    assert np.max(np.abs(force_n(centre(3.0 * drop), pit)[1:])) < 1e-12
    assert np.max(np.abs(force_n(centre(0.5 * drop), np.zeros(5)))) > 1e-3  # the intact ball touches long before


def test_a_pit_facing_away_from_every_contact_gives_today_s_forces_bit_for_bit(monkeypatch):
    """The pit on ball 1's spin axis (polar angle 0: it never meets a race) against the case without it, both
    with the contacts a ball defect takes (the outer cells, the inner ring's exact torus contact over its
    intact field; the inner contact's own healthy limit against Exudyn's sphere-torus is
    tests/test_multibody_inner_race_runs.py's): a 0.01 s run (500 steps) gives the same ring motion and ball
    forces to the last bit, and both contact laws the same force at any ball position (the kernels take
    today's branches when no pit is within reach)."""
    polar = dataclasses.replace(PIT, polar_angle_rad=0.0)
    pitted, intact = CASE.with_defects((polar,)), CASE.with_defects(())
    runs = [solve(build_spatial_model(pitted, COARSE), duration_s=0.01)]
    for module in (multibody.assembly, multibody.spatial, multibody.inner_field):
        monkeypatch.setattr(module, "has_ball_defects", lambda case_: True)
    runs.append(solve(build_spatial_model(intact, COARSE), duration_s=0.01))
    assert np.array_equal(runs[0].ring_position_m, runs[1].ring_position_m)
    assert np.array_equal(runs[0].ball_force_n, runs[1].ball_force_n)
    law = outer_contact_law(pitted, COARSE)
    row = ball_pit_table(pitted)[0]
    for x in np.linspace(-1e-6, 4e-6, 6):
        centre = [law.field.groove_centre_radius_m + law.field.groove_radius_m - GEOMETRY.ball_radius_m + x, 0.0, 0.0]
        assert np.array_equal(single_ball_force_n(law, centre, pit=row), single_ball_force_n(law, centre))
    inner = inner_ring_law(pitted, COARSE)
    for x in np.linspace(-1e-6, 4e-6, 6):
        centre = np.array([inner.centre_radius_m - inner.groove_radius_m + GEOMETRY.ball_radius_m - x, 0.0, 0.0])
        arguments = (inner.parameters, inner.grid_m, inner.step_fraction, inner.rough_prefix, centre, np.zeros(3), 0.0)
        assert np.array_equal(pitted_connector_force_n(*arguments, row), connector_force_n(*arguments))


def test_the_ball_spins_as_the_kinematics_prescribe():
    """With the kinematic cage nothing turns a ball about its centre, so the pit's axis turns at the pure-rolling
    spin: after 0.01 s ball 1's rotation about z is 2π (FTF - BSF) t of ``cases.kinematics`` within 1e-12
    (measured 2.0e-15), its tilts below 1e-12 rad (measured 0), and the pit's axis is the kinematic one
    (azimuth ψ_0 - 2π BSF t from the ball's outward radial) within 1e-12 (measured 6.6e-15)."""
    model = build_spatial_model(CASE, COARSE)
    solution = solve(model, duration_s=0.01)
    t = float(solution.t_s[-1])
    coordinates = np.asarray(model.mbs.GetNodeOutput(model.ball_nodes[0], exu.OutputVariableType.Coordinates))
    f_r = CASE.operating.shaft_speed_hz
    bsf = ball_spin_frequency_hz(GEOMETRY, f_r, CASE.contact_angle_rad)
    ftf = cage_frequency_hz(GEOMETRY, f_r, CASE.contact_angle_rad)
    assert coordinates[5] == pytest.approx(2.0 * math.pi * (ftf - bsf) * t, rel=1e-12)
    assert np.max(np.abs(coordinates[3:5])) < 1e-12
    axis = global_pits(ball_pit_table(CASE), np.concatenate([coordinates, np.zeros(6 * (GEOMETRY.ball_count - 1))]))[0, 2:5]
    cage, spin = 2.0 * math.pi * ftf * t, PIT.angle_rad - 2.0 * math.pi * bsf * t
    expected = [math.cos(cage + spin), math.sin(cage + spin), 0.0]  # on the equator, e_r turned by ψ towards e_θ
    np.testing.assert_allclose(axis, expected, atol=1e-12)


def _meetings(settings: MultibodySettings) -> list[tuple[int, float, float]]:
    """The pit turned to face the outer race at t_0 = 5 ms (ψ_0 = 2π BSF t_0) and the inner race half a spin later,
    t_1 = t_0 + 1 / (2 BSF), ball 1 loaded at both: for each, the step of ball 1's least inner contact force within
    ±0.8 ms less the meeting step, that force over the mean of its values 0.8 ms either side, and the force (N)."""
    bsf = ball_spin_frequency_hz(GEOMETRY, CASE.operating.shaft_speed_hz, CASE.contact_angle_rad)
    meeting = 5e-3
    case = CASE.with_defects((dataclasses.replace(PIT, angle_rad=2.0 * math.pi * bsf * meeting),))
    model = build_spatial_model(case, settings)
    force = solve(model, duration_s=meeting + 0.5 / bsf + 0.002).ball_force_n[:, 0]
    found = []
    for time in (meeting, meeting + 0.5 / bsf):
        step, reach = round(time / model.time_step_s), round(0.8e-3 / model.time_step_s)
        least = int(np.argmin(force[step - reach:step + reach + 1])) + step - reach
        found.append((least - step, force[least] / (0.5 * (force[step - reach] + force[step + reach])), force[least]))
    return found


def test_the_ball_meets_each_race_when_the_kinematics_says():
    """``_meetings`` on the coarse field: ball 1's least inner contact force within 2 steps of each meeting (measured
    0 steps), below 0.9 of its values 0.8 ms either side (measured 0.84 and 0.82; against the same run with the pit
    on the spin axis, 0.85 and 0.83 at the meeting step itself: the contact loses the pit's area, 0.51-0.72 of the
    intact force at 0.5-2 µm on the press test's outer ring). Short step and grid halving (CI; the envelope's are
    the slow test's): halving the time step (1e-5 s) or a grid twice as fine (5 µm around, 193 rows, 7.5 µm
    cells) keeps both least forces at the meeting step and moves each least force and its ratio by < 1 % (measured
    at most 6.5e-4 for the step, 2.2e-3 for the grid: about 4.5 x the larger). Three 0.014 s runs: 2.4 s with
    the fields cached, about 14 s building them."""
    reference = _meetings(COARSE)
    for offset, ratio, _ in reference:
        assert abs(offset) <= 2
        assert ratio < 0.9
    for settings in (dataclasses.replace(COARSE, target_time_step_s=1e-5),
                     dataclasses.replace(COARSE, height_field_step_m=5e-6, height_field_across_points=193,
                                         across_slice_m=7.5e-6)):
        for (offset, ratio, least), (_, ratio_0, least_0) in zip(_meetings(settings), reference):
            assert offset == 0
            assert ratio == pytest.approx(ratio_0, rel=1e-2)
            assert least == pytest.approx(least_0, rel=1e-2)


@pytest.mark.slow
def test_the_envelope_lines_sit_at_2n_bsf_plus_k_ftf():
    """cwru-b007, 1.05 s (1 s after the transient; the coarse field): the envelope's lines at 2 n BSF + k FTF,
    n = 1..3, k = -2..2, within 1e-4 of ``cases.kinematics.line_family_hz`` (about 5 x the measured, inside the
    issue's 0.05 %): measured at most 2.1e-5 (the ±FTF sidebands, biased by their neighbours 12 Hz away; the
    carriers 2 n BSF within 8e-7). About 80 s to simulate (8 steps retried at half steps) and 2 min for the
    Fourier sums on the shared machine."""
    case = dataclasses.replace(CASE, simulation=dataclasses.replace(CASE.simulation, duration_s=1.05, transient_s=0.05))
    family = line_family_hz("ball", GEOMETRY, CASE.operating.shaft_speed_hz, (1, 2, 3), (-2, -1, 0, 1, 2),
                            CASE.contact_angle_rad)
    found = envelope_lines(case, COARSE, family)
    for key, line_hz in family.items():
        assert found[key][0] == pytest.approx(line_hz, rel=1e-4), key


@pytest.mark.slow
def test_the_envelope_lines_hold_under_step_and_grid_halving():
    """cwru-b007, 0.45 s (0.4 s after the transient), the coarse field's settings as the reference: the envelope's
    lines 2 n BSF + k FTF, n = 1..3, k = -2..2. Halving the time step (1e-5 s) raises all fifteen amplitudes alike
    by 2.6-3.9 % (held 8 %, as the inner race's 3.3-3.7 %: the envelope's peaks resolved better) and moves each
    sideband's ratio to its carrier 2 n BSF by < 0.33 % (held 1 %); the grid twice as fine (5 µm around, 193 rows
    across, 7.5 µm cells: the pit's cap read on cells half as large) lowers them by 1.0-1.3 % (held 3 %), the
    ratios by < 0.27 % (held 1 %). In all three runs the carriers 2 n BSF sit within 5e-5 of
    ``cases.kinematics.line_family_hz`` (measured at most 7.4e-6; the ±FTF sidebands, biased by their neighbours
    12 Hz away in a 0.4 s window, within 1.2e-4, are the 1.05 s test's). Three runs, 160 s in all on the shared
    machine."""
    case = dataclasses.replace(CASE, simulation=dataclasses.replace(CASE.simulation, duration_s=0.45, transient_s=0.05))
    family = line_family_hz("ball", GEOMETRY, CASE.operating.shaft_speed_hz, (1, 2, 3), (-2, -1, 0, 1, 2),
                            CASE.contact_angle_rad)
    reference = envelope_lines(case, COARSE, family)
    variants = ((dataclasses.replace(COARSE, target_time_step_s=1e-5), 0.08),
                (dataclasses.replace(COARSE, height_field_step_m=5e-6, height_field_across_points=193,
                                     across_slice_m=7.5e-6), 0.03))
    for lines, tolerance in [(reference, 0.0)] + [(envelope_lines(case, settings, family), tolerance)
                                                  for settings, tolerance in variants]:
        for n in (1, 2, 3):
            assert lines[(n, 0)][0] == pytest.approx(family[(n, 0)], rel=5e-5), n
            for k in (-2, -1, 0, 1, 2):
                assert lines[(n, k)][1] == pytest.approx(reference[(n, k)][1], rel=tolerance), (tolerance, n, k)
                ratio = lines[(n, k)][1] / lines[(n, 0)][1]
                assert ratio == pytest.approx(reference[(n, k)][1] / reference[(n, 0)][1], rel=1e-2), (tolerance, n, k)
