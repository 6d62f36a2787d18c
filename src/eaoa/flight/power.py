"""Electrical power of a multirotor in flight: momentum theory plus profile, drag, climb and
acceleration terms (SPEC §13).

For total mass m = mass + payload [kg], horizontal speed V, horizontal acceleration a_h,
vertical speed vz and vertical acceleration a_z, the rotors carry the thrust

    T = m·√((g + a_z)² + a_h²)                                           [N]

and the battery delivers

    P = κ·T·v_i(V)                          induced (momentum theory; Glauert in forward flight)
      + P0·(1 + 3V²/U_tip²)                  blade profile
      + ½·ρ·CdS·V³                           parasitic drag
      + m·g·vz⁺/η_c − k_d·m·g·vz⁻            climb / descent
      + k_a·m·max(a_h·V + a_z·vz, 0)         kinetic energy rate
      + P_av                                 avionics                                  [W]

with the hover induced velocity v_h = √(T/(2ρA)) and v_i(V) = v_h·√(√(1 + V⁴/(4v_h⁴)) − V²/(2v_h²))
(the form of Zeng, Xu & Zhang 2019). In hover T = m·g and the induced term is
κ·(m·g)^1.5/√(2ρA): a heavier vehicle draws more through the physics, not through a fitted offset.

Every term is linear in one parameter given the motion, so `power_features` returns the matrix F
with P = F·θ (θ = `THETA` of the vehicle); calibration fits θ by least squares.
"""

from __future__ import annotations

import numpy as np

from eaoa.flight.vehicle import Vehicle

__all__ = ["THETA", "G", "hover_power_w", "power_features", "power_w", "theta"]

G = 9.80665  #: standard gravity [m/s²]

#: the power parameters, in the column order of `power_features`
THETA: tuple[str, ...] = (
    "induced_factor", "profile_power", "drag_area", "climb_efficiency", "descent_factor",
    "accel_factor", "avionics_power",
)


def theta(v: Vehicle) -> np.ndarray:
    """The vehicle's power parameters as the vector θ of `power_features` (climb as 1/η_c)."""
    out = np.array([getattr(v, k) for k in THETA], dtype=float)
    out[3] = 1.0 / v.climb_efficiency
    out[4] = -v.descent_factor
    return out


def power_features(v: Vehicle, payload_kg: float, speed_h, accel_h, speed_z, accel_z=0.0) -> np.ndarray:
    """F with P = F·θ [W] (array-like inputs broadcast; result shape (..., 7)).

    speed_h [m/s] ≥ 0, accel_h [m/s²] (signed along the motion), speed_z [m/s] (up > 0),
    accel_z [m/s²] (up > 0).
    """
    vh = np.asarray(speed_h, dtype=float)
    ah = np.asarray(accel_h, dtype=float)
    vz = np.asarray(speed_z, dtype=float)
    az = np.asarray(accel_z, dtype=float)
    vh, ah, vz, az = np.broadcast_arrays(vh, ah, vz, az)
    m = v.mass + payload_kg
    thrust = m * np.sqrt((G + az) ** 2 + ah**2)
    v_hover = np.sqrt(thrust / (2.0 * v.air_density * v.rotor_area))
    r = vh**2 / (2.0 * v_hover**2)
    vi = v_hover * np.sqrt(np.maximum(np.sqrt(1.0 + r**2) - r, 0.0))
    out = np.empty((*vh.shape, len(THETA)))
    out[..., 0] = thrust * vi
    out[..., 1] = 1.0 + 3.0 * vh**2 / v.tip_speed**2
    out[..., 2] = 0.5 * v.air_density * vh**3
    out[..., 3] = m * G * np.maximum(vz, 0.0)
    out[..., 4] = m * G * np.maximum(-vz, 0.0)
    out[..., 5] = m * np.maximum(ah * vh + az * vz, 0.0)
    out[..., 6] = 1.0
    return out


def power_w(v: Vehicle, payload_kg: float, speed_h, accel_h, speed_z, accel_z=0.0) -> np.ndarray:
    """Electrical power drawn from the battery [W] (= `power_features`·θ), never below the
    avionics draw."""
    vh = np.asarray(speed_h, dtype=float)
    ah = np.asarray(accel_h, dtype=float)
    vz = np.asarray(speed_z, dtype=float)
    az = np.asarray(accel_z, dtype=float)
    m = v.mass + payload_kg
    thrust = m * np.sqrt((G + az) ** 2 + ah**2)
    vh2 = vh * vh
    v_hover2 = thrust / (2.0 * v.air_density * v.rotor_area)
    r = vh2 / (2.0 * v_hover2)
    vi = np.sqrt(v_hover2 * np.maximum(np.sqrt(1.0 + r * r) - r, 0.0))
    mg = m * G
    p = (v.induced_factor * thrust * vi
         + v.profile_power * (1.0 + 3.0 * vh2 / v.tip_speed**2)
         + (0.5 * v.air_density * v.drag_area) * vh2 * vh
         + (mg / v.climb_efficiency) * np.maximum(vz, 0.0)
         - (v.descent_factor * mg) * np.maximum(-vz, 0.0)
         + (v.accel_factor * m) * np.maximum(ah * vh + az * vz, 0.0)
         + v.avionics_power)
    return np.maximum(p, v.avionics_power)


def hover_power_w(v: Vehicle, payload_kg: float = 0.0) -> float:
    """Power in hover [W] = κ·(m·g)^1.5/√(2ρA) + P0 + P_av."""
    return float(power_w(v, payload_kg, 0.0, 0.0, 0.0))
