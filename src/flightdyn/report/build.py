""":func:`build_report`: the sections of a target's report, in page order."""

from __future__ import annotations

from ..handling.report import AircraftClass, Category
from ..options import parse_option
from .responses import responses_section
from .results import Report
from .sections import (aircraft_section, analyses, handling_section, model_section,
                       modes_section, splane_section, statics_section)

__all__ = ["build_report", "SPECIFICATIONS"]

#: The specifications a rating may follow (:func:`flightdyn.handling.handling_qualities`).
SPECIFICATIONS = ("MIL-F-8785C", "MIL-STD-1797A")


def build_report(target, aircraft_class: str | None = None, category: str | None = None, *,
                 specification: str = "MIL-F-8785C", figures: bool = True,
                 **load_options) -> Report:
    """The report of ``target``.

    Parameters
    ----------
    target : Target or str
        A resolved :class:`flightdyn.targets.Target`, or what the command line's TARGET
        names (loaded by :func:`flightdyn.targets.load_target` with ``load_options``:
        ``method``, ``axis``, ``pitch_gravity``, ``kinematics``, ``state``).
    aircraft_class, category : str, optional
        MIL-F-8785C airplane class ('I', 'II', 'II-C', 'II-L', 'III', 'IV') and flight-phase
        category ('A', 'B', 'C'); both, or neither (the handling-qualities section is then
        left out, saying why).
    specification : str
        'MIL-F-8785C' or 'MIL-STD-1797A'.
    figures : bool
        Draw the figures (s-plane, responses, charts); False gives the tables only, each
        figure's place saying it was left out (a small page, built in a fraction of the
        time).

    Returns
    -------
    Report
        Frozen; ``Report.to_html()`` is the page.
    """
    from ..errors import InputError
    if isinstance(target, str):
        from ..targets import load_target
        target = load_target(target, **load_options)
    elif load_options:
        raise InputError("load options apply to a target name, not to a loaded Target: "
                         + ", ".join(load_options), field="target")
    if (aircraft_class is None) != (category is None):
        raise InputError("give both the airplane class and the flight-phase category, or "
                         "neither", field="aircraft_class" if aircraft_class is None
                         else "category")
    if aircraft_class is not None:
        aircraft_class = parse_option(AircraftClass, aircraft_class, "aircraft class").value
        category = parse_option(Category, category, "category").value
    spec = str(specification).upper()
    if spec not in SPECIFICATIONS:
        raise InputError(f"unknown specification '{specification}'; valid: "
                         + ", ".join(SPECIFICATIONS), field="specification")
    modal = analyses(target)
    sections = (aircraft_section(target), model_section(target), modes_section(target, modal),
                splane_section(target, modal, figures), responses_section(target, figures),
                handling_section(target, aircraft_class, category, spec, figures),
                statics_section(target, figures))
    ac = target.aircraft
    return Report(label=target.label, title=(ac.title if ac is not None else ""),
                  kind=target.kind, method=target.method, sections=sections,
                  version=_version())


def _version() -> str:
    """The installed flightdyn's version ('' when it is not installed)."""
    from importlib.metadata import PackageNotFoundError, version
    try:
        return version("flightdyn")
    except PackageNotFoundError:
        return ""
