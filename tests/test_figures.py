"""The figures' house style, checked on the drawn figures: one column wide, no text below
9 pt, legends off the axes, families named in words; and the schematics drawn from the model
(the force diagram's forces are the rigid model's)."""

import io
import math
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
import pytest  # noqa: E402

from flexwing.flight import simulate
from flexwing.models import rigid  # noqa: E402
from flexwing.paper import designs  # noqa: E402
from flexwing.present import animation, figures

figures.apply_style()
CODE_NAMES = ("flexible_tips", "flexible_base", "thick_edges", "thick_middle", "C_D", "mu")


@pytest.fixture(scope="module")
def control():
    return simulate.fly(designs.control())


def check_house_style(fig):
    """Width of the PNG at most the column, every text >= MIN_FONT_PT, no legend on data."""
    width_px = fig.get_size_inches()[0] * fig.dpi
    assert width_px <= figures.COLUMN_PX + 1
    buf = io.BytesIO()  # as the notebook writes it: a tight bounding box, which a legend
    fig.savefig(buf, format="png", bbox_inches="tight")  # sticking out would widen; this
    # draw also lays out the legends measured below (a draw before it drew the figure twice)
    png_width = int.from_bytes(buf.getvalue()[16:20], "big")
    assert png_width <= figures.COLUMN_PX + 12, png_width
    assert fig.dpi == figures.DPI
    sizes = figures.text_sizes(fig)
    assert sizes and min(sizes) >= figures.MIN_FONT_PT, min(sizes)
    renderer = fig.canvas.get_renderer()
    for ax in fig.axes:
        leg = ax.get_legend()
        if leg is not None:  # an axes legend must sit outside its axes
            lb, ab = leg.get_window_extent(renderer), ax.get_window_extent(renderer)
            assert lb.x0 >= ab.x1 - 1 or lb.y1 <= ab.y0 + 1, "legend drawn on the data"
    plain = re.sub(r"\$[^$]*\$", " ", " ".join(  # outside mathtext, which typesets C_D
        t.get_text() for t in fig.findobj(matplotlib.text.Text)))
    words = set(re.findall(r"[A-Za-z_]+", plain))
    assert not words & set(CODE_NAMES), words & set(CODE_NAMES)
    plt.close(fig)


@pytest.mark.parametrize("make", [
    figures.design_sketches, figures.moment_ratio_figure, figures.scaling_loads,
    figures.time_scales_figure, figures.coefficient_curves, figures.pane_idealization,
    figures.circulation_curves,
    lambda: figures.oscillograms((0.03, 0.0575), 0.015),
])
def test_cheap_figures_follow_the_house_style(make):
    check_house_style(make())


def test_flight_figures_follow_the_house_style(control):
    check_house_style(figures.control_validation(control))
    check_house_style(figures.force_diagram(control))
    check_house_style(figures.release_setup(control, 45.0))
    check_house_style(figures.trajectories([], control))


def test_wing_labels_are_words():
    assert figures.wing_label(designs.flexible_tips(0.05)) == "flexible tips, $L_r/L$ = 0.05"
    assert figures.wing_label(designs.thick_edges(0.4)).startswith("thick edges, $W_r/W$")
    assert figures.wing_label(designs.control()) == "control (uniform)"


def test_force_diagram_forces_are_the_rigid_models(control):
    """The forces drawn are those the model integrates: their sum is m dv/dt (+ weight) and
    the torques give I thetaddot, at several states of the flight."""
    wing = control.wing
    p = rigid.params(wing)
    for t in (0.2, 0.45, 0.7):
        r = control.df.iloc[int(np.searchsorted(control.df["t"], t))]
        y = [r["x"], r["z"], r["vx"], r["vz"], r["theta"], r["thetadot"]]
        loads = figures.plate_loads(wing, y)
        d = rigid.rhs(t, np.array(y, dtype=float), p)
        total = loads["weight"] + loads["drag"] + loads["lift"] + loads["rotational lift"]
        assert np.allclose(total, wing.mass * np.array([d[2], d[3]]), rtol=1e-9, atol=1e-12)
        torque = loads["lift torque"] - loads["dissipative torque"]
        assert math.isclose(torque, wing.I * d[5], rel_tol=1e-9, abs_tol=1e-15)
        # drag opposes the velocity; lift is normal to it
        v = np.array([r["vx"], r["vz"]])
        assert np.dot(loads["drag"], v) <= 0
        assert abs(np.dot(loads["lift"], v)) < 1e-12 * np.linalg.norm(v) + 1e-15


