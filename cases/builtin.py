"""Built-in cases: the paper's validation cases and its Section 4 series, and the CWRU cases
with their real pits, each linked to its recording (the recordings stay in their data folder)."""

from __future__ import annotations

import math
import os
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from functools import cached_property, partial
from pathlib import Path

from cases.builtin_cwru_parts import CWRU_PART_RECORDINGS, cwru_part_case, part_claim
from cases.case import Case
from cases.conditions import SimulationSettings
from cases.defects import Defect, Pit
from cases.errors import CaseError
from cases.parameters import paper_6205

WIDTH_M = 0.2e-3
DEPTH_M = 0.1e-3


@dataclass(frozen=True)
class DeferredCase:
    """A built-in case built on first use: one whose checks solve its load state (scipy), which
    importing ``cases`` (and so ``bearing-xcheck --help``) must not pay for."""

    name: str
    build: Callable[[], Case]


@dataclass(frozen=True)
class BuiltinCase:
    """A named case, the paper series it belongs to, and what the paper says it shows.

    ``paper_main_order``: the order n whose line n f_o the paper calls the main component of the
    horizontal (x) spectrum, where it states one; None where it makes no spectral claim.
    ``recording``: file name of the case's measured recording in the CWRU data folder
    (:func:`cwru_data_dir`; :func:`recording_path` resolves it), None for a model-only case.
    ``clock_hour``: where the recording's defect sits on the clock face of the test rig.
    """

    source: Case | DeferredCase
    series: str
    paper_claim: str
    paper_main_order: int | None = None
    recording: str | None = None
    clock_hour: int | None = None

    @property
    def name(self) -> str:
        return self.source.name

    @cached_property
    def case(self) -> Case:
        """The case (a deferred one is built, and checked, here)."""
        return self.source if isinstance(self.source, Case) else self.source.build()


def _case(name: str, angles_deg: Sequence[float], width_m: float = WIDTH_M) -> Case:
    base = paper_6205()
    defects = tuple(Defect(math.radians(a), width_m, DEPTH_M) for a in angles_deg)
    return Case(name, base.geometry, base.operating, defects, base.simulation)


CWRU_DIR_ENV = "BEARING_XCHECK_CWRU_DIR"
"""Environment variable naming the folder of the CWRU recordings (default: ``<repo>/../shared/data/cwru``)."""
CWRU_PIT_DEPTH_M = 0.011 * 25.4e-3  # 0.2794 mm, the data set's fault depth
CWRU_RADIAL_LOAD_N = 50.0
CWRU_SIMULATION = SimulationSettings(duration_s=0.5, transient_s=0.1, sampling_rate_hz=96_000.0)
"""96 kHz: 8 x the recordings' 12 kHz, so the comparison's resampling to the slowest source is an
exact 1/8 with its anti-alias low-pass, and the 2-5 kHz envelope band lies below that 6 kHz
Nyquist (lumped envelope lines of cwru-or007-6: 48 kHz reads them 1.7 % low, 96 kHz within
0.2 % of 120 kHz; the normalised signature moves < 0.002). 0.5 s: 0.1 s start-up (the shaft's
decay time 2 m / c is 3.3 ms) and 43 ball-pass periods; the models are periodic (lumped envelope
lines of 0.4 s and 1 s runs agree to 1e-5)."""

@dataclass(frozen=True)
class CwruRecordingCase:
    """One CWRU outer-race recording: its case name, file, defect diameter (in) and clock position,
    and the shaft speed the file stores (``X<nnn>RPM``; ``tests/test_cwru_cases.py`` reads it back)."""

    name: str
    recording: str
    diameter_in: float
    clock_hour: int
    file_speed_rpm: float


CWRU_RECORDINGS = (
    CwruRecordingCase("cwru-or007-3", "12k_Drive_End_OR007@3_0_144.mat", 0.007, 3, 1797.0),
    CwruRecordingCase("cwru-or007-6", "12k_Drive_End_OR007@6_0_130.mat", 0.007, 6, 1796.0),
    CwruRecordingCase("cwru-or007-12", "12k_Drive_End_OR007@12_0_156.mat", 0.007, 12, 1797.0),
    CwruRecordingCase("cwru-or021-6", "12k_Drive_End_OR021@6_0_234.mat", 0.021, 6, 1796.0),
)


