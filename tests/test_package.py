"""The package's public entry points and its version."""

from __future__ import annotations

import importlib.metadata

import pytest

import eaoa


def test_every_listed_name_resolves():
    for name in eaoa.__all__:
        assert getattr(eaoa, name) is not None


def test_unknown_attribute_is_an_attribute_error():
    with pytest.raises(AttributeError):
        eaoa.no_such_thing  # noqa: B018


def test_version_matches_the_distribution():
    assert eaoa.__version__ == importlib.metadata.version("eaoa")


def test_user_errors_are_value_errors():
    assert issubclass(eaoa.ScenarioError, eaoa.UserInputError)
    assert issubclass(eaoa.UserInputError, ValueError)
    assert not issubclass(eaoa.InfeasibleError, eaoa.UserInputError)


def test_method_help_names_every_method():
    from eaoa.cli.options import METHOD_HELP
    from eaoa.planners.registry import EXTRA_METHODS, PLANNERS

    for name in [*PLANNERS, *EXTRA_METHODS]:
        assert name in METHOD_HELP.replace(",", " ").replace(".", " ").split()


def test_naming_a_method_loads_no_planner(tmp_path):
    """The --method callback reads `eaoa.methods`: an option refused after it (here an --out
    inside a file) is one line, exit 2, without the planners loaded; an unknown method name is
    still refused by the registry, with its choices."""
    import subprocess
    import sys

    probe = ("import sys\nfrom eaoa.cli.main import main\ntry:\n    main(sys.argv[1:])\n"
             "except SystemExit as e:\n    print(e.code, 'eaoa.planners' in sys.modules)\n")
    (tmp_path / "file").write_text("x")
    out = subprocess.run([sys.executable, "-c", probe, "plan", "demo", "--method", "basic",
                          "--method", "all", "--out", str(tmp_path / "file" / "sub")],
                         capture_output=True, text=True)
    assert out.stdout.split() == ["2", "False"], out.stdout + out.stderr
    assert out.stderr.count("\n") == 1 and "--out" in out.stderr
    bad = subprocess.run([sys.executable, "-c", probe, "plan", "demo", "--method", "eaoa-fast"],
                         capture_output=True, text=True)
    assert bad.stdout.split()[0] == "2" and "unknown method 'eaoa-fast'" in bad.stderr


def test_the_method_names_are_the_registrys():
    from eaoa.methods import EXTRA_METHOD_NAMES, SPEC_METHOD_NAMES
    from eaoa.planners.registry import ALL_METHODS, EXTRA_METHODS

    assert ALL_METHODS == SPEC_METHOD_NAMES
    assert set(EXTRA_METHODS) == set(EXTRA_METHOD_NAMES)
