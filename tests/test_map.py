"""``rotorsim map``: the grid, the points against ``stability`` / ``modes`` alone, the engines,
the store (resume after a kill, failures), the plot and the CLI's one-line errors.

The points are Hammond's rotor (4 rigid lag-hinged blades on an anisotropic
support: the multiblade analysis) over 5 speeds, a fraction of a second
each, and a small rotor with a rotating hub (no support: the rotating-frame
analysis, labels from ``mbs_modes``).
"""

from __future__ import annotations

import json
import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from rotorsim.analysis.maps import MapGrid, parse_vary, speed_grid, stability_map
from rotorsim.analysis.maps.engines import ProcessEngine, dask_available, open_engine
from rotorsim.analysis.stability import stability
from rotorsim.cases import load_case
from rotorsim.cli import main
from rotorsim.spec import SpecError

CASE = "hammond-1974"
VARY = ("blade.hinge.lag_damping=1000:5000:2", "blade.hinge.offset=0.2:0.4:2")
SPEEDS = speed_grid(2.0, 6.0, 2.0)
needs_dask = pytest.mark.skipif(not dask_available(), reason="needs rotorsim[cluster] (Dask)")

#: A 3-blade rotor with lag hinges on a rotating hub (no support), cheap.
HUB_ROTOR = """
name = "gr3-hub"
n_blades = 3
[blade]
length = 5.6
[blade.rigid]
mass = 94.9
first_moment = 289.1
inertia = 1084.7
[blade.hinge]
offset = 0.3048
dofs = ["lag"]
lag_damping = 2000.0
[hub]
stiffness = [1.2e6, 1.2e6, 1e9, 1e9, 1e9, 1e9]
mass = 3000.0
"""


def _json(m) -> str:
    return json.dumps(m.to_dict(), sort_keys=True)


@pytest.fixture(scope="module")
def base():
    """The 2 x 2 map over 3 speeds, in this process (the reference of the engine tests)."""
    return stability_map(CASE, VARY, SPEEDS, engine="serial")


def _shape(nested) -> tuple[int, ...]:
    out = []
    while isinstance(nested, list):
        out.append(len(nested))
        nested = nested[0]
    return tuple(out)


# ----------------------------------------------------------------------------- the grid


def test_parse_vary():
    a = parse_vary("blade.hinge.lag_damping=0:8000:6")
    assert a.key == "blade.hinge.lag_damping"
    assert a.values == (0, 1600, 3200, 4800, 6400, 8000) and isinstance(a.values[1], int)
    b = parse_vary("blade.hinge.offset = 0.2:0.4:3")
    assert b.values == (0.2, 0.3, 0.4)  # rounded, not 0.30000000000000004
    assert b.setting(1) == "blade.hinge.offset=0.3"
    assert parse_vary("hub.mass=5:5:1").values == (5,)


@pytest.mark.parametrize("text, match", [
    ("blade.hinge.lag_damping", "expected KEY=START:STOP:N"),
    ("blade.hinge.lag_damping=0:8000", "expected KEY=START:STOP:N"),
    ("=0:1:2", "expected KEY=START:STOP:N"),
    ("a..b=0:1:2", "not a dotted key"),
    ("k=x:1:2", "START and STOP must be numbers"),
    ("k=0:inf:2", "finite"),
    ("k=0:1:2.5", "N must be an integer"),
    ("k=0:1:0", "N must be at least 1"),
    ("k=0:1:-3", "N must be at least 1"),
    ("k=0:1:1", "N = 1 needs START = STOP"),
])
def test_parse_vary_refuses(text, match):
    with pytest.raises(ValueError, match=match):
        parse_vary(text)


