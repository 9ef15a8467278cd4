"""Linear models of a trimmed JSBSim aircraft, in SI and in Cook's forms.

Two routes, which must agree (tests/test_jsbsim_linearize.py):

* ``central`` (default): flightdyn's own central differences through JSBSim's FDM. Each
  state of the body-axis set x = (u, v, w, p, q, r, phi, theta, psi) and each control is
  perturbed by +-h about the trim, written as initial conditions (``ic/u-fps`` ...;
  FGInitialCondition keeps body velocities when an Euler angle is set), ``run_ic`` evaluates
  the models without a time step, and the derivatives are JSBSim's body accelerations
  (``accelerations/udot-ft_sec2`` ..., ``accelerations/pdot-rad_sec2`` ...) with the exact
  Euler-angle kinematics phi' = p + (q sin phi + r cos phi) tan theta,
  theta' = q cos phi - r sin phi, psi' = (q sin phi + r cos phi) / cos theta (Etkin & Reid,
  *Dynamics of Flight*, 3rd ed., eq. 4.4,6; course eq. 2.14). Steps
  h = eps^(1/3) * scale balance truncation and round-off (Nocedal & Wright, *Numerical
  Optimization*, 2nd ed., section 8.1).
* ``jsbsim``: JSBSim's own ``FGLinearization`` (states Vt [ft/s], alpha, theta, q, beta,
  phi, p, psi, r [rad, rad/s], propeller rpm for piston aircraft, latitude, longitude,
  altitude [ft]; inputs the normalised throttle, aileron, elevator, rudder commands),
  converted to the body-axis set by the Jacobian T of u = Vt cos(alpha) cos(beta),
  v = Vt sin(beta), w = Vt sin(alpha) cos(beta): A = T A_js T^-1, B = T B_js (a change of
  state variables; Cook, *Flight Dynamics Principles*, 2nd ed., section 4.2). Position
  states are dropped (the altitude column is the density gradient, which Cook's forms
  neglect); a propeller rpm state is eliminated as quasi-steady (x_rpm = -A_rr^-1 (A_rx x +
  B_r u), singular-perturbation residualisation, e.g. Skogestad & Postlethwaite,
  *Multivariable Feedback Control*, 2nd ed., section 11.4). JSBSim 1.3.3's FGLinearization
  does not return for some banked trims (the f16 at 30 deg), so it is refused in a turn.

Inputs in flightdyn's units: each control surface column per radian of the surface
(``fcs/elevator-pos-rad``, ``fcs/left-aileron-pos-rad``, ``fcs/rudder-pos-rad``, dividing by
d(position)/d(command) of the same perturbation; where an actuator's lag holds the surface
in a static evaluation, as the c172x's elevator, the surface property itself is perturbed
with the FCS model switched off), the throttle per newton of total thrust
(dividing by d(sum of ``propulsion/engine[i]/thrust-lbs``)/d(command)); a surface whose
position the command does not move statically keeps the normalised command (unit '-').

The FCS is in the loop as the model's authors wrote it: its static paths act on every
perturbation. The bare airframe (``bare_airframe=True``) opens the loops it closes through
the elevator, ailerons and rudder: the same differences give each surface's motion with the
state, dpos/dx, and holding the surface at its trim position removes it,
A_bare = A - B_s dpos_s/dx (B_s the surface's column per radian), exact for the static
loops. Other surfaces the FCS moves with the state (e.g. the f16's leading-edge flap on
alpha) are not opened and are named. Its dynamic elements (filters, integrators, actuator lags) are not states of
the linearisation: JSBSim initialises them to their input at ``run_ic``, so they enter with
their initial-value gain. Say so wherever the model is used (``notes``).

Decoupling: Cook's longitudinal (u, w, q, theta; eta, tau) and lateral (v, p, r, phi, psi;
xi, zeta) forms are blocks of the coupled model; the size of the neglected blocks is given
(``coupling``: the largest cross entry of A, each scaled by the state magnitudes' ratio,
relative to the largest direct entry, as :mod:`flightdyn.eom.linearize` states it).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..frozen import freeze_fields
from ..errors import InputError
from ..linear.statespace import (LATERAL_INPUTS, LATERAL_STATES, LONGITUDINAL_INPUTS,
                                 LONGITUDINAL_STATES, Axis, StateSpace)
from ..units import FT, LBF
from .session import JSBSimSession, JSBSimTrim, quiet

__all__ = ["JSBSimLinearization", "linearize", "METHODS", "BODY_STATES", "INPUTS"]

#: The coupled body-axis state set [m/s, rad/s, rad].
BODY_STATES = ("u", "v", "w", "p", "q", "r", "phi", "theta", "psi")
#: The coupled model's inputs: surfaces [rad] and thrust [N].
INPUTS = ("eta", "xi", "zeta", "tau")
#: The linearisation routes.
METHODS = ("central", "jsbsim")

_IC = ("ic/u-fps", "ic/v-fps", "ic/w-fps", "ic/p-rad_sec", "ic/q-rad_sec", "ic/r-rad_sec",
       "ic/phi-rad", "ic/theta-rad", "ic/psi-true-rad")
_STATE = ("velocities/u-fps", "velocities/v-fps", "velocities/w-fps", "velocities/p-rad_sec",
          "velocities/q-rad_sec", "velocities/r-rad_sec", "attitude/phi-rad",
          "attitude/theta-rad", "attitude/psi-rad")
#: JSBSim units -> SI for the body states: ft/s for u, v, w; radians otherwise.
_TO_SI = np.array([FT, FT, FT, 1, 1, 1, 1, 1, 1], dtype=float)
_ACCEL = ("accelerations/udot-ft_sec2", "accelerations/vdot-ft_sec2",
          "accelerations/wdot-ft_sec2", "accelerations/pdot-rad_sec2",
          "accelerations/qdot-rad_sec2", "accelerations/rdot-rad_sec2")
#: The commands perturbed and the surface positions their columns are scaled by.
_COMMANDS = {"eta": ("fcs/elevator-cmd-norm", "fcs/elevator-pos-rad"),
             "xi": ("fcs/aileron-cmd-norm", "fcs/left-aileron-pos-rad"),
             "zeta": ("fcs/rudder-cmd-norm", "fcs/rudder-pos-rad")}


#: Control steps [normalised command]: larger than the round-off optimum, so that an
#: actuator's hysteresis band (the c172x's ailerons and elevator: 0.005 rad, c172x.xml)
#: is crossed; the columns are divided by the surface's own measured motion, so the band
#: does not bias them.
_CONTROL_STEP = {"eta": 0.05, "xi": 0.05, "zeta": 0.05, "tau": 0.01}


@dataclass(frozen=True)
class JSBSimLinearization:
    """The linear models of a JSBSim aircraft at its trim (SI, radians, body axes).

    ``coupled``: the 9-state body-axis model (u, v, w, p, q, r, phi, theta, psi; eta, xi,
    zeta, tau); ``longitudinal`` / ``lateral``: Cook's decoupled forms, blocks of it;
    ``coupling``: the size of the neglected blocks (``'A_lon_lat'``, ``'A_lat_lon'``,
    ``'B_lon_lat'``, ``'B_lat_lon'`` relative to the largest direct entry, and ``'largest'``);
    ``input_gains``: d(surface)/d(command) [rad] and d(thrust)/d(throttle) [N] at the trim.
    """

    trim: JSBSimTrim
    method: str
    coupled: StateSpace
    longitudinal: StateSpace
    lateral: StateSpace
    coupling: dict
    input_gains: dict
    fcs: str
    notes: tuple[str, ...] = ()
    x0: tuple[float, ...] = field(default=())
    #: the FDM's mass, inertia (body axes), reference geometry (XML ``<metrics>``: wing area,
    #: span, mean chord), density and gravity at the trim, in SI (:func:`_reference`)
    reference: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        freeze_fields(self, 'coupling', 'input_gains', 'reference')  # read-only, all the way down

    @property
    def models(self) -> dict[str, StateSpace]:
        """{'longitudinal': ..., 'lateral': ...}, as every other target's models."""
        return {"longitudinal": self.longitudinal, "lateral": self.lateral}

    def to_dict(self) -> dict:
        return {"aircraft": self.trim.aircraft, "method": self.method, "fcs": self.fcs,
                "trim": self.trim.to_dict(), "coupling": dict(self.coupling),
                "input_gains": dict(self.input_gains), "notes": list(self.notes),
                "longitudinal": self.longitudinal.to_dict(), "lateral": self.lateral.to_dict(),
                "coupled": self.coupled.to_dict()}

    def __repr__(self) -> str:
        return (f"JSBSimLinearization({self.trim.aircraft!r}, {self.method}, FCS {self.fcs}, "
                f"coupling {self.coupling.get('largest', 0):.2g})")


