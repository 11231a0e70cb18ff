"""Settings of the lumped model (its name, the contact laws and the RK4 step bound); imports no numba."""

from __future__ import annotations

from dataclasses import dataclass, field

from cases.errors import CaseError
from cases.validation import require_range
from lumped.deviation import DEFAULT_LAW, DEVIATION_LAWS

MODEL_NAME = "lumped"
DEFAULT_MAX_STEP_S = 1e-5


CONTACT_LAWS = ("hertz", "linear", "power")
CONTACT_EXPONENT_RANGE = (1.0, 3.0)
DEGREES_OF_FREEDOM = (2, 3)


@dataclass(frozen=True)
class LumpedSettings:
    """Model choices: deviation law (``lumped.deviation``), contact law and the largest RK4 step.

    ``contact_law``: ``hertz`` (Q = K δ^{3/2}, eq. 11); ``linear`` (Q = k δ with k the Hertz
    tangent stiffness 1.5 K δ_0^{1/2} at the most loaded ball's static deflection δ_0);
    ``power`` (Q = k δ^p with p = ``contact_exponent`` and k = K δ_0^{3/2 - p}, the secant through
    the Hertz load at δ_0, so p = 1.5 is Hertz). Exponents below 1 are refused: their stiffness
    dQ/dδ is infinite at first contact, which no fixed step resolves. ``degrees_of_freedom``: 2, the
    paper's model (x, y; refuses an axial load), or 3, the inner ring's axial displacement z free too,
    each ball acting along its contact angle (``lumped.kernel``, ``lumped/NOTES.md``).
    """

    deviation_law: str = field(default=DEFAULT_LAW, metadata={"choices": DEVIATION_LAWS, "help": "defect deviation law"})
    contact_law: str = field(default="hertz", metadata={"choices": CONTACT_LAWS, "help": "ball contact law"})
    contact_exponent: float = field(default=1.5, metadata={"help": "exponent p of the power contact law Q = k δ^p"})
    max_step_s: float = field(default=DEFAULT_MAX_STEP_S, metadata={"help": "largest RK4 step (s)"})
    ball_forces: bool = field(default=False, metadata={"help": "record every ball's contact force"})
    degrees_of_freedom: int = field(default=2, metadata={
        "choices": DEGREES_OF_FREEDOM, "help": "2: the paper's x, y; 3: the inner ring's axial z free too"})

    def __post_init__(self) -> None:
        require_range("lumped.max_step_s", self.max_step_s, low=1e-8, high=1e-4)
        dof = self.degrees_of_freedom
        if isinstance(dof, bool) or not isinstance(dof, int) or dof not in DEGREES_OF_FREEDOM:
            raise CaseError(f"lumped.degrees_of_freedom: {self.degrees_of_freedom!r} is not one of {list(DEGREES_OF_FREEDOM)}")
        if self.contact_law not in CONTACT_LAWS:
            raise CaseError(f"contact_law: unknown law {self.contact_law!r}; allowed: {list(CONTACT_LAWS)}")
        low, high = CONTACT_EXPONENT_RANGE
        require_range("lumped.contact_exponent", self.contact_exponent, low=low, high=high)
        if self.contact_law != "power" and self.contact_exponent != 1.5:
            raise CaseError(
                f"lumped.contact_exponent: {self.contact_exponent:g} is only used with contact_law 'power' "
                f"(got {self.contact_law!r}, whose exponent is fixed)"
            )
