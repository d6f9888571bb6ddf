"""A video of a scheduler on one scenario: ``python -m hydro_env.tools.record``.

Runs one episode under gymnasium's ``RecordVideo`` (``render_mode="rgb_array"``, one
frame per agent step, played at the agent rate) and prints the wall time and the
frames per second of the whole recording, encoding included::

    python -m hydro_env.tools.record --policy ppo --scenario paper_fig11 \\
        --out results/demo/ppo_paper_fig11.mp4

The frame is the env's strip chart (``hydro_env.frame``, described in docs/env.md):
the force deviation (F_L - F_Ld)/δ in red over its allowed band in green, the
velocity error in blue, and the episode's progress below. Needs the ``video`` extra (moviepy).
"""

from __future__ import annotations

import shutil
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from hydro_env.benchmark.command import run_command
from hydro_env.benchmark.outdir import OneLineParser


def record(policy_name: str, scenario: str, out: str | Path, seed: int = 0) -> tuple[int, float]:
    """Record one episode to ``out`` (.mp4); returns (frames, wall seconds)."""
    import gymnasium as gym
    from gymnasium.wrappers import RecordVideo

    import hydro_env  # registers the env
    from hydro_env.agents.policies import build_policy, parse_policy

    spec = parse_policy(policy_name)
    if spec.kind == "oracle_const":
        raise ValueError("oracle_const is a reference row (chosen in hindsight), not a policy")
    policy, env_kwargs = build_policy(spec)
    out = Path(out)
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        # the current version, with the policy's own environment (a model's sidecar)
        env = RecordVideo(gym.make(hydro_env.ENV_ID, scenario=scenario, render_mode="rgb_array",
                                   **env_kwargs),
                          str(Path(tmp) / "video"), episode_trigger=lambda _: True,
                          disable_logger=True)
        bind = getattr(policy, "bind", None)
        if callable(bind):  # a scheduler that reads the simulator (mpc) gets its core
            bind(env.unwrapped.core)  # type: ignore[attr-defined]
        obs, _ = env.reset(seed=seed)
        frames = 1
        while True:
            # plain EDOBC (no policy) ignores the action
            action = np.zeros(2, np.float32) if policy is None else policy.predict(obs)[0]
            obs, _, terminated, truncated, _ = env.step(action)
            frames += 1
            if terminated or truncated:
                break
        env.close()
        wall = time.perf_counter() - t0
        (video,) = (Path(tmp) / "video").glob("*.mp4")
        out.parent.mkdir(parents=True, exist_ok=True)
        shutil.move(str(video), out)
    return frames, wall


def main(argv: list[str] | None = None) -> int:
    """Entry point."""
    p = OneLineParser(prog="python -m hydro_env.tools.record",
                      description="Record a scheduler's episode as an MP4.")
    p.add_argument("--policy", default="ppo",
                   help="a hydro-bench policy name (ppo, fuzzy, best_fixed, ...) or a .zip")
    p.add_argument("--scenario", default="paper_fig11",
                   help="built-in scenario name or YAML path (default paper_fig11)")
    p.add_argument("--seed", type=int, default=0, help="the episode's seed (default 0)")
    p.add_argument("--out", required=True, help="the .mp4 to write")
    a = p.parse_args(argv)
    if not a.out.endswith(".mp4"):
        p.error("--out must end in .mp4")
    try:
        import moviepy  # noqa: F401
    except ImportError:
        print("record: moviepy is missing: pip install 'hydro-impedance[video]'", file=sys.stderr)
        return 2
    from hydro_env.tools.hydro_bench import BenchError

    try:
        frames, wall = record(a.policy, a.scenario, a.out, a.seed)
    except (BenchError, ValueError, FileNotFoundError) as exc:
        print(f"record: {exc}", file=sys.stderr)
        return 2
    print(f"wrote {a.out}: {frames} frames in {wall:.2f} s of wall time "
          f"({frames / wall:.0f} frames/s, stepping, drawing and encoding)")
    return 0


if __name__ == "__main__":
    run_command(main, "record")
