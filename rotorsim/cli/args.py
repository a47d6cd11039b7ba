"""Argument types, options and output writers shared by every CLI subcommand."""

from __future__ import annotations

import argparse
import math
from collections.abc import Callable, Iterator
from contextlib import contextmanager, suppress
from pathlib import Path
from typing import Any

from rotorsim.cases import load_case
from rotorsim.spec import RotorSpec

__all__ = [
    "add_model_options",
    "add_richardson_option",
    "atomic_output",
    "count",
    "number",
    "output_error",
    "richardson_from_args",
    "rotor_from_args",
    "save_figure",
]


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


def count(name: str, minimum: int = 1) -> Callable[[str], int]:
    """argparse type: an integer of at least ``minimum``."""
    def parse(text: str) -> int:
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be an integer, got {text!r}") from None
        if v < minimum:
            raise argparse.ArgumentTypeError(f"{name} must be at least {minimum}, got {text!r}")
        return v

    return parse


def add_model_options(p: argparse.ArgumentParser) -> None:
    """The options that change a case's discretisation: ``--bodies``, ``--dofs``."""
    p.add_argument("--bodies", type=count("--bodies"), help="rigid bodies per blade")
    p.add_argument("--dofs", help="comma-separated blade DOFs, e.g. flap,lag")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="override a key of the case (dotted TOML key, TOML value), "
                        "e.g. --set hub.mass=200; repeatable")


def add_richardson_option(p: argparse.ArgumentParser) -> None:
    """``--richardson [N1:N2]``: extrapolate from two chain resolutions (docs/convergence.md)."""
    from rotorsim.analysis.extrapolate import DEFAULT_BODIES

    default = ":".join(str(n) for n in DEFAULT_BODIES)
    p.add_argument("--richardson", nargs="?", const=default, metavar="N1:N2",
                   help="solve with N1 and N2 bodies per blade and Richardson-extrapolate to "
                        f"the chain's continuum limit (default pair {default}; replaces "
                        "--bodies); a mode or branch with no partner at N1 is dropped, with a note")


def richardson_from_args(args: argparse.Namespace) -> tuple[int, int] | None:
    """The (N1, N2) of ``--richardson``, None when not given.

    Raises
    ------
    ValueError
        A malformed pair, or ``--bodies`` given as well (the pair sets the bodies).
    """
    text = getattr(args, "richardson", None)
    if text is None:
        return None
    from rotorsim.analysis.extrapolate import parse_bodies

    if getattr(args, "bodies", None):
        raise ValueError("--richardson N1:N2 sets the bodies per blade; drop --bodies")
    return parse_bodies(text)


def rotor_from_args(args: argparse.Namespace) -> RotorSpec:
    """The case named by ``args.case``, with ``--bodies`` / ``--dofs`` applied."""
    rotor = load_case(args.case, getattr(args, "set", None) or ())
    if getattr(args, "bodies", None):
        rotor = rotor.with_bodies(args.bodies)
    if getattr(args, "dofs", None):
        rotor = rotor.with_dofs(tuple(d.strip() for d in args.dofs.split(",") if d.strip()))
    return rotor


def output_error(path: str | Path, exc: OSError) -> str:
    """One line saying why the output file ``path`` cannot be written.

    Names the path the user gave, not the temporary file or parent folder
    the ``OSError`` is about; a parent that is a file is named as such
    (``mkdir`` reports it as "File exists", which explains nothing).
    """
    reason = exc.strerror or str(exc)
    if isinstance(exc, (FileExistsError, NotADirectoryError)):
        for parent in Path(path).parents:
            if parent.exists():
                if not parent.is_dir():
                    reason = f"{str(parent)!r} is not a directory"
                break
    return f"cannot write {str(path)!r}: {reason}"


@contextmanager
def atomic_output(path: str | Path) -> Iterator[Path]:
    """A temporary path beside ``path``, moved onto ``path`` when the block succeeds.

    Parent folders are created. On any failure the temporary file is
    removed, so nothing half-written is left behind.

    Raises
    ------
    ValueError
        One line naming ``path``, when it cannot be written (an ``OSError``).
    """
    target = Path(path)
    if not target.name or target.name in (".", ".."):
        raise ValueError(f"cannot write {str(path)!r}: not a file name")
    tmp = target.with_name(target.name + ".tmp")
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        yield tmp
        tmp.replace(target)
    except BaseException as exc:
        with suppress(OSError):
            tmp.unlink()
        if isinstance(exc, OSError):
            raise ValueError(output_error(path, exc)) from None
        raise


def save_figure(fig: Any, path: str | Path, *, dpi: int = 150) -> None:
    """Save a matplotlib figure atomically; the suffix of ``path`` picks the format.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure.
    path : str or pathlib.Path
        Output file (no suffix: matplotlib's default format, PNG).
    dpi : int
        Resolution [dots per inch].

    Raises
    ------
    ValueError
        One line naming ``path``: an unknown format or an unwritable path.
    """
    import matplotlib

    fmt = Path(path).suffix[1:].lower() or matplotlib.rcParams["savefig.format"]
    if fmt not in fig.canvas.get_supported_filetypes():
        raise ValueError(f"cannot write {str(path)!r}: unknown image format {fmt!r} "
                         f"(use .png, .pdf, .svg, ...)")
    with atomic_output(path) as tmp:
        # The format is given because the temporary name ends in ".tmp".
        fig.savefig(tmp, format=fmt, dpi=dpi, bbox_inches="tight")
