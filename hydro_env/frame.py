"""A picture of the loop for ``render()`` that explains itself, drawn with numpy in about a
millisecond a frame.

One frame (:data:`FRAME_HEIGHT` x :data:`FRAME_WIDTH` pixels, both multiples of 16 as
video encoders like) is a strip chart of the last :data:`WIDTH` scheduler steps, newest
on the right:

- green band: the allowed force band, ``|F_L − F_Ld| ≤ δ``; the red line is the force
  deviation (F_L − F_Ld)/δ, so the red line inside the band means "in band";
- blue line: the velocity error (ẋd − x2)/v_ref, the cost's own scale;
- the vertical axis runs from −4 to 4 in those units (values beyond are drawn at the
  edge), with labelled ticks; the horizontal axis is the episode's time, a labelled tick
  at every whole second;
- a legend above the chart, the scenario's name and the time ``t = … s of … s``; a bar
  of the elapsed fraction along the bottom.

The fixed parts (axes, band, legend, labels) are drawn once per title and cached; a
frame copies them and adds the two lines, the time ticks and the time. Text is
rasterized with matplotlib's FreeType bindings and the DejaVu Sans font it ships (no
figure, no pyplot), each string once.
"""

from __future__ import annotations

import math
import os
from functools import lru_cache
from typing import Any

import numpy as np

WIDTH = 400  # pixels of the chart, one column per scheduler step
HEIGHT = 200  # pixels of the chart
SPAN = 4.0  # the chart shows [-SPAN, SPAN]
LEFT, RIGHT, TOP, BOTTOM = 40, 24, 56, 32  # pixels around the chart: ticks, legend, time
FRAME_WIDTH = LEFT + WIDTH + RIGHT  # 464
FRAME_HEIGHT = TOP + HEIGHT + BOTTOM  # 288
FONT_PT, FONT_DPI = 7.5, 100  # about 10 pixels from the baseline to the top of a capital

_BAND = np.array([214, 240, 214], dtype=np.uint8)
_GRID = np.array([226, 226, 226], dtype=np.uint8)
_ZERO = np.array([160, 160, 160], dtype=np.uint8)
_AXIS = np.array([90, 90, 90], dtype=np.uint8)
_TEXT = np.array([40, 40, 40], dtype=np.uint8)
_FORCE = np.array([200, 30, 30], dtype=np.uint8)
_VELOCITY = np.array([30, 70, 200], dtype=np.uint8)
_PROGRESS = np.array([120, 120, 120], dtype=np.uint8)

TICKS = (-4.0, -2.0, 0.0, 2.0, 4.0)  # the vertical axis's labelled ticks


def _row(values: np.ndarray) -> np.ndarray:
    """Chart rows of values in [-SPAN, SPAN] (row 0: +SPAN), clipped to the chart."""
    v = np.clip(np.nan_to_num(values), -SPAN, SPAN)
    return np.rint((SPAN - v) / (2.0 * SPAN) * (HEIGHT - 1)).astype(np.int64)


def _line(chart: np.ndarray, values: np.ndarray, color: np.ndarray, x0: int) -> None:
    """A 3-pixel-thick polyline of one value per column of ``chart``, from column ``x0``:
    each column is filled from the previous value's row to its own, one pixel beyond both."""
    if values.size == 0:
        return
    r = _row(values)
    prev = np.concatenate([r[:1], r[:-1]])
    lo = np.maximum(np.minimum(r, prev) - 1, 0)
    hi = np.minimum(np.maximum(r, prev) + 1, HEIGHT - 1)
    length = hi - lo + 1
    cols = np.repeat(np.arange(x0, x0 + values.size), length)
    start = np.repeat(np.cumsum(length) - length, length)
    rows = np.repeat(lo, length) + np.arange(cols.size) - start
    chart[rows, cols] = color


@lru_cache(maxsize=1)
def _font() -> Any:
    import matplotlib
    from matplotlib.ft2font import FT2Font

    font = FT2Font(os.path.join(matplotlib.get_data_path(), "fonts", "ttf", "DejaVuSans.ttf"))
    font.set_size(FONT_PT, FONT_DPI)
    return font


@lru_cache(maxsize=4096)
def _glyphs(text: str) -> tuple[np.ndarray, int]:
    """``text`` as coverage in [0, 1], (rows, cols) float32, and its baseline's row."""
    from matplotlib.ft2font import LoadFlags

    font = _font()
    font.set_text(text, 0.0, flags=LoadFlags.FORCE_AUTOHINT)
    font.draw_glyphs_to_bitmap(antialiased=True)
    cover = np.asarray(font.get_image(), dtype=np.float32) / 255.0
    return cover, cover.shape[0] - int(round(font.get_descent() / 64.0))


def text_width(text: str) -> int:
    """Pixels ``text`` takes across."""
    return int(_glyphs(text)[0].shape[1])