# --- the central differences ---------------------------------------------------------------


def _euler_rates(x: np.ndarray) -> np.ndarray:
    """phi', theta', psi' from body rates and Euler angles (module docstring)."""
    p, q, r, phi, theta = x[3], x[4], x[5], x[6], x[7]
    s, c = math.sin(phi), math.cos(phi)
    return np.array([p + (q * s + r * c) * math.tan(theta), q * c - r * s,
                     (q * s + r * c) / math.cos(theta)])


class _Evaluator:
    """f(x, u) of the FDM through ``run_ic`` (x in SI, u the commands' increments)."""

    def __init__(self, session: JSBSimSession) -> None:
        self.s = session
        self.x0 = np.array([session.get(p) for p in _STATE]) * _TO_SI
        self.h0 = session.get("position/h-sl-ft")
        self.cmd0 = {k: session.get(c) for k, (c, _) in _COMMANDS.items()}
        self.throttle = tuple(f"fcs/throttle-cmd-norm[{i}]" if i else "fcs/throttle-cmd-norm"
                              for i in range(session.n_engines))
        self.thr0 = [session.get(p) for p in self.throttle]
        own = {pos for _, pos in _COMMANDS.values()}
        self.others = tuple(p for p in _catalogue(session, "fcs/") if "-pos-rad" in p
                            and p not in own and "mag-" not in p)

    def thrust(self) -> float:
        return sum(self.s.get(f"propulsion/engine[{i}]/thrust-lbs")
                   for i in range(self.s.n_engines)) * LBF

    def __call__(self, x: np.ndarray, du: dict[str, float]) -> tuple[np.ndarray, dict]:
        s = self.s
        xj = x / _TO_SI
        for k in (6, 7, 8, 0, 1, 2, 3, 4, 5):  # angles first: they keep body velocities
            s.set(_IC[k], xj[k])
        s.set("ic/h-sl-ft", self.h0)
        for k, (cmd, _) in _COMMANDS.items():
            s.set(cmd, self.cmd0[k] + du.get(k, 0.0))
        for prop, t0 in zip(self.throttle, self.thr0):
            s.set(prop, t0 + du.get("tau", 0.0))
        s.fdm.run_ic()
        acc = np.array([s.get(p) for p in _ACCEL]) * _TO_SI[:6]
        out = {k: s.get(pos) for k, (_, pos) in _COMMANDS.items() if s.has(pos)}
        out["tau"] = self.thrust()
        for prop in self.others:
            out[prop] = s.get(prop)
        return np.concatenate([acc, _euler_rates(x)]), out

    def restore(self) -> None:
        self(self.x0, {})


