"""Fuzzing the inputs with hypothesis: a scenario file, an agent config, a sidecar or a
command line is either accepted (and then works) or refused with a clear error: one line,
exit 2, nothing created.

The default run draws 50-150 examples of each; ``pytest -m slow -s tests/test_fuzz.py``
runs 2000 of each and prints how many were accepted and refused (docs/tools.md
"Reliability" has the counts).
"""

from __future__ import annotations

import contextlib
import copy
import io
import os
import shutil
import tempfile
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from hydro_env.yaml_files import config_dir, read_yaml

FEW, MANY = 150, 2000
#: the outcomes seen by the last run of each fuzz test: {"accepted": n, "refused": n}
OUTCOMES: dict[str, dict[str, int]] = {}

_words = st.sampled_from(["nan", "inf", "-1", "0", "1e9", "lin_3e-4", "auto", "step", "sine",
                          "chirp", "steps", "constant", "train", "paper", "ppo", "fuzzy", "true",
                          "MlpPolicy", "instant", "history", "wide", "paper_fig11", "ü€𝔘", ""])
#: integers beyond a float or 64 bits (10**400 was an OverflowError in several places)
_huge = st.one_of(st.sampled_from([10**400, -10**400, 2**63, 2**64, 2**1100]),
                  st.integers(min_value=2**53, max_value=10**30))
_scalars = st.one_of(st.none(), st.booleans(), st.integers(-10**6, 10**6),
                     st.floats(allow_nan=True, allow_infinity=True), st.text(max_size=10), _words,
                     st.sampled_from([0.02, -1.0, 0.5, 1e-3, 10.0, 3, 256]), _huge)
#: mapping keys that are not names, beside names (plant: {1: 2} was a TypeError)
_keys = st.one_of(st.text(max_size=8), st.integers(0, 9), st.booleans(),
                  st.floats(allow_nan=False), _huge)
_junk = st.recursive(_scalars, lambda inner: st.one_of(
    st.lists(inner, max_size=4), st.dictionaries(_keys, inner, max_size=4)), max_leaves=10)


@st.composite
def mutated(draw: Callable[..., Any], bases: list[Any], keys: list[str]) -> Any:
    """One of ``bases``, with up to three random changes: a value replaced by junk, a key
    deleted, or a key (a known one or not) added."""
    data = copy.deepcopy(draw(st.sampled_from(bases)))
    for _ in range(draw(st.integers(0, 3))):
        node, parent, key = data, None, None
        for _ in range(draw(st.integers(0, 3))):
            if isinstance(node, dict) and node:
                k = draw(st.sampled_from(sorted(node, key=str)))
            elif isinstance(node, list) and node:
                k = draw(st.integers(0, len(node) - 1))
            else:
                break
            parent, key, node = node, k, node[k]
        action = draw(st.sampled_from(["replace", "delete", "add"]))
        if action == "add" and isinstance(node, dict):
            node[draw(st.one_of(st.sampled_from(keys), st.text(max_size=6)))] = draw(_junk)
        elif parent is None:
            data = draw(_junk) if action != "add" else data
        elif action == "delete" and isinstance(parent, dict):
            del parent[key]
        else:
            parent[key] = draw(_junk)
    return data


def _count(name: str, accepted: bool) -> None:
    outcomes = OUTCOMES.setdefault(name, {"accepted": 0, "refused": 0})
    outcomes["accepted" if accepted else "refused"] += 1


@contextlib.contextmanager
def _sandbox() -> Iterator[Path]:
    folder = Path(tempfile.mkdtemp(prefix="fuzz-"))
    try:
        yield folder
    finally:
        shutil.rmtree(folder, ignore_errors=True)


# --------------------------------------------------------------------------- scenarios

