"""The notched outer raceway as a height field over the nominal groove torus, read off the mesh.

Frame of ``cases`` (metres, radians; z the bearing axis, z = 0 the ball-centre plane). The
nominal outer groove is the torus of groove radius r_g about the groove-centre circle of radius
R_c = R_o - r_g. A point of it is (θ, ψ): θ the angle around the ring (from +x, positive in the
direction of cage rotation, counterclockwise seen from +z) and ψ the angle across the groove seen
from the groove centre (0 at the raceway bottom in z = 0, positive toward +z), at
ρ = R_c + r_g cos ψ, z = r_g sin ψ. The field holds the deviation of the ring's surface from that
torus along the torus normal, d(θ, ψ) = t - r_g with t the distance from the groove-centre circle
to the surface along the ray (cos ψ cos θ, cos ψ sin θ, sin ψ): **positive = material removed**
(the surface lies outward of the nominal torus, as in a notch, d = d' on a notch bottom).

The surface is the notched triangle band of ``meshes.outer_raceway_band`` (the ring's rolling
surface across the contact width) or, for defects the band cannot draw (pits, partial-width
notches), the solid ring's rolling surface ``meshes.ring_rolling_surface``, sampled by ray casting
(``meshes.raycast``), so the defect geometry comes from the mesh itself. The flat facets lie up to
``facet_tolerance_m`` inside the torus (chord sag, ~13 nm for the band's 20 um edges, the chord
tolerance for the ring); deviations within that tolerance are set to 0, since a mesh cannot
resolve them. A field is built once per (geometry, defects, settings) and cached on
disk as ``<key>.npz``, the key a hash of those and of the source of the modules that build it.

The inner ring's field (``part = "inner"``, issue 19) is the same over the inner groove torus in the
inner ring's own frame at t = 0: groove-centre circle R_c = R_i + r_g, the raceway at
ρ = R_c - r_g cos ψ, the rays inward (-cos ψ cos θ, -cos ψ sin θ, sin ψ), read off the solid inner
ring's rolling surface (``meshes.ring_rolling_surface(part="inner")``), sized with K_i and r_gi.
"""

from __future__ import annotations

import hashlib
import math
import os
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

import cases
import cases.static
from cases import Case, CaseError
from cases.atomic_io import atomic_path
from cases.hertz import hertz_deflection_m
from meshes.band import outer_raceway_band, ring_rolling_surface
from meshes.heightfield_interp import deviation_many_m
from meshes.layout import bearing_layout
from meshes.raycast import NO_HIT, GrooveRayCaster

CACHE_ENV = "BEARING_XCHECK_HEIGHTFIELD_CACHE"
"""Environment variable naming the cache folder (default ``~/.cache/bearing-xcheck/heightfield``)."""
FACET_TOLERANCE_FACTOR = 2.0
"""The facet tolerance is this times the band's measured largest facet distance from the torus."""
STEP_THRESHOLD_M = 1e-6
"""Neighbouring samples of a row that differ by more than this straddle a wall (a jump of the
surface): the wall is located by bisection and interpolated as a step (``meshes.heightfield_interp``).
Facet sag is < 30 nm and a notch is tens of um deep."""
ACROSS_REACH_M = 20e-6
"""Deviations beyond this are out of any ball's reach (the 6205's overlap at 10 x its largest static
ball load is 7.5 um): a column removed that deep at every ψ is uniform across the groove."""
STEP_BISECTIONS = 14
"""Bisection rays per step cell: the wall is placed to 2^-14 of a cell (0.1 nm at 2 um)."""
LOAD_MARGIN = 3.0
"""By default the field covers the contact of a ball loaded this many times the case's largest static
ball load (``cases.static``): dynamic overloads at a defect stay well inside it (mesh3d's largest ball
load, inner contact, over the 0.1778 mm pit at 100 N: 1.06 x; over the CWRU pits at 50 N: 1.07 x
(0.1778 mm) and 1.47 x (0.5334 mm)); a contact that would leave it is refused at run time (``multibody``)."""
REACH_MARGIN = 1.05
"""The field's half-width is this times the rigid-overlap half-width across the groove at the covered
load, as far as the mesh3d law cuts its cells (the exact torus gap closes slightly beyond the paraboloid's)."""


