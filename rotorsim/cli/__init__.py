"""Command-line interface: argparse subcommands that only parse, call the API and print.

The package is the top layer (``docs/architecture.md``): :mod:`rotorsim.cli.args` holds
the argument types and output writers every subcommand shares,
:mod:`rotorsim.cli.sim` the time-domain subcommands (``simulate``, ``replay``, ``info``),
:mod:`rotorsim.cli.validate` the ``validate`` subcommand; the linear analyses' subcommands
live here. Each command imports its analysis when it runs, so that building the
parser loads neither matplotlib nor the time-domain stack (mcap).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import os
import re
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any, NoReturn

import numpy as np

from rotorsim.cases import case_names, load_case
from rotorsim.cli import map as map_command
from rotorsim.cli import periodic as periodic_cli
from rotorsim.cli import sim as sim_commands
from rotorsim.cli import validate as validate_command
from rotorsim.cli.args import (
    add_model_options,
    add_richardson_option,
    atomic_output,
    count,
    number,
    richardson_from_args,
    rotor_from_args,
    save_figure,
)
from rotorsim.common.eigsolve import GROWTH_THRESHOLD
from rotorsim.errors import AnalysisError
from rotorsim.spec import RotorSpec, SpecError

__all__ = ["main"]


class CliError(Exception):
    """A user error: printed as one line, exit status 2."""


def _write_atomic(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` through a temporary file: all of it or nothing.

    Raises
    ------
    CliError
        One line naming ``path`` when it cannot be written.
    """
    try:
        with atomic_output(path) as tmp:
            tmp.write_text(text)
    except ValueError as exc:
        raise CliError(str(exc)) from None


def _bodies(rotor: RotorSpec) -> str:
    """What each blade is made of, e.g. ``"32 bodies"``, ``"rigid"``, ``"4 / rigid bodies"``."""
    kinds = dict.fromkeys("rigid" if b.rigid is not None else str(b.n_bodies)
                          for b in rotor.blades)
    text = " / ".join(kinds)
    return text if text == "rigid" else f"{text} bodies"


#: How the notes printed with a modes table begin: those of
#: :mod:`rotorsim.analysis.extrapolate`, and the FE's cg_offset note.
_PRINTED_NOTES = ("Richardson", "dropped, no partner", "aperiodic eigenvalues are the",
                  "cg_offset at speed")


def _symmetry_notes(notes: Sequence[str]) -> list[str]:
    """The notes saying that a rotor's blades differ (no K, no whirl), once each."""
    from rotorsim.analysis.modal import BLADES_DIFFER

    return list(dict.fromkeys(n for n in notes if n.startswith(BLADES_DIFFER)))


def cmd_build(args: argparse.Namespace) -> int:
    from rotorsim.build import to_xml

    rotor = rotor_from_args(args)
    xml = to_xml(rotor)
    if args.output in (None, "-"):
        sys.stdout.write(xml)
    else:
        _write_atomic(Path(args.output), xml)
        print(f"wrote {args.output} ({rotor.name}: {rotor.n_blades} blade(s) x "
              f"{_bodies(rotor)})", file=sys.stderr)
    return 0


def cmd_cases(args: argparse.Namespace) -> int:
    names = case_names()
    width = max(len(n) for n in names)
    for name in names:
        print(f"{name:<{width}}  {load_case(name).description}")
    return 0


def _modes_result(args: argparse.Namespace, rotor: RotorSpec) -> Any:
    method = getattr(args, "method", "mbs")
    if method == "mbs":
        from rotorsim.analysis import mbs_modes
        from rotorsim.build import build_model

        pair = richardson_from_args(args)
        if pair is not None:
            # The pair sets the bodies: the spec is rebuilt at N1 and N2.
            from rotorsim.analysis.extrapolate import richardson_modes

            return richardson_modes(rotor, args.speed, bodies=pair, n_modes=args.modes,
                                    linearisation=args.linearisation)
        return mbs_modes(build_model(rotor), args.speed, n_modes=args.modes,
                         linearisation=args.linearisation,
                         cyclic=False if getattr(args, "no_cyclic", False) else None)
    from rotorsim.compare.methods import reference_modes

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
    """Save a figure to ``path`` (150 dpi) atomically; :class:`CliError` if it cannot be."""
    try:
        save_figure(fig, path, dpi=150)
    except ValueError as exc:
        raise CliError(str(exc)) from None


