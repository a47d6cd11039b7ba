"""Small helpers shared by several test modules (``from tests.helpers import ...``)."""

from __future__ import annotations

import contextlib
from collections.abc import Callable, Iterator

import numpy as np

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


def mathieu_system(delta: float, eps: float, damping: float = 0.0
                   ) -> Callable[[np.ndarray], np.ndarray]:
    """x'' + c x' + (delta + eps cos t) x = 0 as a vectorized A(t) [1/s], period 2 pi."""
    def a(t):  # noqa: ANN001, ANN202
        t = np.asarray(t, dtype=float)
        out = np.zeros(t.shape + (2, 2))
        out[..., 0, 1] = 1.0
        out[..., 1, 0] = -(delta + eps * np.cos(t))
        out[..., 1, 1] = -damping
        return out
    return a
