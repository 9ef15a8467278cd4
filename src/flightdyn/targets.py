"""Resolve what a user names -- a catalogue aircraft, a TOML aircraft file or a .m
model file -- into named linear models. Public layer: used by the CLI and by
notebooks (``flightdyn.targets.load_models('b747-fc5')``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from .aircraft import Aircraft
from .errors import InputError
from .linear.statespace import StateSpace

__all__ = ["Target", "load_target", "load_models"]


@dataclass(frozen=True)
class Target:
    """What a TARGET argument named: an aircraft (catalogue or file) or a bare model."""

    label: str
    kind: str  # 'catalogue', 'aircraft-file', 'matrix-file', 'geometry-file', 'geometry', 'jsbsim'
    aircraft: Aircraft | None = None
    model: StateSpace | None = None
    models: dict = field(default_factory=dict)
    #: how the derivatives were obtained: 'published' (catalogue or aircraft file, as
    #: given), an estimation method ('first-principles'), or None for a bare model
    method: str | None = None
    #: the :class:`flightdyn.estimation.GeometryEstimate` when the derivatives were estimated
    estimate: object | None = None
    #: the :class:`flightdyn.jsbsim.linearize.JSBSimLinearization` of a JSBSim aircraft
    linearization: object | None = None

    def __repr__(self) -> str:
        models = ", ".join(f"{k} {m.states}" for k, m in self.models.items())
        how = f", derivatives {self.method}" if self.method else ""
        return f"Target({self.label!r}, {self.kind}{how}; models: {models or 'none'})"

#: What ``method`` may be: the derivatives as published/given, or estimated from geometry.
METHODS = ("published", "first-principles", "datcom")
#: The CLI's word for the given set (``--derivatives catalogue``), accepted here too so that
#: the command line and the Python API speak one vocabulary; it is stored as 'published'.
METHOD_ALIASES = {"catalogue": "published"}


def _from_estimate(est, label: str, kind: str, model_options) -> Target:
    ac = est.aircraft
    return Target(label=label, kind=kind, aircraft=ac, models=ac.models(**model_options),
                  method=est.method, estimate=est)


def _from_jsbsim(target: str, jsbsim, method, model_options) -> Target:
    """A JSBSim aircraft (``jsbsim:NAME``, folder or XML file) trimmed and linearised at
    the condition of ``jsbsim`` (:class:`flightdyn.jsbsim.target.JSBSimOptions`)."""
    if jsbsim is None:
        raise InputError("a JSBSim aircraft is trimmed and linearised by JSBSim at a flight "
                         "condition: the linear commands (modes, model, response, tf, "
                         "handling, sas, derivatives, compare) take it with --altitude and "
                         "--speed (e.g. --altitude '40000 ft' --speed '0.8 mach'; in Python "
                         "load_target(..., jsbsim=JSBSimOptions(JSBSimCondition(...)))); trim, "
                         "linearize and simulate fly flightdyn's own 6-DOF, which needs the "
                         "aircraft's aerodynamics as tables (docs/jsbsim.md)")
    if method not in (None, "published"):
        raise InputError("--derivatives does not apply to a JSBSim aircraft: its models come "
                         "from linearising JSBSim's FDM")
    from .jsbsim.target import load as load_jsbsim
    from .linear.builder import to_beta_form
    lin = load_jsbsim(target, jsbsim)
    models = dict(lin.models)
    if model_options.get("state") == "beta":
        models["lateral"] = to_beta_form(models["lateral"])
    return Target(label=lin.trim.aircraft, kind="jsbsim", models=models, method="jsbsim",
                  linearization=lin)


def load_target(target: str, *, axis: str | None = None, method: str | None = None,
                jsbsim=None, **model_options) -> Target:
    """Resolve ``target`` and build its models.

    Parameters
    ----------
    target : str
        Catalogue name (``'b747-fc5'``), a ``.toml`` aircraft file or a ``.m``
        matrix file.
    axis : str, optional
        For a .m file: 'longitudinal', 'lateral' or 'model' (else inferred).
    method : str, optional
        ``'catalogue'`` or ``'published'`` (the derivatives of the catalogue entry or
        aircraft file) or
        ``'first-principles'`` (estimate them from a geometry file or a shipped
        geometry, course chapter 5; longitudinal only) or ``'datcom'`` (DATCOM methods,
        course chapters 6-7; longitudinal and lateral). Default: published for aircraft, first-principles
        for a geometry file.
    jsbsim : flightdyn.jsbsim.target.JSBSimOptions, optional
        For a JSBSim aircraft (``jsbsim:NAME``, a JSBSim aircraft folder or XML file):
        the flight condition, ``bare_airframe`` and the linearisation route (required for
        such a target, refused for any other).
    model_options
        Passed to :meth:`Aircraft.models` (``pitch_gravity``, ``kinematics``,
        ``state``, ``heading``); for a JSBSim aircraft only ``state`` applies (the
        kinematics are the FDM's Euler angles, the pitch gravity the FDM's own).

    Returns
    -------
    Target
        ``models`` maps 'longitudinal'/'lateral' (aircraft) or 'model' (a lone
        .m file) to :class:`StateSpace`.
    """
    method = METHOD_ALIASES.get(method, method) if isinstance(method, str) else method
    if method is not None and method not in METHODS:
        raise InputError(f"unknown method '{method}'; valid: catalogue (or published), "
                         "first-principles, datcom", field="--derivatives")
    from .jsbsim.paths import is_jsbsim_target
    if is_jsbsim_target(target):
        return _from_jsbsim(target, jsbsim, method, model_options)
    if jsbsim is not None:
        raise InputError("--altitude, --speed, --weight, --condition, --bare-airframe and "
                         "--linearisation apply to JSBSim aircraft (jsbsim:NAME, a JSBSim "
                         f"folder or XML file) only; {target} is not one", field="TARGET")
    p = Path(target)
    suffix = p.suffix.lower()
    if method not in (None, "published") and suffix != ".toml":
        if suffix == ".m" or p.is_file():
            from .datcom.deck import is_deck
            if suffix != ".m" and is_deck(p.read_text(encoding="utf-8", errors="replace")):
                raise InputError("a Digital DATCOM deck has no mass or inertia, so it gives "
                                 "derivatives but no models: use 'flightdyn derivatives "
                                 f"{target} --derivatives datcom', or describe the aircraft in a "
                                 "geometry file (docs/datcom.md)", file=target)
            raise InputError(f"--derivatives {method} estimates derivatives from a geometry file "
                             "(.toml) or a shipped geometry name", file=target)
        from .io.estimate_file import load_estimate
        est = load_estimate(target, method=method)
        return _from_estimate(est, est.aircraft.name, "geometry", model_options)
    if suffix == ".m":
        if not p.is_file():
            raise InputError("file not found", file=target)
        from .io.matfile import read_m
        model = read_m(p, axis=axis)
        return Target(label=p.name, kind="matrix-file", model=model, models={"model": model})
    if suffix == ".toml":
        if not p.is_file():
            raise InputError("file not found", file=target)
        from .io.aircraft_file import load_aircraft, parse_toml, read_text
        from .io.estimate_file import is_geometry_file, loads_estimate
        text, p = read_text(p)
        if is_geometry_file(parse_toml(text, str(p))):
            if method == "published":
                raise InputError("a geometry file has no published derivatives; use "
                                 "--derivatives first-principles (the default for geometry files)",
                                 file=str(p))
            est = loads_estimate(text, file=str(p), default_name=p.stem,
                                 method=method or "first-principles")
            return _from_estimate(est, est.aircraft.name or p.stem, "geometry-file",
                                  model_options)
        if method not in (None, "published"):
            raise InputError(f"--derivatives {method} needs a geometry file; this is an aircraft "
                             "file with its own derivatives", file=str(p))
        ac = load_aircraft(p)
        return Target(label=ac.name or p.stem, kind="aircraft-file", aircraft=ac,
                      models=ac.models(**model_options), method="published")
    if p.is_file():
        raise InputError("unknown file type: give a catalogue name, a .toml aircraft file "
                         "or a .m matrix file", file=target)
    from . import catalog
    ac = catalog.load(target)
    return Target(label=ac.name, kind="catalogue", aircraft=ac, models=ac.models(**model_options),
                  method="published")


def load_models(target: str, **options) -> dict[str, StateSpace]:
    """Shortcut: the models of ``target`` by axis name."""
    return load_target(target, **options).models
