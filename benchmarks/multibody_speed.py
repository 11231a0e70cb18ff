"""Speed of the multibody model (issues 4 and 10), medians and ratios from one run of this script.

    .venv/bin/python benchmarks/multibody_speed.py [--repeats 3] [--duration 0.5] [--only mesh3d|housing|parts] [--smoke]

0.5 s simulated of the 2-defect validation case on one core (Exudyn runs single-threaded; run
nothing else heavy meanwhile); every variant runs once untimed first (numba compilation, the
height-field cache), then the variants take turns ``--repeats`` times. Targets: ``mesh3d`` <= 30 s,
<= 2 x the spatial model's healthy
torus (``torus3d``, all C++, the same bodies and joints) and faster than ``planar``; with the axial
freedom (the same case under F_a = F_r, issue 17) <= 1.2 x ``mesh3d``; with the two notches on the
inner race instead (issue 19, ``multibody.inner_raceway``) <= 1.5 x ``mesh3d``; with a pit on ball 1 instead (issue 19,
``multibody.ball_surface``: reported beside ``mesh3d``); with the CWRU housing
(``cases.housing.cwru_housing``: the outer ring on the pedestal, issue 18) <= 2 x ``mesh3d``; planar's own
target is 60 s. The height field is built (not read from the cache) ``--repeats`` times: target
<= 10 s per case. The planar profile splits a run into the polyline contact (planar minus the
planar healthy torus) and the rest; ``per eval`` is the most segments one planar contact
evaluation of one ball visits. ``--only parts``: only ``mesh3d`` with the defects on the outer race,
the inner race and a ball (issue 19's two ratios, no height-field timing). ``--smoke``: 0.03 s simulated once
at 4 x the shaft speed (10 ball passes need only 0.023 s), no untimed run, the height field read from its cache (the CI
smoke test: the script runs to its end).
"""

from __future__ import annotations

import argparse
import dataclasses
import statistics
import time

from cases import Pit, builtin_case
from cases.housing import cwru_housing
from meshes.heightfield import HeightFieldSettings, ring_height_field
from multibody import MultibodySettings, simulate
from multibody.raceway import raceway_segments

SMOKE_SPEED_FACTOR = 4.0


def timed(variants: list, repeats: int) -> dict[str, tuple[float, dict]]:
    """Median wall time (s) and recorded settings of each variant; the variants take turns within
    each repeat, so a change in the machine's load affects them alike (the ratios are fair)."""
    walls: dict[str, list[float]] = {label: [] for label, _, _ in variants}
    recorded: dict[str, dict] = {}
    for _ in range(repeats):
        for label, run_case, settings in variants:
            response = simulate(run_case, settings)
            walls[label].append(response.wall_time_s)
            recorded[label] = response.settings
    return {label: (statistics.median(walls[label]), recorded[label]) for label in walls}


