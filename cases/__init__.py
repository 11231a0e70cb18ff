"""Shared vocabulary of the toolkit: geometry, defects, operating points, cases, responses.

Frame used everywhere: angles from +x (the radial load direction, the centre of the load
zone, the paper's "lowest point" 0 deg), positive in the direction of cage rotation; x is the
paper's "horizontal". SI units inside; millimetres, degrees and rpm only in case files and
reports. This package imports nothing from the other packages of the toolkit.
"""

from cases.agreement import AgreementTolerances
from cases.builtin import BUILTIN_CASES, VALIDATION_CASES, BuiltinCase, builtin_case, series_cases
from cases.case import Case
from cases.conditions import OperatingConditions, SimulationSettings
from cases.defects import (
    SHAPES,
    Defect,
    DefectShape,
    Notch,
    Pit,
    defect_from_file,
    require_through,
    span_rad,
    validate_defects,
    wrap_angle_rad,
)
from cases.errors import CaseError, SolverError
from cases.geometry import BearingGeometry
from cases.parameters import PARAMETER_SETS, ParameterSet, paper_6205, parameter_set
from cases.response import Response
from cases.toml_io import case_from_mapping, load_case_file, resolve_case

__all__ = [
    "AgreementTolerances",
    "BUILTIN_CASES",
    "BearingGeometry",
    "BuiltinCase",
    "Case",
    "CaseError",
    "Defect",
    "DefectShape",
    "Notch",
    "Pit",
    "SHAPES",
    "SolverError",
    "defect_from_file",
    "require_through",
    "OperatingConditions",
    "PARAMETER_SETS",
    "ParameterSet",
    "Response",
    "SimulationSettings",
    "VALIDATION_CASES",
    "builtin_case",
    "case_from_mapping",
    "load_case_file",
    "paper_6205",
    "parameter_set",
    "resolve_case",
    "series_cases",
    "span_rad",
    "validate_defects",
    "wrap_angle_rad",
]
