"""Figures read as a report's reader reads them: legends, labels, scales, file names."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import math  # noqa: E402

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.colors import to_rgba  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from mpl_toolkits.mplot3d import proj3d  # noqa: E402

import rotorsim  # noqa: E402
from rotorsim.analysis.equilibrium import equilibrium  # noqa: E402
from rotorsim.analysis.fan import fan  # noqa: E402
from rotorsim.analysis.resonance import Resonance  # noqa: E402
from rotorsim.analysis.shapes import SpanShape, spanwise_shapes  # noqa: E402
from rotorsim.analysis.track import Branch, FanDiagram  # noqa: E402
from rotorsim.cli import main  # noqa: E402
from rotorsim.examples import princeton_blade  # noqa: E402
from rotorsim.plotting.fan import (  # noqa: E402
    UNSTABLE_GROWTH,
    ambiguous_stretches,
    plot_fan,
    plot_shares,
)
from rotorsim.plotting.modes import plot_modes  # noqa: E402
from rotorsim.plotting.shapes import plot_mode_3d, plot_shapes  # noqa: E402

SPEED = 2.0


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


@pytest.fixture(scope="module")
def rotor():
    """4 blades x 4 bodies, flap and lag hinges on the soft hub: cheap, with hub modes."""
    return rotorsim.load_case("rotor4-soft").with_bodies(4).with_dofs(("flap", "lag"))


@pytest.fixture(scope="module")
def model(rotor):
    return rotorsim.build_model(rotor)


@pytest.fixture(scope="module")
def modes(model):
    return rotorsim.mbs_modes(model, SPEED, n_modes=12)


@pytest.fixture(scope="module")
def small_fan(rotor):
    """Through the ground-resonance coalescence: refined and ambiguous steps there."""
    return fan(rotor, np.round(np.arange(0.0, 5.51, 0.5), 6), n_modes=8, workers=1)


def _branch(family, whirl, f, g=None, amb=None, order=1, k=1):
    f = np.asarray(f, dtype=float)
    return Branch(family=family, order=order, nodal_diameter=k, whirl=whirl, frequency_hz=f,
                  growth_rate_per_s=np.zeros_like(f) if g is None else np.asarray(g, float),
                  ambiguous=np.zeros(f.size, bool) if amb is None else np.asarray(amb, bool),
                  indices=np.arange(f.size))


@pytest.fixture
def synthetic_fan():
    """The reviewed case: the first flap branch progressive, one unstable, one ambiguous run."""
    s = np.array([0.0, 1.0, 2.0, 2.25, 2.5, 3.0, 4.0])
    one = np.ones_like(s)
    amb = np.array([0, 0, 1, 1, 1, 0, 0], bool)
    branches = (
        _branch("flap", "progressive", 1.0 + s),
        _branch("flap", "regressive", 1.0 + 0.8 * s),
        _branch("lag", None, 3.0 * one, order=1, k=0),
        _branch("hub", "regressive", 2.0 + 0.1 * s, g=[0, 0, 0, 0, 0.5, 1.0, 2.0], amb=amb),
        _branch("hub", "progressive", 2.0 + 0.2 * s, g=[0, 0, 0, 0, -0.5, -1.0, -2.0], amb=amb),
    )
    return FanDiagram(case="synthetic", speeds_hz=s, branches=branches, modes=(), n_blades=4)


# ------------------------------------------------------------------ modes


def test_modes_legend_colours_are_the_bar_colours(modes):
    fig, ax = plot_modes(modes)
    legend = {t.get_text(): h for t, h in zip(ax.get_legend().get_texts(),
                                             ax.get_legend().legend_handles, strict=True)}
    families = [lab.family for lab in modes.labels]
    for bar, fam in zip(ax.patches, families, strict=True):
        assert to_rgba(legend[fam].get_facecolor()) == to_rgba(bar.get_facecolor()), fam
    assert set(legend) == set(families)  # only the families present
    assert len({to_rgba(h.get_facecolor()) for h in legend.values()}) == len(legend)


# -------------------------------------------------------------------- fan


def _lines(ax, prefix):
    return [ln for ln in ax.lines if str(ln.get_gid() or "").startswith(prefix)]


def _legend(ax):
    leg = ax.get_legend()
    assert leg is not None
    return dict(zip((t.get_text() for t in leg.get_texts()), leg.legend_handles, strict=True))


@pytest.mark.parametrize("which", ["synthetic", "small"])
def test_fan_legend_matches_every_line_style(which, synthetic_fan, small_fan):
    diagram = synthetic_fan if which == "synthetic" else small_fan
    fig, (ax_f, _) = plot_fan(diagram)
    legend = _legend(ax_f)
    # Family entries are colour patches, the colour of every line of the
    # family: families mix whirls, a line style there would mislead.
    for i, b in enumerate(diagram.branches):
        (line,) = _lines(ax_f, f"branch {i}")
        entry = legend[b.family]
        assert not isinstance(entry, Line2D)
        assert to_rgba(entry.get_facecolor()) == to_rgba(line.get_color())
    # Every line style drawn is explained by a legend line of that style.
    drawn = {ln.get_linestyle() for ln in _lines(ax_f, "branch ") + _lines(ax_f, "per-rev")}
    explained = {h.get_linestyle() for h in legend.values() if isinstance(h, Line2D)}
    assert drawn <= explained
    assert any(":" == ln.get_linestyle() for ln in _lines(ax_f, "branch ")) == \
        any(h.get_linestyle() == ":" for h in legend.values() if isinstance(h, Line2D))
    if _lines(ax_f, "unstable"):
        assert any(t.startswith("unstable") for t in legend)
    if _lines(ax_f, "ambiguous"):
        assert any("ambiguous" in t for t in legend)


def test_fan_labels_every_branch_once(synthetic_fan, small_fan):
    for diagram in (synthetic_fan, small_fan):
        fig, (ax_f, _) = plot_fan(diagram)
        labels = {t.get_gid(): t.get_text() for t in ax_f.texts
                  if str(t.get_gid() or "").startswith("branch-label")}
        assert len(labels) == len(diagram.branches)
        for i, b in enumerate(diagram.branches):
            assert labels[f"branch-label {i}"].endswith(b.name)
        names = [b.name for b in diagram.branches]
        if len(set(names)) == len(names):
            assert len(set(labels.values())) == len(labels)


def test_ambiguous_stretches_merge_refined_neighbours():
    s = np.array([0.0, 1.0, 1.5, 1.75, 2.0, 3.0, 4.0, 5.0])
    amb = np.array([0, 1, 0, 1, 1, 0, 0, 1], bool)
    runs = ambiguous_stretches(amb, s)
    assert [r.tolist() for r in runs] == [[1, 3, 4], [7]]
    assert ambiguous_stretches(np.zeros(3, bool), s[:3]) == []


def test_fan_marks_ambiguity_once_per_stretch_hollow(synthetic_fan, small_fan):
    for diagram in (synthetic_fan, small_fan):
        fig, (ax_f, _) = plot_fan(diagram)
        marks = _lines(ax_f, "ambiguous")
        runs = sum(len(ambiguous_stretches(b.ambiguous, diagram.speeds_hz))
                   for b in diagram.branches)
        assert runs > 0 and len(marks) == runs
        for m in marks:
            assert len(m.get_xdata()) == 1
            assert m.get_markerfacecolor() == "none" and m.get_markersize() <= 6
    # three flagged speeds per hub branch at the synthetic crossing, one mark each
    assert len(_lines(plot_fan(synthetic_fan)[1][0], "ambiguous")) == 2


def test_fan_growth_panel_has_a_legend_naming_growing_branches(synthetic_fan, small_fan):
    for diagram in (synthetic_fan, small_fan):
        fig, (_, ax_g) = plot_fan(diagram)
        legend = _legend(ax_g)
        moving = [b for b in diagram.branches
                  if np.max(np.abs(b.growth_rate_per_s)) > UNSTABLE_GROWTH]
        assert moving
        for b in moving:
            assert b.name in legend
        # mirror-image growth curves of a coalesced pair stay told apart
        shown = [(h.get_color(), h.get_linestyle(), h.get_marker()) for t, h in legend.items()
                 if t in {b.name for b in moving}]
        assert len(set(shown)) == len(shown)


# ----------------------------------------------------------------- shares


def test_shares_curves_use_every_diagram_speed(small_fan):
    assert len(small_fan.speeds_hz) > 12  # refinement added speeds
    for b in range(len(small_fan.branches)):
        fig, ax = plot_shares(small_fan, b)
        shares = small_fan.shares(b)
        lines = _lines(ax, "share ")
        assert lines
        for ln in lines:
            kind = ln.get_gid().removeprefix("share ")
            np.testing.assert_array_equal(ln.get_xdata(), small_fan.speeds_hz)
            assert np.max(ln.get_ydata()) == np.max(shares[kind])
        plt.close(fig)


def test_shares_plot_shows_the_refined_resonance_share(small_fan):
    b = 0
    br = small_fan.branches[b]
    res = Resonance(speed_hz=2.345, frequency_hz=float(br.frequency_hz[0]), branch=br.name,
                    partner="lag 1 K1", kind="crossing", share=0.42, coupled_kind="lag")
    other = Resonance(speed_hz=1.0, frequency_hz=1.0, branch="not this one", partner="x",
                      kind="crossing", share=0.9, coupled_kind="lag")
    fig, ax = plot_shares(small_fan, b, resonances=[res, other])
    (star,) = _lines(ax, "resonance")
    assert star.get_xdata().tolist() == [2.345] and star.get_ydata().tolist() == [0.42]
    assert any("0.42" in t and "2.345" in t for t in _legend(ax))
    assert _lines(ax, "share lag")  # the coupled kind's curve is drawn with it


def test_cli_shares_plot_says_which_files_it_wrote(tmp_path, capsys, rotor):
    speeds = ["--speeds", "4.0:5.0:0.5", "--modes", "6"]
    names = [b.name for b in fan(rotor, [4.0, 4.5, 5.0], n_modes=6, workers=1).branches]
    wanted = list(dict.fromkeys(names))[:2]
    target = tmp_path / "sh.png"
    argv = ["fan", "rotor4-soft", "--bodies", "4", "--dofs", "flap,lag", *speeds, "--quiet",
            "--workers", "1", "--shares-plot", str(target)]
    for name in wanted:
        argv += ["--branch", name]
    assert main(argv) == 0
    err = capsys.readouterr().err
    for name in wanted:
        path = tmp_path / f"sh-{name.replace(' ', '_')}.png"
        assert path.stat().st_size > 5_000
        assert f"wrote {path}" in err
    assert not target.exists()


# ----------------------------------------------------------------- shapes


def _mode(modes, family, k):
    return next(i for i, lab in enumerate(modes.labels)
                if lab.family == family and lab.nodal_diameter == k)


def _real_lines(panel):
    return [ln for ln in panel.lines if ln.get_label().startswith("blade ")]


def test_shape_plot_every_blade_visible(rotor, modes):
    # K = 2: blades 0 and 2 (and 1 and 3) move alike, their lines coincide
    shape = spanwise_shapes(rotor, modes, _mode(modes, "flap", 2))
    np.testing.assert_allclose(shape.w[0], shape.w[2], atol=1e-9 * np.abs(shape.w).max())
    fig, panels = plot_shapes(shape)
    lines = _real_lines(panels[2])
    assert len(lines) == rotor.n_blades
    looks = {(ln.get_marker(), ln.get_markersize(), ln.get_linewidth()) for ln in lines}
    assert len(looks) == len(lines)
    handles = {h.get_label(): h for h in fig.legends[0].legend_handles}
    for ln in lines:
        h = handles[ln.get_label()]
        assert (h.get_color(), h.get_marker(), h.get_linewidth()) == \
            (ln.get_color(), ln.get_marker(), ln.get_linewidth())


def test_shape_plot_is_normalised_and_says_so(rotor, modes):
    shape = spanwise_shapes(rotor, modes, _mode(modes, "flap", 2))
    assert not math.isclose(np.abs(np.stack([shape.u, shape.v, shape.w])).max(), 1.0)
    fig, panels = plot_shapes(shape)
    peak = max(np.max(np.abs(ln.get_ydata())) for a in panels[:3] for ln in a.lines
               if ln.get_label().startswith("blade ") or ln.get_linestyle() == "--")
    assert peak == pytest.approx(1.0, abs=1e-12)
    for a in panels[:3]:
        assert "max|u,v,w|" in a.get_ylabel()
    fig, panels = plot_shapes(shape, normalise=False)
    assert panels[2].get_ylabel() == "w (flap) [m]"


def test_shape_plot_does_not_magnify_noise(rotor, modes):
    shape = spanwise_shapes(rotor, modes, _mode(modes, "flap", 2))
    fig, panels = plot_shapes(shape)
    by_name = dict(zip(("u", "v", "w", "alpha"), panels, strict=True))
    for name in ("u", "alpha"):  # no axial or torsion DOF: nothing but rounding
        a = by_name[name]
        assert any(t.get_gid() == "negligible" for t in a.texts), name
        lo, hi = a.get_ylim()
        scale = 1.0 if name == "u" else 1.0 / float(shape.x[-1] - shape.x[0])
        assert hi - lo >= 2.0 * scale
    assert not any(t.get_gid() == "negligible" for t in by_name["w"].texts)


def test_shape_plot_torsion_mode_scaled_by_its_twist():
    x = np.linspace(0.0, 4.0, 5)
    alpha = np.tile(0.02 * x / 4.0, (2, 1)).astype(complex)
    noise = np.full((2, 5), 1e-12, complex)
    shape = SpanShape(x=x, u=noise, v=noise, w=noise, alpha=alpha, mode=0,
                      eigenvalue=complex(0, 100.0), label="1st torsion", method="test",
                      speed_hz=0.0, hub_included=False)
    fig, panels = plot_shapes(shape)
    assert max(np.max(np.abs(ln.get_ydata())) for ln in _real_lines(panels[3])) == \
        pytest.approx(1.0)
    assert "max|alpha|" in panels[3].get_ylabel()
    assert all(any(t.get_gid() == "negligible" for t in a.texts) for a in panels[:3])


def _overlapping_tick_labels(ax):
    """Neighbouring tick labels of a 3-D axes closer on screen than 0.3 of their height."""
    fig = ax.figure
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    lims = np.array([ax.get_xlim(), ax.get_ylim(), ax.get_zlim()])
    bad = []
    for i, axis in enumerate((ax.xaxis, ax.yaxis, ax.zaxis)):
        lo, hi = sorted(lims[i])
        locs = [t for t in axis.get_majorticklocs() if lo - 1e-9 <= t <= hi + 1e-9]
        texts = axis.get_major_formatter().format_ticks(locs)
        font = axis.get_major_ticks()[0].label1.get_fontproperties()
        sizes = [renderer.get_text_width_height_descent(t, font, ismath=False)[:2]
                 for t in texts]
        corner = lims[:, 0].copy()
        centres = []
        for t in locs:
            corner[i] = t
            xy = proj3d.proj_transform(*corner, ax.get_proj())[:2]
            centres.append(ax.transData.transform(xy))
        for j in range(len(locs) - 1):
            dx, dy = np.abs(centres[j + 1] - centres[j])
            (w1, h1), (w2, h2) = sizes[j], sizes[j + 1]
            gap = 0.3 * max(h1, h2)  # touching labels read as one
            if dx < 0.5 * (w1 + w2) + gap and dy < 0.5 * (h1 + h2) + gap:
                bad.append(("xyz"[i], texts[j], texts[j + 1]))
    return bad, [len(a.get_majorticklocs()) for a in (ax.xaxis, ax.yaxis, ax.zaxis)]


def test_snapshot_tick_labels_do_not_overlap(rotor, model, modes):
    fig, ax = plot_mode_3d(rotor, model, equilibrium(model, SPEED), modes,
                           _mode(modes, "flap", 2))
    bad, counts = _overlapping_tick_labels(ax)
    assert bad == [] and min(counts) >= 2


def test_snapshot_of_a_single_blade_tick_labels_do_not_overlap():
    # one blade: the short axis is y
    blade = princeton_blade(n_bodies=4)
    model = rotorsim.build_model(blade)
    modes = rotorsim.mbs_modes(model, 0.0, n_modes=4)
    fig, ax = plot_mode_3d(blade, model, None, modes, 0)
    bad, counts = _overlapping_tick_labels(ax)
    assert bad == [] and min(counts) >= 2
