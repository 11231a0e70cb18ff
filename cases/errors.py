"""The two error kinds every layer raises: bad input (exit 2) and a failed run (exit 3)."""

from __future__ import annotations


class CaseError(ValueError):
    """An invalid or contradictory input value (case file, option, recording).

    The message names the field in the file's own keys and units, the offending value and the
    allowed range, so that the CLI can print it as is (exit code 2) without a traceback.
    """


class SolverError(RuntimeError):
    """A run that diverged or a solver that failed on valid input (exit code 3).

    The message names the case, the model, the simulated time reached and the setting to change.
    """

    def __init__(self, case_name: str, model: str, time_s: float, reason: str, remedy: str) -> None:
        self.case_name = case_name
        self.model = model
        self.time_s = time_s
        self.reason = reason
        self.remedy = remedy
        super().__init__(
            f"case {case_name!r}, model {model}: {reason} at t = {time_s:.6g} s simulated; {remedy}"
        )

    def __reduce__(self):  # survives pickling between worker processes
        return (type(self), (self.case_name, self.model, self.time_s, self.reason, self.remedy))
