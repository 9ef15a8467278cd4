"""The geometry and derivative commands of ``flightdyn``: geometry, stability, derivatives.

A geometry file's derived references, its static stability (neutral point, static margin,
trim and manoeuvre), and its derivative set by first principles or DATCOM. Only argument
parsing and formatting here; the computations are the library's.
"""

from __future__ import annotations

import math
from pathlib import Path

import click

from ..errors import FlightdynError, InputError
from ..formatting import FIELD_UNITS
from .jsbsim import jsbsim_options
from .flags import derivatives_option
from .output import quantity_table
from .common import (UsageProblem, _console, _fail, _fmt, _jsbsim_options, _json_out,
                     bold_head, check_finite, note_input, option_value, styled, write_output)

COMMANDS: list[click.Command] = []


# --- geometry ------------------------------------------------------------------------------


@click.command("geometry")
@click.argument("target")
@click.option("--json", "as_json", is_flag=True, help="Print one JSON document.")
def geometry_cmd(target: str, as_json: bool) -> None:
    """Derived geometric references of a geometry file or catalogue geometry (navion, b747):
    areas, aspect ratios, MAC and its position, sweeps, tail and fin arms and volume ratios."""
    from ..io.geometry_file import catalog_geometry_names, load_catalog_geometry, load_geometry
    try:
        if Path(target).suffix.lower() == ".toml":
            if not Path(target).is_file():
                raise InputError("file not found", file=target)
            geo = load_geometry(target)
        elif target.lower() in catalog_geometry_names():
            geo = load_catalog_geometry(target.lower())
        else:
            import difflib
            close = difflib.get_close_matches(target.lower(), catalog_geometry_names(), n=3)
            raise UsageProblem(f"unknown geometry '{target}': give a .toml geometry file or one "
                               f"of {', '.join(catalog_geometry_names())}"
                               + (f" (did you mean {', '.join(close)}?)" if close else ""))
        doc = geo.to_dict()
        check_finite(doc)
    except UsageProblem:
        raise
    except (FlightdynError, ValueError, OSError) as exc:
        _fail(exc)
    if as_json:
        _json_out(doc)
        return
    con = _console()
    con.print(bold_head(doc.get("name") or target))
    con.print("SI units, angles in degrees (the JSON: SI, radians); fuselage sections: "
              "station x, width")
    con.print(quantity_table("derived geometry",
                             {k: v for k, v in doc.items() if k not in ("sources", "notes",
                                                                         "name")},
                             FIELD_UNITS))
    for n in doc.get("notes") or []:
        con.print(f"note: {n}")


@click.command("stability")
@click.argument("file")
@click.option("--cg", "cg", type=float, default=None,
              help="cg position h as a fraction of the MAC (default: the file's [cg]).")
@click.option("--speed", metavar="SPEED",
              default=None, help="Equivalent airspeed for trim and manoeuvre "
                                            "figures, e.g. '60 m/s', '120 kt'.")
@click.option("--cl-max", type=float, default=None,
              help="Maximum lift coefficient for the forward cg limit (elevator authority).")
@click.option("--plot", type=click.Path(dir_okay=False), default=None,
              help="C_m against C_L for cg positions around the chosen one (png, svg, pdf).")
