"""Settings of the multibody model: representation choices and numerical parameters (SI units)."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from typing import Any

from cases import CaseError
from cases.validation import require_int, require_range

MODEL_NAME = "multibody"
"""The model's name in the registry (``multibody.entry``) and in its responses and errors."""
CARRIED_PARTS = ("outer", "inner", "ball")
"""The defect parts the model carries (``multibody.inner_field`` refuses an inner one outside mesh3d,
``multibody.ball_surface`` a ball one outside mesh3d with the kinematic cage); here, not in ``multibody.entry``,
so that the modules that refuse parts need not import the entry (which imports them back through ``simulate``)."""
OUTER_CHOICES = ("planar", "torus", "mesh3d", "torus3d")
"""Outer-raceway representations: the notched profile polyline of the planar model (``planar``),
the exact Hertz torus of the healthy raceway (``torus``, a reference that refuses defects), the
spatial model reading the notched ring's height field through the sliced Hertz-exact contact
(``mesh3d``) and the spatial model's own healthy reference (``torus3d``, refuses defects)."""
SPATIAL_OUTER = ("mesh3d", "torus3d")
HEALTHY_OUTER = ("torus", "torus3d")
"""The healthy references: they refuse defects."""
CAGE_CHOICES = ("kinematic", "free")
FOOTPRINT_CHOICES = ("rigid", "hertz")
"""How far the mesh3d contact spreads along the rolling direction: the rigid overlap of ball and
torus (λ = 1) or the Hertz semi-minor axis (λ = b_Hertz / b_rigid, 0.556 for the 6205)."""


