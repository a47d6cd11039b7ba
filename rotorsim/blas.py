"""One BLAS thread for the numerical kernels, cheaply.

Multi-threaded OpenBLAS on a busy 2-core machine was measured up to 80x
slower on rotorsim's eigen-solves, and thread counts change the last digits
of results; so eigen-solves and sweep workers run on one BLAS thread. The
controller is built once: ``threadpoolctl.threadpool_limits`` rescans the
loaded libraries on every call (about 1 ms).
"""

from __future__ import annotations

import contextlib
import functools
from collections.abc import Iterator

import threadpoolctl

__all__ = ["one_blas_thread"]


@functools.cache
def _controller() -> threadpoolctl.ThreadpoolController:
    return threadpoolctl.ThreadpoolController()


@contextlib.contextmanager
def one_blas_thread() -> Iterator[None]:
    """Context in which BLAS/OpenMP libraries use one thread."""
    with _controller().limit(limits=1):
        yield
