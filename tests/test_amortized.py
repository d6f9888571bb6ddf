"""The cost-to-go network (hydro_env.agents.amortized): its targets, its decision rule
against mpc's, fitting, and its file."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch

from hydro_env import HydroImpedanceVectorEnv
from hydro_env.agents.amortized import CostToGoSpec, fit, load, save, targets
from hydro_env.agents.teacher import Labels, label, write_labels
from hydro_env.baselines.mpc import load_mpc
from hydro_env.features import obs_names

SPEC = CostToGoSpec(epochs=3, net_arch=(32, 32))


@pytest.fixture(scope="module")
def labels() -> Labels:
    return label(None, load_mpc(), [7], "controller+preference")


def test_targets_are_zero_at_the_cheapest_and_log2_at_the_tie() -> None:
    c = np.array([[10.0, 10.1, 20.0], [5.0, 5.0, 5.0]])
    y = targets(c, tie=0.01)
    assert y[0, 0] == 0.0 and y[0, 1] == pytest.approx(np.log(2.0))
    assert y[0, 2] == pytest.approx(np.log1p(1.0 / 0.01)) and np.all(y[1] == 0.0)
    with pytest.raises(ValueError, match="positive"):
        targets(np.array([[0.0, 1.0]]), 0.01)


def test_its_rule_on_the_true_costs_is_mpcs_choice(labels: Labels) -> None:
    """Given the teacher's own costs, the network's decision rule picks exactly the
    candidate mpc's grid picks (the cheapest, ties to the one nearest the best constant)."""
    sched, _ = fit(labels, SPEC)
    mpc = load_mpc()
    mpc.bind(HydroImpedanceVectorEnv(num_envs=1, observation="controller+preference").core)
    c = labels.costs.astype(np.float64)
    true = torch.as_tensor(c / c.min(axis=1, keepdims=True) - 1.0, dtype=torch.float32)
    sched.decide.excess = lambda obs: true  # type: ignore[method-assign]
    assert np.array_equal(sched.act(labels.obs), labels.candidates[mpc.choose(c)])


def test_fit_save_and_load_give_the_same_actions(labels: Labels, tmp_path: Path) -> None:
    sched, log = fit(labels, SPEC)
    assert log["labels"] == len(labels) and np.isfinite(log["loss"])
    path = save(sched, tmp_path / "n.pt", {"command": "test"})
    back = load(path)
    assert np.array_equal(back.predict(labels.obs)[0], sched.predict(labels.obs)[0])
    one, _ = back.predict(labels.obs[0])
    assert one.shape == (2,) and np.all(np.isin(one, labels.candidates))
    with pytest.raises(ValueError, match=r"shape \(30,\)"):
        back.predict(np.zeros((2, 13), dtype=np.float32))
    bad = labels.obs[:2].copy()
    bad[0, 0] = np.nan
    with pytest.raises(ValueError, match="NaN"):
        back.predict(bad)
    # the same seed fits the same network
    again, _ = fit(labels, SPEC)
    assert np.array_equal(again.predict(labels.obs)[0], sched.predict(labels.obs)[0])


def test_a_file_that_does_not_fit_its_sidecar_is_refused(labels: Labels, tmp_path: Path) -> None:
    sched, _ = fit(labels, SPEC)
    path = save(sched, tmp_path / "n.pt", {})
    other, _ = fit(labels, CostToGoSpec(epochs=1, net_arch=(16,)))
    save(other, tmp_path / "o.pt", {})
    (tmp_path / "o.pt").replace(path)  # weights of another shape beside the first sidecar
    with pytest.raises(ValueError, match="cannot load the cost-to-go network"):
        load(path)
    with pytest.raises(ValueError, match="controller kind"):
        CostToGoSpec(observation="instant+preference")
    with pytest.raises(ValueError, match="net_arch"):
        CostToGoSpec(net_arch=(0,))