LOAD_STATE_SUFFIX = "-axial"


@dataclass(frozen=True)
class CwruLoadState:
    """One CWRU file's load state: diametral clearance P_d (m), axial load F_a (N, +z), the
    radial load's direction θ_r (deg from 6 o'clock towards 3 o'clock) and the pit's centre across
    the groove (m, +z: the side the axial load pushes the contacts to)."""

    clearance_m: float
    axial_load_n: float
    load_direction_deg: float
    pit_axial_offset_m: float = 0.0


@dataclass(frozen=True)
class CwruIdentifiedState:
    """The rig's load state as identified by ``benchmarks/cwru_load_state.py``
    (``comparisons.studies.load_identification``, lumped 3-DOF, each ball meeting the pit where its
    outer contact runs, the pits on that track: below; 50 N radial load kept).

    Fitted on the three OR007 files only, to their two f_o envelope line ratios (the recordings'
    @3/@6 = 4.736 / 6.568 = 0.7211 and @12/@6 = 1.319 / 6.568 = 0.2008, whole files): P_d and θ_r,
    two numbers solved from two (the model gives 0.7209 and 0.2009 at the fit, to the simplex's
    0.05 µm / 0.05 deg: a solve, not a test). From the files' f_o, fitted to no line: the OR007 files' f_o / f_r are 3.59626,
    3.59841 and 3.59661 (6, 3, 12 o'clock; +0.32 to +0.38 % above 3.5848; α 9.08, 9.90, 9.22 deg),
    equal within the 0.11 % by which the file rpm and the spectrum's shaft line disagree, so one
    contact angle (that of their mean ratio, 9.41 deg) and one axial load; OR021@6 (3.59160,
    6.99 deg: another bearing) gets its own axial load from its own f_o with the OR007 clearance
    and direction. Held out: OR021@6's f_o line over OR007@6's (recordings 0.624, model 1.39;
    1.87 with its pit centred on its own track, as before the pits' position was an unknown).
    The radial load's 50 N is kept, not fitted: F_a and P_d scale with it.

    The pits' position across the groove (``pit_axial_offset_m``, z_p) is not published: an unknown,
    placed by this evidence (numbers from ``cases.hertz_contact`` on the load state,
    tests/test_multibody_axial_pit.py and tests/test_lumped_3dof.py):

    - At the OR007 files' contact angle every ball's outer contact centre runs r_o sin α_j = 0.687-0.690
      mm from the groove's centre plane (r_o = 4.208 mm, α_j 9.40-9.43 deg), its Hertz semi-major
      axis across the groove 0.156-0.318 mm (ball loads 3.0-25.0 N): a centred 0.1778 mm pit (edge at
      0.089 mm) lies 0.28 mm or more outside every contact, and both fidelities then give no line at
      any clock position, while the recordings show lines at all three (1160, 555, 139 x their median).
    - A lower contact angle does not rescue a centred pit: the most loaded ball's contact reaches it
      only below α = 5.5 deg (the 12 o'clock balls' below 3.3 deg), while the f_o give 9.08, 9.90, 9.22
      deg, and 7.4-11.3 deg at the 0.11 % to which the file rpm is known.
    - Nor does the ellipse's length: at 9.4 deg it reaches the centred pit at 169 N, 6.8 x the most
      loaded ball's static 25.0 N (the largest dynamic load over the pits is 1.47 x static).
    - So the pits lie on the loaded track, within the contact's semi-major axis plus the pit radius of
      it: z_p in 0.44-0.93 mm for the 12 o'clock file's lightest contacts. Taken: the track at the
      OR007 files' common α (9.41 deg, from their f_o only, before the fit), z_p = r_o sin α =
      0.6878 mm, one position for all four pits (a pit is machined before the bearing is mounted, so
      it cannot follow a file's load state); its side (+z) is a choice, the model being symmetric.
      OR021@6's own track (F_a 7.0 N, α 7.0 deg) runs at 0.512 mm, 0.176 mm from its 0.5334 mm pit's
      centre (inside its 0.267 mm radius); centred, that pit would lie outside the lumped track but
      inside the most loaded ball's ellipse (near edge 0.183 mm): another reason not to centre it.
    """

    clearance_m: float
    load_direction_deg: float
    or007_axial_load_n: float
    or021_axial_load_n: float
    pit_axial_offset_m: float

    def for_case(self, name: str) -> CwruLoadState:
        axial_n = self.or021_axial_load_n if "or021" in name else self.or007_axial_load_n
        return CwruLoadState(self.clearance_m, axial_n, self.load_direction_deg, self.pit_axial_offset_m)


