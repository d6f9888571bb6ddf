"""``hydro-export``: a learned scheduler as one ONNX graph, normalization included.

The graph maps a batch of raw observations ``obs`` (float32, ``(n, n_obs)``, as the
env the scheduler was trained in returns them: 13 entries, or 18 with
``observation="history"``) to the deterministic action ``action`` (float32, ``(n, 2)``,
in [-1, 1]): the observation normalization (the policy's own, or for a model saved before
policies normalized their input, the sidecar's statistics), the policy network and the
clip of SB3's ``predict``. Nothing else is needed on a rig's controller: feed it the observation
entries of ``docs/env.md`` every 10 ms (the history kind's entries are four first-order
low-passes that the rig runs beside its controller, ``hydro_env.features``) and apply
``hydro_env.ActionMap.to_impedance`` (or its two-line formula) to the output. The
graph holds no state: a scheduler's memory is in the observation.

    hydro-export ppo --out ppo_scheduler.onnx           # the shipped scheduler, by alias
    hydro-export runs/ppo_s0/best_model.zip --out s0.onnx --check 10000

PPO (the Gaussian's mean), SAC (tanh of the mean) and TD3 (the actor) export; so do
schedulers residual on ``best_fixed`` (the graph adds its constant, then clips) and on
``best_fixed_per_preference`` (the constant of the preference nearest the observation's
last entry), but not those residual on the fuzzy table (not a network). Needs the ``export``
extra: ``pip install "hydro-impedance[export]"`` (onnx, onnxruntime).
"""

from __future__ import annotations

import os
import sys
import warnings
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from hydro_env.benchmark.command import run_command
from hydro_env.benchmark.outdir import report_interrupt

from .policies import model_path
from .scheduler import LearnedScheduler, load_learned

ACT_DIM = 2


def obs_dim(sched: Any) -> int:
    """The number of observation entries of the environment ``sched`` was trained in."""
    from hydro_env.features import OBSERVATIONS

    return len(OBSERVATIONS[(sched.env_kwargs or {}).get("observation", "instant")])


def _base_constants(sched: LearnedScheduler) -> tuple[np.ndarray, np.ndarray] | None:
    """The constant actions a residual ``sched`` adds and the preferences they belong to
    (``best_fixed``: one, at every preference), or None (not residual); ``ValueError`` for
    a base that is not a constant (the fuzzy table)."""
    from hydro_env.baselines import FixedImpedance
    from hydro_env.baselines.preferences import PreferenceTable

    from .wrappers import residual_name

    if residual_name(sched.residual) == "fuzzy":
        raise ValueError("a residual scheduler adds the fuzzy table's action, which is not a "
                         "network: it cannot be exported to ONNX")
    if isinstance(sched._base, PreferenceTable):
        return sched._base.preferences, sched._base.actions
    if isinstance(sched._base, FixedImpedance):
        return np.zeros(1), sched._base.action.reshape(1, ACT_DIM)
    return None


