"""The README's quickstart runs as written and the README stays short; docs/integrations.md's
"Use with" blocks are complete and short (``tests/test_install.py`` runs them in an install of
the wheel with exactly ``[clients]``); every result image is today's ``make demo``'s."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

README = Path(__file__).resolve().parent.parent / "README.md"
#: the clients' blocks, each executed by tests/test_install.py
INTEGRATIONS = README.parent / "docs" / "integrations.md"
#: the pages that show result images (``make demo`` draws them)
IMAGE_PAGES = (README, README.parent / "docs" / "results.md")


def quickstart(name: str = "quickstart") -> str:
    from hydro_env.tools.bench_first_use import readme_block

    return readme_block(README, name)


def test_the_readme_is_short() -> None:
    """What it is, install, the quickstart, the results (the causal reference's table with
    its figure; the reference runs' table, curves and profiles are in docs/results.md), and
    links: at most 120 lines and one image."""
    text = README.read_text()
    assert len(text.splitlines()) <= 120
    assert [ln for ln in text.splitlines() if ln.startswith("## ")] == [
        "## Install", "## Quickstart", "## Results", "## Documentation"]
    assert len(re.findall(r"!\[[^]]*\]\(", text)) == 1


def test_quickstart_is_short() -> None:
    for name in ("quickstart", "quickstart-train"):
        lines = [ln for ln in quickstart(name).splitlines() if ln.strip()]
        assert len(lines) <= 12, name


def test_quickstart_runs(capsys: pytest.CaptureFixture[str]) -> None:
    namespace: dict[str, object] = {}
    exec(compile(quickstart(), "README.md:quickstart", "exec"), namespace)  # noqa: S102
    first = capsys.readouterr().out
    assert "velocity_rmse_mm_s" in first
    exec(compile(quickstart(), "README.md:quickstart", "exec"), {})  # noqa: S102
    assert capsys.readouterr().out == first  # seeded: the same rollout again
    exec(compile(quickstart("quickstart-train"), "README.md:quickstart-train", "exec"),  # noqa: S102
         namespace)
    assert namespace["model"].num_timesteps >= 4096


def _readme_images() -> list[Path]:
    return [(page.parent / m).resolve() for page in IMAGE_PAGES
            for m in re.findall(r"!\[[^]]*\]\(([^)]+\.png)\)", page.read_text())]


def test_every_readme_image_is_drawn_by_make_demo() -> None:
    """``make demo`` writes each image the README shows (its recipe copies it into docs/)."""
    recipe = (README.parent / "Makefile").read_text().split("\ndemo:", 1)[1].split("\n\n", 1)[0]
    images = _readme_images()
    assert images
    for image in images:
        rel = image.relative_to(README.parent).as_posix()
        assert re.search(rf"\s{re.escape(rel)}\s*(\\|$)", recipe, re.M), f"make demo does not write {rel}"


def test_every_readme_image_comes_from_todays_drawing_code() -> None:
    """Each PNG the README shows carries the digest of the code that drew it (plotting's
    save_png); it fails when that code changed since: run ``make demo`` and commit the
    images it writes into docs/."""
    from PIL import Image

    from hydro_env.benchmark.plotting import STAMP_KEY, drawing_digest

    today = drawing_digest()
    stale = []
    for image in _readme_images():
        with Image.open(image) as im:
            stamp = im.info.get(STAMP_KEY)
        if stamp != today:
            stale.append(f"{image.name} ({stamp or 'no stamp'})")
    assert not stale, f"drawn by other code than today's {today}: {', '.join(stale)}; run make demo"


def use_with_blocks() -> dict[str, tuple[str, str]]:
    """docs/integrations.md's "Use with" blocks: name -> (language, code)."""
    blocks = re.findall(r"<!-- use-with: (\w+) -->\s*```(\w+)\n(.*?)```\s*<!-- /use-with -->",
                        INTEGRATIONS.read_text(), re.S)
    return {name: (lang, code) for name, lang, code in blocks}


def test_use_with_section_has_every_client() -> None:
    blocks = use_with_blocks()
    assert set(blocks) == {"sb3", "zoo", "torchrl", "cleanrl", "mo", "morl"}
    for name, (_, code) in blocks.items():
        assert len([ln for ln in code.splitlines() if ln.strip()]) <= 16, name
