"""Command-line interface: argparse subcommands that only call the API."""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from rotorsim.cases import case_names, load_case
from rotorsim.cliargs import add_model_options, count, number, rotor_from_args
from rotorsim.spec import RotorSpec, SpecError

__all__ = ["main"]


class CliError(Exception):
    """A user error: printed as one line, exit status 2."""


def _write_atomic(path: Path, text: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text)
    tmp.replace(path)


def cmd_build(args: argparse.Namespace) -> int:
    from rotorsim.build import to_xml

    rotor = rotor_from_args(args)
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


def _mode_plots(args: argparse.Namespace, rotor: RotorSpec, result: Any) -> None:
    if args.plot:
        fig, _ = result.plot()
        _save(fig, args.plot)
    if args.shape is None:
        return
    i = args.shape - 1
    if not 0 <= i < len(result):
        raise CliError(f"--shape must be between 1 and {len(result)}, got {args.shape}")
    if args.shape_plot:
        fig, _ = result.plot_shape(rotor, i)
        _save(fig, args.shape_plot)
    if args.snapshot:
        if args.method != "mbs":
            raise CliError("--snapshot needs --method mbs (it poses the MuJoCo model)")
        from rotorsim.analysis import equilibrium
        from rotorsim.build import build_model
        from rotorsim.plotting.shapes import plot_mode_3d

        model = build_model(rotor)
        fig, _ = plot_mode_3d(rotor, model, equilibrium(model, args.speed), result, i)
        _save(fig, args.snapshot)


def _save(fig: Any, path: str) -> None:
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(target, dpi=150, bbox_inches="tight")


def cmd_modes(args: argparse.Namespace) -> int:
    rotor = rotor_from_args(args)
    result = _modes_result(args, rotor)
    _mode_plots(args, rotor, result)
    if args.json:
        out = {"case": rotor.name, "speed_hz": args.speed, "bodies": rotor.blade.n_bodies,
               "method": args.method}
        if args.method == "fe":
            out["elements"] = args.elements
        out.update({"modes": result.to_dict()["modes"]})
        print(json.dumps(out, indent=1))
    else:
        disc = f"{args.elements} elements" if args.method == "fe" else \
            f"{rotor.blade.n_bodies} bodies"
        print(f"{rotor.name}: {rotor.n_blades} blade(s) x {disc}, "
              f"n = {args.speed:g} Hz, method {args.method}"
              + (f" ({args.linearisation})" if args.method == "mbs" else ""))
        print(result.table())
    return 0


def _range(text: str, name: str) -> tuple[float, ...]:
    parts = text.split(":")
    try:
        values = tuple(float(p) for p in parts)
    except ValueError:
        raise CliError(f"{name} must be numbers separated by ':', got {text!r}") from None
    if not all(math.isfinite(v) for v in values):
        raise CliError(f"{name} must be finite, got {text!r}")
    return values


def cmd_fan(args: argparse.Namespace) -> int:
    from rotorsim.analysis.fan import fan
    from rotorsim.analysis.sweep import speed_grid

    rotor = rotor_from_args(args)
    parts = _range(args.speeds, "--speeds")
    if len(parts) != 3:
        raise CliError(f"--speeds must be START:STOP:STEP, got {args.speeds!r}")
    speeds = speed_grid(*parts)
    result = fan(rotor, speeds, n_modes=args.modes, workers=args.workers,
                 progress=not args.quiet)
    resonances = ()
    if args.resonances:
        from rotorsim.analysis.fan import fan_resonances

        resonances = fan_resonances(rotor, result)
    if args.json:
        data = result.to_dict()
        if args.resonances:
            data["resonances"] = [dataclasses.asdict(r) for r in resonances]
        _write_atomic(Path(args.json), json.dumps(data, indent=1))
    if args.shares_plot:
        from rotorsim.plotting.fan import plot_shares

        names = [b.name for b in result.branches]
        wanted = args.branch or ([r.branch for r in resonances] or names[:1])
        for name in wanted:
            if name not in names:
                raise CliError(f"--branch {name!r}: no such branch (have: {', '.join(names)})")
        for name in dict.fromkeys(wanted):
            fig, _ = plot_shares(result, names.index(name))
            target = Path(args.shares_plot)
            if len(set(wanted)) > 1:
                target = target.with_name(f"{target.stem}-{name.replace(' ', '_')}{target.suffix}")
            _save(fig, str(target))
    if args.plot:
        fig, _ = result.plot(fmax=args.fmax)
        _save(fig, args.plot)
    n_amb = sum(int(b.ambiguous.any()) for b in result.branches)
    print(f"{rotor.name}: {len(result.branches)} branches over {len(result.speeds_hz)} speeds "
          f"({len(result.speeds_hz) - len(speeds)} added by refinement), "
          f"{n_amb} with ambiguous steps")
    for b in result.branches:
        g = float(b.growth_rate_per_s.max())
        flag = "  UNSTABLE" if g > 1e-4 else ""
        amb = f"  ambiguous at {int(b.ambiguous.sum())} speed(s)" if b.ambiguous.any() else ""
        print(f"  {b.name:<30} {b.frequency_hz[0]:9.4f} -> {b.frequency_hz[-1]:9.4f} Hz"
              f"  max growth {g:+.3e} 1/s{flag}{amb}")
    if args.resonances:
        print("gyroscopic resonances:" if resonances else "no gyroscopic resonance found")
        for r in resonances:
            print(f"  n = {r.speed_hz:7.3f} Hz  f = {r.frequency_hz:9.3f} Hz  {r.kind:<8} "
                  f"{r.branch} with {r.partner} (peak {r.coupled_kind} share {r.share:.2f})")
    return 0


