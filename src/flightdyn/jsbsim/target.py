"""A JSBSim aircraft as a TARGET: open, set the condition, trim with JSBSim, linearise
(optionally with the FCS loops opened: :func:`flightdyn.jsbsim.linearize.linearize`), and
hand back the models every linear command uses.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..errors import InputError
from .linearize import METHODS, JSBSimLinearization, linearize
from .session import JSBSimCondition, open_session

__all__ = ["JSBSimOptions", "load", "condition_angles"]


@dataclass(frozen=True)
class JSBSimOptions:
    """What a JSBSim TARGET needs besides its name: the condition, whether to open the
    FCS loops (``bare_airframe``) and the linearisation route (``method``: 'central',
    flightdyn's own differences, or 'jsbsim', JSBSim's FGLinearization)."""

    condition: JSBSimCondition
    bare_airframe: bool = False
    method: str = "central"

    def __post_init__(self) -> None:
        if self.method not in METHODS:
            raise InputError(f"unknown linearisation {self.method!r}; valid: "
                             f"{', '.join(METHODS)}", field="linearisation")


def condition_angles(text: str, *, field: str = "--condition") -> tuple[float, float]:
    """(gamma, bank) [rad] of a trim condition's words (:func:`flightdyn.eom.trim.
    parse_condition`: level, climb:GAMMA, descent:GAMMA, turn:BANK) that JSBSim trims:
    straight flight at a flight-path angle or a level coordinated turn at a bank angle.
    InputError (``field``) for the others, naming what is valid."""
    from ..eom.trim import CoordinatedTurn, StraightFlight, parse_condition
    cond = parse_condition(text)
    if isinstance(cond, StraightFlight):
        return cond.gamma, 0.0
    if isinstance(cond, CoordinatedTurn) and cond.bank is not None and cond.gamma == 0.0:
        return 0.0, cond.bank
    raise InputError(f"{text}: a JSBSim aircraft is trimmed by JSBSim in level flight, a climb "
                     "or descent (climb:GAMMA, descent:GAMMA) or a level turn at a bank angle "
                     "(turn:BANK); load-factor, turn-rate and pull-up conditions are not JSBSim "
                     "trims", field=field)


def load(target: str, options: JSBSimOptions) -> JSBSimLinearization:
    """Open ``target``, set ``options.condition``, trim with JSBSim and linearise."""
    s = open_session(target)
    s.set_condition(options.condition)
    s.trim()
    return linearize(s, method=options.method, bare_airframe=options.bare_airframe)