def _catalogue(session: JSBSimSession, prefix: str) -> list[str]:
    """The model's property names under ``prefix`` (JSBSim's property catalogue)."""
    text = session.fdm.query_property_catalog(prefix)
    return [line.split(" (")[0].strip() for line in text.splitlines() if " (" in line]


def _central(session: JSBSimSession) -> tuple[np.ndarray, np.ndarray, dict, dict]:
    """(A, B in command units, d(output)/d(command), d(surface)/d(state)) by central
    differences; the last maps each surface the FCS moves when a state moves (the three
    primary ones by input name, any other ``fcs/*-pos-rad`` by property) to its row."""
    ev = _Evaluator(session)
    eps3 = np.finfo(float).eps ** (1.0 / 3.0)
    V = float(np.linalg.norm(ev.x0[:3]))
    scale = np.array([V, V, V, 1, 1, 1, 1, 1, 1], dtype=float)
    A = np.zeros((9, 9))
    K: dict[str, np.ndarray] = {}
    with quiet():
        try:
            for j in range(9):
                h = eps3 * max(scale[j], abs(ev.x0[j]))
                xp, xm = ev.x0.copy(), ev.x0.copy()
                xp[j] += h
                xm[j] -= h
                (fp, op), (fm, om) = ev(xp, {}), ev(xm, {})
                A[:, j] = (fp - fm) / (2 * h)
                for key in op:
                    if key != "tau":
                        K.setdefault(key, np.zeros(9))[j] = (op[key] - om[key]) / (2 * h)
            B = np.zeros((9, 4))
            gains = {}
            for j, k in enumerate(INPUTS):
                h = _CONTROL_STEP[k]
                fp, op = ev(ev.x0, {k: h})
                fm, om = ev(ev.x0, {k: -h})
                B[:, j] = (fp - fm) / (2 * h)
                gains[k] = float((op.get(k, 0.0) - om.get(k, 0.0)) / (2 * h))
            direct = [k for k in INPUTS[:3] if abs(gains[k]) < 1e-6]
            for k in direct:  # an actuator lag holds the surface: move the surface itself
                col = _surface_column(session, ev, _COMMANDS[k][1])
                if col is not None:
                    B[:, INPUTS.index(k)] = col
                    gains[k] = 1.0  # the column is already per radian
        finally:
            ev.restore()
    return A, B, gains, K


