"""The aircraft and linear-model commands of ``flightdyn``: aircraft list/show, modes, model
export (and response, in :mod:`.response`).

The course's chapters 3-4 from the shell: the modes of a target with the chapter-3
approximations (and the modal form e^{At} = V e^{Lambda t} V^-1), its analytic and
numerical responses with their comparison, its .m/JSON export, and the demo of the main
job. Only argument parsing and formatting here; the computations are the library's.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import click

from .common import (UsageProblem, _console, _fail, _fmt, _json_out, _load, _method_line,
                     cli_name,
                     _target_models, bold_head, check_finite, check_output,
                     json_text, styled, write_output,
                     write_text_output)
from .jsbsim import jsbsim_options
from .flags import derivatives_option, model_format, model_options
from .response import response
from ..errors import FlightdynError, InputError
from ..formatting import column_header, root_tolerance, shown_root

COMMANDS: list[click.Command] = []

# --- modes -------------------------------------------------------------------------------------


def _modes_document(tgt, shape_reference: str | None = None, modal: bool = False) -> dict:
    from ..linear.approximations import approximations, estimate_error
    from ..linear.modal_form import modal_form
    from ..linear.modes import eigen_analysis
    if shape_reference and not any(shape_reference in m.states for m in tgt.models.values()):
        valid = sorted({s for m in tgt.models.values() for s in m.states})
        raise UsageProblem(f"--shape-reference '{shape_reference}' is not a state of "
                           f"{tgt.label}; states: {', '.join(valid)}")
    doc = {}
    for key, model in tgt.models.items():
        ref = shape_reference if shape_reference in model.states else None
        analysis = eigen_analysis(model, reference_state=ref)
        d = analysis.to_dict()
        est = approximations(model)
        for mode, m in zip(d["modes"], analysis.modes):
            mode["approximations"] = []
            for e in est:
                if e.mode != mode["name"]:
                    continue
                ad = e.to_dict()
                ad["error"] = estimate_error(e, m.eigenvalues)
                mode["approximations"].append(ad)
        d["axis"] = model.axis.value
        d["derivative_method"] = cli_name("method", tgt.method)
        file_notes = list((model.meta or {}).get("notes", ()))
        if file_notes:
            d["file_notes"] = file_notes
        if modal:
            d["modal_form"] = modal_form(model).to_dict()
        doc[key] = d
    return doc


@click.command()
@click.argument("target")
@jsbsim_options
@model_options
@derivatives_option()
@click.option("--json", "as_json", is_flag=True, help="Print one JSON document.")
@click.option("--plot", type=click.Path(dir_okay=False), default=None,
              help="Write an s-plane plot of the roots (png, svg or pdf).")
@click.option("--shape-reference", metavar="STATE", default=None,
              help="State to which mode shapes are referred (magnitude 1, phase 0), e.g. "
                   "theta or phi; default: the largest component of each mode.")
@click.option("--shapes", is_flag=True, help="Also print the mode shapes.")
@click.option("--modal-form", "modal", is_flag=True,
              help="Also print e^{At} = V e^{Lambda t} V^-1: the eigenvector matrix V, Lambda, "
                   "V^-1 and each input's modal coefficients d = V^-1 B (course eqs. "
                   "3.16-3.17, 3.23).")
def modes(target, pitch_gravity, kinematics, lateral_state, model_axis, deriv_method, as_json,
          plot, shape_reference, shapes, modal) -> None:
    """Eigenvalues and identified modes of TARGET, with the chapter-3 approximations.

    TARGET may also be a geometry file: its derivatives are then estimated first
    (--derivatives first-principles)."""
    tgt = _target_models(target, pitch_gravity, kinematics, lateral_state, model_axis,
                         deriv_method)
    try:
        doc = _modes_document(tgt, shape_reference, modal)
    except (FlightdynError, ValueError) as exc:
        _fail(exc)
    check_finite(doc, "the modes")
    if plot:
        _plot_roots(tgt, plot)
    if as_json:
        _json_out(doc)
        return
    _print_modes(tgt, doc)
    if shapes:
        _print_shapes(doc)
    if modal:
        _print_modal_forms(doc)


def _cx(z: list[float]) -> str:
    re, im = z
    if abs(im) <= 1e-14 * max(abs(re), 1e-300):
        return f"{re:.4g}"
    return f"{re:.4g}{'+' if im >= 0 else '-'}{abs(im):.4g}j"


def _print_modal_forms(doc) -> None:
    from rich.table import Table
    con = _console()
    for key, d in doc.items():
        f = d["modal_form"]
        con.print(bold_head(key) + f": e^(At) = V e^(Lambda t) V^-1 (course eqs. 3.16-3.17); "
                  f"eigenvectors of unit length, cond(V) = {f['condition']:.3g}, "
                  f"|V Lambda V^-1 - A|/|A| = {f['reconstruction_error']:.2g}")
        lam = Table(title="Lambda (diagonal) [1/s]")
        lam.add_column("k")
        lam.add_column("mode")
        lam.add_column("lambda_k")
        for k, (ev, name) in enumerate(zip(f["eigenvalues"], f["modes"]), 1):
            lam.add_row(str(k), name, _cx(ev))
        con.print(lam)
        for title, mat, rows in (("V (columns: eigenvectors v_k)", f["V"], d["states"]),
                                 ("V^-1", f["V_inv"], [str(k) for k in
                                                       range(1, len(f["modes"]) + 1)])):
            t = Table(title=title)
            t.add_column("")
            cols = ([str(k) for k in range(1, len(f["modes"]) + 1)] if title.startswith("V (")
                    else d["states"])
            for c in cols:
                t.add_column(c, no_wrap=True)
            for r, row in zip(rows, mat):
                t.add_row(r, *[_cx(z) for z in row])
            con.print(t)
        part = Table(title="modal coefficients of each input d = V^-1 b and their share")
        part.add_column("k")
        part.add_column("mode")
        for u in f["inputs"]:
            part.add_column(f"d ({u})", no_wrap=True)
            part.add_column("share", no_wrap=True)
        for k, name in enumerate(f["modes"]):
            cells = []
            for u in f["inputs"]:
                cells += [_cx(f["coefficients"][u][k]), f"{100 * f['participation'][u][k]:.1f} %"]
            part.add_row(str(k + 1), name, *cells)
        con.print(part)


def _print_shapes(doc) -> None:
    from rich.table import Table
    con = _console()
    for key, d in doc.items():
        t = Table(title=f"{key} mode shapes: magnitude (SI units) / phase (deg), relative to "
                        "the reference state")
        t.add_column("mode")
        t.add_column("reference")
        for s in d["states"]:
            t.add_column(s, no_wrap=True)
        for m in d["modes"]:
            shape = m.get("shape") or {}
            cells = [f"{shape[s]['magnitude']:.3g} /{shape[s]['phase_deg']:.0f}°"
                     if s in shape else "-" for s in d["states"]]
            t.add_row(m["name"], str(m.get("shape_reference", "")), *cells)
        con.print(t)


def _plot_roots(tgt, path, root=None) -> None:
    from ..linear.approximations import approximations
    from ..linear.modes import eigen_analysis
    from ..linear.splane import plot_roots
    analyses = [eigen_analysis(m) for m in tgt.models.values()]
    approx: dict[str, list] = {}
    for m in tgt.models.values():
        for e in approximations(m):
            approx.setdefault(f"{e.mode} ({e.method})", []).extend(e.eigenvalues)
    write_output(path, lambda p: plot_roots(analyses, p, approximations=approx), what="plot",
                 root=root)


#: the quantity columns of a modes table, each headed with its unit (formatting.COLUMN_UNITS)
_MODE_COLUMNS = ("eigenvalue", "omega_n", "zeta", "period", "t_half", "t_double", "T")


def _print_modes(tgt, doc) -> None:
    from rich.table import Table
    con = _console()
    con.print(bold_head(tgt.label)
              + (f": {tgt.aircraft.title}" if tgt.aircraft else ""))
    line = _method_line(tgt)
    if line:
        con.print(line)
    if tgt.estimate is not None:
        for w in tgt.estimate.warnings:
            con.print(styled(("warning:", "yellow"), f" {w}"))
    for key, d in doc.items():
        t = Table(title=f"{key} modes (states {', '.join(d['states'])})")
        later: list[str] = []
        for col in ("mode", *map(column_header, _MODE_COLUMNS), "root error"):
            t.add_column(col, no_wrap=True)
        tol = root_tolerance(tgt.models[key].A)  # printed 0 below it (formatting docstring)
        for m in d["modes"]:
            ev = m["eigenvalues"][0]
            t.add_row(m["name"], _fmt(shown_root(complex(ev[0], ev[1]), tol)),
                      _fmt(m["natural_frequency"]), _fmt(m["damping_ratio"]), _fmt(m["period"]),
                      _fmt(m["time_to_half"]), _fmt(m["time_to_double"]),
                      _fmt(m["time_constant"]), "")
            for a in m.get("approximations", []):
                aev = a["eigenvalues"][0] if a["eigenvalues"] else None
                eq = a["equation"]
                err = a.get("error", {}).get("eigenvalue")
                label = f"  ~ {a['method']}, " + (f"eq. {eq}" if eq[:1].isdigit() else eq)
                if aev is None:
                    t.add_row(label, "not computed", *[""] * 7, style="dim")
                else:
                    t.add_row(label, _fmt(shown_root(complex(*aev), tol)),
                              _fmt(a["natural_frequency"]), _fmt(a["damping_ratio"]),
                              _fmt(a["period"]), _fmt(a["time_to_half"]), _fmt(a["time_to_double"]),
                              _fmt(a["time_constant"]),
                              f"{100 * err:.1f} %" if err is not None else "-", style="dim")
                if a.get("note"):
                    later.append(f"{m['name']} ~ {a['method']}: {a['note']}")
            if m.get("note"):
                t.add_row(f"  note: {m['note']}", "", "", "", "", "", "", "", "", style="dim")
        con.print(t)
        for n in later + d.get("file_notes", []):
            con.print(f"note: {n}")


# --- model export -----------------------------------------------------------------------------


@click.command()
@click.argument("target")
@jsbsim_options
@model_options
@derivatives_option()
@click.option("--json", "as_json", is_flag=True,
              help="One JSON document (the default form: also without --json).")
@click.option("--format", "fmt", type=click.Choice(["m", "json"]), default=None,
              help="m: MATLAB .m text (json: deprecated, use --json).")
@click.option("-o", "--output", type=click.Path(dir_okay=False), default=None,
              help="Write to a file (for .m: one file per axis, NAME_long.m / NAME_lat.m).")
def model(target, pitch_gravity, kinematics, lateral_state, model_axis, deriv_method, as_json,
          fmt, output) -> None:
    """Print the concise state-space matrices A and B of TARGET (SI units, radians) as one
    JSON document, or as .m text with --format m."""
    fmt = model_format(fmt, as_json)
    tgt = _target_models(target, pitch_gravity, kinematics, lateral_state, model_axis,
                         deriv_method)
    if fmt == "json":
        doc = {k: m.to_dict() for k, m in tgt.models.items()}
        if output:
            write_text_output(output, json_text(doc), what="JSON file")
        else:
            _json_out(doc)
        return
    from ..io.matfile import format_m
    check_finite({k: (m.A, m.B) for k, m in tgt.models.items()}, "the model")
    paths = {}
    if output:
        for key in tgt.models:
            suffix = {"longitudinal": "_long", "lateral": "_lat"}.get(key, "")
            out = Path(output)
            paths[key] = (out.with_name(out.stem + suffix + ".m") if len(tgt.models) > 1
                          else out)
            check_output(paths[key], what=".m file")  # all refused before any is written
    for key, m in tgt.models.items():
        text = format_m(m, header=_handout_header(tgt, key))
        if output:
            path = paths[key]
            write_text_output(path, text, what=".m file")
            if not re.fullmatch(r"[A-Za-z][A-Za-z0-9_]*", path.stem):
                click.echo(f"note: '{path.stem}' is not a MATLAB name (a letter, then letters, "
                           f"digits or '_'): MATLAB runs it only as run('{path.name}')",
                           err=True)
        else:
            click.echo(text)


def _handout_header(tgt, axis: str) -> str | None:
    """Free-text header of a .m file written from an aircraft: what it is and its sources."""
    ac = tgt.aircraft
    if ac is None:
        return None
    lines = [f"{ac.title or ac.name} -- {axis} dynamics"]
    lines += [f"Source: {src}" for src in ac.sources]
    if tgt.method not in (None, "published"):
        lines.append(f"Derivatives estimated by the {tgt.method} method (flightdyn).")
    wrapped = []
    import textwrap
    for line in lines:
        wrapped += textwrap.wrap(line, 86, subsequent_indent="  ") or [""]
    return "\n".join(wrapped)


# --- aircraft ----------------------------------------------------------------------------------


@click.group("aircraft")
def aircraft() -> None:
    """The aircraft catalogue."""


@aircraft.command("list")
@click.option("--json", "as_json", is_flag=True, help="Print JSON.")
def aircraft_list(as_json: bool) -> None:
    """List the catalogue's aircraft-flight-conditions."""
    from .. import catalog
    rows = []
    for ac in catalog.entries():
        c = ac.condition
        rows.append({"name": ac.name, "title": ac.title, "altitude": c.altitude,
                     "airspeed": c.airspeed, "mach": c.mach,
                     "source": str(ac.sources[0]) if ac.sources else ""})
    if as_json:
        _json_out(rows)
        return
    from rich.table import Table
    t = Table(title="flightdyn catalogue")
    for col in ("name", "altitude [m]", "V0 [m/s]", "Mach", "description"):
        t.add_column(col)
    for r in rows:
        t.add_row(r["name"], f"{r['altitude']:.0f}", f"{r['airspeed']:.1f}", f"{r['mach']:.3f}",
                  next(a.title for a in catalog.entries() if a.name == r["name"]))
    _console().print(t)


