"""``flightdyn response``: the chapter-4 assignment's responses from the shell.

Steps, ramps, ramp-then-hold and impulses on one input or several at once
(``--input xi=1deg --input zeta=0.66deg``), free motion from an initial state
(``--kind free --initial "v=1 m/s"``), analytic and numerical with their comparison,
the fixed-step methods a student writes (Euler, Newmark, RK4) with ``--step``, their
error table against the analytical solution (``--error-table``), and the plots: the
whole span and a zoomed figure over the fast modes. Parsing and formatting only.
"""

from __future__ import annotations

from pathlib import Path

import click

from ..errors import FlightdynError
from ..integrators import LINEAR
from .common import (UsageProblem, _console, _fail, _json_out, _target_models, bold_head,
                     check_finite, check_output, fail_option, styled, write_output)
from .jsbsim import jsbsim_options
from .flags import bare_angle, derivatives_option, integrator_option, model_options
from .output import progress_callback

__all__ = ["response"]

_KINDS = ["step", "ramp", "ramp-hold", "impulse", "free"]


def _split_assignment(text: str, flag: str) -> tuple[str, str | None]:
    """'xi=1deg' -> ('xi', '1deg'); 'xi' -> ('xi', None)."""
    name, sep, value = text.partition("=")
    name = name.strip()
    if not name or (sep and not value.strip()):
        raise UsageProblem(f"{flag} '{text}': write NAME or NAME=VALUE, e.g. {flag} "
                           + ("xi=1deg" if flag == "--input" else "'v=1 m/s'"))
    return name, (value.strip() if sep else None)


def _default_amplitude(model, name: str) -> str:
    unit = model.input_units[model.input_index(name)]
    return "1000 N" if unit == "N" else ("1 deg" if unit == "rad" else "1")


_ALIASES = "aliases: elevator/de = eta, throttle/dt = tau, aileron/da = xi, rudder/dr = zeta"


def _has_state(m, name: str) -> bool:
    try:
        m.state_factor(name)
    except (FlightdynError, ValueError):
        return False
    return True


def _pick_model(tgt, inputs: list[str], states: list[str]):
    """The axis model of ``tgt`` that has every input and initial state named."""
    models = list(tgt.models.items())
    for name in inputs:
        if not any(m.has_input(name) for _, m in models):
            valid = sorted({i for _, m in models for i in m.inputs})
            raise UsageProblem(f"--input: unknown input '{name}' for {tgt.label}; valid "
                               f"inputs: {', '.join(valid)} ({_ALIASES})")
    for name in states:
        if not any(_has_state(m, name) for _, m in models):
            valid = sorted({s for _, m in models for s in m.states})
            raise UsageProblem(f"--initial: unknown state '{name}' for {tgt.label}; valid "
                               f"states: {', '.join(valid)}")
    for key, m in models:
        if all(m.has_input(n) for n in inputs) and all(_has_state(m, n) for n in states):
            return key, m
    raise UsageProblem(f"no single model of {tgt.label} has all of "
                       f"{', '.join(inputs + states)}: the inputs and initial states of one "
                       "response must belong to one axis ("
                       + "; ".join(f"{k}: {', '.join(m.inputs + m.states)}" for k, m in models)
                       + ")")


def _request(model, kind: str, input_specs: list[tuple[str, str | None]], amplitude):
    """(input argument of response(), amplitude argument) from the --input specs."""
    if kind == "free":
        return None, None
    mapping = {}
    for name, value in input_specs:
        given = value if value is not None else amplitude
        unit = model.input_units[model.input_index(name)]
        mapping[name] = (bare_angle(given, unit) if given is not None
                         else _default_amplitude(model, name))
    if len(mapping) == 1 and input_specs[0][1] is None:
        name = input_specs[0][0]
        return name, mapping[name]
    return mapping, None


def _state_unit(model, name: str) -> str:
    """SI unit of a state named by --initial (beta of a model in v form: rad)."""
    if name in model.states:
        return model.state_units[model.states.index(name)]
    return "rad" if name in ("beta", "alpha") else ""


def _zoom_path(plot: str) -> str:
    p = Path(plot)
    return str(p.with_name(p.stem + "-zoom" + p.suffix))


