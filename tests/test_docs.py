"""The README and the pages of docs/ say what the program does: every command sample in them is
run here, and where a sample shows an output it is the command's own, so the text cannot drift
from the program.

A sample is a line of a fenced ``console`` block that starts with ``$ eaoa``, or a line of a
fenced ``sh`` block that starts with ``eaoa``. In a ``console`` block the lines after a command,
up to the next ``$`` line, are its expected output (none: only its exit code 0 is checked). The
samples of one page run in order in one temporary folder of their own, where ``tests/`` and
``examples/`` of the checkout are at hand (``out/`` of ``eaoa plan --out out/`` is read by
``eaoa metrics out/eaoa.csv``; ``example-out/`` holds the frame that examples/01 writes).

A fenced ``python`` block is run too, whole, in a temporary folder of its own.

A block is not run only when it cannot be run as it stands (a fragment of a recipe, something
this checkout cannot have); it then says why on the line just before its fence:
``<!-- not-run: needs ... -->`` (a marker without a reason fails).

``EAOA_DOCS_UPDATE=1 pytest tests/test_docs.py`` writes the outputs back into the pages.

The site itself is built here as ``make docs`` builds it (``mkdocs build --strict``, offline),
so a broken link, anchor or API reference fails the tests, not only ``make docs``.
"""

from __future__ import annotations

import importlib.util
import os
import re
import shlex
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest
import typer
import yaml
from typer.testing import CliRunner

from eaoa.cli import common
from eaoa.cli.main import app

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
README = ROOT / "README.md"
PAGES = [README, *sorted(DOCS.rglob("*.md"))]
FENCE = re.compile(r"^(?:<!-- not-run:(?P<why>[^>]*)-->\n)?```(?P<lang>[\w-]*)\n(?P<body>.*?)^```$",
                   re.M | re.S)
README_MAX_LINES = 250  #: SPEC §20
#: the commands whose samples show their output (what the README's samples showed before docs/)
SHOWN = ("scenarios", "plan", "metrics", "avoid", "reproduce")
PICTURE_MAX_BYTES = 150_000  #: the committed pictures stay small


@dataclass(frozen=True)
class Sample:
    command: str  #: the command line, without the prompt
    expected: str | None  #: the output the page shows (console blocks), None when it shows none
    start: int  #: offset of the command line in the page
    end: int  #: offset just past its output


def _samples(text: str) -> tuple[list[Sample], list[str]]:
    """The run samples of a page and the reasons of its not-run blocks."""
    samples, skipped = [], []
    for block in FENCE.finditer(text):
        lang, body, base = block.group("lang"), block.group("body"), block.start("body")
        if lang not in ("console", "sh"):
            continue
        if block.group("why") is not None:
            skipped.append(block.group("why").strip())
            continue
        if lang == "sh":
            pos = base
            for line in body.splitlines(keepends=True):
                if line.startswith("eaoa "):
                    command = " ".join(shlex.split(line, comments=True))
                    samples.append(Sample(command, None, pos, pos + len(line)))
                pos += len(line)
            continue
        for m in re.finditer(r"^\$ (?P<cmd>[^\n]*)\n(?P<out>(?:(?!\$ )[^\n]*\n)*)", body, re.M):
            if m.group("cmd").startswith("eaoa "):
                out = m.group("out").rstrip("\n")
                samples.append(Sample(m.group("cmd"), out if out else None,
                                      base + m.start(), base + m.end()))
    return samples, skipped


def _python_blocks(text: str) -> tuple[list[str], list[str]]:
    """The run ``python`` blocks of a page and the reasons of its not-run ones."""
    blocks, skipped = [], []
    for block in FENCE.finditer(text):
        if block.group("lang") != "python":
            continue
        if block.group("why") is not None:
            skipped.append(block.group("why").strip())
        else:
            blocks.append(block.group("body"))
    return blocks, skipped


def _normal(text: str) -> str:
    return "\n".join(line.rstrip() for line in text.rstrip("\n").splitlines())


def _run(command: str) -> str:
    res = CliRunner().invoke(app, shlex.split(command)[1:])
    assert res.exit_code == 0, f"{command}: {res.output}"
    return _normal(res.stdout)