CWRU_LOAD_STATE = CwruIdentifiedState(clearance_m=8.253e-6, load_direction_deg=2.62,
                                      or007_axial_load_n=18.84, or021_axial_load_n=6.963, pit_axial_offset_m=0.6878e-3)
"""Printed by ``benchmarks/cwru_load_state.py`` (whole recordings); tests/test_cwru_load_state.py
holds the cases' f_o to the recordings'."""


def clock_angle_deg(clock_hour: int) -> float:
    """Angle θ_s (deg, frame of ``cases``) of a defect at ``clock_hour`` on the CWRU rig's clock face.

    6 o'clock (the bottom) is 0 deg, the centre of the load zone; 3 o'clock +90 deg; 12 o'clock
    180 deg. Why (numbers from ``benchmarks/cwru_clock_angles.py``, 50 N):

    - At 0 hp the rig applies no radial force: the drive-end bearing carries its share of the
      rotor's (and coupling's) weight, so gravity loads it downwards and its load zone is centred
      at 6 o'clock. The data set's wording (3 o'clock "in the load zone", 6 "orthogonal", 12
      "opposite") cannot all hold, since 3 and 12 are 90 deg apart, and a load zone at 3 o'clock
      would need a sideways force larger than the rotor's weight, which the rig does not have.
    - The recordings agree. One sensor (drive-end housing, 12 o'clock), one pit size: the envelope
      f_o line over the median envelope level (the comparison's pipeline,
      ``comparisons.studies.cwru.recording_line_height``) is 1160 at 6 o'clock, 555 at 3 and 139
      at 12 (issue 11 measured 915, 394, 108: the same order and ratios 1 : 0.48 : 0.12 against
      1 : 0.43 : 0.12); the f_o lines themselves are 6.57, 4.74 and 1.32 m/s². The 12 o'clock pit
      sits right under the sensor and still gives the smallest line. Of the four places a load
      zone centred on one of the three positions (or on 9 o'clock) can take, only 6 o'clock puts
      6 first: with the load at 3 o'clock, 3 would lead and 6 and 12 (both at ±90 deg) tie.
    - The lumped model (envelope f_o along x, relative to 0 deg): 0.96 at 15 deg, 0.57 at 45,
      0.31 at 60, 0.065 at 75, 0.004 at 85 and the healthy bearing's own level (4e-7) from 90 deg
      on: without clearance its load zone ends at ±90 deg. It reproduces 6 o'clock first and has
      no line at 3 or 12 o'clock; the recordings' 3 o'clock line (48-72 % of the 6 o'clock one)
      would need the load tilted 33-40 deg towards 3 o'clock, and their 12 o'clock line (12-20 %)
      balls loaded at 180 deg, i.e. a preload (the files' f_o ratio already suggests an axial
      load, tests/test_measured.py), neither of which the 2-DOF model on this case carries.
    - Sign: the model is symmetric about the load direction (gravity folded into the radial
      load): pits at +60 and -60 deg give x lines within 0.3 %, so the sign given to 3 o'clock
      changes no compared line; the sense of rotation on the clock face is not published.
    """
    return float((30.0 * (6 - clock_hour)) % 360.0)