@dataclass(frozen=True)
class HeightFieldSettings:
    """Grid and mesh of a height field (metres).

    ``around_step_m``: arc length at R_o between samples around the ring (2 um: a 0.2 mm notch
    is 100 samples, its edge is resolved to 1 % of the contact's rolling half-width);
    ``across_points``: samples across the groove, ψ evenly over the band; ``band_edge_m``: edge
    length of the triangle band; ``half_width_m``: axial half-width of the band and the field
    (None: sized from the case, ``field_half_width_m`` at ``load_margin`` x its largest static
    ball load); ``ring_chord_tolerance_m``:
    facet tolerance of the solid ring's rolling surface, read instead of the band where a defect
    does not run through the raceway (a pit, a partial-width notch: ``meshes.ring_rolling_surface``).
    """

    around_step_m: float = 2e-6
    across_points: int = 97
    band_edge_m: float = 20e-6
    half_width_m: float | None = None
    ring_chord_tolerance_m: float = 3e-8
    load_margin: float = LOAD_MARGIN

    def __post_init__(self) -> None:
        if not 1.0 <= self.load_margin <= 100.0:
            raise CaseError(f"heightfield.load_margin: {self.load_margin:g} is outside the allowed range [1, 100]")
        if not 0.1e-6 <= self.around_step_m <= 50e-6:
            raise CaseError(f"heightfield.around_step_m: {self.around_step_m:g} is outside the allowed range [1e-07, 5e-05]")
        if not (isinstance(self.across_points, int) and 3 <= self.across_points <= 1001):
            raise CaseError(f"heightfield.across_points: {self.across_points!r} is outside the allowed range [3, 1001]")
        if not 1e-9 <= self.ring_chord_tolerance_m <= 1e-6:
            raise CaseError(f"heightfield.ring_chord_tolerance_m: {self.ring_chord_tolerance_m:g} is outside the allowed "
                            f"range [1e-09, 1e-06]")
        if not 1e-6 <= self.band_edge_m <= 100e-6:
            raise CaseError(f"heightfield.band_edge_m: {self.band_edge_m:g} is outside the allowed range [1e-06, 0.0001]")


@dataclass(frozen=True)
class HeightField:
    """d(θ, ψ) on the grid θ_k = k Δθ (k < n, periodic), ψ_j = ψ_0 + j Δψ; ``grid_m[j, k]`` (m);
    ``step_fraction[j, k]`` the position of a wall within the cell (k, k+1) as a fraction of it
    (NaN: no wall), see ``meshes.heightfield_interp`` (whose kernels take these arrays and the
    three grid numbers in this order, for use inside numba code).

    ``groove_centre_radius_m`` R_c, ``groove_radius_m`` r_g and ``raceway_radius_m`` R_o describe
    the nominal torus; ``key`` is the cache key.
    """

    grid_m: np.ndarray
    step_fraction: np.ndarray
    around_step_rad: float
    across_first_rad: float
    across_step_rad: float
    groove_centre_radius_m: float
    groove_radius_m: float
    raceway_radius_m: float
    facet_tolerance_m: float
    key: str

    @property
    def around_rad(self) -> np.ndarray:
        return np.arange(self.grid_m.shape[1]) * self.around_step_rad

    @property
    def across_rad(self) -> np.ndarray:
        return self.across_first_rad + np.arange(self.grid_m.shape[0]) * self.across_step_rad

    @property
    def across_limit_rad(self) -> float:
        """The field covers |ψ| <= this (beyond, ``deviation_m`` repeats the edge row)."""
        return -self.across_first_rad

    @property
    def half_width_m(self) -> float:
        """The axial half-width the field covers, r_g sin(``across_limit_rad``) (m)."""
        return self.groove_radius_m * math.sin(self.across_limit_rad)

    def uniform_across(self, reach_m: float = ACROSS_REACH_M) -> bool:
        """True if at every θ sample d is the same at every ψ (within ``facet_tolerance_m``) or deeper
        than ``reach_m`` at every ψ: through-width defects only, so a contact needs no cutting across."""
        spread = self.grid_m.max(axis=0) - self.grid_m.min(axis=0)
        return bool(np.all((spread <= self.facet_tolerance_m) | (self.grid_m.min(axis=0) > reach_m)))

    def deviation_m(self, angle_around_rad: np.ndarray | float, angle_across_rad: np.ndarray | float) -> np.ndarray:
        """d(θ, ψ) (m, positive = material removed) at any θ (periodic) and ψ (clamped to the grid):
        linear between samples along θ, a step at each located wall, linear across ψ."""
        around, across = np.broadcast_arrays(np.asarray(angle_around_rad, dtype=float),
                                             np.asarray(angle_across_rad, dtype=float))
        values = deviation_many_m(self.grid_m, self.step_fraction, self.around_step_rad, self.across_first_rad,
                                  self.across_step_rad, np.ascontiguousarray(around.ravel()),
                                  np.ascontiguousarray(across.ravel()))
        return values.reshape(around.shape)


