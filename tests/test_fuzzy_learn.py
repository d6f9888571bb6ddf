"""Learned Mamdani tables: the coder, CMA-ES tuning (seeded, resumable), distillation, CLI."""

from __future__ import annotations

import importlib.util
import pickle
from pathlib import Path

import numpy as np
import pytest

from hydro_env.action import ActionMap
from hydro_env.baselines import FixedImpedance, FuzzyScheduler, load_switching
from hydro_env.baselines.fuzzy_learn import (
    CHECKPOINT_FORMAT,
    N_SETS,
    DistillSettings,
    TableCoder,
    TuneSettings,
    collect_states,
    distill,
    fit_consequents,
    imitation_loss,
    load_state,
    switching_start,
    table_cost,
    tune,
    validation_cost,
)
from hydro_env.benchmark.protocol import TUNING_SEEDS, validation_suite
from hydro_env.params import ImpedanceParams
from hydro_env.tools.fuzzy_cli import main as fuzzy_main

#: A tiny selection set for smoke runs: two train draws, no paper figure.
TINY_VALIDATION = ((5000, 5001), ())


@pytest.fixture(scope="module")
def coder() -> TableCoder:
    return TableCoder(ImpedanceParams.default())


def test_switching_start_is_the_switching_rule(coder: TableCoder) -> None:
    """Far from the band the table gives the switching baseline's constants."""
    sw = load_switching()
    table = FuzzyScheduler(coder.decode(switching_start(coder, sw.m_c, sw.b_over, sw.b_under)))
    imp = table.impedance
    amap = ActionMap.named("wide")
    obs = np.zeros((2, 13), dtype=np.float32)
    obs[:, 0] = 0.5
    obs[:, 1] = [20e3 / imp.dF_Lmax, -20e3 / imp.dF_Lmax]  # 20 kN over, 20 kN under
    (m0, b0), (m1, b1) = (amap.to_impedance(a) for a in table.predict(obs)[0])
    # m_c to the nearest of the 61 output sets (1/12 decade apart), b_c on a set exactly
    assert m0 == pytest.approx(m1, rel=1e-9)
    assert abs(np.log10(m0 / sw.m_c)) <= 5 / 120 + 1e-9
    assert b0 == pytest.approx(sw.b_over, rel=1e-3)
    assert b1 == pytest.approx(sw.b_under, rel=1e-3)


def test_decode_keeps_the_paper_structure(coder: TableCoder) -> None:
    cfg = coder.decode(np.random.default_rng(1).uniform(0, 1, coder.size))
    assert cfg.table_M.shape == cfg.table_B.shape == (N_SETS, N_SETS)
    assert cfg.sets["V_c"] == ("LS", "CS", "S", "M", "B", "CB", "LB")
    for name in ("V_c", "dF_c", "abs_dF_c_dt", "M", "B"):
        p = cfg.peaks_of(name)
        assert p[0] == 0.0 and p[-1] == 1.0 and np.all(np.diff(p) > 0)
    (m_lo, m_hi), (b_lo, b_hi) = coder.wide()
    sc = cfg.scaling
    assert m_lo <= sc.m_c[0] < sc.m_c[1] <= m_hi and b_lo <= sc.b_c[0] < sc.b_c[1] <= b_hi
    with pytest.raises(ValueError, match="coordinates"):
        coder.decode(np.zeros(3))


def test_tune_is_seeded_and_resumes_to_the_same_table(tmp_path: Path) -> None:
    kw = dict(popsize=4, train_draws=2, jobs=1, select_every=1, validation=TINY_VALIDATION)
    quiet = dict(progress=False, log=lambda _: None)
    a, sa = tune(tmp_path / "a.json", TuneSettings(generations=2, seed=3, **kw), **quiet)
    b, sb = tune(tmp_path / "b.json", TuneSettings(generations=1, seed=3, **kw), **quiet)
    b, sb = tune(tmp_path / "b.json", TuneSettings(generations=2, seed=3, **kw), resume=True, **quiet)
    assert sa.generation == sb.generation == 2
    assert np.array_equal(sa.best_x, sb.best_x)
    assert [h["best"] for h in sa.history] == [h["best"] for h in sb.history]
    assert np.array_equal(FuzzyScheduler(a).in_loop_table(), FuzzyScheduler(b).in_loop_table())
    # selection keeps the best validated point: never worse than the start
    state = load_state(tmp_path / "a.json")
    assert state.best_validation <= min(h.get("validation", np.inf) for h in state.history)


