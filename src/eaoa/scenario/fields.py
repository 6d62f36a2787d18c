"""What every model of the scenario schema (`eaoa.scenario.schema`) is built from: the strict
base (`Strict`: known keys only, the closest valid one suggested), the number types, the
defaults read from `eaoa.scenario.types`, and the error at a key path (`key_error`).
"""

from __future__ import annotations

import dataclasses
import difflib
from typing import Annotated, Any

from pydantic import BaseModel, ConfigDict, Field, model_validator
from pydantic_core import PydanticCustomError

__all__ = ["Finite", "NonNeg", "Point2", "Positive", "Strict", "default_of", "key_error", "suggest"]


def default_of(cls: type, name: str) -> Any:
    """The default of field ``name`` of dataclass ``cls`` (types.py is the source of truth)."""
    for f in dataclasses.fields(cls):
        if f.name == name:
            if f.default is not dataclasses.MISSING:
                return f.default
            if f.default_factory is not dataclasses.MISSING:
                return f.default_factory()
    raise KeyError(name)  # pragma: no cover - programming error


def suggest(word: str, choices) -> str:
    """``" (did you mean 'x'?)"`` for the closest of ``choices``, or ``""`` when none is close."""
    close = difflib.get_close_matches(str(word), [str(c) for c in choices], n=1, cutoff=0.6)
    return f" (did you mean {close[0]!r}?)" if close else ""


def key_error(key: str, msg: str) -> PydanticCustomError:
    """An error at ``key`` (dotted, relative to the current model; "" = the model itself)."""
    return PydanticCustomError("eaoa", "{msg}", {"key": key, "msg": msg})


Finite = Annotated[float, Field(allow_inf_nan=False)]
Positive = Annotated[float, Field(gt=0, allow_inf_nan=False)]
NonNeg = Annotated[float, Field(ge=0, allow_inf_nan=False)]
Point2 = Annotated[list[Finite], Field(min_length=2, max_length=2)]


class Strict(BaseModel):
    """Base: strict types, frozen, unknown keys refused with a suggestion."""

    model_config = ConfigDict(extra="forbid", strict=True, frozen=True)

    @model_validator(mode="before")
    @classmethod
    def _known_keys(cls, data: Any) -> Any:
        if isinstance(data, dict):
            fields = {name: f for name, f in cls.model_fields.items()}
            known = set(fields) | {f.alias for f in fields.values() if f.alias}
            for key in data:
                if key not in known:
                    shown = sorted(k for k in known if not k.startswith("_"))
                    raise PydanticCustomError(
                        "eaoa",
                        "{msg}",
                        {
                            "key": str(key),
                            "msg": f"unknown key{suggest(key, shown)}; valid keys: "
                            + ", ".join(shown),
                        },
                    )
        return data
