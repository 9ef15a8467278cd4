"""The HTML page of a :class:`~flightdyn.report.results.Report`, its CSS and its figures.

One self-contained file: the CSS is inline (a print style sheet included, so the browser's
print gives a clean PDF), each figure is an inline ``<svg>`` element made by matplotlib, and
the page has no script. A Content-Security-Policy meta element (``default-src 'none'``)
forbids every request but the inline styles and ``data:`` images, so even a figure or a text
that tried to name an outside resource could not make the browser fetch it. Every text that
comes from the user's files is escaped here or in :func:`flightdyn.display.html_table`.
"""

from __future__ import annotations

import html
import io
import re
from typing import Any, Callable, Iterable

__all__ = ["render_page", "svg_of", "esc", "paragraph", "figure", "CSP"]

#: The page's Content-Security-Policy: nothing is fetched; inline CSS and data: images only.
CSP = "default-src 'none'; style-src 'unsafe-inline'; img-src data:; font-src data:"

_CSS = """
:root { --ink: #1b1f24; --mute: #57606a; --line: #d0d7de; --band: #f6f8fa; }
* { box-sizing: border-box; }
body { font: 14px/1.45 system-ui, -apple-system, "Segoe UI", Roboto, "DejaVu Sans", sans-serif;
       color: var(--ink); margin: 0 auto; max-width: 1100px; padding: 1.5rem; }
h1 { font-size: 1.6rem; margin: 0 0 .2rem; }
h2 { font-size: 1.2rem; border-bottom: 2px solid var(--line); padding-bottom: .2rem;
     margin-top: 2rem; }
h3 { font-size: 1rem; margin: 1.2rem 0 .4rem; }
.subtitle, .skipped, footer, .note { color: var(--mute); }
.skipped { font-style: italic; }
nav ol { columns: 2; margin: .5rem 0; }
table.flightdyn { border-collapse: collapse; margin: .4rem 0 .8rem; font-size: 13px; }
table.flightdyn caption { text-align: left; font-weight: 600; padding: .2rem 0; }
table.flightdyn th, table.flightdyn td { border: 1px solid var(--line); padding: .15rem .5rem;
     text-align: right; font-variant-numeric: tabular-nums; }
table.flightdyn th { background: var(--band); }
table.flightdyn td:first-child, table.flightdyn th:first-child { text-align: left; }
figure { margin: .6rem 0 1rem; break-inside: avoid; page-break-inside: avoid; }
figure svg { width: 100%; height: auto; display: block; }
figcaption { color: var(--mute); font-size: 12px; }
.grid { display: flex; flex-wrap: wrap; gap: 0 2rem; align-items: flex-start; }
footer { margin-top: 2rem; border-top: 1px solid var(--line); padding-top: .4rem;
         font-size: 12px; }
@media print {
  @page { size: A4; margin: 14mm; }
  body { max-width: none; padding: 0; font-size: 11px; }
  nav { display: none; }
  h2 { break-after: avoid; page-break-after: avoid; }
  section { break-before: auto; }
  table.flightdyn { font-size: 10px; break-inside: avoid; }
  a { color: inherit; text-decoration: none; }
}
"""


def esc(text: Any) -> str:
    """``text`` as HTML text: &, <, >, and both quotes escaped."""
    return html.escape(str(text), quote=True)


def paragraph(text: str, cls: str | None = None) -> str:
    """An escaped ``<p>`` (with a class when given)."""
    attr = f' class="{esc(cls)}"' if cls else ""
    return f"<p{attr}>{esc(text)}</p>"


def bullet_list(items: Iterable[str]) -> str:
    """An escaped ``<ul>`` of ``items`` ('' when there are none)."""
    items = [i for i in items if i]
    if not items:
        return ""
    return "<ul>" + "".join(f"<li>{esc(i)}</li>" for i in items) + "</ul>"


_SVG_HEAD = re.compile(r"^.*?(?=<svg\b)", re.S)
_SVG_SIZE = re.compile(r'<svg\b([^>]*?)\swidth="([^"]+)"\s+height="([^"]+)"')


