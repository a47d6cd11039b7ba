"""The default discretisation of time simulation and the logged linear growth rate (issue 12).

``simulate`` integrates a reduced chain by default where it is valid
(rotorsim.sim.discretisation: rotor4-soft -> 20 lag bodies per blade, RK4 at
1 / omega_max); the log and ``replay --json`` carry the linear growth rate
of exactly the simulated model. Runs are a few hundred steps; the file takes
about 10 s.
"""

from __future__ import annotations

import importlib
import json

import pytest

from rotorsim import build_model, load_case
from rotorsim.analysis.equilibrium import EquilibriumError, equilibrium
from rotorsim.analysis.linearise import linearise
from rotorsim.analysis.stability import least_stable, stability
from rotorsim.build import omega_max_estimate
from rotorsim.sim import read_log, replay, simulate
from rotorsim.sim.discretisation import REDUCED_BODIES, sim_discretisation
from rotorsim.sim.lineargrowth import LinearGrowth

SOFT = load_case("rotor4-soft")
#: The 32-body all-DOF chain's linear onset [Hz] (bench/bench_sim_default.py).
FULL_ONSET_HZ = 4.4824


def test_default_discretisation_rule():
    d = sim_discretisation(SOFT)
    assert d.model == "reduced" and d.reduced
    assert (d.n_bodies, d.dofs) == (REDUCED_BODIES, ("lag",)) == (20, ("lag",))
    # The step: 1 / omega_max, the spectrum allowing (|lambda|max = 1.17 omega_max).
    w = omega_max_estimate(d.rotor, damped=True)
    assert d.dt_s == 1.0 / w and d.dt_factor == pytest.approx(1.0, rel=1e-12)
    assert d.lambda_max_per_s / w == pytest.approx(1.168, abs=2e-3)
    assert (d.from_bodies, d.from_dofs) == (32, ("axial", "torsion", "flap", "lag"))
    assert d.rotor == SOFT.with_bodies(20).with_dofs(("lag",))
    assert "flap dropped" in d.rule
    # The full model, and the cases the rule leaves alone.
    full = sim_discretisation(SOFT, "full")
    assert not full.reduced and full.rotor is SOFT
    demo = SOFT.with_bodies(4).with_dofs(("flap", "lag"))
    for rotor, why in [(demo, "already at or below"),
                       (load_case("princeton-blade"), "single blade"),
                       (load_case("hammond-1974"), "rigid blades"),
                       (SOFT.with_dofs(("flap",)), "without lag"),
                       (load_case("rotor4-soft", ["hub.frequencies=[inf, inf, 3.0, 4.0, 4.0, "
                                                  "5.0]"]), "no in-plane hub motion")]:
        d = sim_discretisation(rotor)
        assert not d.reduced and d.rotor is rotor and why in d.rule, (rotor.name, d.rule)
    # A shaft offset couples hub tilt (and so flap) with the in-plane motion: flap is kept.
    offset = sim_discretisation(load_case("rotor6-offset"))
    assert offset.reduced and offset.dofs == ("flap", "lag") and "shaft offset" in offset.rule
    with pytest.raises(ValueError, match="model must be one of"):
        sim_discretisation(SOFT, "coarse")


def test_reduced_default_onset_within_half_a_percent():
    rotor = sim_discretisation(SOFT).rotor
    s = stability(rotor, (4.46, 4.505), step_hz=0.045, tol_hz=1e-3, n_modes=4)
    assert s.bands and not s.bands[0].open_start
    # Measured 4.4997 Hz (+0.39 %).
    assert s.onset_hz == pytest.approx(FULL_ONSET_HZ, rel=0.005)


def test_simulate_default_is_reduced_and_logs_linear_growth(tmp_path):
    path = tmp_path / "soft.mcap"
    res = simulate(SOFT, 5.0, 0.06, spinup_s=0.02, hold_s=0.01, perturb="hub:1", out=path)
    reduced = SOFT.with_bodies(20).with_dofs(("lag",))
    assert res.status == "ok" and res.discretisation is not None and res.discretisation.reduced
    assert not any(n.endswith(("/flap", "/axial", "/torsion")) for n in res.joint_names)
    assert sum(n.endswith("/lag") for n in res.joint_names) == 4 * 20
    assert res.dt == pytest.approx(1.0 / omega_max_estimate(reduced, damped=True), rel=1e-12)
    model = build_model(reduced)
    rate = least_stable(linearise(model, equilibrium(model, 5.0))).real
    assert res.linear is not None and res.linear.ok
    assert res.linear.rate_per_s == pytest.approx(rate, rel=1e-6)
    assert rate == pytest.approx(2.0276, abs=1e-3)
    run = read_log(path).run
    assert run["sim_model"] == "reduced" and run["linear_growth_status"] == "ok"
    assert float(run["linear_growth_per_s"]) == res.linear.rate_per_s
    assert json.loads(run["sim_discretisation"])["dofs"] == ["lag"]
    got = replay(path).to_dict()
    assert got["linear_growth_rate_per_s"] == res.linear.rate_per_s
    assert got["linear_growth_status"] == "ok" and got["linear_analysis"] == "rotating"
    assert got["sim_model"] == "reduced" and got["discretisation"]["n_bodies"] == 20
    # The existing fields are all still there.
    assert {"growth_rate_per_s", "fit_reason", "fit_window_s", "status",
            "growth_rate_relative_to_linear"} <= set(got)
    json.dumps(got, allow_nan=False)


