"""``rotorsim validate``: our FE, MuJoCo chain and analytic models against the paper's tables.

For Tables 7-10 each row is matched by label (:func:`rotorsim.reference.tables.match_modes`)
to our FE (32 elements, midpoint rule) and our MBS (32 bodies) and checked:

- FE vs printed GYRBLAD within :data:`FE_ATOL_HZ` (Table 8 rows 31-34 excepted,
  :data:`EXCEPTED`);
- MBS vs SIMPACK within 0.02 % plus half a printed digit at n = 0, 0.3 % at speed;
- |MBS - GYRBLAD| no larger than |SIMPACK - GYRBLAD| plus 0.05 percentage points.

Table 6 (double pendulum): the closed form linearised about the unstretched
geometry with c = 1 Hz within half a printed digit of the ANALYTICAL column;
MuJoCo's chain (stretched equilibrium) against the same closed form
linearised about the stretched state. Then a convergence study of the chain
(32, 64, 128 bodies) and the gyroscopic resonances of the single blade's fan
(:mod:`rotorsim.compare.resonance_fe`). Last, ground resonance: the Hammond
(1974) cases on their fixed-frame support against Coleman and Feingold's
model and the Deutsch boundary (:mod:`rotorsim.validate.ground`). Then the
real rotors: the non-uniform and hinged fixtures and the FEMBS columns
(:mod:`rotorsim.validate.real`). See ``docs/validation.md``.

The package: :mod:`~rotorsim.validate.results` (tolerances and the frozen results),
:mod:`~rotorsim.validate.checks` (the computations), :mod:`~rotorsim.validate.report`
(the Markdown and CSV report; its figures come from :mod:`rotorsim.plotting.validate`,
loaded by :meth:`ValidationReport.plot_files`).
"""

from rotorsim.validate.checks import (
    check_table,
    check_table6,
    convergence_case,
    run_validation,
)
from rotorsim.validate.ground import GroundResonanceCheck, GroundRow, check_ground_resonance
from rotorsim.validate.real import RealRotorCheck, RealRow, check_real_rotors
from rotorsim.validate.report import report_files, write_report
from rotorsim.validate.results import (
    EXCEPTED,
    FAN_SPEEDS_HZ,
    FE_ATOL_HZ,
    GYRBLAD_MARGIN_PP,
    MBS_REST_ATOL_HZ,
    MBS_REST_RTOL,
    MBS_SPIN_RTOL,
    RATIO_RANGE,
    STRETCHED_ATOL_HZ,
    TABLE6_ATOL_HZ,
    ConvergenceCase,
    RowCheck,
    Table6Check,
    Table6RowCheck,
    TableCheck,
    ValidationReport,
)

__all__ = [
    "EXCEPTED",
    "FAN_SPEEDS_HZ",
    "FE_ATOL_HZ",
    "GYRBLAD_MARGIN_PP",
    "MBS_REST_ATOL_HZ",
    "MBS_REST_RTOL",
    "MBS_SPIN_RTOL",
    "RATIO_RANGE",
    "STRETCHED_ATOL_HZ",
    "TABLE6_ATOL_HZ",
    "ConvergenceCase",
    "GroundResonanceCheck",
    "GroundRow",
    "RealRotorCheck",
    "RealRow",
    "RowCheck",
    "Table6Check",
    "Table6RowCheck",
    "TableCheck",
    "ValidationReport",
    "check_ground_resonance",
    "check_real_rotors",
    "check_table",
    "check_table6",
    "convergence_case",
    "report_files",
    "run_validation",
    "write_report",
]
