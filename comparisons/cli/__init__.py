"""Command line: ``bearing-xcheck`` (same as ``python -m comparisons``)."""

from comparisons.cli.commands import main

__all__ = ["main"]
