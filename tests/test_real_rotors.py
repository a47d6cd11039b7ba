"""Real rotors end to end: hinges, rigid blades, section tables and blades that differ.

Fixtures (``tests/cases``): ``hinged-rigid`` (Hammond's rigid blade on flap
and lag hinges at e = 0.3048 m with a lag damper), ``tapered-blade`` (a
tabulated 8 m blade with a tip mass), ``wright-beam`` (Wright et al.'s
rotating cantilever, tabulated), and rotors whose blades differ through
``[blades.K]`` overrides. Every analysis the user can reach -- modes and
their labels, fan, stability, simulate, replay, span-wise shapes, build and
the CLI -- runs on them, on few bodies and short runs (the file takes about
25 s).

Closed forms of the rigid blade on springless hinges (rotating frame, W the
rotor speed, e the hinge offset, S and I the first and second moments about
the hinge, c the lag damper): w_lag^2 = e S W^2 / I, w_flap^2 = (1 + e S / I)
W^2, Re(lambda_lag) = -c / (2 I).
"""

from __future__ import annotations

import dataclasses
import json
import math
from pathlib import Path

import mujoco
import numpy as np
import pytest

from rotorsim import build_model, equilibrium, load_case, mbs_modes
from rotorsim.analysis.fan import fan
from rotorsim.analysis.linearise import linearise
from rotorsim.analysis.modal import BLADES_DIFFER, blade_differences, modes
from rotorsim.analysis.shapes import blade_stations, span_operator, spanwise_shapes
from rotorsim.analysis.stability import stability
from rotorsim.cli import main
from rotorsim.common.labels import label_modes
from rotorsim.plotting.pose import blade_frames, blade_points, mode_qpos
from rotorsim.sim import replay, simulate
from rotorsim.sim.perturb import Perturbation, lag_offsets, prepare_kick, resolve
from rotorsim.sim.replay import fit_growth
from rotorsim.sim.video import render_frames
from rotorsim.spec import RotorSpec

CASES = Path(__file__).parent / "cases"
HINGED = str(CASES / "hinged-rigid.toml")
TAPERED = str(CASES / "tapered-blade.toml")
WRIGHT = str(CASES / "wright-beam.toml")
BDAMP = str(CASES / "rotor3-bdamp.toml")
#: rotor4-soft, 4 bodies, blade 0 of a stiffer aluminium (+4.6 % E).
MISTUNED = ["blades.0.section.youngs_modulus=75e9"]
#: rotor3-bdamp with blade 1 alone on springless flap and lag hinges at 0.5 m.
ONE_HINGED = ["blades.1.hinge.offset=0.5", "blades.1.hinge.dofs=['flap','lag']"]


def _hinged_closed_forms(speed_hz: float) -> tuple[float, float, float]:
    """Lag and flap natural frequencies [rad/s] and the lag growth rate [1/s]."""
    blade = load_case(HINGED).blade
    rb, e, c = blade.rigid, blade.hinge.offset, blade.hinge.lag_damping
    w = 2.0 * math.pi * speed_hz
    es_i = e * rb.first_moment / rb.inertia
    return math.sqrt(es_i) * w, math.sqrt(1.0 + es_i) * w, -c / (2.0 * rb.inertia)


def _kinematic_error(rotor, model, eq, m, i) -> float:
    """Worst |linear span shape - mj_kinematics| of mode i, relative to its largest value."""
    shape = spanwise_shapes(rotor, m, i)
    eps = 1e-4 / np.max(np.abs(np.stack([shape.u, shape.v, shape.w])))
    q0 = mode_qpos(model, eq, m, i, scale=0.0)
    q1 = mode_qpos(model, eq, m, i, scale=eps)
    g0, g1 = blade_points(model, rotor, q0), blade_points(model, rotor, q1)
    d0 = mujoco.MjData(model)
    d0.qpos[:] = q0
    mujoco.mj_kinematics(model, d0)
    _, frames = blade_frames(model, d0, rotor)
    assert g0["points"].shape[1] == shape.x.size
    measured = np.einsum("kji,ksj->ksi", frames, g1["points"] - g0["points"])
    predicted = eps * np.real(np.stack([shape.u, shape.v, shape.w], axis=-1))
    return float(np.max(np.abs(measured - predicted)) / np.max(np.abs(predicted)))


