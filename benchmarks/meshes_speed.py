"""Benchmark of meshes/ (issues 3, 11): the 6205 with three defects, solids + profile + band,
then a ring with pits and partial-width notches.

Run: python benchmarks/meshes_speed.py [--runs N] [--smoke]. Prints the median wall time of each build
over N runs (target: solids + profile + band <= 15 s) and the figures the issues ask for:
triangle counts, band shape and deviation from the torus, profile-vs-section agreement,
each notch measured back from the ring, the profile and the band, and each pit and partial
notch measured back from its ring (angle within 0.02 deg; along, across and depth within 2 %).
``--smoke``: one run, the fine-chord ring at 1 um chords (the CI smoke test: the script runs to its end).
"""

from __future__ import annotations

import argparse
import math
import statistics
import time
from collections.abc import Callable
from typing import Any

import numpy as np

from cases import builtin_case
from cases.defects import Notch, Pit
from meshes import (
    build_bearing,
    build_outer_ring,
    distance_to_polyline,
    measure_defect,
    measure_mesh_notches,
    measure_profile_notches,
    outer_raceway_band,
    outer_raceway_profile,
    polyline_distance_m,
    raceway_loop,
)

CASE_NAME = "three-defects-13.33deg"
FINE_CHORD_TOLERANCE_M = 0.08e-6
SMOKE_CHORD_TOLERANCE_M = 1e-6
SHAPED_DEFECTS = (  # the CWRU pits (0.007 and 0.021 in across, 0.011 in deep) and partial notches
    Pit(math.radians(90.0), 0.1778e-3, 0.2794e-3),
    Pit(math.radians(180.0), 0.5334e-3, 0.2794e-3),
    Pit(math.radians(270.0), 0.5334e-3, 0.2794e-3, axial_offset_m=1.0e-3),
    Notch(math.radians(0.0), 0.2e-3, 0.1e-3, axial_width_m=1.0e-3),
    Notch(math.radians(45.0), 0.2e-3, 0.1e-3, axial_width_m=2.0e-3, axial_offset_m=-1.5e-3),
)
SHAPED_REFERENCE_RAD = math.radians(315.0)


