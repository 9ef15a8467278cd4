"""One JSBSim aircraft at one flight condition: open an ``FGFDMExec`` on a located aircraft
(quietly), set the initial conditions (altitude, true airspeed or Mach, weight or fuel,
flight-path angle, bank), run JSBSim's own trim and return the trim as a frozen result in
SI units.

JSBSim works in feet, pounds and degrees; the conversion happens here, once, with the
factors of :mod:`flightdyn.units` (``FT``, ``LBF``, ``SLUG``). Property names are those of
the JSBSim Reference Manual ("Properties" and the FGInitialCondition / FGTrim class
documentation of JSBSim 1.3): ``ic/h-sl-ft``, ``ic/vt-kts``... ``do_trim(1)`` is the full
trim (``tFull``: u, v, w, p, q, r accelerations zeroed with throttle, pitch trim, alpha,
aileron, rudder, phi/beta), ``do_trim(5)`` the coordinated-turn trim (``tTurn``: bank held,
turn rate g tan(phi)/V).

Quiet: JSBSim writes to the process's standard output and error from C++ (its banner, its
trim report). Library code prints nothing, so every call into JSBSim here runs inside
:func:`quiet`, which redirects file descriptors 1 and 2 to a temporary file for the
duration (the text is kept for error messages) and sets JSBSim's debug level to 0. The
redirection is process-wide: do not print from another thread while a session call runs.
"""

from __future__ import annotations

import contextlib
import math
import os
import sys
import tempfile
from dataclasses import dataclass, field

from ..frozen import freeze_fields
from ..errors import FlightdynError, InputError
from ..units import FT, LBF, SLUG
from ..validation import check
from .paths import JSBSimAircraft, locate, require_jsbsim

__all__ = ["JSBSimCondition", "JSBSimTrim", "JSBSimSession", "JSBSimTrimError", "quiet",
           "open_session", "trimmed"]

#: JSBSim's trim modes (FGTrim.h, ``TrimMode``): full and coordinated turn.
TRIM_FULL, TRIM_TURN = 1, 5


class JSBSimTrimError(FlightdynError, RuntimeError):
    """JSBSim's trim did not converge at the requested condition."""


class _Captured:
    """What JSBSim wrote to stdout/stderr inside :func:`quiet` (``text`` after the block)."""

    text = ""


@contextlib.contextmanager
def quiet():
    """Redirect the process's file descriptors 1 and 2 to a temporary file while JSBSim
    runs (its C++ code writes there directly, past Python's ``sys.stdout``); yields a
    :class:`_Captured` whose ``text`` holds what was written."""
    captured = _Captured()
    for stream in (sys.stdout, sys.stderr):
        with contextlib.suppress(Exception):
            stream.flush()
    try:
        saved = [os.dup(1), os.dup(2)]
    except OSError:  # no file descriptors to redirect (an embedded interpreter)
        yield captured
        return
    with tempfile.TemporaryFile(mode="w+b") as tmp:
        os.dup2(tmp.fileno(), 1)
        os.dup2(tmp.fileno(), 2)
        try:
            yield captured
        finally:
            os.dup2(saved[0], 1)
            os.dup2(saved[1], 2)
            for fd in saved:
                os.close(fd)
            tmp.seek(0)
            captured.text = tmp.read().decode("utf-8", errors="replace")


@dataclass(frozen=True)
class JSBSimCondition:
    """The flight condition a JSBSim aircraft is trimmed at (SI, radians).

    Parameters
    ----------
    altitude : float
        Altitude above sea level [m].
    airspeed : float, optional
        True airspeed [m/s]; give this or ``mach``.
    mach : float, optional
        Mach number [-]; give this or ``airspeed``.
    gamma : float
        Flight-path angle [rad] (climb positive).
    bank : float
        Bank angle [rad] of a coordinated turn; 0 for straight flight.
    weight : float, optional
        Gross weight [N], reached by setting the fuel (every tank in proportion to its
        default contents, within the tanks' capacities: a weight out of reach is an
        error that gives the range); None keeps the model's default fuel.
    fuel : float, optional
        Fuel as a fraction of the model's default fuel load [-] (1 = as written in the
        XML); not together with ``weight``.
    """

    altitude: float
    airspeed: float | None = None
    mach: float | None = None
    gamma: float = 0.0
    bank: float = 0.0
    weight: float | None = None
    fuel: float | None = None

    def __post_init__(self) -> None:
        if (self.airspeed is None) == (self.mach is None):
            raise InputError("give the true airspeed or the Mach number (one of them)",
                             field="speed")
        # the ranges of flightdyn.validation.RANGES, one source for every input quantity
        object.__setattr__(self, "altitude", check("altitude", self.altitude, field="altitude"))
        if self.airspeed is not None:
            object.__setattr__(self, "airspeed", check("airspeed", self.airspeed, field="speed"))
        if self.mach is not None:
            object.__setattr__(self, "mach", check("mach", self.mach, field="speed"))
        object.__setattr__(self, "gamma", check("flight_path_angle", self.gamma,
                                                field="condition"))
        if self.weight is not None:
            object.__setattr__(self, "weight", check("weight", self.weight, field="weight"))
        if abs(self.bank) >= math.radians(80):
            raise InputError(f"bank must be within +-80 deg, got "
                             f"{math.degrees(self.bank):.4g} deg", field="condition")
        if self.weight is not None and self.fuel is not None:
            raise InputError("give the weight or the fuel fraction, not both", field="weight")
        if self.fuel is not None and not (0 <= self.fuel <= 5):
            raise InputError(f"fuel fraction must be in [0, 5], got {self.fuel!r}",
                             field="fuel")

    def to_dict(self) -> dict:
        """The condition in SI with its units."""
        return {"altitude": self.altitude, "airspeed": self.airspeed, "mach": self.mach,
                "gamma": self.gamma, "bank": self.bank, "weight": self.weight,
                "fuel": self.fuel, "units": {"altitude": "m", "airspeed": "m/s",
                                             "gamma": "rad", "bank": "rad", "weight": "N",
                                             "fuel": "fraction of the default fuel"}}


