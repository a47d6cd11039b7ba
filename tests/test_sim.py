"""Time simulation, MCAP logs and replay (issue #4).

All runs use the reduced demo model DEMO: rotor4-soft with 4 bodies per
blade and flap + lag DOFs (39 DOFs), RK4 at its MJCF step
sim_timestep = 0.5 / omega_max = 0.99 ms. Its linear ground-resonance band
starts between 4.9 and 5.0 Hz (max Re(lambda) 0 at 4.5 Hz, 0.468 1/s at
5.0 Hz, 1.859 1/s at 5.5 Hz). The whole file runs in about 15 s.
"""

from __future__ import annotations

import importlib
import json

import numpy as np
import pytest
from mcap.reader import make_reader
from mcap.stream_reader import StreamReader

from rotorsim import build_model, load_case, mbs_modes, to_xml
from rotorsim.build import omega_max_estimate
from rotorsim.sim import Perturbation, log_info, read_log, replay, simulate
from rotorsim.spec_toml import loads_toml

# rotorsim.sim.replay is the function; the module (for monkeypatching) by name:
replay_mod = importlib.import_module("rotorsim.sim.replay")

DEMO = load_case("rotor4-soft").with_bodies(4).with_dofs(("flap", "lag"))
SPINUP, HOLD = 2.0, 0.5
T_P = SPINUP + HOLD


def _linear_growth(speed_hz: float) -> float:
    """Largest Re(lambda) [1/s] of the linearised DEMO model at ``speed_hz``."""
    return float(mbs_modes(build_model(DEMO), speed_hz, n_modes=40).growth_rates_per_s.max())


@pytest.fixture(scope="module")
def unstable(tmp_path_factory):
    """DEMO at 5.5 Hz (inside the band), 1 N s hub impulse at 2.5 s, 7 s in all."""
    path = tmp_path_factory.mktemp("sim") / "unstable.mcap"
    res = simulate(DEMO, 5.5, 7.0, spinup_s=SPINUP, hold_s=HOLD, perturb="hub:1",
                   out=path, chunk_size=64 * 1024)
    return res, path


def test_unstable_growth_matches_linear_eigenvalue(unstable):
    res, path = unstable
    assert res.status == "ok" and res.reason == ""
    lin = _linear_growth(5.5)
    assert lin > 0  # inside the band: the linear model is unstable too
    rr = replay(path)
    # Fitted over the second half after the perturbation: within 10 % (it is +0.3 %).
    assert rr.growth_rate_per_s == pytest.approx(lin, rel=0.10)
    assert rr.fit_window_s == pytest.approx((T_P + 0.5 * (7.0 - T_P), 7.0), abs=0.01)
    # Exponential: ln(peaks) on a straight line, the motion grows by orders of magnitude.
    assert rr.fit.rms_log_residual < 0.05
    r = rr.hub_radius
    assert r[-1] > 1e3 * r[np.searchsorted(rr.time, T_P + 0.1)]
    assert rr.fit.envelope(7.0) == pytest.approx(r[-1], rel=0.1)


@pytest.mark.regression
def test_linear_growth_of_the_demo_model():
    # Regression: the demo model's own number quoted in the module docstring;
    # the simulation is checked against the linear model, not against this.
    assert _linear_growth(5.5) == pytest.approx(1.859, rel=1e-3)


def test_below_onset_response_stays_bounded(tmp_path):
    assert abs(_linear_growth(4.5)) < 1e-6
    path = tmp_path / "stable.mcap"
    res = simulate(DEMO, 4.5, T_P + 10.5, spinup_s=SPINUP, hold_s=HOLD, perturb="hub:1",
                   out=path)
    assert res.status == "ok"
    fit = replay(path).refit((T_P + 0.5, T_P + 10.5))
    # Under 1 % growth of the envelope over 10 s (measured: -0.3 %) ...
    assert fit.growth_over(10.0) < 0.01
    # ... and no peak more than 10 % above the first ones (beating only).
    assert fit.peak_amplitudes.max() < 1.10 * fit.peak_amplitudes[:4].max()


def test_same_command_twice_gives_identical_log(unstable, tmp_path):
    res, path = unstable
    again = tmp_path / "again.mcap"
    res2 = simulate(DEMO, 5.5, 7.0, spinup_s=SPINUP, hold_s=HOLD, perturb="hub:1",
                    out=again, chunk_size=64 * 1024)
    assert again.read_bytes() == path.read_bytes()
    for name in ("time", "qpos", "qvel", "hub", "tip"):
        assert np.array_equal(getattr(res, name), getattr(res2, name))


