"""The frozen result of :func:`flightdyn.report.build_report`: its sections and the page.

A :class:`Section` is either built (``body`` holds its HTML, already escaped) or left out
(``skipped`` holds the one line that says why, shown in its place on the page). A
:class:`Report` is the ordered sections of one target with what they were built from;
:meth:`Report.to_html` is the self-contained page (:mod:`flightdyn.report.page`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

__all__ = ["Section", "Report"]


@dataclass(frozen=True)
class Section:
    """One part of the report.

    Parameters
    ----------
    key : str
        Stable identifier, also the HTML anchor: 'aircraft', 'model', 'modes', 's-plane',
        'responses', 'handling', 'statics'.
    title : str
        Heading shown on the page.
    body : str
        The section's HTML (every user text escaped); empty when ``skipped``.
    skipped : str or None
        Why the section does not apply to this target (one line), or None.
    """

    key: str
    title: str
    body: str = ""
    skipped: str | None = None

    def to_dict(self) -> dict:
        """JSON-ready: key, title, whether it was built and why not."""
        return {"key": self.key, "title": self.title, "built": self.skipped is None,
                "skipped": self.skipped}


@dataclass(frozen=True)
class Report:
    """The report of one target.

    Parameters
    ----------
    label : str
        The target's name (catalogue name, file name or the aircraft's name).
    title : str
        The aircraft's description ('' for a bare .m model).
    kind : str
        What the target was: 'catalogue', 'aircraft-file', 'matrix-file', 'geometry-file',
        'geometry' (:class:`flightdyn.targets.Target`).
    method : str or None
        Where the derivatives came from ('published', 'first-principles', 'datcom'; None
        for a bare model).
    sections : tuple of Section
        In page order.
    version : str
        The flightdyn version that built it (shown in the page footer).
    """

    label: str
    title: str
    kind: str
    method: str | None
    sections: tuple[Section, ...] = field(default_factory=tuple)
    version: str = ""

    def section(self, key: str) -> Section:
        """The section ``key``; KeyError naming the keys otherwise."""
        for s in self.sections:
            if s.key == key:
                return s
        raise KeyError(f"no section '{key}'; sections: "
                       + ", ".join(s.key for s in self.sections))

    def to_html(self) -> str:
        """The self-contained HTML page (:func:`flightdyn.report.page.render_page`)."""
        from .page import render_page
        return render_page(self)

    def to_dict(self) -> dict:
        """JSON-ready summary (the page itself is :meth:`to_html`)."""
        return {"label": self.label, "title": self.title, "kind": self.kind,
                "derivative_method": self.method,
                "sections": [s.to_dict() for s in self.sections], "version": self.version}

    def __repr__(self) -> str:
        built = [s.key for s in self.sections if s.skipped is None]
        return f"Report({self.label!r}: {', '.join(built) or 'no section'})"