def cwru_case(name: str, diameter_m: float, clock_hour: int, shaft_speed_rpm: float,
              radial_load_n: float = CWRU_RADIAL_LOAD_N, load_state: CwruLoadState | None = None) -> Case:
    """A CWRU case: one round pit ``diameter_m`` wide and 0.2794 mm deep at the clock position.

    Operating point: the file's shaft speed; the radial load ``radial_load_n`` along +x (downwards
    on the rig) carries all weight, so gravity is set to 0 (in the frame of ``cases`` it would act
    on -y, across the rig's load). The load at 0 hp is not published: 50 N is the estimated share
    of a 2 hp motor's rotor (about 5-7 kg, carried by two bearings) and of the coupling on the
    drive end (an estimate, not a measured value). ``benchmarks/cwru_load_sweep.py`` (lumped,
    25-400 N): the dominant envelope order (f_o, as recorded) and the order of the line heights
    over the clock positions stay the same; the envelope signature against the recording does
    not (largest difference at 6 o'clock 0.50, 0.42, 0.19, 0.06, 0.06 at 25, 50, 100, 200,
    400 N). Everything else is the paper's 6205 (mass, damping, Hertz constants).
    ``load_state``: the identified clearance, axial load, load direction (the pit then sits at the
    clock angle minus θ_r from the load) and the pit's axial position (on the loaded contact track,
    ``CwruIdentifiedState``); None: the radial-only case of both fidelities, the pit centred on the
    groove's centre plane, where every contact runs without an axial load.
    """
    base = paper_6205()
    geometry, axial_n, turn_deg, offset_m = base.geometry, 0.0, 0.0, 0.0
    if load_state is not None:
        geometry = replace(geometry, diametral_clearance_m=load_state.clearance_m)
        axial_n, turn_deg = load_state.axial_load_n, load_state.load_direction_deg
        offset_m = load_state.pit_axial_offset_m
    operating = replace(base.operating, shaft_speed_rad_s=shaft_speed_rpm * 2.0 * math.pi / 60.0,
                        radial_load_n=radial_load_n, gravity_m_s2=0.0, axial_load_n=axial_n)
    pit = Pit(math.radians((clock_angle_deg(clock_hour) - turn_deg) % 360.0), diameter_m, CWRU_PIT_DEPTH_M,
              axial_offset_m=offset_m)
    return Case(name, geometry, operating, (pit,), CWRU_SIMULATION)


def load_state_name(name: str) -> str:
    """The name of the CWRU case with the identified load state (``cwru-or007-6`` -> ``cwru-or007-6-axial``)."""
    return f"{name}{LOAD_STATE_SUFFIX}"


def _cwru_entries() -> list[BuiltinCase]:
    entries = []
    for state, series, suffix in ((None, "cwru", ""), (CWRU_LOAD_STATE, "cwru-load-state", LOAD_STATE_SUFFIX)):
        for spec in CWRU_RECORDINGS:
            loads = None if state is None else state.for_case(spec.name)
            build = partial(cwru_case, spec.name + suffix, spec.diameter_in * 25.4e-3, spec.clock_hour,
                            spec.file_speed_rpm, load_state=loads)
            entries.append(BuiltinCase(
                build() if loads is None else DeferredCase(spec.name + suffix, build),
                series,
                f"CWRU {spec.recording}: {spec.diameter_in:.3f} in pit at {spec.clock_hour} o'clock; "
                "envelope lines at f_o, 2 f_o, 3 f_o, f_o the largest"
                + ("" if loads is None else f"; identified load state ({loads.axial_load_n:.3g} N axial)"),
                recording=spec.recording,
                clock_hour=spec.clock_hour,
            ))
    return entries


def cwru_data_dir() -> Path:
    """The folder of the CWRU recordings: ``$BEARING_XCHECK_CWRU_DIR`` if set, else
    ``<repo>/../shared/data/cwru``; a CaseError names where it looked."""
    override = os.environ.get(CWRU_DIR_ENV)
    folder = Path(override) if override else Path(__file__).resolve().parents[1].parent / "shared" / "data" / "cwru"
    if not folder.is_dir():
        raise CaseError(
            f"{CWRU_DIR_ENV}: the CWRU data folder {str(folder)!r} does not exist; set it to the folder of the .mat files"
        )
    return folder


def recording_path(name: str) -> Path:
    """The recording file of the built-in case ``name`` (a CaseError if it has none or it is missing)."""
    entry = BUILTIN_CASES.get(name)
    if entry is None or entry.recording is None:
        with_recordings = sorted(n for n, e in BUILTIN_CASES.items() if e.recording)
        raise CaseError(f"case: {name!r} has no recording; allowed: {with_recordings}")
    path = cwru_data_dir() / entry.recording
    if not path.is_file():
        raise CaseError(f"case {name}: recording {str(path)!r} does not exist (set {CWRU_DIR_ENV} to the CWRU folder)")
    return path


