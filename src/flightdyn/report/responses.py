"""The step responses of the report: one a model input, analytic and numerical, with their
difference.

Each input of each model gets a step of a fixed size (1 deg for a control surface, 1000 N
for thrust, 1 in the SI unit otherwise), solved both ways by
:func:`flightdyn.linear.response.response` (the modal series, course summary eqs.
3.22-3.36; and ``solve_ivp`` RK45), over the span of the chapter-4 assignment (700 s
longitudinal, 350 s lateral; :func:`flightdyn.linear.response.default_span`), and again over the window of the fast modes
(:func:`flightdyn.linear.response.zoom_response`) where one stands out. The figure is
:func:`flightdyn.linear.plotting.plot_response` (input, states, and the difference panel);
the table gives per state the largest value and the largest absolute and relative
analytic - numerical difference (:class:`flightdyn.linear.results.Comparison`). An input
whose column of B is zero (no thrust derivatives in the data set) is named, not plotted.
"""

from __future__ import annotations

import numpy as np

from ..display import html_table
from ..errors import FlightdynError
from .page import bullet_list, figure, paragraph
from .results import Section

__all__ = ["responses_section", "step_size", "N_POINTS"]

#: Time points of each response (the figure draws at most
#: :data:`flightdyn.linear.plotting.MAX_PLOT_POINTS` of them).
N_POINTS = 1001


def step_size(unit: str) -> tuple[float, str]:
    """(step size [SI], as shown) of an input of SI unit ``unit``."""
    if unit == "rad":
        return float(np.radians(1.0)), "1 deg"
    if unit == "N":
        return 1000.0, "1000 N"
    return 1.0, f"1 {unit}" if unit not in ("", "-") else "1"


def _difference_table(res, caption: str) -> str:
    c = res.comparison
    rows = [[s, u, float(c.scale[i]), float(c.max_abs[i]), float(c.max_rel[i])]
            for i, (s, u) in enumerate(zip(res.states, res.units))]
    return html_table(["state", "unit (SI)", "max |x|", "max |analytic - numerical|",
                       "relative"], rows, caption=caption, spec=".3g")


def _one_input(key: str, model, name: str, index: int, figures: bool) -> str:
    from ..linear.plotting import plot_response
    from ..linear.response import default_span, response, zoom_response
    amp, shown = step_size(model.input_units[index])
    span = default_span(model.axis.value)
    res = response(model, name, "step", amplitude=amp, t_end=span, n_points=N_POINTS,
                   method="both")
    salt = f"step-{key}-{name}"
    out = [f"<h3>{key}: step of {shown} in {name}</h3>",
           figure(lambda: plot_response(res), salt, f"Step of {shown} in {name} over "
                  f"{span:g} s: analytic (solid) and numerical RK45 (dashed), and their "
                  "difference.", figures),
           _difference_table(res, f"analytic - numerical (RK45), step in {name}, "
                                  f"0-{span:g} s")]
    try:
        zoom = zoom_response(res, n_points=N_POINTS)
    except (FlightdynError, ValueError):
        zoom = None
    if zoom is not None and zoom.t[-1] < 0.5 * span:
        end = float(zoom.t[-1])
        out.append(figure(lambda: plot_response(zoom), salt + "-zoom",
                          f"The same step over the fast modes, 0-{end:.3g} s.", figures))
        out.append(_difference_table(zoom, f"analytic - numerical, step in {name}, "
                                           f"0-{end:.3g} s"))
    out.append(bullet_list(f"warning: {w}" for w in res.warnings))
    return "".join(out)


def responses_section(tgt, figures: bool = True) -> Section:
    """The step response to each input of each model of ``tgt``."""
    title = "Step responses, analytic and numerical"
    parts, idle = [], []
    for key, model in tgt.models.items():
        for j, name in enumerate(model.inputs):
            if not np.any(model.B[:, j]):
                idle.append(f"{key}: input {name} moves nothing (its column of B is zero: "
                            "the data set gives no derivative of it), so it has no response")
                continue
            parts.append(_one_input(key, model, name, j, figures))
    if not parts:
        return Section("responses", title, skipped="the data set gives no control derivative: "
                       "every column of B is zero, so no input moves any state")
    body = paragraph("Each input alone, a step at t = 0 from trim; states are perturbations "
                     "from trim, angles and rates drawn in deg and deg/s.", "note")
    return Section("responses", title, body + "".join(parts) + bullet_list(idle))