@click.option("--json", "as_json", is_flag=True, help="Print one JSON document.")
def stability_cmd(file, cg, speed, cl_max, plot, as_json) -> None:
    """Static stability of FILE (a geometry file with a [static] table, or with [condition],
    [mass] and [aero] to estimate the coefficients from the geometry): neutral points and
    margins controls fixed and free, manoeuvre margins, trim, cg limits."""
    from ..io.static_file import load_static
    from ..statics import plot_cm_cl, static_stability
    from ..units import SPEED
    from ..io.geometry_file import _catalog_dir, catalog_geometry_names
    note_input(file)
    shipped = not Path(file).is_file() and file.lower() in catalog_geometry_names()
    if not shipped and (Path(file).suffix.lower() != ".toml" or not Path(file).is_file()):
        raise UsageProblem(f"{file}: give a .toml geometry file with a [static] table "
                           "(examples/static_example.toml), or with [condition], [mass] and "
                           "[aero], or a shipped geometry with them (navion)")
    try:
        from ..io.aircraft_file import parse_toml, read_text
        text = (_catalog_dir().joinpath(file.lower() + ".toml").read_text(encoding="utf-8")
                if shipped else read_text(file)[0])
        if shipped and "aero" not in parse_toml(text, file):
            raise InputError("this shipped geometry has no [aero] or [static] data for a static "
                             "analysis (see 'flightdyn geometry " + file + "' and its notes)",
                             file=file)
        if "aero" in parse_toml(text, file):
            from ..io.estimate_file import load_estimate
            est = load_estimate(file)
            data, h_file, geo = est.static, est.h, est.aircraft
        else:
            data, h_file, geo = load_static(file)
    except (FlightdynError, ValueError) as exc:
        _fail(exc)
    h = cg if cg is not None else h_file
    if h is None:
        raise UsageProblem("give the cg with --cg (fraction of the MAC) or in the file's [cg]")
    from ..geometry import H_RANGE
    if not H_RANGE[0] <= h <= H_RANGE[1]:
        raise UsageProblem(f"--cg {h:g}: the cg must lie between {H_RANGE[0]:g} and "
                           f"{H_RANGE[1]:g} MAC (a fraction of the MAC from its leading edge)")
    V = option_value(speed, SPEED, "--speed") if speed is not None else None
    try:
        rep = static_stability(data, h, airspeed=V, equivalent=True, C_L_max=cl_max)
    except (FlightdynError, ValueError) as exc:
        _fail(exc, usage=True)
    doc = rep.to_dict()
    check_finite(doc)
    if plot:
        write_output(plot, lambda p: plot_cm_cl(data, [h - 0.1, h, h + 0.1], p), what="plot")
    if as_json:
        _json_out(doc)
        return
    con = _console()
    con.print(bold_head(geo.name or file) + f": static stability at h = {h:.4g}")
    con.print("positions and margins as fractions of the MAC, angles in degrees (the JSON: "
              "SI, radians)")
    con.print(quantity_table("static stability", doc, FIELD_UNITS))


# --- derivatives -------------------------------------------------------------------------------


def _derivatives_document(est) -> dict:
    from ..derivatives.convert import to_axes
    from ..frames import Axes
    from ..statics import static_margin_from_pitch_stiffness, static_margins
    ds = est.derivatives
    ac = est.aircraft
    stab = to_axes(ds, Axes.STABILITY, ac.condition)
    sm = static_margins(est.static, est.h)
    lon = ds.longitudinal
    return {
        "aircraft": ac.name, "title": ac.title, "method": est.method,
        "form": ds.form.value, "axes": ds.axes.value,
        "derivatives": lon.to_dict(),
        "stability_axes": stab.longitudinal.to_dict(),
        "units": {k: v for k, v in ds.units().items() if k in lon.to_dict()},
        "condition": ac.condition.to_dict(),
        "cg": est.h,
        "neutral_point": sm.neutral_point,
        "static_margin": sm.static_margin,
        "static_margin_from_M_w": static_margin_from_pitch_stiffness(
            est.static, lon.M_w, ac.condition.airspeed, alpha_e=ac.condition.alpha)
        if est.inputs.kinematics.value == "course" else None,
        "inputs": [p.to_dict() for p in est.provenance],
        "warnings": list(est.warnings),
    }


def _deck_text(file: str) -> str | None:
    """The text of FILE if it is a Digital DATCOM deck (not a .toml), else None."""
    p = Path(file)
    if p.suffix.lower() == ".toml" or not p.is_file():
        return None
    from ..datcom.deck import is_deck
    try:
        text = p.read_text(encoding="utf-8", errors="replace")
    except OSError:
        return None
    return text if is_deck(text) else None


def _first_wing_case(file: str) -> int | None:
    from ..datcom.deck import load_deck
    for i, c in enumerate(load_deck(file).cases):
        if "WGPLNF" in c.namelists:
            return i + 1
    return None


