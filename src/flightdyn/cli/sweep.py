"""``flightdyn sweep``: trims, linearisations, modes and handling levels over a grid.

Parsing and formatting only: the request is :func:`flightdyn.sweep.plan`, the run
:func:`flightdyn.sweep.compute` (docs/sweep.md). With ``-o FILE`` the rows are appended to
``FILE.partial.jsonl`` as chunks finish, so an interrupted sweep is resumed by the same
command with ``--resume``; the checkpoint is removed once the table is written.
"""

from __future__ import annotations

from pathlib import Path

import click

from ..errors import FlightdynError, InputError
from .common import (UsageProblem, UserFileError, _console, _json_out, bold_head,
                     check_output, note_input, write_output)
from .flags import CATEGORIES, CLASSES, _Choice, derivatives_option
from .output import progress_callback

COMMANDS: list[click.Command] = []

_AXIS_HELP = ("a range START:STOP:STEP with a unit, a list A,B,C or one value")


def _usage(exc: InputError):
    """A library error about a flag's value: exit 2, naming the flag; else exit 1."""
    fld = exc.field or ""
    if fld == "target" and not exc.file:
        raise UsageProblem(exc.message) from None
    if fld.startswith("--") and not exc.file:
        raise UsageProblem(f"{fld}: {exc.message}") from None
    raise UserFileError(str(exc)) from None


@click.command("sweep")
@click.argument("target")
@click.option("--altitude", metavar="RANGE", default=None,
              help=f"Altitudes: {_AXIS_HELP}, e.g. '0:40000:5000ft'.")
@click.option("--speed", metavar="RANGE", default=None,
              help="True airspeeds ('200:260:20 m/s', '250,300 kt') or Mach numbers "
                   "('0.3:0.9:0.05 mach').")
@click.option("--mass", metavar="RANGE", default=None,
              help="Masses, e.g. '250000:350000:50000kg' (inertia scaled with the mass; a "
                   "JSBSim aircraft's reached by its fuel).")
@click.option("--cg", metavar="RANGE", default=None,
              help="cg positions as fractions of the MAC, e.g. '0.15:0.35:0.05'.")
@click.option("--cg-ref", type=float, default=None, metavar="H",
              help="The cg (fraction of the MAC) the target's derivatives refer to (default: "
                   "a geometry's cg; a catalogue aircraft states none).")
@click.option("--condition", "conditions", metavar="CONDITION", multiple=True,
              help="Trim condition (repeatable, an axis): level, climb:GAMMA, descent:GAMMA, "
                   "turn:BANK, turn:nN, turn-rate:RATE, pullup:N (default level).")
@click.option("--set", "sets", metavar="FIELD=RANGE", multiple=True,
              help="A geometry target's geometry or [aero] field over a range (repeatable), "
                   "e.g. 'wing.span=10:12:0.5m'.")
@derivatives_option(old_method=False)
@click.option("--perturb", metavar="NAME=SD", multiple=True,
              help="Monte Carlo: relative standard deviation of a coefficient (repeatable), "
                   "e.g. 'Cm_q=10%'.")
@click.option("--samples", type=click.IntRange(min=0), default=0, show_default=True,
              help="Monte Carlo samples (an axis; needs --perturb).")
@click.option("--seed", type=int, default=0, show_default=True,
              help="Seed of the Monte Carlo draws (sample k is drawn from [seed, k]).")
@click.option("--class", "aircraft_class", type=_Choice(CLASSES, "--class"), default=None,
              help="MIL-F-8785C airplane class: rate each point (with --category).")
@click.option("--category", type=_Choice(CATEGORIES, "--category"), default=None,
              help="Flight-phase category A, B or C (with --class).")
@click.option("--spec", "specification", type=click.Choice(["mil-f-8785c", "mil-std-1797a"],
                                                           case_sensitive=False),
              default="mil-f-8785c", show_default=True, help="Specification of the ratings.")
@click.option("--static-margin", is_flag=True, help="Add the controls-fixed static margin.")
@click.option("-o", "--output", type=click.Path(dir_okay=False), default=None,
              help="The table: .parquet, .csv or .json.")