def _source_digest() -> bytes:
    """Every source file of ``meshes`` and of ``cases`` (geometry and defect shapes live there)."""
    digest = hashlib.sha256()
    for folder in (Path(__file__).parent, Path(cases.__file__).parent):
        for path in sorted(folder.glob("*.py")):
            digest.update(path.name.encode("utf-8") + b"\0" + path.read_bytes())
    return digest.digest()


def rigid_half_width_across_m(case: Case, ball_load_n: float, part: str = "outer") -> float:
    """Half-width across the groove of the rigid overlap of ball and groove at ``ball_load_n`` (m):
    sqrt(2 δ / (1/r - 1/r_g)), δ = (Q / K)^(2/3) (Hertz, ``cases.hertz``; K_o, r_go or K_i, r_gi by ``part``)."""
    geometry = case.geometry
    inner = part == "inner"
    overlap_m = hertz_deflection_m(ball_load_n, case.inner_constant_n_m15 if inner else case.outer_constant_n_m15)
    groove_radius_m = geometry.inner_groove_radius_m if inner else geometry.outer_groove_radius_m
    return math.sqrt(2.0 * overlap_m / (1.0 / geometry.ball_radius_m - 1.0 / groove_radius_m))


def defect_sinking_m(case: Case, part: str = "outer") -> tuple[float, float]:
    """(the largest |z| of the centre of a defect of ``part`` narrower than the raceway (m), the most a ball
    sinks into one beyond the intact ring's overlap (m)). A ball over such a defect (a pit, a partial-width
    notch) moves across the groove toward its centre (an off-centre pit on the loaded track: the contact
    left a field sized at the largest static contact angle, ``tests/test_multibody_robustness.py``) and
    sinks until it meets the defect's rims across the groove, (w / 2)² (1/r - 1/r_g) / 2 for a defect w
    wide across, at most its depth; its overlap with the nominal torus, which sets how far the contact's
    cells reach across (``multibody.outer_contact``), grows by that much. (0, 0) without such a defect.
    (A defect on or inside the loaded track, e.g. a centred pit under a radial load, keeps the contact where
    it is: the load margin covers its sinking there, and those fields are left as they were.)"""
    geometry = case.geometry
    groove_radius_m = geometry.inner_groove_radius_m if part == "inner" else geometry.outer_groove_radius_m
    conformity_per_m = 1.0 / geometry.ball_radius_m - 1.0 / groove_radius_m
    centre_m, sinking_m = 0.0, 0.0
    for defect in case.defects:
        extent = defect.axial_extent_m if defect.part == part else None
        if extent is None:
            continue
        centre_m = max(centre_m, abs(0.5 * (extent[0] + extent[1])))
        rim_m = 0.5 * (extent[1] - extent[0])
        sinking_m = max(sinking_m, min(defect.depth_m, 0.5 * rim_m**2 * conformity_per_m))
    return centre_m, sinking_m


