"""Errors an analysis raises when it cannot give an answer it is sure of.

They carry a one-line message naming the speed (and what failed); the CLI
prints it and exits with status 2.
"""

from __future__ import annotations

__all__ = ["AnalysisError", "EigenError", "SweepError"]


class AnalysisError(RuntimeError):
    """An analysis could not produce a trustworthy result (one-line message)."""


class EigenError(AnalysisError):
    """No eigen-solver, the dense fallback included, gave an answer."""


class SweepError(AnalysisError):
    """A sweep worker failed; the message names the speed and the cause."""
