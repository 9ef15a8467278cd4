"""``flightdyn handling``, ``tf``, ``sas``: handling qualities and control (issue 7).
Registered in flightdyn.cli (every command in :data:`COMMANDS`)."""

from __future__ import annotations


import click

from .common import bold_head, check_finite, cli_name, styled, write_output
from .jsbsim import jsbsim_options
from .flags import (Number, TIME_S, axis_option, class_and_category, class_category_options,
                    derivatives_option, renamed)

#: click commands defined in this module, added to the root group by flightdyn.cli
COMMANDS: list = []

def _target_options(f):
    f = derivatives_option()(f)
    f = click.option("--pitch-gravity", type=click.Choice(["complete", "cr2144"]),
                     default="complete", show_default=True,
                     help="Complete derivation, or NASA CR-2144's convention (no gravity "
                          "term through M_wdot).")(f)
    return axis_option()(f)


def _load_target(target, deriv_method, pitch_gravity, model_axis):
    from .common import _load
    return _load(target, axis=model_axis, method=deriv_method, pitch_gravity=pitch_gravity)


def _write_plot(fn, path):
    write_output(path, fn, what="plot")


def _fmt(x, spec=".4g"):
    if x is None:
        return "-"
    return format(x, spec)


def _limits_text(lim: dict) -> str:
    parts = []
    for lvl in ("1", "2", "3"):
        d = lim.get(lvl)
        if not d:
            continue
        bits = []
        for k, v in d.items():
            sym = {"min": ">=", "max": "<=", "time_to_double_min": "T2 >="}.get(k, k)
            bits.append(f"{sym} {v:g}")
        parts.append(f"L{lvl} " + ", ".join(bits))
    return "; ".join(parts) or "-"


def _print_report(report, title: str) -> None:
    from rich.table import Table
    from .common import _console
    con = _console()
    t = Table(title=title)
    for col in ("criterion", "value", "unit", "level", "limits", "clause"):
        t.add_column(col, no_wrap=col not in ("limits", "clause"))
    for c in report.criteria:
        t.add_row(c.name, _fmt(c.value), c.unit, str(c.level), _limits_text(c.limits),
                  c.clause.split(";")[0])
    con.print(t)
    worst = report.level
    con.print(f"worst level: {worst if worst is not None else '-'}"
              + (f"   n/alpha = {report.n_alpha:.4g} g/rad" if report.n_alpha else ""))
    for c in report.criteria:
        if c.note:
            con.print(f"{c.name}: {c.note}", style="dim")
    for s in report.skipped:
        con.print(styled(("skipped", "yellow"), f" {s.name}: {s.reason}"))
    for n in report.notes:
        con.print(f"note: {n}", style="dim")


# --- handling -------------------------------------------------------------------------------

@click.command("handling")
@click.argument("target")
@jsbsim_options
@class_category_options
@click.option("--spec", "specification", type=click.Choice(["mil-f-8785c", "mil-std-1797a"],
              case_sensitive=False), default="mil-f-8785c", show_default=True,
              help="Specification: MIL-F-8785C, or MIL-STD-1797A where it differs (its "
                   "CAP-zeta_sp short-period form).")
@_target_options
@click.option("--json", "as_json", is_flag=True, help="Print one JSON document.")
@click.option("--plot", type=click.Path(dir_okay=False), default=None,
              help="Write the CAP and Dutch roll charts (png, svg or pdf).")
def handling_cmd(target, aircraft_class, category, specification, deriv_method, pitch_gravity,
                 model_axis, as_json, plot) -> None:
    """Rate TARGET's handling qualities against MIL-F-8785C (MIL-STD-1797A paragraphs
    given): every criterion's value, level limits, level achieved and clause."""
    from .common import _fail, _json_out
    from ..errors import FlightdynError
    from ..handling import handling_qualities
    aircraft_class, category = class_and_category(aircraft_class, category)
    tgt = _load_target(target, deriv_method, pitch_gravity, model_axis)
    try:
        report = handling_qualities(tgt, aircraft_class, category,
                                    specification=specification.upper())
    except (FlightdynError, ValueError) as exc:
        _fail(exc)
    doc = report.to_dict()
    doc["target"] = tgt.label
    doc["derivative_method"] = cli_name("method", tgt.method)
    check_finite(doc, "the handling-qualities report")
    if plot:
        from ..handling.plots import plot_handling
        _write_plot(lambda p: plot_handling(report, p), plot)
    if as_json:
        _json_out(doc)
        return
    _print_report(report, f"{tgt.label}: {report.specification}, Class "
                          f"{report.aircraft_class.value}, Category {report.category.value}")