def test_pane_idealization_uses_the_models_hinges():
    fig = figures.pane_idealization(ratio=0.5)
    # hinge markers (white circles) sit at y = +-L_r/2 for tips and at 0 for the base
    hinge_y = []
    for ax in fig.axes[1:3]:
        ys = sorted(round(float(x), 6) for ln in ax.lines if ln.get_marker() == "o"
                    for x in ln.get_xdata())
        hinge_y.append(ys)
    L_r = designs.flexible_tips(0.5).L_r * 1e3
    assert hinge_y[0] == pytest.approx([-L_r / 2, L_r / 2])
    assert hinge_y[1] == pytest.approx([0.0])
    plt.close(fig)


def test_folding_band_of_one_family_never_covers_the_other():
    """Test fixture (not data): two small sweep frames; the base folds below 0.5."""
    ratios = np.array([0.2, 0.4, 0.6, 0.8])
    tips = pd.DataFrame({"ratio": ratios, "status": "ok", "deflection": [4.0, 3, 2, 1],
                         "Omega_peak": 40.0})
    base = pd.DataFrame({"ratio": ratios, "status": ["folded", "folded", "ok", "ok"],
                         "deflection": [np.nan, np.nan, -1.0, -0.5], "Omega_peak": 45.0})
    fig = figures.bending_direction_figure({"flexible_tips": tips, "flexible_base": base})
    tips_ax, base_ax = fig.axes[0], fig.axes[1]
    assert not [p for p in tips_ax.patches if p.get_label() == figures.FOLD_LABEL]
    assert [p for p in base_ax.patches if p.get_label() == figures.FOLD_LABEL]
    check_house_style(fig)
    fig = figures.hinge_frequency_figure({"flexible_tips": tips, "flexible_base": base})
    ax = fig.axes[0]
    strips = [p for p in ax.patches if figures.FOLD_LABEL in str(p.get_label())]
    assert strips
    for s in strips:  # a strip in axes coordinates along the bottom, not a full-height band
        y0, y1 = s.get_path().get_extents(s.get_patch_transform()).intervaly
        assert y1 - y0 < 0.1
    check_house_style(fig)


def _frames(html):
    import base64

    from PIL import Image

    data = re.findall(r'data:image/png;base64,([^"]+)"', html)
    return [np.asarray(Image.open(io.BytesIO(base64.b64decode(d.replace("\\n", "")))))
            for d in data]


def test_blitted_animation_shows_the_frames_matplotlib_draws():
    """The fast animation path against matplotlib's own to_jshtml: same player, same number
    of frames, the same pixels but where a moving line crosses an axis spine."""
    from flexwing import studies

    flight = studies.paper.spanwise_flight("flexible_tips", 0.6)
    fast = animation.animation_html(animation.animate_flight(flight, n_frames=12))
    slow_anim = animation.animate_flight(flight, n_frames=12)
    del slow_anim.flexwing_frames
    slow = animation.animation_html(slow_anim)
    a, b = _frames(fast), _frames(slow)
    assert len(a) == len(b) == 12
    for x, y in zip(a, b, strict=True):
        assert x.shape == y.shape
        assert (x != y).any(axis=2).sum() <= 20  # pixels, of 257 040
    strip = re.compile(r'data:image/png;base64,[^"]+"|[0-9a-f]{32}')
    assert strip.sub("", fast) == strip.sub("", slow)  # the same player around the frames
    assert "maxcdn" not in fast
    assert re.search(r'<img id="_anim_img\w+" alt="Animation of one simulated flight', fast)
    assert re.search(r'id="_anim_slider\w+" type="range" aria-label="[^"]+"', fast)
    assert not re.search("[\u23e9-\u23fa]", fast)  # media-control glyphs most fonts lack


