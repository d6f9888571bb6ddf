"""The evaluation loop: its elementwise mode against the vector env's."""

from __future__ import annotations

from hydro_env.action import ActionMap
from hydro_env.baselines.grid import TablePolicy, constant_actions, wide_pairs
from hydro_env.evaluation import episode_metrics_batch


def test_elementwise_evaluation_gives_the_vector_env_loops_metrics() -> None:
    """Leaving ended episodes alone (elementwise=True) instead of restarting and stepping
    them gives every episode's metrics exactly, with episodes that end early at an end
    stop among them."""
    amap = ActionMap.named("wide")
    actions = constant_actions(wide_pairs(amap, 11, 25), amap)[:24]
    seeds = [1001] * 12 + [1000] * 12
    policy = TablePolicy(actions)
    fast = episode_metrics_batch(policy, "train", seeds, elementwise=True)
    loop = episode_metrics_batch(policy, "train", seeds)
    assert sum(m["penalty_term"] > 0 for m in loop) >= 3  # some end early, at an end stop
    assert sum(m["penalty_term"] == 0 for m in loop) >= 3
    assert fast == loop