def test_grid_checks_keys_before_anything_runs():
    with pytest.raises(SpecError, match=r"--vary blade.hinge.nonsense: no key 'nonsense'"):
        MapGrid.create(CASE, ["blade.hinge.nonsense=0:1:2"], SPEEDS)
    with pytest.raises(SpecError, match="varied twice"):
        MapGrid.create(CASE, [VARY[0], VARY[0]], SPEEDS)
    with pytest.raises(SpecError, match="also given by --set"):
        MapGrid.create(CASE, [VARY[0]], SPEEDS, settings=["blade.hinge.lag_damping=1"])
    with pytest.raises(SpecError, match="unknown case"):
        MapGrid.create("no-such-case", [VARY[0]], SPEEDS)
    with pytest.raises(ValueError, match="at least two"):
        speed_grid(1.0, 1.2, 0.5)
    grid = MapGrid.create(CASE, VARY, SPEEDS)
    assert grid.shape == (2, 2) and grid.n_points == 4
    assert grid.point_settings((1, 1)) == ("blade.hinge.lag_damping=5000",
                                           "blade.hinge.offset=0.4")


# --------------------------------------------------------------- points against the analyses


def test_shape_and_layout(base):
    d = base.to_dict()
    assert [p["key"] for p in d["parameters"]] == [VARY[0].split("=")[0], VARY[1].split("=")[0]]
    assert d["speeds_hz"] == [2.0, 4.0, 6.0]
    assert _shape(d["max_growth_per_s"]) == (2, 2, 3)
    assert _shape(d["frequency_hz"]) == _shape(d["mode"]) == (2, 2, 3)
    assert _shape(d["margin"]) == (2, 2) and len(d["bands"]) == 2 and len(d["bands"][0]) == 2
    assert d["failed_points"] == [] and d["analysis"][0][0] == "multiblade"
    # The margin is minus the peak growth: the bands' peaks are at least the grid's largest.
    g = np.array(d["max_growth_per_s"], float)
    assert np.all(np.array(d["margin"]) <= -g.max(axis=-1) + 1e-12)
    # Light lag damping is unstable, heavy is stable (Deutsch: about 2300-3700 N m s/rad).
    assert base.margin[0, 0] < 0 < base.margin[1, 1]


@pytest.mark.parametrize("idx", [(0, 0), (1, 1)])
def test_a_point_is_stability_and_modes_run_alone(base, idx, capsys):
    settings = list(base.parameters[k].setting(i) for k, i in enumerate(idx))
    alone = stability(load_case(CASE, settings), (2.0, 6.0), step_hz=2.0, tol_hz=base.tol_hz)
    assert base.growth[idx].tolist() == alone.scan_growth.tolist()  # exactly
    assert [b.to_dict() for b in base.bands[idx]] == [b.to_dict() for b in alone.bands]
    # The least stable mode at 4 Hz is one that `rotorsim modes` lists, with that growth.
    k = 1
    sets = [a for s in settings for a in ("--set", s)]
    assert main(["modes", CASE, "--speed", "4", "--json", *sets]) == 0
    listed = json.loads(capsys.readouterr().out)["modes"]
    same = [m for m in listed if math.isclose(m["growth_rate_per_s"], base.growth[idx][k],
                                              rel_tol=1e-6, abs_tol=1e-9)]
    assert same, listed
    assert base.frequency_hz[idx][k] == same[0]["frequency_rotating_hz"]
    assert base.frequency_fixed_hz[idx][k] == same[0]["frequency_fixed_hz"]
    assert base.modes[idx][k].startswith(f"{same[0]['family']} {same[0]['order']}")


def test_a_rotor_without_support_uses_the_rotating_analysis(tmp_path):
    from rotorsim.analysis.solve import mbs_modes

    case = tmp_path / "gr3-hub.toml"
    case.write_text(HUB_ROTOR)
    m = stability_map(str(case), ["blade.hinge.lag_stiffness=0:3e6:2"], speed_grid(2, 5, 1),
                      engine="serial")
    assert m.growth.shape == (2, 4) and m.analysis[0] == "rotating"
    assert np.isnan(m.frequency_fixed_hz).all()
    spec = load_case(str(case), ["blade.hinge.lag_stiffness=0.0"])
    modes = mbs_modes(spec, 4.0, n_modes=20)
    g = m.growth[0, 2]
    j = int(np.argmin(np.abs(modes.growth_rates_per_s - g)))
    assert modes.growth_rates_per_s[j] == pytest.approx(g, rel=1e-6)
    assert m.frequency_hz[0, 2] == pytest.approx(modes.frequencies_hz[j], rel=1e-9)