# ------------------------------------------------------------ the extension chapters' figures
def _figure_functions(module):
    """Every public function of a figure module that draws (all but the tables)."""
    import inspect

    return {name for name, f in inspect.getmembers(module, inspect.isfunction)
            if f.__module__ == module.__name__ and not name.startswith("_")
            and not name.endswith("_table")}


AM_FIGURES = ["control_comparison", "transients_figure", "regime_figure"]
COUPLED_FIGURES = ["performance", "trajectories", "flapping", "shapes", "swing"]


def test_every_extension_figure_is_checked_for_the_house_style():
    from flexwing.present import figures_added_mass, figures_coupled

    assert _figure_functions(figures_added_mass) == set(AM_FIGURES)
    assert _figure_functions(figures_coupled) == set(COUPLED_FIGURES)


@pytest.mark.parametrize("name", AM_FIGURES)
def test_added_mass_figures_follow_the_house_style(name):
    """The figures of book/added_mass.md (they read the study cache)."""
    from flexwing.present import figures_added_mass

    check_house_style(getattr(figures_added_mass, name)())


@pytest.fixture(scope="module")
def coupled_inputs():
    """The studies book/coupled.md draws, with the chapter's arguments."""
    from flexwing import studies

    dec = studies.coupled.DECOUPLED
    sweeps = {f: {"printed": studies.paper.spanwise_sweep(f), "coupled": studies.coupled.sweep(f),
                  dec: studies.paper.spanwise_sweep(f, dec)} for f in designs.SPANWISE}

    def three(f, r, r_variant=None):
        return [studies.paper.spanwise_flight(f, r), studies.coupled.flight(f, r),
                studies.coupled.flight(f, r if r_variant is None else r_variant, "articulated")]

    pairs = {"flexible_tips": three("flexible_tips", 0.25),
             "flexible_base": three("flexible_base", 0.8)}
    lam_min = min(designs.TABLE1_SPANWISE_RATIOS)
    lam_art = studies.paper.most_flexible_flying("flexible_base", dec)
    tr_pairs = {"flexible_tips": three("flexible_tips", lam_min),
                "flexible_base": three("flexible_base", lam_min, lam_art)}
    return {"performance": (sweeps,), "swing": (sweeps,), "shapes": (pairs,),
            "flapping": (pairs,), "trajectories": (tr_pairs, studies.paper.control_flight())}


@pytest.mark.parametrize("name", COUPLED_FIGURES)
def test_coupled_figures_follow_the_house_style(name, coupled_inputs):
    """The figures of book/coupled.md, on the chapter's own studies."""
    from flexwing.present import figures_coupled

    fig = getattr(figures_coupled, name)(*coupled_inputs[name])
    assert len(fig.legends) == 1 and not [ax for ax in fig.axes if ax.get_legend()]
    check_house_style(fig)


CENTRAL_FIGURES = ["budget_figure", "meander_figure"]


@pytest.fixture(scope="module")
def central_inputs():
    """The studies book/central_claim.md draws, with the chapter's arguments."""
    from flexwing import studies

    sweeps = {"paper's articulated model": studies.paper.spanwise_sweep("flexible_tips"),
              "coupled model (extension)": studies.coupled.sweep("flexible_tips")}
    return {"budget_figure": (studies.central_claim.budget(), sweeps,
                              studies.paper.control_flight().range),
            "meander_figure": ()}


@pytest.mark.parametrize("name", CENTRAL_FIGURES)
def test_central_claim_figures_follow_the_house_style(name, central_inputs):
    from flexwing.present import figures_central_claim

    assert _figure_functions(figures_central_claim) == set(CENTRAL_FIGURES)
    fig = getattr(figures_central_claim, name)(*central_inputs[name])
    assert len(fig.legends) == 1 and not [ax for ax in fig.axes if ax.get_legend()]
    check_house_style(fig)