@click.command()
@click.argument("target")
@jsbsim_options
@click.option("--input", "inputs", multiple=True, metavar="NAME[=AMPLITUDE]",
              help="Input, repeatable: eta, tau, xi, zeta (or elevator/de, throttle/dt, "
                   "aileron/da, rudder/dr; u1... for a generic .m model), optionally with its "
                   "amplitude: --input xi=1deg --input zeta=0.66deg acts on both at once. A bare "
                   "NAME takes --amplitude.")
@click.option("--kind", type=click.Choice(_KINDS), default="step", show_default=True,
              help="Input shape; 'free' is the motion from --initial with no input.")
@click.option("--amplitude", metavar="AMPLITUDE", default=None,
              help="For a bare --input NAME: step value, ramp slope per second, value held "
                   "after a ramp-hold, or impulse area; with units, e.g. '0.03 rad'. A bare "
                   "number is degrees (deg/s, deg s) for a control surface, else SI (N, "
                   "throttle fraction). Default: '1 deg' for a control surface, '1000 N' "
                   "for thrust.")
@click.option("--initial", "initials", multiple=True, metavar="STATE=VALUE",
              help="Initial state, repeatable: --initial 'v=1 m/s' --initial p=2 (a bare "
                   "number is degrees for an angle, deg/s for an angular rate, else SI) (beta "
                   "for the sideslip of a model in v form). Required by "
                   "--kind free; added to a forced response otherwise.")
@click.option("--ramp-time", type=float, default=None, help="Ramp duration t0 [s] (ramp-hold).")
@click.option("--t-end", type=float, default=None, help="End time [s] (default: 700 "
              "longitudinal, 350 lateral).")
@click.option("--points", type=click.IntRange(2, 10_000_000), default=2001, show_default=True,
              help="Number of time points.")
@click.option("--method", type=click.Choice(["analytic", "numerical", "both"]), default="both",
              show_default=True)
@integrator_option("--numerical-method", "numerical_method", LINEAR, "rk45",
                   "Integrator of the numerical side (case-insensitive):")
@click.option("--step", "steps", type=float, multiple=True,
              help="Step h [s] of a fixed-step method (euler, newmark, rk4; at most h, landing "
                   "on the time points). With --error-table, repeatable: the steps to tabulate "
                   "(default: the point spacing, /2, /4, /8).")
@click.option("--error-table", is_flag=True,
              help="Tabulate the error of euler, newmark, rk4 (at each --step), rk45 and zoh "
                   "against the analytical solution, with the observed order.")
@model_options
@derivatives_option(old_method=False)
@click.option("--plot", type=click.Path(dir_okay=False), default=None,
              help="Write time histories (png, svg or pdf), and a zoomed figure over the fast "
                   "modes as NAME-zoom.EXT.")
@click.option("--zoom/--no-zoom", default=True, show_default=True,
              help="With --plot, also write the zoomed figure.")
@click.option("--zoom-end", type=float, default=None,
              help="End [s] of the zoomed figure (default: from the fast modes).")
@click.option("--csv", "csv_path", type=click.Path(dir_okay=False), default=None,
              help="Write time histories as CSV.")
@click.option("--json", "as_json", is_flag=True, help="Print one JSON document.")
def response(target, inputs, kind, amplitude, initials, ramp_time, t_end, points, method,
             numerical_method, steps, error_table, pitch_gravity, kinematics, lateral_state,
             model_axis, deriv_method, plot, zoom, zoom_end, csv_path, as_json) -> None:
    """Response of TARGET to a step, ramp, ramp-hold, impulse or from an initial state,
    analytic and numerical, compared."""
    input_specs = [_split_assignment(s, "--input") for s in inputs]
    initial = dict(_split_assignment(s, "--initial") for s in initials)
    if any(v is None for v in initial.values()):
        raise UsageProblem("--initial needs STATE=VALUE, e.g. --initial 'p=2 deg/s'")
    if kind == "free":
        if input_specs:
            raise UsageProblem("--kind free is the motion from --initial with no input; "
                               "drop --input")
        if not initial:
            raise UsageProblem("--kind free needs --initial STATE=VALUE (e.g. "
                               "--initial 'v=1 m/s')")
    elif not input_specs:
        raise UsageProblem("--input is required (e.g. --input eta, or --input xi=1deg "
                           "--input zeta=0.66deg)")
    _check_times(kind, ramp_time, t_end, zoom_end)
    tgt = _target_models(target, pitch_gravity, kinematics, lateral_state, model_axis,
                         deriv_method)
    key, model = _pick_model(tgt, [n for n, _ in input_specs], list(initial))
    if t_end is None:
        from ..linear.response import default_span
        t_end = default_span(model.axis.value)
    initial = {n: bare_angle(v, _state_unit(model, n)) for n, v in initial.items()}
    inp, amp = _request(model, kind, input_specs, amplitude)
    _check_size(model, points, method, t_end, steps, numerical_method, plot, csv_path, as_json)
    res, table = _compute(model, inp, amp, kind, t_end, points, ramp_time, initial, method,
                          numerical_method, steps, error_table)
    doc = _document(res, key, model, table, [])
    check_finite(doc, "the response")
    doc["written"] = _write(res, plot, zoom, zoom_end, csv_path)
    if as_json:
        _json_out(doc, compact=True)
        return
    _print(tgt, key, model, res, doc, table, t_end, points)


