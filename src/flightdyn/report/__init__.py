"""The one-page HTML report of a TARGET (issue 17): what ``flightdyn report`` writes.

:func:`build_report` takes a resolved :class:`flightdyn.targets.Target` (or a name, loaded
as the command line's TARGET) and returns a frozen :class:`Report`: its sections in order,
each either built or left out with the one line that says why. ``Report.html`` is the page:
one self-contained HTML file (inline CSS, figures as inline SVG, no script and a
Content-Security-Policy that forbids any request, print CSS), every text from the user's
files escaped. Nothing here prints or writes a file; the CLI writes ``Report.html``.

Modules: :mod:`.results` (the frozen ``Section`` and ``Report``), :mod:`.sections` (the
aircraft, the model, modes, the s-plane, handling qualities, static stability),
:mod:`.responses` (the step responses, analytic and numerical, with their difference),
:mod:`.page` (the HTML page, its CSS and the figures as SVG text).
"""

from __future__ import annotations

from .build import build_report
from .results import Report, Section

__all__ = ["build_report", "Report", "Section"]