def test_tune_at_a_preference_minimizes_that_preferences_cost(tmp_path: Path,
                                                              capsys: pytest.CaptureFixture[str]) -> None:
    """With a preference, every train and validation cost is cost_at(episode, lambda) of the
    same episodes (not the environment's own cost), and a resume must keep the lambda."""
    from hydro_env.evaluation import suite_metrics
    from hydro_env.metrics import cost_at

    coder = TableCoder(ImpedanceParams.default())
    sw = load_switching()
    x = switching_start(coder, sw.m_c, sw.b_over, sw.b_under)
    rows = suite_metrics(FuzzyScheduler(coder.decode(x), impedance=coder.impedance),
                         validation_suite([1000, 1001], ()))
    at_09 = float(np.mean([cost_at(m, 0.9) for m in rows]))
    assert table_cost(x, [1000, 1001], preference=0.9) == pytest.approx(at_09, rel=1e-12)
    assert table_cost(x, [1000, 1001]) == pytest.approx(np.mean([m["total_cost"] for m in rows]))
    assert abs(at_09 - table_cost(x, [1000, 1001])) > 0.05  # the weighting changes the objective
    kw = dict(popsize=4, train_draws=2, jobs=1, select_every=1, validation=TINY_VALIDATION)
    quiet = dict(progress=False, log=lambda _: None)
    _, state = tune(tmp_path / "p.json", TuneSettings(generations=1, seed=3, preference=0.9, x0=x,
                                                      **kw), **quiet)
    assert state.preference == 0.9
    # the selection was made on the validation cost at the same preference
    assert state.best_validation == pytest.approx(
        validation_cost(state.best_x, *TINY_VALIDATION, preference=0.9), rel=1e-12)
    with pytest.raises(ValueError, match="preference 0.9"):
        tune(tmp_path / "p.json", TuneSettings(generations=2, seed=3, **kw), resume=True, **quiet)
    assert fuzzy_main(["tune", "--checkpoint", str(tmp_path / "p.json"), "--resume"]) == 2
    assert "started with --preference 0.9: resume it with the same" in capsys.readouterr().err
    assert fuzzy_main(["tune", "--checkpoint", str(tmp_path / "p.json"), "--resume",
                       "--preference", "0.9", "--start", "configs/switching.yaml"]) == 2
    assert "--start begins a new search" in capsys.readouterr().err
    with pytest.raises(ValueError, match="preference must be"):
        tune(tmp_path / "q.json", TuneSettings(generations=1, preference=1.5, **kw), **quiet)


class _Payload:
    """Unpickling it runs os.system: what a planted checkpoint could do."""

    def __init__(self, marker: Path) -> None:
        self.marker = marker

    def __reduce__(self) -> tuple:
        import os

        return (os.system, (f"touch {self.marker}",))


