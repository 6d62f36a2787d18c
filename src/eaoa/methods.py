"""The names of the methods (SPEC §6 and beyond), without their planners.

`eaoa.planners.registry` holds a planner for each of these names (it refuses to load when one
is missing); the command line reads them here so that naming a method costs no import of the
planning machinery — a mistyped ``--format`` is refused in a second, not after loading the
planners. A method registered beyond these (a user's extension in
``registry.EXTRA_METHODS``) is resolved by the registry itself (`eaoa.pipeline.resolve_methods`).
"""

from __future__ import annotations

from collections.abc import Sequence

__all__ = ["EXTRA_METHOD_NAMES", "METHOD_HELP", "SPEC_METHOD_NAMES", "known_methods"]

#: The methods of SPEC §6, in the order of every table; ``all`` means these.
SPEC_METHOD_NAMES: tuple[str, ...] = ("eaoa", "eaoa-optimal", "basic", "discard", "egcpp", "flyover")

#: Beyond SPEC §6: ``eaoa-energy`` (SPEC §18) and the paper's cell-edge baseline ``basic-edge``.
EXTRA_METHOD_NAMES: tuple[str, ...] = ("eaoa-energy", "basic-edge")

#: Help of the repeatable ``--method`` option.
METHOD_HELP = f"Method (repeatable): {', '.join((*SPEC_METHOD_NAMES, *EXTRA_METHOD_NAMES))}, or 'all'."


def known_methods(methods: Sequence[str] | None) -> list[str] | None:
    """``methods`` with ``all`` expanded and duplicates dropped (none → ``["eaoa"]``) when every
    name is one of these; None when a name is not (the registry decides)."""
    if not methods:
        return ["eaoa"]
    known = (*SPEC_METHOD_NAMES, *EXTRA_METHOD_NAMES)
    out: list[str] = []
    for m in methods:
        for name in (SPEC_METHOD_NAMES if m == "all" else (m,)):
            if name not in known:
                return None
            if name not in out:
                out.append(name)
    return out