def test_replayed_arrays_equal_simulated(unstable):
    res, path = unstable
    rr = replay(path)
    assert rr.joint_names == res.joint_names
    for name in ("time", "qpos", "qvel", "hub", "tip"):
        assert np.array_equal(getattr(rr, name), getattr(res, name)), name
    assert rr.perturb_time_s == res.perturb_time_s
    assert rr.model.nq == len(res.joint_names) and rr.rotor == DEMO
    # A shorter run without a log samples the very same trajectory (its last
    # sample, at the end step, is off the log_every grid).
    bare = simulate(DEMO, 5.5, 3.0, spinup_s=SPINUP, hold_s=HOLD, perturb="hub:1")
    n = bare.time.size - 1
    assert bare.log_path is None and np.array_equal(bare.qpos[:n], res.qpos[:n])


def test_log_reads_with_mcap_library_and_crcs(unstable):
    res, path = unstable
    data = read_log(path)
    with open(path, "rb") as f:
        reader = make_reader(f, validate_crcs=True)
        summary = reader.get_summary()
        assert summary is not None and len(summary.chunk_indexes) >= 10
        counts: dict[str, int] = {}
        first_tf = None
        for _, channel, message in reader.iter_messages():
            counts[channel.topic] = counts.get(channel.topic, 0) + 1
            if channel.topic == "/tf" and first_tf is None:
                first_tf = json.loads(message.data)
        meta = {m.name: m.metadata for m in reader.iter_metadata()}
        atts = {a.name: a.data for a in reader.iter_attachments()}
    assert counts == data.counts
    n = res.time.size
    assert counts["/rotorsim/state"] == n and counts["/rotorsim/hub"] == counts["/tf"]
    assert loads_toml(meta["rotorsim.run"]["spec_toml"]) == DEMO
    assert meta["rotorsim.run"]["integrator"] == "rk4"
    assert float(meta["rotorsim.run"]["timestep_s"]) == res.dt
    assert meta["rotorsim.result"]["status"] == "ok"
    assert atts["model.xml"].decode() == to_xml(DEMO)
    model = build_model(DEMO)
    tf = first_tf["transforms"]
    assert len(tf) == model.nbody - 1
    assert {t["child_frame_id"] for t in tf} >= {"rotor", "hub", "blade0/seg00", "blade3/seg03"}
    assert set(tf[0]) == {"timestamp", "parent_frame_id", "child_frame_id", "translation",
                          "rotation"}
    q = tf[0]["rotation"]
    assert q["w"] ** 2 + q["x"] ** 2 + q["y"] ** 2 + q["z"] ** 2 == pytest.approx(1.0)
    # Log time is simulation time in ns, one sample every log_every steps.
    step_ns = res.log_every * res.dt * 1e9
    assert np.allclose(np.diff(res.time[:-1]) * 1e9, step_ns, atol=1.0)
    # The stream reader validates the chunk CRCs and the data-section CRC.
    with open(path, "rb") as f:
        records = list(StreamReader(f, validate_crcs=True).records)
    assert type(records[-1]).__name__ == "Footer"


def test_truncated_copy_replays_up_to_last_complete_chunk(unstable, tmp_path):
    res, path = unstable
    blob = path.read_bytes()
    cut = len(blob) // 2
    half = tmp_path / "half.mcap"
    half.write_bytes(blob[:cut])
    rr = replay(half)
    assert rr.truncated and rr.status == "unknown"
    n = rr.time.size
    assert 0.2 * res.time.size < n < res.time.size
    for name in ("time", "qpos", "qvel", "hub", "tip"):
        assert np.array_equal(getattr(rr, name), getattr(res, name)[:n]), name
    with open(path, "rb") as f:
        chunks = make_reader(f).get_summary().chunk_indexes
    complete = [c for c in chunks if c.chunk_start_offset + c.chunk_length <= cut]
    last_ns = max(c.message_end_time for c in complete)
    assert last_ns - res.log_every * res.dt * 1e9 - 1 <= rr.time[-1] * 1e9 <= last_ns
    info = log_info(half)
    assert info["truncated"] and info["chunks"] == len(complete)
    assert json.loads(json.dumps(rr.to_dict()))["truncated"] is True


