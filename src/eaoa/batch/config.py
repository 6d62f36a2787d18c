"""The batch configuration file (SPEC §15): which scenes, which methods, which parameters.

```yaml
name: wide-run                      # optional; default: the file's stem
scenarios: [paper-1, fields/*.yaml] # built-in names, files, globs (relative to this file)
generate:                           # optional generator of real-field-like scenes
  fields: [paper-2, demo, my-field.geojson]
  n: 1000
  seed: 7
  obstacles: {count: [0, 15], kinds: {box: 1, tree: 2}}   # weights; a kind left out: none
methods: [all]                      # default: every method of SPEC §6
energy_models: [linear, zeng]       # optional: every scene under each model
parameters:                         # optional grid: dotted scenario keys -> values (product)
  uav.speed: [4, 8, 12]
  uav.rotation_rate: [10, 30]
# or a list of explicit combinations:  parameters: [{uav.speed: 4, uav.rotation_rate: 10}, ...]
egcpp_node_budget: 20000            # per egcpp search (default 20 000 nodes, ~0.1 s)
bootstrap: {resamples: 2000, seed: 0}
sim:                                # optional: fly each scene closed-loop instead (SPEC §19)
  noise: [0.0, 0.002, 0.005]        # depth noise σ (of σ·d²) levels: a task per level
  unknown: [1, 3]                   # pop-ups drawn on each scene's path (count range)
  moving: [0, 1]                    # movers crossing it (count range)
  camera: 320x240,87,20,15          # WxH,HFOV,RANGE,HZ as eaoa sim --camera (default 640x480)
  map_error: 0.0                    # σ of the map's obstacle positions [m]
```
With ``sim:`` the methods are of the `eaoa` family (a frontal decision to fly online) and every
task is a flight (`eaoa.batch.simtasks`).
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Annotated, Any

from pydantic import Field, ValidationError, field_validator, model_validator

from eaoa.batch.generate import PLACES, GenerateOptions, ObstacleMix
from eaoa.errors import UserInputError
from eaoa.online.run import parse_camera
from eaoa.scenario.document import format_validation_error, read_document
from eaoa.scenario.fields import Strict, suggest

__all__ = ["CONFIG_DIR", "DEFAULT_NODE_BUDGET", "BatchConfig", "builtin_configs", "load_config"]

#: the batch configs shipped with the package (the paper's experiments): ``eaoa batch NAME``
CONFIG_DIR = Path(__file__).resolve().parent / "configs"

#: egcpp's node budget in a batch: its 5 M default (≈ 10 s) would make it 99 % of a run
DEFAULT_NODE_BUDGET = 20_000

PosInt = Annotated[int, Field(gt=0)]
Range = Annotated[list[float], Field(min_length=2, max_length=2)]
Weights = dict[str, Annotated[float, Field(ge=0)]]


def _range(v: list[float]) -> list[float]:
    if v[0] > v[1]:
        raise ValueError(f"[{v[0]}, {v[1]}] is not a range: the first value must not exceed the second")
    return v


class ObstacleMixSpec(Strict):
    count: Annotated[list[Annotated[int, Field(ge=0)]], Field(min_length=2, max_length=2, default_factory=lambda: [0, 15])]
    kinds: Weights | None = None
    heights: Weights | None = None
    places: Weights | None = None

    @field_validator("count")
    @classmethod
    def _count(cls, v):
        return _range(v)

    @model_validator(mode="after")
    def _names(self):
        default = ObstacleMix()
        for key in ("kinds", "heights", "places"):
            given = getattr(self, key)
            valid = list(getattr(default, key)) if key != "places" else list(PLACES)
            for name in given or {}:
                if name not in valid:
                    raise ValueError(f"{key}: unknown {name!r}{suggest(name, valid)}; valid: "
                                     + ", ".join(valid))
            if given is not None and sum(given.values()) <= 0:
                raise ValueError(f"{key}: the weights must not all be 0")
        return self

    def build(self) -> ObstacleMix:
        """The mix; a mapping given replaces the default weights (a name left out weighs 0)."""
        d = ObstacleMix()
        return ObstacleMix(count=(int(self.count[0]), int(self.count[1])),
                           kinds=dict(self.kinds) if self.kinds is not None else d.kinds,
                           heights=dict(self.heights) if self.heights is not None else d.heights,
                           places=dict(self.places) if self.places is not None else d.places)


class GenerateSpec(Strict):
    fields: Annotated[list[str], Field(min_length=1)]
    n: PosInt
    seed: Annotated[int, Field(ge=0)] = 0
    obstacles: ObstacleMixSpec = ObstacleMixSpec()
    scale: Range | None = None
    rotate: bool = True
    altitude: Range | None = None
    clearance: Range | None = None
    ceiling_above: Range | None = None
    cell_width: Range | None = None
    cell_length: Range | None = None

    @field_validator("scale", "altitude", "clearance", "ceiling_above", "cell_width",
                     "cell_length")
    @classmethod
    def _ranges(cls, v):
        if v is not None:
            _range(v)
            if v[0] <= 0:
                raise ValueError("must be positive")
        return v

    def options(self) -> GenerateOptions:
        d = GenerateOptions()
        kw: dict[str, Any] = {"obstacles": self.obstacles.build(), "rotate": self.rotate}
        for key in ("scale", "altitude", "clearance", "ceiling_above", "cell_width",
                    "cell_length"):
            v = getattr(self, key)
            kw[key] = getattr(d, key) if v is None else (float(v[0]), float(v[1]))
        return GenerateOptions(**kw)


class BootstrapSpec(Strict):
    resamples: Annotated[int, Field(ge=100)] = 2000
    seed: Annotated[int, Field(ge=0)] = 0


Count = Annotated[list[Annotated[int, Field(ge=0, le=50)]], Field(min_length=2, max_length=2)]


class SimSpec(Strict):
    noise: Annotated[list[Annotated[float, Field(ge=0, lt=1)]],
                     Field(min_length=1, default_factory=lambda: [0.0])]
    unknown: Annotated[Count, Field(default_factory=lambda: [1, 2])]
    moving: Annotated[Count, Field(default_factory=lambda: [0, 0])]
    camera: str | None = None
    map_error: Annotated[float, Field(ge=0, le=100)] = 0.0

    @field_validator("unknown", "moving")
    @classmethod
    def _counts(cls, v):
        return _range(v)

    @field_validator("camera")
    @classmethod
    def _camera(cls, v):
        if v is not None:
            try:
                parse_camera(v)
            except UserInputError as err:
                raise ValueError(str(err).removeprefix("--camera: ")) from None
        return v


class BatchConfig(Strict):
    name: str | None = None
    scenarios: list[str] = Field(default_factory=list)
    generate: GenerateSpec | None = None
    methods: Annotated[list[str], Field(min_length=1, default_factory=lambda: ["all"])]
    energy_models: list[str] | None = None
    parameters: dict[str, list[Any]] | list[dict[str, Any]] | None = None
    egcpp_node_budget: PosInt = DEFAULT_NODE_BUDGET
    bootstrap: BootstrapSpec = BootstrapSpec()
    sim: SimSpec | None = None
    #: the folder relative names resolve against (the config file's); not a key of the file
    base_dir: str = Field(default=".", exclude=True)

    @model_validator(mode="after")
    def _something(self):
        if not self.scenarios and self.generate is None:
            raise ValueError("give 'scenarios', 'generate' or both: there is nothing to run")
        if isinstance(self.parameters, dict):
            for key, values in self.parameters.items():
                if not values:
                    raise ValueError(f"parameters.{key}: give at least one value")
        return self


def builtin_configs() -> list[str]:
    """Names of the shipped batch configs (``figure-19``, ``figure-23``, …)."""
    return sorted(p.stem for p in CONFIG_DIR.glob("*.yaml"))


def load_config(path: str | os.PathLike) -> BatchConfig:
    """Read and validate a batch config (a file, or a shipped config's name); `UserInputError`
    with one line naming the key."""
    p = Path(path)
    if not p.is_file() and str(path) in builtin_configs():
        p = CONFIG_DIR / f"{path}.yaml"
    if not p.is_file():
        names = builtin_configs()
        raise UserInputError(f"{p}: no such batch config file{suggest(str(path), names)}; "
                             f"shipped configs: {', '.join(names)}")
    doc = read_document(p)
    try:
        cfg = BatchConfig.model_validate({**doc, "base_dir": str(p.resolve().parent)})
    except ValidationError as err:
        raise UserInputError(f"{p}: {format_validation_error(err)}") from None
    except ValueError as err:
        raise UserInputError(f"{p}: {err}") from None
    if cfg.name is None:
        cfg = cfg.model_copy(update={"name": p.stem})
    return cfg