def _torch_module(sched: Any) -> Any:
    """The deterministic, normalized policy of ``sched`` as a plain ``torch.nn.Module``."""
    import torch
    from torch import nn

    from .amortized import CostToGoScheduler

    if isinstance(sched, CostToGoScheduler):  # the decision is a torch module already
        return sched.decide.eval()

    table = _base_constants(sched)
    policy = sched.model.policy
    algo = type(sched.model).__name__

    if algo == "PPO":
        if getattr(policy, "use_sde", False):
            raise ValueError("PPO with gSDE: export the mean of a non-SDE policy")

        def head(z: torch.Tensor) -> torch.Tensor:
            features = policy.extract_features(z, policy.pi_features_extractor)
            return policy.action_net(policy.mlp_extractor.forward_actor(features))
    elif algo in ("SAC", "TQC"):
        actor = policy.actor

        def head(z: torch.Tensor) -> torch.Tensor:
            features = actor.extract_features(z, actor.features_extractor)
            return torch.tanh(actor.mu(actor.latent_pi(features)))
    elif algo == "TD3":
        actor = policy.actor

        def head(z: torch.Tensor) -> torch.Tensor:
            return actor.mu(actor.extract_features(z, actor.features_extractor))
    else:
        raise ValueError(f"cannot export a {algo} model (PPO, SAC, TQC or TD3)")

    n_obs = obs_dim(sched)
    # a policy that normalizes its own input (NormalizedObs) has it in ``head`` already
    mean, scale, clip = np.zeros(n_obs), np.ones(n_obs), float("inf")
    if sched.obs_mean is not None and sched.obs_var is not None and not sched.in_policy:
        mean, scale = sched.obs_mean, np.sqrt(sched.obs_var + sched.epsilon)
        clip = float(sched.clip_obs)

    class Exported(nn.Module):
        def __init__(self) -> None:
            super().__init__()
            self.mean: torch.Tensor
            self.scale: torch.Tensor
            self.register_buffer("mean", torch.as_tensor(mean, dtype=torch.float32))
            self.register_buffer("scale", torch.as_tensor(scale, dtype=torch.float32))
            self.clip = clip
            self.policy = policy
            self.residual = table is not None
            # a residual on best_fixed(_per_preference): its constants and their preferences
            self.preferences: torch.Tensor
            self.base_actions: torch.Tensor
            prefs, acts = table if table is not None else (np.zeros(1), np.zeros((1, ACT_DIM)))
            self.register_buffer("preferences", torch.as_tensor(prefs, dtype=torch.float32))
            self.register_buffer("base_actions", torch.as_tensor(acts, dtype=torch.float32))

        def forward(self, obs: torch.Tensor) -> torch.Tensor:
            z = (obs - self.mean) / self.scale
            if self.clip != float("inf"):
                z = torch.clamp(z, -self.clip, self.clip)
            action = torch.clamp(head(z), -1.0, 1.0)  # SB3's predict clips to the action space
            if not self.residual:
                return action
            # the constant of the preference nearest the observation's (its last entry; the
            # one constant of best_fixed whatever the observation)
            k = torch.argmin(torch.abs(obs[:, -1:] - self.preferences[None, :]), dim=1)
            return torch.clamp(action + self.base_actions[k], -1.0, 1.0)

    module = Exported().eval()
    policy.set_training_mode(False)
    return module


def export_onnx(model: str | Path, out: str | Path, opset: int = 17) -> Path:
    """Write the scheduler at ``model`` (a path or a shipped alias) to ``out`` as ONNX."""
    import torch

    sched = load_learned(model_path(str(model)))
    module = _torch_module(sched)
    out = Path(out)
    tmp = out.with_name(f".{out.name}.tmp-{os.getpid()}")  # renamed into place when whole
    try:
        with warnings.catch_warnings():
            # the TorchScript exporter: it handles these small MLPs without onnxscript
            warnings.simplefilter("ignore", DeprecationWarning)
            torch.onnx.export(module, (torch.zeros(1, obs_dim(sched)),), str(tmp),
                              dynamo=False, input_names=["obs"], output_names=["action"],
                              dynamic_axes={"obs": {0: "batch"}, "action": {0: "batch"}},
                              opset_version=opset)
        tmp.replace(out)
    except BaseException:  # an error, Ctrl-C or SIGTERM: no partial file left behind
        tmp.unlink(missing_ok=True)
        raise
    return out


def onnx_session(path: str | Path, threads: int = 1) -> Any:
    """An onnxruntime session of an exported scheduler, on ``threads`` CPU threads."""
    import onnxruntime as ort

    opts = ort.SessionOptions()
    opts.intra_op_num_threads = threads
    opts.inter_op_num_threads = 1
    return ort.InferenceSession(str(path), sess_options=opts, providers=["CPUExecutionProvider"])


