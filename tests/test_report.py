"""``flightdyn report`` and :mod:`flightdyn.report`: the one-page HTML report (issue 17).

Every catalogue aircraft is reported (tables only, to stay fast: the figures are drawn for
one target of each kind below); each kind of TARGET works (catalogue, .toml aircraft file,
.m file, geometry file, a shipped geometry with DATCOM); the numbers on the page are the
library's modes computed here independently of the report; user text is escaped; the page
names no outside resource. The page as a browser shows it: tests/test_report_browser.py.
"""

from __future__ import annotations

import dataclasses
import re
import shutil
from pathlib import Path

import pytest
from click.testing import CliRunner

from flightdyn import catalog
from flightdyn.cli import cli
from flightdyn.display import number
from flightdyn.errors import InputError
from flightdyn.linear.modes import eigen_analysis
from flightdyn.report import Report, build_report
from flightdyn.targets import load_target

EXAMPLES = Path(__file__).parents[1] / "examples"
GEOMETRY = Path(__file__).parents[1] / "src" / "flightdyn" / "catalog" / "geometry"
SECTIONS = ["aircraft", "model", "modes", "s-plane", "responses", "handling", "statics"]


def _run(*args, cwd: Path | None = None):
    runner = CliRunner()
    if cwd is None:
        return runner.invoke(cli, [str(a) for a in args], catch_exceptions=False)
    import os
    old = os.getcwd()
    os.chdir(cwd)
    try:
        return runner.invoke(cli, [str(a) for a in args], catch_exceptions=False)
    finally:
        os.chdir(old)


def _text(page: str) -> str:
    """The page's text as a reader sees it (tags dropped, entities of numbers kept)."""
    return re.sub(r"<[^>]+>", " ", page)


def _mode_numbers(target: str, **options) -> list[str]:
    """omega_n and zeta of every oscillatory mode, as the page's tables show numbers."""
    out = []
    for model in load_target(target, **options).models.values():
        for mode in eigen_analysis(model).modes:
            if mode.is_oscillatory:
                out += [number(mode.natural_frequency), number(mode.damping_ratio)]
    return out


def _outside_references(page: str) -> list[str]:
    """src/href attributes and CSS url()s that name anything but an anchor or data."""
    refs = re.findall(r'(?:src|href)\s*=\s*["\']([^"\']*)', page)
    refs += re.findall(r"url\(\s*['\"]?([^'\")]*)", page)
    return [r for r in refs if not (r.startswith("#") or r.startswith("data:"))]


@pytest.mark.parametrize("name", [ac.name for ac in catalog.entries()])
def test_every_catalogue_aircraft_is_reported(name, tmp_path):
    out = tmp_path / f"{name}.html"
    r = _run("report", name, "--class", "III", "--category", "B", "--no-figures", "-o", out)
    assert r.exit_code == 0, r.output
    assert r.stderr.strip() == f"wrote {out}"
    assert r.stdout == ""
    page = out.read_text(encoding="utf-8")
    assert page.startswith("<!DOCTYPE html>") and page.rstrip().endswith("</html>")
    for key in SECTIONS:
        assert f'<section id="{key}">' in page
    text = _text(page)
    for value in _mode_numbers(name):
        assert value in text, f"{value} (a mode of {name}) is not on the page"
    ac = catalog.load(name)
    assert ac.title.split(",")[0].replace("&", "&amp;") in page
    assert "Left out: the target gives no geometry" in page  # no geometry in the catalogue
    assert _outside_references(page) == []


