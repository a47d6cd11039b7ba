"""What the MBS analyses and the independent references share, owned by neither.

- :mod:`rotorsim.common.modes`: :class:`~rotorsim.common.modes.Modes`, the one
  modal result of every method (MBS, FE, analytic);
- :mod:`rotorsim.common.labels`: mode labels (family, order, nodal diameter,
  whirl) from energy shares and blade-to-blade phase;
- :mod:`rotorsim.common.eigsolve`: eigen-solvers that always answer, and the
  growth-rate thresholds;
- :mod:`rotorsim.common.search`: one-dimensional searches over rotor speed.

Imports only numpy, scipy, :mod:`rotorsim.spec`, :mod:`rotorsim.errors`,
:mod:`rotorsim.blas` and itself (a result's ``.plot*()`` methods excepted,
which import their figure lazily).
"""
