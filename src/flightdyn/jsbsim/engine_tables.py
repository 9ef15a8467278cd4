"""JSBSim turbine engines as their thrust tables: where an aircraft's engine file is a
``<turbine_engine>`` with ``IdleThrust`` and ``MilThrust`` tables, flightdyn's thrust is
JSBSim's steady-state turbine thrust (FGTurbine::Run, the running engine with its spools
at rest)::

    T = T_mil I(M, h_d) + T_mil (1 - I(M, h_d)) Mil(M, h_d) x^2

with T_mil = ``<milthrust>`` [lbf], I and Mil the two tables of Mach and density altitude
[ft], and x the throttle position (FGTurbine: N2 settles at idle N2 + x (max N2 - idle N2),
and the thrust follows N2norm^2 = x^2). The tests check T against JSBSim's
``propulsion/engine/thrust-lbs`` at its trim. Not modelled, and stated: the spool
dynamics (N1/N2 lag), the afterburner (``AugThrust``; throttle positions are clamped at 1,
military thrust), water injection and bleed.

The throttle position is the pilot's command times the gain JSBSim's FCS has between them
at the trim (1 for the B747; about 2 for the f16, whose FCS maps the command to a position
that reaches the afterburner range). The density altitude is the geometric altitude (equal
in the standard atmosphere JSBSim and flightdyn both use).

Engines of any other kind (piston engines and propellers) keep the simple model of
:class:`flightdyn.jsbsim.table_aircraft.EngineThrust`.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..eom.aero import AeroLoads
from ..errors import InputError
from ..units import FT, LBF
from .table_model import TableAero, properties_used, speed_of_sound_table
from .xml_functions import Function, evaluate_all, parse_xml, read_function

__all__ = ["TurbineEngine", "read_turbine", "engine_file", "PoweredTableAero", "NoThrust"]

_ENGINE_PROPERTIES = ("velocities/mach", "atmosphere/density-altitude")


@dataclass(frozen=True)
class TurbineEngine:
    """A ``<turbine_engine>``: military thrust [lbf] and the IdleThrust and MilThrust
    functions (of Mach and density altitude [ft])."""

    name: str
    file: str
    milthrust: float
    idle: Function
    mil: Function

    def thrust_lbf(self, position, mach, density_altitude_ft):
        """Steady thrust [lbf] at throttle position ``position`` (module docstring)."""
        env = {"velocities/mach": mach, "atmosphere/density-altitude": density_altitude_ft}
        look = evaluate_all({}, lambda k: env[k])
        i, m = self.idle.evaluate(look), self.mil.evaluate(look)
        x = np.clip(position, 0.0, 1.0)
        return self.milthrust * (i + (1.0 - i) * m * x * x)


def engine_file(aircraft_xml: str | Path, name: str) -> Path | None:
    """Where JSBSim finds engine ``name`` of an aircraft file: the aircraft's ``Engines/``
    folder, else the root's ``engine/`` (``ROOT/aircraft/NAME/NAME.xml``); None if absent."""
    xml = Path(aircraft_xml)
    for p in (xml.parent / "Engines" / f"{name}.xml",
              xml.parent.parent.parent / "engine" / f"{name}.xml"):
        if p.is_file():
            return p
    return None


def read_turbine(path: str | Path) -> TurbineEngine | None:
    """The turbine engine of ``path``, or None when the file is another kind of engine."""
    root = parse_xml(path)
    if root.tag != "turbine_engine":
        return None
    mt = root.find("milthrust")
    if mt is None:
        raise root.error("a <turbine_engine> needs <milthrust>", field="milthrust")
    fs = {f.get("name"): f for f in root.findall("function")}
    missing = [n for n in ("IdleThrust", "MilThrust") if n not in fs]
    if missing:
        raise root.error(f"the turbine engine has no {' or '.join(missing)} table; flightdyn "
                         "reads the thrust from them", field="function")
    idle, mil = read_function(fs["IdleThrust"]), read_function(fs["MilThrust"])
    for f in (idle, mil):
        extra = sorted(properties_used(f, {}) - set(_ENGINE_PROPERTIES))
        if extra:
            raise InputError(f"engine function {f.name!r} reads {', '.join(extra)}; flightdyn "
                             f"gives it {', '.join(_ENGINE_PROPERTIES)} only",
                             file=f.file, line=f.line)
    return TurbineEngine(root.get("name", Path(path).stem) or Path(path).stem, str(path),
                         mt.number(), idle, mil)


@dataclass(frozen=True)
class NoThrust:
    """The thrust model of an aircraft whose engines are in its aero model (zero)."""

    note: str = ""

    def loads(self, throttle, rho):
        z = 0.0 * np.asarray(throttle, dtype=float)
        return np.array([z, z, z]), np.array([z, z, z])


@dataclass(frozen=True, eq=False)
class PoweredTableAero:
    """:class:`TableAero` plus turbine thrust: each engine (TurbineEngine, body-axis
    position relative to the cg [m], unit thrust axis) at throttle position
    ``gain`` x controls[3]."""

    aero: TableAero
    engines: tuple
    gain: float = 1.0

    def thrust(self, x, throttle):
        """Body force [N] and moment [N m] of the engines at state x."""
        V = np.sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2])
        h = -x[-1]
        mach = V / speed_of_sound_table(h)
        hd = h / FT
        pos = self.gain * throttle
        F = 0.0
        M = 0.0
        cache: dict[str, object] = {}
        for eng, r, axis in self.engines:
            if eng.file not in cache:
                cache[eng.file] = eng.thrust_lbf(pos, mach, hd) * LBF
            T = cache[eng.file]
            f = np.multiply.outer(axis, T) if np.ndim(T) else np.asarray(axis) * T
            F = F + f
            M = M + np.cross(np.asarray(r), f, axis=0)
        return F, M

    def loads(self, x: np.ndarray, controls: np.ndarray, rho: np.ndarray) -> AeroLoads:
        a = self.aero.loads(x, controls, rho)
        F, M = self.thrust(np.asarray(x, dtype=float), np.asarray(controls, dtype=float)[3])
        return AeroLoads(a.force + F, a.moment + M, a.accel_matrix)