def test_stiff_hub_step_follows_the_spectrum():
    # A stiff hub on a massless hub node has a mode at 4 omega_max that
    # omega_max_estimate misses; at 1 / omega_max RK4 blew up within 2 ms.
    d = sim_discretisation(load_case("rotor4-stiff"))
    assert d.reduced and d.dt_s * d.lambda_max_per_s == pytest.approx(1.2, rel=1e-12)
    assert d.dt_factor == pytest.approx(0.299, abs=2e-3)
    res = simulate(load_case("rotor4-stiff"), 6.0, 0.02, spinup_s=0.01, hold_s=0.005,
                   perturb="hub:1", linear=False)
    assert res.status == "ok", res.reason
    assert res.dt == d.dt_s


def test_full_model_on_request():
    fine = SOFT.with_bodies(24).with_dofs(("flap", "lag"))
    res = simulate(fine, 5.0, 0.005, spinup_s=0.0, hold_s=0.0, perturb="none", model="full",
                   linear=False)
    assert not res.discretisation.reduced and res.discretisation.model == "full"
    assert sum(n.endswith("/flap") for n in res.joint_names) == 4 * 24
    assert res.dt == pytest.approx(0.5 / omega_max_estimate(fine, damped=True), rel=1e-12)
    assert res.linear is not None and res.linear.status == "skipped"


def test_unsure_linear_analysis_writes_no_number(tmp_path, monkeypatch):
    # The module (rotorsim.analysis re-exports its function under the same name).
    eqmod = importlib.import_module("rotorsim.analysis.equilibrium")

    def fails(*args, **kwargs):
        raise EquilibriumError("Newton did not converge (test)")

    monkeypatch.setattr(eqmod, "equilibrium", fails)
    path = tmp_path / "demo.mcap"
    demo = SOFT.with_bodies(4).with_dofs(("flap", "lag"))
    res = simulate(demo, 5.0, 1.5, spinup_s=1.0, hold_s=0.1, perturb="hub:1", out=path)
    assert res.status == "ok", res.reason
    assert res.linear.status == "failed"
    run = read_log(path).run
    assert run["linear_growth_per_s"].startswith("failed: ") and "did not converge" in \
        run["linear_growth_per_s"]
    got = replay(path).to_dict()
    assert got["linear_growth_rate_per_s"] is None and got["linear_growth_status"] == "failed"
    assert "did not converge" in got["linear_growth_note"]
    assert got["growth_rate_relative_to_linear"] is None
    # A log from before these keys: "absent", no number.
    old = LinearGrowth.from_metadata({"speed_hz": "5.0"})
    assert old.status == "absent" and old.to_dict()["linear_growth_rate_per_s"] is None


def _cli(argv, monkeypatch):
    monkeypatch.setenv("COLUMNS", "120")
    from rotorsim import cli

    return cli.main(argv)


def test_cli_model_flag_and_explicit_bodies_override(tmp_path, monkeypatch, capsys):
    common = ["--speed", "5", "--duration", "0.004", "--spinup", "0", "--hold", "0",
              "--perturb", "none", "--quiet", "--json", "--no-linear"]
    runs = {
        "default": ([], ("reduced", True, 20, ["lag"])),
        "bodies": (["--bodies", "24", "--dofs", "flap,lag"], ("full", False, 24,
                                                              ["flap", "lag"])),
        "both": (["--bodies", "24", "--dofs", "flap,lag", "--model", "reduced"],
                 ("reduced", True, 20, ["lag"])),
    }
    for name, (extra, want) in runs.items():
        out = tmp_path / f"{name}.mcap"
        assert _cli(["simulate", "rotor4-soft", *common, *extra, "--out", str(out)],
                    monkeypatch) == 0
        d = json.loads(capsys.readouterr().out)["discretisation"]
        assert (d["model"], d["reduced"], d["n_bodies"], d["dofs"]) == want, name
    # Asking for the full 32-body, four-DOF chain (a few steps only).
    out = tmp_path / "full.mcap"
    assert _cli(["simulate", "rotor4-soft", *common[:2], "--duration", "2e-4", *common[4:],
                 "--model", "full", "--out", str(out)], monkeypatch) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["discretisation"]["n_bodies"] == 32
    assert summary["linear_growth_status"] == "skipped"
    assert read_log(out).run["sim_model"] == "full"


def test_relative_growth_is_none_against_a_neutral_linear_rate():
    """Regression: a bounded run at 4 Hz (linear 6e-11 1/s, fitted -6e-4 1/s) reported
    growth_rate_relative_to_linear = -9.6e6; against a rate inside the neutral modes'
    noise there is no ratio to give."""
    from rotorsim.sim.replay import relative_to_linear

    neutral = LinearGrowth("ok", 6.05e-11, 3.0, "rotating", 4.0, "rightmost eigenvalue")
    assert relative_to_linear(-5.8e-4, neutral) is None
    growing = LinearGrowth("ok", 2.0276, 3.0, "rotating", 5.0, "rightmost eigenvalue")
    assert relative_to_linear(2.021, growing) == pytest.approx(2.021 / 2.0276 - 1.0,
                                                               rel=1e-12, abs=0.0)
    assert relative_to_linear(float("nan"), growing) is None
