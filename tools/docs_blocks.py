"""Run the code blocks of a documentation page, so that the pages cannot drift from the code.

A page's fenced blocks are run in order, in a scratch folder that sees the repository's
``examples/`` (a symbolic link), in the page's own namespace:

* a ```` ```python ```` block is executed (our own documentation, never a user's input), and
  what it prints is kept;
* a ```` ```console ```` block holds commands, each on a line starting with ``$ flightdyn``
  (a trailing ``\\`` continues it on the next line); each runs through the command line
  in this process (``click.testing.CliRunner`` on :data:`flightdyn.cli.cli`) and must
  exit 0; its output (what a terminal shows) is kept. Any other line of the block is an
  output line, replaced by the real output when the page is rendered;
* ```` ```sh ```` and the other languages are shown only (``pip install ...``).

Every ``.png`` or ``.svg`` file the blocks write into the scratch folder is a figure of the
page; :func:`render` puts the real outputs under the blocks. The mkdocs hook
(``tools/docs_hooks.py``) runs the tutorials and how-to guides this way while the site is
built and publishes the figures next to the page (``tutorials/03-modes.md`` writes
``roots.png``: the page shows ``![...](03-modes/roots.png)``); tests/test_docs_code.py
builds the site and checks the result.
"""

from __future__ import annotations

import contextlib
import io
import os
import re
import shlex
import tempfile
import traceback
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
#: the languages that run; the others are shown only
RUN = ("python", "console")
FIGURES = (".png", ".svg")
#: a console command's output shown on the page is cut after this many lines
MAX_LINES = 40
_FENCE = re.compile(r"^```(?P<lang>[\w-]*)(?P<info>[^\n]*)\n(?P<body>.*?)^```[ \t]*$",
                    re.MULTILINE | re.DOTALL)
_PROMPT = "$ "


class DocsBlockError(RuntimeError):
    """A block of a page failed: the page, the line of the block and what went wrong."""

    def __init__(self, page: str, line: int, message: str) -> None:
        super().__init__(f"{page}:{line}: {message}")
        self.page, self.line, self.message = page, line, message


@dataclass(frozen=True)
class Block:
    """One fenced block: its language, text, character span in the page and first line."""

    lang: str
    body: str
    start: int
    end: int
    line: int


@dataclass(frozen=True)
class PageRun:
    """What running a page gave: each running block's output, and the figures written."""

    page: str
    outputs: tuple[tuple[Block, str], ...]
    figures: dict[str, bytes] = field(default_factory=dict)


def blocks(text: str) -> list[Block]:
    """The fenced blocks of a Markdown text, in order (top-level fences only)."""
    return [Block(m["lang"], m["body"], m.start(), m.end(), text.count("\n", 0, m.start()) + 1)
            for m in _FENCE.finditer(text)]


def commands(body: str) -> list[tuple[str, str]]:
    """The commands of a console block: ``(as written, joined)`` pairs, continuations kept
    in the first and joined in the second."""
    out: list[tuple[str, str]] = []
    lines = body.splitlines()
    i = 0
    while i < len(lines):
        if not lines[i].startswith(_PROMPT):
            i += 1
            continue
        written = [lines[i]]
        while written[-1].endswith("\\") and i + 1 < len(lines):
            i += 1
            written.append(lines[i])
        joined = " ".join(w.rstrip("\\").strip() for w in written)[len(_PROMPT):].strip()
        out.append(("\n".join(written), joined))
        i += 1
    return out


def _run_python(block: Block, namespace: dict, page: str) -> str:
    buf = io.StringIO()
    try:
        # blank lines before the body: a traceback names the line of the page itself
        code = compile("\n" * block.line + block.body, page, "exec")
        with contextlib.redirect_stdout(buf):
            exec(code, namespace)  # noqa: S102 - our own documentation's code, never user input
    except Exception:
        raise DocsBlockError(page, block.line, "the python block failed:\n"
                             + traceback.format_exc(limit=-3)) from None
    return buf.getvalue()


def _run_console(block: Block, page: str) -> str:
    from click.testing import CliRunner

    from flightdyn.cli import cli
    cmds = commands(block.body)
    if not cmds:
        raise DocsBlockError(page, block.line, "a console block holds no '$ flightdyn' line")
    shown = []
    for written, joined in cmds:
        words = shlex.split(joined, comments=True)
        if not words or words[0] != "flightdyn":
            raise DocsBlockError(page, block.line, f"only flightdyn commands run in a console "
                                 f"block (use ```sh to show others): {joined!r}")
        result = CliRunner().invoke(cli, words[1:], prog_name="flightdyn")
        if result.exit_code != 0:
            detail = "".join(traceback.format_exception(result.exception)) \
                if result.exception and not isinstance(result.exception, SystemExit) else ""
            raise DocsBlockError(page, block.line, f"{joined!r} exited {result.exit_code}:\n"
                                 f"{result.output}{detail}")
        lines = result.output.rstrip("\n").splitlines()
        if len(lines) > MAX_LINES:
            lines = lines[:MAX_LINES] + [f"... ({len(lines) - MAX_LINES} more lines)"]
        shown.append("\n".join([written, *lines]))
    return "\n".join(shown)


def run_page(path: Path, *, page: str | None = None) -> PageRun:
    """Run every python and console block of the page at ``path``, in order, in a scratch
    folder; ``page`` names it in errors (default: its path below docs/)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    page = page or path.relative_to(ROOT / "docs").as_posix()
    text = path.read_text(encoding="utf-8")
    outputs = []
    namespace: dict = {"__name__": "__docs__"}
    here = os.getcwd()
    with tempfile.TemporaryDirectory(prefix="flightdyn-docs-") as tmp:
        scratch = Path(tmp)
        (scratch / "examples").symlink_to(ROOT / "examples", target_is_directory=True)
        try:
            os.chdir(scratch)
            for block in blocks(text):
                if block.lang == "python":
                    outputs.append((block, _run_python(block, namespace, page)))
                elif block.lang == "console":
                    outputs.append((block, _run_console(block, page)))
        finally:
            os.chdir(here)
            plt.close("all")
        figures = {p.relative_to(scratch).as_posix(): p.read_bytes()
                   for p in sorted(scratch.rglob("*"))
                   if p.suffix in FIGURES and p.is_file() and "examples" not in
                   p.relative_to(scratch).parts[:1]}
    return PageRun(page, tuple(outputs), figures)


def render(text: str, run: PageRun) -> str:
    """The page's Markdown with the real outputs: a console block shows each command with
    what it printed; a python block that printed is followed by an ``output`` block."""
    out, pos = [], 0
    ran = [b for b in blocks(text) if b.lang in RUN]
    if len(ran) != len(run.outputs):
        raise DocsBlockError(run.page, 1, "the page changed since it was run")
    for block, (_, output) in zip(ran, run.outputs):
        out.append(text[pos:block.start])
        if block.lang == "console":
            out.append(f"```console\n{output}\n```")
        else:
            out.append(text[block.start:block.end])
            if output.strip():
                out.append(f'\n\n```text title="output"\n{output.rstrip()}\n```')
        pos = block.end
    out.append(text[pos:])
    return "".join(out)