# -------------------------------------------------------------------------------- engines


def test_identical_json_serial_processes_and_local_cluster(base):
    ref = _json(base)
    procs = stability_map(CASE, VARY, SPEEDS, engine="processes", workers=2)
    assert procs.run.engine == "2 local processes" and _json(procs) == ref
    if dask_available():
        dask = stability_map(CASE, VARY, SPEEDS, engine="dask", workers=2)
        assert dask.run.engine.startswith("Dask LocalCluster, 2 workers")
        assert _json(dask) == ref


def test_without_dask_the_map_runs_on_processes(monkeypatch):
    from rotorsim.analysis.maps import engines

    monkeypatch.setitem(sys.modules, "distributed", None)  # import distributed fails
    assert not engines.dask_available()
    with open_engine("auto", workers=1) as eng:
        assert isinstance(eng, ProcessEngine)
    with pytest.raises(ValueError, match=r"pip install 'rotorsim\[cluster\]'"):
        open_engine("dask")
    with pytest.raises(ValueError, match="--workers sizes the LocalCluster"):
        open_engine("auto", scheduler="tcp://127.0.0.1:1", workers=2)


def _start(args: list[str], log: Path) -> subprocess.Popen:
    # Its own process group, so that it and its worker processes are stopped together.
    return subprocess.Popen(args, stdout=log.open("w"), stderr=subprocess.STDOUT,
                            start_new_session=True)


def _stop(proc: subprocess.Popen) -> None:
    if proc.poll() is None:
        os.killpg(proc.pid, signal.SIGTERM)
        try:
            proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(timeout=20)


@needs_dask
@pytest.mark.cluster
def test_identical_json_on_a_hand_started_scheduler(base, tmp_path):
    """``dask scheduler`` and ``dask worker --nworkers 2`` as subprocesses; the CLI connects."""
    dask = [sys.executable, "-m", "distributed.cli.dask_scheduler"]
    file = tmp_path / "scheduler.json"
    sched = _start([*dask, "--port", "0", "--no-dashboard", "--scheduler-file", str(file)],
                   tmp_path / "scheduler.log")
    worker = None
    try:
        deadline = time.monotonic() + 60
        while not file.exists() and time.monotonic() < deadline:
            time.sleep(0.2)
        assert file.exists(), (tmp_path / "scheduler.log").read_text()
        worker = _start([sys.executable, "-m", "distributed.cli.dask_worker", "--scheduler-file",
                         str(file), "--nworkers", "2", "--nthreads", "1", "--no-dashboard"],
                        tmp_path / "worker.log")
        address = json.loads(file.read_text())["address"]
        out = tmp_path / "map.json"
        assert main(["map", CASE, "--vary", VARY[0], "--vary", VARY[1], "--speeds", "2:6:2",
                     "--json", str(out), "--scheduler", address, "--quiet"]) == 0
        assert json.dumps(json.loads(out.read_text()), sort_keys=True) == _json(base)
    finally:
        for proc in (worker, sched):
            if proc is not None:
                _stop(proc)


# ------------------------------------------------------------------------ store and resume


