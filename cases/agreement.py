"""Tolerances of the cross-check between sources, as a case file may set them ([agreement])."""

from __future__ import annotations

from dataclasses import dataclass

from cases.errors import CaseError
from cases.validation import require_range


@dataclass(frozen=True)
class AgreementTolerances:
    """How closely two sources must agree at the lines n f_o.

    ``signature_tolerance``: largest allowed difference of one normalised line (line / largest
    of the compared orders), dimensionless in [0, 1]. ``peak_frequency_tolerance_hz``: largest
    allowed distance of a measured spectral peak from n f_o. ``require_same_dominant_order``:
    whether the largest compared order must be the same in both sources. ``directions``: which
    shaft-centre directions are compared. ``measured_slip_fraction``: for a measured source the
    peak may sit this fraction of n f_o further away (real balls slip; the CWRU lines sit 0.3 %
    above the pure-rolling f_o).
    """

    orders: tuple[int, ...] = (1, 2, 3)
    signature_tolerance: float = 0.25
    peak_frequency_tolerance_hz: float = 1.0
    require_same_dominant_order: bool = True
    directions: tuple[str, ...] = ("x",)
    measured_slip_fraction: float = 0.01

    def __post_init__(self) -> None:
        orders = tuple(self.orders)
        if not orders or any(isinstance(n, bool) or not isinstance(n, int) or not 1 <= n <= 5 for n in orders):
            raise CaseError(f"agreement.orders: {list(orders)!r} must be a non-empty list of integers in [1, 5]")
        if len(set(orders)) != len(orders):
            raise CaseError(f"agreement.orders: {list(orders)!r} repeats an order")
        object.__setattr__(self, "orders", orders)
        require_range("agreement.signature_tolerance", self.signature_tolerance, low=0.0, high=1.0)
        require_range(
            "agreement.peak_frequency_tolerance_hz", self.peak_frequency_tolerance_hz, low=0.0, high=50.0
        )
        if not isinstance(self.require_same_dominant_order, bool):
            raise CaseError(
                "agreement.require_same_dominant_order: expected true or false, "
                f"got {self.require_same_dominant_order!r}"
            )
        require_range("agreement.measured_slip_fraction", self.measured_slip_fraction, low=0.0, high=0.1)
        directions = tuple(self.directions)
        if not directions or any(d not in ("x", "y") for d in directions):
            raise CaseError(f"agreement.directions: {list(directions)!r} must be a non-empty subset of ['x', 'y']")
        object.__setattr__(self, "directions", directions)