def _example_frame(folder: Path) -> None:
    spec = importlib.util.spec_from_file_location("ex01", ROOT / "examples" / "01_frontal_decision.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    module.main(str(folder))


def _name(page: Path) -> str:
    return str(page.relative_to(ROOT))


#: the pages with a console or sh block (the others have no command sample to run)
SAMPLE_PAGES = [p for p in PAGES
                if any(b.group("lang") in ("console", "sh") for b in FENCE.finditer(p.read_text()))]


@pytest.mark.parametrize("page", SAMPLE_PAGES, ids=_name)
def test_command_samples_run_and_show_their_output(page, tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(common.console, "width", 110)  # as printed into a pipe
    for folder in ("tests", "examples"):
        (tmp_path / folder).symlink_to(ROOT / folder)
    text = page.read_text(encoding="utf-8")
    samples, skipped = _samples(text)
    assert all(skipped), f"{_name(page)}: a not-run block must say why"
    if not samples:
        pytest.skip(f"{_name(page)} has no command sample")
    if any("example-out/" in s.command for s in samples):
        _example_frame(tmp_path / "example-out")
        capsys.readouterr()
    actual = [_run(s.command) for s in samples]
    if os.environ.get("EAOA_DOCS_UPDATE"):
        for s, out in sorted(zip(samples, actual, strict=True), key=lambda p: -p[0].start):
            if s.expected is not None:
                text = f"{text[:s.start]}$ {s.command}\n{out}\n{text[s.end:]}"
        page.write_text(text, encoding="utf-8")
        pytest.skip(f"{_name(page)}: samples rewritten from the commands")
    for s, out in zip(samples, actual, strict=True):
        if s.expected is not None:
            assert out == _normal(s.expected), (
                f"{_name(page)}: the output of `{s.command}` differs from the page's; if the change "
                "is meant, rewrite it: EAOA_DOCS_UPDATE=1 pytest tests/test_docs.py")


PY_PAGES = [p for p in PAGES if "```python" in p.read_text(encoding="utf-8")]


@pytest.mark.parametrize("page", PY_PAGES, ids=_name)
def test_python_samples_run(page, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    blocks, skipped = _python_blocks(page.read_text(encoding="utf-8"))
    assert all(skipped), f"{_name(page)}: a not-run block must say why"
    if not blocks:
        pytest.skip(f"{_name(page)}: every python block is a fragment")
    for i, code in enumerate(blocks):
        exec(compile(code, f"{_name(page)} python block {i + 1}", "exec"), {"__name__": "__docs__"})


def _all_samples() -> list[Sample]:
    return [s for page in PAGES for s in _samples(page.read_text(encoding="utf-8"))[0]]


def test_every_command_has_a_sample():
    names = set(typer.main.get_command(app).commands)
    shown = {s.command.split()[1] for s in _all_samples()}
    assert names - shown == set(), "commands without a sample in README.md or docs/"


def test_main_commands_show_their_output():
    """The samples whose output the README showed (and tests/test_readme.py checked) still do."""
    with_output = {s.command.split()[1] for s in _all_samples() if s.expected is not None}
    assert set(SHOWN) - with_output == set(), "a sample that shows its output is missing"


def test_sample_parser_reads_outputs_and_not_run_markers():
    text = ("```console\n$ eaoa scenarios\nline 1\nline 2\n$ eaoa plan x\n```\n"
            "```sh\nmake demo\neaoa plan y   # a comment\n```\n"
            "<!-- not-run: needs a drone in the room -->\n```sh\neaoa fly z\n```\n"
            "```text\neaoa fly SYNOPSIS\n```\n")
    samples, skipped = _samples(text)
    assert [(s.command, s.expected) for s in samples] == [
        ("eaoa scenarios", "line 1\nline 2"), ("eaoa plan x", None), ("eaoa plan y", None)]
    assert text[samples[0].start:samples[0].end] == "$ eaoa scenarios\nline 1\nline 2\n"
    assert skipped == ["needs a drone in the room"]


def test_readme_is_short():
    assert len(README.read_text(encoding="utf-8").splitlines()) <= README_MAX_LINES


LINK = re.compile(r"!?\[[^\]]*\]\((?P<target>[^)\s]+)\)")


@pytest.mark.parametrize("page", PAGES, ids=_name)
def test_relative_links_and_pictures_exist(page):
    """The README's links are not checked by `mkdocs build --strict` (it is not in the site)."""
    for m in LINK.finditer(page.read_text(encoding="utf-8")):
        target = m.group("target").split("#")[0]
        if not target or "://" in target:
            continue
        path = (page.parent / target).resolve()
        assert path.exists(), f"{_name(page)}: broken link {m.group('target')}"
        if path.suffix == ".png":
            assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
            assert path.stat().st_size <= PICTURE_MAX_BYTES, f"{target} is too large"


def _nav_pages(nav) -> list[str]:
    if isinstance(nav, str):
        return [nav]
    if isinstance(nav, dict):
        return [p for v in nav.values() for p in _nav_pages(v)]
    return [p for item in nav for p in _nav_pages(item)]


def test_site_config_is_strict_offline_and_lists_every_page():
    cfg = yaml.safe_load((ROOT / "mkdocs.yml").read_text(encoding="utf-8"))
    assert cfg["strict"] is True and cfg["docs_dir"] == "docs"
    assert cfg["theme"]["name"] == "material" and cfg["theme"]["font"] is False  # no web fonts
    plugins = {p if isinstance(p, str) else next(iter(p)) for p in cfg["plugins"]}
    assert plugins <= {"search", "mkdocstrings"}, "a plugin that may fetch (privacy, social, ...)"
    assert "repo_url" not in cfg  # the theme would fetch the repository's figures
    nav = _nav_pages(cfg["nav"])
    pages = sorted(p.relative_to(DOCS).as_posix() for p in DOCS.rglob("*.md"))
    assert sorted(nav) == pages, "mkdocs.yml's nav must list every page of docs/, once"


def test_site_builds_strictly_offline(tmp_path):
    """What `make docs` does, into a temporary folder: a broken link or anchor, a page missing
    from the nav, an API reference to nothing or a docstring mkdocstrings cannot read fails."""
    env = {**os.environ, "NO_MKDOCS_2_WARNING": "1"}
    site = tmp_path / "site"
    res = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "--site-dir", str(site)],
                         cwd=ROOT, env=env, capture_output=True, text=True, timeout=600)
    assert res.returncode == 0, res.stderr[-4000:]
    built = {p.relative_to(site).with_suffix(".md").as_posix() for p in site.rglob("*.html")}
    pages = {p.relative_to(DOCS).as_posix() for p in DOCS.rglob("*.md")}
    assert pages <= built
    api = (site / "api" / "pipeline.html").read_text(encoding="utf-8")
    assert 'id="eaoa.pipeline.compare"' in api  # mkdocstrings rendered the docstrings
    html = "".join(p.read_text(encoding="utf-8") for p in site.rglob("*.html"))
    assert not re.search(r"<(?:script|link|img)[^>]+(?:src|href)=\"(?:https?:)?//", html), (
        "a page loads something from the network")


SPEEDS = re.compile(
    r"profile's limit is its airframe's, (?P<iris_cap>[\d.]+) m/s .*? M100 \(limit (?P<m100_cap>[\d.]+)"
    r" m/s\).*? the Iris\+ peaks at (?P<iris_peak_1>[\d.]+) m/s \(Scenario 1\) and "
    r"(?P<iris_peak_2>[\d.]+) m/s \(Scenario 2\) and averages (?P<iris_mean_1>[\d.]+) and "
    r"(?P<iris_mean_2>[\d.]+) m/s; the M100 peaks at (?P<m100_peak_1>[\d.]+) and "
    r"(?P<m100_peak_2>[\d.]+) m/s and averages (?P<m100_mean_1>[\d.]+) and (?P<m100_mean_2>[\d.]+) m/s")


def _as_written(value: float, text: str) -> str:
    return f"{value:.{len(text.partition('.')[2])}f}"


def test_paper_page_speeds_are_the_flight_models():
    """docs/paper.md says how fast the vehicles fly EAOA's paper paths (not the 8 m/s asked
    for); each figure there, to the digits it is written with, is the model's."""
    from eaoa.flight.fly import fly_path
    from eaoa.flight.vehicle import load_vehicle
    from eaoa.pipeline import compare
    from eaoa.scenario.load import load_scenario

    m = SPEEDS.search(" ".join((DOCS / "paper.md").read_text(encoding="utf-8").split()))
    assert m, "docs/paper.md no longer states the vehicles' speeds as this test reads them"
    said = m.groupdict()
    vehicles = {"iris": load_vehicle("iris-plus"), "m100": load_vehicle("m100")}
    for key, v in vehicles.items():
        assert _as_written(v.max_speed, said[f"{key}_cap"]) == said[f"{key}_cap"]
    from eaoa.paper.reproduce import PAPER

    for i, name in ((1, PAPER["scenario-1"].builtin), (2, PAPER["scenario-2"].builtin)):
        sc = load_scenario(name)
        path = compare(sc, ["eaoa"]).outcomes["eaoa"].result.path.merged().points
        for key, v in vehicles.items():
            tr = fly_path(path, v, float(sc.uav.speed))
            peak, mean = float(tr.v_peak.max()), float(tr.length.sum() / tr.time_s)
            for what, value in (("peak", peak), ("mean", mean)):
                text = said[f"{key}_{what}_{i}"]
                assert _as_written(value, text) == text, f"{v.name} {what} on {name}: {value:.3f}"