def _check_size(model, points, method, t_end, steps, numerical_method, plot, csv_path,
                as_json) -> None:
    """Refuse, before any work, a request above the memory or step limit and an output
    file that breaks the output rules."""
    from ..linear.response import check_request_size
    for path, what in ((plot, "plot"), (csv_path, "CSV file")):
        if path:
            check_output(path, what=what)
    try:
        check_request_size(model.n_states, points, method, t_end=t_end,
                           step=steps[0] if steps else None,
                           numerical_method=numerical_method,
                           document=bool(as_json or csv_path))
    except (FlightdynError, ValueError) as exc:
        fail_option(exc, {"n_points": "--points", "step": "--step"})


def _check_times(kind, ramp_time, t_end, zoom_end) -> None:
    if t_end is not None and not t_end > 0:
        raise UsageProblem(f"--t-end must be positive, got {t_end}")
    if kind == "ramp-hold" and ramp_time is None:
        raise UsageProblem("--kind ramp-hold needs --ramp-time (the ramp duration t0 [s])")
    if ramp_time is not None and not ramp_time > 0:
        raise UsageProblem(f"--ramp-time must be positive, got {ramp_time}")
    if zoom_end is not None and not zoom_end > 0:
        raise UsageProblem(f"--zoom-end must be positive, got {zoom_end}")


def _compute(model, inp, amp, kind, t_end, points, ramp_time, initial, method,
             numerical_method, steps, error_table):
    from ..linear.method_errors import error_table as run_table
    from ..linear.numerical import NumericalMethod
    from ..linear.response import response as run_response
    from ..options import parse_option
    try:
        nm = parse_option(NumericalMethod, numerical_method, "--numerical-method")
        if steps and not nm.fixed_step and not error_table:
            raise UsageProblem(f"--step applies to the fixed-step methods (euler, newmark, "
                               f"rk4), not to --numerical-method {numerical_method}")
        step = steps[0] if steps and nm.fixed_step else None
        with progress_callback(f"response {t_end:g} s") as progress:
            res = run_response(model, inp, kind, amp, t_end, n_points=points,
                               ramp_time=ramp_time, x0=initial or None, method=method,
                               numerical_method=nm, step=step, progress=progress)
        table = None
        if error_table:
            if kind == "free" and not initial:
                raise UsageProblem("--error-table with --kind free needs --initial")
            h0 = t_end / (points - 1)
            hs = list(steps) or [h0, h0 / 2, h0 / 4, h0 / 8]
            with progress_callback("error table", unit="runs") as progress:
                table = run_table(model, inp, kind, amp, t_end, steps=hs, ramp_time=ramp_time,
                                  x0=initial or None, progress=progress)
    except (FlightdynError, ValueError) as exc:
        _fail(exc, usage=True)
    return res, table


