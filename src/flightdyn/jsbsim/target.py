"""A JSBSim aircraft as a TARGET: open, set the condition, trim with JSBSim, linearise
(optionally with the FCS loops opened: :func:`flightdyn.jsbsim.linearize.linearize`), and
hand back the models every linear command uses.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..errors import InputError
from .linearize import METHODS, JSBSimLinearization, linearize
from .session import JSBSimCondition, open_session

__all__ = ["JSBSimOptions", "load"]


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


def load(target: str, options: JSBSimOptions) -> JSBSimLinearization:
    """Open ``target``, set ``options.condition``, trim with JSBSim and linearise."""
    s = open_session(target)
    s.set_condition(options.condition)
    s.trim()
    return linearize(s, method=options.method, bare_airframe=options.bare_airframe)
