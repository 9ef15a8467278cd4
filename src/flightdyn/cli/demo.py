"""The ``flightdyn demo`` command: the main job in one go, and the course's chapter-4 figures.

The modes of a catalogue aircraft with its root plot and 2-deg step responses, or (with
``--chapter-4``) the course's chapter-4 handouts and responses. Only argument parsing and
formatting here; the computations are the library's.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import click

from ..errors import FlightdynError, InputError
from .common import (_console, _fail, _fmt, _json_out, _load, check_finite, safe_name,
                     write_output)
from .flags import renamed
from .linear import _handout_header, _modes_document, _plot_roots, _print_modes

COMMANDS: list[click.Command] = []

# --- demo --------------------------------------------------------------------------------------


@click.command()
@click.option("--aircraft", "name", default="b747-fc5", show_default=True,
              help="Catalogue aircraft to analyse.")
@click.option("--chapter-4", "chapter4", is_flag=True,
              help="Instead, the course's chapter-4 figures (A-7 and F-4, summary figures "
                   "4.2, 4.4, 4.5): the .m handouts, then step, ramp-hold and impulse, analytic "
                   "and numerical, over the course's spans and zoomed over the fast modes.")
@click.option("-o", "--output", "out_dir", type=click.Path(file_okay=False),
              default="flightdyn-demo", show_default=True,
              help="Folder for the plots and CSV files.")
@renamed("--out", "--output", "out_dir", type=click.Path(file_okay=False))
@click.option("--json", "as_json", is_flag=True,
              help="Print one JSON document (what was computed and the files written).")
def demo(name: str, chapter4: bool, out_dir: str, as_json: bool) -> None:
    """Modes of a catalogue aircraft and its response plots (the main job, in one go)."""
    out = Path(out_dir)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        _fail(InputError(f"cannot create the folder: {exc.strerror}", file=out_dir), usage=True)
    if chapter4:
        return _chapter4_demo(out, as_json)
    from ..linear.plotting import plot_response
    from ..linear.response import response as run_response
    tgt = _load(name)
    stem = safe_name(name)  # '../p.toml' -> 'p': every file stays inside the folder
    try:
        doc = _modes_document(tgt)
    except (FlightdynError, ValueError) as exc:
        _fail(exc)
    check_finite(doc, "the modes")
    if not as_json:
        _print_modes(tgt, doc)
    _plot_roots(tgt, out / f"{stem}-roots.png", root=out)
    written = [out / f"{stem}-roots.png"]
    steps = []
    for key, model in tgt.models.items():
        inp, t_end = _demo_case(key, model)
        try:
            res = run_response(model, inp, "step", math.radians(2.0), t_end, n_points=2001,
                               method="both")
        except (FlightdynError, ValueError) as exc:
            _fail(exc)
        check_finite(res.to_dict(), f"the {key} step response")
        png = out / f"{stem}-{key}-step-{safe_name(inp)}.png"
        csv = out / f"{stem}-{key}-step-{safe_name(inp)}.csv"
        write_output(png, lambda p: plot_response(res, p), what="plot", root=out)
        write_output(csv, res.to_csv, what="CSV file", root=out)
        written += [png, csv]
        diff = max(res.comparison.max_abs_difference.values()) if res.comparison else None
        steps.append({"model": key, "input": inp, "amplitude": math.radians(2.0),
                      "t_end": t_end, "max_abs_difference": diff})
        if not as_json:
            _console().print(f"{key}: 2 deg {inp} step to {t_end:g} s, analytic vs numerical "
                             f"max |difference| {_fmt(diff, '.2e')}")
    if as_json:  # each file written was announced on stderr (write_output)
        _json_out({"modes": doc, "steps": steps, "written": [str(p) for p in written]})
        return


def _demo_case(key: str, model) -> tuple[str, float]:
    """The demo's input and span for one model: a 2-deg elevator step over 700 s, an aileron
    step over 350 s, or, for a generic .m model, its first input over the span of its axis."""
    from ..linear.response import default_span
    first = {"longitudinal": "eta", "lateral": "xi"}
    if key in first and model.has_input(first[key]):
        return first[key], default_span(key)
    return model.inputs[0], default_span(model.axis.value)


def _chapter4_demo(out: Path, as_json: bool = False) -> None:
    """The course's chapter-4 figures from .m handouts written for the catalogue entries."""
    from rich.table import Table
    from ..assignment import CHAPTER4_CASES, chapter4_responses
    from ..io.matfile import read_m, write_m
    from ..linear.plotting import plot_chapter4
    from ..linear.response import zoom_response
    con = _console()
    table = Table(title="chapter 4: numerical (rk45) against analytical (modal)")
    for col in ("figure", "aircraft", "axis", "kind", "largest relative difference", "warnings"):
        table.add_column(col)
    written: list[Path] = []
    skipped: list[str] = []
    rows: list[dict] = []
    for case in CHAPTER4_CASES:
        if case.catalogue is None:
            skipped.append(f"figure {case.figure} ({case.aircraft}): not drawn -- {case.missing}")
            continue
        tgt = _load(case.catalogue)
        stem = re.sub(r"\W", "", case.catalogue)  # a MATLAB name: 'a-7a' -> 'a7a'
        handout = out / f"{stem}_{'long' if case.axis == 'longitudinal' else 'lat'}.m"
        if handout not in written:
            write_output(handout, lambda p: write_m(p, tgt.models[case.axis],
                                                    header=_handout_header(tgt, case.axis)),
                         what=".m handout", root=out)
            written.append(handout)
        try:
            model = read_m(handout)
        except (FlightdynError, ValueError, OSError) as exc:
            _fail(exc)
        results = chapter4_responses(case, model)
        title = (f"{case.aircraft} as {tgt.aircraft.title}: {case.axis}, course figure "
                 f"{case.figure}")
        png = out / f"{case.key}-chapter4.png"
        zpng = out / f"{case.key}-chapter4-zoom.png"
        write_output(png, lambda p: plot_chapter4(results, p, title=title), what="plot",
                     root=out)
        zoomed = {k: zoom_response(r) for k, r in results.items()}
        write_output(zpng, lambda p: plot_chapter4(zoomed, p, title=title + " (zoomed over "
                                                   "the fast modes)"), what="plot", root=out)
        written += [png, zpng]
        for kind, res in results.items():
            csv = out / f"{case.key}-{kind}.csv"
            write_output(csv, res.to_csv, what="CSV file", root=out)
            written.append(csv)
            rows.append({"figure": case.figure, "aircraft": case.catalogue, "axis": case.axis,
                         "kind": kind, "max_rel_difference": float(max(res.comparison.max_rel)),
                         "warnings": list(res.warnings)})
            table.add_row(case.figure, case.catalogue, case.axis, kind,
                          f"{float(max(res.comparison.max_rel)):.2e}", str(len(res.warnings)))
    if as_json:
        _json_out({"cases": rows, "notes": skipped, "written": [str(p) for p in written]})
        return
    con.print(table)
    for line in skipped:
        con.print(f"note: {line}")


COMMANDS += [demo]
