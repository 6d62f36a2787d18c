"""Electrical power of a multirotor in flight: momentum theory plus profile, drag, climb and
acceleration terms (SPEC §13).

For total mass m = mass + payload [kg], horizontal speed V, horizontal acceleration a_h,
vertical speed vz and vertical acceleration a_z, the rotors carry the thrust

    T = m·√((g + a_z)² + a_h²)                                           [N]

and the battery delivers

    P = κ·T·(v_i(Va, 0) + β·(v_h − v_i(Va, 0)))  induced (momentum theory; Glauert in forward flight)
      + P0·(1 + 3Va²/U_tip²)                 blade profile
      + ½·ρ·CdS·Va³                          parasitic drag
      + T·(vz + v_i(Va, vz) − v_i(Va, 0))/η_c   climb (vz > 0)
      − k_d·m·g·vz⁻                          descent
      + k_a·m·max(a_h·V + a_z·vz, 0)         kinetic energy rate
      + P_av                                 avionics                                  [W]

with Va the horizontal air speed (= the ground speed V in calm air; `air_h` otherwise: see
`air_speed`), the hover induced velocity v_h = √(T/(2ρA)) and the induced velocity v_i(Va, vz)
of momentum theory, v_i = v_h²/√(Va² + (vz + v_i)²); at vz = 0 it is
v_i(Va, 0) = v_h·√(√(1 + Va⁴/(4v_h⁴)) − Va²/(2v_h²)) (the form of Zeng, Xu & Zhang 2019). In
hover T = m·g and the induced term is κ·(m·g)^1.5/√(2ρA): a heavier vehicle draws more through
the physics, not through a fitted offset. β (`wake_share`, in [0, 1)) is the share of the
induced power that forward flight does not relieve: on a quadrotor the rear rotors fly in the
front rotors' wake, so its power falls far less with air speed than one isolated rotor's (the
M100 logs: 485 W in hover, 440–470 W at every ground speed from 4 to 12 m/s); β = 0 is the
isolated rotor.

The climb term is the rise of the ideal rotor power T·(vz + v_i) of momentum theory: in a slow
vertical climb the induced velocity falls, so a climb costs about T·vz/2 more than hover, not
m·g·vz; in fast forward flight (Va ≫ v_h) it tends to T·vz. η_c (strictly inside (0, 1)) is the
drive train's efficiency on that rise. The M100 logs measure a climb at 3 m/s at +80 W over
hover, 0.7·m·g·vz: the old term m·g·vz/η_c needed η_c ≥ 1 to fit it.

Every term is linear in one parameter given the motion, so `power_features` returns the matrix F
with P = F·θ (θ = `THETA` of the vehicle); calibration fits θ by least squares.
"""

from __future__ import annotations

import numpy as np

from eaoa.flight.vehicle import Vehicle

__all__ = ["THETA", "G", "air_speed", "hover_power_w", "power_features", "power_w", "theta"]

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


def air_speed(speed_h, heading_e, heading_n, wind) -> np.ndarray:
    """Horizontal air speed [m/s] of a vehicle at ground speed `speed_h` [m/s] along the unit
    heading (`heading_e`, `heading_n`) in the wind `wind` = (east, north) [m/s], the velocity
    of the air mass (where it blows to): |V·u − W|."""
    ve = np.asarray(speed_h, dtype=float) * heading_e - wind[0]
    vn = np.asarray(speed_h, dtype=float) * heading_n - wind[1]
    return np.hypot(ve, vn)


def _induced(v_hover2: np.ndarray, va2: np.ndarray) -> np.ndarray:
    """v_i(Va, 0) [m/s] from v_h² and Va²."""
    r = va2 / (2.0 * v_hover2)
    return np.sqrt(v_hover2 * np.maximum(np.sqrt(1.0 + r * r) - r, 0.0))


