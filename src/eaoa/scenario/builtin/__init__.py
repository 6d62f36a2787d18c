"""Built-in scenarios: every ``*.yaml`` file of this folder is one, named by its stem.

Data files they reference (``area: {file: data/...}``) live in ``data/`` and resolve relative to
this folder, like any scenario file's relative paths.
"""

from __future__ import annotations

from pathlib import Path

from eaoa.errors import ScenarioError
from eaoa.scenario.schema import suggest

__all__ = ["BUILTIN_DIR", "builtin_descriptions", "builtin_names", "builtin_path"]

#: The folder of the built-in scenario files.
BUILTIN_DIR: Path = Path(__file__).resolve().parent


def builtin_names() -> list[str]:
    """Names of the built-in scenarios (file stems), sorted."""
    return sorted(p.stem for p in BUILTIN_DIR.glob("*.yaml") if p.is_file())


def builtin_path(name: str) -> Path:
    """The file of built-in scenario ``name``; ScenarioError naming the choices if unknown."""
    names = builtin_names()
    if name not in names:
        raise ScenarioError(
            f"{name}: not a built-in scenario{suggest(name, names)}; valid: "
            + (", ".join(names) or "(none)")
        )
    return BUILTIN_DIR / f"{name}.yaml"


def builtin_descriptions() -> dict[str, str]:
    """``{name: one-line description}`` read from each file's ``description`` key.

    The files are only parsed here, not validated (``load_scenario`` does that); an unreadable
    file is listed with the reason instead of its description.
    """
    import yaml

    out: dict[str, str] = {}
    for name in builtin_names():
        try:
            doc = yaml.safe_load((BUILTIN_DIR / f"{name}.yaml").read_text(encoding="utf-8"))
        except (OSError, yaml.YAMLError) as e:
            out[name] = f"(unreadable: {type(e).__name__})"
            continue
        text = doc.get("description", "") if isinstance(doc, dict) else ""
        out[name] = " ".join(str(text or "").split())
    return out