def _build() -> dict[str, BuiltinCase]:
    entries: list[BuiltinCase] = [
        BuiltinCase(_case("healthy", ()), "validation", "Fig. 13: regular elliptical trajectories"),
        BuiltinCase(
            _case("single-defect", (0.0,)),
            "validation",
            "Fig. 14: one abrupt change in the horizontal velocity",
        ),
        BuiltinCase(
            _case("two-defects-20deg", (0.0, 20.0)),
            "validation",
            "Figs. 4, 7, 11: 2f_o is the main component (f_o, 3f_o weaker)",
            2,
        ),
        BuiltinCase(
            _case("three-defects-13.33deg", (0.0, 40.0 / 3.0, 80.0 / 3.0)),
            "validation",
            "Figs. 5, 8, 12: only 3f_o is detected",
            3,
        ),
    ]
    number_claims = {
        0: "Fig. 13: no defect, regular ellipse",
        1: "Fig. 14: one abrupt velocity change",
        2: "Fig. 15: two abrupt horizontal velocity changes",
        3: "Fig. 16: three abrupt horizontal velocity changes",
        4: "Fig. 17: four abrupt horizontal velocity changes",
        5: "Figs. 18-19: behaves like four defects; f_o is the main component, larger than with one",
    }
    for count, claim in number_claims.items():
        entries.append(
            BuiltinCase(
                _case(f"number-{count}", [10.0 * k for k in range(count)]),
                "defect-number",
                claim,
                1 if count == 5 else None,
            )
        )
    for first, second in [(0, 30), (-5, 25), (-10, 20), (-15, 15), (-20, 10), (-25, 5), (-30, 0)]:
        label = f"distribution-{'m' if first < 0 else ''}{abs(first)}-{second}"
        entries.append(
            BuiltinCase(
                _case(label, (float(first), float(second))),
                "distribution",
                "Figs. 20-24: horizontal trajectories hardly change; vertical abrupt changes go 1 -> 2 -> 1",
            )
        )
    interval_claims = {
        10: ("Figs. 25, 31: f_o is the main component", 1),
        20: ("Figs. 26, 31: 2f_o is the main component", 2),
        30: ("Figs. 27, 31: f_o is the main component", 1),
        40: ("Figs. 28, 31: like one defect; f_o is the main component", 1),
        90: ("Figs. 29, 31: f_o is the main component", 1),
        180: ("Figs. 30, 31: 2f_o is the main component", 2),
    }
    for interval, (claim, order) in interval_claims.items():
        entries.append(
            BuiltinCase(_case(f"interval-{interval}deg", (0.0, float(interval))), "interval", claim, order)
        )
    for width_tenths in range(1, 6):
        width_mm = width_tenths / 10.0
        entries.append(
            BuiltinCase(
                _case(f"width-{width_mm:.1f}mm", (0.0, 20.0), width_m=width_mm * 1e-3),
                "width",
                "Figs. 32-37: 2f_o is the main component and grows with the width",
                2,
            )
        )
    entries += _cwru_entries()
    entries += [BuiltinCase(cwru_part_case(spec, cwru_case(spec.name, 1e-4, 6, spec.file_speed_rpm), CWRU_PIT_DEPTH_M),
                            "cwru-parts", part_claim(spec), recording=spec.recording) for spec in CWRU_PART_RECORDINGS]
    return {entry.name: entry for entry in entries}


BUILTIN_CASES: dict[str, BuiltinCase] = _build()
VALIDATION_CASES = ("two-defects-20deg", "three-defects-13.33deg")
CWRU_LOAD_STATE_CASES = tuple(load_state_name(spec.name) for spec in CWRU_RECORDINGS)


def builtin_case(name: str) -> Case:
    """The built-in case called ``name``; a CaseError lists the known ones otherwise."""
    if name not in BUILTIN_CASES:
        raise CaseError(f"case: unknown built-in case {name!r}; allowed: {sorted(BUILTIN_CASES)}")
    return BUILTIN_CASES[name].case


def series_cases(series: str) -> list[Case]:
    """All built-in cases of one paper series, in the paper's order."""
    found = [entry.case for entry in BUILTIN_CASES.values() if entry.series == series]
    if not found:
        known = sorted({entry.series for entry in BUILTIN_CASES.values()})
        raise CaseError(f"series: unknown series {series!r}; allowed: {known}")
    return found