def _median_time(build: Callable[[], Any], runs: int) -> tuple[float, Any]:
    times, result = [], None
    for _ in range(runs):
        start = time.perf_counter()
        result = build()
        times.append(time.perf_counter() - start)
    return statistics.median(times), result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--smoke", action="store_true", help="tiny size for the CI smoke test")
    arguments = parser.parse_args()
    runs = 1 if arguments.smoke else arguments.runs
    fine_chord_m = SMOKE_CHORD_TOLERANCE_M if arguments.smoke else FINE_CHORD_TOLERANCE_M
    case = builtin_case(CASE_NAME)
    g, defects = case.geometry, case.defects

    t_solids, solids = _median_time(lambda: build_bearing(g, defects, case.simulation.first_ball_angle_rad), runs)
    t_profile, profile = _median_time(lambda: outer_raceway_profile(g, defects), runs)
    t_band, band = _median_time(lambda: outer_raceway_band(g, defects), runs)
    total = t_solids + t_profile + t_band
    print(f"case {CASE_NAME}: {len(defects)} defects, median of {runs} runs")
    print(f"  solids  {t_solids:7.3f} s   profile {t_profile:7.3f} s   band {t_band:7.3f} s")
    print(f"  total   {total:7.3f} s   (target <= 15 s: {'met' if total <= 15.0 else 'MISSED'})")

    print("solids (triangles, volume mm^3):")
    for name, mesh in solids.parts().items():
        print(f"  {name:<11} {len(mesh.faces):>8}   {mesh.volume * 1e9:10.3f}")

    lengths = profile.segment_lengths_m
    print(f"profile: {len(profile.points_m)} nodes, segments {lengths.min() * 1e6:.4f}-{lengths.max() * 1e6:.4f} um "
          f"(nominal {profile.segment_m * 1e6:g} um)")

    q = band.quality
    print(f"band: {q.count} triangles ({band.rows} rows x {band.columns} columns), half-width "
          f"{band.half_width_m * 1e3:.4f} mm, edges {q.min_edge_m * 1e6:.2f}-{q.max_edge_m * 1e6:.2f} um")
    print(f"  max edge ratio {q.max_edge_ratio:.3f}, min angle {q.min_angle_deg:.2f} deg, min area {q.min_area_m2:.3g} m^2")
    print(f"  deviation from the ideal torus: max {band.torus_deviation_max_m * 1e9:.2f} nm, "
          f"rms {band.torus_deviation_rms_m * 1e9:.2f} nm")

    loop = raceway_loop(solids.outer_ring)
    corners = profile.points_m[profile.notch_corners.ravel()]
    corner_gap = np.linalg.norm(loop[None] - corners[:, None], axis=2).min(axis=1).max()
    start = time.perf_counter()
    fine = raceway_loop(build_outer_ring(g, defects, chord_tolerance_m=fine_chord_m))
    t_fine = time.perf_counter() - start
    print("profile vs z = 0 section of the outer ring:")
    print(f"  default ring: section vertices to profile max {distance_to_polyline(loop, profile.points_m).max() * 1e9:.2f} nm, "
          f"notch corners {corner_gap * 1e9:.2f} nm, profile to section max "
          f"{distance_to_polyline(profile.points_m, loop).max() * 1e9:.1f} nm (the 1 um facet chords)")
    print(f"  ring with {fine_chord_m * 1e6:g} um chords (built in {t_fine:.2f} s): symmetric distance "
          f"{polyline_distance_m(fine, profile.points_m) * 1e9:.2f} nm")

    print("notches measured back (angle deg / width mm / depth mm; errors vs spec):")
    sources = {
        "ring": measure_mesh_notches(solids.outer_ring),
        "profile": measure_profile_notches(profile),
        "band": measure_mesh_notches(band.mesh),
    }
    for index, defect in enumerate(defects):
        print(f"  defect {index}: spec {defect.angle_deg:9.4f} / {defect.width_m * 1e3:.4f} / {defect.depth_m * 1e3:.4f}")
        for name, notches in sources.items():
            n = min(notches, key=lambda m: abs(math.remainder(m.angle_rad - defect.angle_rad, 2 * math.pi)))
            d_angle = math.degrees(math.remainder(n.angle_rad - defect.angle_rad, 2 * math.pi))
            print(f"    {name:<8} {n.angle_deg:9.4f} / {n.width_m * 1e3:.4f} / {n.depth_m * 1e3:.4f}   "
                  f"({d_angle:+.1e} deg, {100 * (n.width_m / defect.width_m - 1):+.1e} %, "
                  f"{100 * (n.depth_m / defect.depth_m - 1):+.1e} %)")

    _shaped(g, runs)


def _shaped(geometry, runs: int) -> None:
    """Pits and partial-width notches: build time, and each measured back from the ring."""
    t_ring, ring = _median_time(lambda: build_outer_ring(geometry, SHAPED_DEFECTS), runs)
    print(f"ring with {len(SHAPED_DEFECTS)} pits / partial notches: {t_ring:.3f} s, {len(ring.faces)} triangles, "
          f"watertight {ring.is_watertight}")
    print("  measured back (errors: angle deg, along %, across %, centre z um, depth %):")
    for index, defect in enumerate(SHAPED_DEFECTS):
        m = measure_defect(ring, defect, SHAPED_REFERENCE_RAD, index)
        low, high = m.axial_extent_m
        spec_low, spec_high = defect.axial_extent_m
        print(f"    {defect.label():<78} {math.degrees(math.remainder(m.angle_rad - defect.angle_rad, 2 * math.pi)):+.1e}  "
              f"{100 * (m.along_m / (2 * defect.half_width_m) - 1):+.1e}  "
              f"{100 * ((high - low) / (spec_high - spec_low) - 1):+.1e}  "
              f"{(0.5 * (low + high) - defect.axial_offset_m) * 1e6:+.1e}  {100 * (m.depth_m / defect.depth_m - 1):+.1e}")


if __name__ == "__main__":
    main()
