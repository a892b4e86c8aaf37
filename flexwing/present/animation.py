"""The flight animation of the spanwise chapter and its self-contained HTML player.

:func:`animate_flight` draws one flight as a matplotlib animation: a side view (the chord on its
trajectory) beside a back view (the wing's shape in its own frame). :func:`animation_html`
writes it as matplotlib's JavaScript player (``to_jshtml``) that works offline: the player's
Font Awesome icons, linked from a CDN, become text, and the frames are drawn blitted (the still
part of the figure once, the moving lines on top of it), which is four times faster than
``to_jshtml`` and the same pixel for pixel except where a moving line crosses an axis spine.
The blitted player reads three of matplotlib's private attributes of an animation (its figure,
interval and repeat flag) and one of its HTML writer (the saved frames); matplotlib is pinned
in environment.txt, and tests/test_figures.py checks the player against ``to_jshtml``.
"""

from __future__ import annotations

import base64
import io
import math
import re
import tempfile
from html import escape
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.animation import FuncAnimation, HTMLWriter
from matplotlib.backends.backend_agg import FigureCanvasAgg
from PIL import Image

from flexwing.models import articulated
from flexwing.present.figures import COLORS, X_LABEL, Z_LABEL, figure, wing_label


def animate_flight(flight, n_frames: int = 60):
    """A side view (trajectory) and back view (wing shape in its own frame) of one flight,
    as a matplotlib animation (render with ``.to_jshtml()``)."""

    df, wing = flight.df, flight.wing
    idx = np.linspace(0, len(df) - 1, n_frames).astype(int)
    fig, (a1, a2) = figure(3.4, ncols=2, gridspec_kw={"width_ratios": [1, 1.3]})
    a1.plot(df["x"], df["z"], color="0.8", lw=1)
    (chord,) = a1.plot([], [], color=COLORS[wing.family], lw=2.5)
    a1.set_aspect("equal")
    a1.set_xlabel(X_LABEL)
    a1.set_ylabel(Z_LABEL)
    a1.set_title("side view (chord ×4)")
    (shape,) = a2.plot([], [], "-o", color=COLORS[wing.family], ms=3)
    a2.set_xlim(-wing.L / 2 * 1.1e3, wing.L / 2 * 1.1e3)
    g_max = max(5.0, float(np.degrees(np.abs(df["gamma"]).max())))
    a2.set_ylim(-wing.L / 2 * 1e3 * math.sin(math.radians(g_max)) - 2,
                wing.L / 2 * 1e3 * math.sin(math.radians(g_max)) + 2)
    a2.set_xlabel("span position y (mm)")
    a2.set_ylabel("along the normal (mm)")
    a2.set_title(f"back view, wing frame: {wing_label(wing)}")
    label = a2.text(0.02, 0.9, "", transform=a2.transAxes, fontsize=9)

    def draw(k):
        r = df.iloc[idx[k]]
        dx, dz = wing.W * 2 * math.cos(r["theta"]), wing.W * 2 * math.sin(r["theta"])
        chord.set_data([r["x"] - dx, r["x"] + dx], [r["z"] - dz, r["z"] + dz])
        pts = np.array(articulated.pane_shape(wing, r["gamma"])) * 1e3
        shape.set_data(pts[:, 0], pts[:, 1])
        label.set_text(f"t = {r['t']:.2f} s, γ = {math.degrees(r['gamma']):+.1f}°")
        return chord, shape, label

    anim = FuncAnimation(fig, draw, frames=n_frames, interval=80, blit=False)
    anim.flexwing_frames = (draw, (chord, shape, label), n_frames)  # for animation_html
    anim.flexwing_alt = (f"Animation of one simulated flight of the {wing_label(wing)} wing, "
                         f"{n_frames} frames: left, the path seen from the side with the chord "
                         "drawn (four times its length) as the wing tumbles; right, the wing "
                         "seen from behind in its own frame, its panes flapping about the hinges.")
    plt.close(fig)
    return anim


#: Text for the player's Font Awesome icons, from characters that common fonts have (the
#: media-control block U+23E9-23FA is missing from DejaVu and showed as empty boxes).
_ANIMATION_ICONS = {
    "fa fa-minus": "−", "fa fa-plus": "+", "fa fa-fast-backward": "|◀", "fa fa-fast-forward": "▶|",
    "fa fa-step-backward": "‹", "fa fa-step-forward": "›", "fa fa-pause": "‖",
    "fa fa-play": "▶", "fa fa-play fa-flip-horizontal": "◀",
}


def _blitted_jshtml(anim) -> str:
    """What ``anim.to_jshtml()`` writes (matplotlib's own player and frames), with each frame
    drawn as its moving artists over the still part of the figure, drawn once. ``to_jshtml``
    draws the whole figure twice per frame (tick labels, titles and all): 3.9 s against 1.0 s
    for the spanwise chapter's 50 frames. The frames are the same pixel for pixel but where a
    moving line crosses an axis spine (at most 13 pixels of a frame), which it now covers."""

    draw, moving, n_frames = anim.flexwing_frames
    fig = anim._fig  # matplotlib's own attributes (pinned): the figure, interval and repeat
    anim._draw_was_started = True  # drawn here: no "deleted without rendering" warning
    canvas = FigureCanvasAgg(fig)  # the figure was closed: draw it on its own canvas
    for a in moving:
        a.set_visible(False)
    canvas.draw()
    still = canvas.copy_from_bbox(fig.bbox)
    for a in moving:
        a.set_visible(True)
    writer = HTMLWriter(fps=1000 / anim._interval, embed_frames=True,
                        default_mode="loop" if getattr(anim, "_repeat", False) else "once")
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "animation.html"
        writer.setup(fig, path, dpi=fig.dpi)
        for k in range(n_frames):
            draw(k)
            canvas.restore_region(still)
            for a in moving:
                a.axes.draw_artist(a)
            buf = io.BytesIO()
            Image.fromarray(np.asarray(canvas.buffer_rgba())).save(buf, format="png")
            writer._saved_frames.append(base64.encodebytes(buf.getvalue()).decode("ascii"))
        writer.finish()
        return path.read_text()


def animation_html(anim) -> str:
    """``anim.to_jshtml()`` made self-contained: matplotlib's player links Font Awesome from a
    CDN for its button icons, which an offline page cannot load; the icons become text. An
    animation made by :func:`animate_flight` is drawn blitted (``_blitted_jshtml``). The
    frame image gets the animation's description as alternative text and the frame slider a
    label."""

    html = _blitted_jshtml(anim) if hasattr(anim, "flexwing_frames") else anim.to_jshtml()
    html = re.sub(r'<link rel="stylesheet"\s+href="https://maxcdn[^"]*">', "", html)
    alt = getattr(anim, "flexwing_alt", "Animation of a simulated flight")
    html = re.sub(r'<img id="(_anim_img\w+)">',
                  lambda m: f'<img id="{m.group(1)}" alt="{escape(alt)}">', html)
    html = re.sub(r'<input id="(_anim_slider\w+)" type="range"',
                  r'<input id="\1" type="range" aria-label="frame of the animation"', html)
    return re.sub(r'<i class="([^"]*)"></i>', lambda m: _ANIMATION_ICONS.get(m.group(1), "·"),
                  html)