def test_a_planted_checkpoint_never_runs(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """A checkpoint is data (JSON): a planted pickle, an old checkpoint's signed pickle or a
    file of the wrong shape is refused in one line (exit 2), nothing in it runs and
    nothing is created; there is no key to trust."""
    import json

    from hydro_env.tools.fuzzy_cli import main

    marker = tmp_path / "ran"
    planted = tmp_path / "ckpt" / "planted.json"
    planted.parent.mkdir()
    planted.write_bytes(pickle.dumps(_Payload(marker)))
    old = tmp_path / "ckpt" / "old.pkl"
    old.write_bytes(b"hydro-fuzzy tune checkpoint 1\n" + b"0" * 64 + b"\n" + pickle.dumps(_Payload(marker)))
    before = sorted(tmp_path.rglob("*"))
    for path in (planted, old):
        assert main(["tune", "--resume", "--checkpoint", str(path)]) == 2
        err = capsys.readouterr().err
        assert "not a hydro-fuzzy tune checkpoint" in err and len(err.strip().splitlines()) == 1
        with pytest.raises(ValueError, match="not a hydro-fuzzy tune checkpoint"):
            load_state(path)
    assert not marker.exists() and sorted(tmp_path.rglob("*")) == before
    n = TableCoder(ImpedanceParams.default()).size
    body = {"format": CHECKPOINT_FORMAT, "start": {"x0": [0.5] * n, "sigma0": 0.1, "seed": 0,
                                                   "popsize": 4, "train_draws": 2},
            "costs": [[1.0, 2.0, 3.0, 4.0]], "history": [], "best_x": [0.5] * n,
            "best_validation": 1.0, "preference": None}
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(body))
    assert load_state(bad).generation == 1  # the base is a valid checkpoint
    for field, value, message in (("costs", [[1.0, 2.0]], "costs.0. must be a list of 4"),
                                  ("best_validation", "nan", "finite number"),
                                  ("best_validation", 10**400, "finite number"),
                                  ("start", {"x0": [0.5]}, "start must hold")):
        bad.write_text(json.dumps({**body, field: value}))
        with pytest.raises(ValueError, match=message):
            load_state(bad)


@pytest.mark.parametrize("case", ["best_x_huge", "best_x_short", "x0_long", "x0_empty",
                                  "sigma0_zero", "popsize_huge", "generations", "nested",
                                  "seed_fraction", "costs_negative"])
def test_a_checkpoint_is_checked_before_any_work(case: str, tmp_path: Path,
                                                  monkeypatch: pytest.MonkeyPatch) -> None:
    """Every field's shape and range is checked before an array is made or a generation is
    replayed: a best_x far outside the unit cube (it would decode to another table than the
    search found), an x0 of 20,000 entries (a 3 GB covariance) or none, sigma0 = 0, popsize
    1e15, more generations than the replay's bound, a file nested a million deep. Each is
    one ValueError naming the file, within a fraction of a second (counted: no CMA-ES is
    built, so none is replayed)."""
    import json

    from hydro_env.baselines import fuzzy_learn

    n = TableCoder(ImpedanceParams.default()).size
    start = {"x0": [0.5] * n, "sigma0": 0.1, "seed": 0, "popsize": 4, "train_draws": 2}
    body = {"format": CHECKPOINT_FORMAT, "start": start, "costs": [], "history": [],
            "best_x": [0.5] * n, "best_validation": 1.0, "preference": None}
    generations = fuzzy_learn.CHECKPOINT_MAX_EVALUATIONS // 4 + 1
    edits = {"best_x_huge": {"best_x": [1e308] * n}, "best_x_short": {"best_x": [0.5]},
             "x0_long": {"start": {**start, "x0": [0.5] * 20_000}},
             "x0_empty": {"start": {**start, "x0": []}},
             "sigma0_zero": {"start": {**start, "sigma0": 0}},
             "popsize_huge": {"start": {**start, "popsize": 1e15}},
             "generations": {"costs": [[1.0] * 4] * generations},
             "seed_fraction": {"start": {**start, "seed": 0.5}},
             "costs_negative": {"costs": [[1.0, -50.0, 1.0, 1.0]]}}
    path = tmp_path / "c.json"
    if case == "nested":
        path.write_text("[" * 1_000_000)
    else:
        path.write_text(json.dumps({**body, **edits[case]}))
    built: list[object] = []
    monkeypatch.setattr(fuzzy_learn, "_new_es", built.append)
    with pytest.raises(ValueError, match="c.json"):
        load_state(path)
    assert built == []


def test_tune_refuses_one_file_for_checkpoint_and_table(tmp_path: Path,
                                                        capsys: pytest.CaptureFixture[str]) -> None:
    """--out and --checkpoint naming one file would let the table overwrite the state."""
    same = tmp_path / "x.yaml"
    assert fuzzy_main(["tune", "--out", str(same), "--checkpoint", str(same)]) == 2
    assert "one file" in capsys.readouterr().err and not same.exists()


