"""Comparison of the MBS chain with the independent references.

- :mod:`rotorsim.compare.methods`: modes by method name (``mbs`` is the
  analyses' own; ``fe`` and ``analytic`` the references');
- :mod:`rotorsim.compare.resonance_fe`: the gyroscopic resonances of the
  paper's Fig. 5 on FE and MBS fan diagrams.

May import the analyses and the references alike; the references never
import it.
"""
