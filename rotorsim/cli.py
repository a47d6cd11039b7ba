"""Command-line interface: argparse subcommands that only call the API."""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from rotorsim.cases import case_names, load_case
from rotorsim.spec import RotorSpec, SpecError

__all__ = ["main"]


class CliError(Exception):
    """A user error: printed as one line, exit status 2."""


def _float(name: str) -> Callable[[str], float]:
    def parse(text: str) -> float:
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be a number, got {text!r}") from None
        if not math.isfinite(v):
            raise argparse.ArgumentTypeError(f"{name} must be finite, got {text!r}")
        return v

    return parse


def _positive_int(name: str) -> Callable[[str], int]:
    def parse(text: str) -> int:
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be an integer, got {text!r}") from None
        if v < 1:
            raise argparse.ArgumentTypeError(f"{name} must be at least 1, got {text!r}")
        return v

    return parse


def _rotor(args: argparse.Namespace) -> RotorSpec:
    rotor = load_case(args.case)
    if getattr(args, "bodies", None):
        rotor = rotor.with_bodies(args.bodies)
    if getattr(args, "dofs", None):
        rotor = rotor.with_dofs(tuple(d.strip() for d in args.dofs.split(",") if d.strip()))
    return rotor


def _write_atomic(path: Path, text: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text)
    tmp.replace(path)


def cmd_build(args: argparse.Namespace) -> int:
    from rotorsim.build import to_xml

    rotor = _rotor(args)
    xml = to_xml(rotor)
    if args.output in (None, "-"):
        sys.stdout.write(xml)
    else:
        _write_atomic(Path(args.output), xml)
        print(f"wrote {args.output} ({rotor.name}: {rotor.n_blades} blade(s) x "
              f"{rotor.blade.n_bodies} bodies)", file=sys.stderr)
    return 0


def cmd_cases(args: argparse.Namespace) -> int:
    for name in case_names():
        print(f"{name:<18} {load_case(name).description}")
    return 0


def _modes_result(args: argparse.Namespace, rotor: RotorSpec) -> Any:
    method = getattr(args, "method", "mbs")
    if method == "mbs":
        from rotorsim.analysis import mbs_modes
        from rotorsim.build import build_model

        return mbs_modes(build_model(rotor), args.speed, n_modes=args.modes,
                         method=args.linearisation)
    from rotorsim.reference.methods import reference_modes

    return reference_modes(rotor, args.speed, method=method, n_modes=args.modes,
                           n_elements=args.elements)


def cmd_modes(args: argparse.Namespace) -> int:
    rotor = _rotor(args)
    result = _modes_result(args, rotor)
    if args.json:
        out = {"case": rotor.name, "speed_hz": args.speed, "bodies": rotor.blade.n_bodies,
               "method": args.method}
        out.update({"modes": result.to_dict()["modes"]})
        print(json.dumps(out, indent=1))
    else:
        print(f"{rotor.name}: {rotor.n_blades} blade(s) x {rotor.blade.n_bodies} bodies, "
              f"n = {args.speed:g} Hz, method {args.method}"
              + (f" ({args.linearisation})" if args.method == "mbs" else ""))
        print(result.table())
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="rotorsim",
        description="Structural dynamics of helicopter rotors on MuJoCo.",
        epilog="CASE is a built-in case name (see 'rotorsim cases') or a rotor TOML file.",
    )
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("cases", help="list the built-in cases")
    p.set_defaults(func=cmd_cases)

    p = sub.add_parser("build", help="write a case's MJCF model")
    p.add_argument("case", metavar="CASE")
    p.add_argument("-o", "--output", metavar="FILE.xml", help="output file (default stdout)")
    p.add_argument("--bodies", type=_positive_int("--bodies"), help="rigid bodies per blade")
    p.add_argument("--dofs", help="comma-separated blade DOFs, e.g. flap,lag")
    p.set_defaults(func=cmd_build)

    p = sub.add_parser("modes", help="eigenmodes at one rotor speed")
    p.add_argument("case", metavar="CASE")
    p.add_argument("--speed", type=_float("--speed"), required=True, metavar="HZ",
                   help="rotor speed n [Hz]")
    p.add_argument("--bodies", type=_positive_int("--bodies"), help="rigid bodies per blade")
    p.add_argument("--dofs", help="comma-separated blade DOFs, e.g. flap,lag")
    p.add_argument("--modes", type=_positive_int("--modes"), default=20,
                   help="number of lowest modes (default 20)")
    p.add_argument("--method", choices=["mbs", "fe", "analytic"], default="mbs",
                   help="MuJoCo multibody chain (default), rotating-beam FE, or analytic model")
    p.add_argument("--elements", type=_positive_int("--elements"), default=32,
                   help="FE elements per blade (--method fe, default 32)")
    p.add_argument("--linearisation", choices=["transition", "inverse"], default="transition",
                   help="MuJoCo FD path for --method mbs (default transition)")
    p.add_argument("--json", action="store_true", help="one JSON object on stdout")
    p.set_defaults(func=cmd_modes)

    for extra in _EXTRA_COMMANDS:
        extra(sub)
    return parser


# Later subsystems (fan, stability, simulate, replay, validate) register here.
_EXTRA_COMMANDS: list[Callable[[Any], None]] = []


def main(argv: Sequence[str] | None = None) -> int:
    """Run the CLI; returns the exit status."""
    parser = build_parser()
    args = parser.parse_args(argv)
    if getattr(args, "speed", None) is not None and args.speed < 0:
        parser.error(f"--speed must be non-negative, got {args.speed}")
    try:
        return int(args.func(args) or 0)
    except (SpecError, CliError, ValueError, FileNotFoundError) as exc:
        print(f"rotorsim: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("rotorsim: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