@dataclass(frozen=True)
class JSBSimTrim:
    """JSBSim's trim of an aircraft at a condition, in SI.

    Angles [rad]; ``elevator``, ``aileron``, ``rudder`` are JSBSim's normalised pilot
    commands ``fcs/*-cmd-norm`` [-1, 1] and ``pitch_trim`` ``fcs/pitch-trim-cmd-norm``
    (JSBSim's trim moves the pitch trim, not the elevator command); ``elevator_position``
    the surface deflection ``fcs/elevator-pos-rad``; ``throttle`` each engine's
    ``fcs/throttle-cmd-norm[i]`` [0, 1]. ``residual`` holds the body accelerations left
    (u', v', w' [m/s^2], p', q', r' [rad/s^2]).
    """

    aircraft: str
    condition: JSBSimCondition
    converged: bool
    altitude: float
    airspeed: float
    mach: float
    alpha: float
    beta: float
    theta: float
    phi: float
    gamma: float
    elevator: float
    pitch_trim: float
    elevator_position: float
    aileron: float
    rudder: float
    throttle: tuple[float, ...]
    weight: float
    mass: float
    fuel: float
    residual: dict = field(default_factory=dict)
    message: str = ""

    def __post_init__(self) -> None:
        freeze_fields(self, 'residual')  # read-only, all the way down

    def to_dict(self) -> dict:
        """The trim as a JSON-able document (SI, with units)."""
        return {"aircraft": self.aircraft, "converged": self.converged,
                "condition": self.condition.to_dict(),
                "altitude": self.altitude, "airspeed": self.airspeed, "mach": self.mach,
                "alpha": self.alpha, "beta": self.beta, "theta": self.theta, "phi": self.phi,
                "gamma": self.gamma, "elevator": self.elevator, "pitch_trim": self.pitch_trim,
                "elevator_position": self.elevator_position, "aileron": self.aileron,
                "rudder": self.rudder, "throttle": list(self.throttle),
                "weight": self.weight, "mass": self.mass, "fuel": self.fuel,
                "residual": dict(self.residual), "message": self.message,
                "units": {"altitude": "m", "airspeed": "m/s", "angles": "rad",
                          "controls": "JSBSim normalised command [-1, 1] (throttle [0, 1])",
                          "weight": "N", "mass": "kg", "fuel": "N",
                          "residual": "m/s^2 (u', v', w'), rad/s^2 (p', q', r')"}}


#: Body accelerations read as the trim residual: (property, factor to SI, name).
_RESIDUAL = (("accelerations/udot-ft_sec2", FT, "udot"), ("accelerations/vdot-ft_sec2", FT, "vdot"),
             ("accelerations/wdot-ft_sec2", FT, "wdot"),
             ("accelerations/pdot-rad_sec2", 1.0, "pdot"),
             ("accelerations/qdot-rad_sec2", 1.0, "qdot"),
             ("accelerations/rdot-rad_sec2", 1.0, "rdot"))


