"""Two-objective fronts: Pareto sets and hypervolumes against hand-computed areas."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest

from hydro_env.baselines.oracle import front_means, load_front
from hydro_env.tools.fronts import (
    HYPERVOLUME_REFERENCE,
    grid_front,
    hypervolume,
    hypervolume_ci,
    pareto_mask,
)


def test_hypervolume_is_the_union_of_the_boxes() -> None:
    """Two staircase points: 9*5 + 8*7 - 8*5 = 61; a dominated point, a point beyond the
    reference and the order of the points change nothing."""
    ref = (10.0, 10.0)
    assert hypervolume([[1, 5], [2, 3]], ref) == pytest.approx(61.0)
    assert hypervolume([[2, 3], [3, 4], [1, 5], [11, 0], [0, 12]], ref) == pytest.approx(61.0)
    assert hypervolume([[4, 4]], ref) == pytest.approx(36.0)
    assert hypervolume(np.empty((0, 2)), ref) == 0.0


def test_hypervolume_against_a_monte_carlo_estimate() -> None:
    """A random point set: the area equals the fraction of uniform samples it dominates."""
    rng = np.random.default_rng(3)
    pts = rng.uniform(0, 10, size=(12, 2))
    samples = rng.uniform(0, 10, size=(200_000, 2))
    dominated = np.any(np.all(pts[None, :, :] <= samples[:, None, :], axis=2), axis=1)
    assert hypervolume(pts, (10, 10)) == pytest.approx(100 * dominated.mean(), rel=0.01)


def test_hypervolume_rejects_bad_points() -> None:
    with pytest.raises(ValueError, match="finite"):
        hypervolume([[1.0, np.nan]])
    with pytest.raises(ValueError, match="shape"):
        hypervolume([[1.0, 2.0, 3.0]])


def test_pareto_mask_keeps_the_nondominated_and_ties() -> None:
    pts = [[1, 5], [2, 3], [3, 4], [1, 5], [2, 6]]
    assert pareto_mask(pts).tolist() == [True, True, False, True, False]


def test_hypervolume_ci_brackets_the_point_and_pairs_the_episodes() -> None:
    """The CI holds the hypervolume of the objectives' points (the normalized RMS: square
    roots of the per-episode terms' means); identical episodes give a zero-width CI."""
    rng = np.random.default_rng(0)
    v = rng.uniform(1, 5, size=(40, 3))
    f = rng.uniform(1, 5, size=(40, 3))
    hv, lo, hi = hypervolume_ci(v, f, reference=(3.0, 3.0))
    assert lo <= hv <= hi and lo < hi
    assert hv == pytest.approx(hypervolume(np.sqrt(np.column_stack([v.mean(0), f.mean(0)])),
                                           (3.0, 3.0)))
    same = hypervolume_ci(np.tile(v[:1], (10, 1)), np.tile(f[:1], (10, 1)), reference=(3.0, 3.0))
    assert same[0] == pytest.approx(same[1]) == pytest.approx(same[2])
    with pytest.raises(ValueError, match="shape"):
        hypervolume_ci(v, f[:, :2])


@pytest.mark.parametrize("suite", ["test", "shift"])
def test_reference_point_is_worse_than_the_stored_grid_fronts(suite: str) -> None:
    """The published reference point lies beyond every point of the constant grid's front on
    both axes, as its definition says, so each of them counts."""
    grid = front_means(load_front(suite))
    v, f = grid_front(np.sqrt(grid["velocity_term"]), np.sqrt(grid["force_term"]))
    assert v.max() < HYPERVOLUME_REFERENCE[0] and f.max() < HYPERVOLUME_REFERENCE[1]
    assert np.all(np.diff(v) >= 0) and np.all(np.diff(f) <= 0)  # a staircase


def _stored_fronts(suite: str) -> dict:
    from hydro_env.yaml_files import config_dir, read_yaml

    return read_yaml(config_dir() / f"fronts_{suite}.yaml")


def test_the_front_figure_joins_no_points_and_its_labels_do_not_collide(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """On the stored test fronts: the conditioned policies' points are markers only (a segment
    on the log axis would be no schedule's point), no two lambda labels overlap, the axes end
    near the policies and the front (the oscillating constants are counted, not drawn), and
    the PNG carries the drawing code's digest."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from PIL import Image

    import hydro_env.benchmark.plotting as plotting
    from hydro_env.benchmark.plotting import STAMP_KEY, drawing_digest
    from hydro_env.tools import fronts as fr

    captured = {}
    original = plotting.save_png

    def keep(fig: Any, path: Path, dpi: int = 100) -> Path:
        captured["fig"] = fig
        return original(fig, path, dpi)

    monkeypatch.setattr(plotting, "save_png", keep)
    path = fr.front_figure(_stored_fronts("test"), tmp_path / "f.png")
    fig = captured["fig"]
    FigureCanvasAgg(fig).draw()
    ax = fig.axes[0]
    conditioned = [ln for ln in ax.get_lines() if "at lambda" in str(ln.get_label())]
    assert conditioned and all(ln.get_linestyle() == "None" for ln in conditioned)
    boxes = [t.get_window_extent() for t in ax.texts if t.get_text().startswith("λ")]
    assert boxes
    assert not any(a.overlaps(b) for i, a in enumerate(boxes) for b in boxes[i + 1:])
    assert ax.get_xlim()[1] < 40  # the grid reaches ~260 v_ref, the reference point 20
    assert any("beyond the axes" in t.get_text() for t in ax.texts)
    assert any("better" in t.get_text() for t in ax.texts)
    with Image.open(path) as im:
        assert im.info[STAMP_KEY] == drawing_digest()