_SCENARIO_BASES = [read_yaml(config_dir() / "scenarios" / f"{n}.yaml")
                   for n in ("paper_fig11", "paper_fig7", "train")] + [
    read_yaml(config_dir() / "shift" / f"{n}.yaml") for n in ("chirps", "disturbances", "noise_x2")] + [
    {"name": "x", "duration": 3.0, "velocity": {"kind": "chirp", "offset": 0.03, "amplitude": 0.01,
                                                "f0": 0.1, "f1": 1.0},
     "load": {"chirp": {"offset": -2.0, "amplitude": 0.5, "f0": 0.1, "f1": 0.3}},
     "disturbance": {"steps": [[0.0, 0.0], [1.0, 2000.0]], "ramp": 0.1},
     "sensors": {"pressure_noise_std": 4e4}, "plant": {"m": 200.0}}]
_SCENARIO_KEYS = ["name", "duration", "velocity", "load", "plant", "sensors", "disturbance",
                  "start", "randomize", "kind", "value", "steps", "ramp", "chirp", "offset",
                  "amplitude", "omega", "phase", "f0", "f1", "nominal", "kinds", "range",
                  "period", "probability", "bias", "m", "beta_e", "noise", "pos_noise_std"]


def _check_scenario(data: Any) -> None:
    """A scenario file is refused with ValueError (one line once the CLIs flatten it), or
    every episode it names starts and steps."""
    from hydro_env.batch import BatchCore, check_starts
    from hydro_env.randomize import load_scenario_source

    with _sandbox() as folder:
        path = folder / "s.yaml"
        path.write_text(yaml.safe_dump(data, allow_unicode=True))
        try:
            source = load_scenario_source(path)
            check_starts(source, [0, 1, 2])
            core = BatchCore(1, scenario=source)
            core.reset_env(0, np.random.default_rng(0))
            core.step(np.zeros((1, 2)), np.ones(1, dtype=bool))
        except ValueError as exc:
            assert str(exc).strip()
            _count("scenario files", False)
            return
        _count("scenario files", True)


def _fuzz(name: str, strategy: st.SearchStrategy, check: Callable[[Any], None], n: int) -> None:
    """Run ``check`` on ``n`` examples of ``strategy``, then print the counts of ``name``."""
    OUTCOMES.pop(name, None)

    @settings(max_examples=n, deadline=None, suppress_health_check=list(HealthCheck))
    @given(strategy)
    def run(example: Any) -> None:
        check(example)

    run()
    counts = OUTCOMES.get(name, {"accepted": 0, "refused": 0})
    print(f"\nfuzz {name}: {counts['accepted']} accepted, {counts['refused']} refused")
    assert counts["accepted"] + counts["refused"] > 0


def test_fuzzed_scenario_files_are_accepted_or_clearly_refused() -> None:
    _fuzz("scenario files", mutated(_SCENARIO_BASES, _SCENARIO_KEYS), _check_scenario, FEW)


@pytest.mark.slow
def test_fuzzed_scenario_files_many() -> None:
    _fuzz("scenario files", st.one_of(mutated(_SCENARIO_BASES, _SCENARIO_KEYS), _junk),
          _check_scenario, MANY)


# --------------------------------------------------------------------------- YAML texts


def _laughs(levels: int, width: int) -> str:
    lines = ["a: &a [" + ", ".join(['"lol"'] * width) + "]"]
    names = [f"n{i}" for i in range(levels)]
    for prev, name in zip(["a", *names], names, strict=False):
        lines.append(f"{name}: &{name} [" + ", ".join([f"*{prev}"] * width) + "]")
    return "\n".join(lines) + "\n"


@st.composite
def _aliased_texts(draw: Callable[..., Any]) -> str:
    """YAML with anchors and aliases: a value PyYAML writes once and refers to (an object
    that appears twice), or a nested-alias bomb of up to 12 levels."""
    if draw(st.booleans()):
        return _laughs(draw(st.integers(1, 12)), draw(st.integers(2, 12)))
    shared = draw(st.one_of(st.lists(_scalars, min_size=1, max_size=3),
                            st.dictionaries(st.text(min_size=1, max_size=5), _scalars,
                                            min_size=1, max_size=3)))
    return yaml.safe_dump({"a": shared, "b": {"c": shared}, "d": [shared]}, allow_unicode=True)