# ------------------------------------------------------------ hinged rigid blade


@pytest.mark.parametrize("speed_hz", [2.0, 4.0])
def test_hinged_rigid_modes_match_closed_forms(speed_hz):
    w_lag, w_flap, g_lag = _hinged_closed_forms(speed_hz)
    m = mbs_modes(load_case(HINGED), speed_hz, n_modes=4)
    assert [(lab.family, lab.order, lab.nodal_diameter) for lab in m.labels] == [
        ("lag", 1, None), ("flap", 1, None)]
    assert m.labels[0].shares["lag"] == pytest.approx(1.0)
    assert m.labels[1].shares["flap"] == pytest.approx(1.0)
    # Measured: 2e-8 (lag), 4e-9 (flap), 1e-6 (growth) relative.
    assert abs(m.eigenvalues[0]) == pytest.approx(w_lag, rel=1e-5)
    assert abs(m.eigenvalues[1]) == pytest.approx(w_flap, rel=1e-5)
    assert m.growth_rates_per_s[0] == pytest.approx(g_lag, rel=1e-4)
    assert abs(m.growth_rates_per_s[1]) < 1e-6
    # Springless hinges weigh by their centrifugal stiffness, so tracking has a metric.
    w = dict(zip(m.dof_names, m.weights, strict=True))
    rb, e = load_case(HINGED).blade.rigid, load_case(HINGED).blade.hinge.offset
    om2 = (2.0 * math.pi * speed_hz) ** 2
    assert w["blade0/hinge/flap"] == pytest.approx((rb.inertia + e * rb.first_moment) * om2,
                                                   rel=1e-3)
    assert w["blade0/hinge/lag"] == pytest.approx(e * rb.first_moment * om2, rel=1e-3)


def test_hinged_rigid_fan_and_stability():
    d = fan(load_case(HINGED), [0.0, 1.0, 2.0, 3.0], n_modes=20, workers=1)
    # Free hinges at rest have no oscillatory mode: 0 Hz is left out, said why.
    assert [f.speed_hz for f in d.failed] == [0.0]
    assert "0 oscillatory mode(s)" in d.failed[0].error
    assert [b.name for b in d.branches] == ["lag 1", "flap 1"]
    w_lag, w_flap, _ = _hinged_closed_forms(1.0)  # proportional to the speed
    lag, flap = d.branches
    natural = np.hypot(lag.growth_rate_per_s, 2 * math.pi * lag.frequency_hz)
    np.testing.assert_allclose(natural, w_lag * d.speeds_hz, rtol=1e-5)
    np.testing.assert_allclose(2 * math.pi * flap.frequency_hz, w_flap * d.speeds_hz, rtol=1e-5)
    assert not d.branches[0].ambiguous.any() and not d.branches[1].ambiguous.any()
    s = stability(load_case(HINGED), (0.5, 3.0), step_hz=0.5, n_modes=4)
    assert s.bands == () and not s.failed