def test_resume_computes_only_the_missing_points(base, tmp_path):
    store = tmp_path / "map.points.jsonl"
    stability_map(CASE, VARY, SPEEDS, engine="serial", store=store)
    lines = store.read_text().splitlines()
    assert len(lines) == 1 + 4  # the header and one line per point
    # As if killed half-way: two points on disk, the third cut off mid-line.
    store.write_text("\n".join(lines[:3]) + "\n" + lines[3][:25])
    kept = {tuple(json.loads(line)["index"]) for line in lines[1:3]}
    computed = []
    m = stability_map(CASE, VARY, SPEEDS, engine="serial", store=store, resume=True,
                      on_point=lambda rec: computed.append(tuple(rec["index"])))
    assert set(computed) == set(np.ndindex(2, 2)) - kept and len(computed) == 2
    assert m.run.from_store == 2 and m.run.computed == 2
    assert _json(m) == _json(base)
    assert len(store.read_text().splitlines()) == 5  # the partial line is gone
    # A store of finished points is refused without --resume, and for another map.
    with pytest.raises(ValueError, match="add --resume"):
        stability_map(CASE, VARY, SPEEDS, engine="serial", store=store)
    with pytest.raises(ValueError, match="holds another map"):
        stability_map(CASE, VARY, SPEEDS, engine="serial", store=store, resume=True, n_modes=9)
    again = stability_map(CASE, VARY, SPEEDS, engine="serial", store=store, resume=True)
    assert again.run.computed == 0 and _json(again) == _json(base)


