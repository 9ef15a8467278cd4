"""flightdyn's 6-DOF flying a JSBSim aircraft: the XML aerodynamics as an aero model.

:class:`TableAero` evaluates the functions of an aircraft's ``<aerodynamics>`` (read by
:mod:`flightdyn.jsbsim.aero_tables`) in JSBSim's own units, from the properties JSBSim would
compute from the state (:data:`STATE_PROPERTIES`), and returns body-axis loads in SI for
:class:`flightdyn.eom.model.NonlinearAircraft`:

* forces: the axis sums in wind axes F_w = (-D, Y, -L) rotated to body axes by
  T_wb = [[ca cb, -ca sb, -sa], [sb, cb, 0], [sa cb, -sa sb, ca]] (alpha, beta;
  FGAerodynamics::Run with FGAuxiliary's Tw2b), or body X/Y/Z, or (-AXIAL, SIDE, -NORMAL);
* moments: ROLL/PITCH/YAW (body axes, about AERORP) plus r x F with r the body-axis
  vector from the cg to AERORP (FGAerodynamics::Run, "vDXYZcg");
* ``aero/cl-squared`` is the square of the lift coefficient L / (qbar S) of the same
  evaluation (JSBSim takes it from the previous time step: equal in a trim);
* ``aero/alphadot-rad_sec``: the terms in alpha' are taken as linear (products, as in the
  bundled files; a table, power or trigonometric function of alpha' is refused) and go into
  the acceleration matrix K with alpha' = (u w' - w u') / (u^2 + w^2) (the same expansion
  as :class:`flightdyn.eom.aero.CoefficientAeroModel`); the drag through cl-squared keeps
  the alpha'-free lift.

The pilot's controls are surface positions, as simply as stated (:data:`CONTROL_PROPERTIES`):
eta [rad] is ``fcs/elevator-pos-rad``, xi [rad] the aileron position (left aileron, minus
right, and JSBSim's ``fcs/aileron-pos-rad`` / c172x's ``fcs/effective-aileron-pos`` all
equal xi), zeta [rad] ``fcs/rudder-pos-rad``. JSBSim's FCS components (actuators, the
f16's fly-by-wire laws, the B747's yaw damper, trim tabs) are **not** modelled: every other
property the aerodynamics reads (flaps, gear, speed brake, the f16's leading-edge flap,
``aero/stall-hyst-norm`` ...) is held at a stated value, by default the one JSBSim had at
its trim (:func:`operating_point`).
"""

from __future__ import annotations

import math
from bisect import bisect_right
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

from ..atmosphere import ALTITUDE_MAX, ALTITUDE_MIN, speed_of_sound
from ..eom.aero import AeroLoads
from ..errors import InputError
from ..units import FT, LBF, SLUG
from .aero_tables import FORCE_AXES, Airframe, structural_to_body
from .xml_functions import Function, Operation, Property, Table, Table3D, evaluate_all

__all__ = ["ALPHADOT", "CONTROL_PROPERTIES", "SLUG_FT3", "STATE_PROPERTIES", "TableAero",
           "properties_used", "speed_of_sound_table"]

ALPHADOT = "aero/alphadot-rad_sec"
#: The properties computed from the state (JSBSim's names and units).
STATE_PROPERTIES = (
    "aero/qbar-psf", "aero/qbar-area", "metrics/Sw-sqft", "metrics/bw-ft", "metrics/cbarw-ft",
    "aero/alpha-rad", "aero/alpha-deg", "aero/beta-rad", "aero/beta-deg", "aero/mag-beta-rad",
    "aero/mag-beta-deg", "aero/bi2vel", "aero/ci2vel", "velocities/mach", "velocities/vt-fps",
    "velocities/u-aero-fps", "velocities/v-aero-fps", "velocities/w-aero-fps",
    "velocities/p-aero-rad_sec", "velocities/q-aero-rad_sec", "velocities/r-aero-rad_sec",
    "aero/h_b-cg-ft", "aero/h_b-mac-ft", ALPHADOT, "aero/cl-squared")
