"""A compact picture of the loop for ``render()``, drawn with numpy in under 1 ms a frame.

One frame is a strip chart of the last :data:`WIDTH` scheduler steps, newest on the
right, over a shaded band:

- green band: the allowed force band F_Ld ± δ; the red line is the force deviation
  (F_L − F_Ld)/δ, so the red line inside the band means "in band";
- blue line: the velocity error (ẋd − x2)/v_ref, the cost's own scale;
- both axes run from −4 to 4 (clipped), with the zero line in grey;
- bottom bar: the elapsed fraction of the episode.
"""

from __future__ import annotations

import numpy as np

WIDTH = 400  # pixels, one column per scheduler step
HEIGHT = 200  # pixels of the strip chart
BAR = 12  # pixels of the progress bar
SPAN = 4.0  # the chart shows [-SPAN, SPAN]

_BAND = np.array([214, 240, 214], dtype=np.uint8)
_ZERO = np.array([170, 170, 170], dtype=np.uint8)
_FORCE = np.array([200, 30, 30], dtype=np.uint8)
_VELOCITY = np.array([30, 70, 200], dtype=np.uint8)
_PROGRESS = np.array([90, 90, 90], dtype=np.uint8)

_ROWS = np.arange(HEIGHT)[:, None]


def _row(values: np.ndarray) -> np.ndarray:
    """Pixel rows of values in [-SPAN, SPAN] (top row: +SPAN)."""
    v = np.clip(np.nan_to_num(values), -SPAN, SPAN)
    return np.rint((SPAN - v) / (2.0 * SPAN) * (HEIGHT - 1)).astype(np.int64)


def _line(img: np.ndarray, values: np.ndarray, color: np.ndarray, x0: int) -> None:
    """A 3-pixel-thick polyline of one value per column, starting at column ``x0``."""
    if values.size == 0:
        return
    r = _row(values)
    prev = np.concatenate([r[:1], r[:-1]])
    lo = np.minimum(r, prev) - 1
    hi = np.maximum(r, prev) + 1
    mask = (_ROWS >= lo[None, :]) & (_ROWS <= hi[None, :])
    cols = img[:HEIGHT, x0:x0 + values.size]
    cols[mask] = color


def draw_frame(force_ratio: np.ndarray, velocity_ratio: np.ndarray, progress: float) -> np.ndarray:
    """An ``(HEIGHT + BAR, WIDTH, 3)`` uint8 frame of the last ``WIDTH`` steps.

    Args:
        force_ratio: (F_L − F_Ld)/δ per step, oldest first (the last WIDTH are drawn).
        velocity_ratio: (ẋd − x2)/v_ref per step, the same length.
        progress: elapsed fraction of the episode, in [0, 1].
    """
    img = np.full((HEIGHT + BAR, WIDTH, 3), 255, dtype=np.uint8)
    top, bottom = _row(np.array([1.0, -1.0]))
    img[top:bottom + 1, :] = _BAND
    img[_row(np.array([0.0]))[0], :] = _ZERO
    f = np.asarray(force_ratio, dtype=float)[-WIDTH:]
    v = np.asarray(velocity_ratio, dtype=float)[-WIDTH:]
    x0 = WIDTH - f.size
    _line(img, v, _VELOCITY, x0)
    _line(img, f, _FORCE, x0)
    done = int(round(min(max(progress, 0.0), 1.0) * WIDTH))
    img[HEIGHT + 3:HEIGHT + BAR - 3, :done] = _PROGRESS
    return img