#: the variable a non-dimensional DATCOM derivative is taken with respect to -> its unit
_DATCOM_UNITS = {"alpha": "1/rad", "beta": "1/rad", "de": "1/rad", "da": "1/rad",
                 "dr": "1/rad", "q": "1/(q c/2V)", "p": "1/(p b/2V)", "r": "1/(r b/2V)",
                 "alphadot": "1/(alphadot c/2V)", "u": "1/(u/V)"}


def _datcom_unit(name: str) -> str:
    """The unit of a DATCOM derivative such as 'Cm_q' (per rad, per unit rate q c/(2V) ...,
    as the JSON's ``units`` says)."""
    return _DATCOM_UNITS.get(name.rpartition("_")[2], "-")


def _datcom_document(res, breakdown: bool) -> dict:
    doc = {
        "aircraft": res.aircraft.name if res.aircraft else "deck case",
        "title": res.aircraft.title if res.aircraft else "Digital DATCOM deck case",
        "method": res.method,
        "axes": "stability",
        "units": "per rad; rate derivatives per unit q c/(2V), p b/(2V), r b/(2V); speed "
                 "derivatives per unit u/V",
        "derivatives": {k: d.value for k, d in res.derivatives.items()},
        "provenance": {k: d.to_dict() for k, d in res.derivatives.items()},
        "trim": {"CL": res.CL, "CD": res.CD, "alpha_e": res.alpha_e, "mach": res.mach},
        "cg": res.cg, "neutral_point": res.neutral_point,
        "static_margin": None if res.cg is None else res.neutral_point - res.cg,
        "warnings": list(res.warnings),
    }
    if breakdown:
        doc["breakdown"] = res.breakdown()
    return doc


@click.command("derivatives")
@click.argument("file")
@jsbsim_options
@derivatives_option(("first-principles", "datcom"),
                    help="How to estimate them (default first-principles): "
                         "first-principles, the quasi-steady expressions of course chapter 5 "
                         "(longitudinal, dimensional); datcom, DATCOM methods of course "
                         "chapters 6-7 (all non-dimensional derivatives, stability axes).")
@click.option("--breakdown", is_flag=True, help="datcom: also give each derivative by "
                                                "component (wing, body, tail, fin).")
@click.option("--case", "case", type=int, default=None,
              help="Digital DATCOM deck: the case number (1-based; default the first with a "
                   "wing).")
@click.option("--mach-index", type=int, default=1, show_default=True,
              help="Digital DATCOM deck: which MACH of $FLTCON (1-based).")
@click.option("--cd0", type=float, default=None,
              help="Digital DATCOM deck: zero-lift drag coefficient (default: estimated by the "
                   "DATCOM skin-friction build-up from the deck's sections).")
@click.option("--cl", "cl", type=float, default=None,
              help="Digital DATCOM deck: trim lift coefficient (default from WT; a deck "
                   "without WT is estimated at every ALSCHD angle, 'by_alpha').")
