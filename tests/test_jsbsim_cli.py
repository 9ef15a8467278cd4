"""The flightdyn command on JSBSim targets (issue 18), run as a user runs it."""

import json
import os
import subprocess

import pytest

from test_cli import _exe  # the installed command, found as tests/test_cli.py finds it

jsbsim = pytest.importorskip("jsbsim", reason="the jsbsim package is not installed "
                             "(pip install 'flightdyn[jsbsim]'); CI installs it")

FC9 = ("--altitude", "40000 ft", "--speed", "0.8 mach")


def run(*args):
    return subprocess.run([_exe(), *map(str, args)], capture_output=True, text=True,
                          timeout=300, env=dict(os.environ))


def test_modes_json_has_the_shape_of_any_other_target():
    r = run("modes", "jsbsim:B747", *FC9, "--json")
    assert r.returncode == 0, r.stderr
    assert r.stderr == ""  # JSBSim's banner and trim report stay out of the output
    doc = json.loads(r.stdout)
    ref = json.loads(run("modes", "b747-fc9", "--json").stdout)
    assert set(doc) == set(ref) == {"longitudinal", "lateral"}
    for axis in ("longitudinal", "lateral"):
        assert set(doc[axis]) == set(ref[axis])
        assert doc[axis]["states"] == ref[axis]["states"]
        assert doc[axis]["inputs"] == ref[axis]["inputs"]
    names = {m["name"] for m in doc["longitudinal"]["modes"]}
    assert {"short_period", "phugoid"} <= names
    assert doc["longitudinal"]["derivative_method"] == "jsbsim"


@pytest.mark.parametrize("args, message", [
    (("modes", "jsbsim:B747"), "give --altitude and --speed"),
    (("modes", "jsbsim:B747", "--altitude", "1000 m"), "give --speed"),
    (("modes", "b747-fc9", "--altitude", "1000 m"), "for a JSBSim aircraft only"),
    (("modes", "jsbsim:B747", *FC9, "--condition", "pullup:2"), "not JSBSim trims"),
    (("modes", "jsbsim:B747", *FC9, "--weight", "636636 lbf"), "out of reach by fuel"),
    (("modes", "jsbsim:B747", *FC9, "--derivatives", "datcom"), "does not apply"),
    (("modes", "jsbsim:no-such-plane", *FC9), "bundled:"),
])
def test_clear_errors(args, message):
    r = run(*args)
    assert r.returncode in (1, 2)
    assert message in r.stderr and "Traceback" not in r.stderr


def test_every_linear_command_takes_a_jsbsim_target(tmp_path):
    for args in (("tf", "jsbsim:B747", *FC9, "--from", "eta", "--to", "q"),
                 ("response", "jsbsim:B747", *FC9, "--input", "eta", "--t-end", "10"),
                 ("model", "jsbsim:B747", *FC9, "--format", "m", "-o", tmp_path / "b.m"),
                 ("sas", "jsbsim:B747", *FC9, "--bare-airframe", "--loop", "yaw-damper",
                  "--auto", "--class", "III", "--category", "B"),
                 ("derivatives", "jsbsim:B747", *FC9, "--json")):
        r = run(*args)
        assert r.returncode == 0, (args, r.stderr)
    text = (tmp_path / "b_long.m").read_text()  # one file an axis
    assert "% states: u w q theta" in text and "% input_units: rad N" in text
    r = run("handling", "jsbsim:B747", *FC9, "--class", "III", "--category", "B", "--json")
    assert r.returncode in (0, 1) and json.loads(r.stdout)  # exit 1: a criterion below level 1


def test_bare_airframe_and_fglinearization_are_said():
    r = run("modes", "jsbsim:B747", *FC9, "--bare-airframe", "--linearisation", "jsbsim")
    assert r.returncode == 0, r.stderr
    assert "bare airframe: opened zeta <- r" in r.stdout
    assert "linearised (jsbsim)" in r.stdout


def test_compare_reports_model_differences():
    r = run("compare", "b747-fc9", "jsbsim:B747", *FC9, "--json")
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    assert doc["targets"] == ["b747-fc9", "jsbsim:B747"]
    assert set(doc["modes"]["longitudinal"]["short_period"]) == {"b747-fc9", "jsbsim:B747"}
    # CR-2144 FC9: 636,636 lb (the catalogue's data); JSBSim's B747 ~551,000 lb default fuel
    assert any("weight: b747-fc9 636636 lbf" in d for d in doc["differences"])
    assert "M_q" in doc["derivatives"]