def field_half_width_m(case: Case, load_margin: float = LOAD_MARGIN, part: str = "outer") -> float:
    """The default axial half-width of ``case``'s field (m): where the arc REACH_MARGIN x the rigid-overlap
    half-width across at ``load_margin`` x the largest static ball load ends on the groove, beyond the
    largest contact angle of a loaded ball (an axial load moves the contacts across the groove by r_g sin α;
    ``cases.static.combined_equilibrium``); and, for a defect narrower than the raceway centred beyond that
    angle (an off-centre pit on the loaded track), beyond its centre, the overlap deepened by the most a ball
    sinks into it (``defect_sinking_m``), if that is further. CaseError if that contact is wider than the
    groove (the case's load is too large for the ring)."""
    if case.operating.axial_load_n > 0.0:
        state = cases.static.combined_equilibrium(case)
        static_load_n = state.max_ball_load_n
        contact_angle_rad = float(np.max(state.contact_angle_rad[state.ball_load_n > 0.0]))
    else:
        static_load_n, contact_angle_rad = cases.static.static_equilibrium(case).max_ball_load_n, 0.0
    ring = getattr(bearing_layout(case.geometry), part)
    groove_radius_m = ring.groove_radius_m
    overlap_m = hertz_deflection_m(load_margin * static_load_n,
                                   case.inner_constant_n_m15 if part == "inner" else case.outer_constant_n_m15)
    conformity_per_m = 1.0 / case.geometry.ball_radius_m - 1.0 / groove_radius_m

    def reach_rad(sinking_m: float) -> float:  # the cells' reach across, an arc (multibody.outer_contact)
        return REACH_MARGIN * math.sqrt(2.0 * (overlap_m + sinking_m) / conformity_per_m) / groove_radius_m

    half_width_m = groove_radius_m * math.sin(contact_angle_rad + reach_rad(0.0))
    defect_centre_m, sinking_m = defect_sinking_m(case, part)
    defect_rad = math.asin(min(1.0, defect_centre_m / groove_radius_m))
    if defect_rad > contact_angle_rad:  # a defect beyond the loaded track draws the contact toward its centre
        half_width_m = max(half_width_m, groove_radius_m * math.sin(defect_rad + reach_rad(sinking_m)))
    groove_m = ring.groove_half_width_m
    if half_width_m >= groove_m:
        key = "axial_load_n" if contact_angle_rad > 0.0 else "radial_load_n"
        raise CaseError(f"operating.{key}: {getattr(case.operating, key):g} is outside the range the {part} ring "
                        f"holds: its largest static ball load {static_load_n:.4g} N x {load_margin:g} (the height "
                        f"field's margin for dynamic loads) at contact angles up to {math.degrees(contact_angle_rad):.3g} "
                        f"deg gives a contact {2e3 * half_width_m:.4g} mm across the groove, which is "
                        f"{2e3 * groove_m:.4g} mm wide")
    return half_width_m


def _resolved(case: Case, settings: HeightFieldSettings, part: str = "outer") -> HeightFieldSettings:
    """The settings with the half-width the field is built over filled in."""
    if settings.half_width_m is not None:
        return settings
    return replace(settings, half_width_m=field_half_width_m(case, settings.load_margin, part))


def height_field_key(case: Case, settings: HeightFieldSettings, part: str = "outer") -> str:
    """Hash of the geometry, the defects, the settings (the half-width resolved), the part and the builders' source."""
    digest = hashlib.sha256(_source_digest())
    digest.update(repr((case.geometry, case.defects, _resolved(case, settings, part), part)).encode())
    return digest.hexdigest()[:24]


def default_cache_dir() -> Path:
    return Path(os.environ.get(CACHE_ENV, Path.home() / ".cache" / "bearing-xcheck" / "heightfield"))


def _build(case: Case, settings: HeightFieldSettings, key: str, part: str = "outer") -> HeightField:
    geometry = case.geometry
    ring = getattr(bearing_layout(geometry), part)
    defects = tuple(defect for defect in case.defects if defect.part == part)
    # the rays reach ψ = ±asin(half-width / r_g), where they meet the nominal torus at |z| = half-width; a
    # defect's bottom d deeper lies further out along them, at |z| up to (r_g + d) sin ψ: the surface is cut wider
    limit = math.asin(settings.half_width_m / ring.groove_radius_m)
    deepest_m = max((defect.depth_m for defect in defects), default=0.0)
    if ring.sign < 0:  # the inner ring's facets around (chords of a convex circle) lie up to their sag beyond the torus
        deepest_m += 2.0 * settings.ring_chord_tolerance_m
    surface_half_width_m = (ring.groove_radius_m + deepest_m) * math.sin(limit) * (1.0 + 1e-6)
    if part == "outer" and all(defect.is_through for defect in defects):
        band = outer_raceway_band(geometry, defects, settings.band_edge_m, surface_half_width_m)
        surface, tolerance = band.mesh, FACET_TOLERANCE_FACTOR * band.torus_deviation_max_m
    else:  # the band draws the outer ring's through-width notches only: the solid ring's rolling surface
        surface = ring_rolling_surface(geometry, defects, surface_half_width_m, settings.ring_chord_tolerance_m, part)
        tolerance = FACET_TOLERANCE_FACTOR * 2.0 * settings.ring_chord_tolerance_m  # sag: 2 chords (60.4 nm)
    across = np.linspace(-limit, limit, settings.across_points)
    columns = max(8, round(2.0 * math.pi * ring.raceway_radius_m / settings.around_step_m))
    around = np.arange(columns) * (2.0 * math.pi / columns)
    caster = GrooveRayCaster(surface.vertices, np.asarray(surface.faces), ring.groove_centre_radius_m,
                             settings.band_edge_m / ring.raceway_radius_m, settings.band_edge_m / ring.groove_radius_m,
                             ring.sign)
    distance = caster.grid(around, across)
    if np.any(distance == NO_HIT):
        j, k = np.argwhere(distance == NO_HIT)[0]
        raise CaseError(f"heightfield: the ray at around {math.degrees(around[k]):.6g} deg, across "
                        f"{math.degrees(across[j]):.4g} deg meets no face of the ring's rolling surface")
    deviation = distance - ring.groove_radius_m
    deviation[np.abs(deviation) <= tolerance] = 0.0
    if np.any(deviation < 0.0):  # no defect adds material: a surface inside the torus is a meshing error
        j, k = np.unravel_index(int(np.argmin(deviation)), deviation.shape)
        raise CaseError(f"heightfield: the ring's surface lies {-deviation[j, k] * 1e9:.3g} nm inside the nominal groove "
                        f"torus at around {math.degrees(around[k]):.6g} deg, across {math.degrees(across[j]):.4g} deg, beyond "
                        f"the facet tolerance {tolerance * 1e9:.3g} nm; refine the ring (ring_chord_tolerance_m)")
    step = 2.0 * math.pi / columns
    return HeightField(deviation, _locate_steps(caster, deviation, step, across, ring.groove_radius_m), step,
                       float(across[0]), float(across[1] - across[0]), ring.groove_centre_radius_m,
                       ring.groove_radius_m, ring.raceway_radius_m, tolerance, key)


