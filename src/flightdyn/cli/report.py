"""``flightdyn report``: the one-page HTML report of a TARGET (issue 17).

Parsing and writing only: the page is :func:`flightdyn.report.build_report`'s; the file is
written through :func:`.common.write_text_output` (one "wrote PATH" line, no
self-overwrite). Registered in flightdyn.cli (every command in :data:`COMMANDS`).
"""

from __future__ import annotations

import click

from .common import UsageProblem, _fail, _target_models, safe_name, write_text_output
from .flags import class_category_options, derivatives_option, model_options
from .jsbsim import jsbsim_options

#: click commands defined in this module, added to the root group by flightdyn.cli
COMMANDS: list = []


@click.command("report")
@click.argument("target")
@jsbsim_options
@click.option("-o", "--output", type=click.Path(dir_okay=False), default=None,
              help="The HTML file to write (default: report-NAME.html in the current "
                   "folder, NAME from TARGET).")
@class_category_options(required=False)
@click.option("--spec", "specification", type=click.Choice(["mil-f-8785c", "mil-std-1797a"],
              case_sensitive=False), default="mil-f-8785c", show_default=True,
              help="Specification of the handling-qualities rating.")
@click.option("--figures/--no-figures", default=True, show_default=True,
              help="Draw the figures (s-plane, responses, charts); --no-figures writes the "
                   "tables only.")
@model_options
@derivatives_option(old_method=False)
def report_cmd(target, output, aircraft_class, category, specification, figures,
               pitch_gravity, kinematics, lateral_state, model_axis, deriv_method) -> None:
    """Write a one-page, self-contained HTML report of TARGET: the aircraft and its sources,
    condition, mass and derivatives; the modes with their approximations; the s-plane; the
    step response to each input, analytic and numerical; the handling-qualities rating with
    its charts (with --class and --category); static stability (geometry files). Readable
    offline and printable (the browser's print gives a PDF)."""
    from ..errors import FlightdynError
    from ..report import build_report
    if (aircraft_class is None) != (category is None):
        missing = "--category" if category is None else "--class"
        raise UsageProblem(f"missing {missing}: give --class and --category together (the "
                           "handling-qualities rating needs both), or neither (the report "
                           "then leaves that section out)")
    path = output or f"report-{safe_name(target)}.html"
    tgt = _target_models(target, pitch_gravity, kinematics, lateral_state, model_axis,
                         deriv_method)
    try:
        rep = build_report(tgt, aircraft_class, category,
                           specification=specification.upper(), figures=figures)
        page = rep.to_html()
    except (FlightdynError, ValueError) as exc:
        _fail(exc)
    write_text_output(path, page, what="report")


COMMANDS.append(report_cmd)