def test_distill_fits_a_constant_teacher(coder: TableCoder) -> None:
    """A constant teacher is a table: on the states it visits, the fit gives its action
    to within the 61-level rounding of the consequents (1/60 of an action unit)."""
    teacher = FixedImpedance(300.0, 2e5)
    sw = load_switching()
    x0 = switching_start(coder, sw.m_c, sw.b_over, sw.b_under)
    cfg, hist = distill(teacher, DistillSettings(rounds=2, draws=2, iterations=4, popsize=6,
                                                 stride=20, x0=x0, validation=TINY_VALIDATION),
                        progress=False, log=lambda _: None)
    assert [h["round"] for h in hist] == [0, 1]
    assert hist[1]["states"] > hist[0]["states"]  # DAgger added the table's own states
    obs = collect_states(teacher, TUNING_SEEDS[:2], stride=20)
    want = teacher.predict(obs)[0]
    got = FuzzyScheduler(cfg).predict(obs)[0]
    assert np.max(np.abs(got - want)) <= 1 / 60 + 1e-6
    assert imitation_loss(x0, obs, want, coder) > 0.05  # the start was far from it


def test_fit_consequents_recovers_a_table(coder: TableCoder) -> None:
    """Least squares on a known table's own actions: the refit acts like it."""
    rng = np.random.default_rng(4)
    x_true = rng.uniform(0.2, 0.8, coder.size)
    x_true[2 * N_SETS * N_SETS + 3 * (N_SETS - 1) + 2:] = 0.0  # full output ranges
    obs = rng.uniform(0, 1, (4000, 13)).astype(np.float32)
    obs[:, 1] = rng.uniform(-1, 1, 4000)
    target = FuzzyScheduler(coder.decode(x_true)).predict(obs)[0]
    start = x_true.copy()
    start[:2 * N_SETS * N_SETS] = 0.5
    refit = fit_consequents(start, obs, target, coder)
    assert imitation_loss(refit, obs, target, coder) < 0.05 * imitation_loss(start, obs, target,
                                                                             coder)


