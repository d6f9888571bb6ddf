"""The generated array layouts: named slots, packing by name, and a new parameter end to end."""

from __future__ import annotations

import dataclasses
import math
import os
import re
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

from hydro_env import _layout as L
from hydro_env.episode import make_episode, pack_episode, pack_plant
from hydro_env.params import ActuatorParams, EdobcParams, SensorParams

ROOT = Path(__file__).resolve().parents[1]


def test_every_parameter_field_has_a_slot_holding_its_value() -> None:
    p = ActuatorParams.default().replace(Pt=1.5e5, valve_dynamics=True)
    packed = pack_plant(p)
    for f in dataclasses.fields(ActuatorParams):
        assert packed[getattr(L.P, f.name)] == float(getattr(p, f.name)), f.name
    assert packed[L.P.V01] == p.V01 and packed[L.P.x_max] == p.x_max
    assert packed[L.P.wv] == pytest.approx(2.0 * math.pi * p.valve_freq, rel=1e-15)
    g = EdobcParams.default()
    assert L.G.b1_bounds_lo != L.G.b1_bounds_hi  # an interval gives two slots
    flat = L.flatten(g)
    assert (flat["b1_bounds_lo"], flat["b1_bounds_hi"]) == g.b1_bounds
    assert flat["load_model"] == ("measured", "b2").index(g.load_model)
    assert set(L.field_slots(SensorParams)) <= set(L.SENSORS.names)


def test_the_env_configs_kernel_fields_generate_their_slots() -> None:
    """The environment settings begin with EnvConfig's numeric kernel fields, under their
    names, and an env's block holds the values it was made with."""
    from hydro_env import EnvConfig, HydroImpedanceEnv

    assert EnvConfig.slots() == ("w_v", "w_F", "w_a", "termination_penalty")
    assert L.ENV.names[: len(EnvConfig.slots())] == EnvConfig.slots()
    cfg = EnvConfig(w_v=2.5, w_F=0.25, w_a=0.5, termination_penalty=7.0)
    env = HydroImpedanceEnv(config=cfg)
    env.reset(seed=0)
    e = env.core.E[0]
    assert {n: e[getattr(L.E, n)] for n in EnvConfig.slots()} == cfg.slot_values()
    assert cfg.slot_values() == {"w_v": 2.5, "w_F": 0.25, "w_a": 0.5, "termination_penalty": 7.0}


def test_layout_pack_rejects_missing_and_unknown_slots() -> None:
    values = L.STATE.unpack(np.arange(7.0))
    assert L.STATE.pack(values).tolist() == list(range(7))
    with pytest.raises(ValueError, match=r"missing slots \['vv'\]"):
        L.STATE.pack({k: v for k, v in values.items() if k != "vv"})
    with pytest.raises(ValueError, match=r"unknown \['x3'\]"):
        L.STATE.pack({**values, "x3": 1.0})


def test_block_parts_tile_the_block_and_views_name_them() -> None:
    starts, stops = list(L.B0), list(L.B1)
    assert starts[0] == 0 and stops[-1] == L.N_BLOCK
    assert starts[1:] == stops[:-1]  # contiguous, no gaps or overlaps
    ep = make_episode("paper_fig11", seed=0)
    block = pack_episode(ep)
    v = L.BLOCK.views(block)
    assert np.array_equal(v.x, ep.x0)
    assert np.array_equal(v.p, pack_plant(ep.plant))
    assert v.n_sub[0] == ep.n_substeps and v.impedance[0] == 1.0 and v.in_loop_table[0] == 0.0


def test_the_lanes_work_rows_are_the_parts_of_their_layout() -> None:
    """The lanes kernel's work buffer is LANE_ROWS: its W_* rows are the parts' starts, the
    buffer holds every part, and the kernel reads a row inside a part through the part's
    layout (``W_Y + M.F_L``), never by a number (``W_Y + 4``)."""
    from hydro_env import _kernel as K

    rows = L.LANE_ROWS
    assert list(rows.start)[1:] == list(rows.stop)[:-1] and rows.start[0] == 0
    assert K.W_LEN == rows.size * K.LANES
    for name in rows.names:
        assert getattr(K, f"W_{name.upper()}") == getattr(rows.start, name), name
    assert (rows.stop.y - rows.start.y, rows.stop.nz - rows.start.nz) == (L.MEAS.size, L.NORMALS.size)
    src = (ROOT / "hydro_env" / "_kernel.py").read_text()
    hand = re.findall(r"\bW_[A-Z_]+ \+ \d", src) + re.findall(r"\b(?:y|nz|off|prof)\[\d+\]", src)
    assert hand == [], f"hand offsets in the kernel: {hand}"


# the two-file change of docs/model.md, "Adding a plant parameter": a field in the
# dataclass and its value in the YAML. It goes first, so that every other index moves.
_NEW_FIELD = "    k_test: float = _range(0.0, 10.0)  # -, a parameter added by tests/test_layout.py\n"


def test_a_new_plant_parameter_reaches_the_kernel(tmp_path: Path) -> None:
    """A field added to ActuatorParams and actuator.yaml (nothing else) gets a slot, is packed
    into the compiled loop's block, and the kernel, whose other indices have all moved,
    still agrees with the reference; the compiled cache is keyed on the new layout."""
    pkg = tmp_path / "hydro_env"
    shutil.copytree(ROOT / "hydro_env", pkg, ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copytree(ROOT / "configs", tmp_path / "configs")
    params = pkg / "params.py"
    src = params.read_text()
    anchor = "    m: float = _range("
    assert anchor in src
    params.write_text(src.replace(anchor, _NEW_FIELD + anchor, 1))
    yaml = tmp_path / "configs" / "actuator.yaml"
    yaml.write_text("k_test: 7.5\n" + yaml.read_text())
    script = textwrap.dedent("""
        import numpy as np
        import hydro_env
        from hydro_env import _layout as L
        from hydro_env.episode import make_episode, pack_episode, run_fast
        from hydro_env.reference import run_reference
        assert hydro_env.__file__.startswith(ROOT), hydro_env.__file__
        assert L.P.k_test == 0 and L.P.m == 1
        ep = make_episode("paper_fig11", sensor_noise=True, seed=3)
        block = pack_episode(ep)
        assert block[L.B0.p + L.P.k_test] == 7.5 and block[L.B0.mp + L.P.k_test] == 7.5
        fast, _ = run_fast(ep, (300.0, 1.0e6))
        ref, _ = run_reference(ep, (300.0, 1.0e6), n_ticks=300)
        scale = np.maximum(np.max(np.abs(ref), axis=0), 1e-30)
        print("maxrel", float(np.max(np.abs(fast[:300] - ref) / scale)))
        print("signature", L.SIGNATURE)
    """).replace("ROOT", repr(str(tmp_path)))
    env = {**os.environ, "PYTHONPATH": str(tmp_path)}
    out = subprocess.run([sys.executable, "-c", script], env=env, capture_output=True, text=True,
                         timeout=600, cwd=tmp_path)
    assert out.returncode == 0, out.stderr[-3000:]
    lines = dict(line.split(" ", 1) for line in out.stdout.strip().splitlines())
    assert float(lines["maxrel"]) <= 1e-9
    assert lines["signature"] != L.SIGNATURE  # a new layout is a new cache key
