"""Small helpers shared by several test modules (``from tests.helpers import ...``)."""

from __future__ import annotations

import contextlib
from collections.abc import Iterator

from rotorsim.common.modes import Modes


def freq_of(result: Modes, family: str, order: int) -> float:
    """The one frequency [Hz] of ``result`` labelled (family, order); fails if not exactly one."""
    hits = [f for f, lab in zip(result.frequencies_hz, result.labels, strict=True)
            if lab is not None and (lab.family, lab.order) == (family, order)]
    assert len(hits) == 1, (family, order, [(lab.family, lab.order) for lab in result.labels])
    return float(hits[0])


@contextlib.contextmanager
def counted_fe_products() -> Iterator[list[int]]:
    """Count the operator products of the FE's Arnoldi solves in the block (``[n]``)."""
    from rotorsim.reference import fe_solve

    operator = fe_solve.spla.LinearOperator
    count = [0]

    def counting(shape, matvec, dtype):  # noqa: ANN001, ANN202
        def counted(x):  # noqa: ANN001, ANN202
            count[0] += 1
            return matvec(x)
        return operator(shape, matvec=counted, dtype=dtype)

    fe_solve.spla.LinearOperator = counting
    try:
        yield count
    finally:
        fe_solve.spla.LinearOperator = operator
