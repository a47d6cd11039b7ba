"""Time simulation of rotors, MCAP logs of the runs, and their replay.

:func:`simulate` spins a rotor up through its drive governor, holds it at
speed, perturbs it and integrates the free response, logging to MCAP
(:mod:`rotorsim.sim.log`, ``docs/log-format.md``); :func:`replay` reads a log
back, rebuilds the model from it and fits the growth rate of the hub motion.
See ``docs/simulation.md`` for the phases, perturbations and time-step rule,
and for the reduced chain :func:`simulate` integrates by default
(:func:`sim_discretisation`) and the linear growth rate of the simulated
model it logs (:class:`LinearGrowth`).
"""

from rotorsim.sim.discretisation import SimDiscretisation, sim_discretisation
from rotorsim.sim.lineargrowth import LinearGrowth, linear_growth
from rotorsim.sim.log import LogData, LogWriter, log_info, read_log
from rotorsim.sim.replay import GrowthFit, ReplayResult, fit_growth, replay
from rotorsim.sim.simulate import INTEGRATORS, Perturbation, SimResult, simulate

__all__ = [
    "INTEGRATORS",
    "GrowthFit",
    "LinearGrowth",
    "LogData",
    "LogWriter",
    "Perturbation",
    "ReplayResult",
    "SimDiscretisation",
    "SimResult",
    "fit_growth",
    "linear_growth",
    "log_info",
    "read_log",
    "replay",
    "sim_discretisation",
    "simulate",
]
