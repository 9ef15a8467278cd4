"""A JSBSim aircraft file read into SI values and frozen function trees: ``<metrics>``,
``<mass_balance>``, the thrusters of ``<propulsion>`` and the ``<aerodynamics>`` section.

JSBSim's conventions (JSBSim Reference Manual, "Configuration files" and "Axes";
FGMassBalance, FGAerodynamics, FGPropulsion of its source):

* Locations are in the *structural* frame: x aft, y right, z up, default unit inches. A
  point's body-axis position relative to the cg is (-(x - x_cg), y - y_cg, -(z - z_cg))
  (FGMassBalance::StructuralToBody).
* Unit attributes convert to SI with :data:`UNITS` (``FT``, ``IN``, ``M``, ``FT2``, ``M2``,
  ``LBS``, ``KG``, ``SLUG``, ``SLUG*FT2``, ``KG*M2``, ``DEG``, ``RAD``); a missing unit is
  JSBSim's default for the element (FT2 for areas, FT for lengths, IN for locations, LBS
  for weights, SLUG*FT2 for inertias).
* Inertia: the products ``ixy``, ``ixz``, ``iyz`` are the negated integrals unless
  ``negated_crossproduct_inertia="false"``; the body-axis tensor is
  [[ixx, -ixy, ixz], [-ixy, iyy, -iyz], [ixz, -iyz, izz]] (structural to body flips x and
  z), else the signs of the products are reversed (FGMassBalance::ReadInertiaMatrix).
* The total mass is the empty weight at the ``CG`` location plus the point masses and the
  fuel tanks' contents; the tensor about the total cg adds each of them (the empty mass
  too) as a point mass by the parallel-axis theorem (FGMassBalance::Run, GetPointmassInertia).
  A tank with a ``<radius>`` adds (2/5) m r^2 about each axis (a sphere of fuel; JSBSim's
  FGTank inertia, which the tests check against JSBSim's ``inertia/*`` properties for the
  c172x). Not read: a point mass's own inertia (``<form>``), a tank's length or solid-fuel
  grain, stated in :attr:`MassBalance.notes`.
* Aerodynamics: each ``<axis>`` sums its functions; the axes are LIFT/DRAG/SIDE (wind
  axes), X/Y/Z (body) or AXIAL/SIDE/NORMAL (body, X = -AXIAL, Z = -NORMAL), with the
  moments ROLL/PITCH/YAW in body axes about the aerodynamic reference point ``AERORP``
  (FGAerodynamics::Run). Functions outside the axes are named properties the axes may use.

Ignored, and listed in :attr:`Aerodynamics.ignored`: ``alphalimits`` and
``hysteresis_limits`` (JSBSim's stall hysteresis flag ``aero/stall-hyst-norm`` is then a
held property, see :mod:`flightdyn.jsbsim.table_model`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..frozen import freeze_fields
from ..units import DEG, FT, LBM, SLUG
from .xml_functions import Function, XmlElement, parse_xml, read_function

__all__ = [
    "FORCE_AXES",
    "MOMENT_AXES",
    "UNITS",
    "Aerodynamics",
    "Airframe",
    "MassBalance",
    "Metrics",
    "Thruster",
    "read_airframe",
    "structural_to_body",
]

#: JSBSim unit attribute -> factor to SI (m, m^2, kg, kg m^2, rad); FT, LBM, SLUG and DEG
#: are :mod:`flightdyn.units`' exact definitions.
UNITS = {"FT": FT, "IN": FT / 12.0, "M": 1.0, "KM": 1000.0, "FT2": FT * FT,
         "IN2": (FT / 12.0) ** 2, "M2": 1.0, "LBS": LBM, "KG": 1.0, "SLUG": SLUG,
         "SLUG*FT2": SLUG * FT * FT, "KG*M2": 1.0, "DEG": DEG, "RAD": 1.0}

#: The force-axis systems: axis names in the order of the native force vector.
FORCE_AXES = {"LIFT_DRAG": ("DRAG", "SIDE", "LIFT"), "BODY": ("X", "Y", "Z"),
              "AXIAL_NORMAL": ("AXIAL", "SIDE", "NORMAL")}
MOMENT_AXES = ("ROLL", "PITCH", "YAW")
_IGNORED = ("alphalimits", "hysteresis_limits", "description", "documentation")


def _si(el: XmlElement, default: str) -> float:
    unit = (el.get("unit") or default).upper()
    if unit not in UNITS:
        raise el.error(f"unit {unit!r} is not one this reader converts; known: "
                       f"{', '.join(UNITS)}", field=f"{el.tag}.unit")
    return el.number() * UNITS[unit]


def _child_si(el: XmlElement, tag: str, default: str, required: bool = True) -> float:
    c = el.find(tag)
    if c is None:
        if required:
            raise el.error(f"<{el.tag}> needs <{tag}>", field=tag)
        return 0.0
    return _si(c, default)


def _location(el: XmlElement) -> np.ndarray:
    """A ``<location>`` in the structural frame [m] (default unit IN)."""
    unit = el.get("unit") or "IN"
    out = []
    for tag in ("x", "y", "z"):
        c = el.find(tag)
        if c is None:
            out.append(0.0)
            continue
        if unit.upper() not in UNITS:
            raise el.error(f"unit {unit!r} is not one this reader converts", field="unit")
        out.append(c.number() * UNITS[unit.upper()])
    return np.array(out)


def _floats(a) -> tuple[float, ...]:
    return tuple(float(v) for v in a)


def structural_to_body(r: np.ndarray, cg: np.ndarray) -> np.ndarray:
    """Body-axis position [m] of a structural-frame point r relative to the cg
    (FGMassBalance::StructuralToBody: x aft -> forward, z up -> down)."""
    d = np.asarray(r, dtype=float) - np.asarray(cg, dtype=float)
    return np.array([-d[0], d[1], -d[2]])


def _point_inertia(m: float, r: np.ndarray) -> np.ndarray:
    """Inertia tensor of a point mass m [kg] at body position r [m] (parallel-axis theorem,
    FGMassBalance::GetPointmassInertia)."""
    x, y, z = r
    return m * np.array([[y * y + z * z, -x * y, -x * z], [-x * y, x * x + z * z, -y * z],
                         [-x * z, -y * z, x * x + y * y]])


@dataclass(frozen=True)
class Metrics:
    """Reference geometry: wing area S [m^2], span b [m], mean chord c [m] and the
    aerodynamic reference point (structural frame) [m]."""

    S: float
    b: float
    c: float
    aero_rp: tuple[float, float, float]


@dataclass(frozen=True)
class MassBalance:
    """Mass [kg], cg (structural frame) [m] and body-axis inertia tensor about the cg
    [kg m^2] with the fuel of the file's tank contents; ``empty_mass`` [kg]."""

    mass: float
    cg: tuple[float, float, float]
    inertia: tuple[tuple[float, float, float], ...]
    empty_mass: float
    notes: tuple[str, ...] = ()


