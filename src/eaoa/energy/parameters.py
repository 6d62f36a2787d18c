"""Parameter tables of the energy models: every value with its unit and its source (SPEC §7).

Like pvlib's ``TEMPERATURE_MODEL_PARAMETERS``: one documented, module-level table per model
family, keyed by parameter set; the models take these as their defaults and a scenario's
``energy`` block overrides them key by key.

>>> PAPER_LINEAR["lambda"], PAPER_LINEAR["gamma"]
(0.1164, 0.0173)
"""

from __future__ import annotations

from collections.abc import Mapping
from types import MappingProxyType

__all__ = ["DIFRANCO_IRIS_PLUS", "ENERGY_MODEL_PARAMETERS", "PAPER_LINEAR", "ZENG_2019"]

#: The paper's linear model, Eq. 12 as its Tables 1–2 use it (E = λ·T + γ·ΣΦ):
#: ``lambda`` λ, energy per metre flown [kJ/m]; ``gamma`` γ, energy per degree turned [kJ/deg].
#: Source: the paper, §4.1 below Eq. 12 ("we assume that λ = 0.1164 kJ/m and γ = 0.0173
#: kJ/degree"; averages of measured consumption, its ref. [35]); with v = 8 m/s and
#: ω = 30 deg/s they reproduce its tables within 0.002 kJ (SPEC §7).
PAPER_LINEAR: Mapping[str, float] = MappingProxyType({"lambda": 0.1164, "gamma": 0.0173})

#: Rotary-wing propulsion power of Zeng, Xu & Zhang, "Energy minimization for wireless
#: communication with rotary-wing UAV", IEEE Trans. Wireless Commun. 18(4), 2019, Table I
#: (SPEC §7 defaults; hover power 168.5 W): ``W`` weight [N], ``rho`` air density [kg/m³],
#: ``R`` rotor radius [m], ``A`` rotor disc area [m²], ``Omega`` blade angular velocity [rad/s],
#: ``U_tip`` tip speed [m/s], ``s`` rotor solidity [-], ``d0`` fuselage drag ratio [-],
#: ``k`` induced power correction [-], ``delta`` profile drag coefficient [-].
ZENG_2019: Mapping[str, float] = MappingProxyType({
    "W": 20.0, "rho": 1.225, "R": 0.4, "A": 0.503, "Omega": 300.0, "U_tip": 120.0,
    "s": 0.05, "d0": 0.6, "k": 0.1, "delta": 0.012,
})

#: The measured 3DR Iris+-class model of Di Franco & Buttazzo, "Energy-aware coverage path
#: planning of UAVs", ICARSC 2015 (SPEC §7): cruise power P(v) = c4·v⁴ + c3·v³ + c2·v² + c1·v
#: + c0 [W] (v in m/s), ``rotation_j_per_deg`` [J/deg], ``climb_power`` [W] at ``climb_speed``
#: [m/s], ``descent_power`` [W] at ``descent_speed`` [m/s].
DIFRANCO_IRIS_PLUS: Mapping[str, float] = MappingProxyType({
    "c4": 0.003684, "c3": 0.02254, "c2": -0.6962, "c1": 0.3298, "c0": 221.3,
    "rotation_j_per_deg": 6.117, "climb_power": 249.0, "climb_speed": 2.09,
    "descent_power": 212.5, "descent_speed": 1.28,
})

#: model name → parameter set name → parameters (the first set is the model's default).
ENERGY_MODEL_PARAMETERS: Mapping[str, Mapping[str, Mapping[str, float]]] = MappingProxyType({
    "linear": MappingProxyType({"paper": PAPER_LINEAR}),
    "zeng": MappingProxyType({"zeng2019": ZENG_2019}),
    "difranco": MappingProxyType({"iris-plus": DIFRANCO_IRIS_PLUS}),
})
