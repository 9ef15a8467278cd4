"""``flightdyn compare A B``: two aircraft models side by side (modes, derivatives) and the
model differences behind their differences (:func:`flightdyn.jsbsim.compare.compare`).
The JSBSim flags (--altitude, --speed, ...) apply to whichever TARGET is a JSBSim aircraft.
Also the JSBSim branch of ``derivatives`` (:func:`jsbsim_derivatives`).
"""

from __future__ import annotations

import click

from ..errors import FlightdynError
from .common import META_KEY, _console, _fail, _fmt, _json_out, _load, bold_head, check_finite
from .jsbsim import _FLAGS, _OPTIONS, parse_jsbsim_options

COMMANDS: list[click.Command] = []


def _load_one(target: str, values: dict, any_jsbsim: bool):
    from ..jsbsim.paths import is_jsbsim_target
    root = click.get_current_context().find_root()
    if is_jsbsim_target(target) or not any_jsbsim:
        root.meta[META_KEY] = parse_jsbsim_options(target, values)
    else:
        root.meta[META_KEY] = None
    return _load(target)


def _emit(make_doc, as_json: bool, printer) -> None:
    """One document from ``make_doc()`` (a library error: one paragraph), checked finite,
    as JSON or through ``printer``."""
    try:
        doc = make_doc()
    except (FlightdynError, ValueError) as exc:
        _fail(exc)
    check_finite(doc)
    if as_json:
        _json_out(doc)
    else:
        printer(doc)


def _compare(first, second, values, as_json) -> None:
    from ..jsbsim.compare import compare
    from ..jsbsim.paths import is_jsbsim_target
    any_jsbsim = is_jsbsim_target(first) or is_jsbsim_target(second)
    a = _load_one(first, values, any_jsbsim)
    b = _load_one(second, values, any_jsbsim)
    _emit(lambda: compare(a, b).to_dict(), as_json, _print)


def jsbsim_derivatives(target: str, as_json: bool) -> None:
    """``derivatives jsbsim:NAME``: recovered from the linearisation, both forms."""
    from ..jsbsim.derivatives import derivatives_document
    tgt = _load(target)
    _emit(lambda: derivatives_document(tgt.linearization), as_json, _print_derivatives)


def _print_derivatives(doc) -> None:
    from rich.table import Table
    con = _console()
    con.print(bold_head(doc["aircraft"]) + f": derivatives from the {doc['source']}; "
              f"{doc['axes']} axes")
    for n in doc["notes"]:
        con.print(f"note: {n}")
    dim, nd = doc["dimensional"], doc["normalised"]
    for axis in ("longitudinal", "lateral"):
        t = Table(title=f"{axis} derivatives (body axes)")
        for col in ("derivative", "dimensional", "unit", "normalised (Cook)"):
            t.add_column(col)
        for k, v in dim[axis].items():
            t.add_row(k, _fmt(v, ".5g"), dim["units"].get(k, ""), _fmt(nd[axis][k], ".5g"))
        con.print(t)


def _print(doc) -> None:
    from rich.table import Table
    con = _console()
    la, lb = doc["targets"]
    con.print(bold_head(la) + " against " + bold_head(lb))
    for axis, modes in doc["modes"].items():
        t = Table(title=f"{axis} modes (omega_n [rad/s], zeta [-], T [s])")
        for col in ("mode", f"{la} omega_n", "zeta", "T", f"{lb} omega_n", "zeta", "T"):
            t.add_column(col)
        for name, pair in modes.items():
            cells = []
            for lab in (la, lb):
                m = pair.get(lab) or {}
                cells += [_fmt(m.get("natural_frequency")), _fmt(m.get("damping_ratio")),
                          _fmt(m.get("time_constant"))]
            t.add_row(name, *cells)
        con.print(t)
    t = Table(title="derivatives (Cook's normalised form, body axes)")
    for col in ("derivative", la, lb):
        t.add_column(col)
    for name, pair in doc["derivatives"].items():
        t.add_row(name, _fmt(pair.get(la)), _fmt(pair.get(lb)))
    con.print(t)
    con.print("model differences:")
    for d in doc["differences"]:
        con.print(f"  - {d}")


@click.command("compare")
@click.argument("first")
@click.argument("second")
@click.option("--json", "as_json", is_flag=True, help="Print one JSON document.")
def compare_cmd(first, second, as_json, **values) -> None:
    """Compare two aircraft models, e.g. the catalogue's CR-2144 747 and JSBSim's B747:
    'flightdyn compare b747-fc9 jsbsim:B747 --altitude "40000 ft" --speed "0.8 mach"'.
    Modes and normalised body-axis derivatives side by side, and the model differences
    (weight, reference geometry, FCS, data source) that explain theirs."""
    _compare(first, second, {k: values.get(k) for k in _FLAGS}, as_json)


for _opt in reversed(_OPTIONS):
    compare_cmd = _opt(compare_cmd)
COMMANDS.append(compare_cmd)