@dataclass(frozen=True)
class Thruster:
    """A thruster: location (structural frame) [m], pitch and yaw of its axis [rad], the
    engine and thruster file names."""

    location: tuple[float, float, float]
    pitch: float
    yaw: float
    engine: str
    thruster: str


@dataclass(frozen=True)
class Aerodynamics:
    """The ``<aerodynamics>`` section: named functions (all, by property name), the axes
    (name -> functions summed), the force-axis system (a key of :data:`FORCE_AXES`), the
    ignored elements as (tag, line) and the ``<property value=...>`` declarations (name ->
    initial value, held unless given otherwise)."""

    functions: dict
    axes: dict
    force_axes: str
    ignored: tuple[tuple[str, int], ...]
    declared: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        freeze_fields(self, 'functions', 'axes', 'declared')  # read-only, all the way down


@dataclass(frozen=True)
class Airframe:
    """What the reader takes from one JSBSim aircraft file."""

    name: str
    file: str
    metrics: Metrics
    mass: MassBalance
    thrusters: tuple[Thruster, ...]
    aero: Aerodynamics


def _read_metrics(el: XmlElement) -> Metrics:
    S = _child_si(el, "wingarea", "FT2")
    b = _child_si(el, "wingspan", "FT")
    c = _child_si(el, "chord", "FT")
    for name, v in (("wingarea", S), ("wingspan", b), ("chord", c)):
        if not v > 0:
            raise el.error(f"<{name}> must be positive, got {v!r}", field=name)
    rp = next((loc for loc in el.findall("location") if loc.get("name") == "AERORP"), None)
    if rp is None:
        raise el.error("<metrics> needs <location name=\"AERORP\">", field="location")
    return Metrics(S, b, c, _floats(_location(rp)))