@click.option("--json", "as_json", is_flag=True, help="Print one JSON document.")
def derivatives_cmd(file, deriv_method, breakdown, case, mach_index, cd0, cl, as_json) -> None:
    """Estimate the derivative set of FILE (a geometry file with [condition], [mass] and
    [aero], a shipped geometry: navion, or -- with --derivatives datcom -- a Digital DATCOM
    for005 input deck) and show where every number came from. A JSBSim aircraft
    (jsbsim:NAME, with --altitude and --speed) gives the derivatives recovered from its
    linearisation."""
    if _jsbsim_options() is not None:
        if deriv_method or breakdown or case or cd0 is not None or cl is not None:
            raise UsageProblem("--derivatives, --breakdown, --case, --cd0 and --cl do not "
                               "apply to a JSBSim aircraft")
        from .compare import jsbsim_derivatives
        return jsbsim_derivatives(file, as_json)
    from ..io.estimate_file import load_estimate
    method = deriv_method or "first-principles"
    deck = _deck_text(file)
    try:
        if deck is not None:
            if method != "datcom":
                raise UsageProblem(f"{file} is a Digital DATCOM deck: use --derivatives datcom")
            from ..datcom.from_deck import estimate_deck_file, per_degree
            est, inp = estimate_deck_file(file, case=case, mach_index=mach_index - 1,
                                          CD0=cd0, CL=cl)
            doc = _datcom_document(est, breakdown)
            doc["deck"] = {"file": file, "case": case or _first_wing_case(file),
                           "caseid": inp.caseid, "mach": est.mach, "deriv": inp.deriv_unit}
            doc["derivatives_per_degree"] = per_degree(est)
            doc["aircraft"] = inp.caseid or doc["aircraft"]
            if est.by_alpha:
                doc["by_alpha"] = [p.to_dict() for p in est.by_alpha]
        else:
            est = load_estimate(file, method=method)
            doc = (_datcom_document(est, breakdown) if method == "datcom"
                   else _derivatives_document(est))
    except (FlightdynError, ValueError, OSError) as exc:
        _fail(exc)
    check_finite(doc)
    if as_json:
        _json_out(doc)
        return
    from rich.table import Table
    con = _console()
    con.print(bold_head(doc['aircraft']) + f": {doc['title']}")
    if method == "datcom":
        con.print(f"method: DATCOM (course chapters 6-7); stability axes, {doc['units']}; trim "
                  f"C_L = {est.CL:.4g}, C_D = {est.CD:.4g}, Mach {est.mach:.3g}")
        for w in doc["warnings"]:
            con.print(styled(("warning:", "yellow"), f" {w}"))
        comps = sorted({c for d in est.derivatives.values() for c in d.components})
        t = Table(title="derivatives (stability axes)")
        for col in ["derivative", "value", "unit"] + (comps if breakdown else []) + \
                ["method / source"]:
            t.add_column(col)
        for k, d in est.derivatives.items():
            cells = [_fmt(d.components.get(cp), ".4g") if cp in d.components else ""
                     for cp in comps] if breakdown else []
            note = styled(d.source, *((f"\n! {x}", "yellow") for x in d.warnings))
            t.add_row(k, _fmt(d.value, ".4g"), _datcom_unit(k), *cells, note)
        con.print(t)
        if deck is not None and est.by_alpha:
            from ..datcom.from_deck import by_alpha_table
            unit = "rad" if inp.deriv_unit == "rad" else "deg"
            for dyn in (False, True):
                head, rows = by_alpha_table(est, unit, dynamic=dyn)
                t = Table(title=f"{'dynamic' if dyn else 'static'} derivatives at each ALSCHD "
                                f"angle, per {unit} (as Digital DATCOM prints them)")
                for col in head:
                    t.add_column(col)
                for row in rows:
                    t.add_row(*(_fmt(v, ".4g") for v in row))
                con.print(t)
        return
    con.print(f"method: {method} (course chapter 5); {doc['form']} derivatives in {doc['axes']} "
              f"axes at alpha_e = {math.degrees(est.aircraft.condition.alpha):.3g} deg")
    for w in doc["warnings"]:
        con.print(styled(("warning:", "yellow"), f" {w}"))
    t = Table(title="inputs")
    for col in ("name", "value", "unit", "method", "source"):
        t.add_column(col)
    for p in doc["inputs"]:
        t.add_row(p["name"], _fmt(p["value"], ".5g"), p["unit"], p["method"],
                  p["source"])
    con.print(t)
    t = Table(title="longitudinal derivatives (SI)")
    for col in ("derivative", "body axes", "stability axes", "unit"):
        t.add_column(col)
    for k, v in doc["derivatives"].items():
        t.add_row(k, _fmt(v, ".5g"), _fmt(doc["stability_axes"][k], ".5g"),
                  doc["units"].get(k, ""))
    con.print(t)
    con.print(f"neutral point h_n = {doc['neutral_point']:.4f}, static margin K_n = "
              f"{doc['static_margin']:.4f} at h = {doc['cg']:.4f}"
              + (f" (from M_w: {doc['static_margin_from_M_w']:.4f})"
                 if doc["static_margin_from_M_w"] is not None else ""))


COMMANDS += [geometry_cmd, stability_cmd, derivatives_cmd]