class JSBSimSession:
    """An ``FGFDMExec`` holding one located aircraft (a handle on JSBSim's mutable state,
    so not a frozen value: results taken from it are). ``fdm`` is the jsbsim object."""

    def __init__(self, aircraft: JSBSimAircraft, fdm) -> None:
        self.aircraft = aircraft
        self.fdm = fdm
        self.trim_result: JSBSimTrim | None = None
        self.condition: JSBSimCondition | None = None

    def __repr__(self) -> str:
        return f"JSBSimSession({self.aircraft.label!r})"

    # --- properties --------------------------------------------------------------------
    def get(self, prop: str) -> float:
        """A property's value (JSBSim's units, as its name says)."""
        return float(self.fdm.get_property_value(prop))

    def set(self, prop: str, value: float) -> None:
        """Set a property (JSBSim's units)."""
        self.fdm.set_property_value(prop, float(value))

    def has(self, prop: str) -> bool:
        """True when the model defines the property."""
        return _has(self.fdm, prop)

    @property
    def n_engines(self) -> int:
        return int(self.fdm.get_propulsion().get_num_engines())

    def run_ic(self) -> None:
        """Initialise the models from the initial conditions (no time step)."""
        with quiet():
            self.fdm.run_ic()

    # --- the condition -----------------------------------------------------------------
    def _tanks(self) -> list[str]:
        out, i = [], 0
        while _has(self.fdm, f"propulsion/tank[{i}]/contents-lbs"):
            out.append(f"propulsion/tank[{i}]/contents-lbs")
            i += 1
        return out

    def _set_fuel(self, cond: JSBSimCondition, default: list[float]) -> None:
        tanks = self._tanks()
        if cond.fuel is not None:
            for prop, lbs in zip(tanks, default):
                self.set(prop, lbs * cond.fuel)
            return
        if cond.weight is None:
            return
        w_now = self.get("inertia/weight-lbs")
        fuel_now = sum(default)
        target = cond.weight / LBF
        zero_fuel = w_now - fuel_now
        if fuel_now <= 0:
            raise InputError(f"{self.aircraft.label} carries no fuel by default, so its weight "
                             f"({w_now * LBF:.6g} N) cannot be changed", field="weight")
        scale = (target - zero_fuel) / fuel_now
        if scale < 0:
            raise InputError(f"{self.aircraft.label}: weight {cond.weight:.6g} N "
                             f"({target:.6g} lbf) is below its zero-fuel weight "
                             f"{zero_fuel * LBF:.6g} N ({zero_fuel:.6g} lbf)", field="weight")
        for prop, lbs in zip(tanks, default):
            self.set(prop, lbs * scale)
        fuel = sum(self.get(p) for p in tanks)  # JSBSim clips each tank at its capacity
        if abs(fuel - (target - zero_fuel)) > 1e-6 * target + 0.01:
            for prop in tanks:
                self.set(prop, 1e12)
            full = sum(self.get(p) for p in tanks)
            for prop, lbs in zip(tanks, default):
                self.set(prop, lbs)
            raise InputError(f"{self.aircraft.label}: weight {cond.weight:.6g} N "
                             f"({target:.6g} lbf) is out of reach by fuel: the model's tanks "
                             f"hold at most {full:.6g} lbf, so its weight is between "
                             f"{zero_fuel * LBF:.6g} N and {(zero_fuel + full) * LBF:.6g} N "
                             f"({zero_fuel:.6g}-{zero_fuel + full:.6g} lbf)", field="weight")

    def set_condition(self, cond: JSBSimCondition) -> None:
        """Write the initial conditions (altitude, speed, gamma, bank, fuel) and run_ic."""
        self.condition = cond
        tanks = self._tanks()
        if not hasattr(self, "_default_fuel"):
            self._default_fuel = [self.get(p) for p in tanks]
        for prop, lbs in zip(tanks, self._default_fuel):
            self.set(prop, lbs)
        self.set("ic/h-sl-ft", cond.altitude / FT)
        if cond.mach is not None:
            self.set("ic/mach", cond.mach)
        else:
            self.set("ic/vt-fps", cond.airspeed / FT)
        self.set("ic/gamma-rad", cond.gamma)
        self.set("ic/phi-rad", cond.bank)
        self.set("ic/beta-rad", 0.0)
        self.set("ic/psi-true-rad", 0.0)
        self.set("ic/p-rad_sec", 0.0)
        self.set("ic/q-rad_sec", 0.0)
        self.set("ic/r-rad_sec", 0.0)
        self.run_ic()
        self._set_fuel(cond, self._default_fuel)
        self.run_ic()
        self.set("propulsion/set-running", -1)

    # --- trim --------------------------------------------------------------------------
    def trim(self, *, strict: bool = True) -> JSBSimTrim:
        """JSBSim's trim at the condition set (full trim; coordinated-turn trim when
        banked). ``strict``: a trim that fails raises :class:`JSBSimTrimError`, else the
        result says ``converged=False``."""
        if self.condition is None:
            raise InputError("set the condition before trimming", field="condition")
        jsbsim = require_jsbsim()
        mode = TRIM_TURN if self.condition.bank != 0.0 else TRIM_FULL
        converged, message = True, ""
        with quiet() as out:
            try:
                self.fdm.do_trim(mode)
            except (jsbsim.TrimFailureError, jsbsim.BaseError, RuntimeError) as exc:
                converged, message = False, str(exc)
        if not converged:
            message = (message + " " + _last_lines(out.text)).strip()
        res = self._read_trim(converged, message)
        self.trim_result = res
        if strict and not converged:
            raise JSBSimTrimError(f"JSBSim's trim of {self.aircraft.label} did not converge at "
                                  f"{_condition_text(self.condition)}: {message or 'no reason given'}"
                                  "; try another speed, altitude or weight")
        return res

    def _read_trim(self, converged: bool, message: str) -> JSBSimTrim:
        g = self.get
        throttle = tuple(g(f"fcs/throttle-cmd-norm[{i}]" if i else "fcs/throttle-cmd-norm")
                         for i in range(self.n_engines))
        return JSBSimTrim(
            aircraft=self.aircraft.label, condition=self.condition, converged=converged,
            altitude=g("position/h-sl-ft") * FT, airspeed=g("velocities/vt-fps") * FT,
            mach=g("velocities/mach"), alpha=g("aero/alpha-rad"), beta=g("aero/beta-rad"),
            theta=g("attitude/theta-rad"), phi=g("attitude/phi-rad"),
            gamma=g("flight-path/gamma-rad"), elevator=g("fcs/elevator-cmd-norm"),
            pitch_trim=g("fcs/pitch-trim-cmd-norm"),
            elevator_position=g("fcs/elevator-pos-rad"), aileron=g("fcs/aileron-cmd-norm"),
            rudder=g("fcs/rudder-cmd-norm"), throttle=throttle,
            weight=g("inertia/weight-lbs") * LBF, mass=g("inertia/mass-slugs") * SLUG,
            fuel=g("propulsion/total-fuel-lbs") * LBF,
            residual={name: g(prop) * k for prop, k, name in _RESIDUAL}, message=message)


