"""Argument types and options shared by every CLI subcommand."""

from __future__ import annotations

import argparse
import math
from collections.abc import Callable

from rotorsim.cases import load_case
from rotorsim.spec import RotorSpec

__all__ = ["add_model_options", "count", "number", "rotor_from_args"]


def number(name: str, *, sign: str = "any") -> Callable[[str], float]:
    """argparse type: a finite float; ``sign`` is ``any``, ``non-negative`` or ``positive``."""
    def parse(text: str) -> float:
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be a number, got {text!r}") from None
        if not math.isfinite(v):
            raise argparse.ArgumentTypeError(f"{name} must be finite, got {text!r}")
        if (sign == "positive" and v <= 0) or (sign == "non-negative" and v < 0):
            raise argparse.ArgumentTypeError(f"{name} must be a finite {sign} number, "
                                             f"got {text!r}")
        return v

    return parse


def count(name: str) -> Callable[[str], int]:
    """argparse type: an integer of at least 1."""
    def parse(text: str) -> int:
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be an integer, got {text!r}") from None
        if v < 1:
            raise argparse.ArgumentTypeError(f"{name} must be at least 1, got {text!r}")
        return v

    return parse


def add_model_options(p: argparse.ArgumentParser) -> None:
    """The options that change a case's discretisation: ``--bodies``, ``--dofs``."""
    p.add_argument("--bodies", type=count("--bodies"), help="rigid bodies per blade")
    p.add_argument("--dofs", help="comma-separated blade DOFs, e.g. flap,lag")


def rotor_from_args(args: argparse.Namespace) -> RotorSpec:
    """The case named by ``args.case``, with ``--bodies`` / ``--dofs`` applied."""
    rotor = load_case(args.case)
    if getattr(args, "bodies", None):
        rotor = rotor.with_bodies(args.bodies)
    if getattr(args, "dofs", None):
        rotor = rotor.with_dofs(tuple(d.strip() for d in args.dofs.split(",") if d.strip()))
    return rotor
