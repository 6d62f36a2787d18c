"""What every stage of one planning job shares, built once (`PlanContext`).

`eaoa.pipeline.compare` builds it from the scenario and hands it to phase 1 (its energy model),
to every method (`Planner.plan(ctx, coverage)`) and to the metrics (its energy model and scene):
nothing below reaches for a module-level cache or re-reads the scenario's free-form keys.
"""

from __future__ import annotations

from collections.abc import Callable, Hashable, Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

from eaoa.energy import EnergyModel
from eaoa.rules import PathChecker, scenario_checker
from eaoa.scenario.types import Scenario
from eaoa.scene.index import Scene

__all__ = ["METHOD_OPTIONS", "PlanContext", "Progress"]

#: ``progress(task, done, total)``: e.g. ("methods", 2, 6) or ("egcpp", nodes, budget).
Progress = Callable[[str, int, int], None]

#: The method options a scenario may set among its free keys (``extra``), with what they mean.
METHOD_OPTIONS: Mapping[str, str] = MappingProxyType({
    "egcpp_node_budget": "search nodes the egcpp search may expand (SPEC §6, §15)",
})


@dataclass(frozen=True, eq=False)
class PlanContext:
    """The scenario and what is derived from it once for all methods.

    Attributes
    ----------
    scenario : the scenario
    scene : its obstacles, indexed (`eaoa.scene.index.Scene`)
    energy : its energy model (``scenario.energy``)
    checker : the SPEC §8 checker of new segments (clearance, no-fly zones, altitude band, and
        the fence of SPEC §14: the area plus half a cell; `PathChecker.unfenced` without it)
    options : method options (`METHOD_OPTIONS`): the scenario's, overridden by the caller's
    progress : where long searches report (None: silent)
    """

    scenario: Scenario
    scene: Scene
    energy: EnergyModel
    checker: PathChecker
    options: Mapping[str, Any] = field(default_factory=dict)
    progress: Progress | None = None
    #: what one stage computed for another of the same job (`memo`); a context built anew or
    #: `replace`d (other options) starts empty
    _memo: dict = field(default_factory=dict, init=False, repr=False)

    @classmethod
    def build(
        cls,
        scenario: Scenario,
        *,
        options: Mapping[str, Any] | None = None,
        progress: Progress | None = None,
    ) -> PlanContext:
        """The context of ``scenario``; ``options`` override the scenario's method options."""
        scene = Scene(scenario.obstacles)
        checker = scenario_checker(scenario, scene)
        merged = {k: scenario.extra[k] for k in METHOD_OPTIONS if k in scenario.extra}
        merged.update(options or {})
        return cls(
            scenario=scenario,
            scene=scene,
            energy=scenario.energy_model,
            checker=checker,
            options=MappingProxyType(merged),
            progress=progress,
        )

    def memo(self, key: Hashable, owners: tuple, compute: Callable[[], Any]) -> Any:
        """``compute()``, once per context for ``key`` (a value: e.g. a run's `Run.key`) over
        the objects ``owners`` (looked up by identity and held, so a new object at a reused
        ``id`` is not mistaken for one of them): a method's walk, which `eaoa-energy`'s
        safeguard needs as the method itself does; a run's corridor and `basic`'s sides, the
        same for every method that meets the run."""
        slot = (key, *map(id, owners))
        hit = self._memo.get(slot)
        if hit is not None and all(a is b for a, b in zip(hit[0], owners, strict=True)):
            return hit[1]
        value = compute()
        self._memo[slot] = (owners, value)
        return value

    def option(self, key: str, default: Any = None) -> Any:
        """A method option (`METHOD_OPTIONS`), or ``default`` when not set."""
        return self.options.get(key, default)

    def report(self, task: str) -> Callable[[int, int], None] | None:
        """``progress(done, total)`` for one task, or None when nobody listens."""
        if self.progress is None:
            return None
        progress = self.progress
        return lambda done, total: progress(task, done, total)
