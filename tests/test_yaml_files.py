"""The one YAML loader every file kind goes through, and the one dumper every writer uses."""

from __future__ import annotations

import os
import resource
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest
from crafted import with_policy_kwargs

from hydro_env.yaml_files import MAX_INT, dump_yaml, read_yaml

ROOT = Path(__file__).resolve().parents[1]


def laughs(levels: int) -> str:
    """The "billion laughs" of nested aliases: ``levels`` levels of nine, about 500 bytes at
    nine levels, 9**levels strings once expanded."""
    lines = ['a: &a ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]']
    names = [chr(ord("a") + i) for i in range(levels + 1)]
    for prev, name in zip(names, names[1:], strict=False):
        lines.append(f"{name}: &{name} [" + ", ".join([f"*{prev}"] * 9) + "]")
    return "\n".join(lines) + "\n"


@pytest.mark.parametrize(("text", "says"), [
    (laughs(9), "an anchor (&name)"),
    ("a: [1]\nb: *a\n", "an alias (*name)"),
    ("x: " + "9" * 400 + "\n", "a whole number beyond 64 bits"),
    ("x: " + "9" * 5000 + "\n", "a whole number beyond 64 bits"),  # past Python's int-str limit
    (f"x: {MAX_INT + 1}\n", "a whole number beyond 64 bits"),
    ("plant: {1: 2}\n", "a key must be a name, got '1'"),
    ("yes: 1\n", "a key must be a name"),
    ("a: 1\na: 2\n", "duplicate key 'a'"),
    ("a: " + "[" * 3000 + "]" * 3000 + "\n", "nested too deeply"),
])
def test_the_loader_refuses_before_expanding(tmp_path: Path, text: str, says: str) -> None:
    """Aliases and anchors are refused at the first one, before anything is expanded; so are
    integers beyond 64 bits, non-string keys and duplicate keys: one ValueError naming the
    file, never another exception, and a message of bounded length."""
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    with pytest.raises(ValueError, match="bad.yaml") as info:
        read_yaml(path)
    assert says in str(info.value) and len(str(info.value)) < 600


def test_what_the_project_writes_it_reads_back(tmp_path: Path) -> None:
    """dump_yaml writes an object that appears twice twice (PyYAML's dumper would write an
    anchor and an alias, which the loader refuses)."""
    shared = [1.5e6, 2]
    data = {"a": shared, "b": {"c": shared}, "big": MAX_INT}
    assert "&" not in dump_yaml(data) and "*" not in dump_yaml(data)
    path = tmp_path / "ok.yaml"
    path.write_text(dump_yaml(data))
    assert read_yaml(path) == data


def _run_bounded(cmd: list[str], cwd: Path) -> tuple[subprocess.CompletedProcess[str], float]:
    """``cmd`` with at most 10 s of CPU time (the kernel stops it past that), and the largest
    resident set, in GB, of that one process (``os.wait4``'s own usage of the child: the
    worker's RUSAGE_CHILDREN would be the largest of every child this pytest worker ran)."""
    def limit() -> None:
        resource.setrlimit(resource.RLIMIT_CPU, (10, 10))

    with tempfile.TemporaryFile("w+") as stdout, tempfile.TemporaryFile("w+") as stderr:
        proc = subprocess.Popen(cmd, cwd=cwd, stdout=stdout, stderr=stderr, text=True,
                                preexec_fn=limit)
        _, status, usage = os.wait4(proc.pid, 0)
        proc.returncode = os.waitstatus_to_exitcode(status)
        stdout.seek(0)
        stderr.seek(0)
        out = subprocess.CompletedProcess(cmd, proc.returncode, stdout.read(), stderr.read())
    return out, usage.ru_maxrss / 2**20


def test_an_alias_bomb_is_refused_by_every_command_that_reads_yaml(tmp_path: Path) -> None:
    """A 64 KB-class scenario and a sidecar of nested aliases: hydro-bench and hydro-export
    refuse them in one line with exit 2, within 10 s of CPU time and under 1 GB (they reached
    2.8 GB and 24 GB before the loader refused aliases)."""
    bomb = laughs(9)
    assert len(bomb) < 64 * 1024
    scenario = tmp_path / "bomb.yaml"
    scenario.write_text(bomb)
    out, gb = _run_bounded([sys.executable, "-m", "hydro_env.tools.hydro_bench", "--policies",
                            "fuzzy", "--suite", str(scenario), "--out", str(tmp_path / "r"),
                            "--no-figures"], tmp_path)
    assert out.returncode == 2, out.stderr[-2000:]
    assert "an anchor (&name)" in out.stderr and len(out.stderr.strip().splitlines()) == 1
    assert gb < 1.0
    pytest.importorskip("onnx")
    model = tmp_path / "m.zip"
    shutil.copy(ROOT / "models" / "ppo_scheduler.zip", model)
    (tmp_path / "m.yaml").write_text(bomb)
    out, gb = _run_bounded([sys.executable, "-m", "hydro_env.agents.export", str(model),
                            "--out", str(tmp_path / "m.onnx")], tmp_path)
    assert out.returncode == 2, out.stderr[-2000:]
    assert "an anchor (&name)" in out.stderr and len(out.stderr.strip().splitlines()) == 1
    assert gb < 1.0