def cmd_modes(args: argparse.Namespace) -> int:
    rotor = rotor_from_args(args)
    if args.method == "mbs" and periodic_cli.is_supported(rotor):
        if args.richardson is not None:
            raise CliError("--richardson with modes: not for a rotor on a support yet "
                           "(use stability --richardson, or richardson_modes)")
        return periodic_cli.modes_command(args, rotor, CliError)
    if args.analysis != "auto" or args.samples is not None:
        raise CliError("--analysis and --samples are for --method mbs of a rotor on a "
                       "fixed-frame support")
    pair = richardson_from_args(args)
    if pair is not None:
        if args.method != "mbs":
            raise CliError("--richardson extrapolates the MuJoCo chain: use it with --method mbs")
        # Shapes, plots and the JSON "bodies" are the finer chain's.
        rotor = rotor.with_bodies(pair[1])
    result = _modes_result(args, rotor)
    _mode_plots(args, rotor, result)
    if args.json:
        out = {"case": rotor.name, "speed_hz": args.speed, "bodies": rotor.blade.n_bodies,
               "method": args.method}
        if args.method == "fe":
            out["elements"] = args.elements
        if pair is not None:
            out["richardson_bodies"] = list(pair)
        summary = result.to_dict()
        out["modes"] = summary["modes"]
        for key in ("aperiodic", "n_aperiodic", "solver", "solver_notes", "unstable"):
            if key in summary:
                out[key] = summary[key]
        print(json.dumps(out, indent=1))
    else:
        disc = f"{args.elements} elements" if args.method == "fe" else _bodies(rotor)
        if pair is not None:
            disc = f"{pair[0]} and {pair[1]} bodies, Richardson-extrapolated"
        print(f"{rotor.name}: {rotor.n_blades} blade(s) x {disc}, "
              f"n = {args.speed:g} Hz, method {args.method}"
              + (f" ({getattr(result, 'method', None) or args.linearisation or 'transition'})"
                 if args.method == "mbs" else ""))
        print(result.table())
    for w in getattr(result, "warnings", lambda: [])():
        print(f"rotorsim: warning: {w}", file=sys.stderr)
    notes = getattr(result, "solver_notes", ())
    for note in _symmetry_notes(notes) + [n for n in notes if n.startswith(_PRINTED_NOTES)]:
        print(f"rotorsim: note: {note}", file=sys.stderr)
    return 0


def _range(text: str, name: str) -> tuple[float, ...]:
    """Speeds [Hz] separated by ':' (``A:B`` or ``START:STOP:STEP``), finite and non-negative."""
    parts = text.split(":")
    try:
        values = tuple(float(p) for p in parts)
    except ValueError:
        raise CliError(f"{name} must be numbers separated by ':', got {text!r}") from None
    if not all(math.isfinite(v) for v in values):
        raise CliError(f"{name} must be finite, got {text!r}")
    negative = [v for v in values if v < 0]
    if negative:
        raise CliError(f"{name} must be non-negative, got {negative[0]:g} in {text!r}")
    return values


