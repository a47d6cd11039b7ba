"""CLI subcommands ``simulate``, ``replay`` and ``info`` of :mod:`rotorsim.sim`.

Errors are raised as ``ValueError`` / ``SpecError`` with one clear line;
``rotorsim.cli.main`` prints them and exits with status 2.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path
from typing import Any

from rotorsim.cli.args import (
    add_model_options,
    count,
    number,
    output_error,
    rotor_from_args,
    save_figure,
)

__all__ = ["register"]


def _window(text: str) -> tuple[float, float]:
    try:
        t0, t1 = (float(p) for p in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"--window must be T0,T1 in seconds, got {text!r}") \
            from None
    if not (math.isfinite(t0) and math.isfinite(t1) and t1 > t0):
        raise argparse.ArgumentTypeError(f"--window needs finite T0 < T1, got {text!r}")
    return t0, t1


def cmd_simulate(args: argparse.Namespace) -> int:
    """Run :func:`rotorsim.sim.simulate` and print a summary."""
    from rotorsim.sim.simulate import simulate

    rotor = rotor_from_args(args)
    model = sim_model_from_args(args)
    out = Path(args.out) if args.out else Path("logs") / f"{rotor.name}-{args.speed:g}hz.mcap"
    try:
        res = simulate(rotor, args.speed, args.duration, spinup_s=args.spinup, hold_s=args.hold,
                       perturb=args.perturb, dt=args.dt, integrator=args.integrator,
                       log_every=args.log_every, max_hub_m=args.max_hub,
                       max_angle_rad=args.max_angle, start=args.start, out=out,
                       progress=not args.quiet, model=model, linear=not args.no_linear)
    except OSError as exc:  # the only file simulate writes is the log
        raise ValueError(output_error(out, exc)) from None
    disc, lin = res.discretisation, res.linear
    assert disc is not None and lin is not None
    summary = {"status": res.status, "reason": res.reason, "log": str(out), "steps": res.steps,
               "dt_s": res.dt, "integrator": res.integrator, "samples": int(res.time.size),
               "end_time_s": float(res.time[-1]), "perturb": res.perturb,
               "perturb_time_s": res.perturb_time_s, "wall_s": res.wall_s,
               "sim_s_per_wall_s": res.sim_per_wall, "discretisation": disc.to_dict(),
               **lin.to_dict()}
    if args.json:
        print(json.dumps(summary, indent=1, allow_nan=False))
    else:
        print(f"{rotor.name} at {args.speed:g} Hz: {res.status}"
              + (f" ({res.reason})" if res.reason else "")
              + f"; {res.steps} steps of {res.dt:.4g} s ({res.integrator}), "
                f"{res.sim_per_wall:.3g} sim-s/s; log {out}")
        print(f"model {disc.describe()}; linear growth "
              + (f"{lin.rate_per_s:.5g} 1/s" if lin.ok else f"{lin.status} ({lin.note})"))
    return 130 if res.status == "interrupted" else 0


def sim_model_from_args(args: argparse.Namespace) -> str:
    """``--model``; by default ``full`` when ``--bodies`` or ``--dofs`` is given, else ``reduced``.

    Explicit ``--bodies`` / ``--dofs`` choose the discretisation themselves,
    so they override the reduced default; ``--model reduced`` with them
    applies the reduction rule to the rotor they give.
    """
    if args.model is not None:
        return str(args.model)
    return "full" if (getattr(args, "bodies", None) or getattr(args, "dofs", None)) \
        else "reduced"


def cmd_replay(args: argparse.Namespace) -> int:
    """Replay a log: growth fit, optional plot and video.

    A ``--window`` outside the log, or one too short to fit, is an error
    (before anything is written); without ``--window`` a log that ends
    before the perturbation is replayed with a warning and no growth rate.
    A window that starts in the spin-up or before the perturbation is
    fitted with a warning. No NaN is ever printed.
    """
    from rotorsim.sim.replay import replay

    res = replay(args.log, window=args.window, bin_s=args.bin)
    if args.window is not None and not res.fit.ok:
        raise ValueError(f"--window {args.window[0]:g},{args.window[1]:g}: {res.fit.note}")
    for warning in res.fit_warnings():
        print(f"rotorsim: warning: {warning}", file=sys.stderr)
    if args.plot:
        fig, _ = res.plot()
        save_figure(fig, args.plot, dpi=120)
    if args.video:
        try:
            res.video(args.video, fps=args.fps, speed=args.video_speed)
        except OSError as exc:
            raise ValueError(output_error(args.video, exc)) from None
    if args.json:
        # allow_nan=False: a NaN that slipped into the summary is an error, not invalid JSON.
        print(json.dumps(res.to_dict(), indent=1, allow_nan=False))
    else:
        t0, t1 = res.fit_window_s
        print(f"{res.path}: {res.rotor.name} at {res.speed_hz:g} Hz, status {res.status}"
              + (" (truncated)" if res.truncated else "")
              + f", {res.time.size} samples over {res.duration_s:.4g} s")
        if res.fit.ok:
            print(f"growth rate {res.growth_rate_per_s:.5g} 1/s fitted over {t0:.4g} .. "
                  f"{t1:.4g} s (rms log residual {res.fit.rms_log_residual:.3g})")
        else:
            print(f"growth rate not fitted: {res.fit.note}")
        lin = res.linear
        print("linear growth rate of the simulated model "
              + (f"{lin.rate_per_s:.5g} 1/s" if lin.ok else f"unknown: {lin.status} "
                 f"({lin.note})"))
        for name in ("plot", "video"):
            if getattr(args, name):
                print(f"wrote {getattr(args, name)}")
    return 0


def cmd_info(args: argparse.Namespace) -> int:
    """Print a log's channels, message counts, time span and metadata."""
    from rotorsim.sim.log import log_info

    info = log_info(args.log)
    if args.json:
        print(json.dumps(info, indent=1))
        return 0
    span = info["time_span_s"]
    print(f"{info['path']}: {info['chunks']} chunks"
          + (", TRUNCATED (no footer)" if info["truncated"] else "")
          + (f", {span[0]:.6g} .. {span[1]:.6g} s" if span else ", no messages"))
    print(f"{'topic':<26} {'schema':<26} {'messages':>9}")
    for topic, c in info["channels"].items():
        print(f"{topic:<26} {c['schema']:<26} {c['messages']:>9}")
    for name, size in info["attachments"].items():
        print(f"attachment {name}: {size} bytes")
    for name, md in info["metadata"].items():
        print(f"[{name}]")
        for k, v in md.items():
            print(f"  {k} = {v}")
    return 0