@pytest.mark.parametrize("size_mb", [0.4, 3.0, 8.0, 15.6, 64.0])
def test_a_scenario_of_many_values_is_refused_by_hydro_bench_within_bounds(
        tmp_path: Path, size_mb: float) -> None:
    """A scenario whose ``description`` is a list of zeros, from 0.4 MB (200,000 values) to
    64 MB: one line and exit 2 within 10 s of CPU time and 1 GB, refused on its size or on
    the number of values it may hold before it is parsed (before, 8 MB took 209 s and
    2.83 GB, and 15.6 MB exhausted 4 GB and exited 1 with no message)."""
    from hydro_env.yaml_files import MAX_YAML_BYTES, MAX_YAML_NODES

    base = (ROOT / "configs" / "scenarios" / "paper_fig11.yaml").read_text()
    zeros = max(1, int(size_mb * 2**20) // 2)
    path = tmp_path / "big.yaml"
    with path.open("w") as f:
        f.write(base.replace("description:", "old_description:", 1) if "description:" in base
                else base)
        f.write("description: [" + "0," * (zeros - 1) + "0]\n")
    out, gb = _run_bounded([sys.executable, "-m", "hydro_env.tools.hydro_bench", "--policies",
                            "edobc", "--suite", str(path), "--out", str(tmp_path / "r"),
                            "--no-figures"], tmp_path)
    assert out.returncode == 2, out.stderr[-2000:]
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and "big.yaml" in lines[0], lines
    said = f"{MAX_YAML_NODES}" if path.stat().st_size <= MAX_YAML_BYTES else "larger than"
    assert said in lines[0], lines
    assert gb < 1.0 and not (tmp_path / "r").exists()


def test_a_model_file_asking_for_a_huge_network_is_refused_within_bounds(tmp_path: Path) -> None:
    """The 426 KB model zip whose policy_kwargs ask for [20000, 20000] (8 GB and a frozen
    hydro-bench before): one line, exit 2, under 10 s of CPU time and 1 GB."""
    path = with_policy_kwargs(tmp_path, "huge", net_arch=[20000, 20000])
    assert path.stat().st_size < 64 * 1024 * 16  # the shipped model's size class
    out, gb = _run_bounded([sys.executable, "-m", "hydro_env.tools.hydro_bench", "--policies",
                            str(path), "--suite", "paper", "--out", str(tmp_path / "r"),
                            "--no-figures"], tmp_path)
    assert out.returncode == 2, out.stderr[-2000:]
    assert "layer widths in 1..4096" in out.stderr.strip().splitlines()[-1]
    assert gb < 1.0 and not (tmp_path / "r").exists()


def test_a_text_read_again_is_parsed_once_and_comes_back_as_a_copy(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """The same bytes are parsed once per process (counted), each read gets data of its own,
    and a file rewritten with other bytes of the same length reads as its new text."""
    import yaml

    from hydro_env import yaml_files

    calls = []
    real = yaml.load
    monkeypatch.setattr(yaml_files.yaml, "load",
                        lambda *a, **k: calls.append(1) or real(*a, **k))  # noqa: S506
    path = tmp_path / "t.yaml"
    path.write_text("a: [1.0, 2.0]\nb: {c: x}\n")
    first = read_yaml(path)
    first["a"].append(3.0)
    first["b"]["c"] = "changed"
    again = read_yaml(tmp_path / ".." / tmp_path.name / "t.yaml")
    assert again == {"a": [1.0, 2.0], "b": {"c": "x"}} and len(calls) == 1
    path.write_text("a: [1.0, 5.0]\nb: {c: y}\n")  # same length, same second
    assert read_yaml(path) == {"a": [1.0, 5.0], "b": {"c": "y"}} and len(calls) == 2
    path.write_text("a: [1]\nb: *a\n")
    for _ in range(2):  # a refused text is refused every time
        with pytest.raises(ValueError, match="an alias"):
            read_yaml(path)
