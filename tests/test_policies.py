"""The policy registry (``hydro_env.agents.policies``) that every tool resolves names with."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from hydro_env.agents import shipped_model_path
from hydro_env.agents.policies import (
    NAMED,
    PolicyError,
    build_policy,
    model_path,
    parse_policies,
    parse_policy,
)
from hydro_env.baselines import FixedImpedance

ROOT = Path(__file__).resolve().parents[1]


def test_every_kind_of_name_resolves() -> None:
    specs = parse_policies("edobc, fixed:100,1e6, ppo")
    assert [(s.name, s.kind) for s in specs] == [("edobc", "edobc"), ("fixed:100,1e+06", "fixed"),
                                                ("ppo", "model")]
    assert build_policy(specs[0]) == (None, {"impedance": False})
    fixed, kwargs = build_policy(specs[1])
    assert isinstance(fixed, FixedImpedance) and kwargs == {}
    policy, kwargs = build_policy(specs[2])
    assert kwargs["observation"] == "instant" and hasattr(policy, "predict")
    assert model_path("ppo") == shipped_model_path("ppo")
    assert NAMED[0] == "edobc" and "oracle_const" in NAMED


def test_what_is_not_a_policy_or_not_a_model_is_refused(tmp_path: Path) -> None:
    with pytest.raises(PolicyError, match="not a learned scheduler"):
        model_path("fuzzy")  # hydro-export and distill need a model
    with pytest.raises(PolicyError, match="one policy"):
        parse_policy("fuzzy,edobc")
    with pytest.raises(PolicyError, match="no model file"):
        parse_policy(str(tmp_path / "none.zip"))
    with pytest.raises(PolicyError, match="duplicate"):
        parse_policies("fuzzy,fuzzy")
    with pytest.raises(PolicyError, match="unknown policy"):
        parse_policy("fuzy")


def test_the_registry_loads_without_torch() -> None:
    """hydro-bench parses its arguments through the registry: that costs no torch import."""
    code = "import sys, hydro_env.agents.policies; print('torch' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         timeout=120, env={"PYTHONPATH": str(ROOT), "PATH": ""})
    assert out.stdout.strip() == "False", out.stderr
