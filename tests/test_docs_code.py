"""The documentation site builds, strict, with every tutorial and how-to page executed
(issue 17).

``mkdocs build --strict`` runs once into a scratch folder; its hook (tools/docs_hooks.py)
runs the python and console blocks of docs/tutorials/ and docs/how-to/ (tools/docs_blocks.py),
so a page whose code no longer runs fails the build, and publishes the figures those runs
write. The tests then read the built site: every page's figures are there and were drawn by
the run (none is committed), the real outputs are shown, the CLI reference lists every
command, the API reference the entry points, and the validation page its tables. The
collector itself is tested on small pages: a failing block names its page and line.
"""

from __future__ import annotations

import html as html_module
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
sys.path.insert(0, str(ROOT / "tools"))

import docs_blocks  # noqa: E402

EXECUTED = sorted([*DOCS.glob("tutorials/*.md"), *DOCS.glob("how-to/*.md")])
IMAGE = re.compile(r"!\[[^\]]*\]\(([^)\s]+)\)")


def _html(site: Path, page: Path) -> str:
    rel = page.relative_to(DOCS).with_suffix("")
    target = site / "index.html" if rel.name == "index" and rel.parent == Path(".") else (
        site / rel.parent / "index.html" if rel.name == "index" else site / rel / "index.html")
    return target.read_text(encoding="utf-8")


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    for mod in ("mkdocs", "material", "mkdocstrings", "mkdocstrings_handlers.python",
                "mkdocs_click"):
        pytest.importorskip(mod, reason="building the site needs the docs extra "
                            "(pip install '.[docs]')")
    out = tmp_path_factory.mktemp("site") / "site"
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(
        p for p in (str(ROOT / "src"), os.environ.get("PYTHONPATH", "")) if p),
        MPLBACKEND="Agg", NO_MKDOCS_2_WARNING="1")
    r = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "-f",
                        str(ROOT / "mkdocs.yml"), "-d", str(out)], cwd=out.parent, env=env,
                       capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-6000:]
    return out, r.stderr


def test_the_site_builds_strict_without_warnings(site):
    out, log = site
    assert (out / "index.html").is_file()
    assert "WARNING" not in log, log


def test_every_tutorial_and_how_to_runs_something():
    assert len([p for p in EXECUTED if p.parent.name == "tutorials"]) >= 9
    assert len([p for p in EXECUTED if p.parent.name == "how-to"]) >= 4
    for page in EXECUTED:
        if page.name == "index.md":
            continue
        ran = [b for b in docs_blocks.blocks(page.read_text()) if b.lang in docs_blocks.RUN]
        assert ran, f"{page.name} has no python or console block"


@pytest.mark.parametrize("page", EXECUTED, ids=[p.relative_to(DOCS).as_posix() for p in EXECUTED])
def test_a_page_shows_its_figures_and_outputs(page, site):
    out, _ = site
    text = page.read_text(encoding="utf-8")
    html = _html(out, page)
    for src in IMAGE.findall(text):
        figure = (out / page.relative_to(DOCS).parent / src)
        assert figure.is_file() and figure.stat().st_size > 5_000, src
        assert Path(src).name in html
        committed = (page.parent / src)
        assert not committed.exists(), f"{src}: the figure is drawn by the build, not committed"
    shown = html_module.unescape(re.sub(r"<[^>]+>", "", html))
    for block in docs_blocks.blocks(text):
        if block.lang == "console":
            for written, _ in docs_blocks.commands(block.body):
                first = written.splitlines()[0].rstrip("\\").strip()
                assert first in shown, first


def test_the_figures_are_not_in_the_repository():
    r = subprocess.run(["git", "ls-files", "docs/tutorials", "docs/how-to"], cwd=ROOT,
                       capture_output=True, text=True)
    if r.returncode != 0:
        pytest.skip("not a git checkout")
    assert not [f for f in r.stdout.split() if f.endswith(docs_blocks.FIGURES)]


def test_the_cli_reference_lists_every_command(site):
    from flightdyn.cli import cli
    out, _ = site
    html = (out / "reference" / "cli" / "index.html").read_text(encoding="utf-8")
    for name in cli.commands:
        assert f"flightdyn {name}" in html, name
    assert "Sentinel" not in html, "an option without a default shows click's sentinel"


