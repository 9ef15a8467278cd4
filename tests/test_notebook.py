"""examples/chapter4.ipynb, the chapter-4 tutorial as a notebook (issue 17).

It is generated from docs/tutorials/04-assignment.md (tools/make_notebook.py), so the
committed file must be the generated one; it is stored without outputs; and it runs from
top to bottom with nbclient in the python3 kernel of ipykernel, in a scratch copy of
examples/ (where the notebook lives), its figures written there.
"""

from __future__ import annotations

import os
import shutil
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOK = ROOT / "examples" / "chapter4.ipynb"
sys.path.insert(0, str(ROOT / "tools"))

nbformat = pytest.importorskip("nbformat", reason="the notebook tests need nbformat "
                               "(the test extras)")


def _read():
    return nbformat.read(NOTEBOOK, as_version=4)


def test_the_notebook_is_the_tutorial_page():
    import make_notebook
    assert NOTEBOOK.read_text(encoding="utf-8") == make_notebook.render(), (
        "examples/chapter4.ipynb is not in sync with docs/tutorials/04-assignment.md: "
        "run python tools/make_notebook.py")


def test_no_outputs_are_committed():
    nb = _read()
    code = [c for c in nb.cells if c.cell_type == "code"]
    assert len(code) >= 8
    for cell in code:
        assert cell.outputs == [], cell.source[:60]
        assert cell.execution_count is None, cell.source[:60]


def test_the_notebook_runs(tmp_path, monkeypatch):
    nbclient = pytest.importorskip("nbclient", reason="running the notebook needs nbclient")
    pytest.importorskip("ipykernel", reason="running the notebook needs ipykernel")
    work = tmp_path / "examples"
    shutil.copytree(ROOT / "examples" / "assignment", work / "assignment")
    nb = _read()
    # the kernel (a subprocess) imports this checkout's flightdyn and draws off-screen
    path = os.environ.get("PYTHONPATH", "")
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join(p for p in (str(ROOT / "src"), path) if p))
    monkeypatch.setenv("MPLBACKEND", "Agg")
    client = nbclient.NotebookClient(nb, timeout=300, kernel_name="python3",
                                     resources={"metadata": {"path": str(work)}})
    client.execute()
    for name in ("a7-chapter4.png", "a7-zoom.png", "f4-chapter4.png", "f4-ramp-hold.png"):
        assert (work / name).stat().st_size > 10_000, name
    shown = [o for c in nb.cells if c.cell_type == "code" for o in c.outputs
             if "image/png" in o.get("data", {})]
    assert len(shown) == 4, "each figure of the page is shown in the notebook"
    text = "".join(o.get("text", "") for c in nb.cells if c.cell_type == "code"
                   for o in c.outputs)
    assert "short period: omega_n" in text and "rk4" in text