def test_resume_after_the_process_is_killed(tmp_path, capsys):
    store, out = tmp_path / "m.points.jsonl", tmp_path / "m.json"
    args = ["map", CASE, "--vary", "blade.hinge.lag_damping=1000:5000:3", "--vary", VARY[1],
            "--speeds", "2:6:2", "--json", str(out), "--engine", "serial", "--quiet"]
    proc = subprocess.Popen([sys.executable, "-m", "rotorsim.cli", *args],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and proc.poll() is None:
            if store.exists() and store.read_text().count("\n") >= 1 + 2:
                break
            time.sleep(0.05)
        proc.kill()
        proc.wait(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
    n_done = store.read_text().count("\n") - 1  # complete lines: a cut-off one is dropped
    assert 1 <= n_done < 6, "the map should have been killed half-way"
    assert main([*args, "--resume"]) == 0
    printed = capsys.readouterr().out
    # Only the missing points were computed (a point being written when killed may be cut off).
    assert f"{6 - n_done} computed" in printed and f"{n_done} from the store" in printed
    assert _shape(json.loads(out.read_text())["max_growth_per_s"]) == (3, 2, 3)


def test_a_failed_point_is_recorded_and_the_map_goes_on(tmp_path, monkeypatch):
    import rotorsim.analysis.stability as stab

    real = stab.stability

    def flaky(rotor, *args, **kwargs):
        if rotor.spec.blade.hinge.offset == 0.4:
            raise RuntimeError("boom")
        return real(rotor, *args, **kwargs)

    monkeypatch.setattr(stab, "stability", flaky)
    store = tmp_path / "s.jsonl"
    # -1000 N m s/rad is refused by the description, 0.4 m by the (patched) analysis.
    m = stability_map(CASE, ["blade.hinge.lag_damping=-1000:3000:3", VARY[1]], SPEEDS,
                      engine="serial", store=store)
    d = m.to_dict()
    failed = {tuple(f["index"]): f["error"] for f in d["failed_points"]}
    assert set(failed) == {(0, 0), (0, 1), (1, 1), (2, 1)}
    assert "lag_damping" in failed[(0, 0)] and "RuntimeError: boom" in failed[(1, 1)]
    assert d["max_growth_per_s"][0][0] == [None] * 3 and d["margin"][1][1] is None
    assert all(g is not None for g in d["max_growth_per_s"][1][0])
    # Failures are results: resuming does not compute them again, unless a worker was lost.
    lines = store.read_text().splitlines()
    rec = json.loads(lines[-1])
    rec.update(retry=True)
    store.write_text("\n".join(lines) + "\n" + json.dumps(rec) + "\n")
    monkeypatch.setattr(stab, "stability", real)
    again = stability_map(CASE, ["blade.hinge.lag_damping=-1000:3000:3", VARY[1]], SPEEDS,
                          engine="serial", store=store, resume=True)
    assert again.run.computed == 1 and tuple(rec["index"]) not in again.errors


# ------------------------------------------------------------------------------ plot, CLI


def test_plots(base, tmp_path):
    from rotorsim.cli.args import save_figure
    from rotorsim.cli.map import deutsch_criterion

    keys = [a.key for a in base.parameters]
    crit = deutsch_criterion(CASE, [], keys)
    assert crit is not None and crit((1000.0, 0.3)) < 0 < crit((5000.0, 0.3))
    assert deutsch_criterion("rotor4-soft", [], ["hub.mass"]) is None  # no support
    fig, axs = base.plot(quantity="growth", analytic=crit)
    assert len(axs) == 3  # one panel per offset, and the summary
    save_figure(fig, tmp_path / "growth.png")  # (a second save would cost seconds, not checks)
    assert (tmp_path / "growth.png").stat().st_size > 10_000
    fig, axs = base.plot(quantity="margin")
    assert axs[-1].get_title() == "margin over the speeds"
    from rotorsim.analysis.maps import StabilityMap

    one = StabilityMap.from_dict(json.loads(json.dumps(base.to_dict())))
    assert _json(one) == _json(base)  # the JSON reads back
    single = stability_map(CASE, [VARY[0]], SPEEDS[:2], engine="serial")
    fig, axs = single.plot(analytic=lambda v: v[0] - 3e3)
    assert len(axs) == 2  # one panel and the peak-growth curve


def test_cli_writes_json_plot_and_store(tmp_path, capsys):
    out = tmp_path / "out" / "map.json"
    assert main(["map", CASE, "--vary", "blade.hinge.lag_damping=1000:5000:2", "--speeds",
                 "2:3:1", "--json", str(out), "--plot", str(tmp_path / "map.png"),
                 "--engine", "serial", "--quiet"]) == 0
    printed = capsys.readouterr().out
    assert "hammond-1974: 2 points (2) x 2 speeds" in printed and "margin [1/s]" in printed
    assert (tmp_path / "out" / "map.points.jsonl").exists() and (tmp_path / "map.png").exists()
    assert _shape(json.loads(out.read_text())["max_growth_per_s"]) == (2, 2)


@pytest.mark.parametrize("extra, match", [
    (["--vary", "blade.hinge.lag_damping:0:8000:6"], "expected KEY=START:STOP:N"),
    (["--vary", "blade.hinge.nonsense=0:1:2"], "no key 'nonsense'"),
    (["--vary", "blade.hinge.lag_damping=0:1:0"], "N must be at least 1"),
    (["--vary", VARY[0], "--speeds", "2:1:1"], "--speeds"),
    (["--vary", VARY[0], "--speeds", "2:x:1"], "--speeds must be START:STOP:STEP"),
    (["--vary", VARY[0], "--scheduler", "tcp://127.0.0.1:9", "--workers", "2"],
     "--workers sizes the LocalCluster"),
    (["--vary", VARY[0], "--vary", VARY[1], "--vary", "blade.rigid.mass=90:100:2",
      "--plot", "p.png"], "one or two --vary parameters"),
    (["--vary", VARY[0], "--plot", "p.nope"], "unknown image format"),
])
def test_cli_bad_input_is_one_line(extra, match, tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    args = ["map", CASE, "--speeds", "2:4:1", "--engine", "serial", "--quiet", *extra]
    if extra.count("--speeds") == 1:
        args.remove("--speeds")
        args.remove("2:4:1")
    assert main(args) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and err.startswith("rotorsim: error:") and match in err
    assert not list(tmp_path.iterdir())  # nothing started, nothing written


def test_neutral_margin_is_zero_not_minus_zero():
    """A neutral rotor (largest growth 0.0) had margin -0.0, printed "margin -0 to -0"
    and stored as -0.0 (regression test)."""
    from rotorsim.analysis.maps.point import margin_of

    m = margin_of([0.0, -0.5, None], [])
    assert m == 0.0 and math.copysign(1.0, m) == 1.0
    assert margin_of([0.2], [{"peak_growth_per_s": 0.3}]) == -0.3
    assert margin_of([None], []) is None