def _locate_steps(caster: GrooveRayCaster, deviation_m: np.ndarray, step_rad: float, across_rad: np.ndarray,
                  groove_radius_m: float) -> np.ndarray:
    """Fraction of the cell at which each row's surface leaves the shallower of the two samples straddling
    a jump, by bisecting the ray angle: a ray whose deviation lies within STEP_THRESHOLD_M of the shallower
    sample's is on its side. A radial notch wall is a jump and is placed at it; a pit's wall, which the
    rays off its axis meet obliquely, is placed where the surface has fallen 1 um below the rim (where a
    ball's overlap, a few um, ends), whatever lies deeper: the pit's depth moves no wall."""
    fraction = np.full(deviation_m.shape, np.nan)
    jump = np.abs(np.roll(deviation_m, -1, axis=1) - deviation_m) > STEP_THRESHOLD_M
    rows, cells = np.nonzero(jump)
    if not len(rows):
        return fraction
    left_value = deviation_m[rows, cells]
    right_value = deviation_m[rows, (cells + 1) % deviation_m.shape[1]]
    shallow_left = left_value <= right_value
    shallow_value = np.minimum(left_value, right_value)
    low, high = np.zeros(len(rows)), np.ones(len(rows))
    for _ in range(STEP_BISECTIONS):
        middle = 0.5 * (low + high)
        value = caster.rays((cells + middle) * step_rad, across_rad[rows]) - groove_radius_m
        near_shallow = np.abs(value - shallow_value) <= STEP_THRESHOLD_M
        nearer_left = near_shallow == shallow_left
        low = np.where(nearer_left, middle, low)
        high = np.where(nearer_left, high, middle)
    fraction[rows, cells] = 0.5 * (low + high)
    return fraction


def ring_height_field(case: Case, settings: HeightFieldSettings | None = None,
                      cache_dir: Path | str | None = None, use_cache: bool = True, part: str = "outer") -> HeightField:
    """The height field of ``case``'s notched outer ring (or inner ring, ``part = "inner"``, its defects on
    it at t = 0), from the cache if it holds it (``cache_dir``, default ``default_cache_dir()``), else built
    (a few seconds) and stored atomically."""
    settings = _resolved(case, settings or HeightFieldSettings(), part)
    key = height_field_key(case, settings, part)
    path = Path(cache_dir or default_cache_dir()) / f"{key}.npz"
    if use_cache and path.exists():
        try:
            with np.load(path) as stored:
                scalars = stored["scalars"]
                return HeightField(np.asarray(stored["grid_m"], dtype=float), np.asarray(stored["step_fraction"], dtype=float),
                                   *map(float, scalars), key)
        except (OSError, KeyError, ValueError, TypeError):
            pass  # a damaged cache file is rebuilt below
    field = _build(case, settings, key, part)
    if use_cache:
        scalars = np.array([field.around_step_rad, field.across_first_rad, field.across_step_rad,
                            field.groove_centre_radius_m, field.groove_radius_m, field.raceway_radius_m,
                            field.facet_tolerance_m])
        with atomic_path(path) as temporary:
            np.savez_compressed(temporary, grid_m=field.grid_m, step_fraction=field.step_fraction, scalars=scalars)
    return field