def svg_of(fig: Any, salt: str) -> str:
    """The matplotlib figure ``fig`` as the text of one inline ``<svg>`` element.

    Text stays text (``svg.fonttype: none``: selectable, small); ``salt`` makes the ids of
    this figure's definitions differ from those of the page's other figures (matplotlib
    derives them from ``svg.hashsalt``), and no date is written, so the same report gives
    the same page. The XML declaration and doctype are dropped (not allowed inside HTML);
    the fixed width and height become a maximum width, the height following the viewBox.
    """
    import matplotlib
    buf = io.StringIO()
    with matplotlib.rc_context({"svg.fonttype": "none", "svg.hashsalt": salt}):
        fig.savefig(buf, format="svg", metadata={"Date": None})
    text = _SVG_HEAD.sub("", buf.getvalue(), count=1)
    text = _SVG_SIZE.sub(lambda m: f'<svg{m.group(1)} style="max-width:{m.group(2)}"',
                         text, count=1)
    return _own_ids(text, re.sub(r"[^A-Za-z0-9_-]", "_", salt))


_ID = re.compile(r'\bid="([^"]+)"')


def _own_ids(svg: str, prefix: str) -> str:
    """Every id of ``svg`` (and every reference to one: ``url(#id)``, ``href="#id"``) with
    ``prefix``: matplotlib names the parts of each figure alike ('figure_1', 'axes_1'),
    and the ids of one HTML page must differ."""
    ids = set(_ID.findall(svg))
    if not ids:
        return svg

    def ref(m: re.Match) -> str:
        name = m.group(2)
        return f"{m.group(1)}{prefix}-{name}" if name in ids else m.group(0)

    svg = _ID.sub(lambda m: f'id="{prefix}-{m.group(1)}"', svg)
    return re.sub(r'(url\(#|href="#)([^)"]+)', ref, svg)


def figure(make: Callable[[], Any], salt: str, caption: str, draw: bool = True) -> str:
    """A ``<figure>`` with the inline SVG of the figure ``make()`` draws and an escaped
    caption; with ``draw`` False, nothing is drawn and a line says the figure is left out."""
    if not draw:
        return paragraph(f"Figure left out (built without figures): {caption}", "skipped")
    return (f'<figure role="img" aria-label="{esc(caption)}">{svg_of(make(), salt)}'
            f"<figcaption>{esc(caption)}</figcaption></figure>")


def _section_html(s) -> str:
    head = f'<section id="{esc(s.key)}"><h2>{esc(s.title)}</h2>'
    if s.skipped is not None:
        return head + paragraph(f"Left out: {s.skipped}", "skipped") + "</section>"
    return head + s.body + "</section>"


def render_page(report) -> str:
    """The whole page of ``report`` (a :class:`~flightdyn.report.results.Report`)."""
    title = f"{report.label}: flightdyn report"
    toc = "".join(f'<li><a href="#{esc(s.key)}">{esc(s.title)}</a>'
                  + (" (left out)" if s.skipped is not None else "") + "</li>"
                  for s in report.sections)
    parts = [
        "<!DOCTYPE html>",
        '<html lang="en"><head><meta charset="utf-8">',
        f'<meta http-equiv="Content-Security-Policy" content="{esc(CSP)}">',
        '<meta name="viewport" content="width=device-width, initial-scale=1">',
        f'<meta name="generator" content="flightdyn {esc(report.version)}">',
        f"<title>{esc(title)}</title><style>{_CSS}</style></head><body>",
        f"<header><h1>{esc(report.label)}</h1>",
        paragraph(report.title, "subtitle") if report.title else "",
        "</header>",
        f"<nav><ol>{toc}</ol></nav>",
        *(_section_html(s) for s in report.sections),
        f"<footer>Made by flightdyn {esc(report.version)}: SI units and radians inside, "
        "angles shown in degrees where the unit says so. One self-contained file: no script, "
        "no request to the network.</footer>",
        "</body></html>",
    ]
    return "\n".join(p for p in parts if p) + "\n"