@aircraft.command("show")
@click.argument("name")
@click.option("--json", "as_json", is_flag=True, help="Print JSON.")
def aircraft_show(name: str, as_json: bool) -> None:
    """Show one aircraft: condition, geometry, mass, derivatives and sources."""
    tgt = _load(name)
    ac = tgt.aircraft
    if ac is None:
        _fail(InputError("not an aircraft (a .m file holds only matrices)", file=name), usage=True)
    doc = {
        "name": ac.name, "title": ac.title,
        "condition": ac.condition.to_dict(),
        "geometry": ac.geometry.to_dict() if ac.geometry else None,
        "mass": ac.mass.to_dict() if ac.mass else None,
        "derivatives": ac.derivatives.to_dict(),
        "sources": [{"document": s.document, "where": s.where, "note": s.note}
                    for s in ac.sources],
        "notes": list(ac.notes),
        "published_modes": ac.published_modes,
    }
    check_finite(doc)
    if as_json:
        _json_out(doc)
        return
    con = _console()
    con.print(bold_head(ac.name) + f": {ac.title}")
    c = ac.condition
    con.print(f"condition: h = {c.altitude:.0f} m, V0 = {c.airspeed:.2f} m/s (M {c.mach:.3f}), "
              f"alpha_e = {math.degrees(c.alpha):.2f} deg, theta_e = {math.degrees(c.theta):.2f} "
              f"deg, rho = {c.rho:.4f} kg/m^3, g = {c.gravity:.4f} m/s^2")
    if ac.geometry:
        g = ac.geometry
        con.print(f"geometry: S = {g.S:.3f} m^2, b = {g.b:.3f} m, c = {g.c:.3f} m")
    if ac.mass:
        m = ac.mass
        con.print(f"mass: m = {m.mass:.1f} kg, Ix = {m.Ix:.4g}, Iy = {m.Iy:.4g}, Iz = {m.Iz:.4g}, "
                  f"Ixz = {m.Ixz:.4g} kg m^2 ({m.axes.value} axes)")
    d = ac.derivatives
    from rich.table import Table
    units = d.units()
    t = Table(title=f"derivatives: {d.form.value}, {d.axes.value} axes"
              + (", lateral primed" if d.primed else ""))
    t.add_column("name")
    t.add_column("value", justify="right")
    t.add_column("unit (SI)")
    for part in (d.longitudinal, d.lateral):
        if part is None:
            continue
        for k, v in part.to_dict().items():
            if v != 0.0:
                t.add_row(k, f"{v:.6g}", units.get(k, ""))
    con.print(t)
    for s in ac.sources:
        con.print(f"source: {s}")
    for n in ac.notes:
        con.print(f"note: {n}")


COMMANDS += [aircraft, modes, response, model]
