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
