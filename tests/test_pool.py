"""The tools' worker pool: one numba thread per worker, and workers that can compile."""

from __future__ import annotations

import numpy as np

from hydro_env.tools.pool import pool_map


def _compile_and_count(n: int) -> tuple[float, int]:
    """Compile a function no cache holds (as a worker does on a fresh checkout) and run it."""
    import numba

    @numba.njit(cache=False)
    def total(a: np.ndarray) -> float:
        return a.sum()

    return float(total(np.ones(n))), int(numba.get_num_threads())


def test_workers_compile_and_run_one_numba_thread() -> None:
    """A worker's first compilation works (it failed once the initializer changed
    NUMBA_NUM_THREADS after numba's import), and each worker runs one numba thread."""
    assert pool_map(_compile_and_count, [3, 5], jobs=2) == [(3.0, 1), (5.0, 1)]