def _inertia_xml(el: XmlElement) -> np.ndarray:
    i = {t: _child_si(el, t, "SLUG*FT2", required=False)
         for t in ("ixx", "iyy", "izz", "ixy", "ixz", "iyz")}
    s = -1.0 if el.get("negated_crossproduct_inertia") == "false" else 1.0
    return np.array([[i["ixx"], -s * i["ixy"], s * i["ixz"]],
                     [-s * i["ixy"], i["iyy"], -s * i["iyz"]],
                     [s * i["ixz"], -s * i["iyz"], i["izz"]]])


def _read_mass(el: XmlElement, tanks: list[XmlElement]) -> MassBalance:
    empty = _child_si(el, "emptywt", "LBS")
    if not empty > 0:
        raise el.error(f"<emptywt> must be positive, got {empty!r}", field="emptywt")
    cg_el = next((loc for loc in el.findall("location") if loc.get("name") == "CG"), None)
    if cg_el is None:
        raise el.error("<mass_balance> needs <location name=\"CG\">", field="location")
    points = [(empty, _location(cg_el))]
    notes = []
    for pm in el.findall("pointmass"):
        w, loc = pm.find("weight"), pm.find("location")
        if w is None or loc is None:
            raise pm.error("a <pointmass> needs <weight> and <location>")
        points.append((_si(w, "LBS"), _location(loc)))
        if pm.find("form") is not None:
            notes.append(f"point mass {pm.get('name', '')!r}: its own inertia (<form>) is not "
                         "read")
    J = _inertia_xml(el)
    for t in tanks:
        cont, loc = t.find("contents"), t.find("location")
        if cont is None or loc is None:
            continue
        mt = _si(cont, "LBS")
        points.append((mt, _location(loc)))
        if t.find("radius") is not None:
            # a tank with a radius is a sphere: (2/5) m r^2 about every axis
            J = J + 0.4 * mt * _si(t.find("radius"), "IN") ** 2 * np.eye(3)
            if t.find("length") is not None or t.find("grain_config") is not None:
                notes.append("a tank's <length> or <grain_config> is not read (sphere of its "
                             "radius)")
    m = sum(p[0] for p in points)
    cg = sum(p[0] * p[1] for p in points) / m
    for mi, r in points:
        J = J + _point_inertia(mi, structural_to_body(r, cg))
    return MassBalance(float(m), _floats(cg), tuple(_floats(row) for row in J), float(empty), tuple(dict.fromkeys(notes)))


def _read_thrusters(prop: XmlElement | None) -> tuple[Thruster, ...]:
    out = []
    for eng in (prop.findall("engine") if prop is not None else ()):
        th = eng.find("thruster")
        if th is None:
            raise eng.error("an <engine> needs a <thruster>")
        loc = th.find("location")
        if loc is None:
            raise th.error("a <thruster> needs a <location>")
        orient = th.find("orient")
        pitch = yaw = 0.0
        if orient is not None:
            unit = (orient.get("unit") or "RAD").upper()
            k = UNITS.get(unit)
            if k is None or unit not in ("DEG", "RAD"):
                raise orient.error(f"orient unit must be DEG or RAD, got {unit!r}")
            pitch = orient.find("pitch").number() * k if orient.find("pitch") is not None else 0.0
            yaw = orient.find("yaw").number() * k if orient.find("yaw") is not None else 0.0
        out.append(Thruster(_floats(_location(loc)), pitch, yaw, eng.get("file", ""),
                            th.get("file", "")))
    return tuple(out)


