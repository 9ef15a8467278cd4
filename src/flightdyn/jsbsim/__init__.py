"""JSBSim aircraft in flightdyn (issue 18): locating an aircraft (``jsbsim:NAME`` for one
bundled with the installed ``jsbsim`` package, or a path to an aircraft folder or XML file),
trimming and linearising it through JSBSim, and reading its XML aerodynamics into a
table-driven model for flightdyn's own 6-DOF.

The ``jsbsim`` package is an optional dependency (``pip install flightdyn[jsbsim]``); this
package imports it only inside the functions that need it, so ``import flightdyn.jsbsim``
works without it and the error then says how to install it.
"""

from .paths import JSBSimAircraft, is_jsbsim_target, locate
from .session import (JSBSimCondition, JSBSimSession, JSBSimTrim, JSBSimTrimError,
                      open_session, trimmed)

__all__ = ["JSBSimAircraft", "is_jsbsim_target", "locate", "JSBSimCondition",
           "JSBSimSession", "JSBSimTrim", "JSBSimTrimError", "open_session", "trimmed"]
