"""The sections of the report but the responses (:mod:`.responses`): the aircraft and its
sources, the state-space model, the modes with the chapter-3 approximations, the s-plane,
handling qualities and static stability.

Each function takes the resolved target (:class:`flightdyn.targets.Target`) and returns a
:class:`~flightdyn.report.results.Section`, left out with the one line that says why where
it does not apply. The numbers are the library's (no formula here: the modes are
:func:`flightdyn.linear.modes.eigen_analysis`, the approximations and their errors
:func:`flightdyn.linear.approximations.approximations` and ``estimate_error``, the ratings
:func:`flightdyn.handling.handling_qualities`, the margins
:func:`flightdyn.statics.static_stability`); shown with their units, angles in degrees
where the column says deg.
"""

from __future__ import annotations

import math

from ..display import html_table, number
from ..errors import FlightdynError
from ..formatting import FIELD_UNITS, column_header, shown_quantity
from ..linear.mode_types import MODE_COLUMNS
from .page import bullet_list, figure, paragraph
from .results import Section

__all__ = ["aircraft_section", "model_section", "analyses", "modes_section",
           "splane_section", "handling_section", "statics_section", "METHOD_LINES"]

#: What the page says about where the derivatives came from, by ``Target.method``.
METHOD_LINES = {
    "published": "as published in the source below (or given in the aircraft file)",
    "first-principles": "estimated from the geometry by the first-principles method (course "
                        "chapter 5, quasi-steady; longitudinal only)",
    "datcom": "estimated from the geometry by DATCOM methods (course chapters 6-7)",
}


def _quantities(caption: str, rows) -> str:
    """A 'quantity | value | unit' table."""
    return html_table(["quantity", "value", "unit"], rows, caption=caption, spec=".6g")


def aircraft_section(tgt) -> Section:
    """What the target is: the aircraft, its sources, flight condition, mass, reference
    geometry and derivatives, each with its unit."""
    title = "Aircraft, sources, condition, mass and derivatives"
    ac = tgt.aircraft
    if getattr(tgt, "linearization", None) is not None:
        return Section("aircraft", title, _jsbsim_aircraft(tgt))
    if ac is None:
        return Section("aircraft", title, skipped="a .m file holds only the matrices A and B "
                       "(below): it names no aircraft, source, flight condition, mass or "
                       "derivative set")
    kind = {"catalogue": "catalogue entry", "aircraft-file": "aircraft file",
            "geometry-file": "geometry file", "geometry": "shipped geometry"}
    parts = [paragraph(f"{ac.name}: {ac.title}" if ac.title else ac.name),
             paragraph(f"Target {tgt.label} ({kind.get(tgt.kind, tgt.kind)}); derivatives "
                       f"{METHOD_LINES.get(tgt.method, str(tgt.method))}.")]
    if ac.sources:
        parts.append("<h3>Sources</h3>" + bullet_list(str(s) for s in ac.sources))
    c = ac.condition
    parts.append('<div class="grid">' + _quantities("Flight condition", [
        ["altitude h", c.altitude, "m"], ["true airspeed V0", c.airspeed, "m/s"],
        ["Mach number", c.mach, "-"], ["alpha_e", math.degrees(c.alpha), "deg"],
        ["theta_e", math.degrees(c.theta), "deg"], ["air density rho", c.rho, "kg/m^3"],
        ["dynamic pressure", c.dynamic_pressure, "Pa"], ["gravity g", c.gravity, "m/s^2"]]))
    if ac.mass is not None:
        m = ac.mass
        parts.append(_quantities(f"Mass and inertia ({m.axes.value} axes)", [
            ["mass m", m.mass, "kg"], ["Ix", m.Ix, "kg m^2"], ["Iy", m.Iy, "kg m^2"],
            ["Iz", m.Iz, "kg m^2"], ["Ixz", m.Ixz, "kg m^2"]]))
    else:
        parts.append(paragraph("No mass given: the derivatives are per unit mass.", "note"))
    if ac.geometry is not None:
        g = ac.geometry
        parts.append(_quantities("Reference geometry", [
            ["wing area S", g.S, "m^2"], ["span b", g.b, "m"], ["mean chord c", g.c, "m"]]))
    parts.append("</div>")
    parts.append(_derivatives_table(ac.derivatives))
    notes = list(ac.notes) + list(getattr(tgt.estimate, "warnings", ()) or ())
    if notes:
        parts.append("<h3>Notes</h3>" + bullet_list(notes))
    return Section("aircraft", title, "".join(parts))


