"""A :class:`~flightdyn.eom.model.NonlinearAircraft` from a JSBSim aircraft file and the
operating point JSBSim trimmed it at.

What comes from where (stated per aircraft in ``docs/jsbsim-nonlinear.md``):

* aerodynamics: the file's ``<aerodynamics>`` (:class:`flightdyn.jsbsim.table_model.TableAero`);
* mass, cg, inertia tensor and gravity: JSBSim's own values at the operating point
  (``inertia/*``, ``accelerations/gravity-ft_sec2``), so that fuel burn and JSBSim's
  mass bookkeeping are not a model difference; the file's ``<mass_balance>`` as read by
  :func:`flightdyn.jsbsim.aero_tables.read_airframe` is checked against them in the tests;
* density: ISA 1976 scaled to JSBSim's density at the trim altitude;
* engines: a turbine engine file with thrust tables gives JSBSim's steady turbine thrust
  (:mod:`flightdyn.jsbsim.engine_tables`: Mach and altitude from the state, no spool
  dynamics). Any other engine (piston + propeller) has the stated simple model
  :class:`EngineThrust`: thrust = throttle * T_trim / throttle_trim * (rho / rho_trim)
  along the mean thruster axis through the mean thruster location, with T_trim the sum of
  JSBSim's engine thrusts at its trim and throttle the pilot's command
  ``fcs/throttle-cmd-norm``, plus the engine moment JSBSim has at the trim beyond the
  thrust line (torque reaction, p-factor), in proportion to the thrust. That thrust does
  not change with airspeed, and a trim throttle that agrees with JSBSim's says that the
  drag agrees;
* FCS: none; the controls are surface positions (see :mod:`flightdyn.jsbsim.table_model`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..frozen import freeze_fields
from ..atmosphere import density as isa_density
from ..eom.model import NonlinearAircraft
from ..eom.rigid_body import Attitude, RigidBody
from ..errors import InputError
from ..units import FT, LBF, SLUG
from .aero_tables import Airframe, read_airframe, structural_to_body
from .engine_tables import NoThrust, PoweredTableAero, engine_file, read_turbine
from .paths import JSBSimAircraft
from .table_model import CONTROL_PROPERTIES, SLUG_FT3, STATE_PROPERTIES, TableAero, properties_used

__all__ = ["EngineThrust", "OperatingPoint", "held_properties", "operating_point",
           "table_aircraft"]

_IN = FT / 12.0


@dataclass(frozen=True)
class OperatingPoint:
    """A trimmed JSBSim state in SI: altitude [m], true airspeed [m/s], alpha, beta, phi,
    theta [rad],
    surface positions [rad], throttle command and position [-], total thrust [N], the engines' body-axis
    moment about the cg [N m], gravity [m/s^2],
    density [kg/m^3], mass [kg], body-axis inertia tensor about the cg [kg m^2], cg in the
    structural frame [m], and the held property values (JSBSim's units)."""

    altitude: float
    airspeed: float
    alpha: float
    beta: float
    phi: float
    theta: float
    elevator: float
    aileron: float
    rudder: float
    throttle: float
    throttle_position: float
    thrust: float
    engine_moment: tuple
    gravity: float
    rho: float
    mass: float
    inertia: tuple
    cg: tuple
    held: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        freeze_fields(self, 'held')  # read-only, all the way down

    def to_dict(self) -> dict:
        from dataclasses import asdict
        return asdict(self)


def held_properties(airframe: Airframe) -> tuple[str, ...]:
    """The properties the aerodynamics reads that flightdyn neither computes from the state
    nor sets from a control (their values are held, :class:`TableAero`)."""
    aero = airframe.aero
    ours = set(STATE_PROPERTIES) | {p for ps in CONTROL_PROPERTIES.values() for p, _ in ps}
    ours |= {"fcs/mag-elevator-pos-rad", "fcs/elevator-pos-deg", "fcs/rudder-pos-deg"}
    used: set[str] = set()
    for fs in aero.axes.values():
        for f in fs:
            used |= properties_used(f, aero.functions)
    return tuple(sorted(used - ours - set(aero.functions)))


def _aileron(fdm, airframe: Airframe) -> float:
    """xi at the trim: the aileron property the aerodynamics reads (c172x: the effective
    aileron, half the left minus the right one; others the left aileron)."""
    aero = airframe.aero
    used = set().union(*(properties_used(f, aero.functions) for fs in aero.axes.values() for f in fs))
    for prop, sign in CONTROL_PROPERTIES["xi"]:
        if prop in used:
            return sign * float(fdm[prop])
    return 0.0


def operating_point(fdm, airframe: Airframe) -> OperatingPoint:
    """Read the operating point from a JSBSim FDM (``fdm[property]``, after its trim; a
    session holding the FDM as ``.fdm`` is accepted too)."""
    fdm = getattr(fdm, "fdm", fdm)
    g = fdm["accelerations/gravity-ft_sec2"] * FT
    n_eng = max(1, len(airframe.thrusters))
    thrust = sum(float(fdm[f"propulsion/engine[{i}]/thrust-lbs"]) for i in range(n_eng)) * LBF
    # JSBSim reports the products as its XML states them (negated, structural frame):
    # the body-axis tensor flips the xy and yz products (as aero_tables._inertia_xml)
    i = {k: float(fdm[f"inertia/{k}-slugs_ft2"]) for k in ("ixx", "iyy", "izz", "ixy", "ixz",
                                                             "iyz")}
    J = np.array([[i["ixx"], -i["ixy"], i["ixz"]], [-i["ixy"], i["iyy"], -i["iyz"]],
                  [i["ixz"], -i["iyz"], i["izz"]]]) * (SLUG * FT * FT)
    cg = tuple(float(fdm[f"inertia/cg-{a}-in"]) * _IN for a in "xyz")
    held = {p: float(fdm[p]) for p in held_properties(airframe)}
    return OperatingPoint(
        altitude=float(fdm["position/h-sl-ft"]) * FT, airspeed=float(fdm["velocities/vt-fps"]) * FT,
        alpha=float(fdm["aero/alpha-rad"]), beta=float(fdm["aero/beta-rad"]),
        phi=float(fdm["attitude/phi-rad"]), theta=float(fdm["attitude/theta-rad"]),
        elevator=float(fdm["fcs/elevator-pos-rad"]), aileron=_aileron(fdm, airframe),
        rudder=float(fdm["fcs/rudder-pos-rad"]), throttle=float(fdm["fcs/throttle-cmd-norm[0]"]),
        throttle_position=float(fdm["fcs/throttle-pos-norm[0]"]),
        thrust=thrust, engine_moment=tuple(
            float(fdm[f"moments/{a}-prop-lbsft"]) * LBF * FT for a in "lmn"),
        gravity=float(g),
        rho=float(fdm["atmosphere/rho-slugs_ft3"]) * SLUG_FT3,
        mass=float(fdm["inertia/mass-slugs"]) * SLUG, inertia=tuple(map(tuple, J.tolist())),
        cg=cg, held=held)


@dataclass(frozen=True)
class EngineThrust:
    """The stated simple engine model: T = throttle * k * (rho / rho_trim) [N] along the
    unit body-axis direction ``axis`` through the body-axis point ``arm`` [m] (relative to
    the cg), plus a moment ``moment_per_thrust`` * T [N m per N] (what JSBSim's engines
    have at the trim beyond the thrust line's r x F, over the thrust: a propeller's torque
    reaction and p-factor yaw). The moment is r x F + moment_per_thrust * T. The same ``loads(throttle, rho)`` interface as
    :class:`flightdyn.eom.aero.ThrustModel`."""

    thrust_per_throttle: float
    rho_trim: float
    axis: tuple[float, float, float]
    arm: tuple[float, float, float]
    moment_per_thrust: tuple[float, float, float] = (0.0, 0.0, 0.0)
    note: str = ""

    def loads(self, throttle, rho):
        T = throttle * self.thrust_per_throttle * (rho / self.rho_trim)
        ex, ey, ez = self.axis
        rx, ry, rz = self.arm
        F = np.array([T * ex, T * ey, T * ez])
        ml, mm, mn = self.moment_per_thrust
        M = np.array([(ry * ez - rz * ey + ml) * T, (rz * ex - rx * ez + mm) * T,
                      (rx * ey - ry * ex + mn) * T])
        return F, M


def _thrust(airframe: Airframe, point: OperatingPoint) -> EngineThrust:
    th = airframe.thrusters
    if not th:
        raise InputError(f"{airframe.file}: no engines in <propulsion>; flightdyn's thrust "
                         "model needs at least one thruster", field="propulsion")
    if not (point.throttle > 0 and point.thrust > 0):
        raise InputError(f"JSBSim's trim has throttle {point.throttle:.3g} and thrust "
                         f"{point.thrust:.4g} N; the thrust model T = throttle T_trim / "
                         "throttle_trim needs both positive", field="throttle")
    r = np.mean([structural_to_body(t.location, point.cg) for t in th], axis=0)
    pitch = float(np.mean([t.pitch for t in th]))
    yaw = float(np.mean([t.yaw for t in th]))
    axis = (math.cos(pitch) * math.cos(yaw), math.cos(pitch) * math.sin(yaw), -math.sin(pitch))
    # the engines' moment beyond that of the thrust line (torque reaction, p-factor)
    line = np.cross(r, np.array(axis)) * point.thrust
    extra = tuple(float(v) for v in (np.array(point.engine_moment) - line) / point.thrust)
    k = point.thrust / point.throttle
    names = ", ".join(sorted({t.engine for t in th}))
    note = (f"engines ({len(th)} x {names}): not JSBSim's engine model; thrust = throttle x "
            f"{k:.5g} N x rho/rho_trim (JSBSim's thrust over its throttle command at the "
            f"trim), independent of airspeed, along the mean thruster axis"
            + (", plus JSBSim's engine moment beyond the thrust line at the trim in proportion "
               f"to thrust: ({extra[0]:.4g}, {extra[1]:.4g}, {extra[2]:.4g}) N m per N"
               if any(abs(v) > 1e-9 for v in extra) else ""))
    return EngineThrust(k, point.rho, axis, tuple(float(v) for v in r), extra, note)


def _turbines(airframe: Airframe, point: OperatingPoint):
    """The aero model with JSBSim's turbine thrust tables and a :class:`NoThrust`, when every
    engine is a turbine with tables (:mod:`flightdyn.jsbsim.engine_tables`); else None."""
    th = airframe.thrusters
    files = [engine_file(airframe.file, t.engine) for t in th]
    if not th or any(f is None for f in files):
        return None
    engines = [read_turbine(f) for f in files]
    if any(e is None for e in engines):
        return None
    if not point.throttle > 0:
        raise InputError(f"JSBSim's trim has throttle command {point.throttle:.3g}; the "
                         "throttle gain of the turbine model needs a positive one",
                         field="throttle")
    gain = point.throttle_position / point.throttle
    rows = []
    for t, e in zip(th, engines):
        axis = (math.cos(t.pitch) * math.cos(t.yaw), math.cos(t.pitch) * math.sin(t.yaw),
                -math.sin(t.pitch))
        rows.append((e, tuple(float(v) for v in structural_to_body(t.location, point.cg)), axis))
    aero = PoweredTableAero(TableAero(airframe, point.cg, dict(point.held)), tuple(rows), gain)
    names = ", ".join(sorted({e.name for e in engines}))
    note = (f"engines ({len(th)} x {names}): JSBSim's turbine thrust tables (IdleThrust, "
            f"MilThrust), steady state: no spool dynamics, afterburner, injection or bleed; "
            f"throttle position = {gain:.4g} x command (JSBSim's FCS at the trim)")
    return aero, NoThrust(note)


def table_aircraft(aircraft: JSBSimAircraft | Airframe, point: OperatingPoint, *,
                   attitude: Attitude | str = Attitude.EULER) -> NonlinearAircraft:
    """flightdyn's nonlinear model of a JSBSim aircraft at ``point`` (see the module
    docstring for what is and is not JSBSim's)."""
    airframe = aircraft if isinstance(aircraft, Airframe) else read_airframe(aircraft.xml)
    aero = TableAero(airframe, point.cg, dict(point.held))
    body = RigidBody(point.mass, np.array(point.inertia, dtype=float), point.gravity)
    turbines = _turbines(airframe, point)
    if turbines is not None:
        aero, thrust = turbines
    else:
        thrust = _thrust(airframe, point)
    att = Attitude(attitude)
    V, a, b, th, h = point.airspeed, point.alpha, point.beta, point.theta, point.altitude
    x0 = np.array([V * math.cos(a) * math.cos(b), V * math.sin(b), V * math.sin(a) * math.cos(b),
                   0, 0, 0, point.phi, th, 0, 0, 0, -h], dtype=float)
    notes = (thrust.note,
             ("controls are surface positions (no JSBSim FCS): eta = fcs/elevator-pos-rad, "
              "xi = aileron position, zeta = fcs/rudder-pos-rad"),
             "held at JSBSim's trim values: " + (", ".join(
                 f"{k} = {v:.4g}" for k, v in sorted(point.held.items())) or "none"))
    if airframe.aero.ignored:
        notes += ("ignored elements of <aerodynamics>: " + ", ".join(
            f"{t} (line {n})" for t, n in airframe.aero.ignored),)
    ref = {"x": x0, "controls": np.array([point.elevator, point.aileron, point.rudder,
                                          point.throttle]),
           "altitude": h, "airspeed": V, "alpha": a, "theta": th, "thrust": point.thrust,
           "notes": notes}
    model = NonlinearAircraft(body=body, aero=aero, thrust=thrust, attitude=Attitude.EULER,
                              density_scale=point.rho / float(isa_density(h)),
                              name=airframe.name, reference=ref)
    return model if att is Attitude.EULER else model.with_attitude(att)
