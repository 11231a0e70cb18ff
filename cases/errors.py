"""The one error type for invalid case input, shared by every layer."""


class CaseError(ValueError):
    """An invalid or contradictory input value.

    The message always names the field, the offending value and the allowed range,
    so that the CLI can print it as is (exit code 2) without a traceback.
    """