def _surface_column(session: JSBSimSession, ev: _Evaluator, prop: str) -> np.ndarray | None:
    """d f/d(surface) [per rad] with the FCS model switched off for the evaluation
    (``simulation/models/FGFCS/enabled``), the surface property ``prop`` itself perturbed
    by +-0.01 rad; None when the aerodynamics do not read ``prop`` directly."""
    if not (session.has(prop) and session.has("simulation/models/FGFCS/enabled")):
        return None
    ev(ev.x0, {})
    p0 = session.get(prop)
    out = []
    session.set("simulation/models/FGFCS/enabled", 0.0)
    try:
        for d in (0.01, -0.01):
            session.set(prop, p0 + d)
            session.fdm.run_ic()
            acc = np.array([session.get(a) for a in _ACCEL]) * _TO_SI[:6]
            out.append(np.concatenate([acc, np.zeros(3)]))
    finally:
        session.set(prop, p0)
        session.set("simulation/models/FGFCS/enabled", 1.0)
    col = (out[0] - out[1]) / 0.02
    return col if np.any(np.abs(col) > 1e-9) else None


# --- JSBSim's FGLinearization ----------------------------------------------------------


def _jsbsim(session: JSBSimSession) -> tuple[np.ndarray, np.ndarray]:
    """JSBSim's linearisation in the body-axis set (module docstring), command units."""
    import jsbsim  # noqa: PLC0415 - optional dependency, present when a session exists
    if session.condition is not None and session.condition.bank != 0.0:
        raise InputError("JSBSim's FGLinearization (1.3.3) does not return for some banked "
                         "trims; use the central differences (the default) in a turn",
                         field="method")
    with quiet():
        lin = jsbsim.FGLinearization(session.fdm)
        A = np.array(lin.system_matrix, dtype=float)
        B = np.array(lin.input_matrix, dtype=float)
        names = list(lin.x_names)
        u_names = list(lin.u_names)
    session.run_ic()
    # SI: Vt ft/s -> m/s (rows and columns); angles are already radians (x_units)
    iv = names.index("Vt")
    A[iv, :] *= FT
    A[:, iv] /= FT
    B[iv, :] *= FT
    keep = [n for n in names if n not in ("Latitude", "Longitude", "Alt")]
    rpm = [n for n in keep if n.startswith("Rpm")]
    rigid = [n for n in keep if n not in rpm]
    ri = [names.index(n) for n in rigid]
    A_rr = A[np.ix_(ri, ri)]
    B_r = B[ri, :]
    if rpm:  # quasi-steady rotor speed (residualisation)
        pi = [names.index(n) for n in rpm]
        Aqq_inv = np.linalg.inv(A[np.ix_(pi, pi)])
        A_rr = A_rr - A[np.ix_(ri, pi)] @ Aqq_inv @ A[np.ix_(pi, ri)]
        B_r = B_r - A[np.ix_(ri, pi)] @ Aqq_inv @ B[pi, :]
    # order (Vt, alpha, beta, p, q, r, phi, theta, psi) -> body (u, v, w, p, q, r, ...)
    order = ["Vt", "Alpha", "Beta", "P", "Q", "R", "Phi", "Theta", "Psi"]
    idx = [rigid.index(n) for n in order]
    A_w = A_rr[np.ix_(idx, idx)]
    B_w = B_r[idx, :]
    Vt, al, be = (session.get("velocities/vt-fps") * FT, session.get("aero/alpha-rad"),
                  session.get("aero/beta-rad"))
    T = np.eye(9)
    ca, sa, cb, sb = math.cos(al), math.sin(al), math.cos(be), math.sin(be)
    T[0:3, 0:3] = [[ca * cb, -Vt * sa * cb, -Vt * ca * sb],   # du = d(Vt ca cb)
                   [sb, 0.0, Vt * cb],                        # dv = d(Vt sb)
                   [sa * cb, Vt * ca * cb, -Vt * sa * sb]]    # dw = d(Vt sa cb)
    A_b = T @ A_w @ np.linalg.inv(T)
    B_b = T @ B_w
    cols = {"eta": u_names.index("DeCmd"), "xi": u_names.index("DaCmd"),
            "zeta": u_names.index("DrCmd"), "tau": u_names.index("ThtlCmd")}
    return A_b, B_b[:, [cols[k] for k in INPUTS]]