def test_hinged_rigid_simulate_replay_round_trip(tmp_path):
    rotor = load_case(HINGED)
    # A free lag hinge cannot follow a spin-up (its centrifugal stiffness
    # grows with W^2 from zero): from rest it swings back past the bound.
    early = simulate(rotor, 4.0, 1.5, spinup_s=1.0, hold_s=0.2, perturb="none")
    assert early.status == "diverged" and "blade0/hinge/lag" in early.reason
    path = tmp_path / "hinged.mcap"
    res = simulate(rotor, 4.0, 10.5, start="equilibrium", hold_s=0.5, perturb="lag:0:0.05",
                   out=path)
    assert res.status == "ok" and res.perturb_time_s == pytest.approx(0.5)
    rr = replay(path)
    assert rr.rotor == rotor and rr.run["start"] == "equilibrium" and rr.spinup_end_s == 0.0
    np.testing.assert_array_equal(rr.qpos, res.qpos)
    # No hub: the fit is on the perturbed blade's lag tip deflection (there was
    # none, and the note said so, before the auto perturbation).
    assert rr.fit_signal == "blade0/tip_lag" and rr.fit.ok
    lag = rr.joint("blade0/hinge/lag")
    i0 = int(np.searchsorted(rr.time, 0.5 + 1e-9))
    # Turned on the hinge by the whole angle (one sample, 20 ms, after the kick).
    assert lag[i0] == pytest.approx(0.05 * math.cos(2 * math.pi * 1.14 * 0.02), rel=0.01)
    assert np.abs(rr.joint("blade0/hinge/flap")).max() < 1e-9  # lag alone does not flap
    # A rigid blade: the tip lags by L sin(gamma).
    assert rr.tip_lag[i0, 0] == pytest.approx(5.6 * math.sin(lag[i0]), rel=1e-3)
    # The free decay is the linear lag mode: rate -c/(2I) and its frequency.
    m = mbs_modes(rotor, 4.0, n_modes=2)
    g = fit_growth(rr.time, np.abs(lag), (1.0, 10.5), bin_s=1.0)
    assert g.rate_per_s == pytest.approx(m.growth_rates_per_s[0], rel=0.01)  # 1e-4 measured
    # ... and replay's own fit, of the tip (second half after the kick), says the same
    # (9.3e-4 measured), drawn where the plot shows what was fitted.
    assert rr.growth_rate_per_s == pytest.approx(m.growth_rates_per_s[0], rel=0.01)
    fig, axs = rr.plot()
    assert axs[0].get_ylabel() == "blade 0 tip lag [mm]"
    fig.savefig(tmp_path / "p.png")
    t, x = rr.time[i0:], lag[i0:]
    up = t[1:][np.diff(np.sign(x)) > 0]
    assert 1.0 / np.mean(np.diff(up)) == pytest.approx(m.frequencies_hz[0], rel=0.01)
    # What the viewer and the videos show: the logged model renders (one frame,
    # software rendering is slow).
    (frame,) = render_frames(rr.model, rr.qpos[i0:i0 + 1], width=96, height=72, extent=6.0)
    assert frame.shape == (72, 96, 3) and frame.std() > 0