def cmd_fan(args: argparse.Namespace) -> int:
    from rotorsim.analysis.fan import fan
    from rotorsim.analysis.sweep import speed_grid

    rotor = rotor_from_args(args)
    parts = _range(args.speeds, "--speeds")
    if len(parts) != 3:
        raise CliError(f"--speeds must be START:STOP:STEP, got {args.speeds!r}")
    speeds = speed_grid(*parts)
    options = {"n_modes": args.modes, "workers": args.workers, "progress": not args.quiet,
               "frame": args.frame, "analysis": args.analysis}
    pair = richardson_from_args(args)
    if pair is None:
        result = fan(rotor, speeds, **options)
    else:
        from rotorsim.analysis.extrapolate import richardson_fan

        if args.resonances:
            raise CliError("--resonances refines with extra solves of one chain; it does not "
                           "combine with --richardson")
        result, notes = richardson_fan(rotor, speeds, bodies=pair, **options)
        for note in notes:
            print(f"rotorsim: note: {note}", file=sys.stderr)
    for f in result.failed:
        print(f"rotorsim: warning: speed {f.speed_hz:g} Hz left out of the fan: {f.error}",
              file=sys.stderr)
    for note in _symmetry_notes([n for m in result.modes for n in m.solver_notes])[:1]:
        print(f"rotorsim: note: {note}", file=sys.stderr)
    resonances = ()
    if args.resonances:
        from rotorsim.analysis.fan import fan_resonances

        resonances = fan_resonances(rotor, result)
    if args.json:
        data = result.to_dict()
        frame = {m.frame for m in result.modes}
        if frame != {"rotating"}:
            data["frame"] = ",".join(sorted(frame))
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
            fig, _ = plot_shares(result, names.index(name), resonances=resonances)
            target = Path(args.shares_plot)
            if len(set(wanted)) > 1:
                target = target.with_name(f"{target.stem}-{name.replace(' ', '_')}{target.suffix}")
            _save(fig, str(target))
            # Several branches give several files, not the name asked for: say which.
            print(f"wrote {target} (shares of {name})", file=sys.stderr)
    if args.plot:
        fig, _ = result.plot(fmax=args.fmax)
        _save(fig, args.plot)
    n_amb = sum(int(b.ambiguous.any()) for b in result.branches)
    print(f"{rotor.name}: {len(result.branches)} branches over {len(result.speeds_hz)} speeds "
          f"({len(result.speeds_hz) - len(speeds) + len(result.failed)} added by refinement), "
          f"{n_amb} with ambiguous steps")
    for b in result.branches:
        g = float(b.growth_rate_per_s.max())
        flag = "  UNSTABLE" if g > GROWTH_THRESHOLD else ""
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
    if len(parts) != 2 or parts[0] < 0 or parts[1] <= parts[0]:
        raise CliError(f"--range must be A:B with 0 <= A < B, got {args.range!r}")
    bar = None if args.quiet or args.json else progress_bar(1, "scan")

    def progress(done: int, total: int) -> None:
        if bar is not None:
            progress_bar(total, "scan")(done)

    options = {"case": rotor.name, "step_hz": args.step, "n_modes": args.modes,
               "progress": progress, "analysis": args.analysis, "n_samples": args.samples}
    pair = richardson_from_args(args)
    if pair is not None:
        from rotorsim.analysis.extrapolate import richardson_stability

        result = richardson_stability(rotor, (parts[0], parts[1]), bodies=pair, **options)
    else:
        result = stability(build_model(rotor), (parts[0], parts[1]), **options)
    for w in result.warnings:
        print(f"rotorsim: warning: {w}", file=sys.stderr)
    if args.json:
        print(json.dumps(result.to_dict(), indent=1))
        return 0

    print(f"{rotor.name}: speeds {parts[0]:g}-{parts[1]:g} Hz, least stable eigenvalue of "
          "the whole system")
    for line in periodic_cli.stability_lines(result):
        print(line)
    if not result.bands:
        solved = result.scan_growth[np.isfinite(result.scan_growth)]
        if not solved.size:
            raise CliError(f"stability of {rotor.name}: the analysis failed at every scan speed, "
                           f"e.g. {result.failed[0][0]:g} Hz: {result.failed[0][1]}")
        state = "stable" if not result.failed else "stable at every speed that was solved"
        print(f"  {state}: no unstable band in range (largest growth rate "
              f"{solved.max():+.3e} 1/s)")
    for k, band in enumerate(result.bands, 1):
        onset = ("unstable from the range start" if band.open_start
                 else f"onset {band.onset_hz:.3f} Hz")
        end = "to the range end" if band.end_hz is None else f"end {band.end_hz:.3f} Hz"
        freq = "" if band.frequency_hz is None else f" at {band.frequency_hz:.3f} Hz"
        if band.frequency_fixed_hz is not None and band.frequency_hz is not None:
            freq = (f" at {band.frequency_fixed_hz:.3f} Hz fixed frame "
                    f"({band.frequency_hz:.3f} Hz rotating)")
        print(f"  band {k}: {onset}, {end}; peak growth {band.peak_growth_per_s:+.3f} 1/s "
              f"at n = {band.peak_speed_hz:.3f} Hz; unstable mode {band.mode}{freq}")
    return 0