COMMANDS.append(handling_cmd)


# --- tf -------------------------------------------------------------------------------------

@click.command("tf")
@click.argument("target")
@jsbsim_options
@click.option("--from", "input_name", metavar="INPUT", default=None,
              help="Input (required): eta, tau, xi, zeta ...")
@click.option("--to", "output_name", metavar="OUTPUT", default=None,
              help="Output (required): a state (u, w, q, theta, v, p, r, phi, psi) or alpha, "
                   "beta.")
@renamed("--input", "--from", "input_name", required=True)
@renamed("--output", "--to", "output_name", required=True)
@_target_options
@click.option("--bode", "bode_path", type=click.Path(dir_okay=False), default=None,
              help="Write a Bode plot (png, svg or pdf).")
@click.option("--nyquist", "nyquist_path", type=click.Path(dir_okay=False), default=None,
              help="Write a Nyquist plot (png, svg or pdf).")
@click.option("--json", "as_json", is_flag=True, help="Print one JSON document.")
def tf_cmd(target, output_name, input_name, deriv_method, pitch_gravity, model_axis,
           bode_path, nyquist_path, as_json) -> None:
    """Transfer function OUTPUT/INPUT of TARGET in polynomial and factorised form (Cook
    chapter 11), with the denominator factors named after the modes, and step information."""
    from .common import UsageProblem, _fail, _json_out, _console
    from ..errors import FlightdynError
    from ..control import bode, nyquist, output_names, step_info, transfer_function
    tgt = _load_target(target, deriv_method, pitch_gravity, model_axis)
    model = next((m for m in tgt.models.values() if m.has_input(input_name)), None)
    if model is None:
        valid = sorted({i for m in tgt.models.values() for i in m.inputs})
        raise UsageProblem(f"--from: unknown input '{input_name}' for {tgt.label}; valid "
                           "inputs: " + ", ".join(valid))
    if output_name not in output_names(model):
        raise UsageProblem(f"--to: unknown output '{output_name}' for input "
                           f"'{input_name}' of {tgt.label}; valid outputs: "
                           + ", ".join(output_names(model)))
    try:
        tf = transfer_function(model, output_name, input_name)
        info = step_info(tf)
    except (FlightdynError, ValueError) as exc:
        _fail(exc)
    doc = tf.to_dict()
    doc["target"] = tgt.label
    doc["step_info"] = info.to_dict()
    check_finite(doc, "the transfer function")
    if bode_path:
        from ..control.plots import plot_bode
        _write_plot(lambda p: plot_bode(bode(tf), p, title=f"{tgt.label}: "
                                        f"{output_name}/{input_name}"), bode_path)
    if nyquist_path:
        from ..control.plots import plot_nyquist
        _write_plot(lambda p: plot_nyquist(nyquist(tf), p), nyquist_path)
    if as_json:
        _json_out(doc)
        return
    con = _console()
    con.print(bold_head(tgt.label) + f": {output_name}/{input_name} "
              f"[{tf.output_unit} per {tf.input_unit}]")
    con.print(f"polynomial: {tf.polynomial()}")
    con.print(f"factorised: {tf.factorised()}")
    for f in tf.denominator_factors:
        desc = (f"zeta = {f.damping_ratio:.4g}, omega_n = {f.natural_frequency:.4g} rad/s"
                if f.kind == "quadratic" else
                (f"T = {f.time_constant:.4g} s" if f.kind == "first-order" else "s"))
        con.print(f"  {f.text():<28} {f.mode or '-':<14} {desc}")
    if info.note:
        con.print(f"step: {info.note}")
    else:
        con.print(f"step: rise {_fmt(info.rise_time)} s, settling {_fmt(info.settling_time)} s,"
                  f" overshoot {_fmt(info.overshoot)} %, steady state "
                  f"{_fmt(info.steady_state)}")
    for n in tf.notes:
        con.print(f"note: {n}", style="dim")