def test_hinged_blade_cli_simulate_and_replay(tmp_path, capsys):
    log = tmp_path / "h.mcap"
    assert main(["simulate", HINGED, "--speed", "4", "--duration", "1.5", "--start",
                 "equilibrium", "--hold", "0.2", "--perturb", "lag:0:0.05", "--out", str(log),
                 "--quiet", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["status"] == "ok"
    assert main(["replay", str(log), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    # 1.3 s after the kick: its second half (0.65 s, six bins) holds one sign
    # change of the 1.14 Hz lag where the fit needs one per bin; it fitted
    # +0.05 1/s on this decaying swing before the check (regression test).
    assert out["fit_signal"] == "blade0/tip_lag" and out["growth_rate_per_s"] is None
    assert "too slow for the window" in out["fit_reason"]
    # A flap-only hinged blade on a rigid hub: nothing that a fit could take.
    flap = tmp_path / "f.mcap"
    assert main(["simulate", HINGED, "--speed", "4", "--duration", "1.0", "--start",
                 "equilibrium", "--hold", "0.2", "--out", str(flap), "--quiet", "--json",
                 "--set", "blade.hinge.dofs=['flap']", "--set", "blade.hinge.lag_damping=0"]) == 0
    assert json.loads(capsys.readouterr().out)["perturb"] == "none"
    assert main(["replay", str(flap), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["growth_rate_per_s"] is None and "no lag DOF" in out["fit_reason"]


# ------------------------------------------------------------ lag perturbation


def test_lag_perturbation_turns_the_hinge_or_the_chain():
    rotor = load_case(BDAMP, overrides=ONE_HINGED).with_bodies(4)
    model = build_model(rotor)
    names = [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_JOINT, j) for j in range(model.njnt)]
    hinged = lag_offsets(rotor, names, Perturbation.parse("lag:1:0.02"))
    assert [(names[i], a) for i, a in hinged] == [("blade1/hinge/lag", 0.02)]
    chain = lag_offsets(rotor, names, Perturbation.parse("lag:0:0.02"))
    assert [names[i] for i, _ in chain] == [f"blade0/seg0{i}/lag" for i in range(4)]
    assert sum(a for _, a in chain) == pytest.approx(0.02)
    assert all(a > b for (_, a), (_, b) in zip(chain, chain[1:], strict=False))  # (L - x_i)
    stiff = load_case(HINGED, overrides=["blade.hinge.lag_damping=0",
                                         "blade.hinge.dofs=['flap']"])
    with pytest.raises(ValueError, match="no lag DOF"):
        lag_offsets(stiff, ["drive", "blade0/hinge/flap"], Perturbation.parse("lag:0:0.1"))


def test_auto_perturbation_follows_the_hub():
    """``auto`` (the default): the hub impulse where the hub moves, else blade 0 in lag."""
    hub = ["drive", "hub/x", "blade0/seg00/lag"]
    assert resolve(Perturbation.parse("auto"), hub, 2) == Perturbation()
    cantilever = ["drive", "blade0/seg00/flap", "blade0/seg00/lag"]
    assert str(resolve(Perturbation.parse("auto"), cantilever, -1)) == "lag:0:0.01"
    assert str(resolve(Perturbation.parse("auto"), ["drive", "blade0/hinge/flap"], -1)) == "none"
    explicit = Perturbation.parse("hub:2")
    assert resolve(explicit, cantilever, -1) is explicit  # refused later, with the way out
    with pytest.raises(ValueError, match="use --perturb lag:BLADE:RAD"):
        prepare_kick(explicit, load_case(TAPERED), cantilever, -1, 10, 1e-4)


def test_undamped_blade_fit_is_no_growth(tmp_path):
    """An undamped cantilevered blade rings; the beating of its lag modes fitted +0.0095
    1/s over the default window with no warning (regression test). Reference: the
    linear growth rate of the same model, 0 (1e-13): the fit now says its rate is
    within the peaks' scatter."""
    log = tmp_path / "t.mcap"
    res = simulate(load_case(TAPERED).with_bodies(8), 3.0, 3.0, start="equilibrium",
                   hold_s=0.5, out=log)
    assert res.status == "ok" and abs(res.linear.rate_per_s) < 1e-9
    rr = replay(log)
    assert rr.fit.ok and rr.fit_signal == "blade0/tip_lag"
    (warning,) = rr.fit_warnings()
    assert "not distinguishable from 0" in warning
    assert rr.to_dict()["fit_warnings"] == [warning]


def test_progress_shows_the_run_length_as_its_end(capsys):
    """The bar ended "t = 1.000 / 0.999988 s": whole steps of 9.9e-5 s make the
    length 0.999988 s, printed with %g (regression test)."""
    res = simulate(load_case(TAPERED).with_bodies(4), 2.0, 1.0, start="equilibrium",
                   hold_s=0.3, progress=True, linear=False)
    assert res.status == "ok" and res.steps * res.dt != 1.0
    last = capsys.readouterr().err.rstrip().split("\r")[-1]
    assert "100.0%  t = 1.000 / 1.000 s" in last, last


def test_cantilevered_blade_simulates_by_default(tmp_path, capsys):
    """A blade on a rigid hub: the default perturbation was a hub impulse, which such
    a rotor refused ("no compliant hub and no support"), so 'rotorsim simulate CASE'
    failed on every cantilevered fixture (regression test)."""
    log = tmp_path / "t.mcap"
    assert main(["simulate", TAPERED, "--speed", "2", "--duration", "0.7", "--bodies", "4",
                 "--start", "equilibrium", "--hold", "0.3", "--out", str(log), "--quiet",
                 "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["status"] == "ok" and out["perturb"] == "lag:0:0.01"
    rr = replay(log)
    assert rr.run["perturb"] == "lag:0:0.01"
    lag = rr.joint("blade0/seg00/lag")
    i0 = int(np.searchsorted(rr.time, 0.3 + 1e-9))
    # Turned by the (L - x_i)-weighted share of 0.01 rad, the root joint the most.
    assert abs(lag[:i0]).max() < 1e-9 < abs(lag[i0:]).max()


# ------------------------------------------------------------ blades that differ


def test_differing_blades_carry_no_nodal_diameter():
    same = load_case("rotor4-soft").with_bodies(4)
    mistuned = load_case("rotor4-soft", overrides=MISTUNED).with_bodies(4)
    assert same.identical_blades and not mistuned.identical_blades
    sym = mbs_modes(same, 4.0, n_modes=8)
    assert not [n for n in sym.solver_notes if n.startswith(BLADES_DIFFER)]
    assert {lab.nodal_diameter for lab in sym.labels} >= {0, 1, 2}
    assert any(lab.whirl for lab in sym.labels)
    m = mbs_modes(mistuned, 4.0, n_modes=8)
    assert all(lab.nodal_diameter is None and lab.whirl is None for lab in m.labels)
    assert all(lab.nodal_diameter is None for lab in m.aperiodic_labels)
    note = [n for n in m.solver_notes if n.startswith(BLADES_DIFFER)]
    assert len(note) == 1 and "joint springs" in note[0]
    # Orders count the modes of a family: no (family, K) classes any more.
    lags = [lab.order for lab in m.labels if lab.family == "lag"]
    assert lags == list(range(1, len(lags) + 1))
    assert m.to_dict()["solver_notes"] == list(m.solver_notes)
    # The frequencies are the rotor's: the mistuning splits the 1K flap pair.
    fl = [f for f, lab in zip(m.frequencies_hz, m.labels, strict=True) if lab.family == "flap"]
    assert fl[1] - fl[0] > 1e-4


@pytest.mark.parametrize(("case", "overrides", "what"), [
    (BDAMP, ONE_HINGED, "joints (hinge/flap, hinge/lag)"),
    ("rotor4-soft", ["blades.2.damping_time=1e-4"], "damping"),
    # Imbalanced: the hub sits off centre and the blades bend differently.
    (BDAMP, ["blades.1.root_offset=0.2"], "blade 1 differs from blade 0"),
    ("rotor4-soft", [], ""),
    (BDAMP, ["blade.hinge.offset=0.5"], ""),
])
def test_blade_differences_from_the_linearisation(case, overrides, what):
    rotor = load_case(case, overrides=overrides).with_bodies(4)
    model = build_model(rotor)
    lin = linearise(model, equilibrium(model, 3.0))
    found = blade_differences(lin)
    assert (found == "") == rotor.identical_blades
    assert what in found
    # The caller may say otherwise: the labels follow.
    forced = modes(lin, 4, identical_blades=False)
    assert all(lab.nodal_diameter is None for lab in forced.labels)


def test_label_modes_told_blades_differ():
    vectors = np.array([[[1.0], [1j], [-1.0], [-1j]]])  # a pure 1K wave
    kw = dict(shares={"lag": np.ones(1)}, blade_vectors=vectors, weights=np.ones(1))
    (sym,) = label_modes(np.array([1.0]), **kw, speed_hz=1.0)
    (asym,) = label_modes(np.array([1.0]), **kw, speed_hz=1.0, identical_blades=False)
    assert sym.nodal_diameter == 1 and sym.whirl is not None
    assert asym.nodal_diameter is None and asym.whirl is None


def test_differing_blades_fan_stability_simulate(tmp_path, capsys):
    rotor = load_case("rotor4-soft", overrides=MISTUNED).with_bodies(4).with_dofs(
        ("flap", "lag"))
    d = fan(rotor, [3.0, 3.5, 4.0], n_modes=6, workers=1)
    assert all(b.nodal_diameter is None and b.whirl is None for b in d.branches)
    assert all(" K" not in b.name for b in d.branches)
    s = stability(rotor, (3.0, 4.0), step_hz=0.5, n_modes=6)
    assert np.isfinite(s.scan_growth).all()
    res = simulate(rotor, 4.0, 0.6, spinup_s=0.3, hold_s=0.1, perturb="hub:1")
    assert res.status == "ok" and res.tip.shape[1:] == (4, 3)
    assert main(["modes", "rotor4-soft", "--speed", "4", "--bodies", "4", "--modes", "4",
                 "--set", MISTUNED[0]]) == 0
    cap = capsys.readouterr()
    assert "note: blades differ" in cap.err and "   -" in cap.out


# ------------------------------------------------------------ span-wise shapes


def test_span_operator_of_hinges():
    rotor = load_case(HINGED)
    np.testing.assert_allclose(blade_stations(rotor), [0.0, 5.6])
    op = span_operator(rotor, ("blade0/hinge/flap", "blade0/hinge/lag"))
    # A rigid blade turns about its hinge (its root): w, v = gamma x.
    np.testing.assert_allclose(op[2, 0, :, 0], [0.0, 5.6])
    np.testing.assert_allclose(op[1, 0, :, 1], [0.0, 5.6])
    assert not op[[0, 1, 3]][..., 0].any() and not op[[0, 2, 3]][..., 1].any()
    hinged = load_case(BDAMP, overrides=ONE_HINGED).with_bodies(4)
    x = blade_stations(hinged)  # every blade's stations, the hinge's 0.5 m among them
    assert 0.5 in x
    np.testing.assert_allclose(x, np.unique(np.r_[blade_stations(hinged, 0),
                                                  blade_stations(hinged, 1)]))
    op = span_operator(hinged, ("blade1/hinge/flap", "blade1/seg00/lag"))
    np.testing.assert_allclose(op[2, 1, :, 0], np.maximum(x - 0.5, 0.0))
    # d = 5.5 m / 4 outboard of the hinge; the first chain joint half a segment on.
    np.testing.assert_allclose(op[1, 1, :, 1], np.maximum(x - (0.5 + 5.5 / 8), 0.0))
    with pytest.raises(ValueError, match="does not fit"):
        span_operator(hinged, ("blade0/hinge/flap",))


def _twisted_tapered() -> RotorSpec:
    """The tapered blade twisted +20 ... -20 deg: flap and lag joint axes turn with it."""
    rotor = load_case(TAPERED).with_bodies(8)
    table = dataclasses.replace(rotor.blade.sections, twist_deg=(20.0, 10.0, 0.0, -10.0, -20.0))
    return dataclasses.replace(rotor, blade=dataclasses.replace(rotor.blade, sections=table))


@pytest.mark.parametrize(("make", "speed_hz", "tol"), [
    (lambda: load_case(TAPERED).with_bodies(8), 4.0, 1e-3),  # 3e-4: the equilibrium's stretch
    (_twisted_tapered, 4.0, 2e-3),  # measured 1.1e-3
    (lambda: load_case(BDAMP, overrides=ONE_HINGED).with_bodies(4), 3.0, 1e-3),  # 4e-5
    (lambda: load_case(HINGED), 4.0, 1e-4),  # measured 9e-6
], ids=["tapered", "twisted", "one-hinged", "hinged-rigid"])
def test_span_shapes_follow_mujoco_kinematics(make, speed_hz, tol):
    rotor = make()
    model = build_model(rotor)
    eq = equilibrium(model, speed_hz)
    m = mbs_modes(model, speed_hz, n_modes=4)
    for i in range(len(m)):
        assert _kinematic_error(rotor, model, eq, m, i) < tol, (i, m.labels[i])


def test_tapered_blade_first_flap_shape():
    rotor = load_case(TAPERED).with_bodies(8)
    m = mbs_modes(rotor, 4.0, n_modes=4)
    i = next(j for j, lab in enumerate(m.labels) if lab.family == "flap" and lab.order == 1)
    s = spanwise_shapes(rotor, m, i).normalised()
    d = 8.0 / 8
    np.testing.assert_allclose(s.x, np.r_[0.0, (np.arange(8) + 0.5) * d, 8.0])
    w = s.w[0].real
    assert w[0] == 0.0 and w[1] == 0.0 and w[-1] == pytest.approx(1.0)
    assert np.all(np.diff(w[1:]) > 0)
    # A cantilever's first mode bends one way all along: the slope grows to the tip.
    slope = np.diff(w) / np.diff(s.x)
    assert np.all(np.diff(slope[1:]) > 0)
    # No lag; a little torsion in quadrature (9.5e-5 rad per m of tip flap:
    # the gyroscopic moment of the bodies' flap rate and the spin).
    assert np.max(np.abs(s.v)) < 1e-6 and np.max(np.abs(s.alpha.real)) < 1e-6
    assert np.max(np.abs(s.alpha)) < 1e-3


def test_wright_beam_flap_frequencies():
    # Published flap frequencies at lambda = 12 (rad/s); 16 bodies within 0.6 %.
    m = mbs_modes(load_case(WRIGHT).with_bodies(16), 12.0 / (2 * math.pi), n_modes=12)
    flap = [2 * math.pi * f for f, lab in zip(m.frequencies_hz, m.labels, strict=True)
            if lab.family == "flap"]
    np.testing.assert_allclose(flap[:4], [13.1702, 37.6031, 79.6145, 140.534], rtol=1e-2)


# ------------------------------------------------------------ build and CLI


@pytest.mark.parametrize(("case", "extra"), [
    (HINGED, []), (TAPERED, ["--bodies", "4"]), (WRIGHT, ["--bodies", "4"]),
    ("rotor4-soft", ["--bodies", "4", "--set", MISTUNED[0]]),
    (BDAMP, ["--bodies", "4", "--set", ONE_HINGED[0], "--set", ONE_HINGED[1]]),
])
def test_build_and_modes_cli(case, extra, tmp_path, capsys):
    out = tmp_path / "model.xml"
    assert main(["build", case, "-o", str(out), *extra]) == 0
    model = mujoco.MjModel.from_xml_string(out.read_text())
    assert model.nbody > 2 and "blade(s) x" in capsys.readouterr().err
    assert main(["modes", case, "--speed", "2", "--modes", "2", "--json", *extra]) == 0
    data = json.loads(capsys.readouterr().out)
    assert len(data["modes"]) == 2 and all(r["family"] for r in data["modes"])


def test_sweep_from_rest_over_free_hinges_does_not_warn():
    """Regression test: the 0 Hz Jacobian of free hinges is singular; reusing it for the
    next speed's equilibrium raised scipy's LinAlgWarning ("exactly zero") on stderr."""
    import warnings as _warnings

    import scipy.linalg

    from rotorsim.analysis import equilibrium
    from rotorsim.build import build_model

    model = build_model(load_case(HINGED))
    with _warnings.catch_warnings():
        _warnings.simplefilter("error", scipy.linalg.LinAlgWarning)
        eq = equilibrium(model, 1.0, accel_jacobian=np.zeros((model.nv - 1, model.nv - 1)))
    assert eq.residual < 1e-6