class _Parser(argparse.ArgumentParser):
    """argparse with the project's one-line errors (its subcommand parsers inherit it)."""

    def error(self, message: str) -> NoReturn:
        # One line, as for every other bad input: the usage is one --help away.
        self.exit(2, f"rotorsim: error: {message} (see '{self.prog} --help')\n")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(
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
    p.add_argument("--linearisation", choices=["transition", "inverse", "analytic_vel"],
                   default=None,
                   help="MuJoCo FD path for --method mbs (default analytic_vel: analytic "
                        "velocity terms, position differences only, 3-10x cheaper than "
                        "transition; a rotor on a support: transition)")
    p.add_argument("--no-cyclic", action="store_true",
                   help="--method mbs: no cyclic symmetry of identical blades (all DOFs "
                        "differenced, one eigenproblem; to check the per-nodal-diameter "
                        "solution, docs/linearisation.md)")
    p.add_argument("--json", action="store_true", help="one JSON object on stdout")
    p.add_argument("--plot", metavar="FILE.png", help="bar chart of the frequencies")
    p.add_argument("--shape", type=count("--shape"), metavar="I",
                   help="mode number (1 = lowest) for --shape-plot / --snapshot")
    p.add_argument("--shape-plot", metavar="FILE.png",
                   help="span-wise u, v, w, alpha of mode I per blade")
    p.add_argument("--snapshot", metavar="FILE.png", help="3-D snapshot of mode I (mbs)")
    add_richardson_option(p)
    periodic_cli.add_analysis_options(p)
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
    add_richardson_option(p)
    periodic_cli.add_analysis_options(p, frame=True)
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
    add_richardson_option(p)
    periodic_cli.add_analysis_options(p)
    p.set_defaults(func=cmd_stability)

    sim_commands.register(sub)
    validate_command.register(sub)
    map_command.register(sub)
    return parser


# A value that starts with '-' and a digit or '.': -1:1:0.5, -1,2, -.5, -1e3, -inf.
_DASH_VALUE = re.compile(r"-(\.?\d|inf|nan)", re.IGNORECASE)


def _dash_values(parser: argparse.ArgumentParser, argv: list[str]) -> list[str]:
    """``--speeds -1:1:0.5`` as ``--speeds=-1:1:0.5``, so such values reach our own checks.

    argparse reads a token starting with '-' as an option unless it is a
    plain negative number, and fails with "expected one argument" for
    ranges and windows such as ``-1:1:0.5``, naming neither field nor value.
    Only options of the chosen subcommand that take one value are joined.
    """
    subs = next((a.choices for a in parser._actions  # noqa: SLF001 - no public accessor
                 if isinstance(a, argparse._SubParsersAction)), {})  # noqa: SLF001
    out: list[str] = []
    takes_value: set[str] = set()
    i = 0
    while i < len(argv):
        tok = argv[i]
        if tok == "--":
            return out + argv[i:]
        if not takes_value and tok in subs:
            takes_value = {o for a in subs[tok]._actions  # noqa: SLF001
                           if a.nargs is None for o in a.option_strings}
        elif tok in takes_value and i + 1 < len(argv):
            value = argv[i + 1]
            if _DASH_VALUE.match(value):
                # -oVALUE for a short option: argparse would keep the '=' of -o=VALUE.
                out.append(f"{tok}={value}" if tok.startswith("--") else tok + value)
            else:
                out += [tok, value]
            i += 2
            continue
        out.append(tok)
        i += 1
    return out


def _one_line(exc: BaseException) -> str:
    """The message of ``exc`` on one line (an ``OSError`` as 'FILE: reason')."""
    if isinstance(exc, OSError) and exc.filename is not None and exc.strerror:
        text = f"{exc.filename}: {exc.strerror}"
    else:
        text = str(exc) or type(exc).__name__
    return "; ".join(line.strip() for line in text.splitlines() if line.strip())


def _stdout_to_devnull() -> None:
    """Point the stdout descriptor at /dev/null after the reader went away.

    Python flushes ``sys.stdout`` once more at exit; without this that
    flush fails too and prints "Exception ignored ... BrokenPipeError".
    """
    try:
        fd = sys.stdout.fileno()
    except (AttributeError, OSError, ValueError):
        return  # not a real file (captured output): nothing flushes it at exit
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, fd)
    os.close(devnull)


def _run(argv: Sequence[str] | None) -> int:
    parser = build_parser()
    try:
        args = parser.parse_args(_dash_values(parser, list(sys.argv[1:] if argv is None
                                                           else argv)))
        if getattr(args, "speed", None) is not None and args.speed < 0:
            parser.error(f"--speed must be non-negative, got {args.speed}")
    except SystemExit as exc:  # argparse: --help (0) or bad arguments (2, one line)
        return 0 if exc.code is None else int(exc.code)
    try:
        return int(args.func(args) or 0)
    except BrokenPipeError:
        raise  # stdout closed: handled quietly by main, not a user error
    except (SpecError, CliError, AnalysisError, ValueError, OSError) as exc:
        print(f"rotorsim: error: {_one_line(exc)}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("rotorsim: interrupted", file=sys.stderr)
        return 130


def main(argv: Sequence[str] | None = None) -> int:
    """Run the CLI; returns the exit status.

    Parameters
    ----------
    argv : sequence of str, optional
        Arguments without the program name (default ``sys.argv[1:]``).

    Returns
    -------
    int
        0 on success; 2 for bad input, an unwritable output or an analysis
        that cannot give a sure answer (one line on stderr, nothing
        half-written left behind); 130 when interrupted; 1, silently, when
        the reader of stdout went away (``rotorsim info LOG | head``).
    """
    try:
        status = _run(argv)
        sys.stdout.flush()  # now, not at exit, so that a closed pipe is caught here
    except BrokenPipeError:
        _stdout_to_devnull()
        return 1
    return status