def test_the_api_reference_documents_the_entry_points(site):
    out, _ = site
    html = (out / "reference" / "api" / "index.html").read_text(encoding="utf-8")
    for name in ("load", "modes", "response", "trim", "linearize", "simulate"):
        assert f'id="flightdyn.api.{name}"' in html, name
    assert 'id="flightdyn.linear.mode_types.ModalAnalysis"' in html
    # the entry points of the sweeps, the report and JSBSim aircraft (issues 17-19)
    for ident in ("flightdyn.sweep.sweep", "flightdyn.report.build_report",
                  "flightdyn.jsbsim.target.load", "flightdyn.jsbsim.compare.compare"):
        assert f'id="{ident}"' in html, ident


def test_the_validation_page_is_generated_with_every_reference_case(site):
    from flightdyn import catalog
    out, _ = site
    html = (out / "validation" / "reference-cases" / "index.html").read_text(encoding="utf-8")
    for name in catalog.names():
        if any(catalog.load(name).published_modes.get(m) for m in
               ("short_period", "phugoid", "dutch_roll", "roll", "spiral")):
            assert f"<code>{name}</code>" in html, name
    for heading in ("Reduced-order approximations", "Standard Atmosphere", "Digital DATCOM",
                    "Rotor cases"):
        assert heading in html


# The Theory pages whose equations are in MathJax, with course equation numbers each shows
# (the numbers the page cites, from the AERO0003 course summary).
NUMBERED = {
    "theory.md": ("2.51", "3.28"),
    "nonlinear.md": ("1.9, 1.63-1.65", "1.66-1.68", "2.18-2.21"),
    "static-stability.md": ("5.11", "5.18", "5.56", "5.64", "5.68", "5.71"),
    "first-principles.md": ("5.9-5.10", "5.11", "5.18-5.20", "5.26"),
    "handling-qualities.md": (),   # no course equation numbers on the page
    "control.md": (),
    "rotorcraft.md": ("8.28", "8.31", "8.34", "8.38", "8.40", "8.44", "8.45"),
    "simulation.md": (),
    "geometry.md": ("1.3", "1.6, 6.1", "6.2"),
}


@pytest.mark.parametrize("name", sorted(NUMBERED))
def test_the_theory_pages_have_numbered_equations(name, site):
    out, _ = site
    html = _html(out, DOCS / name)
    assert 'class="arithmatex"' in html
    for number in NUMBERED[name]:
        assert rf"\tag{{{number}}}" in html, number
    tags = re.findall(r"\\tag\{([^}]*)\}", html)
    assert len(tags) == len(set(tags)), f"{name}: an equation number is tagged twice"


# --- the collector on small pages ----------------------------------------------------------

def test_console_commands_join_continuations():
    body = "$ flightdyn modes f-4c \\\n    --json\nsome output\n$ flightdyn aircraft list\n"
    assert docs_blocks.commands(body) == [
        ("$ flightdyn modes f-4c \\\n    --json", "flightdyn modes f-4c --json"),
        ("$ flightdyn aircraft list", "flightdyn aircraft list")]


def _page(tmp_path, text):
    p = tmp_path / "page.md"
    p.write_text(text)
    return p


def test_a_failing_python_block_names_its_page_and_line(tmp_path):
    p = _page(tmp_path, "# t\n\n```python\nx = 1\n```\n\ntext\n\n```python\ny = x +\n```\n")
    with pytest.raises(docs_blocks.DocsBlockError) as info:
        docs_blocks.run_page(p, page="t.md")
    assert info.value.page == "t.md" and info.value.line == 9


def test_a_failing_command_and_a_foreign_command_are_refused(tmp_path):
    bad = _page(tmp_path, "```console\n$ flightdyn modes no-such-aircraft\n```\n")
    with pytest.raises(docs_blocks.DocsBlockError, match="exited 2|exited 1"):
        docs_blocks.run_page(bad, page="t.md")
    foreign = _page(tmp_path, "```console\n$ rm -rf /\n```\n")
    with pytest.raises(docs_blocks.DocsBlockError, match="only flightdyn commands"):
        docs_blocks.run_page(foreign, page="t.md")


def test_render_shows_the_real_outputs_and_the_figures_are_collected(tmp_path):
    text = ("```python\nimport matplotlib.pyplot as plt\nfig, ax = plt.subplots()\n"
            "ax.plot([0, 1])\nfig.savefig('f.png')\nprint('hello', 6 * 7)\n```\n\n"
            "```console\n$ flightdyn aircraft list\nstale output\n```\n")
    run = docs_blocks.run_page(_page(tmp_path, text), page="t.md")
    assert set(run.figures) == {"f.png"}
    assert run.figures["f.png"][:4] == b"\x89PNG"
    shown = docs_blocks.render(text, run)
    assert "hello 42" in shown and "stale output" not in shown
    assert "b747-fc5" in shown  # the catalogue list, as the command printed it