# --- assembling the models -----------------------------------------------------------


def _coupling(A: np.ndarray, B: np.ndarray, x0: np.ndarray) -> dict:
    """Neglected blocks of A and B relative to the largest direct entry of each (entries
    of A scaled by x_j/x_i with the state scales of :func:`_central`)."""
    lon = [BODY_STATES.index(s) for s in LONGITUDINAL_STATES]
    lat = [BODY_STATES.index(s) for s in LATERAL_STATES]
    V = float(np.linalg.norm(x0[:3])) or 1.0
    sc = np.array([V, V, V, 1, 1, 1, 1, 1, 1], dtype=float)
    An = A * sc[None, :] / sc[:, None]
    ilon, ilat = [INPUTS.index(k) for k in LONGITUDINAL_INPUTS], [INPUTS.index(k)
                                                                  for k in LATERAL_INPUTS]
    Bn = np.abs(B / sc[:, None])

    def rel(block, *direct):
        big = max(float(np.max(np.abs(d))) for d in direct)
        return float(np.max(np.abs(block)) / big) if big > 0 else 0.0

    out = {"A_lon_lat": rel(An[np.ix_(lon, lat)], An[np.ix_(lon, lon)], An[np.ix_(lat, lat)]),
           "A_lat_lon": rel(An[np.ix_(lat, lon)], An[np.ix_(lon, lon)], An[np.ix_(lat, lat)]),
           "B_lon_lat": rel(Bn[np.ix_(lon, ilat)], Bn[np.ix_(lon, ilon)], Bn[np.ix_(lat, ilat)]),
           "B_lat_lon": rel(Bn[np.ix_(lat, ilon)], Bn[np.ix_(lon, ilon)], Bn[np.ix_(lat, ilat)])}
    out["largest"] = max(out.values())
    out["meaning"] = ("largest neglected entry of each cross block, states scaled by V0 for "
                      "velocities and 1 for rates and angles, relative to the largest entry "
                      "of the direct blocks")
    return out


