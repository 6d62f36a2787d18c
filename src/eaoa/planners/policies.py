"""The bypassing methods' walk policies, one instance each (SPEC §6): the registry's planners
(`eaoa.planners.registry`) and the rivals `eaoa-energy`'s safeguard plans
(`eaoa.planners.eaoa_energy`) are these same policies."""

from __future__ import annotations

from types import MappingProxyType

from eaoa.planners.basic import BasicPolicy
from eaoa.planners.basic_edge import BasicEdgePolicy
from eaoa.planners.eaoa import EaoaPolicy
from eaoa.planners.flyover import FlyoverPolicy

__all__ = ["BYPASSING"]

#: method name → its walk policy, for every method that bypasses the obstacles of a run
BYPASSING = MappingProxyType({
    "eaoa": EaoaPolicy("eaoa", "paper"),
    "eaoa-optimal": EaoaPolicy("eaoa-optimal", "optimal"),
    "basic": BasicPolicy(),
    "basic-edge": BasicEdgePolicy(),
    "flyover": FlyoverPolicy(),
})
