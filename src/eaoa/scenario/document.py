"""Reading a scenario or batch file into a mapping, and pydantic's validation errors as one line
naming the key path (SPEC §9, §14): the first stage of `eaoa.scenario.load`, also used by the
batch configuration (`eaoa.batch.config`) and tasks."""

from __future__ import annotations

import json
from collections.abc import Iterable
from pathlib import Path
from typing import Any

import yaml
from pydantic import ValidationError

from eaoa.errors import ScenarioError
from eaoa.safeio import not_text, yaml_compose_checked
from eaoa.scenario import schema as S

__all__ = ["format_validation_error", "read_document"]


# --------------------------------------------------------------------------- reading the file


class _UniqueKeyLoader(yaml.SafeLoader):
    """SafeLoader that refuses duplicate keys (the later one would silently win)."""


def _mapping(loader: _UniqueKeyLoader, node: yaml.MappingNode, deep: bool = False) -> dict:
    loader.flatten_mapping(node)
    out: dict = {}
    for key_node, value_node in node.value:
        key = loader.construct_object(key_node, deep=deep)
        if key in out:
            raise yaml.constructor.ConstructorError(
                None, None, f"duplicate key {key!r}", key_node.start_mark
            )
        out[key] = loader.construct_object(value_node, deep=deep)
    return out


_UniqueKeyLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _mapping)


def read_document(path: Path) -> dict[str, Any]:
    """The top-level mapping of a YAML or JSON file (JSON by the ``.json`` suffix)."""
    if not path.exists():
        raise ScenarioError(f"{path}: no such file")
    if path.is_dir():
        raise ScenarioError(f"{path}: is a directory, not a scenario file")
    try:
        text = path.read_text(encoding="utf-8-sig")
    except UnicodeDecodeError as e:
        what = "a JSON file" if path.suffix.lower() == ".json" else "a YAML/JSON file"
        raise ScenarioError(f"{path}: {not_text(path, what)} ({e.reason} at byte {e.start})") from e
    except OSError as e:
        raise ScenarioError(f"{path}: cannot read ({e.strerror})") from e
    if not text.strip():
        raise ScenarioError(f"{path}: empty file")
    if path.suffix.lower() == ".json":
        try:
            doc = json.loads(text)
        except json.JSONDecodeError as e:
            raise ScenarioError(
                f"{path}: JSON syntax error at line {e.lineno}, column {e.colno}: {e.msg}"
            ) from e
    else:
        try:
            doc = yaml_compose_checked(text, _UniqueKeyLoader, str(path))
        except yaml.YAMLError as e:
            mark = getattr(e, "problem_mark", None) or getattr(e, "context_mark", None)
            where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
            problem = getattr(e, "problem", None) or str(e).splitlines()[0]
            kind = "YAML error" if problem.startswith("duplicate key") else "YAML syntax error"
            raise ScenarioError(f"{path}: {kind}{where}: {problem}") from e
    if doc is None:
        raise ScenarioError(f"{path}: empty file (no content besides comments)")
    if not isinstance(doc, dict):
        raise ScenarioError(
            f"{path}: the top level must be a mapping of keys (name, area, uav...), "
            f"got {type(doc).__name__}"
        )
    return doc


# --------------------------------------------------------------------------- error formatting


def _key_path(parts: Iterable[Any]) -> str:
    """Dotted key path from a pydantic loc: ``uav.speed``, ``obstacles[2].top``.

    Union branch tags are dropped: our own ``<...>`` tags, and the obstacle ``type`` tag that
    pydantic inserts after a list index.
    """
    out = ""
    prev: Any = None
    for p in parts:
        skip = isinstance(p, str) and (
            p.startswith("<") or (p in S.OBSTACLE_KINDS and isinstance(prev, int))
        )
        prev = p
        if skip:
            continue
        if isinstance(p, int):
            out += f"[{p}]"
        elif isinstance(p, str) and p.isdigit():
            out += f"[{p}]"
        elif p != "":
            out += f".{p}" if out else str(p)
    return out or "(top level)"


def _show(value: Any) -> str:
    text = repr(value)
    return text if len(text) <= 40 else text[:37] + "..."


def _missing_keys(errors: list[dict], parent: tuple) -> list[str]:
    """The required keys missing directly under the pydantic loc ``parent``."""
    return [
        str(e["loc"][-1])
        for e in errors
        if e["type"] == "missing" and tuple(e["loc"][:-1]) == parent
    ]


def format_validation_error(err: ValidationError, prefix: Iterable[Any] = ()) -> str:
    """One line ``"<key path>: <problem>"`` from the first error of a pydantic ValidationError.

    Every required key missing from the same mapping is named at once: ``"obstacles[0] (tree):
    required keys are missing: x, y"``, or after the first problem of that mapping (``"...;
    also missing: top"``).
    """
    errors = err.errors(include_url=False)
    first = errors[0]
    parent = tuple(first["loc"][:-1])
    missing = _missing_keys(errors, parent)
    if first["type"] == "missing" and len(missing) > 1:
        kind = parent[-1] if parent and str(parent[-1]) in S.OBSTACLE_KINDS else None
        where = _key_path([*prefix, *parent]) + (f" ({kind})" if kind else "")
        return f"{where}: required keys are missing: {', '.join(missing)}"
    line = _format_one(first, prefix)
    if first["type"] != "missing" and missing:
        line += f"; also missing: {', '.join(missing)}"
    return line


def _format_one(first: dict, prefix: Iterable[Any]) -> str:
    loc = [*prefix, *first["loc"]]
    ctx = first.get("ctx") or {}
    if first["type"] == "eaoa":
        if ctx.get("key"):
            loc += ctx["key"].split(".")
        return f"{_key_path(loc)}: {ctx['msg']}"
    msg = first["msg"]
    if msg.startswith("Value error, "):
        msg = msg[len("Value error, ") :]
    if first["type"] == "missing":
        msg = "required key is missing"
    elif first["type"] == "extra_forbidden":
        msg = "unknown key"
    elif first["type"] in ("model_type", "model_attributes_type", "dict_type"):
        msg = f"must be a mapping of keys, got {type(first.get('input')).__name__}"
    elif first["type"] in ("union_tag_invalid", "union_tag_not_found"):
        item = first.get("input") if isinstance(first.get("input"), dict) else {}
        if "type" not in item and "source" in item:
            loc.append("source")
            got = item["source"]
            hint = S.suggest(got, S.OBSTACLE_SOURCES) if isinstance(got, str) else ""
            msg = (
                f"{_show(got)} is not a valid obstacle source{hint}; valid: "
                + (", ".join(S.OBSTACLE_SOURCES) or "none in this version")
            )
        else:
            loc.append("type")
            got = item.get("type")
            hint = S.suggest(got, S.OBSTACLE_TYPES) if isinstance(got, str) else ""
            msg = (
                (
                    f"{_show(got)} is not a valid obstacle type{hint}; valid: "
                    + ", ".join(S.OBSTACLE_TYPES)
                )
                if got is not None
                else ("missing 'type'; valid: " + ", ".join(S.OBSTACLE_TYPES))
            )
    elif "input" in first and not isinstance(first["input"], dict | list):
        msg = f"{msg} (got {_show(first['input'])})"
    elif isinstance(first.get("input"), dict | list):
        msg = f"{msg} (got a {type(first['input']).__name__})"
    return f"{_key_path(loc)}: {msg}"