@dataclass(frozen=True)
class MultibodySettings:
    """How the Exudyn model represents the bearing and how it is integrated.

    ``outer``: outer raceway, ``mesh3d`` (default: the spatial model reading the notched ring's
    height field; it passed every gate against planar and runs 0.35 x its time), ``planar``
    (notched polyline, ObjectContactCurveCircles, through-width notches only), ``torus`` /
    ``torus3d`` (healthy references, Hertz point contact with K_o; they refuse defects). ``cage``: ``kinematic`` (rotation
    prescribed at eq. 3, default) or ``free`` (driven by ball-raceway friction).
    ``segment_m``: polyline segment length (m; 2.5 um: halving it changes the lines < 1 %, while
    5 um is up to 3.8 % off). ``target_time_step_s``: the step is T_o / n with n the nearest
    integer to T_o / target (so the kinematic-cage steady state is exactly periodic; 2e-5 s:
    halving it changes the lines < 0.6 %); a step on which Newton fails (a ball over a pit at an
    unlucky phase of the grid, which random slip keeps changing) is retried at half steps and
    the run returns to the grid (``multibody.solver.RECOVERY_STEPS``), so the default also runs
    the CWRU pits with slip.
    ``outer_damping_n_s_m2``: contact damping of the polyline per unit contact length (N s/m^2);
    ``inner_damping_n_s_m``: contact damping of the inner (and torus) Hertz contacts (N s/m).
    ``calibration_loads_n``: ball-load range (N) over which the polyline penalty is fitted to
    Hertz with K_o; ``None`` takes 0.1 to 1.25 x the largest static ball load of the case.
    ``discontinuous_iterations``: contact-state updates per step (1 lags the contact set by a step,
    +1.4 % static deflection; 2 removes it). ``newton_relative_tolerance``: 1e-5 takes 14 % fewer
    Newton iterations than 1e-7 and moves the 2-notch lines by < 0.01 %. ``friction_coefficient`` and
    ``friction_zone_m_s`` (regularised Coulomb friction, used by ``cage = free`` only).
    ``arc_count``: about how many arcs of equal segment count the polyline is cut into;
    ``contact_margin_rad``: the arcs within this angle of a ball centre are evaluated for its
    contact (the 6205's contact lens and a notch's corners lie within 0.35 deg of the ball, and a
    ball moves 0.08 deg per step).
    ``divergence_bound_m``: a shaft displacement beyond this is reported as divergence.

    ``mesh3d`` only (see ``multibody.outer_contact``): ``slice_spacing_m``, the spacing of the
    strips the contact is cut into along the rolling direction (10 um: 25 strips across the
    footprint at the largest static ball load, 11 at a tenth of it; 5 um moves the 2-notch lines
    by < 0.3 % and costs 25 % more); ``across_slice_m``, the largest
    cell size across the groove, used only where the height field varies across the contact (a
    defect narrower than the contact ellipse; through-width notches need none): each strip is then
    cut into cells along the field's own rows (every n-th, n the most that keeps them within this;
    15 um: every row of the default 97, 15.1 um apart at 100 N radial load, 12.0 um at CWRU's 50 N),
    each weighing its strip's mean of h^0.5 (a wall weighs the wetted part), which integrates across
    to the strip's h; the height field's ``height_field_across_points`` set the rows (97: the pit
    lines move by < 5 % on a grid twice as fine, tests/test_multibody_shapes.py);
    ``footprint``, how far the strips spread along the rolling direction: ``rigid`` (default), the
    rigid-overlap half-width sqrt(2 δ / c), where every strip's overlap is its true geometric
    interference with the ball, as in the planar polyline; ``hertz``, the Hertz semi-minor axis
    (λ = 0.556 of it for the 6205, the gap scaled by 1/λ²), which raised the 2-notch lines by
    13-19 % at 2f_o/3f_o: a modelling choice (an ``assumptions`` variant); ``outer_hunt_crossley_s_m`` χ,
    damping per unit force (s/m: 2 gives about
    the inner contact's 100 N s/m at the 6205's largest static ball load);
    ``height_field_step_m`` / ``height_field_across_points``: the height-field grid
    (``meshes.heightfield``); ``height_field_load_margin``: the field covers the contact up to this
    times the case's largest static ball load (a contact cut across the groove beyond it is refused,
    SolverError naming the load).
    """

    outer: str = field(default="mesh3d", metadata={"choices": OUTER_CHOICES, "help": "outer-raceway representation"})
    cage: str = field(default="kinematic", metadata={"choices": CAGE_CHOICES, "help": "cage model"})
    segment_m: float = 2.5e-6
    target_time_step_s: float = 2e-5
    spectral_radius: float = 0.9
    outer_damping_n_s_m2: float = 3.7e5
    inner_damping_n_s_m: float = 100.0
    calibration_loads_n: tuple[float, float] | None = None
    discontinuous_iterations: int = 2
    newton_relative_tolerance: float = 1e-5
    friction_coefficient: float = 0.1
    friction_zone_m_s: float = 1e-2
    arc_count: int = 600
    contact_margin_rad: float = math.radians(0.6)
    divergence_bound_m: float = 1e-4
    slice_spacing_m: float = 10e-6
    across_slice_m: float = 15e-6
    footprint: str = field(default="rigid", metadata={"choices": FOOTPRINT_CHOICES,
                                                      "help": "mesh3d contact footprint along the rolling direction"})
    outer_hunt_crossley_s_m: float = 2.0
    height_field_step_m: float = 2e-6
    height_field_across_points: int = 97
    height_field_load_margin: float = 3.0

    def __post_init__(self) -> None:
        if self.outer not in OUTER_CHOICES:
            raise CaseError(f"outer: unknown representation {self.outer!r}; allowed: {list(OUTER_CHOICES)}")
        if self.cage not in CAGE_CHOICES:
            raise CaseError(f"cage: unknown cage model {self.cage!r}; allowed: {list(CAGE_CHOICES)}")
        require_range("segment_m", self.segment_m, low=1e-6, high=50e-6)
        require_range("target_time_step_s", self.target_time_step_s, low=1e-7, high=5e-5)
        require_range("spectral_radius", self.spectral_radius, low=0.0, high=1.0)
        require_range("outer_damping_n_s_m2", self.outer_damping_n_s_m2, low=0.0)
        require_range("inner_damping_n_s_m", self.inner_damping_n_s_m, low=0.0)
        if self.calibration_loads_n is not None:
            low, high = self.calibration_loads_n
            require_range("calibration_loads_n[0]", low, low=0.0, low_inclusive=False)
            require_range("calibration_loads_n[1]", high, low=low, low_inclusive=False)
        require_int("discontinuous_iterations", self.discontinuous_iterations, low=1, high=5)
        require_range("newton_relative_tolerance", self.newton_relative_tolerance, low=1e-12, high=1e-3)
        require_range("friction_coefficient", self.friction_coefficient, low=0.0, high=1.0)
        require_range("friction_zone_m_s", self.friction_zone_m_s, low=0.0, low_inclusive=False, high=1.0)
        require_int("arc_count", self.arc_count, low=4, high=3600)
        require_range("contact_margin_rad", self.contact_margin_rad, low=math.radians(0.4), high=math.radians(5.0))
        require_range("divergence_bound_m", self.divergence_bound_m, low=0.0, low_inclusive=False, high=1e-2)
        require_range("slice_spacing_m", self.slice_spacing_m, low=0.5e-6, high=50e-6)
        require_range("across_slice_m", self.across_slice_m, low=1e-6, high=200e-6)
        if self.footprint not in FOOTPRINT_CHOICES:
            raise CaseError(f"footprint: unknown footprint {self.footprint!r}; allowed: {list(FOOTPRINT_CHOICES)}")
        require_range("outer_hunt_crossley_s_m", self.outer_hunt_crossley_s_m, low=0.0, high=100.0)
        require_range("height_field_step_m", self.height_field_step_m, low=0.1e-6, high=50e-6)
        require_int("height_field_across_points", self.height_field_across_points, low=3, high=1001)
        require_range("height_field_load_margin", self.height_field_load_margin, low=1.0, high=100.0)

    def as_dict(self) -> dict[str, Any]:
        """Plain values for ``Response.settings`` and cache keys."""
        values = asdict(self)
        if self.calibration_loads_n is not None:
            values["calibration_loads_n"] = list(self.calibration_loads_n)
        return values
