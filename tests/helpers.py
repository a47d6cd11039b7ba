"""Small helpers shared by several test modules (``from tests.helpers import ...``)."""

from __future__ import annotations

from rotorsim.common.modes import Modes


def freq_of(result: Modes, family: str, order: int) -> float:
    """The one frequency [Hz] of ``result`` labelled (family, order); fails if not exactly one."""
    hits = [f for f, lab in zip(result.frequencies_hz, result.labels, strict=True)
            if lab is not None and (lab.family, lab.order) == (family, order)]
    assert len(hits) == 1, (family, order, [(lab.family, lab.order) for lab in result.labels])
    return float(hits[0])
