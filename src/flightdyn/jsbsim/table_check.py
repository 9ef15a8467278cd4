"""flightdyn's 6-DOF on a JSBSim aircraft's tables against JSBSim itself: trim and an
elevator doublet.

:func:`compare_doublet` takes a JSBSim FDM that JSBSim has trimmed (for instance through
:mod:`flightdyn.jsbsim.session`), builds flightdyn's model of it
(:func:`flightdyn.jsbsim.table_aircraft.table_aircraft`), trims that model with flightdyn's
own trim (:func:`flightdyn.eom.trim.trim`, straight and level at JSBSim's airspeed and
altitude) and then flies the same elevator doublet in both:

* JSBSim: ``fcs/elevator-cmd-norm`` stepped by +amplitude at ``start`` for ``width``
  seconds and by -amplitude for the next ``width`` seconds, through JSBSim's own FCS; the
  elevator position JSBSim's FCS produced, ``fcs/elevator-pos-rad``, is recorded at the
  start of each JSBSim step and held over the step (JSBSim integrates first in a step, with
  the accelerations of the previous one: FGFDMExec's model order, Propagate before the FCS
  and the aerodynamics, so the position read at t is the one that acts from t on);
* flightdyn: the recorded change of the elevator position added to flightdyn's trim
  elevator, the aileron and rudder at JSBSim's trim values, the throttle at flightdyn's
  trim, from flightdyn's trim state with JSBSim's trim bank and sideslip (the symmetric
  trim leaves both zero), RK4 with step ``dt``.

The responses are compared as changes from each model's own trim (alpha, q, theta, true
airspeed), so that the small trim differences are reported once, in the trim rows, and not
again in every sample.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..frozen import freeze_fields
from ..eom.simulate import simulate
from ..eom.trim import StraightFlight, trim
from ..units import FT
from .aero_tables import Airframe
from .table_aircraft import operating_point, table_aircraft

__all__ = ["DoubletComparison", "compare_doublet", "RESPONSES"]

#: The compared responses and their units.
RESPONSES = {"alpha": "rad", "q": "rad/s", "theta": "rad", "V": "m/s"}


@dataclass(frozen=True)
class DoubletComparison:
    """Trim and doublet of flightdyn's table model against JSBSim.

    ``trim`` maps alpha [rad], elevator [rad] and throttle [-] to (flightdyn, JSBSim);
    ``t`` [s] is the output time; ``jsbsim`` and ``flightdyn`` map each of
    :data:`RESPONSES` to its change from trim; ``max_difference`` and ``peak`` are the
    largest |flightdyn - JSBSim| and the largest |JSBSim change| of each response.
    """

    aircraft: str
    altitude: float
    airspeed: float
    trim: dict
    t: np.ndarray
    jsbsim: dict
    flightdyn: dict
    max_difference: dict
    peak: dict
    elevator_range: tuple[float, float]
    notes: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        freeze_fields(self, 'trim', 'jsbsim', 'flightdyn', 'max_difference', 'peak')

    def to_dict(self) -> dict:
        return {"aircraft": self.aircraft, "altitude": self.altitude, "airspeed": self.airspeed,
                "units": {"altitude": "m", "airspeed": "m/s", **RESPONSES},
                "trim": {k: list(v) for k, v in self.trim.items()},
                "max_difference": dict(self.max_difference), "peak": dict(self.peak),
                "elevator_range": list(self.elevator_range), "notes": list(self.notes)}


def _jsbsim_doublet(fdm, amplitude: float, start: float, width: float, duration: float):
    """Fly the doublet in JSBSim; rows t, alpha, q, theta, V and the elevator position,
    read at the start of each step."""
    cmd0 = float(fdm["fcs/elevator-cmd-norm"])
    t0 = float(fdm.get_sim_time())
    rows = []
    while True:
        t = float(fdm.get_sim_time()) - t0
        if t > duration + 1e-9:
            break
        tt = t - start
        fdm["fcs/elevator-cmd-norm"] = cmd0 + (amplitude if 0 <= tt < width else
                                               -amplitude if width <= tt < 2 * width else 0.0)
        rows.append([t, fdm["aero/alpha-rad"], fdm["velocities/q-rad_sec"],
                     fdm["attitude/theta-rad"], fdm["velocities/vt-fps"] * FT,
                     fdm["fcs/elevator-pos-rad"]])
        fdm.run()
    return np.array(rows, dtype=float)


def compare_doublet(fdm, airframe: Airframe, *, amplitude: float = 0.1, start: float = 1.0,
                    width: float = 1.0, duration: float = 10.0, dt: float = 1.0 / 40.0
                    ) -> DoubletComparison:
    """Trim and an elevator doublet of ``airframe`` in flightdyn's 6-DOF against the
    JSBSim FDM ``fdm`` (a ``jsbsim.FGFDMExec`` or a session holding one as ``.fdm``,
    already trimmed by JSBSim; the doublet flies it on).

    Parameters
    ----------
    amplitude : float
        Doublet size in JSBSim's normalised elevator command [-].
    start, width, duration : float
        Doublet start, the length of each half, and the run [s].
    dt : float
        flightdyn's RK4 step [s].
    """
    fdm = getattr(fdm, "fdm", fdm)  # a flightdyn.jsbsim.session.JSBSimSession or the FDM
    point = operating_point(fdm, airframe)
    model = table_aircraft(airframe, point)
    fd_trim = trim(model, StraightFlight(), airspeed=point.airspeed, altitude=point.altitude)
    rec = _jsbsim_doublet(fdm, amplitude, start, width, duration)
    times, d_elev = rec[:, 0], rec[:, 5] - point.elevator
    eta0, thr0 = float(fd_trim.u[0]), float(fd_trim.u[3])

    def controls(t):
        i = min(max(int(np.searchsorted(times, t + 1e-9, side="right")) - 1, 0), len(times) - 1)
        return np.array([eta0 + d_elev[i], point.aileron, point.rudder, thr0])

    x0 = np.array(fd_trim.x, dtype=float)
    V = float(np.linalg.norm(x0[:3]))
    a0 = math.atan2(x0[2], x0[0])
    x0[:3] = [V * math.cos(a0) * math.cos(point.beta), V * math.sin(point.beta),
              V * math.sin(a0) * math.cos(point.beta)]
    x0[6] = point.phi
    sim = simulate(model, x0, duration, dt=dt, controls=controls)
    X = np.asarray(sim.x, dtype=float).T  # (samples, states)
    t = np.asarray(sim.t, dtype=float)
    fd = {"alpha": np.arctan2(X[:, 2], X[:, 0]), "q": X[:, 4], "theta": X[:, 7],
          "V": np.linalg.norm(X[:, :3], axis=1)}
    js = {k: np.interp(t, times, rec[:, i]) for k, i in zip(RESPONSES, range(1, 5))}
    fd = {k: v - v[0] for k, v in fd.items()}
    js = {k: v - v[0] for k, v in js.items()}
    diff = {k: float(np.max(np.abs(fd[k] - js[k]))) for k in RESPONSES}
    peak = {k: float(np.max(np.abs(js[k]))) for k in RESPONSES}
    a_fd = math.atan2(fd_trim.x[2], fd_trim.x[0])
    trims = {"alpha": (a_fd, point.alpha), "elevator": (eta0, point.elevator),
             "throttle": (thr0, point.throttle)}
    return DoubletComparison(
        aircraft=airframe.name, altitude=point.altitude, airspeed=point.airspeed, trim=trims,
        t=t, jsbsim=js, flightdyn=fd, max_difference=diff, peak=peak,
        elevator_range=(float(d_elev.min()), float(d_elev.max())),
        notes=tuple(model.reference["notes"]))