def _check_yaml_text(text: str) -> None:
    """The one loader every file kind reads through refuses anchors and aliases, keys that
    are not names and numbers beyond 64 bits with a ValueError of bounded length, before it
    expands anything; what it accepts holds none of them."""
    with _sandbox() as folder:
        path = folder / "x.yaml"
        path.write_text(text)
        try:
            read_yaml(path)
        except ValueError as exc:
            assert str(exc).strip() and len(str(exc)) < 1000
            _count("YAML texts", False)
            return
        assert "&" not in text or "*" not in text
        _count("YAML texts", True)


_texts = st.one_of(_aliased_texts(), _junk.map(lambda d: yaml.safe_dump(d, allow_unicode=True)))


def test_fuzzed_yaml_texts_are_read_or_refused_before_expanding() -> None:
    _fuzz("YAML texts", _texts, _check_yaml_text, FEW)


@pytest.mark.slow
def test_fuzzed_yaml_texts_many() -> None:
    _fuzz("YAML texts", _texts, _check_yaml_text, MANY)


# --------------------------------------------------------------------------- agent configs

_CONFIG_BASES = [read_yaml(config_dir() / "agents" / f"{a}.yaml") for a in ("ppo", "sac", "td3")]


def _config_keys() -> list[str]:
    from hydro_env.agents.model_files import POLICY_KWARGS
    from hydro_env.agents.train import HYPER_RULES, OWN_KEYS

    return sorted(set(HYPER_RULES) | OWN_KEYS | set(POLICY_KWARGS) | {"device", "verbose"})


def _check_config(data: Any, algo: str) -> None:  # counted as "agent configs"
    """A config is refused with ValueError by check_config, or SB3 builds the model from it
    exactly as hydro-train does."""
    from hydro_env.agents.model_files import algorithm_class
    from hydro_env.agents.train import check_config, make_training_env, model_arguments

    try:
        check_config(algo, data, "cfg.yaml")
    except ValueError as exc:
        assert str(exc).strip()
        _count("agent configs", False)
        return
    hyper, policy_kwargs = model_arguments(data, "cfg.yaml")
    venv = make_training_env(2, 0, "train", False,
                             {"observation": "instant", **(data.get("env_kwargs") or {})},
                             data.get("normalize"))
    algorithm_class(algo)("MlpPolicy", venv, seed=0, device="cpu", policy_kwargs=policy_kwargs,
                          **{**hyper, "buffer_size": 1000} if "buffer_size" in hyper or algo != "ppo"
                          else hyper)
    _count("agent configs", True)


@st.composite
def _configs(draw: Callable[..., Any], junk: bool) -> tuple[str, Any]:
    algo = draw(st.sampled_from(["ppo", "sac", "td3"]))
    base = _CONFIG_BASES[["ppo", "sac", "td3"].index(algo)]
    options = [mutated([base], _config_keys())] + ([_junk] if junk else [])
    return algo, draw(st.one_of(*options))


def _check_config_pair(pair: tuple[str, Any]) -> None:
    _check_config(pair[1], pair[0])


def test_fuzzed_agent_configs_are_accepted_and_build_or_clearly_refused() -> None:
    _fuzz("agent configs", _configs(junk=False), _check_config_pair, FEW)


@pytest.mark.slow
def test_fuzzed_agent_configs_many() -> None:
    _fuzz("agent configs", _configs(junk=True), _check_config_pair, MANY)


# --------------------------------------------------------------------------- results files

_RESULTS = Path(__file__).resolve().parents[1] / "results" / "reference"
_RESULT_FILES = {name: (_RESULTS / "ppo" / "seed_0" / name).read_bytes()[:3000]
                 for name in ("curve.csv", "evaluation.csv")}
_RESULT_FILES["evaluation_preferences.csv"] = (
    _RESULTS / "capql" / "seed_0" / "evaluation_preferences.csv").read_bytes()[:3000]
