"""CLI subcommand ``validate``: reproduce the paper's tables and write the report."""

from __future__ import annotations

import argparse
import sys
from typing import Any

__all__ = ["register"]


def cmd_validate(args: argparse.Namespace) -> int:
    """``rotorsim validate``: run, write the report, print the summary; 1 on any failure."""
    # Looked up on the package when the command runs (tests replace run_validation there).
    from rotorsim import validate

    def say(msg: str) -> None:
        if not args.quiet:
            print(f"validate: {msg}", file=sys.stderr, flush=True)

    report = validate.run_validation(fast=args.fast, progress=say)
    paths = validate.write_report(report, args.out)
    for line in report.summary():
        print(line)
    say(f"wrote {len(paths)} files to {args.out}")
    return 0 if report.passed else 1


def register(sub: Any) -> None:
    """Add the ``validate`` subcommand to an argparse subparsers object."""
    p = sub.add_parser("validate", help="reproduce the paper's tables; write a report")
    p.add_argument("--out", default="validation", metavar="DIR",
                   help="report directory (default validation/)")
    p.add_argument("--fast", action="store_true",
                   help="the CI subset (< 60 s): MBS of Tables 7 and 9, FE of all")
    p.add_argument("--quiet", action="store_true", help="no progress on stderr")
    p.set_defaults(func=cmd_validate)
