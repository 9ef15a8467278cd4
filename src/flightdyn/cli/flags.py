"""The one vocabulary of the ``flightdyn`` flags (docs/cli.md), defined once for every command.

One meaning per flag: ``--derivatives`` where derivatives come from, ``--method`` how a
solution is computed, ``-o/--output`` a file the command writes, ``--json`` one JSON
document on stdout, ``--axis`` one set of choices, ``--class``/``--category`` one rule.
A bare number for an angle is degrees (:data:`ANGLE_DEG`); a value with units is taken as
given. Old spellings keep working for one release through :func:`renamed` (and the value
types here for old values), each printing one line on stderr that names the new spelling
(:func:`warn_deprecated`), so ``--json`` output stays one document on stdout.

Imports :mod:`.common` only (never the root :mod:`flightdyn.cli`): no import cycle.
"""

from __future__ import annotations

import functools
import math

import click
from click.core import ParameterSource

from ..errors import InputError
from ..units import ANGLE, DIMENSIONLESS, TIME, parse_quantity
from .common import UsageProblem

__all__ = ["warn_deprecated", "renamed", "derivatives_option", "axis_option", "model_options",
           "model_format", "class_category_options", "class_and_category", "integrator_option",
           "Quantity", "Number", "ANGLE_DEG", "TIME_S", "bare_angle", "DERIVATIVE_SOURCES",
           "AXES", "CLASSES", "CATEGORIES"]


# --- deprecated spellings ---------------------------------------------------------------


def warn_deprecated(old: str, new: str) -> None:
    """The one deprecation line, on stderr: ``old`` still works this release; use ``new``."""
    click.echo(f"warning: {old} is deprecated and will be removed in the next release; "
               f"use {new}", err=True)


def renamed(old: str, new: str, dest: str, *, required: bool = False, convert=None,
            **option_kw):
    """Decorator keeping ``old``, the former spelling of the option ``new`` (its parameter
    ``dest``), for one release: a hidden option whose value, when given, goes to ``dest``
    (through ``convert`` if the meaning's sign or unit changed) with the deprecation line.
    Both spellings at once is a usage error. ``required``: one of the two must be given
    (the new option itself is then declared not required, so the old one can stand in)."""
    hidden = "_old_" + old.lstrip("-").replace("-", "_") + "_for_" + dest

    def decorator(f):
        @functools.wraps(f)
        def wrapper(*args, **kwargs):
            value = kwargs.pop(hidden)
            ctx = click.get_current_context()
            if ctx.get_parameter_source(hidden) is ParameterSource.COMMANDLINE:
                if ctx.get_parameter_source(dest) is ParameterSource.COMMANDLINE:
                    raise UsageProblem(f"give {new} only ({old} is its deprecated spelling)")
                warn_deprecated(old, new)
                kwargs[dest] = convert(value) if convert else value
            elif required and kwargs.get(dest) is None:
                raise UsageProblem(f"missing option {new}")
            return f(*args, **kwargs)
        return click.option(old, hidden, hidden=True, default=None, **option_kw)(wrapper)
    return decorator


class _Choice(click.Choice):
    """A case-insensitive choice with deprecated values (old value -> new value)."""

    def __init__(self, choices, flag: str, old_values: dict[str, str] | None = None,
                 new_flag: str | None = None):
        super().__init__(list(choices), case_sensitive=False)
        self.flag, self.new_flag = flag, new_flag or flag
        self.old_values = old_values or {}

    def get_metavar(self, param, ctx):
        """The choices as written (click would show them case-folded): 'III', not 'iii'."""
        return "[" + "|".join(str(c) for c in self.choices) + "]"

    def get_invalid_choice_message(self, value, ctx):
        return (f"{value!r} is not one of " + ", ".join(repr(str(c)) for c in self.choices)
                + " (any case)")

    def convert(self, value, param, ctx):
        if isinstance(value, str) and value.strip().lower() in self.old_values:
            new = self.old_values[value.strip().lower()]
            warn_deprecated(f"{self.flag} {value.strip()}", f"{self.new_flag} {new}")
            value = new
        return super().convert(value, param, ctx)