_CSV_JUNK = st.sampled_from([b"-50", b"nan", b"inf", b"-1", b"1e400", b"", b"x", b",", b'"',
                             b"\n", b"\r\n", b"\xef\xbb\xbf", b"\xff", b"0.5", b"\x00",
                             b"x" * 5000])


@st.composite
def _result_file(draw: Callable[..., Any]) -> tuple[str, bytes]:
    """A stored results file (its first lines, cut at a line end) with up to four byte
    runs replaced by junk: a negative or non-finite number, a quote, a field separator, a
    line break, a byte-order mark or a byte that is not UTF-8, a huge field."""
    name = draw(st.sampled_from(sorted(_RESULT_FILES)))
    data = _RESULT_FILES[name]
    data = data[:data.rfind(b"\n") + 1]
    for _ in range(draw(st.integers(0, 4))):
        at = draw(st.integers(0, len(data)))
        cut = draw(st.integers(0, 12))
        data = data[:at] + draw(_CSV_JUNK) + data[at + cut:]
    return name, data


def _check_result_file(example: tuple[str, bytes]) -> None:
    """Read or refused with one ValueError naming the file: every number read is finite,
    every cost and term non-negative, every preference in [0, 1]."""
    import math

    from hydro_env.benchmark.results_files import NONNEGATIVE, UNIT, read_rows

    name, data = example
    with _sandbox() as folder:
        path = folder / name
        path.write_bytes(data)
        try:
            rows = read_rows(path)
        except ValueError as exc:
            assert str(exc).startswith(str(path)) and "\n" not in str(exc), str(exc)
            _count("results files", False)
            return
    for row in rows:
        for key, value in row.items():
            if isinstance(value, float) and not math.isnan(value):
                assert math.isfinite(value)
                assert value >= 0 or key not in NONNEGATIVE
                assert 0 <= value <= 1 or key not in UNIT
    _count("results files", True)


def test_fuzzed_results_files_are_read_or_refused_naming_the_file() -> None:
    _fuzz("results files", _result_file(), _check_result_file, FEW)


@pytest.mark.slow
def test_fuzzed_results_files_many() -> None:
    _fuzz("results files", _result_file(), _check_result_file, MANY)


# --------------------------------------------------------------------------- checkpoints


def _checkpoint_base() -> dict[str, Any]:
    from hydro_env.baselines.fuzzy_learn import CHECKPOINT_FORMAT, TableCoder
    from hydro_env.params import ImpedanceParams

    n = TableCoder(ImpedanceParams.default()).size
    return {"format": CHECKPOINT_FORMAT,
            "start": {"x0": [0.5] * n, "sigma0": 0.1, "seed": 0, "popsize": 4,
                      "train_draws": 2},
            "costs": [[1.0, 2.0, 3.0, 4.0]], "history": [{"generation": 1.0, "best": 1.0}],
            "best_x": [0.5] * n, "best_validation": 1.0, "preference": None}


_CHECKPOINT_KEYS = ["format", "start", "costs", "history", "best_x", "best_validation",
                    "preference", "x0", "sigma0", "seed", "popsize", "train_draws"]


def _check_checkpoint(body: Any) -> None:
    """A hydro-fuzzy tune checkpoint is refused with one ValueError naming the file, or it
    loads and its table decodes; no exception of another kind."""
    import json

    from hydro_env.baselines.fuzzy_learn import TableCoder, load_state
    from hydro_env.params import ImpedanceParams

    with _sandbox() as folder:
        path = folder / "c.json"
        try:
            path.write_text(json.dumps(body))
        except (TypeError, ValueError):  # not JSON at all (a key that is not a name)
            return
        try:
            state = load_state(path)
        except ValueError as exc:
            assert str(path) in str(exc) and "\n" not in str(exc), str(exc)
            _count("checkpoints", False)
            return
    TableCoder(ImpedanceParams.default()).decode(state.best_x)
    _count("checkpoints", True)