def height_field_seconds(case, repeats: int, use_cache: bool = False) -> float:
    walls = []
    for _ in range(repeats):
        started = time.perf_counter()
        ring_height_field(case, HeightFieldSettings(), use_cache=use_cache)
        walls.append(time.perf_counter() - started)
    return statistics.median(walls)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--duration", type=float, default=0.5, help="simulated seconds (s)")
    parser.add_argument("--only", choices=("all", "mesh3d", "housing", "parts"), default="all",
                        help="mesh3d: only mesh3d, torus3d and planar (default), for the issue-10 ratios; housing: "
                             "only mesh3d with and without the CWRU housing (issue 18); parts: only mesh3d with the "
                             "defects on the outer race, the inner race and a ball (issue 19)")
    parser.add_argument("--smoke", action="store_true", help="tiny size for the CI smoke test")
    arguments = parser.parse_args()
    if arguments.smoke:
        arguments.repeats, arguments.duration = 1, 0.03
    base = builtin_case("two-defects-20deg")
    if arguments.smoke:
        base = dataclasses.replace(base, operating=dataclasses.replace(
            base.operating, shaft_speed_rad_s=SMOKE_SPEED_FACTOR * base.operating.shaft_speed_rad_s))
    case = dataclasses.replace(base, simulation=dataclasses.replace(base.simulation, duration_s=arguments.duration,
                                                                   transient_s=0.005 if arguments.smoke else 0.05))
    healthy = dataclasses.replace(case, defects=(), name="healthy")
    axial = dataclasses.replace(case, operating=dataclasses.replace(case.operating, axial_load_n=case.operating.radial_load_n))
    housed = dataclasses.replace(case, housing=cwru_housing())
    variants = [
        ("mesh3d", case, MultibodySettings(outer="mesh3d")),
        ("mesh3d, CWRU housing", housed, MultibodySettings(outer="mesh3d")),
        ("torus3d (healthy, spatial, all C++)", healthy, MultibodySettings(outer="torus3d")),
        ("planar", case, MultibodySettings(outer="planar")),
    ]
    if arguments.only == "housing":
        variants = variants[:2]
    elif not arguments.smoke:  # (its height field, sized for the contact angle, is not cached in CI)
        variants.insert(1, ("mesh3d, F_a = F_r (ring z free)", axial, MultibodySettings(outer="mesh3d")))
        inner = dataclasses.replace(case, defects=tuple(dataclasses.replace(d, part="inner") for d in case.defects))
        variants.insert(1, ("mesh3d, the notches on the inner race", inner, MultibodySettings(outer="mesh3d")))
        ball = case.with_defects((Pit(0.0, 0.1778e-3, 0.2794e-3, part="ball", ball_index=1),))  # CWRU B007's pit
        variants.insert(1, ("mesh3d, a pit on ball 1 (no notch)", ball, MultibodySettings(outer="mesh3d")))
    if arguments.only == "parts":
        variants = [variant for variant in variants if variant[0] == "mesh3d" or "pit" in variant[0] or "inner" in variant[0]]
    if arguments.only == "all":
        variants += [
            ("planar, 1 discontinuous iteration", case, MultibodySettings(outer="planar", discontinuous_iterations=1)),
            ("planar, dt 1e-5", case, MultibodySettings(outer="planar", target_time_step_s=1e-5)),
            ("torus (healthy, planar, no segments)", healthy, MultibodySettings(outer="torus")),
        ]
    print(f"multibody speed: {arguments.duration:g} s simulated of {case.name}, median of {arguments.repeats}, one core")
    print(f"{'variant':38s} {'wall s':>8s} {'s / 0.1 s':>10s} {'Newton it/step':>15s} {'segments':>9s} {'per eval':>9s}")
    for _, run_case, settings in [] if arguments.smoke else variants:  # compile and cache outside the timing
        simulate(dataclasses.replace(run_case, simulation=dataclasses.replace(run_case.simulation, duration_s=0.15,
                                                                              transient_s=0.04)), settings)
    results = {}
    for (label, run_case, settings), (wall, recorded) in zip(variants, timed(variants, arguments.repeats).values()):
        steps = round(arguments.duration / recorded["time_step_s"])
        per_eval = "-"
        if settings.outer == "planar":
            segments = raceway_segments(run_case.geometry, run_case.defects, settings.segment_m, settings.arc_count)
            per_eval = f"{segments.slots_needed(settings.contact_margin_rad) * segments.segments_per_arc}"
        results[label] = wall
        print(f"{label:38s} {wall:8.1f} {wall / arguments.duration * 0.1:10.2f} "
              f"{recorded['newton_iterations'] / steps:15.1f} {recorded['segment_count']:9d} {per_eval:>9s}", flush=True)
    mesh = results["mesh3d"]
    if arguments.only != "parts":
        print(f"mesh3d with the CWRU housing / mesh3d = {results['mesh3d, CWRU housing'] / mesh:.2f} (issue 18 target <= 2)")
    if arguments.only == "housing":
        return
    if arguments.only != "parts":
        torus3d, planar = results["torus3d (healthy, spatial, all C++)"], results["planar"]
        print(f"mesh3d / torus3d = {mesh / torus3d:.2f} (target <= 2, goal 1.5); mesh3d / planar = {mesh / planar:.2f} "
              f"(target < 1); mesh3d {mesh:.1f} s (target <= 30 s per {arguments.duration:g} s)")
    if not arguments.smoke:
        if arguments.only != "parts":
            print(f"mesh3d with the axial freedom (F_a = F_r: every ball loaded, the inner contact multibody.inner_contact) / "
                  f"mesh3d = {results['mesh3d, F_a = F_r (ring z free)'] / mesh:.2f} (issue 17 target <= 1.2)")
        print(f"mesh3d with the notches on the inner race (multibody.inner_raceway) / mesh3d with them on the outer = "
              f"{results['mesh3d, the notches on the inner race'] / mesh:.2f} (issue 19 target <= 1.5)")
        print(f"mesh3d with a pit on ball 1 instead (multibody.ball_surface; both races' field contacts) / mesh3d with "
              f"the notches on the outer race = {results['mesh3d, a pit on ball 1 (no notch)'] / mesh:.2f}")
    if arguments.only == "parts":
        return
    how = "read from the cache (smoke)" if arguments.smoke else "built without the cache"
    print(f"height field of {case.name}, {how}: {height_field_seconds(case, arguments.repeats, arguments.smoke):.1f} s "
          f"(median, target <= 10 s)")
    if arguments.only == "all":
        torus = results["torus (healthy, planar, no segments)"]
        print(f"profile of planar: polyline contact {planar - torus:.1f} s ({(planar - torus) / planar:.0%}), "
              f"rest of the model and solver {torus:.1f} s ({torus / planar:.0%}); "
              f"second discontinuous iteration {planar - results['planar, 1 discontinuous iteration']:.1f} s")


if __name__ == "__main__":
    main()
