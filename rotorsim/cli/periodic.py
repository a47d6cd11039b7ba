"""CLI pieces for rotors on a fixed-frame support: the analysis options and their printing.

``modes``, ``stability`` and ``fan`` take ``--analysis`` (``auto``, ``rotating``,
``multiblade``, ``floquet``) and ``--samples`` (Floquet's azimuth samples per
revolution); ``fan`` takes ``--frame``. A rotor without a support is
analysed as it always was (in the rotating frame) and these options may only
say so.
"""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any

from rotorsim.cli.args import count
from rotorsim.spec import RotorSpec

__all__ = ["ANALYSIS_CHOICES", "add_analysis_options", "is_supported", "modes_command",
           "stability_lines"]

ANALYSIS_CHOICES = ("auto", "rotating", "multiblade", "floquet")


def add_analysis_options(p: argparse.ArgumentParser, *, frame: bool = False) -> None:
    """``--analysis`` and ``--samples`` (and ``--frame`` for fans)."""
    p.add_argument("--analysis", choices=ANALYSIS_CHOICES, default="auto",
                   help="rotor on a support: the linear analysis (default auto: measured)")
    # 8: rotorsim.analysis.periodic_setup.MIN_SAMPLES (not imported: it loads MuJoCo).
    p.add_argument("--samples", type=count("--samples", 8), default=None, metavar="M",
                   help="Floquet: azimuth samples per revolution (default 24, at least 8)")
    if frame:
        p.add_argument("--frame", choices=("rotating", "fixed"), default=None,
                       help="frame of the frequencies (default: fixed for a rotor on a "
                            "support, the Coleman diagram; rotating otherwise)")


def is_supported(rotor: RotorSpec) -> bool:
    """Whether the rotor sits on a fixed-frame support (its model has ``support/...`` joints)."""
    return getattr(rotor, "support", None) is not None


def modes_command(args: argparse.Namespace, rotor: RotorSpec, error: type[Exception]) -> int:
    """``rotorsim modes`` of a rotor on a support: both frames, the analysis and why."""
    from rotorsim.analysis.periodic import N_SAMPLES, periodic_modes
    from rotorsim.build import build_model

    for opt in ("shape", "shape_plot", "snapshot"):
        if getattr(args, opt, None):
            raise error(f"--{opt.replace('_', '-')} is not available for a rotor on a support "
                        "(its modes are periodic, not one shape)")
    if args.linearisation not in (None, "transition"):
        raise error("a rotor on a support is linearised on the transition path only "
                    "(--linearisation transition)")
    res = periodic_modes(build_model(rotor), args.speed, analysis=args.analysis,
                         n_modes=args.modes,
                         n_samples=N_SAMPLES if args.samples is None else args.samples)
    if args.plot:
        from rotorsim.cli.args import save_figure

        fig, _ = res.to_modes("fixed").plot()
        try:
            save_figure(fig, args.plot, dpi=150)
        except ValueError as exc:
            raise error(str(exc)) from None
    if args.json:
        out: dict[str, Any] = {"case": rotor.name, "method": "mbs"}
        out.update(res.to_dict())
        print(json.dumps(out, indent=1))
    else:
        print(f"{rotor.name}: {rotor.n_blades} blade(s) on a fixed-frame support, "
              f"n = {args.speed:g} Hz")
        print(f"analysis: {res.analysis} ({res.reason})")
        if res.floquet:
            fl = res.floquet
            extra = ("" if fl.get("samples_change_per_s") is None
                     else f", {fl['samples_change_per_s']:.1e} 1/s from M/2 samples")
            print(f"Floquet: M = {fl['samples']} azimuth samples, {fl['steps']} Magnus steps "
                  f"({fl.get('method', 'magnus6')}) per revolution; exponents change "
                  f"{fl['change_per_s']:.1e} 1/s on step refinement{extra}; largest "
                  f"|multiplier| {fl['max_multiplier']:.6f}")
        print("frequencies in the fixed and the rotating frame (share: energy of the dominant "
              "harmonic there)")
        print(res.table())
    for w in res.warnings:
        print(f"rotorsim: warning: {w}", file=sys.stderr)
    for w in res.unstable():
        print(f"rotorsim: warning: {w}", file=sys.stderr)
    return 0


def stability_lines(result: Any) -> list[str]:
    """The analysis line of ``rotorsim stability`` (empty for rotors without a support)."""
    if not result.analysis_reason or result.analysis == "rotating" and \
            result.analysis_reason.startswith("no fixed-frame support"):
        return []
    return [f"  analysis: {result.analysis} ({result.analysis_reason})"]