def test_fuzzed_checkpoints_load_or_are_clearly_refused() -> None:
    _fuzz("checkpoints", mutated([_checkpoint_base()], _CHECKPOINT_KEYS), _check_checkpoint,
          FEW // 3)


@pytest.mark.slow
def test_fuzzed_checkpoints_many() -> None:
    _fuzz("checkpoints", mutated([_checkpoint_base()], _CHECKPOINT_KEYS), _check_checkpoint,
          MANY)


# --------------------------------------------------------------------------- sidecars


def _check_sidecar(meta: Any) -> None:
    """A sidecar is refused with ValueError (or FileNotFoundError), or its model loads and
    gives a finite action in the box on an observation of its kind."""
    from hydro_env.agents import load_scheduler, shipped_model_path
    from hydro_env.agents.model_files import sidecar_path
    from hydro_env.env import observation_space

    with _sandbox() as folder:
        target = folder / "m.zip"
        shutil.copyfile(shipped_model_path("ppo"), target)
        sidecar_path(target).write_text(yaml.safe_dump(meta, allow_unicode=True))
        try:
            sched = load_scheduler(target)
        except (ValueError, FileNotFoundError) as exc:
            assert str(exc).strip()
            _count("sidecars", False)
            return
        obs = observation_space((sched.env_kwargs or {}).get("observation", "instant")).sample()
        action, _ = sched.predict(obs)
        assert np.all(np.isfinite(action)) and np.all(np.abs(action) <= 1.0)
        _count("sidecars", True)


def _shipped_sidecar() -> Any:
    from hydro_env.agents import shipped_model_path
    from hydro_env.agents.model_files import sidecar_path

    return read_yaml(sidecar_path(shipped_model_path("ppo")))


_SIDECAR_KEYS = ["algo", "residual", "env_kwargs", "normalization", "obs_mean", "obs_var",
                 "clip_obs", "epsilon", "observation", "agent_dt", "action_range", "config"]


def test_fuzzed_sidecars_load_or_are_clearly_refused() -> None:
    _fuzz("sidecars", mutated([_shipped_sidecar()], _SIDECAR_KEYS), _check_sidecar, FEW // 3)


@pytest.mark.slow
def test_fuzzed_sidecars_many() -> None:
    _fuzz("sidecars", st.one_of(mutated([_shipped_sidecar()], _SIDECAR_KEYS), _junk),
          _check_sidecar, MANY)


# --------------------------------------------------------------------------- model files


def _shipped_policy_kwargs() -> dict[str, Any]:
    import json
    import zipfile

    from hydro_env.agents import shipped_model_path

    with zipfile.ZipFile(shipped_model_path("ppo")) as z:
        kwargs = json.loads(z.read("data"))["policy_kwargs"]
    return {k: v for k, v in kwargs.items() if not k.startswith(":")}


_NET_KEYS = ["net_arch", "n_critics", "log_std_init", "ortho_init", "pi", "vf", "qf",
             "optimizer_kwargs", "activation_fn", "features_extractor_kwargs"]


def _check_model_file(policy_kwargs: Any) -> None:
    """A model file whose JSON policy_kwargs were changed is refused with ValueError before
    anything is built (the bounds table), or loads and gives a finite action in the box."""
    import json
    import zipfile

    from hydro_env.agents import load_scheduler, shipped_model_path
    from hydro_env.agents.model_files import sidecar_path
    from hydro_env.env import observation_space

    src = shipped_model_path("ppo")
    with _sandbox() as folder:
        target = folder / "m.zip"
        with zipfile.ZipFile(src) as zin, zipfile.ZipFile(target, "w") as zout:
            for info in zin.infolist():
                body = zin.read(info.filename)
                if info.filename == "data":
                    data = json.loads(body)
                    data["policy_kwargs"] = policy_kwargs
                    body = json.dumps(data).encode()
                zout.writestr(info, body)
        shutil.copyfile(sidecar_path(src), sidecar_path(target))
        try:
            sched = load_scheduler(target)
        except ValueError as exc:
            assert str(exc).strip()
            _count("model files", False)
            return
        action, _ = sched.predict(observation_space("instant").sample())
        assert np.all(np.isfinite(action)) and np.all(np.abs(action) <= 1.0)
        _count("model files", True)


def _model_kwargs(junk: bool) -> st.SearchStrategy:
    """The shipped model's policy_kwargs mutated, and with ``junk`` random structures too."""
    near = mutated([_shipped_policy_kwargs()], _NET_KEYS)
    return st.one_of(near, _junk) if junk else near


def test_fuzzed_model_files_load_or_are_clearly_refused() -> None:
    _fuzz("model files", _model_kwargs(junk=False), _check_model_file, FEW // 3)


@pytest.mark.slow
def test_fuzzed_model_files_many() -> None:
    _fuzz("model files", _model_kwargs(junk=True), _check_model_file, MANY)


# --------------------------------------------------------------------------- MO reset options


def _check_mo_options(options: Any) -> None:
    """reset's options on mo-hydro-impedance-v2: refused with ValueError or TypeError, or
    accepted, and then the vector reward is the unweighted terms (those of no options)."""
    from hydro_env.mo_env import HydroImpedanceMOEnv

    env = _MO_ENV[0]
    try:
        env.reset(seed=0, options=options)
    except (ValueError, TypeError) as exc:
        assert str(exc).strip()
        _count("MO reset options", False)
        return
    _, r, *_ = env.step(np.zeros(2, np.float32))
    plain = HydroImpedanceMOEnv(scenario="paper_fig12")
    plain.reset(seed=0)
    _, r0, *_ = plain.step(np.zeros(2, np.float32))
    assert np.array_equal(r, r0)
    _count("MO reset options", True)


_MO_ENV: list[Any] = []
_options = st.one_of(st.none(), st.dictionaries(st.sampled_from(["preference", "seed", "x"]),
                                                _junk, max_size=2), _junk)


def _with_mo_env(n: int) -> None:
    from hydro_env.mo_env import HydroImpedanceMOEnv

    _MO_ENV[:] = [HydroImpedanceMOEnv(scenario="paper_fig12")]
    _fuzz("MO reset options", _options, _check_mo_options, n)


def test_fuzzed_mo_reset_options_never_weight_the_vector_reward() -> None:
    _with_mo_env(FEW)


@pytest.mark.slow
def test_fuzzed_mo_reset_options_many() -> None:
    _with_mo_env(MANY)


# --------------------------------------------------------------------------- command lines


def _stub_computations(monkeypatch: pytest.MonkeyPatch) -> None:
    """Everything after the checks does nothing but leave a result file: the fuzz tests the
    checks, the other tests the computations."""
    from hydro_env.agents import export, train
    from hydro_env.baselines import fuzzy_learn
    from hydro_env.tools import hydro_bench

    def bench_into(work: Path, *args: Any, **kwargs: Any) -> list[Any]:
        (work / "report.md").write_text("stub\n")
        return []

    def train_into(work: Path, *args: Any, **kwargs: Any) -> dict[str, Any]:
        (work / "model.zip").write_text("stub")
        return {"validation_result": {"total_cost": 1.0}, "steps_per_s": 1.0, "wall_time_s": 1.0}

    def sweep_into(work: Path, algo: str, seeds: list[int], *args: Any,
                   **kwargs: Any) -> list[Any]:
        (work / "sweep.csv").write_text("stub\n")
        return [{"seed": s, "total_cost": 1.0, "velocity_rmse_mm_s": 1.0,
                 "force_violation_rms_kN": 1.0, "steps_per_s": 1.0} for s in seeds]

    def export_onnx(model: Any, out: Any, opset: int = 17) -> Path:
        Path(out).write_text("stub")
        return Path(out)

    class Stop(Exception):
        pass

    def tune(*args: Any, **kwargs: Any) -> Any:
        raise Stop  # the checks passed

    monkeypatch.setattr(hydro_bench, "_run_into", bench_into)
    monkeypatch.setattr(train, "_train_into", train_into)
    monkeypatch.setattr(train, "_sweep_into", sweep_into)
    monkeypatch.setattr(export, "export_onnx", export_onnx)
    monkeypatch.setattr(export, "max_action_difference", lambda *a, **k: 0.0)
    monkeypatch.setattr(fuzzy_learn, "tune", tune)
    monkeypatch.setattr(fuzzy_learn, "distill", tune)
    _stub_computations.Stop = Stop  # type: ignore[attr-defined]


def _cli_vocabulary(folder: Path) -> dict[str, tuple[Callable[[list[str]], int], list[list[str]]]]:
    """Each CLI's main and the flags and values a fuzzed command line is made of."""
    from hydro_env.agents import shipped_model_path
    from hydro_env.agents.export import main as export_main
    from hydro_env.agents.train import main as train_main
    from hydro_env.tools.fuzzy_cli import main as fuzzy_main
    from hydro_env.tools.hydro_bench import main as bench_main

    suite = folder / "suite"
    suite.mkdir(exist_ok=True)
    (suite / "a.yaml").write_text(yaml.safe_dump(
        {"name": "a", "duration": 0.2, "velocity": {"kind": "constant", "value": 0.02},
         "load": {"value": -1.0}}))
    cfg = folder / "cfg.yaml"
    cfg.write_text(yaml.safe_dump({"n_envs": 2, "n_steps": 8, "batch_size": 16}))
    (folder / "bad.yaml").write_text("{{{")
    (folder / "file.txt").write_text("x")
    model = str(shipped_model_path("ppo"))
    paths = [str(folder / "out"), str(folder / "file.txt"), str(folder), ".", "", "x" * 260,
             str(folder / "no" / "where"), "/proc/x/y", str(folder / "suite")]
    numbers = ["0", "1", "2", "-1", "100", "1000", "99999999999", "1.5", "abc", "nan"]
    return {
        "hydro-bench": (bench_main, [
            ["--policies"], ["fuzzy", "edobc,best_fixed", "fixed:300,1e6", "fixed:a,b", "nope",
                             model, str(folder / "m.zip"), "fuzzy,fuzzy", "", "ppo,oracle_const"],
            ["--suite"], ["paper", str(suite), str(suite / "a.yaml"), str(folder / "bad.yaml"),
                          "nope", str(folder / "file.txt")],
            ["--seeds", "--rate", "--jobs"], numbers, ["--out"], paths,
            ["--overwrite", "--no-figures", "--dominance", "--trust-model", "--bogus", "-h"]]),
        "hydro-train": (train_main, [
            ["--algo"], ["ppo", "sac", "td3", "tqc", "dqn"], ["--config"],
            [str(cfg), str(folder / "bad.yaml"), str(folder / "none.yaml"), str(folder)],
            ["--scenario"], ["train", "paper_fig11", "nope", str(suite / "a.yaml")],
            ["--timesteps", "--seed", "--n-envs", "--eval-freq", "--validation-draws"], numbers,
            ["--out"], paths, ["--resume"], [model, str(folder / "file.txt"), "none.zip"],
            ["--overwrite", "--no-progress", "--trust-model", "--residual", "sweep", "--seeds",
             "0,1", "0,0", "a", "--jobs", "--backend", "ray", "local", "--bogus"]]),
        "hydro-export": (export_main, [
            ["ppo", model, "nope", str(folder / "file.txt")], ["--out"],
            [str(folder / "x.onnx"), str(folder), str(folder / "no" / "x.onnx"), ""],
            ["--opset", "--check"], numbers, ["--overwrite", "--bogus"]]),
        "hydro-fuzzy": (fuzzy_main, [
            ["tune", "distill", "show"], ["--checkpoint"],
            [str(folder / "c.pkl"), str(folder / "file.txt"), str(folder)],
            ["--generations", "--popsize", "--jobs", "--select-every", "--train-draws",
             "--sigma0", "--seed"], numbers,
            ["--resume", "--overwrite", "--no-progress", "--bogus"]]),
    }


def _check_command_line(name: str, argv: list[str], monkeypatch: pytest.MonkeyPatch) -> None:
    """One fuzzed command line in a fresh sandbox (its files made by _cli_vocabulary, its
    paths written @SANDBOX@): exit 0, or exit 2 with one line on stderr and nothing new."""
    home = os.getcwd()
    with _sandbox() as folder, contextlib.ExitStack() as back:
        back.callback(os.chdir, home)  # before the sandbox goes
        os.chdir(folder)
        main = _cli_vocabulary(folder)[name][0]
        argv = [w.replace("@SANDBOX@", str(folder)) for w in argv]
        before = {str(p) for p in folder.rglob("*")}
        err = io.StringIO()
        with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
            try:
                code = main(list(argv))
            except SystemExit as exc:  # argparse: --help (0) or a bad flag (2)
                code = int(exc.code or 0)
            except _stub_computations.Stop:  # type: ignore[attr-defined]
                code = 0
        assert code in (0, 2), (name, argv, code, err.getvalue())
        if code == 2:
            lines = err.getvalue().strip().splitlines()
            assert len(lines) == 1, (name, argv, lines)
            created = {str(p) for p in folder.rglob("*")} - before
            assert not created, (name, argv, created)
        _count(f"{name} command lines", code == 0)


#: A command line of each CLI that passes its checks: the fuzz edits it as well.
_TEMPLATES = {
    "hydro-bench": ["--policies", "fuzzy", "--suite", "@SANDBOX@/suite", "--out", "@SANDBOX@/out",
                    "--no-figures"],
    "hydro-train": ["--config", "@SANDBOX@/cfg.yaml", "--timesteps", "64", "--out",
                    "@SANDBOX@/out", "--no-progress"],
    "hydro-export": ["ppo", "--out", "@SANDBOX@/x.onnx"],
    "hydro-fuzzy": ["tune", "--checkpoint", "@SANDBOX@/c.pkl", "--no-progress"],
}


@st.composite
def command_lines(draw: Callable[..., Any], name: str) -> list[str]:
    """A command line of ``name``: random flags and values, or its template with up to two
    tokens replaced, removed or added; sandbox paths as @SANDBOX@."""
    with _sandbox() as folder:
        words = [w.replace(str(folder), "@SANDBOX@") for group in _cli_vocabulary(folder)[name][1]
                 for w in group]
    token = st.one_of(st.sampled_from(words), st.text(max_size=6))
    if draw(st.booleans()):
        return draw(st.lists(token, max_size=8))
    argv = list(_TEMPLATES[name])
    for _ in range(draw(st.integers(0, 2))):
        i = draw(st.integers(0, len(argv)))
        edit = draw(st.sampled_from(["replace", "remove", "add"]))
        if edit == "add" or not argv:
            argv.insert(i, draw(token))
        elif edit == "remove":
            del argv[min(i, len(argv) - 1)]
        else:
            argv[min(i, len(argv) - 1)] = draw(token)
    return argv


_CLIS = ["hydro-bench", "hydro-train", "hydro-export", "hydro-fuzzy"]


@pytest.mark.parametrize("name", _CLIS)
def test_fuzzed_command_lines_run_or_exit_2_with_one_line(name: str,
                                                          monkeypatch: pytest.MonkeyPatch) -> None:
    _stub_computations(monkeypatch)
    _fuzz(f"{name} command lines", command_lines(name),
          lambda argv: _check_command_line(name, argv, monkeypatch), FEW)


@pytest.mark.slow
@pytest.mark.parametrize("name", _CLIS)
def test_fuzzed_command_lines_many(name: str, monkeypatch: pytest.MonkeyPatch) -> None:
    _stub_computations(monkeypatch)
    _fuzz(f"{name} command lines", command_lines(name),
          lambda argv: _check_command_line(name, argv, monkeypatch), MANY)