def model_format(fmt: str | None, as_json: bool) -> str:
    """'json' or 'm' from ``--format`` and ``--json`` (model, linearize): JSON by default;
    ``--format json`` is the deprecated spelling of ``--json``."""
    if fmt == "json":
        warn_deprecated("--format json", "--json")
    if as_json and fmt == "m":
        raise UsageProblem("give --json or --format m, not both")
    return fmt or "json"


# --- where the derivatives come from ----------------------------------------------------

#: ``--derivatives``: the catalogue's (or the aircraft file's) given set, or an estimate.
DERIVATIVE_SOURCES = ("catalogue", "first-principles", "datcom")
_SOURCE_HELP = ("Where the derivatives come from: catalogue (as given by the catalogue "
                "entry or the aircraft file), or estimated from geometry by first-principles "
                "(course chapter 5, longitudinal; the default for a geometry file) or datcom "
                "(course chapters 6-7, all derivatives). With a name, the shipped geometry, "
                "e.g. 'navion'.")


def derivatives_option(choices=DERIVATIVE_SOURCES, *, old_method: bool = True,
                       help: str = _SOURCE_HELP):
    """``--derivatives SOURCE`` (parameter ``deriv_method``); with ``old_method`` its former
    spelling ``--method`` too. The former value 'published' is 'catalogue'."""
    def decorator(f):
        old = {"published": "catalogue"} if "catalogue" in choices else {}
        if old_method:
            f = renamed("--method", "--derivatives", "deriv_method",
                        type=_Choice(choices, "--method", old, "--derivatives"))(f)
        return click.option("--derivatives", "deriv_method",
                            type=_Choice(choices, "--derivatives", old), default=None,
                            help=help)(f)
    return decorator


# --- axes -------------------------------------------------------------------------------

#: ``--axis``: the same choices in every command.
AXES = ("longitudinal", "lateral", "coupled")


def axis_option(dest: str = "model_axis", *, default: str | None = None,
                help: str = "Axis of a .m file (default: from its name or size); coupled "
                            "reads it as one model of every axis."):
    """``--axis longitudinal|lateral|coupled`` (the former value 'model' is 'coupled')."""
    return click.option("--axis", dest, type=_Choice(AXES, "--axis", {"model": "coupled"}),
                        default=default, show_default=default is not None, help=help)


_MODEL_OPTIONS = [
    click.option("--pitch-gravity", type=click.Choice(["complete", "cr2144"]),
                 default="complete", show_default=True,
                 help="Complete derivation, or NASA CR-2144's convention (no gravity term "
                      "through M_wdot in the q' row)."),
    click.option("--kinematics", type=click.Choice(["cook", "euler"]), default="cook",
                 show_default=True,
                 help="Lateral attitude kinematics: the course/Cook form (phi'=p, psi'=r) "
                      "or linearised Euler angles."),
    click.option("--lateral-state", type=click.Choice(["v", "beta"]), default="v",
                 show_default=True, help="Lateral sideslip state: v [m/s] or beta [rad]."),
    axis_option(),
]


def model_options(f):
    """The options of a linear model of a target (pitch gravity, kinematics, lateral state,
    the axis of a .m file)."""
    for opt in reversed(_MODEL_OPTIONS):
        f = opt(f)
    return f


# --- handling-qualities class and category ----------------------------------------------

CLASSES = ("I", "II", "II-C", "II-L", "III", "IV")
CATEGORIES = ("A", "B", "C")


def class_category_options(f=None, *, required: bool = True):
    """``--class`` and ``--category`` (case-insensitive, shown upper case), both required
    by :func:`class_and_category`; with ``required=False`` (``report``: both or neither)
    the help says so: ``@class_category_options(required=False)``."""
    if f is None:
        return functools.partial(class_category_options, required=required)
    need = "required" if required else "with --class, optional"
    f = click.option("--category", type=_Choice(CATEGORIES, "--category"), default=None,
                     help=f"Flight-phase category ({need}): A manoeuvring/tracking, B "
                          "cruise/climb, C take-off/approach/landing.")(f)
    need = "required" if required else "with --category, optional"
    return click.option("--class", "aircraft_class", type=_Choice(CLASSES, "--class"),
                        default=None, help=f"MIL-F-8785C airplane class ({need}; II = "
                                           "land-based II-L where the tables differ).")(f)