#: How a JSBSim aircraft was linearised, by ``JSBSimLinearization.method``.
_JSBSIM_METHODS = {"central": "flightdyn's central differences through JSBSim's FDM",
                   "jsbsim": "JSBSim's own FGLinearization"}


def _jsbsim_aircraft(tgt) -> str:
    """A JSBSim aircraft: JSBSim's trim (condition, attitude, controls, residual), the FDM's
    mass, inertia and reference geometry there, whether its FCS is in the loop, and the
    size of the coupling the decoupled models leave out (:mod:`flightdyn.jsbsim.linearize`);
    its derivatives are on ``flightdyn derivatives TARGET`` (recovered from the models)."""
    lin = tgt.linearization
    t, ref = lin.trim, lin.reference
    how = _JSBSIM_METHODS.get(lin.method, lin.method)
    named = t.aircraft if t.aircraft == tgt.label else f"{t.aircraft} (target {tgt.label})"
    parts = [paragraph(f"JSBSim aircraft {named}, trimmed by JSBSim's own trim and "
                       f"linearised by {how}; FCS: {lin.fcs}.")]
    parts.append('<div class="grid">' + _quantities("JSBSim's trim", [
        ["altitude h", t.altitude, "m"], ["true airspeed V0", t.airspeed, "m/s"],
        ["Mach number", t.mach, "-"], ["alpha_e", math.degrees(t.alpha), "deg"],
        ["theta_e", math.degrees(t.theta), "deg"], ["gamma", math.degrees(t.gamma), "deg"],
        ["bank phi", math.degrees(t.phi), "deg"],
        ["elevator deflection", math.degrees(t.elevator_position), "deg"],
        ["pitch trim command", t.pitch_trim, "-"],
        ["throttle", ", ".join(f"{x:.4g}" for x in t.throttle), "-"],
        ["converged", "yes" if t.converged else "no", ""]]))
    if ref:
        parts.append(_quantities("Mass, inertia and reference geometry (FDM at the trim)", [
            [k, ref[k], ref.get("units", {}).get(k, "")]
            for k in ("mass", "Ix", "Iy", "Iz", "Ixz", "S", "b", "c", "density") if k in ref]))
    parts.append(_quantities("Coupling the decoupled models leave out (relative to the "
                             "largest direct entry)",
                             [[k, v, "-"] for k, v in lin.coupling.items()
                              if isinstance(v, float)]))
    parts.append("</div>")
    if t.residual:
        parts.append(paragraph("Trim residual: " + ", ".join(
            f"{k} {v:.3g}" for k, v in t.residual.items())
            + " (m/s^2 for u', v', w'; rad/s^2 for p', q', r').", "note"))
    if lin.notes:
        parts.append("<h3>Notes</h3>" + bullet_list(lin.notes))
    return "".join(parts)


def _derivatives_table(d) -> str:
    units = d.units()
    primed = ", lateral moments primed" if getattr(d, "primed", False) else ""
    tables = []
    for axis, part in (("longitudinal", d.longitudinal), ("lateral", d.lateral)):
        if part is None:
            continue
        rows = [[k, v, units.get(k, "") or "-"] for k, v in part.to_dict().items() if v != 0.0]
        caption = (f"{axis.capitalize()} derivatives ({d.form.value}, {d.axes.value} axes"
                   f"{primed if axis == 'lateral' else ''}; zeros left out)")
        tables.append(html_table(["derivative", "value", "unit (SI)"], rows, caption=caption,
                                 spec=".6g"))
    return '<div class="grid">' + "".join(tables) + "</div>"


def _signal(name: str, unit: str) -> str:
    return column_header(name, "" if unit in ("", "-") else unit)