def _read_aero(el: XmlElement) -> Aerodynamics:
    if el.get("file"):
        raise el.error("an <aerodynamics file=...> include is not read; put the section in "
                       "the aircraft file", field="aerodynamics.file")
    functions: dict[str, Function] = {}
    axes: dict[str, tuple[Function, ...]] = {}
    declared: dict[str, float] = {}
    ignored = []

    def add(f: Function):
        if f.name:
            functions[f.name] = f

    for c in el.children:
        if c.tag == "function":
            add(read_function(c))
        elif c.tag == "axis":
            name = (c.get("name") or "").upper()
            known = set(MOMENT_AXES).union(*FORCE_AXES.values())
            if name not in known:
                raise c.error(f"axis {name!r} unknown; JSBSim's axes: {', '.join(sorted(known))}",
                              field="axis.name")
            if c.get("frame") not in (None, "", "BODY") or c.get("unit"):
                raise c.error("axis attributes frame/unit are not supported (body-axis moments, "
                              "lbf and lbf ft, as JSBSim's default)", field="axis")
            fs = []
            for f in c.children:
                if f.tag == "function":
                    fs.append(read_function(f))
                    add(fs[-1])
                elif f.tag not in _IGNORED:
                    raise f.error(f"<{f.tag}> in an <axis> is not supported (only <function>)")
            axes[name] = axes.get(name, ()) + tuple(fs)
        elif c.tag == "property":
            # a declared property with its initial value (default 0): held unless set
            try:
                declared[c.text] = float(c.get("value", "0") or 0.0)
            except ValueError:
                raise c.error(f"a declared property's value must be a number, got "
                              f"{c.get('value')!r}", field="property.value") from None
        elif c.tag in _IGNORED:
            if c.tag not in ("description", "documentation"):
                ignored.append((c.tag, c.line))
        else:
            raise c.error(f"<{c.tag}> in <aerodynamics> is not supported; supported: function, "
                          f"axis, property; ignored: alphalimits, hysteresis_limits")
    forces = {n for n in axes if n not in MOMENT_AXES}
    systems = [k for k, names in FORCE_AXES.items() if forces <= set(names)]
    if not systems:
        raise el.error(f"the force axes {sorted(forces)} mix JSBSim's axis systems "
                       "(LIFT/DRAG/SIDE, X/Y/Z or AXIAL/SIDE/NORMAL)", field="axis")
    return Aerodynamics(functions, axes, systems[0], tuple(ignored), declared)


def read_airframe(xml: str | Path) -> Airframe:
    """Read a JSBSim aircraft file (``fdm_config``) into an :class:`Airframe`."""
    root = parse_xml(xml)
    if root.tag != "fdm_config":
        raise root.error(f"a JSBSim aircraft file has an <fdm_config> root, got <{root.tag}>")
    parts = {}
    for tag in ("metrics", "mass_balance", "aerodynamics"):
        el = root.find(tag)
        if el is None:
            raise root.error(f"the aircraft file has no <{tag}>", field=tag)
        parts[tag] = el
    prop = root.find("propulsion")
    if prop is not None and prop.get("file"):
        raise prop.error("a <propulsion file=...> include is not read", field="propulsion.file")
    tanks = list(prop.findall("tank")) if prop is not None else []
    return Airframe(name=root.get("name", Path(xml).stem) or Path(xml).stem, file=str(xml),
                    metrics=_read_metrics(parts["metrics"]),
                    mass=_read_mass(parts["mass_balance"], tanks),
                    thrusters=_read_thrusters(prop), aero=_read_aero(parts["aerodynamics"]))

