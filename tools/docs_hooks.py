"""mkdocs hooks of the flightdyn site (mkdocs.yml ``hooks:``).

While the site is built:

* every page under ``tutorials/`` and ``how-to/`` is run (tools/docs_blocks.py): its python
  and console blocks execute in order, a failing block stops the build with the page and
  line; the page is rendered with the real outputs, and the figures its blocks write are
  published next to it (``tutorials/03-modes.md`` -> ``tutorials/03-modes/roots.png``);
* ``validation/reference-cases.md`` is generated from the test data
  (tools/docs_validation.py);
* a link from a page to a repository file outside docs/ (``../examples/f4c_long.m``) is
  served: the file is published under ``repo/`` and the link points there; a link to a
  folder or to a Markdown file outside docs/ becomes its plain text (they are not pages of
  the site).

The site documents this checkout: ``src/`` is put first on ``sys.path``.
"""

from __future__ import annotations

import os
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
# mkdocs puts this folder on sys.path only while it loads the hook: the imports are made now
for _p in (str(ROOT / "src"), str(ROOT / "tools")):
    if _p not in sys.path:
        sys.path.insert(0, _p)

import docs_blocks  # noqa: E402
import docs_validation  # noqa: E402
from mkdocs.exceptions import PluginError  # noqa: E402
from mkdocs.structure.files import File  # noqa: E402

#: the folders of the site whose pages are executed
EXECUTED = ("tutorials/", "how-to/")
VALIDATION_PAGE = "validation/reference-cases.md"
_LINK = re.compile(r"\[(?P<label>[^\]\n]*)\]\((?P<target>\.\./[^)\s#]+)\)")
_runs: dict[str, docs_blocks.PageRun] = {}


def _figure_prefix(src_uri: str) -> str:
    return src_uri.removesuffix(".md") + "/"


def _outside(page_uri: str, target: str) -> Path | None:
    """The repository path a page's relative link reaches, when it leaves docs/."""
    docs = ROOT / "docs"
    path = Path(os.path.normpath(docs / Path(page_uri).parent / target))
    if path.is_relative_to(docs) or not path.is_relative_to(ROOT):
        return None
    return path


def on_files(files, config):
    """Run the executed pages, publish their figures, generate the validation page and
    publish the repository files the pages link to."""
    _runs.clear()
    published: set[str] = set()
    for f in list(files.documentation_pages()):
        if f.src_uri.startswith(EXECUTED):
            try:
                run = docs_blocks.run_page(Path(f.abs_src_path), page=f.src_uri)
            except docs_blocks.DocsBlockError as exc:
                raise PluginError(str(exc)) from None
            _runs[f.src_uri] = run
            for name, content in run.figures.items():
                files.append(File.generated(config, _figure_prefix(f.src_uri) + name,
                                            content=content))
        text = Path(f.abs_src_path).read_text(encoding="utf-8")
        for m in _LINK.finditer(text):
            path = _outside(f.src_uri, m["target"])
            if path and path.is_file() and path.suffix != ".md":
                uri = "repo/" + path.relative_to(ROOT).as_posix()
                if uri not in published:
                    published.add(uri)
                    files.append(File.generated(config, uri, abs_src_path=str(path)))
    files.append(File.generated(config, VALIDATION_PAGE, content=docs_validation.page()))
    return files


def _relink(markdown: str, page_uri: str) -> str:
    def sub(m: re.Match) -> str:
        path = _outside(page_uri, m["target"])
        if path is None:
            return m[0]
        if path.is_file() and path.suffix != ".md":
            uri = "repo/" + path.relative_to(ROOT).as_posix()
            return f"[{m['label']}]({os.path.relpath(uri, Path(page_uri).parent)})"
        return m["label"] if m["label"].startswith("`") else f"`{m['label']}`"
    return _LINK.sub(sub, markdown)


def on_page_markdown(markdown, page, config, files):
    """A run page with its real outputs; links out of docs/ served or made plain."""
    uri = page.file.src_uri
    if uri in _runs:
        markdown = docs_blocks.render(markdown, _runs[uri])
    return _relink(markdown, uri)


#: click 8.3 marks an option without a default with a sentinel, which mkdocs-click 0.9
#: prints in the CLI reference's Default column as is
_UNSET = "<td><code>Sentinel.UNSET</code></td>"


def on_page_content(html, page, config, files):
    """The CLI reference's options without a default say '-', not click's sentinel."""
    return html.replace(_UNSET, "<td>-</td>")