def class_and_category(aircraft_class: str | None, category: str | None, *,
                       former_default: bool = False) -> tuple[str, str]:
    """(class, category), upper case; both are required in every command. With
    ``former_default`` (sas), a missing one takes this release the former default
    (Category B; Class I, whose Category-B limits are those of every class) with a
    deprecation line."""
    if aircraft_class and category:
        return aircraft_class.upper(), category.upper()
    if not former_default:
        missing = " and ".join(n for n, v in (("--class", aircraft_class),
                                              ("--category", category)) if not v)
        raise UsageProblem(f"missing {missing}: give the airplane class ({', '.join(CLASSES)})"
                           f" and the flight-phase category ({', '.join(CATEGORIES)})")
    category = (category or "B").upper()
    if aircraft_class is None and category != "B":
        raise UsageProblem(f"--class is needed for Category {category} (the limits depend on "
                           "the airplane class)")
    warn_deprecated("leaving out --class or --category (defaults Class I, Category B)",
                    "--class CLASS --category CATEGORY")
    return (aircraft_class or "I").upper(), category


# --- integrators ------------------------------------------------------------------------


def integrator_option(flag: str, dest: str, names, default: str, help: str):
    """An integrator flag over the library's one list (:mod:`flightdyn.integrators`),
    case-insensitive, shown lower case."""
    from ..integrators import INTEGRATORS
    text = help + " " + "; ".join(f"{n}: {INTEGRATORS[n]}" for n in names) + "."
    return click.option(flag, dest, type=_Choice(names, flag), default=default,
                        show_default=True, help=text)


# --- numbers and quantities -------------------------------------------------------------


class Number(click.ParamType):
    """A finite number, at least ``minimum`` when given."""

    name = "NUMBER"

    def __init__(self, minimum: float | None = None):
        self.minimum = minimum

    def convert(self, value, param, ctx):
        if isinstance(value, float):
            return value
        try:
            v = float(str(value).strip())
        except ValueError:
            self.fail(f"'{value}' is not a number", param, ctx)
        if not math.isfinite(v) or (self.minimum is not None and v < self.minimum):
            limit = f" >= {self.minimum:g}" if self.minimum is not None else ""
            self.fail(f"must be a finite number{limit}, got {value}", param, ctx)
        return v


class Quantity(click.ParamType):
    """A value of dimension ``dim`` with units ('50 ms', '2 deg'), in SI; a bare number is
    in ``bare_unit`` (a factor ``bare`` to SI), e.g. degrees for an angle."""

    def __init__(self, dim, name: str, bare: float = 1.0, bare_unit: str = "SI",
                 minimum: float | None = None):
        self.dim, self.name, self.bare, self.bare_unit = dim, name, bare, bare_unit
        self.minimum = minimum

    def convert(self, value, param, ctx):
        if isinstance(value, float):
            return value
        try:
            q = parse_quantity(str(value))
        except InputError as exc:
            self.fail(exc.message, param, ctx)
        if q.is_mach or (q.dimension != DIMENSIONLESS and q.dimension != self.dim):
            self.fail(f"'{value}' is not {self.name.lower()} (a bare number is "
                      f"{self.bare_unit})", param, ctx)
        v = q.value * self.bare if q.dimension == DIMENSIONLESS else q.value
        if not math.isfinite(v) or (self.minimum is not None and v < self.minimum):
            self.fail(f"must be finite and >= {self.minimum:g} [SI], got {value}"
                      if self.minimum is not None else f"must be finite, got {value}",
                      param, ctx)
        return v


#: An angle flag: a bare number is degrees, units as given ('0.03 rad'); SI (rad) inside.
ANGLE_DEG = Quantity(ANGLE, "ANGLE", math.pi / 180.0, "degrees")
#: A time flag: a bare number is seconds ('50 ms' also accepted).
TIME_S = Quantity(TIME, "TIME", 1.0, "seconds", minimum=0.0)


def bare_angle(text: str, si_unit: str) -> str | float:
    """A value given for a signal of SI unit ``si_unit``: a bare number for an angle ('rad')
    or an angular rate ('rad/s') is degrees (deg/s), returned in SI; anything else (units
    given, another signal) unchanged for the library's own parser."""
    if si_unit not in ("rad", "rad/s"):
        return text
    try:
        return math.radians(float(str(text).strip()))
    except ValueError:
        return text
