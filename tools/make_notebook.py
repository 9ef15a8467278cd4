"""Write examples/chapter4.ipynb from the chapter-4 tutorial (docs/tutorials/04-assignment.md).

The notebook is the page: its Markdown between the blocks becomes Markdown cells, each
python block a code cell, each figure of the page a cell that shows the file the code
wrote (``IPython.display.Image``). The notebook lives in ``examples/``, so the page's
paths ``examples/...`` lose that prefix. Outputs are never stored (the repository keeps
the notebook stripped). ``python tools/make_notebook.py`` writes it; ``--check`` only says
whether the committed one is in sync (tests/test_notebook.py checks the same).
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

import nbformat

ROOT = Path(__file__).resolve().parent.parent
PAGE = ROOT / "docs" / "tutorials" / "04-assignment.md"
NOTEBOOK = ROOT / "examples" / "chapter4.ipynb"
_FENCE = re.compile(r"^```(?P<lang>[\w-]*)[^\n]*\n(?P<body>.*?)^```[ \t]*$",
                    re.MULTILINE | re.DOTALL)
_IMAGE = re.compile(r"^!\[(?P<alt>[^\]]*)\]\((?P<src>[^)\s]+)\)[ \t]*$", re.MULTILINE)
_LINK = re.compile(r"\[(?P<label>[^\]\n]*)\]\((?P<target>[^)\s]+\.md)(#[^)]*)?\)")


def _markdown_cells(text: str) -> list:
    """Markdown cells of a stretch of the page: its figures become code cells showing the
    file; links to other pages of the site become their plain label."""
    cells, pos = [], 0
    for m in _IMAGE.finditer(text):
        cells.append(("markdown", text[pos:m.start()]))
        name = Path(m["src"]).name
        cells.append(("code", f'Image("{name}")  # {m["alt"]}'))
        pos = m.end()
    cells.append(("markdown", text[pos:]))
    return [(k, _LINK.sub(lambda x: x["label"], s) if k == "markdown" else s)
            for k, s in cells]


def notebook() -> nbformat.NotebookNode:
    """The notebook of the page, outputs empty."""
    text = PAGE.read_text(encoding="utf-8")
    parts, pos = [], 0
    for m in _FENCE.finditer(text):
        parts += _markdown_cells(text[pos:m.start()])
        body = m["body"].rstrip("\n")
        parts.append(("code", body.replace('"examples/', '"')) if m["lang"] == "python"
                     else ("markdown", m[0]))
        pos = m.end()
    parts += _markdown_cells(text[pos:])
    nb = nbformat.v4.new_notebook()
    nb.metadata = {"kernelspec": {"name": "python3", "display_name": "Python 3",
                                  "language": "python"},
                   "language_info": {"name": "python"}}
    cells = [nbformat.v4.new_code_cell("from IPython.display import Image")]
    for kind, source in parts:
        source = source.strip("\n")
        if not source.strip():
            continue
        cells.append(nbformat.v4.new_markdown_cell(source) if kind == "markdown"
                     else nbformat.v4.new_code_cell(source))
    for i, cell in enumerate(cells):
        cell["id"] = f"cell-{i:02d}"  # stable ids: the file changes only with the page
    nb.cells = cells
    return nb


def render() -> str:
    """The notebook file's text."""
    return nbformat.writes(notebook()) + "\n"


def main(argv: list[str]) -> int:
    text = render()
    if "--check" in argv:
        return 0 if NOTEBOOK.exists() and NOTEBOOK.read_text(encoding="utf-8") == text else 1
    NOTEBOOK.write_text(text, encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