@click.option("--json", "as_json", is_flag=True, help="Print one JSON document.")
@click.option("--plot", type=click.Path(dir_okay=False), default=None,
              help="Mode and handling-level maps over the first two axes (png, svg, pdf).")
@click.option("--jobs", type=click.IntRange(min=1), default=None,
              help="Local worker processes (default: every core).")
@click.option("--scheduler", metavar="ADDRESS", default=None,
              help="Run on Dask: 'auto' (a local cluster of --jobs workers) or "
                   "tcp://HOST:PORT.")
@click.option("--chunk-size", type=click.IntRange(min=1), default=None,
              help="Points a task (default: an eighth of a worker's share, 8 to 64).")
@click.option("--resume", is_flag=True,
              help="Continue an interrupted sweep from OUTPUT.partial.jsonl (needs -o).")
def sweep_cmd(target, altitude, speed, mass, cg, cg_ref, conditions, sets, deriv_method,
              perturb, samples, seed, aircraft_class, category, specification, static_margin,
              output, as_json, plot, jobs, scheduler, chunk_size, resume) -> None:
    """Trim, linearise and rate TARGET over a grid of flight conditions (docs/sweep.md);
    a JSBSim aircraft (jsbsim:NAME) is trimmed by JSBSim at each point."""
    from .. import sweep as sw
    note_input(target)
    if resume and not output:
        raise UsageProblem("--resume continues the sweep written to -o FILE: give -o")
    for path, what in ((output, "table"), (plot, "plot")):
        if path:
            check_output(path, what=what)
    if output and Path(output).suffix.lower() not in sw.table.TABLE_FORMATS:
        raise UsageProblem(f"-o/--output: cannot write a table as '{Path(output).suffix or output}'"
                           f"; use one of: {', '.join(sw.table.TABLE_FORMATS)}")
    method = {"catalogue": "published"}.get(deriv_method, deriv_method)
    try:
        spec = sw.plan(target, altitude=altitude, speed=speed, mass=mass, cg=cg,
                       condition=list(conditions) or None, set=list(sets), derivatives=method,
                       perturb=list(perturb), samples=samples, seed=seed,
                       aircraft_class=aircraft_class, category=category,
                       specification=specification.upper(), static_margin=static_margin,
                       cg_reference=cg_ref)
    except InputError as exc:
        _usage(exc)
    except (FlightdynError, ValueError, OSError) as exc:
        raise UserFileError(str(exc)) from None
    checkpoint = f"{output}.partial.jsonl" if output else None
    try:
        with progress_callback(f"sweep {spec.n_points} points") as progress:
            df = sw.compute(spec, jobs=jobs, scheduler=scheduler, chunk_size=chunk_size,
                            checkpoint=checkpoint, resume=resume, progress=progress)
    except InputError as exc:
        _usage(exc)
    if output:
        write_output(output, lambda p: sw.write_table(df, p, spec), what="table")
    if plot:
        from ..sweep.plots import plot_sweep
        write_output(plot, lambda p: plot_sweep(spec, df, p), what="plot")
    if as_json:
        _json_out(sw.json_document(spec, df))
        return
    if output and not plot:
        _summary(spec, df, short=True)
        return
    _summary(spec, df)


def _summary(spec, df, *, short: bool = False) -> None:
    con = _console()
    bad = int((~df["trimmed"]).sum())
    con.print(bold_head(spec.target) + f": {spec.n_points} points, {bad} not trimmed")
    if short:
        return
    from rich.table import Table
    cols = ["point"] + [a.column for a in spec.axes] + [
        "trimmed", "short_period_frequency [rad/s]", "short_period_damping [-]",
        "dutch_roll_frequency [rad/s]", "dutch_roll_damping [-]"]
    if "level [-]" in df.columns:
        cols.append("level [-]")
    t = Table()
    for c in cols:
        t.add_column(c)
    for rec in df[cols].head(200).itertuples(index=False, name=None):
        t.add_row(*[f"{v:.4g}" if isinstance(v, float) else str(v) for v in rec])
    con.print(t)
    if len(df) > 200:
        con.print(f"(first 200 of {len(df)} rows; -o FILE writes them all)")
    for rec in df[~df["trimmed"]].head(20).itertuples():
        con.print(f"point {rec.point}: {rec.status}")


COMMANDS += [sweep_cmd]