def _open_loops(A: np.ndarray, B: np.ndarray, K: dict, units: list[str]
                ) -> tuple[np.ndarray, list[str], list[str]]:
    """The bare airframe: A - B_s K_s for each primary surface s whose column is per radian
    (the surface held at its trim position; module docstring). Returns (A, what was
    opened, what was not: other surfaces the FCS moves with the state)."""
    opened, not_opened = [], []
    A = A.copy()
    for j, k in enumerate(INPUTS[:3]):
        row = K.get(k)
        if row is None or not np.any(np.abs(row) > 1e-9):
            continue
        if units[j] != "rad":
            not_opened.append(f"{k} (its command does not move it statically)")
            continue
        A -= np.outer(B[:, j], row)
        big = float(np.max(np.abs(row)))
        terms = ", ".join(f"{BODY_STATES[i]} {row[i]:.3g}" for i in range(9)
                          if abs(row[i]) > 1e-3 * big)
        opened.append(f"{k} <- {terms} (rad of surface per SI unit of state)")
    for prop, row in K.items():
        if prop in INPUTS or not np.any(np.abs(row) > 1e-9):
            continue
        moved = ", ".join(BODY_STATES[i] for i in range(9) if abs(row[i]) > 1e-9)
        not_opened.append(f"{prop} (moved by {moved})")
    return A, opened, not_opened


def linearize(session: JSBSimSession, *, method: str = "central",
              bare_airframe: bool = False, extra_notes: tuple[str, ...] = ()
              ) -> JSBSimLinearization:
    """Linearise a trimmed :class:`JSBSimSession` (see the module docstring for the two
    ``method`` routes) and return the coupled and Cook's decoupled models in SI.
    ``bare_airframe``: open the loops the FCS closes through the elevator, ailerons and
    rudder (each surface held at its trim position: A - B_s dpos_s/dx); the result's
    ``fcs`` says what was opened and what could not be (other surfaces the FCS moves)."""
    if method not in METHODS:
        raise InputError(f"unknown linearisation method {method!r}; valid: "
                         f"{', '.join(METHODS)}", field="method")
    if session.trim_result is None:
        raise InputError("trim the session before linearising it", field="trim")
    trim = session.trim_result
    A, B, gains, K = _central(session)
    if method == "jsbsim":
        A, B = _jsbsim(session)
    x0 = np.array([session.get(p) for p in _STATE]) * _TO_SI
    notes = list(extra_notes)
    units = []
    for j, k in enumerate(INPUTS):
        g = gains.get(k, 0.0)
        if abs(g) > 1e-9:
            B[:, j] /= g
            units.append("N" if k == "tau" else "rad")
        else:
            units.append("-")
            what = "thrust" if k == "tau" else "surface"
            notes.append(f"{k}: the command does not change its {what} within one evaluation "
                         "(e.g. a propeller's thrust follows its rpm, which is not a state of "
                         "Cook's set: --linearisation jsbsim eliminates it as quasi-steady), so "
                         "its column is per unit of JSBSim's normalised command")
    fcs = "in the loop (the model as its authors wrote it)"
    if bare_airframe:
        A, opened, not_opened = _open_loops(A, B, K, units)
        fcs = ("bare airframe: opened " + ("; ".join(opened) if opened else
                                           "nothing (no FCS feedback to the surfaces found)"))
        if not_opened:
            fcs += "; NOT opened: " + "; ".join(not_opened)
            notes.append("--bare-airframe could not open: " + "; ".join(not_opened))
    notes.append("FCS " + fcs + ". Its static paths act on every perturbation; its dynamic "
                 "elements (filters, integrators, actuators) are not states and enter with "
                 "their initial-value gain (JSBSim initialises them to their input)")
    # heading does not enter the dynamics (flat-Earth Cook forms); what JSBSim's rotating,
    # round Earth puts in the psi column is dropped, and its size stated
    ipsi = BODY_STATES.index("psi")
    dropped = float(np.max(np.abs(A[:, ipsi])))
    A[:, ipsi] = 0.0
    if dropped > 0:
        notes.append(f"psi column set to zero (heading does not enter Cook's equations); "
                     f"JSBSim's rotating Earth put at most {dropped:.2g} there")
    coupling = _coupling(A, B, x0)
    if coupling["largest"] > 1e-3:
        notes.append(f"the longitudinal and lateral motions are coupled at this trim (largest "
                     f"neglected term {coupling['largest']:.2g} of the largest direct one): "
                     "the decoupled forms are approximate")
    label = f"{trim.aircraft} (JSBSim, {_where(trim)})"
    V0 = trim.airspeed
    meta = {"U_e": float(x0[0]), "W_e": float(x0[2]), "theta_e": float(x0[7]),
            "source": f"JSBSim {method} linearisation", "fcs": fcs,
            "gravity": session.get("accelerations/gravity-ft_sec2") * FT}
    iu = tuple(units)
    coupled = StateSpace(A, B, BODY_STATES, INPUTS, Axis.MODEL, input_units=iu, name=label,
                         airspeed=V0, meta=dict(meta))
    lon_i = [BODY_STATES.index(s) for s in LONGITUDINAL_STATES]
    lat_i = [BODY_STATES.index(s) for s in LATERAL_STATES]
    lon_u = [INPUTS.index(k) for k in LONGITUDINAL_INPUTS]
    lat_u = [INPUTS.index(k) for k in LATERAL_INPUTS]
    lon = StateSpace(A[np.ix_(lon_i, lon_i)], B[np.ix_(lon_i, lon_u)], LONGITUDINAL_STATES,
                     LONGITUDINAL_INPUTS, Axis.LONGITUDINAL,
                     input_units=tuple(iu[j] for j in lon_u), name=label, airspeed=V0,
                     meta=dict(meta))
    lat = StateSpace(A[np.ix_(lat_i, lat_i)], B[np.ix_(lat_i, lat_u)], LATERAL_STATES,
                     LATERAL_INPUTS, Axis.LATERAL, input_units=tuple(iu[j] for j in lat_u),
                     name=label, airspeed=V0, meta=dict(meta))
    gain_doc = {k: gains.get(k, 0.0) for k in INPUTS}
    gain_doc["units"] = {"eta": "rad", "xi": "rad", "zeta": "rad", "tau": "N",
                         "per": "unit of JSBSim's normalised command"}
    return JSBSimLinearization(trim, method, coupled, lon, lat, coupling, gain_doc, fcs,
                               tuple(notes), tuple(float(v) for v in x0), _reference(session))