def _climb_rise(v_hover2: np.ndarray, va2: np.ndarray, vz: np.ndarray, vi0: np.ndarray) -> np.ndarray:
    """vz + v_i(Va, vz) − v_i(Va, 0) for vz > 0, else 0 [m/s]: momentum theory's
    x²·(Va² + (vz + x)²) = v_h⁴, by Newton's method from x = v_i(Va, 0) (above the root; the
    left side is increasing and convex there, so the steps fall monotonically onto it)."""
    up = vz > 0.0
    out = np.zeros(np.shape(vz))
    if not np.any(up):
        return out
    vh2, va2u, vzu, vi = v_hover2[up], va2[up], vz[up], vi0[up]  # only the climbing samples
    x = vi
    vh4 = vh2 * vh2
    for _ in range(6):
        s = va2u + (vzu + x) ** 2
        g = x * x * s - vh4
        dg = 2.0 * x * s + 2.0 * x * x * (vzu + x)
        x = np.maximum(x - g / np.maximum(dg, 1e-12), 0.0)
    out[up] = vzu + x - vi
    return out


def _motion(v: Vehicle, payload_kg: float, speed_h, accel_h, speed_z, accel_z, air_h):
    vh = np.asarray(speed_h, dtype=float)
    ah = np.asarray(accel_h, dtype=float)
    vz = np.asarray(speed_z, dtype=float)
    az = np.asarray(accel_z, dtype=float)
    va = vh if air_h is None else np.asarray(air_h, dtype=float)
    vh, ah, vz, az, va = np.broadcast_arrays(vh, ah, vz, az, va)
    m = v.mass + payload_kg
    thrust = m * np.sqrt((G + az) ** 2 + ah**2)
    v_hover2 = thrust / (2.0 * v.air_density * v.rotor_area)
    va2 = va * va
    vi0 = _induced(v_hover2, va2)
    rise = _climb_rise(v_hover2, va2, vz, vi0)
    ind = vi0 + v.wake_share * (np.sqrt(v_hover2) - vi0) if v.wake_share else vi0
    return m, vh, ah, vz, az, va, va2, thrust, ind, rise


def power_features(v: Vehicle, payload_kg: float, speed_h, accel_h, speed_z, accel_z=0.0,
                   air_h=None) -> np.ndarray:
    """F with P = F·θ [W] (array-like inputs broadcast; result shape (..., 7)).

    speed_h [m/s] ≥ 0 (ground), accel_h [m/s²] (signed along the motion), speed_z [m/s]
    (up > 0), accel_z [m/s²] (up > 0), air_h [m/s] the horizontal air speed (None: calm air,
    = speed_h).
    """
    m, vh, ah, vz, az, va, va2, thrust, ind, rise = _motion(v, payload_kg, speed_h, accel_h,
                                                            speed_z, accel_z, air_h)
    out = np.empty((*vh.shape, len(THETA)))
    out[..., 0] = thrust * ind
    out[..., 1] = 1.0 + 3.0 * va2 / v.tip_speed**2
    out[..., 2] = 0.5 * v.air_density * va2 * va
    out[..., 3] = thrust * rise
    out[..., 4] = m * G * np.maximum(-vz, 0.0)
    out[..., 5] = m * np.maximum(ah * vh + az * vz, 0.0)
    out[..., 6] = 1.0
    return out


def power_w(v: Vehicle, payload_kg: float, speed_h, accel_h, speed_z, accel_z=0.0,
            air_h=None) -> np.ndarray:
    """Electrical power drawn from the battery [W] (= `power_features`·θ), never below the
    avionics draw."""
    m, vh, ah, vz, az, va, va2, thrust, ind, rise = _motion(v, payload_kg, speed_h, accel_h,
                                                            speed_z, accel_z, air_h)
    p = (v.induced_factor * thrust * ind
         + v.profile_power * (1.0 + 3.0 * va2 / v.tip_speed**2)
         + (0.5 * v.air_density * v.drag_area) * va2 * va
         + (thrust / v.climb_efficiency) * rise
         - (v.descent_factor * m * G) * np.maximum(-vz, 0.0)
         + (v.accel_factor * m) * np.maximum(ah * vh + az * vz, 0.0)
         + v.avionics_power)
    return np.maximum(p, v.avionics_power)


def hover_power_w(v: Vehicle, payload_kg: float = 0.0) -> float:
    """Power in hover [W] = κ·(m·g)^1.5/√(2ρA) + P0 + P_av."""
    return float(power_w(v, payload_kg, 0.0, 0.0, 0.0))