def register(sub: Any) -> None:
    """Add ``simulate``, ``replay`` and ``info`` to an argparse subparsers object."""
    p = sub.add_parser("simulate", help="spin up, perturb and simulate; log to MCAP")
    p.add_argument("case", metavar="CASE")
    p.add_argument("--speed", type=number("--speed", sign="non-negative"), required=True,
                   metavar="HZ",
                   help="rotor speed n [Hz]")
    p.add_argument("--duration", type=number("--duration", sign="positive"), required=True,
                   metavar="S", help="total simulated time from t = 0 [s]")
    p.add_argument("--spinup", type=number("--spinup", sign="non-negative"), default=5.0,
                   metavar="S",
                   help="spin-up ramp of the drive target [s] (default 5)")
    p.add_argument("--start", choices=["rest", "equilibrium"], default="rest",
                   help="spin up from rest (default), or start at speed in the spun-up "
                        "equilibrium (blades on free hinges; --spinup unused)")
    p.add_argument("--hold", type=number("--hold", sign="non-negative"), default=0.5,
                   metavar="S",
                   help="hold at speed before the perturbation [s] (default 0.5)")
    p.add_argument("--perturb", default="auto", metavar="P",
                   help="auto | none | hub:IMPULSE_Ns[:DIRECTION_deg] | lag:BLADE:RAD "
                        "(default auto: hub:10 where the hub moves, else lag:0:0.01)")
    p.add_argument("--dt", type=number("--dt", sign="positive"), metavar="S",
                   help="time step [s] (default 0.5 / omega_max, see docs/simulation.md)")
    p.add_argument("--integrator", choices=["rk4", "euler", "implicit", "implicitfast"],
                   default="rk4", help="MuJoCo integrator (default rk4)")
    add_model_options(p)
    p.add_argument("--model", choices=["reduced", "full"],
                   help="reduced: the default chain for time simulation where it is valid "
                        "(rotor4-soft: 20 lag bodies per blade, RK4 at 1 / omega_max); full: "
                        "the case as described (default: full with --bodies/--dofs, else "
                        "reduced; docs/simulation.md)")
    p.add_argument("--no-linear", action="store_true",
                   help="do not compute the linear growth rate of the simulated model")
    p.add_argument("--log-every", type=count("--log-every"), metavar="N",
                   help="steps between logged samples (default: about 20 ms)")
    p.add_argument("--max-hub", type=number("--max-hub", sign="positive"), default=1.0,
                   metavar="M", help="hub displacement bound [m] (default 1)")
    p.add_argument("--max-angle", type=number("--max-angle", sign="positive"), default=1.0,
                   metavar="RAD", help="joint angle bound [rad] (default 1)")
    p.add_argument("--out", metavar="FILE.mcap",
                   help="log file (default logs/CASE-SPEEDhz.mcap)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument("--json", action="store_true", help="summary as one JSON object")
    p.set_defaults(func=cmd_simulate)

    p = sub.add_parser("replay", help="growth rate, plot and video of a simulation log")
    p.add_argument("log", metavar="LOG")
    p.add_argument("--plot", metavar="FILE.png", help="hub motion and blade lag vs time")
    p.add_argument("--video", metavar="FILE.mp4|.gif", help="offscreen rendering of the run")
    p.add_argument("--fps", type=number("--fps", sign="positive"), default=30.0,
                   help="video frames per second (default 30)")
    p.add_argument("--video-speed", type=number("--video-speed", sign="positive"), default=1.0,
                   metavar="X", help="simulated seconds per video second (default 1)")
    p.add_argument("--window", type=_window, metavar="T0,T1",
                   help="fit window [s] (default: second half after the perturbation)")
    p.add_argument("--bin", type=number("--bin", sign="positive"), default=0.5, metavar="S",
                   help="bin width of the envelope peaks [s] (default 0.5)")
    p.add_argument("--json", action="store_true", help="one JSON object on stdout")
    p.set_defaults(func=cmd_replay)

    p = sub.add_parser("info", help="channels, message counts, time span, metadata of a log")
    p.add_argument("log", metavar="LOG")
    p.add_argument("--json", action="store_true", help="one JSON object on stdout")
    p.set_defaults(func=cmd_info)