def max_action_difference(onnx_path: str | Path, model: str | Path, n: int = 10_000,
                          seed: int = 0) -> float:
    """max |ONNX action - SB3 scheduler action| over ``n`` observations of rollouts.

    The observations are those of the scheduler itself on ``train`` episodes (so they
    cover what it meets), mixed with uniform draws over the observation box.
    """
    from hydro_env.env import HydroImpedanceEnv

    sched = load_learned(model_path(str(model)))
    env = HydroImpedanceEnv(**(sched.env_kwargs or {}))  # the environment it was trained in
    obs, _ = env.reset(seed=seed)
    rows = []
    for _ in range(n // 2):
        rows.append(obs)
        action, _ = sched.predict(obs)
        obs, _, terminated, truncated, _ = env.step(action)
        if terminated or truncated:
            obs, _ = env.reset()
    space = env.observation_space
    if not isinstance(space, gym.spaces.Box):
        raise TypeError("expected the environment's flat Box observation")
    rng = np.random.default_rng(seed)
    rows.extend(rng.uniform(space.low, space.high, size=(n - len(rows), obs_dim(sched))))
    batch = np.asarray(rows, dtype=np.float32)
    env.close()
    ref, _ = sched.predict(batch)
    got = onnx_session(onnx_path).run(["action"], {"obs": batch})[0]
    return float(np.max(np.abs(got - ref)))


#: The ONNX opsets the export is offered for (torch's TorchScript exporter).
OPSETS = (9, 20)


def main(argv: list[str] | None = None) -> int:
    """Entry point of ``hydro-export``: every input is checked (the model loaded with its
    sidecar) before anything is written; a bad one is one line and exit 2."""
    from hydro_env.benchmark.outdir import OneLineParser

    p = OneLineParser(prog="hydro-export", description="Export a learned scheduler to ONNX.")
    p.add_argument("model", help="a shipped scheduler's alias (ppo), a .zip model path or a "
                                 ".pt cost-to-go network")
    p.add_argument("--out", required=True, help="the .onnx file to write")
    p.add_argument("--opset", type=int, default=17,
                   help=f"ONNX opset of the graph, {OPSETS[0]}-{OPSETS[1]} (default 17)")
    p.add_argument("--check", type=int, default=0, metavar="N",
                   help="compare with the SB3 scheduler on N observations and print the "
                        "largest action difference")
    p.add_argument("--overwrite", action="store_true", help="replace an existing --out")
    a = p.parse_args(argv)
    out_path = Path(a.out)
    try:
        model_path(a.model)  # a shipped alias or a model file (the policy registry)
        if out_path.is_dir():
            raise ValueError(f"--out {a.out} is a folder; give the .onnx file to write")
        if out_path.exists() and not a.overwrite:
            raise ValueError(f"{a.out} exists (pass --overwrite to replace it)")
        if not out_path.resolve().parent.is_dir():
            raise ValueError(f"--out {a.out}: the folder {out_path.parent} does not exist")
        if not OPSETS[0] <= a.opset <= OPSETS[1]:
            raise ValueError(f"--opset must be in {OPSETS[0]}..{OPSETS[1]}, got {a.opset}")
        if not 0 <= a.check <= 1_000_000:
            raise ValueError(f"--check must be in 0..1000000, got {a.check}")
        for module in ("onnx", "onnxruntime") if a.check else ("onnx",):
            __import__(module)
        try:
            _torch_module(load_learned(model_path(a.model)))  # loads, and is exportable
        except (ValueError, FileNotFoundError):
            raise
        except Exception as exc:  # noqa: BLE001 - a file that does not load is a bad input
            raise ValueError(f"{a.model}: cannot load it as a scheduler: "
                             f"{type(exc).__name__}: {str(exc).splitlines()[0] if str(exc) else ''}"
                             ) from None
    except ImportError as exc:
        print(f"hydro-export: {exc.name} is missing: pip install 'hydro-impedance[export]'",
              file=sys.stderr)
        return 2
    except (ValueError, FileNotFoundError, OSError) as exc:
        print(f"hydro-export: {' '.join(str(exc).split())}", file=sys.stderr)
        return 2
    try:
        out = export_onnx(a.model, a.out, a.opset)
    except (ValueError, OSError) as exc:
        print(f"hydro-export: {' '.join(str(exc).split())}", file=sys.stderr)
        return 2
    except KeyboardInterrupt as exc:
        return report_interrupt("hydro-export", exc, f"{a.out} is as it was before this run")
    print(f"wrote {out} ({out.stat().st_size / 1024:.0f} kB)")
    if a.check:
        diff = max_action_difference(out, a.model, a.check)
        print(f"max |action difference| against SB3 over {a.check} observations: {diff:.2e}")
    return 0


def cli() -> None:
    """Console entry point: :func:`main`, exiting at once after Ctrl-C or SIGTERM."""
    run_command(main, "hydro-export")


if __name__ == "__main__":
    cli()