def _write(res, plot, zoom, zoom_end, csv_path) -> list[str]:
    from ..linear.plotting import plot_response
    from ..linear.response import fast_window, zoom_response
    written = []
    if plot:
        write_output(plot, lambda p: plot_response(res, p), what="plot")
        written.append(plot)
        window = zoom_end or fast_window(res.request.model, ramp_time=res.request.ramp_time)
        if zoom and window and window < float(res.t[-1]):
            zpath = _zoom_path(plot)
            try:
                zoomed = zoom_response(res, window)
            except (FlightdynError, ValueError) as exc:
                _fail(exc, usage=True)
            write_output(zpath, lambda p: plot_response(
                zoomed, p, title=None if not res.model_name else
                f"{res.model_name}: first {window:.3g} s (fast modes)"), what="zoomed plot")
            written.append(zpath)
    if csv_path:
        write_output(csv_path, res.to_csv, what="CSV file")
        written.append(csv_path)
    return written


def _document(res, key, model, table, written) -> dict:
    doc = res.to_dict()
    doc["model"] = key
    notes = [f"input '{name}' has no effect on this model: its column of B is zero (the "
             "data set gives no derivatives for it)"
             for name, _ in res.inputs if not model.B[:, model.input_index(name)].any()]
    notes += list((model.meta or {}).get("notes", ()))
    if notes:
        doc["notes"] = notes
    if table is not None:
        doc["error_table"] = table.to_dict()
    doc["written"] = written
    return doc


def _print(tgt, key, model, res, doc, table, t_end, points) -> None:
    from rich.table import Table
    con = _console()
    what = (" + ".join(_amount(n, a, model) for n, a in res.inputs)
            if res.inputs else "no input")
    init = res.request.x0
    start = ("" if init is None else ", from x0 = ("
             + ", ".join(_shown(s, v, u) for s, v, u in zip(model.states, init,
                                                            model.state_units)) + ")")
    con.print(bold_head(tgt.label) + f" {key}: {res.kind.value} on {what}{start}, "
              f"t_end {t_end:g} s, {points} points")
    t = Table()
    t.add_column("state")
    t.add_column("unit")
    for m in ("analytic", "numerical"):
        if m in doc:
            t.add_column(f"{m} final")
    if "max_abs_difference" in doc:
        t.add_column("max |diff|")
        t.add_column("max rel diff")
    for i, s in enumerate(model.states):
        row = [s, model.state_units[i]]
        for m in ("analytic", "numerical"):
            if m in doc:
                row.append(f"{doc[m]['states'][s][-1]:.6g}")
        if "max_abs_difference" in doc:
            row += [f"{doc['max_abs_difference'][s]:.3g}", f"{doc['max_rel_difference'][s]:.3g}"]
        t.add_row(*row)
    con.print(t)
    if table is not None:
        _print_table(con, table)
    for w in res.warnings:
        con.print(styled(("warning:", "yellow"), f" {w}"))
    for n in doc.get("notes", []):
        con.print(f"note: {n}")
    for h in res.histories.values():
        for n in h.notes:
            con.print(f"{h.method}: {n}")


def _amount(name: str, value: float, model) -> str:
    """'xi 1 deg' for an angle input (the CLI shows degrees), else the SI value and unit."""
    import math
    unit = model.input_units[model.input_index(name)]
    if unit == "rad":
        return f"{name} {math.degrees(value):.6g} deg"
    return f"{name} {value:.6g} {unit}"


def _shown(state: str, value: float, unit: str) -> str:
    """'theta=2 deg', 'q=1 deg/s', 'u=1 m/s': an echoed state value with its unit."""
    import math
    if unit in ("rad", "rad/s"):
        return f"{state}={math.degrees(value):.4g} {unit.replace('rad', 'deg')}"
    return f"{state}={value:.4g} {unit}".rstrip()


def _print_table(con, table) -> None:
    from rich.table import Table
    t = Table(title="numerical against analytical: largest |difference| / peak |x|")
    for col in ("method", "order", "step h [s]", "steps", "error", "observed order",
                "stable", "step limit [s]"):
        t.add_column(col, no_wrap=True)
    for r in table.rows:
        t.add_row(r.method, "-" if r.order is None else str(r.order), f"{r.step:.4g}",
                  str(r.n_steps), "diverged" if r.error is None else f"{r.error:.3e}",
                  "-" if r.observed_order is None else f"{r.observed_order:.2f}",
                  "-" if r.stable is None else ("yes" if r.stable else "NO"),
                  "-" if r.stability_limit is None else f"{r.stability_limit:.4g}")
    con.print(t)