def test_a_catalogue_report_with_its_figures(tmp_path):
    out = tmp_path / "fc5.html"
    r = _run("report", "b747-fc5", "--class", "III", "--category", "B", "-o", out)
    assert r.exit_code == 0, r.output
    page = out.read_text(encoding="utf-8")
    # s-plane, 3 inputs that act (tau has no derivative in CR-2144) each with its zoom,
    # and the handling charts
    assert page.count("<svg") == 1 + 2 * 3 + 1
    assert "input tau moves nothing" in page
    assert "<script" not in page.lower()
    assert "default-src &#x27;none&#x27;" in page and "@media print" in page
    assert "<?xml" not in page and "<!DOCTYPE svg" not in page
    assert _outside_references(page) == []
    ids = re.findall(r'\bid="([^"]+)"', page)
    assert len(ids) == len(set(ids)), "element ids repeat across the figures"
    text = _text(page)
    sp = eigen_analysis(load_target("b747-fc5").models["longitudinal"]).short_period
    assert number(sp.natural_frequency) in text and number(sp.damping_ratio) in text
    assert "NASA CR-2144" in text and "short_period_cap" in text
    assert "analytic - numerical" in text


def test_default_output_name_from_the_target(tmp_path):
    r = _run("report", "navion", "--no-figures", cwd=tmp_path)
    assert r.exit_code == 0, r.output
    assert (tmp_path / "report-navion.html").is_file()
    assert r.stderr.strip() == "wrote report-navion.html"
    page = (tmp_path / "report-navion.html").read_text(encoding="utf-8")
    assert "Left out: no airplane class and flight-phase category given" in page


def test_an_aircraft_file(tmp_path):
    out = tmp_path / "mine.html"
    r = _run("report", EXAMPLES / "my_aircraft.toml", "--class", "I", "--category", "B",
             "--no-figures", "-o", out)
    assert r.exit_code == 0, r.output
    page = out.read_text(encoding="utf-8")
    assert "my-navion" in page and "aircraft file" in page
    for value in _mode_numbers(str(EXAMPLES / "my_aircraft.toml")):
        assert value in _text(page)


def test_an_m_file_leaves_out_what_it_does_not_have(tmp_path):
    out = tmp_path / "a7.html"
    m = EXAMPLES / "a7a_long.m"
    r = _run("report", m, "--class", "IV", "--category", "A", "--no-figures", "-o", out)
    assert r.exit_code == 0, r.output
    page = out.read_text(encoding="utf-8")
    assert "Left out: a .m file holds only the matrices A and B" in page
    assert "Left out: the target gives no geometry" in page
    assert '<section id="handling"><h2>Handling qualities</h2><div>' in page
    for value in _mode_numbers(str(m)):
        assert value in _text(page)


def test_a_geometry_file_has_its_static_stability(tmp_path):
    geo = tmp_path / "my-navion-geometry.toml"
    shutil.copy(GEOMETRY / "navion.toml", geo)
    out = tmp_path / "geo.html"
    r = _run("report", geo, "--class", "I", "--category", "B", "-o", out)
    assert r.exit_code == 0, r.output
    page = out.read_text(encoding="utf-8")
    assert "first-principles method" in page
    static = load_target(str(geo)).estimate
    from flightdyn.statics import static_stability
    rep = static_stability(static.static, static.h)
    assert number(rep.neutral_point, ".6g") in _text(page)
    assert page.count("<svg") >= 3  # s-plane, responses, C_m-C_L (and charts)
    assert "Left out" not in page.split('<section id="statics">')[1]


def test_datcom_on_a_shipped_geometry(tmp_path):
    out = tmp_path / "d.html"
    r = _run("report", "navion", "--derivatives", "datcom", "--no-figures", "-o", out)
    assert r.exit_code == 0, r.output
    page = out.read_text(encoding="utf-8")
    est = load_target("navion", method="datcom").estimate
    assert number(est.neutral_point - est.cg, ".6g") in _text(page)
    for value in _mode_numbers("navion", method="datcom"):
        assert value in _text(page)