def cmd_stability(args: argparse.Namespace) -> int:
    from rotorsim.analysis.stability import stability
    from rotorsim.analysis.sweep import progress_bar
    from rotorsim.build import build_model

    rotor = rotor_from_args(args)
    parts = _range(args.range, "--range")
    if len(parts) != 2:
        raise CliError(f"--range must be A:B, got {args.range!r}")
    bar = None if args.quiet or args.json else progress_bar(1, "scan")

    def progress(done: int, total: int) -> None:
        if bar is not None:
            progress_bar(total, "scan")(done)

    result = stability(build_model(rotor), (parts[0], parts[1]), case=rotor.name,
                       step_hz=args.step, n_modes=args.modes, progress=progress)
    if args.json:
        print(json.dumps(result.to_dict(), indent=1))
        return 0
    def fmt(v: float | None, unit: str) -> str:
        return "none in range" if v is None else f"{v:.3f} {unit}"

    print(f"{rotor.name}: speeds {parts[0]:g}-{parts[1]:g} Hz")
    print(f"  onset of instability   {fmt(result.onset_hz, 'Hz')}")
    print(f"  end of unstable band   {fmt(result.band_end_hz, 'Hz')}")
    peak = result.peak_growth_rate_per_s
    print(f"  peak growth rate       {fmt(peak, '1/s')}"
          + ("" if peak is None else f" at {result.peak_speed_hz:.3f} Hz"))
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
    add_model_options(p)
    p.set_defaults(func=cmd_build)

    p = sub.add_parser("modes", help="eigenmodes at one rotor speed")
    p.add_argument("case", metavar="CASE")
    p.add_argument("--speed", type=number("--speed"), required=True, metavar="HZ",
                   help="rotor speed n [Hz]")
    add_model_options(p)
    p.add_argument("--modes", type=count("--modes"), default=20,
                   help="number of lowest modes (default 20)")
    p.add_argument("--method", choices=["mbs", "fe", "analytic"], default="mbs",
                   help="MuJoCo multibody chain (default), rotating-beam FE, or analytic model")
    p.add_argument("--elements", type=count("--elements"), default=32,
                   help="FE elements per blade (--method fe, default 32)")
    p.add_argument("--linearisation", choices=["transition", "inverse"], default="transition",
                   help="MuJoCo FD path for --method mbs (default transition)")
    p.add_argument("--json", action="store_true", help="one JSON object on stdout")
    p.add_argument("--plot", metavar="FILE.png", help="bar chart of the frequencies")
    p.add_argument("--shape", type=count("--shape"), metavar="I",
                   help="mode number (1 = lowest) for --shape-plot / --snapshot")
    p.add_argument("--shape-plot", metavar="FILE.png",
                   help="span-wise u, v, w, alpha of mode I per blade")
    p.add_argument("--snapshot", metavar="FILE.png", help="3-D snapshot of mode I (mbs)")
    p.set_defaults(func=cmd_modes)

    p = sub.add_parser("fan", help="fan (Campbell) diagram with mode tracking")
    p.add_argument("case", metavar="CASE")
    p.add_argument("--speeds", required=True, metavar="START:STOP:STEP", help="rotor speeds [Hz]")
    p.add_argument("--modes", type=count("--modes"), default=20,
                   help="branches to track (default 20)")
    add_model_options(p)
    p.add_argument("--json", metavar="FILE", help="write the branches as JSON")
    p.add_argument("--plot", metavar="FILE.png", help="write the fan diagram")
    p.add_argument("--fmax", type=number("--fmax"), help="upper frequency of the plot [Hz]")
    p.add_argument("--workers", type=count("--workers"), help="processes (default: cores)")
    p.add_argument("--resonances", action="store_true",
                   help="locate gyroscopic resonances (coupled-share peaks, veerings)")
    p.add_argument("--shares-plot", metavar="FILE.png",
                   help="plot the component shares of the resonant branches (or --branch)")
    p.add_argument("--branch", action="append", metavar="NAME",
                   help="branch for --shares-plot, e.g. 'torsion 1' (repeatable)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=cmd_fan)

    p = sub.add_parser("stability", help="onset and end of the unstable speed band")
    p.add_argument("case", metavar="CASE")
    p.add_argument("--range", default="0:6", metavar="A:B", help="speeds [Hz] (default 0:6)")
    p.add_argument("--step", type=number("--step"), default=0.1, help="scan step [Hz]")
    p.add_argument("--modes", type=count("--modes"), default=20,
                   help="lowest modes examined (default 20)")
    add_model_options(p)
    p.add_argument("--json", action="store_true", help="one JSON object on stdout")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=cmd_stability)

    for extra in _EXTRA_COMMANDS:
        extra(sub)
    return parser


def _sim_commands(sub: Any) -> None:
    from rotorsim.sim.cli import register

    register(sub)


def _validate_command(sub: Any) -> None:
    from rotorsim.validate import register

    register(sub)


# Subsystems with their own argument sets register their subcommands here
# (imported when the parser is built, so `import rotorsim.cli` stays light).
_EXTRA_COMMANDS: list[Callable[[Any], None]] = [_sim_commands, _validate_command]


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