def _text(img: np.ndarray, text: str, x: int, baseline: int, color: np.ndarray = _TEXT,
          align: str = "left") -> None:
    """Blend ``text`` into ``img`` with its baseline on row ``baseline``; ``align``: the
    column ``x`` is the text's left end, centre or right end."""
    cover, base = _glyphs(text)
    h, w = cover.shape
    x = x - {"left": 0, "center": w // 2, "right": w}[align]
    y = baseline - base
    y0, x0 = max(y, 0), max(x, 0)
    y1, x1 = min(y + h, img.shape[0]), min(x + w, img.shape[1])
    if y1 <= y0 or x1 <= x0:
        return
    a = cover[y0 - y:y1 - y, x0 - x:x1 - x, None]
    region = img[y0:y1, x0:x1]
    region[...] = np.rint(region * (1.0 - a) + color * a).astype(np.uint8)


def _sample_line(img: np.ndarray, x: int, y: int, color: np.ndarray) -> None:
    img[y - 1:y + 2, x:x + 18] = color


@lru_cache(maxsize=16)
def _background(title: str) -> np.ndarray:
    """The fixed parts of a frame: chart, band, grid, axes, ticks, legend and title."""
    img = np.full((FRAME_HEIGHT, FRAME_WIDTH, 3), 255, dtype=np.uint8)
    chart = img[TOP:TOP + HEIGHT, LEFT:LEFT + WIDTH]
    for v in TICKS:
        chart[_row(np.array([v]))[0], :] = _GRID
    top, bottom = _row(np.array([1.0, -1.0]))
    chart[top:bottom + 1, :] = _BAND
    chart[_row(np.array([0.0]))[0], :] = _ZERO
    # the frame of the chart and the vertical axis's ticks with their labels
    img[TOP - 1, LEFT - 1:LEFT + WIDTH + 1] = _AXIS
    img[TOP + HEIGHT, LEFT - 1:LEFT + WIDTH + 1] = _AXIS
    img[TOP - 1:TOP + HEIGHT + 1, LEFT - 1] = _AXIS
    img[TOP - 1:TOP + HEIGHT + 1, LEFT + WIDTH] = _AXIS
    for v in TICKS:
        y = TOP + int(_row(np.array([v]))[0])
        img[y, LEFT - 5:LEFT - 1] = _AXIS
        _text(img, f"{v:+g}" if v else "0", LEFT - 7, y + 4, align="right")
    _text(img, "±δ", LEFT + WIDTH + 3, TOP + int(top) + 4)  # the band's edge, labelled
    # the title (the time goes at the right end of its row: draw_frame), then the legend
    if title:
        _text(img, title, LEFT, 14)
    _sample_line(img, LEFT, 26, _FORCE)
    _text(img, "force deviation (F_L − F_Ld)/δ", LEFT + 22, 30)
    x = LEFT + 22 + text_width("force deviation (F_L − F_Ld)/δ") + 14
    _sample_line(img, x, 26, _VELOCITY)
    _text(img, "velocity error (ẋd − x2)/v_ref", x + 22, 30)
    img[38:47, LEFT:LEFT + 18] = _BAND
    _text(img, "allowed force band: |F_L − F_Ld| ≤ δ", LEFT + 22, 46)
    return img


def draw_frame(force_ratio: np.ndarray, velocity_ratio: np.ndarray, progress: float,
               time_s: float | None = None, duration_s: float | None = None,
               agent_dt: float | None = None, title: str = "", steps: int | None = None
               ) -> np.ndarray:
    """A ``(FRAME_HEIGHT, FRAME_WIDTH, 3)`` uint8 frame of the last ``WIDTH`` steps.

    Args:
        force_ratio: (F_L − F_Ld)/δ per step, oldest first (the last WIDTH are drawn).
        velocity_ratio: (ẋd − x2)/v_ref per step, the same length.
        progress: elapsed fraction of the episode, in [0, 1].
        time_s: the episode's time at the newest step, s (shown when given).
        duration_s: the episode's duration, s (shown beside the time).
        agent_dt: the scheduler's step, s: places the time axis's ticks (none without it).
        title: drawn at the top left (the scenario's name).
        steps: the steps of the episode so far, when ``force_ratio`` holds only the last
            ones (default: its length).
    """
    img = _background(title).copy()
    chart = img[TOP:TOP + HEIGHT, LEFT:LEFT + WIDTH]
    f = np.asarray(force_ratio, dtype=float)[-WIDTH:]
    v = np.asarray(velocity_ratio, dtype=float)[-WIDTH:]
    if steps is None and np.size(force_ratio) > WIDTH:
        steps = int(np.size(force_ratio))
    x0 = WIDTH - f.size
    _line(chart, v, _VELOCITY, x0)
    _line(chart, f, _FORCE, x0)
    total = f.size if steps is None else int(steps)
    below = TOP + HEIGHT + 1
    if agent_dt is not None and agent_dt > 0 and total > 0:
        # step k (0-based) ends at (k + 1)*dt and sits in column x0 + k - (total - f.size)
        first = total - f.size
        t_first, t_last = (first + 1) * agent_dt, total * agent_dt
        step_s = 1.0 if WIDTH * agent_dt <= 8.0 else 10.0 ** math.ceil(math.log10(WIDTH * agent_dt / 8))
        for s in np.arange(math.ceil(t_first / step_s - 1e-9), math.floor(t_last / step_s + 1e-9) + 1):
            col = x0 + int(round(s * step_s / agent_dt)) - 1 - first
            if 0 <= col < WIDTH:
                img[below:below + 4, LEFT + col] = _AXIS
                _text(img, f"{s * step_s:g} s", LEFT + col, below + 14, align="center")
    if time_s is not None:
        label = f"t = {time_s:.1f} s" + (f" of {duration_s:.1f} s" if duration_s else "")
        _text(img, label, LEFT + WIDTH, 14, align="right")
    done = int(round(min(max(progress, 0.0), 1.0) * WIDTH))
    img[FRAME_HEIGHT - 4:FRAME_HEIGHT - 1, LEFT:LEFT + done] = _PROGRESS
    return img