def test_user_text_is_escaped(tmp_path):
    text = (EXAMPLES / "my_aircraft.toml").read_text(encoding="utf-8")
    text = text.replace('title = "Navion at sea level, 176 ft/s (user file example)"',
                        'title = "<script>alert(1)</script> & <b>bold</b>"')
    assert "<script>" in text
    f = tmp_path / "evil.toml"
    f.write_text(text, encoding="utf-8")
    out = tmp_path / "evil.html"
    r = _run("report", f, "--no-figures", "-o", out)
    assert r.exit_code == 0, r.output
    page = out.read_text(encoding="utf-8")
    assert "<script" not in page and "<b>bold" not in page
    assert "&lt;script&gt;alert(1)&lt;/script&gt; &amp; &lt;b&gt;bold&lt;/b&gt;" in page


def test_usage_errors_are_one_paragraph(tmp_path):
    r = _run("report", "b747-fc5", "--class", "III", "-o", tmp_path / "x.html")
    assert r.exit_code == 2 and "missing --category" in r.stderr
    assert "Traceback" not in r.output and not (tmp_path / "x.html").exists()
    r = _run("report", "no-such-aircraft", "-o", tmp_path / "x.html")
    assert r.exit_code == 2 and r.stderr.startswith("error: ") and "Traceback" not in r.output
    r = _run("report", "b747-fc5", "-o", tmp_path / "missing" / "x.html")
    assert r.exit_code == 2 and "does not exist" in r.stderr


def test_the_report_never_overwrites_its_input(tmp_path):
    f = tmp_path / "mine.toml"
    shutil.copy(EXAMPLES / "my_aircraft.toml", f)
    before = f.read_bytes()
    r = _run("report", f, "--no-figures", "-o", f)
    assert r.exit_code == 2 and "overwrite the input file" in r.stderr
    assert f.read_bytes() == before


def test_the_library_result_is_frozen_and_named():
    rep = build_report("b747-fc5", figures=False)
    assert isinstance(rep, Report)
    with pytest.raises(dataclasses.FrozenInstanceError):
        rep.label = "other"
    doc = rep.to_dict()
    assert [s["key"] for s in doc["sections"]] == SECTIONS
    assert rep.section("handling").skipped and not rep.section("modes").skipped
    assert rep.section("statics").skipped.startswith("the target gives no geometry")
    with pytest.raises(KeyError, match="sections: aircraft"):
        rep.section("nothing")
    assert rep.to_html() == rep.to_html()  # the same report gives the same page


def test_library_input_errors():
    with pytest.raises(InputError, match="both"):
        build_report("b747-fc5", "III", figures=False)
    with pytest.raises(InputError, match="aircraft class"):
        build_report("b747-fc5", "VII", "B", figures=False)
    with pytest.raises(InputError, match="specification"):
        build_report("b747-fc5", "III", "B", specification="MIL-X", figures=False)


def test_a_jsbsim_aircraft(tmp_path):
    """A JSBSim target: the aircraft section is JSBSim's trim (condition, controls, mass and
    reference geometry of the FDM, the left-out coupling), and the modes on the page are
    those of the same linearisation computed here."""
    pytest.importorskip("jsbsim", reason="the jsbsim package is not installed "
                        "(pip install 'flightdyn[jsbsim]'); CI installs it")
    from flightdyn.jsbsim.session import JSBSimCondition
    from flightdyn.jsbsim.target import JSBSimOptions
    from flightdyn.units import FT
    out = tmp_path / "b747.html"
    r = _run("report", "jsbsim:B747", "--altitude", "40000 ft", "--speed", "0.8 mach",
             "--class", "III", "--category", "B", "--no-figures", "-o", out)
    assert r.exit_code == 0, r.output
    page = out.read_text(encoding="utf-8")
    text = _text(page)
    assert "JSBSim aircraft jsbsim:B747, trimmed" in text and "JSBSim&#x27;s trim" in page
    assert "Left out: a .m file" not in page
    assert "flightdyn&#x27;s central differences" in page and "A_lon_lat" in text
    opts = JSBSimOptions(JSBSimCondition(altitude=40000 * FT, mach=0.8))
    for value in _mode_numbers("jsbsim:B747", jsbsim=opts):
        assert value in text