COMMANDS.append(tf_cmd)


# --- sas ------------------------------------------------------------------------------------

@click.command("sas")
@click.argument("target")
@jsbsim_options
@click.option("--loop", type=click.Choice(["pitch-damper", "yaw-damper", "roll-damper",
                                           "alpha-feedback", "nz-feedback"]), required=True,
              help="Augmentation loop.")
@click.option("--gain", type=Number(minimum=0.0), default=None,
              help="Feedback gain k >= 0 [rad per unit of feedback].")
@click.option("--auto", "auto", is_flag=True,
              help="Find the smallest gain giving Level 1 for the loop's criteria.")
@class_category_options
@click.option("--actuator", type=TIME_S, default="0.0495", show_default=True,
              help="Actuator time constant (a bare number is seconds; 0 for an ideal "
                   "actuator).")
@click.option("--sensor", type=TIME_S, default="0", show_default=True,
              help="Sensor time constant (a bare number is seconds).")
@click.option("--washout", type=TIME_S, default=None,
              help="Washout time constant (a bare number is seconds; default 3 s for the yaw "
                   "damper, 0 = none).")
@click.option("--max-gain", type=Number(minimum=0.0), default="30", show_default=True,
              help="Largest gain searched (> 0).")
@_target_options
@click.option("--plot", type=click.Path(dir_okay=False), default=None,
              help="Write the root locus and open/closed-loop responses (png, svg or pdf).")
@click.option("--json", "as_json", is_flag=True, help="Print one JSON document.")
def sas_cmd(target, loop, gain, auto, aircraft_class, category, actuator, sensor, washout,
            max_gain, deriv_method, pitch_gravity, model_axis, plot, as_json) -> None:
    """Stability augmentation of TARGET: evaluate a gain (--gain) or find the smallest one
    giving Level 1 handling qualities for the loop (--auto), with the closed-loop modes."""
    from .common import UsageProblem, _fail, _json_out, _console
    from ..errors import FlightdynError
    from ..control.sas import design_sas
    if (gain is None) == (not auto):
        raise UsageProblem("give exactly one of --gain K and --auto")
    aircraft_class, category = class_and_category(aircraft_class, category,
                                                  former_default=True)
    if not max_gain:
        raise UsageProblem("--max-gain must be > 0")
    tgt = _load_target(target, deriv_method, pitch_gravity, model_axis)
    try:
        d = design_sas(tgt, loop, gain=gain, auto=auto, aircraft_class=aircraft_class,
                       category=category, actuator=actuator or None, sensor=sensor or None,
                       washout=washout, max_gain=max_gain)
    except FlightdynError as exc:
        _fail(exc, usage=True)
    except ValueError as exc:
        _fail(exc)
    doc = d.to_dict()
    doc["target"] = tgt.label
    check_finite(doc, "the augmentation design")
    if plot:
        from ..control.plots import plot_sas
        _write_plot(lambda p: plot_sas(d, p), plot)
    if as_json:
        _json_out(doc)
        return
    con = _console()
    con.print(bold_head(tgt.label) + f": {loop}, {d.message}")
    _print_report(d.open_loop, "open loop")
    if d.closed_loop is not None:
        _print_report(d.closed_loop, f"closed loop, gain {d.gain:.4g}")
        from ..formatting import root_tolerance, shown_root
        tol = root_tolerance(d.closed_model.A)  # zero to working precision: printed 0
        con.print("closed-loop roots [1/s]:")
        for z, lab in zip(d.closed_roots, d.labels):
            z = shown_root(z, tol)
            con.print(f"  {lab or '-':<14} {z.real:+.4g} {z.imag:+.4g}j")


COMMANDS.append(sas_cmd)
