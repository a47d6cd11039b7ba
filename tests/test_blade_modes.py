"""The core acceptance: the Princeton blade's MBS frequencies against Tables 7 and 9."""

from __future__ import annotations

import numpy as np
import pytest

from rotorsim import equilibrium, linearise, mbs_modes, modes
from rotorsim.reference.tables import match_modes, read_table

N_MODES = 17


@pytest.fixture(scope="module")
def blade_modes(blade_model):
    return {n: mbs_modes(blade_model, n, n_modes=N_MODES) for n in (0.0, 6.0)}


def _matched(table, result):
    pairs = match_modes(read_table(table), list(result.labels), list(result.frequencies_hz))
    assert all(f is not None for _, f in pairs), [r for r, f in pairs if f is None]
    return pairs


def test_table7_simpack_column_within_002_percent(blade_modes):
    pairs = _matched("table7_blade_n0", blade_modes[0.0])
    assert len(pairs) == N_MODES
    for row, f in pairs:
        # Table 7 is printed to 4 decimals: 0.02 % plus half a printed digit.
        np.testing.assert_allclose(f, row.simpack_hz, rtol=2e-4, atol=0.5e-4,
                                   err_msg=f"{row.family} {row.order}")


def test_table9_simpack_and_gyrblad(blade_modes):
    pairs = _matched("table9_blade_n6", blade_modes[6.0])
    assert len(pairs) == N_MODES
    for row, f in pairs:
        np.testing.assert_allclose(f, row.simpack_hz, rtol=3e-3, atol=0.0,
                                   err_msg=f"{row.family} {row.order}")
        ours = abs(f / row.gyrblad_hz - 1) * 100
        simpack = abs(row.simpack_hz / row.gyrblad_hz - 1) * 100
        assert ours <= simpack + 0.05, (row, f, ours, simpack)


def test_labels_cover_every_row_once(blade_modes):
    for table, n in (("table7_blade_n0", 0.0), ("table9_blade_n6", 6.0)):
        labs = {(lab.family, lab.order) for lab in blade_modes[n].labels}
        rows = {(r.family, r.order) for r in read_table(table)}
        assert labs == rows


@pytest.mark.parametrize("speed", [0.0, 6.0])
def test_transition_and_inverse_paths_agree(blade_model, speed):
    eq = equilibrium(blade_model, speed)
    f_t = modes(linearise(blade_model, eq, linearisation="transition"), N_MODES).frequencies_hz
    f_i = modes(linearise(blade_model, eq, linearisation="inverse"), N_MODES).frequencies_hz
    np.testing.assert_allclose(f_t, f_i, rtol=1e-4, atol=0.0)


@pytest.mark.parametrize("speed", [0.0, 6.0])
@pytest.mark.parametrize("method", ["transition", "inverse"])
def test_frequencies_insensitive_to_fd_step(blade_model, speed, method):
    eq = equilibrium(blade_model, speed)
    ref = modes(linearise(blade_model, eq, linearisation=method, eps=1e-6), N_MODES).frequencies_hz
    for eps in (1e-5, 1e-7, 1e-8):
        f = modes(linearise(blade_model, eq, linearisation=method, eps=eps), N_MODES).frequencies_hz
        np.testing.assert_allclose(f, ref, rtol=1e-5, atol=0.0, err_msg=f"eps={eps}")


def test_log_eigenvalues_integrator_error_below_1e5(blade_model):
    """log(z)/dt carries the Euler step's error; halving dt shows it is < 1e-5."""
    eq = equilibrium(blade_model, 6.0)
    lin = linearise(blade_model, eq, linearisation="transition", dt=1e-5)
    f_log = modes(lin, N_MODES, eigen_method="log").frequencies_hz
    f_half = modes(linearise(blade_model, eq, linearisation="transition", dt=0.5e-5), N_MODES,
                   eigen_method="log").frequencies_hz
    f_exact = modes(lin, N_MODES).frequencies_hz
    # Error ~ dt^2: the dt-halving difference is 3/4 of the error at dt.
    np.testing.assert_allclose(f_log, f_half, rtol=1e-5, atol=0.0)
    np.testing.assert_allclose(f_log, f_exact, rtol=1e-5, atol=0.0)


def test_exact_recovery_has_no_spurious_growth(blade_model):
    eq = equilibrium(blade_model, 6.0)
    lin = linearise(blade_model, eq, linearisation="transition")
    exact = modes(lin, N_MODES)
    log = modes(lin, N_MODES, eigen_method="log")
    # An undamped conservative blade: all growth rates are zero.
    assert np.max(np.abs(exact.growth_rates_per_s)) < 1e-6
    # log(z)/dt shows the Euler step's artefact on the Coriolis-coupled modes.
    assert np.max(np.abs(log.growth_rates_per_s)) > 1e-3


def test_drive_is_struck_and_adds_no_mode(blade_model):
    eq = equilibrium(blade_model, 6.0)
    lin = linearise(blade_model, eq)
    assert "drive" not in lin.dof_names
    assert lin.n_dof == blade_model.nv - 1
    res = modes(lin, N_MODES)
    assert res.frequencies_hz[0] > 3.0  # no zero-frequency shaft mode
    assert all(lab.family != "hub" for lab in res.labels)


def test_mode_shapes_named_and_normalised(blade_modes):
    res = blade_modes[0.0]
    shape = res.shape(0)
    assert "blade0/seg00/flap" in shape
    flap = np.array([v for k, v in shape.items() if k.endswith("/flap")])
    assert np.isclose(np.max(np.abs(flap)), 1.0, rtol=1e-12, atol=0.0)
    assert res.fingerprint and len(res.fingerprint) == 16
