"""One sweep point: trim, linearise, modes, handling-qualities levels, static margin.

:class:`SweepSpec` is the whole request (target, axes, Monte Carlo, rating), a frozen,
picklable value sent once to every worker. :func:`evaluate_chunk` computes the rows of a
list of point ids; each row depends on its point alone (its model is built from the point's
values, its random draw seeded by its sample), so a table is the same whether it is
computed in one process, a pool or a Dask cluster, in any chunking (tested bitwise).

A target kind is a :class:`PointKind` in :data:`KINDS`, chosen by :func:`kind_of` from the
target's text: ``'nonlinear'`` (the 6-DOF model of a catalogue aircraft, an aircraft file
or a geometry's estimate: :mod:`flightdyn.eom`) and ``'jsbsim'`` (a JSBSim aircraft,
``jsbsim:NAME``, a JSBSim folder or XML file: JSBSim's own trim, flightdyn's central
differences through the FDM, :mod:`flightdyn.jsbsim`). Another source of trimmed linear
models plugs in as a kind with the same two methods (``columns``, ``evaluate``: trim,
linearise, then :func:`_modes_and_levels` on its Linearization-like result), entered in
:data:`KINDS` in this module (every worker imports it, so the kind exists wherever a chunk
runs; the kind imports its own module lazily); :data:`PENDING` names a prefix whose kind
is not there yet, and such a target is refused, naming what is valid.

A point that does not trim is a row with ``trimmed`` False and the trim's reason in
``status``; a point that fails for another reason (outside the atmosphere, a model that
cannot be built) is a row with the error in ``status``: no point is dropped.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Protocol

import numpy as np

from ..errors import FlightdynError, InputError
from .grid import Axis, grid_shape, point_values

__all__ = ["SweepSpec", "PointKind", "KINDS", "kind_of", "evaluate_chunk", "columns",
           "MODE_COLUMNS", "JSBSIM_NOT_APPLICABLE"]


@dataclass(frozen=True)
class SweepSpec:
    """A sweep request (SI values; see :func:`flightdyn.sweep.sweep` for the meaning)."""

    target: str
    axes: tuple[Axis, ...]
    derivatives: str | None = None
    perturb: tuple[tuple[str, float], ...] = ()
    seed: int = 0
    aircraft_class: str | None = None
    category: str | None = None
    specification: str = "MIL-F-8785C"
    static_margin: bool = False
    cg_reference: float | None = None

    @property
    def shape(self) -> tuple[int, ...]:
        return grid_shape(self.axes)

    @property
    def n_points(self) -> int:
        return math.prod(self.shape)

    def axis(self, kind: str) -> Axis | None:
        return next((a for a in self.axes if a.kind == kind), None)

    def to_dict(self) -> dict:
        d = asdict(self)
        d["axes"] = [a.to_dict() for a in self.axes]
        d["perturb"] = [list(p) for p in self.perturb]
        return d


class PointKind(Protocol):
    """How the points of one kind of target are computed."""

    def columns(self, spec: SweepSpec) -> list[str]:
        """The result columns (with units) after the axis columns."""

    def evaluate(self, spec: SweepSpec, values: dict) -> dict:
        """The result columns of one point (``values``: axis kind or field -> value)."""


#: Mode columns: (mode, quantity, column name with unit).
MODE_COLUMNS = (
    ("short_period", "natural_frequency", "short_period_frequency [rad/s]"),
    ("short_period", "damping_ratio", "short_period_damping [-]"),
    ("phugoid", "natural_frequency", "phugoid_frequency [rad/s]"),
    ("phugoid", "damping_ratio", "phugoid_damping [-]"),
    ("dutch_roll", "natural_frequency", "dutch_roll_frequency [rad/s]"),
    ("dutch_roll", "damping_ratio", "dutch_roll_damping [-]"),
    ("roll", "time_constant", "roll_time_constant [s]"),
    ("spiral", "time_constant", "spiral_time_constant [s]"),
    ("spiral", "eigenvalue", "spiral_eigenvalue [1/s]"),
    ("roll_spiral", "natural_frequency", "roll_spiral_frequency [rad/s]"),
    ("roll_spiral", "damping_ratio", "roll_spiral_damping [-]"),
)

_TRIM_COLUMNS = ("trimmed", "status", "airspeed [m/s]", "alpha [rad]", "theta [rad]",
                 "phi [rad]", "eta [rad]", "xi [rad]", "zeta [rad]", "throttle [-]",
                 "load_factor [-]", "residual_force [m/s^2]", "residual_moment [rad/s^2]",
                 "trim_evaluations [-]")


class NonlinearPoints:
    """Points of the flightdyn 6-DOF model (catalogue aircraft, aircraft or geometry file)."""

    def columns(self, spec: SweepSpec) -> list[str]:
        from ..handling.report import CRITERIA
        cols = list(_TRIM_COLUMNS) + [c for _, _, c in MODE_COLUMNS]
        if spec.aircraft_class:
            cols += ["level [-]"] + [f"level_{n} [-]" for n in CRITERIA]
        if spec.static_margin:
            cols.append("static_margin [MAC]")
        cols += [f"{name}_factor [-]" for name, _ in spec.perturb]
        return cols

    def evaluate(self, spec: SweepSpec, values: dict) -> dict:
        from ..atmosphere import speed_of_sound
        from ..eom.linearize import linearize
        from ..eom.trim import parse_condition, trim
        from .variants import base_model, point_model, static_margin
        sets = tuple((a.field, values[a.field], a.unit) for a in spec.axes if a.kind == "set")
        base, h_ref, _ = base_model(spec.target, spec.derivatives, sets)
        model, factors = point_model(
            base, mass=values.get("mass"), cg=values.get("cg"),
            cg_ref=spec.cg_reference if spec.cg_reference is not None else h_ref,
            perturb=spec.perturb, seed=spec.seed, sample=values.get("sample"))
        out: dict = {f"{n}_factor [-]": f for n, f in factors.items()}
        h = values.get("altitude", base.reference["altitude"])
        if "mach" in values:
            V = values["mach"] * float(speed_of_sound(h))
        else:
            V = values.get("speed", base.reference["airspeed"])
        out["airspeed [m/s]"] = float(V)
        if spec.static_margin:
            out["static_margin [MAC]"] = static_margin(model)
        res = trim(model, parse_condition(values.get("condition", "level")), airspeed=V,
                   altitude=h, raise_on_failure=False)
        r = res.residuals
        out.update({"trimmed": bool(res.converged), "status": res.message,
                    "alpha [rad]": math.atan2(res.x[2], res.x[0]), "theta [rad]": res.x[7],
                    "phi [rad]": res.x[6], "eta [rad]": res.u[0], "xi [rad]": res.u[1],
                    "zeta [rad]": res.u[2], "throttle [-]": res.u[3],
                    "load_factor [-]": res.load_factor,
                    "residual_force [m/s^2]": max(abs(r[k]) for k in ("u_dot", "v_dot", "w_dot")
                                                  if k in r) if r else math.nan,
                    "residual_moment [rad/s^2]": max(abs(r[k]) for k in ("p_dot", "q_dot",
                                                                         "r_dot") if k in r)
                    if r else math.nan,
                    "trim_evaluations [-]": float(res.iterations)})
        if not res.converged:
            return out
        lin = linearize(model, res.x, res.u)
        out.update(_modes_and_levels(spec, lin))
        return out


def _modes_and_levels(spec: SweepSpec, lin) -> dict:
    from ..handling.criteria import mode_roots, n_alpha, rate_roots
    from ..linear.modes import eigen_analysis
    out: dict = {}
    analyses = [eigen_analysis(lin.longitudinal), eigen_analysis(lin.lateral)]
    for mode, quantity, col in MODE_COLUMNS:
        m = _first(analyses, mode)
        if m is None:
            continue
        v = m.eigenvalue.real if quantity == "eigenvalue" else getattr(m, quantity)
        if v is not None:
            out[col] = float(v)
    if spec.aircraft_class:
        roots = {}
        for a in analyses:
            roots.update(mode_roots(a))
        rep = rate_roots(roots, spec.aircraft_class, spec.category,
                         n_alpha=n_alpha(lin.longitudinal), specification=spec.specification)
        out["level [-]"] = float(rep.level) if rep.level is not None else math.nan
        for c in rep.criteria:
            out[f"level_{c.name} [-]"] = float(c.level)
    return out


def _first(analyses, mode: str):
    for a in analyses:
        found = a.modes_named(mode)
        if found:
            return found[0]
    return None


#: The request's options that change flightdyn's own model of an aircraft and so do not
#: apply to a JSBSim aircraft (JSBSim's XML is the model): SweepSpec field -> flag.
JSBSIM_NOT_APPLICABLE = {"cg": "--cg", "cg_reference": "--cg-ref", "set": "--set",
                         "perturb": "--perturb", "derivatives": "--derivatives",
                         "static_margin": "--static-margin"}

_JSBSIM_COLUMNS = ("weight [N]", "fuel [N]", "coupling [-]")


class JSBSimPoints:
    """Points of a JSBSim aircraft: JSBSim's trim at the point's altitude, speed (TAS or
    Mach), weight (the mass axis times g0, reached by the fuel within the tanks' capacity)
    and condition (level, climb/descent:GAMMA, turn:BANK), then flightdyn's central
    differences through the FDM (:func:`flightdyn.jsbsim.linearize.linearize`, as ``modes
    jsbsim:NAME``), modes and levels.

    One FDM a point, opened in the process that computes it (an ``FGFDMExec`` is not
    picklable, so nothing of JSBSim's travels between processes). Re-using one FDM across
    a chunk's points was measured and is not reproducible: JSBSim's trim starts from the
    state the previous point left (controls, FCS filters), and the linearisations of the
    B747 and c172x then differed from a fresh FDM's by 1e-15 (trim angles) to 1e-6 (A
    entries) -- a table would depend on the chunking; ``reset_to_initial_conditions`` with
    every property restored did not make them equal either, and costs more (0.4 s) than
    loading the aircraft again (7-11 ms of a 15-28 ms point: docs/performance.md).
    """

    #: Points below which a local sweep runs in this process: a JSBSim point costs 15-28
    #: ms (benchmarks/bench_sweep_jsbsim.py), so a second worker saves 8-14 ms a point and
    #: a pool's start (about 1.5 s: docs/performance.md) pays from about a hundred points
    #: when a second core is free.
    pool_min_points = 100

    def columns(self, spec: SweepSpec) -> list[str]:
        from ..handling.report import CRITERIA
        cols = list(_TRIM_COLUMNS) + list(_JSBSIM_COLUMNS) + [c for _, _, c in MODE_COLUMNS]
        if spec.aircraft_class:
            cols += ["level [-]"] + [f"level_{n} [-]" for n in CRITERIA]
        return cols

    def evaluate(self, spec: SweepSpec, values: dict) -> dict:
        from ..jsbsim.session import JSBSimCondition, open_session, quiet
        from ..jsbsim.target import condition_angles
        from ..units import G0
        gamma, bank = condition_angles(values.get("condition", "level"))
        mass = values.get("mass")
        cond = JSBSimCondition(altitude=values["altitude"], airspeed=values.get("speed"),
                               mach=values.get("mach"), gamma=gamma, bank=bank,
                               weight=None if mass is None else mass * G0)
        s = open_session(spec.target)
        try:
            return self._trim_and_rate(spec, s, cond)
        finally:  # JSBSim's destructor may write (an aircraft's output files): quietly, now
            with quiet():
                s.fdm = None

    def _trim_and_rate(self, spec: SweepSpec, s, cond) -> dict:
        from ..jsbsim.linearize import linearize
        bank = cond.bank
        s.set_condition(cond)
        t = s.trim(strict=False)
        r = t.residual
        turn = "turn trim" if bank else "full trim"
        out = {"trimmed": bool(t.converged),
               "status": f"trimmed by JSBSim ({turn})" if t.converged
               else f"JSBSim's {turn} did not converge: {t.message or 'no reason given'}",
               "airspeed [m/s]": t.airspeed, "alpha [rad]": t.alpha, "theta [rad]": t.theta,
               "phi [rad]": t.phi, "eta [rad]": t.elevator_position,
               "xi [rad]": _surface(s, "fcs/left-aileron-pos-rad"),
               "zeta [rad]": _surface(s, "fcs/rudder-pos-rad"),
               "throttle [-]": float(np.mean(t.throttle)) if t.throttle else math.nan,
               "load_factor [-]": _load_factor(s, t),
               "residual_force [m/s^2]": max(abs(r[k]) for k in ("udot", "vdot", "wdot")),
               "residual_moment [rad/s^2]": max(abs(r[k]) for k in ("pdot", "qdot", "rdot")),
               "weight [N]": t.weight, "fuel [N]": t.fuel}
        if not t.converged:
            return out
        lin = linearize(s)
        out["coupling [-]"] = float(lin.coupling["largest"])
        out.update(_modes_and_levels(spec, lin))
        return out


def _load_factor(session, t) -> float:
    """n = -(F . z_s) / W as :func:`flightdyn.eom.trim.normal_load_factor` (Cook, 2nd ed.,
    chapter 8), from JSBSim's total non-gravitational body forces ``forces/fb[xz]-total-lbs``
    (aerodynamics, propulsion, ground) and the weight at the trim's local gravity
    (``inertia/mass-slugs`` times ``accelerations/gravity-ft_sec2``: JSBSim's
    ``inertia/weight-lbs`` is at standard gravity, 0.4 % more at 40,000 ft)."""
    fx, fz = session.get("forces/fbx-total-lbs"), session.get("forces/fbz-total-lbs")
    w = session.get("inertia/mass-slugs") * session.get("accelerations/gravity-ft_sec2")
    return (fx * math.sin(t.alpha) - fz * math.cos(t.alpha)) / w


def _surface(session, prop: str) -> float:
    return session.get(prop) if session.has(prop) else math.nan


#: The shipped target kinds.
KINDS: dict[str, PointKind] = {"nonlinear": NonlinearPoints(), "jsbsim": JSBSimPoints()}

#: Target prefixes of kinds another module provides, refused until registered in KINDS:
#: prefix -> (kind, why), e.g. ``{"xplane:": ("xplane", "... are not yet a sweep target")}``.
PENDING: dict[str, tuple[str, str]] = {}


def kind_of(target: str) -> str:
    """The kind of points of ``target`` (a key of :data:`KINDS`): 'jsbsim' for a JSBSim
    aircraft (``jsbsim:NAME``, a JSBSim folder or XML file), else 'nonlinear'."""
    from ..jsbsim.paths import is_jsbsim_target
    if "jsbsim" in KINDS and is_jsbsim_target(str(target)):
        return "jsbsim"
    for prefix, (kind, why) in PENDING.items():
        if str(target).lower().startswith(prefix):
            if kind in KINDS:
                return kind
            raise InputError(f"{target}: {why}; valid targets: a catalogue name, an aircraft "
                             "file, a geometry file or shipped geometry", field="target")
    return "nonlinear"


def columns(spec: SweepSpec) -> list[str]:
    """Every column of the table, in order: point id, the axes, the results."""
    return (["point"] + [a.column for a in spec.axes]
            + KINDS[kind_of(spec.target)].columns(spec))


def _values(spec: SweepSpec, point: int) -> dict:
    vals = point_values(spec.axes, spec.shape, point)
    out = {}
    for a, v in zip(spec.axes, vals):
        key = a.field if a.kind == "set" else ("mach" if a.column == "mach [-]" else a.kind)
        out[key] = v
    return out


def evaluate_chunk(spec: SweepSpec, points) -> list[dict]:
    """The rows of ``points`` (ids): every column of :func:`columns`, NaN where a value
    does not exist (a mode not identified, a criterion not evaluated, a point not trimmed).
    """
    kind = KINDS[kind_of(spec.target)]
    cols = columns(spec)
    rows = []
    for p in points:
        p = int(p)
        row = dict.fromkeys(cols, math.nan)
        row["point"] = p
        vals = point_values(spec.axes, spec.shape, p)
        for a, v in zip(spec.axes, vals):
            row[a.column] = v
        row["trimmed"] = False
        try:
            row.update(kind.evaluate(spec, _values(spec, p)))
        except (FlightdynError, ValueError, ArithmeticError, np.linalg.LinAlgError) as exc:
            row["status"] = f"error: {getattr(exc, 'message', None) or exc}"
        rows.append(row)
    return rows