#: Control -> the surface-position properties it sets (value = sign * control).
CONTROL_PROPERTIES = {
    "eta": (("fcs/elevator-pos-rad", 1.0),),
    "xi": (("fcs/left-aileron-pos-rad", 1.0), ("fcs/right-aileron-pos-rad", -1.0),
           ("fcs/aileron-pos-rad", 1.0), ("fcs/effective-aileron-pos", 1.0)),
    "zeta": (("fcs/rudder-pos-rad", 1.0),),
}
_PSF = LBF / (FT * FT)  # one lbf/ft^2 in Pa
#: One slug/ft^3 in kg/m^3 (JSBSim's density unit).
SLUG_FT3 = SLUG / FT ** 3


@lru_cache(maxsize=1)
def _sound_table() -> tuple[np.ndarray, np.ndarray, list, list]:
    """ISA 1976 speed of sound every 25 m over the atmosphere's range (linear interpolation
    between the points is within 3e-6 of :func:`flightdyn.atmosphere.speed_of_sound`; a call
    of the full model per evaluation would double the cost of the aerodynamics)."""
    h = np.arange(ALTITUDE_MIN, ALTITUDE_MAX + 25.0, 25.0)
    h[-1] = min(h[-1], ALTITUDE_MAX)
    a = np.asarray(speed_of_sound(h), dtype=float)
    return h, a, h.tolist(), a.tolist()


def speed_of_sound_table(h):
    """Speed of sound [m/s] at altitude h [m] (float or array), from :func:`_sound_table`."""
    hs, a, hl, al = _sound_table()
    if isinstance(h, float):
        i = min(max(bisect_right(hl, h) - 1, 0), len(hl) - 2)
        return al[i] + (h - hl[i]) * (al[i + 1] - al[i]) / (hl[i + 1] - hl[i])
    return np.interp(h, hs, a)


def properties_used(f: Function, functions: dict) -> frozenset[str]:
    """Every property ``f`` reads, through the named functions it refers to."""
    seen: set[str] = set()
    todo = list(f.properties())
    while todo:
        p = todo.pop()
        if p in seen:
            continue
        seen.add(p)
        if p in functions:
            todo.extend(functions[p].properties())
    return frozenset(seen)


def _nonlinear_in(node, prop: str) -> bool:
    """True when ``prop`` enters ``node`` other than through sums, differences, products and
    a quotient's numerator (the linearity the alpha' expansion needs)."""
    if isinstance(node, Property):
        return False
    if isinstance(node, (Table, Table3D)):
        return prop in node.properties()
    if isinstance(node, Operation):
        if node.kind in ("product", "sum", "difference"):
            return any(_nonlinear_in(a, prop) for a in node.args)
        if node.kind == "quotient":
            return _nonlinear_in(node.args[0], prop) or prop in node.args[1].properties()
        return any(prop in a.properties() for a in node.args)
    return False


