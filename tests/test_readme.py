"""The README's sample outputs are the commands' own: each ``$ eaoa …`` block is run here and
compared with what the command prints, so the README cannot drift from the program.

A block is a fenced code block whose first line is ``$ eaoa COMMAND …``; the lines after it are
the expected output (blocks with only the command line show how to call it and are not run).
The commands run in order in one temporary folder (``out/`` of ``eaoa plan --out out/`` is read
by ``eaoa metrics out/eaoa.csv``; ``example-out/`` holds the frame that examples/01 writes).
``EAOA_README_UPDATE=1 pytest tests/test_readme.py`` writes the outputs back into the README.
"""

from __future__ import annotations

import importlib.util
import os
import re
import shlex
from pathlib import Path

import pytest
from typer.testing import CliRunner

from eaoa.cli import common
from eaoa.cli.main import app

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
BLOCK = re.compile(r"^```\n(\$ eaoa [^\n]*)\n(.*?)^```$", re.M | re.S)
#: The commands whose README outputs are generated (the others show calls only).
GENERATED = ("scenarios", "plan", "metrics", "avoid", "reproduce")


def _blocks(text: str) -> list[re.Match]:
    return [m for m in BLOCK.finditer(text) if m.group(1).split()[2] in GENERATED]


def _run(command: str) -> str:
    argv = shlex.split(command)[2:]
    res = CliRunner().invoke(app, argv)
    assert res.exit_code == 0, f"{command}: {res.output}"
    return "\n".join(line.rstrip() for line in res.stdout.splitlines())


def _example_frame(folder: Path) -> None:
    spec = importlib.util.spec_from_file_location("ex01", ROOT / "examples" / "01_frontal_decision.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    module.main(str(folder))


def test_readme_outputs_are_generated(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(common.console, "width", 110)  # as printed into a pipe
    text = README.read_text(encoding="utf-8")
    blocks = _blocks(text)
    assert {b.group(1).split()[2] for b in blocks} == set(GENERATED), "a README sample is missing"
    _example_frame(tmp_path / "example-out")
    capsys.readouterr()
    actual = {b.group(1): _run(b.group(1)) for b in blocks}
    if os.environ.get("EAOA_README_UPDATE"):
        new = BLOCK.sub(
            lambda m: f"```\n{m.group(1)}\n{actual[m.group(1)]}\n```"
            if m.group(1) in actual else m.group(0), text)
        README.write_text(new, encoding="utf-8")
        pytest.skip("README samples rewritten from the commands")
    for b in blocks:
        expected = "\n".join(line.rstrip() for line in b.group(2).rstrip("\n").splitlines())
        assert actual[b.group(1)] == expected, (
            f"README block of `{b.group(1)}` differs from the output; if the change is meant, "
            "rewrite it: EAOA_README_UPDATE=1 pytest tests/test_readme.py")
