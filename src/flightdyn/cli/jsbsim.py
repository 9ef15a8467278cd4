"""The flags of a JSBSim TARGET (``jsbsim:NAME``, a JSBSim aircraft folder or XML file),
shared by every command that takes a TARGET and builds its linear models.

``--altitude`` and ``--speed`` (true airspeed, or Mach as '0.8 mach') are required for a
JSBSim aircraft; ``--weight`` (a force, '560000 lbf', or a mass, '250 t'), ``--condition``
(level, climb:GAMMA, descent:GAMMA, turn:BANK, as trim's) and ``--bare-airframe`` are
optional; ``--linearisation`` picks flightdyn's central differences (default) or JSBSim's
FGLinearization. Given for any other TARGET they are a usage error.

:func:`jsbsim_options` parses them into a :class:`flightdyn.jsbsim.target.JSBSimOptions`
and leaves it in the root context's ``meta`` under :data:`META_KEY`, where
:func:`flightdyn.cli.common._load` passes it on to :func:`flightdyn.targets.load_target`;
the command functions never see these flags.
"""

from __future__ import annotations

import functools

import click

from ..errors import InputError
from .common import META_KEY, UsageProblem, option_value

__all__ = ["jsbsim_options", "parse_jsbsim_options"]

_FLAGS = ("jsbsim_altitude", "jsbsim_speed", "jsbsim_weight", "jsbsim_condition",
          "jsbsim_bare", "jsbsim_linearisation")
_SPELLING = {"jsbsim_altitude": "--altitude", "jsbsim_speed": "--speed",
             "jsbsim_weight": "--weight", "jsbsim_condition": "--condition",
             "jsbsim_bare": "--bare-airframe", "jsbsim_linearisation": "--linearisation"}


def _speed(text: str):
    from ..units import SPEED, parse_quantity
    try:
        q = parse_quantity(text)
    except InputError as exc:
        raise UsageProblem(f"--speed: {exc.message}") from None
    if q.is_mach:
        return None, q.value
    return option_value(text, SPEED, "--speed"), None


def _weight(text: str) -> float:
    from ..units import FORCE, MASS, G0, parse_quantity
    try:
        q = parse_quantity(text)
    except InputError as exc:
        raise UsageProblem(f"--weight: {exc.message}") from None
    if q.dimension == FORCE:
        return q.value
    if q.dimension == MASS:
        return q.value * G0
    raise UsageProblem(f"--weight: '{text}' is neither a force ('560000 lbf', '2.5 MN') nor a "
                       "mass ('250000 kg'; weight = mass * g0)")


def _condition(text: str) -> tuple[float, float]:
    """(gamma, bank) [rad] from trim's --condition words (level, climb, descent, turn:BANK)."""
    from ..jsbsim.target import condition_angles
    try:
        return condition_angles(text)
    except InputError as exc:
        raise UsageProblem(f"--condition {exc.message}" if exc.message.startswith(text)
                           else f"--condition: {exc.message}") from None


def parse_jsbsim_options(target: str, values: dict):
    """The :class:`JSBSimOptions` for ``target`` from the raw flag values (None when no
    flag was given and the target is not a JSBSim aircraft)."""
    from ..jsbsim.paths import is_jsbsim_target
    given = [_SPELLING[k] for k in _FLAGS if values.get(k) not in (None, False)]
    if not is_jsbsim_target(target):
        if given:
            raise UsageProblem(f"{', '.join(given)}: for a JSBSim aircraft only (jsbsim:NAME, "
                               f"a JSBSim aircraft folder or XML file); {target} is not one")
        return None
    missing = [f for k, f in (("jsbsim_altitude", "--altitude"), ("jsbsim_speed", "--speed"))
               if values.get(k) is None]
    if missing:
        raise UsageProblem(f"{target}: a JSBSim aircraft is trimmed at a flight condition: give "
                           f"{' and '.join(missing)} (e.g. --altitude '40000 ft' --speed "
                           "'0.8 mach'; --speed is the true airspeed or a Mach number)")
    from ..jsbsim.session import JSBSimCondition
    from ..jsbsim.target import JSBSimOptions
    from ..units import LENGTH
    h = option_value(values["jsbsim_altitude"], LENGTH, "--altitude", kind="altitude")
    tas, mach = _speed(values["jsbsim_speed"])
    gamma, bank = _condition(values.get("jsbsim_condition") or "level")
    weight = _weight(values["jsbsim_weight"]) if values.get("jsbsim_weight") else None
    try:
        cond = JSBSimCondition(altitude=h, airspeed=tas, mach=mach, gamma=gamma, bank=bank,
                               weight=weight)
        return JSBSimOptions(cond, bare_airframe=bool(values.get("jsbsim_bare")),
                             method=values.get("jsbsim_linearisation") or "central")
    except InputError as exc:
        flag = {"speed": "--speed", "altitude": "--altitude", "weight": "--weight",
                "condition": "--condition"}.get(exc.field, "--" + str(exc.field))
        raise UsageProblem(f"{flag}: {exc.message}") from None


_OPTIONS = [
    click.option("--altitude", "jsbsim_altitude", metavar="ALTITUDE", default=None,
                 help="JSBSim aircraft: altitude, e.g. '40000 ft' (required for one)."),
    click.option("--speed", "jsbsim_speed", metavar="SPEED", default=None,
                 help="JSBSim aircraft: true airspeed ('250 kt', '230 m/s') or Mach "
                      "('0.8 mach') (required for one)."),
    click.option("--weight", "jsbsim_weight", metavar="WEIGHT", default=None,
                 help="JSBSim aircraft: gross weight ('560000 lbf' or a mass '250000 kg'), "
                      "reached by the fuel within the tanks' capacity (default: the model's "
                      "fuel)."),
    click.option("--condition", "jsbsim_condition", metavar="CONDITION", default=None,
                 help="JSBSim aircraft: level (default), climb:GAMMA, descent:GAMMA or "
                      "turn:BANK, trimmed by JSBSim (angles in degrees or with units)."),
    click.option("--bare-airframe", "jsbsim_bare", is_flag=True, default=False,
                 help="JSBSim aircraft: open the loops the FCS closes through the elevator, "
                      "ailerons and rudder (surfaces held at trim); says what it could not "
                      "open."),
    click.option("--linearisation", "jsbsim_linearisation",
                 type=click.Choice(["central", "jsbsim"]), default=None,
                 help="JSBSim aircraft: flightdyn's central differences through the FDM "
                      "(default) or JSBSim's FGLinearization (wings level only)."),
]


def jsbsim_options(f):
    """Add the JSBSim TARGET flags to a command whose argument is ``target``; parsed before
    the command runs and left for :func:`flightdyn.cli.common._load`."""
    @functools.wraps(f)
    def wrapper(*args, **kwargs):
        values = {k: kwargs.pop(k) for k in _FLAGS}
        opts = parse_jsbsim_options(kwargs.get("target", kwargs.get("file")) or "", values)
        click.get_current_context().find_root().meta[META_KEY] = opts
        return f(*args, **kwargs)
    for opt in reversed(_OPTIONS):
        wrapper = opt(wrapper)
    return wrapper