def test_the_stored_recipe_reads_and_the_commands_run(labels: Labels, tmp_path: Path) -> None:
    spec = CostToGoSpec.stored(seed=2)
    assert spec.seed == 2 and spec.observation == "controller+preference"
    assert len(obs_names(spec.observation)) == 30
    cfg = tmp_path / "recipe.yaml"
    cfg.write_text("observation: controller+preference\nnet_arch: [16]\nepochs: 1\n"
                   "batch_size: 256\nlearning_rate: 0.001\ntie: 0.01\nbc_episodes: 1\n"
                   "dagger_rounds: 1\ndagger_episodes: 1\n")
    data = write_labels(tmp_path / "l.npz", labels)
    out = tmp_path / "n.pt"
    r = subprocess.run([sys.executable, "-m", "hydro_env.tools.amortized_runs", "fit", str(data),
                        "--config", str(cfg), "--out", str(out)],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert out.is_file() and "labels" in r.stdout
    r = subprocess.run([sys.executable, "-m", "hydro_env.tools.amortized_runs", "validate",
                        str(out), "--preferences", "0.5", "--draws", "2"],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    row = [ln for ln in r.stdout.splitlines() if ln.startswith("| 0.5 |")]
    assert len(row) == 1
    cfg.write_text(cfg.read_text() + "typo: 1\n")
    r = subprocess.run([sys.executable, "-m", "hydro_env.tools.amortized_runs", "fit", str(data),
                        "--config", str(cfg), "--out", str(out)],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 2 and "unknown fields ['typo']" in r.stderr


def test_the_exported_graph_decides_as_predict(labels: Labels, tmp_path: Path) -> None:
    """hydro-export writes the whole decision (normalization, network, mpc's rule) as one
    ONNX graph that gives predict's action on the labels' observations and uniform draws;
    hydro-bench's registry takes the .pt by path."""
    pytest.importorskip("onnxruntime")
    from hydro_env.agents.export import export_onnx, onnx_session
    from hydro_env.agents.policies import build_policy, parse_policy

    sched, _ = fit(labels, SPEC)
    path = save(sched, tmp_path / "ctg.pt", {})
    out = export_onnx(path, tmp_path / "ctg.onnx")
    rng = np.random.default_rng(0)
    batch = np.concatenate([labels.obs, rng.uniform(-1, 1, (500, 30)).astype(np.float32)])
    got = onnx_session(out).run(["action"], {"obs": batch})[0]
    assert np.array_equal(got, sched.predict(batch)[0])
    spec = parse_policy(str(path))
    assert spec.kind == "cost_to_go" and spec.name == "ctg"
    policy, kwargs = build_policy(spec)
    assert kwargs == {"observation": "controller+preference", "preference": "random"}
    assert np.array_equal(policy.predict(batch[:5])[0], sched.predict(batch[:5])[0])


def test_the_recipe_runs_its_dagger_round(tmp_path: Path) -> None:
    """recipe: the first fit on mpc's labels of the bc draws, then a round in which the
    network drives a fresh draw and mpc labels it, then the fit on both."""
    cfg = tmp_path / "recipe.yaml"
    cfg.write_text("observation: controller+preference\nnet_arch: [16]\nepochs: 1\n"
                   "batch_size: 256\nlearning_rate: 0.001\ntie: 0.01\nbc_episodes: 1\n"
                   "dagger_rounds: 1\ndagger_episodes: 1\n")
    spec = CostToGoSpec.stored(0, cfg)
    assert spec.draws() == [[0], [1]]
    out = tmp_path / "run"
    r = subprocess.run([sys.executable, "-m", "hydro_env.tools.amortized_runs", "recipe",
                        "--config", str(cfg), "--out", str(out)],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    from hydro_env.agents.teacher import read_labels

    assert read_labels(out / "dagger0.npz").episode.tolist() == [0] * 100
    assert read_labels(out / "dagger1.npz").episode.tolist() == [1] * 100
    final = load(out / "model.pt")
    assert final.meta["log"]["labels"] == 200 and final.meta["log"]["round"] == 1
    with pytest.raises(ValueError, match="train draws"):
        CostToGoSpec(bc_episodes=900, dagger_rounds=1, dagger_episodes=200)


def test_a_table_can_be_distilled_from_it(labels: Labels) -> None:
    """hydro-fuzzy distill's states come from the teacher's own observation kind, held at
    one preference: the network acts on them, and a table reads their first three entries
    (the fuzzy inputs in every kind)."""
    from hydro_env.agents.scheduler import AtPreference
    from hydro_env.baselines import load_fuzzy
    from hydro_env.baselines.fuzzy_learn import collect_states

    sched, _ = fit(labels, SPEC)
    teacher = AtPreference(sched, 0.5)  # type: ignore[arg-type]
    obs = collect_states(teacher, [1], stride=50)
    assert obs.shape == (20, 30) and np.all(obs[:, -1] == np.float32(0.5))
    assert teacher.predict(obs)[0].shape == (20, 2)
    table, _ = load_fuzzy("fuzzy_tuned"), None
    assert np.array_equal(table.predict(obs)[0], table.predict(obs[:, :13])[0])