def _has(fdm, prop: str) -> bool:
    """True when the FDM defines ``prop`` (``get_property_value`` reads 0 for a missing name)."""
    return bool(fdm.get_property_manager().hasNode(prop))


def _last_lines(text: str, n: int = 3) -> str:
    lines = [s.strip() for s in text.splitlines() if s.strip()]
    return " / ".join(lines[-n:])


def _condition_text(c: JSBSimCondition) -> str:
    speed = f"Mach {c.mach:g}" if c.mach is not None else f"{c.airspeed:.4g} m/s TAS"
    parts = [f"{c.altitude:.5g} m", speed]
    if c.gamma:
        parts.append(f"gamma {math.degrees(c.gamma):.3g} deg")
    if c.bank:
        parts.append(f"bank {math.degrees(c.bank):.3g} deg")
    return ", ".join(parts)


def open_session(target: str | JSBSimAircraft) -> JSBSimSession:
    """Open an ``FGFDMExec`` (quietly, debug level 0) on ``target`` (``jsbsim:NAME``, a
    folder, an XML file or a located :class:`JSBSimAircraft`) and load the aircraft."""
    jsbsim = require_jsbsim()
    ac = target if isinstance(target, JSBSimAircraft) else locate(target)
    with quiet() as out:
        fdm = jsbsim.FGFDMExec(str(ac.root))
        fdm.set_debug_level(0)
        fdm.disable_output()  # an aircraft's <output> directives would write files:
        scratch = tempfile.TemporaryDirectory(prefix="flightdyn-jsbsim-")
        fdm.set_output_path(scratch.name)  # JSBSim still opens them at run_ic: in scratch
        try:
            if ac.xml == ac.root / "aircraft" / ac.name / f"{ac.name}.xml":
                ok = fdm.load_model(ac.name)
            else:  # an aircraft outside a JSBSim root: the bundled engines and systems
                ok = fdm.load_model_with_paths(ac.name, str(ac.xml.parent),
                                               str(ac.root / "engine"),
                                               str(ac.root / "systems"), False)
        except Exception as exc:  # noqa: BLE001 - JSBSim's own error types
            ok, reason = False, str(exc)
        else:
            reason = ""
    if ok:  # an aircraft's <output> directives would write files: off, model and all
        fdm.disable_output()
        fdm.set_property_value("simulation/models/FGOutput/enabled", 0.0)
    if not ok:
        raise InputError(f"JSBSim could not load the aircraft {ac.label}: "
                         f"{reason or _last_lines(out.text) or 'no reason given'}",
                         file=str(ac.xml))
    session = JSBSimSession(ac, fdm)
    session._scratch = scratch  # removed with the session
    return session


def trimmed(target: str | JSBSimAircraft, condition: JSBSimCondition, *,
            strict: bool = True) -> JSBSimSession:
    """A session on ``target`` trimmed by JSBSim at ``condition``
    (``session.trim_result`` holds the :class:`JSBSimTrim`)."""
    s = open_session(target)
    s.set_condition(condition)
    s.trim(strict=strict)
    return s