def test_cli_refuses_bad_arguments(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    ck = tmp_path / "s.pkl"
    assert fuzzy_main(["tune", "--checkpoint", str(ck), "--resume"]) == 2
    assert "no checkpoint" in capsys.readouterr().err
    ck.write_bytes(b"x")
    assert fuzzy_main(["tune", "--checkpoint", str(ck)]) == 2
    assert "--overwrite" in capsys.readouterr().err
    assert fuzzy_main(["tune", "--checkpoint", str(tmp_path / "n.pkl"), "--popsize", "1"]) == 2
    assert "--popsize" in capsys.readouterr().err
    assert fuzzy_main(["tune", "--checkpoint", str(tmp_path / "n.pkl"), "--preference", "2"]) == 2
    assert "--preference must be in [0, 1], got 2.0" in capsys.readouterr().err
    assert fuzzy_main(["tune", "--checkpoint", str(tmp_path / "n.pkl"),
                       "--start", str(tmp_path / "none.yaml")]) == 2
    assert "--start" in capsys.readouterr().err
    assert fuzzy_main(["distill", "--model", str(tmp_path / "none.zip")]) == 2
    assert "no model" in capsys.readouterr().err
    assert fuzzy_main(["distill", "--model", "mpc_imitation", "--preference", "1.5"]) == 2
    assert "--preference must be in [0, 1], got 1.5" in capsys.readouterr().err
    assert fuzzy_main(["show", "--tables", str(tmp_path / "none.yaml")]) == 2
    if importlib.util.find_spec("ray") is None:
        assert fuzzy_main(["tune", "--checkpoint", str(tmp_path / "r.pkl"),
                           "--backend", "ray"]) == 2
        assert "needs Ray" in capsys.readouterr().err


def test_distill_takes_a_conditioned_teacher_at_one_preference(tmp_path: Path) -> None:
    """A teacher whose observation ends in lambda is held at --preference on the table's
    13-entry input: the table's states are labelled with that lambda's actions."""
    from hydro_env.agents import load_shipped

    out = tmp_path / "d.yaml"
    assert fuzzy_main(["distill", "--model", "mpc_imitation", "--preference", "0.9", "--out",
                       str(out), "--rounds", "1", "--iterations", "1", "--draws", "1",
                       "--no-progress"]) == 0
    assert "teacher mpc_imitation_scheduler.zip" in out.read_text()
    obs = np.zeros((3, 13), dtype=np.float32)
    at = [load_shipped("mpc_imitation", preference=preference).predict(obs)[0] for preference in (0.1, 0.9)]
    assert not np.allclose(at[0], at[1])  # the preference it is held at matters


def test_show_prints_the_tables_and_draws_the_heat_maps(tmp_path: Path,
                                                         capsys: pytest.CaptureFixture[str]) -> None:
    fig = tmp_path / "maps.png"
    assert fuzzy_main(["show", "--tables", "fuzzy", "--figure", str(fig)]) == 0
    out = capsys.readouterr().out
    assert "| abs_dF_c_dt \\ V_c | LS | CS | S | M | B | CB | LB |" in out
    assert "| ZO | LB | CB | CB | B | SB | SB | SS |" in out  # the paper's Table 2 row
    assert fig.stat().st_size > 10_000


def test_the_heat_maps_have_one_colour_bar_per_quantity_and_titles_that_fit() -> None:
    """Two tables: one colour bar for m_c (its three columns) and one for b_c, each with its
    unit; a title over each column of the top row only, and the table's name on its row,
    so that no title runs into another."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from hydro_env.baselines import load_fuzzy_config
    from hydro_env.tools.fuzzy_cli import heatmaps

    fig = heatmaps({"fuzzy": load_fuzzy_config(), "again": load_fuzzy_config()}, n=11)
    FigureCanvasAgg(fig).draw()
    bars = [ax.get_ylabel() for ax in fig.axes if ax.get_ylabel().startswith("log10")]
    assert bars == ["log10 m_c, N*s^2/m", "log10 b_c, N*s/m"]
    panels = [ax for ax in fig.axes if ax.get_xlabel() == "V_c" or ax.get_title()
              or "dF_c" in ax.get_ylabel()]
    titles = [ax.title for ax in panels if ax.get_title()]
    assert [t.get_text() for t in titles] == ["m_c at |dF_c/dt| = 0", "m_c at |dF_c/dt| = 0.2",
                                              "m_c at |dF_c/dt| = 0.6", "b_c"]
    boxes = [t.get_window_extent() for t in titles]
    assert not any(a.overlaps(b) for i, a in enumerate(boxes) for b in boxes[i + 1:])
    assert [ax.get_ylabel() for ax in panels if "dF_c" in ax.get_ylabel()] == ["fuzzy\ndF_c",
                                                                               "again\ndF_c"]


# --------------------------------------------------------------------------- shipped tables


@pytest.mark.parametrize("name", ["fuzzy_tuned", "fuzzy_distilled"])
def test_shipped_tables_load_and_are_on_the_ladder(name: str) -> None:
    from hydro_env.agents.policies import build_policy, parse_policies
    from hydro_env.baselines import load_fuzzy
    from hydro_env.baselines.fuzzy import table_path

    head = table_path(name).read_text().splitlines()[:4]
    assert any(line.startswith("# Produced by: hydro-fuzzy ") for line in head)
    table = load_fuzzy(name)
    assert table.scaling.output_map == "log" and table.config.table_B.shape == (7, 7)
    policy, kwargs = build_policy(parse_policies(name)[0])
    assert isinstance(policy, FuzzyScheduler) and kwargs == {}
    obs = np.random.default_rng(0).uniform(0, 1, (50, 13)).astype(np.float32)
    assert np.array_equal(policy.predict(obs)[0], table.predict(obs)[0])


def _ladder_on_test() -> tuple[dict, float]:
    import tempfile

    from hydro_env.tools.hydro_bench import BenchRun, run

    model = Path(__file__).resolve().parent.parent / "models" / "ppo_scheduler.zip"
    out = Path(tempfile.mkdtemp()) / "bench"
    summary = run(BenchRun(f"best_fixed,fuzzy_tuned,fuzzy_distilled,{model}", "test", jobs=2,
                           out=out, figures=False, progress=False))
    s = {r["policy"]: r for r in summary}
    print({p: (round(r["total_cost"], 3), round(r["score"], 1)) for p, r in s.items()})
    return s, s[model.stem]["total_cost"]


@pytest.mark.slow
def test_learned_tables_on_the_test_suite() -> None:
    """fuzzy_tuned <= 0.85 x best_fixed with disjoint CIs; fuzzy_distilled keeps >= 80 % of
    the shipped agent's cost reduction over best_fixed."""
    s, agent = _ladder_on_test()
    bf, tuned, dist = s["best_fixed"], s["fuzzy_tuned"], s["fuzzy_distilled"]
    assert tuned["total_cost"] <= 0.85 * bf["total_cost"]
    assert tuned["total_cost_ci_high"] < bf["total_cost_ci_low"]
    assert bf["total_cost"] - dist["total_cost"] >= 0.8 * (bf["total_cost"] - agent)


def test_a_resume_keeps_the_searchs_settings(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """--resume with another --popsize, --train-draws, --seed or --sigma0 changed the
    objective mid-search, silently; now the checkpoint records them, a resume takes them,
    and one given with another value is refused in one line (tune() refuses it too)."""
    kw = dict(popsize=4, train_draws=2, jobs=1, select_every=1, validation=TINY_VALIDATION)
    quiet = dict(progress=False, log=lambda _: None)
    ckpt = tmp_path / "s.json"
    tune(ckpt, TuneSettings(generations=1, seed=3, **kw), **quiet)
    assert load_state(ckpt).start["train_draws"] == 2
    for flag, value in (("--popsize", "8"), ("--train-draws", "3"), ("--seed", "4"),
                        ("--sigma0", "0.2")):
        assert fuzzy_main(["tune", "--checkpoint", str(ckpt), "--resume", "--out",
                           str(tmp_path / "t.yaml"), flag, value]) == 2
        err = capsys.readouterr().err
        assert f"was started with {flag}" in err and len(err.strip().splitlines()) == 1
    for name, value in (("popsize", 8), ("train_draws", 3), ("seed", 4), ("sigma0", 0.2)):
        changed = {**kw, "seed": 3, name: value}
        with pytest.raises(ValueError, match=f"started with {name}"):
            tune(ckpt, TuneSettings(generations=2, **changed), resume=True, **quiet)


def test_tune_checks_its_out_before_the_search(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """--out under a file (/etc/hostname/t.yaml) failed after the whole search; now it is
    refused first, in one line, with nothing created."""
    a_file = tmp_path / "hostname"
    a_file.write_text("x")
    for out in (a_file / "t.yaml", tmp_path):
        assert fuzzy_main(["tune", "--out", str(out), "--checkpoint",
                           str(tmp_path / "c" / "s.json")]) == 2
        err = capsys.readouterr().err
        assert "--out" in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "c").exists()


@pytest.mark.parametrize("text", ["[1, 2]\n", "", "m_c: [1]\nb_over: 1.0e5\nb_under: 1.0e6\n",
                                  "m_c: 30.0\n", "m_c: 30.0\nb_over: -1\nb_under: 1.0e6\n"],
                         ids=["list", "empty", "list_field", "missing", "negative"])
def test_tune_start_that_is_not_a_switching_rule_is_one_line(
        text: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """--start of a file that holds a list, nothing, a field of the wrong type, too few fields
    or a non-positive impedance: exit 2 with one line naming the file, nothing created."""
    start = tmp_path / "s.yaml"
    start.write_text(text)
    assert fuzzy_main(["tune", "--start", str(start), "--generations", "1", "--checkpoint",
                       str(tmp_path / "c.json"), "--out", str(tmp_path / "t.yaml")]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "s.yaml" in err, err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.yaml"]