def model_section(tgt) -> Section:
    """The concise state-space matrices x' = A x + B u of each model, SI units and radians."""
    parts = []
    for key, m in tgt.models.items():
        states = [_signal(s, u) for s, u in zip(m.states, m.state_units)]
        inputs = [_signal(s, u) for s, u in zip(m.inputs, m.input_units)]
        a = html_table(["A (row: d/dt of)"] + list(m.states),
                       ([s] + [float(v) for v in row] for s, row in zip(states, m.A)),
                       caption=f"{key}: A (SI units, rad)", spec=".5g")
        b = html_table(["B (row: d/dt of)"] + inputs,
                       ([s] + [float(v) for v in row] for s, row in zip(states, m.B)),
                       caption=f"{key}: B (SI units, rad)", spec=".5g")
        parts.append(f'<div class="grid">{a}{b}</div>')
        notes = list((m.meta or {}).get("notes", ()))
        parts.append(bullet_list(notes))
    return Section("model", "State-space model (Cook's concise form)", "".join(parts))


def _approx_row(e, exact_roots, tol) -> list:
    from ..formatting import shown_root
    from ..linear.approximations import estimate_error
    eq = e.equation
    label = f"~ {e.method}, " + (f"eq. {eq}" if eq[:1].isdigit() else eq)
    if not e.eigenvalues:
        return [label, "not computed"] + ["-"] * (len(MODE_COLUMNS) + 1)
    d = e.to_dict()
    err = estimate_error(e, exact_roots).get("eigenvalue")
    lam = max(e.eigenvalues, key=lambda z: z.imag)
    damped = abs(lam.imag) or None
    return [label, shown_root(lam, tol), d["natural_frequency"], d["damping_ratio"], damped,
            d["period"], d["time_to_half"], d["time_to_double"], d["time_constant"],
            "-" if err is None else f"{100 * err:.2f} %"]


def analyses(tgt) -> dict:
    """{axis key: ModalAnalysis} of the target's models."""
    from ..linear.modes import eigen_analysis
    return {key: eigen_analysis(m) for key, m in tgt.models.items()}


def modes_section(tgt, modal: dict) -> Section:
    """The modes of each model, each followed by its approximations and their root error
    |lambda_approx - lambda| / |lambda| (:func:`flightdyn.linear.approximations.estimate_error`)."""
    from ..linear.approximations import approximations
    headers = (["mode", "eigenvalue [1/s]"] + [h for h, _ in MODE_COLUMNS]
               + ["stability / root error"])
    parts = []
    for key, a in modal.items():
        estimates = approximations(tgt.models[key])
        rows, notes = [], list(a.notes)
        for mode in a.modes:
            rows.append(mode.table_row(a.shown_tolerance))
            for e in estimates:
                if e.mode != mode.name.value:
                    continue
                rows.append(_approx_row(e, mode.eigenvalues, a.shown_tolerance))
                if e.note:
                    notes.append(f"{mode.name.label} ~ {e.method}: {e.note}")
            if mode.note:
                notes.append(f"{mode.name.label}: {mode.note}")
        parts.append(html_table(headers, rows, caption=f"{key} modes (states "
                                f"{', '.join(a.states)})"))
        parts.append(bullet_list(notes))
    parts.append(paragraph("Rows starting '~' are the approximations of the mode above them "
                           "(course chapter 3, equation numbers given); their last column is "
                           "the relative root error |lambda_approx - lambda| / |lambda|.",
                           "note"))
    return Section("modes", "Modes and their approximations", "".join(parts))


def splane_section(tgt, modal: dict, figures: bool = True) -> Section:
    """The roots of every model on the s-plane, the approximations with open markers
    (:func:`flightdyn.linear.splane.plot_roots`)."""
    from ..linear.approximations import approximations
    from ..linear.splane import plot_roots
    approx: dict[str, list] = {}
    for m in tgt.models.values():
        for e in approximations(m):
            approx.setdefault(f"{e.mode} ({e.method})", []).extend(e.eigenvalues)
    def draw():
        return plot_roots(list(modal.values()), approximations=approx,
                          title=f"{tgt.label}: roots [1/s]")
    return Section("s-plane", "The s-plane", figure(
        draw, "splane", "Roots of the models (crosses) and of the approximations (open "
        "markers), with lines of constant damping ratio.", figures))