@dataclass(frozen=True, eq=False)
class TableAero:
    """The aerodynamics of a JSBSim aircraft file as a flightdyn aero model.

    Parameters
    ----------
    airframe : Airframe
    cg : tuple of 3 floats
        The cg in JSBSim's structural frame [m] (moments are transferred to it).
    held : dict
        Values (JSBSim's units, as the property names say) of the properties that are
        neither computed from the state nor set by a control: flaps, gear, ... A property
        the file declares in ``<aerodynamics>`` is held at its declared value unless given.
    """

    airframe: Airframe
    cg: tuple[float, float, float]
    held: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        aero = self.airframe.aero
        fixed = dict(aero.declared) | dict(self.held)
        object.__setattr__(self, "_fixed", fixed)
        known = set(STATE_PROPERTIES) | set(aero.functions) | set(fixed)
        known |= {p for props in CONTROL_PROPERTIES.values() for p, _ in props}
        known |= {"fcs/mag-elevator-pos-rad", "fcs/elevator-pos-deg", "fcs/rudder-pos-deg"}
        missing: dict[str, Function] = {}
        for fs in aero.axes.values():
            for f in fs:
                for prop in sorted(properties_used(f, aero.functions) - known):
                    missing.setdefault(prop, f)
        if missing:
            first = next(iter(missing.values()))
            raise InputError(
                f"the aerodynamics read {', '.join(sorted(missing))}, which flightdyn neither "
                "computes from the state nor sets from a control; give their values in 'held' "
                f"(first use: function {first.name!r})", file=first.file, line=first.line)
        for fn in aero.functions.values():
            if ALPHADOT in properties_used(fn, aero.functions) and _nonlinear_in(fn.node, ALPHADOT):
                raise InputError(f"function {fn.name!r} is not linear in {ALPHADOT} (a table, "
                                 "power or trigonometric function of it), which the "
                                 "acceleration-derivative expansion needs",
                                 file=fn.file, line=fn.line)
        r = structural_to_body(self.airframe.metrics.aero_rp, self.cg) / FT
        object.__setattr__(self, "_rp_ft", r)
        used = set().union(*(properties_used(f, aero.functions) for fs in aero.axes.values() for f in fs))
        object.__setattr__(self, "_mach", "velocities/mach" in used)
        object.__setattr__(self, "_alphadot_axes", tuple(
            n for n, fs in aero.axes.items()
            if any(ALPHADOT in properties_used(f, aero.functions) for f in fs)))

    # -- evaluation -----------------------------------------------------------------------
    def _state(self, x, controls, rho) -> dict:
        m = self.airframe.metrics
        one = x.ndim == 1  # one state: plain floats and math (the fast path)
        if one:
            u, v, w, p, q, r = (float(s) for s in x[:6])
            h, rho = -float(x[-1]), float(rho)
            controls = [float(c) for c in controls[:3]]
        else:
            u, v, w, p, q, r = x[0], x[1], x[2], x[3], x[4], x[5]
            h = -x[-1]
        V2 = u * u + v * v + w * w
        uw2 = u * u + w * w
        if np.any(~(np.asarray(uw2) > 0.0)):
            raise InputError("the aerodynamic model needs a non-zero airspeed in the plane of "
                             "symmetry (u and w both zero, or not finite)", field="x")
        sqrt, atan2, absolute = (math.sqrt, math.atan2, abs) if one else (np.sqrt, np.arctan2,
                                                                           np.abs)
        V = sqrt(V2)
        alpha = atan2(w, u)
        beta = atan2(v, sqrt(uw2))
        S, b, c = m.S / FT ** 2, m.b / FT, m.c / FT
        Vf = V / FT
        qbar = 0.5 * rho * V2 / _PSF
        d = 180.0 / math.pi
        env = {
            "aero/qbar-psf": qbar, "aero/qbar-area": qbar * S, "metrics/Sw-sqft": S,
            "metrics/bw-ft": b, "metrics/cbarw-ft": c, "aero/alpha-rad": alpha,
            "aero/alpha-deg": alpha * d, "aero/beta-rad": beta, "aero/beta-deg": beta * d,
            "aero/mag-beta-rad": absolute(beta), "aero/mag-beta-deg": absolute(beta) * d,
            "aero/bi2vel": b / (2.0 * Vf), "aero/ci2vel": c / (2.0 * Vf),
            "velocities/vt-fps": Vf, "velocities/u-aero-fps": u / FT,
            "velocities/v-aero-fps": v / FT, "velocities/w-aero-fps": w / FT,
            "velocities/p-aero-rad_sec": p, "velocities/q-aero-rad_sec": q,
            "velocities/r-aero-rad_sec": r, "aero/h_b-cg-ft": h / m.b, "aero/h_b-mac-ft": h / m.b,
            ALPHADOT: 0.0 * u,
        }
        if self._mach:
            env["velocities/mach"] = V / speed_of_sound_table(h)
        for (name, props), val in zip(CONTROL_PROPERTIES.items(), controls[:3]):
            for prop, sign in props:
                env[prop] = sign * val
        env["fcs/mag-elevator-pos-rad"] = absolute(controls[0])
        env["fcs/elevator-pos-deg"] = controls[0] * d
        env["fcs/rudder-pos-deg"] = controls[2] * d
        env.update({k: v for k, v in self._fixed.items() if k not in env})
        return env

    def _axes(self, env: dict, names) -> dict:
        aero = self.airframe.aero

        def base(name):
            try:
                return env[name]
            except KeyError:
                raise InputError(f"property {name!r} has no value", field=name) from None
        look = evaluate_all(aero.functions, base)
        out = {}
        for n in names:
            total = 0.0
            for f in aero.axes.get(n, ()):
                total = total + look(f.name) if f.name else total + f.evaluate(look)
            out[n] = total
        return out

    def _body(self, sums: dict, ca, sa, cb, sb, zero):
        """Body-axis force [lbf] and moment [lbf ft] of the axis sums."""
        kind = self.airframe.aero.force_axes
        a, s, c3 = (sums.get(n, 0.0) + zero for n in FORCE_AXES[kind])
        if kind == "LIFT_DRAG":
            fx, fy, fz = -a, s, -c3
            F = np.array([ca * cb * fx - ca * sb * fy - sa * fz, sb * fx + cb * fy,
                          sa * cb * fx - sa * sb * fy + ca * fz])
        elif kind == "BODY":
            F = np.array([a, s, c3])
        else:
            F = np.array([-a, s, -c3])
        rx, ry, rz = self._rp_ft
        M = np.array([sums.get("ROLL", 0.0) + zero + ry * F[2] - rz * F[1],
                      sums.get("PITCH", 0.0) + zero + rz * F[0] - rx * F[2],
                      sums.get("YAW", 0.0) + zero + rx * F[1] - ry * F[0]])
        return F, M

    def _sums(self, env: dict) -> dict:
        """Every axis sum: LIFT first, then ``aero/cl-squared`` from it, then the others."""
        axes = self.airframe.aero.axes
        sums = self._axes(env, ["LIFT"]) if "LIFT" in axes else {}
        env["aero/cl-squared"] = (sums.get("LIFT", 0.0) / env["aero/qbar-area"]) ** 2
        sums.update(self._axes(env, [n for n in axes if n != "LIFT"]))
        return sums

    def loads(self, x: np.ndarray, controls: np.ndarray, rho: np.ndarray) -> AeroLoads:
        """Body-axis aerodynamic force [N] and moment about the cg [N m]."""
        x = np.asarray(x, dtype=float)
        env = self._state(x, np.asarray(controls, dtype=float), np.asarray(rho, dtype=float))
        sums = self._sums(env)
        alpha, beta = env["aero/alpha-rad"], env["aero/beta-rad"]
        ca, sa, cb, sb = np.cos(alpha), np.sin(alpha), np.cos(beta), np.sin(beta)
        zero = 0.0 * alpha
        F, M = self._body(sums, ca, sa, cb, sb, zero)
        K = None
        if self._alphadot_axes:
            env1 = dict(env)
            env1[ALPHADOT] = 1.0 + zero
            d = self._axes(env1, self._alphadot_axes)
            dsum = {n: d[n] - sums[n] for n in self._alphadot_axes}
            dF, dM = self._body(dsum, ca, sa, cb, sb, zero)
            col = np.concatenate([dF * LBF, dM * (LBF * FT)])
            u, w = x[0], x[2]
            uw2 = u * u + w * w
            K6 = np.zeros((6, 6) + np.shape(u))
            K6[:, 0] = col * (-w / uw2)
            K6[:, 2] = col * (u / uw2)
            K = K6 if K6.ndim == 2 else np.moveaxis(K6, -1, 0)
        return AeroLoads(F * LBF, M * (LBF * FT), K)

    def coefficients(self, x, controls, rho) -> dict:
        """The axis sums over qbar S (forces) and qbar S b|c (moments) at one state: a
        view for documentation and tests (JSBSim's units cancel)."""
        env = self._state(np.asarray(x, float), np.asarray(controls, float), float(rho))
        sums = self._sums(env)
        qs = env["aero/qbar-area"]
        m = self.airframe.metrics
        ref = {"ROLL": m.b / FT, "PITCH": m.c / FT, "YAW": m.b / FT}
        return {n: float(v / (qs * ref.get(n, 1.0))) for n, v in sums.items()}

