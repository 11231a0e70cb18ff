"""Speed of the multibody model (issue 4), printed as a table with a profile of where the time goes.

    .venv/bin/python benchmarks/multibody_speed.py [--repeats 3] [--duration 0.5]

0.5 s simulated of the 2-defect validation case on one core (target <= 60 s wall, goal 30 s),
median over the repeats. The profile splits a run into the polyline contact (planar minus the
same bearing with the outer raceway as one Hertz torus per ball, which has no segments), the rest
of the model, and the Newton iterations per step; ``per eval`` is the most segments one contact
evaluation of one ball visits (its slots x the segments of an arc), against the whole polyline.
``mesh3d`` is refused (it fails the Hertz press test, see ``multibody.band_contact``) and is
listed as such; the prototype's measured cost is in the README.
"""

from __future__ import annotations

import argparse
import dataclasses
import statistics

from cases import builtin_case
from multibody import MultibodySettings, simulate
from multibody.raceway import raceway_segments


def timed(case, settings: MultibodySettings, repeats: int) -> tuple[float, dict]:
    walls, last = [], None
    for _ in range(repeats):
        last = simulate(case, settings)
        walls.append(last.wall_time_s)
    return statistics.median(walls), last.settings


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--duration", type=float, default=0.5, help="simulated seconds (s)")
    arguments = parser.parse_args()
    base = builtin_case("two-defects-20deg")
    case = dataclasses.replace(base, simulation=dataclasses.replace(base.simulation, duration_s=arguments.duration,
                                                                   transient_s=0.05))
    healthy = dataclasses.replace(case, defects=(), name="healthy")
    variants = [
        ("planar (default)", case, MultibodySettings()),
        ("planar, 1 discontinuous iteration", case, MultibodySettings(discontinuous_iterations=1)),
        ("planar, 5 um segments", case, MultibodySettings(segment_m=5e-6)),
        ("planar, dt 1e-5", case, MultibodySettings(target_time_step_s=1e-5)),
        ("torus outer (healthy, no segments)", healthy, MultibodySettings(outer="torus")),
    ]
    print(f"multibody speed: {arguments.duration:g} s simulated of {case.name}, median of {arguments.repeats}, one core")
    print(f"{'variant':38s} {'wall s':>8s} {'s / 0.1 s':>10s} {'Newton it/step':>15s} {'segments':>9s} {'per eval':>9s}")
    results = {}
    for label, run_case, settings in variants:
        wall, recorded = timed(run_case, settings, arguments.repeats)
        steps = round(arguments.duration / recorded["time_step_s"])
        per_eval = "-"
        if settings.outer == "planar":
            segments = raceway_segments(run_case.geometry, run_case.defects, settings.segment_m, settings.arc_count)
            assert len(segments.segments_m) == recorded["segment_count"]
            per_eval = f"{segments.slots_needed(settings.contact_margin_rad) * segments.segments_per_arc}"
        results[label] = wall
        print(f"{label:38s} {wall:8.1f} {wall / arguments.duration * 0.1:10.2f} "
              f"{recorded['newton_iterations'] / steps:15.1f} {recorded['segment_count']:9d} {per_eval:>9s}")
    print(f"{'mesh3d':38s} {'not available: fails the press test (README)':>53s}")
    planar, torus = results["planar (default)"], results["torus outer (healthy, no segments)"]
    print(f"profile of the default: polyline contact {planar - torus:.1f} s ({(planar - torus) / planar:.0%}), "
          f"rest of the model and solver {torus:.1f} s ({torus / planar:.0%}); "
          f"second discontinuous iteration {planar - results['planar, 1 discontinuous iteration']:.1f} s")


if __name__ == "__main__":
    main()