def handling_section(tgt, aircraft_class: str | None, category: str | None,
                     specification: str, figures: bool = True) -> Section:
    """The MIL-F-8785C (or MIL-STD-1797A) rating with the CAP / thumbprint and Dutch-roll
    charts (:func:`flightdyn.handling.plots.plot_handling`)."""
    title = "Handling qualities"
    if not aircraft_class or not category:
        return Section("handling", title, skipped="no airplane class and flight-phase "
                       "category given (--class and --category): the level limits depend "
                       "on both")
    from ..handling.criteria import handling_qualities
    from ..handling.plots import plot_handling
    try:
        report = handling_qualities(tgt, aircraft_class, category, specification=specification)
    except (FlightdynError, ValueError) as exc:
        return Section("handling", title, skipped=f"the models could not be rated: {exc}")
    body = report._repr_html_()
    if report.skipped:
        body += paragraph("Criteria not rated are listed with the reason above.", "note")
    if ("short_period_cap" in report or ("dutch_roll_damping" in report
                                         and "dutch_roll_frequency" in report)):
        body += figure(lambda: plot_handling(report), "handling",
                       "Short-period frequency against n/alpha with the CAP lines, CAP "
                       "against short-period damping (thumbprint) and the Dutch roll "
                       "frequency against damping, with the Level 1 and 2 regions.", figures)
    else:
        body += paragraph("No CAP or Dutch roll criterion could be rated, so no chart.", "note")
    return Section("handling", title, body)


def statics_section(tgt, figures: bool = True) -> Section:
    """Neutral points, margins, manoeuvre margins and trim at the flight condition, from
    the geometry (:func:`flightdyn.statics.static_stability`), and the C_m - C_L chart."""
    title = "Static stability"
    est = tgt.estimate
    if est is None:
        return Section("statics", title, skipped="the target gives no geometry (a geometry "
                       "file, or --derivatives first-principles/datcom with a shipped "
                       "geometry, has one)")
    if getattr(est, "static", None) is None:
        return _datcom_statics(est, title)
    from ..statics import plot_cm_cl, static_stability
    try:
        rep = static_stability(est.static, est.h, airspeed=tgt.aircraft.condition.airspeed)
    except (FlightdynError, ValueError) as exc:
        return Section("statics", title, skipped=f"the static analysis failed: {exc}")
    rows = []
    for k, v in rep.to_dict().items():
        if v is None or isinstance(v, bool) or not isinstance(v, (int, float)):
            continue
        shown, unit = shown_quantity(float(v), FIELD_UNITS.get(k, ""))
        rows.append([k, shown, unit or "-"])
    body = _quantities(f"Static stability at h = {number(est.h)} MAC, V0 = "
                       f"{number(tgt.aircraft.condition.airspeed)} m/s", rows)
    h = est.h
    body += figure(lambda: plot_cm_cl(est.static, [h - 0.1, h, h + 0.1]), "statics",
                   "C_m against C_L for the cg and 0.1 MAC either side of it.", figures)
    return Section("statics", title, body)



def _datcom_statics(est, title: str) -> Section:
    """A DATCOM estimate's neutral point and cg, with the static margin K_n = h_n - h
    (course eq. 5.55; Cook ch. 3); the rest of the static analysis is the first-principles
    data set's."""
    h_n, h = getattr(est, "neutral_point", None), getattr(est, "cg", None)
    if h_n is None or h is None:
        return Section("statics", title, skipped="this estimate gives no neutral point")
    body = _quantities("Static stability (DATCOM neutral point)", [
        ["cg h", h, "MAC"], ["neutral point h_n", h_n, "MAC"],
        ["static margin K_n = h_n - h", h_n - h, "MAC"]])
    body += paragraph("Manoeuvre margins, trim and hinge moments come from the "
                      "first-principles data set of the same geometry (--derivatives "
                      "first-principles).", "note")
    return Section("statics", title, body)