def test_corrupt_log_is_a_clear_error(unstable, tmp_path):
    _, path = unstable
    blob = bytearray(path.read_bytes())
    blob[len(blob) // 2] ^= 0xFF  # inside a chunk: its CRC no longer matches
    bad = tmp_path / "bad.mcap"
    bad.write_bytes(bytes(blob))
    with pytest.raises(ValueError, match="corrupt log"):
        replay(bad)
    junk = tmp_path / "junk.mcap"
    junk.write_bytes(b"not an mcap file")
    with pytest.raises(ValueError, match="not an MCAP file"):
        replay(junk)


def test_divergence_stops_cleanly_with_valid_log(tmp_path):
    path = tmp_path / "div.mcap"
    res = simulate(DEMO, 6.0, 20.0, spinup_s=SPINUP, hold_s=HOLD, perturb="hub:10",
                   max_hub_m=0.05, out=path)
    assert res.status == "diverged"
    assert "exceeds max_hub_m = 0.05 m" in res.reason
    assert res.time[-1] < 10.0 and res.hub_radius[-1] > 0.05
    with open(path, "rb") as f:
        reader = make_reader(f, validate_crcs=True)
        meta = {m.name: m.metadata for m in reader.iter_metadata()}
        n = sum(1 for _ in reader.iter_messages(topics=["/rotorsim/state"]))
    assert meta["rotorsim.result"]["status"] == "diverged"
    assert meta["rotorsim.result"]["reason"] == res.reason
    assert n == res.time.size
    rr = replay(path)
    assert (rr.status, rr.reason, rr.truncated) == ("diverged", res.reason, False)
    assert rr.events[-1][1] == "diverged"
    assert rr.growth_rate_per_s == pytest.approx(_linear_growth(6.0), rel=0.10)


def test_blow_up_is_caught_from_mujoco_warnings(tmp_path, monkeypatch):
    # Beyond the (guarded) stability limit MuJoCo flags a huge qacc / qvel and
    # resets the state; the run stops on that warning with a valid log.
    monkeypatch.chdir(tmp_path)  # MuJoCo appends its warnings to ./MUJOCO_LOG.TXT
    sim_mod = importlib.import_module("rotorsim.sim.simulate")
    monkeypatch.setitem(sim_mod.INTEGRATORS, "euler", (sim_mod.INTEGRATORS["euler"][0], 9.0))
    path = tmp_path / "nan.mcap"
    res = simulate(DEMO, 6.0, 2.0, spinup_s=1.0, hold_s=0.5, integrator="euler",
                   dt=2.0 / omega_max_estimate(DEMO), max_hub_m=1e9, max_angle_rad=1e9,
                   out=path)
    assert res.status == "diverged" and "MuJoCo warning mjWARN_BAD" in res.reason
    assert np.all(np.isfinite(res.qpos))
    rr = replay(path)
    assert (rr.status, rr.reason, rr.truncated) == ("diverged", res.reason, False)


def test_lag_perturbation_deflects_one_blade():
    res = simulate(DEMO, 3.0, T_P + 0.1, spinup_s=SPINUP, hold_s=HOLD, perturb="lag:1:0.002",
                   log_every=1)
    before = int(np.searchsorted(res.time, res.perturb_time_s - 1e-9)) - 1
    idx = [i for i, n in enumerate(res.joint_names) if n.startswith("blade1/") and "lag" in n]
    # One step after t_p the lag joints of blade 1 carry the added angles (sum 2 mrad,
    # the tip lags 2 mrad x ~L/3) ...
    jump = res.qpos[before + 2, idx].sum() - res.qpos[before, idx].sum()
    assert jump == pytest.approx(0.002, rel=0.05)
    # ... while the other blades' tips barely move.
    change = np.abs(res.tip_lag[before + 2] - res.tip_lag[before])
    assert np.argmax(change) == 1 and change[1] > 3e-3
    assert np.all(np.delete(change, 1) < 0.05 * change[1])


def test_perturbation_text_and_errors():
    assert Perturbation.parse("hub:2.5:90") == Perturbation("hub", 2.5, 90.0)
    assert Perturbation.parse("lag:3:0.01") == Perturbation("lag", 0.0, blade=3,
                                                            angle_rad=0.01)
    assert str(Perturbation.parse("none")) == "none"
    for bad in ("hub", "hub:x", "lag:1", "lag:-1:0.1", "kick:1", "hub:nan"):
        with pytest.raises(ValueError, match="bad perturbation"):
            Perturbation.parse(bad)
    with pytest.raises(ValueError, match="after the end"):
        simulate(DEMO, 5.0, 1.0, spinup_s=1.0)
    with pytest.raises(ValueError, match="stability limit"):
        simulate(DEMO, 5.0, 1.0, dt=0.01)
    with pytest.raises(ValueError, match="speed_hz"):
        simulate(DEMO, -1.0, 1.0)
    with pytest.raises(ValueError, match="integrator"):
        simulate(DEMO, 5.0, 1.0, integrator="leapfrog")
    with pytest.raises(ValueError, match="no lag DOF"):
        simulate(DEMO.with_dofs(("flap",)), 5.0, 1.0, spinup_s=0.1, hold_s=0.1,
                 perturb="lag:0:0.1")


def test_euler_adds_growth_proportional_to_dt():
    """Why the default is RK4 (docs/simulation.md): Euler's whirl growth ~ dt."""
    model = build_model(DEMO)
    g = [mbs_modes(model, 4.5, n_modes=40, dt=dt, eigen_method="log").growth_rates_per_s.max()
         for dt in (1e-4, 5e-5)]
    assert g[0] == pytest.approx(0.183, rel=0.02) and g[0] / g[1] == pytest.approx(2, rel=0.02)


def _cli(argv, monkeypatch):
    from rotorsim import cli

    return cli.main(argv)


def test_cli_simulate_replay_info(tmp_path, monkeypatch, capsys):
    out = tmp_path / "logs" / "run.mcap"
    rc = _cli(["simulate", "rotor4-soft", "--speed", "5.5", "--duration", "1.5", "--spinup",
               "0.5", "--hold", "0.2", "--bodies", "4", "--dofs", "flap,lag", "--perturb",
               "hub:1", "--out", str(out), "--quiet", "--json"], monkeypatch)
    assert rc == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["status"] == "ok" and out.exists()
    plot = tmp_path / "run.png"
    assert _cli(["replay", str(out), "--json", "--plot", str(plot)], monkeypatch) == 0
    got = json.loads(capsys.readouterr().out)
    assert set(got) >= {"growth_rate_per_s", "fit_window_s", "duration_s", "status",
                        "truncated"}
    assert got["status"] == "ok" and got["truncated"] is False and plot.stat().st_size > 0
    assert _cli(["info", str(out)], monkeypatch) == 0
    text = capsys.readouterr().out
    assert "/rotorsim/joint_states" in text and "foxglove.FrameTransforms" in text
    assert "integrator = rk4" in text


def test_cli_errors_are_one_line(tmp_path, monkeypatch, capsys):
    junk = tmp_path / "junk.mcap"
    junk.write_bytes(b"\x89MCAP0\r\n" + b"\x00" * 5)
    assert _cli(["replay", str(junk)], monkeypatch) == 2
    assert _cli(["simulate", "no-such-case", "--speed", "5", "--duration", "1"],
                monkeypatch) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 2 and all(line.startswith("rotorsim: error:") for line in err)
    assert "not a rotorsim log" in err[0] and "unknown case" in err[1]
    # argparse's own errors: the same one line and status (they raised SystemExit before).
    assert _cli(["simulate", "rotor4-soft", "--speed", "5", "--duration", "-1"],
                monkeypatch) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("rotorsim: error:") and "--duration" in err[0]


def test_plot_and_video(unstable, tmp_path, monkeypatch):
    _, path = unstable
    rr = replay(path)
    fig, axs = rr.plot()
    assert len(axs) == 2
    fig.savefig(tmp_path / "p.png")
    monkeypatch.setattr(replay_mod, "find_ffmpeg", lambda: None)
    with pytest.raises(ValueError, match="ffmpeg"):
        rr.video(tmp_path / "v.mp4")
    with pytest.raises(ValueError, match=".gif or .mp4"):
        rr.video(tmp_path / "v.avi")
    gif = tmp_path / "v.gif"
    try:
        rr.video(gif, fps=10, width=160, height=120, start_s=3.0, end_s=3.5)
    except ValueError as exc:
        if "OpenGL" in str(exc) or "renderer" in str(exc):
            pytest.skip(f"no offscreen OpenGL here: {exc}")
        raise
    from PIL import Image

    with Image.open(gif) as im:
        assert im.size == (160, 120) and im.n_frames == 6


def test_video_mp4(unstable, tmp_path):
    # ffmpeg: the system's or imageio-ffmpeg's (a dependency), so this runs in CI.
    assert replay_mod.find_ffmpeg() is not None
    rr = replay(unstable[1])
    try:
        out = rr.video(tmp_path / "v.mp4", fps=10, width=160, height=120, start_s=3.0,
                       end_s=3.3)
    except ValueError as exc:
        if "OpenGL" in str(exc) or "renderer" in str(exc):
            pytest.skip(f"no offscreen OpenGL here: {exc}")
        raise
    assert out.stat().st_size > 0 and out.read_bytes()[4:8] == b"ftyp"