def _reference(session: JSBSimSession) -> dict:
    """Mass [kg], inertia [kg m^2] with Ixz = -J[0, 2] of JSBSim's inertia tensor (the
    product of inertia of Cook's Ix p' - Ixz r' = L), S [m^2], b, c [m] of the XML metrics,
    density [kg/m^3] and gravity [m/s^2] at the trim."""
    import warnings  # noqa: PLC0415
    from ..units import SLUG
    with warnings.catch_warnings():  # jsbsim returns a numpy.matrix
        warnings.simplefilter("ignore", PendingDeprecationWarning)
        J = np.array(session.fdm.get_mass_balance().get_J(), dtype=float) * SLUG * FT ** 2
    return {"mass": session.get("inertia/mass-slugs") * SLUG, "Ix": float(J[0, 0]),
            "Iy": float(J[1, 1]), "Iz": float(J[2, 2]), "Ixz": float(-J[0, 2]),
            "S": session.get("metrics/Sw-sqft") * FT ** 2, "b": session.get("metrics/bw-ft") * FT,
            "c": session.get("metrics/cbarw-ft") * FT,
            "density": session.get("atmosphere/rho-slugs_ft3") * SLUG / FT ** 3,
            "speed_of_sound": session.get("atmosphere/a-fps") * FT,
            "gravity": session.get("accelerations/gravity-ft_sec2") * FT,
            "units": {"mass": "kg", "Ix": "kg m^2", "Iy": "kg m^2", "Iz": "kg m^2",
                      "Ixz": "kg m^2", "S": "m^2", "b": "m", "c": "m", "density": "kg/m^3",
                      "speed_of_sound": "m/s", "gravity": "m/s^2"}}


def _where(trim: JSBSimTrim) -> str:
    return f"{trim.altitude:.0f} m, {trim.airspeed:.4g} m/s, M {trim.mach:.3g}"
