"""Sweeps of JSBSim aircraft (issues 19 + 18): JSBSim's trim at each point, the same rows in
this process, on a local pool and on a Dask LocalCluster, untrimmable points kept, the
flags that do not apply refused.

Expected values are not our output: the trim is checked against JSBSim driven directly
through the jsbsim package (its initial-condition properties and do_trim), the speeds
against the exact unit definitions (1 ft = 0.3048 m, NIST SP 811), the turn's load
factor against n = 1/cos(phi) of a level coordinated turn (Cook, Flight Dynamics
Principles, 2nd ed., chapter 8), and the identity tests compare independent runs.
"""

from __future__ import annotations

import json
import math

import pytest
from click.testing import CliRunner

pd = pytest.importorskip("pandas", reason="sweeps return pandas tables (extra 'sweep')")
jsbsim = pytest.importorskip("jsbsim", reason="the jsbsim package is not installed "
                             "(pip install 'flightdyn[jsbsim]'); CI installs it")

import flightdyn.sweep as sw  # noqa: E402
from flightdyn.cli import cli  # noqa: E402
from flightdyn.sweep import run  # noqa: E402

FT = 0.3048  # m per ft, exact
GRID = dict(altitude="30000,40000 ft", speed="0.7,0.8 mach")


@pytest.fixture(scope="module")
def b747_grid():
    spec = sw.plan("jsbsim:B747", **GRID)
    return spec, sw.compute(spec, jobs=1)


def test_each_point_is_jsbsims_own_trim(b747_grid):
    spec, df = b747_grid
    assert len(df) == 4 and df["trimmed"].all()
    row = df.iloc[3]  # 40000 ft, Mach 0.8
    assert row["altitude [m]"] == 40000 * FT and row["mach [-]"] == 0.8
    fdm = jsbsim.FGFDMExec(jsbsim.get_default_root_dir())
    fdm.set_debug_level(0)
    fdm.load_model("B747")
    fdm["ic/h-sl-ft"] = 40000.0
    fdm["ic/mach"] = 0.8
    fdm.run_ic()
    fdm["propulsion/set-running"] = -1
    fdm.do_trim(1)
    assert row["alpha [rad]"] == pytest.approx(fdm["aero/alpha-rad"], abs=1e-6)
    assert row["theta [rad]"] == pytest.approx(fdm["attitude/theta-rad"], abs=1e-6)
    assert row["airspeed [m/s]"] == pytest.approx(fdm["velocities/vt-fps"] * FT, rel=1e-9)
    assert row["eta [rad]"] == pytest.approx(fdm["fcs/elevator-pos-rad"], abs=1e-6)
    assert row["weight [N]"] == pytest.approx(fdm["inertia/weight-lbs"] * 4.4482216152605,
                                              rel=1e-9)
    # modes exist at every point, with the sign a stable airliner's short period has
    assert (df["short_period_damping [-]"] > 0).all()
    assert (df["dutch_roll_frequency [rad/s]"] > 0).all()


def test_rows_identical_here_on_a_pool_and_on_a_dask_local_cluster(b747_grid, monkeypatch):
    spec, here = b747_grid
    monkeypatch.setattr(run, "POOL_MIN_POINTS", 0)  # the pool even for 4 points
    pool = sw.compute(spec, jobs=2, chunk_size=1)
    pd.testing.assert_frame_equal(pool, here, check_exact=True)
    pytest.importorskip("distributed", reason="Dask runs need dask distributed (extra 'dask')")
    dask = sw.compute(spec, scheduler="auto", jobs=2, chunk_size=1)
    pd.testing.assert_frame_equal(dask, here, check_exact=True)


def test_untrimmable_and_unreachable_points_are_rows_with_their_reason():
    slow = sw.compute(sw.plan("jsbsim:c172x", altitude="0 m", speed="20 m/s"), jobs=1)
    assert len(slow) == 1 and not slow["trimmed"].any()
    assert "did not converge" in slow["status"][0]
    assert math.isnan(slow["short_period_frequency [rad/s]"][0])
    # the c172x (c172x.xml): 1454 lbf empty plus 766 lbf of point masses (pilot, passengers,
    # baggage) = 2220 lbf without fuel; two tanks of 130 lbf capacity
    df = sw.compute(sw.plan("jsbsim:c172x", altitude="1500 m", speed="50 m/s",
                            mass="800,1050,2000 kg"), jobs=1)
    assert list(df["trimmed"]) == [False, True, False]
    assert "below its zero-fuel weight" in df["status"][0]
    assert "out of reach by fuel" in df["status"][2] and "2220-2480 lbf" in df["status"][2]


def test_turn_condition_is_jsbsims_turn_trim_at_the_bank():
    df = sw.compute(sw.plan("jsbsim:B747", altitude="35000 ft", speed="0.8 mach",
                            condition=["level", "turn:30deg"]), jobs=1)
    level, turn = df.iloc[0], df.iloc[1]
    assert turn["trimmed"] and "turn trim" in turn["status"]
    assert turn["phi [rad]"] == pytest.approx(math.radians(30), abs=1e-6)
    assert level["phi [rad]"] == pytest.approx(0.0, abs=1e-6)
    # n of the level turn over n of level flight: 1/cos(30 deg) (the rotating, round
    # Earth's centrifugal relief divides out of the ratio)
    ratio = turn["load_factor [-]"] / level["load_factor [-]"]
    assert ratio == pytest.approx(1 / math.cos(math.radians(30)), rel=2e-3)


def test_mass_axis_sets_the_weight_by_the_fuel():
    df = sw.compute(sw.plan("jsbsim:B747", altitude="40000 ft", speed="0.8 mach",
                            mass="245000,255000 kg"), jobs=1)
    assert df["trimmed"].all()
    assert list(df["weight [N]"]) == pytest.approx([245000 * 9.80665, 255000 * 9.80665],
                                                   rel=1e-6)


def _invoke(args):
    return CliRunner().invoke(cli, ["sweep", "jsbsim:B747", *args, "--json", "--jobs", "1"])


@pytest.mark.parametrize("args,flag", [
    (["--cg", "0.2:0.3:0.05"], "--cg"),
    (["--cg-ref", "0.25"], "--cg-ref"),
    (["--set", "wing.span=60:64:2m"], "--set"),
    (["--perturb", "Cm_q=10%", "--samples", "2"], "--perturb"),
    (["--derivatives", "datcom"], "--derivatives"),
    (["--static-margin"], "--static-margin"),
])
def test_cli_flags_that_do_not_apply_exit_2_naming_the_flag(args, flag):
    r = _invoke(["--altitude", "40000ft", "--speed", "0.8 mach", *args])
    assert r.exit_code == 2, r.output
    assert "Traceback" not in r.output
    assert f"error: {flag}" in r.output and "does not apply to a JSBSim aircraft" in r.output


@pytest.mark.parametrize("args,flag,valid", [
    (["--altitude", "40000ft"], "--speed", "give --speed"),
    (["--altitude", "40000ft", "--speed", "0.8 mach", "--condition", "pullup:2"],
     "--condition", "turn:BANK"),
])
def test_cli_condition_and_axes_a_jsbsim_trim_needs(args, flag, valid):
    r = _invoke(args)
    assert r.exit_code == 2, r.output
    assert f"error: {flag}" in r.output and valid in r.output


def test_cli_json_rows_are_the_library_rows(b747_grid):
    spec, df = b747_grid
    r = CliRunner().invoke(cli, ["sweep", "jsbsim:B747", "--altitude", "30000,40000 ft",
                                 "--speed", "0.7,0.8 mach", "--json", "--jobs", "1"],
                           catch_exceptions=False)
    assert r.exit_code == 0, r.output
    rows = json.loads(r.stdout)["rows"]
    assert [row["short_period_frequency [rad/s]"] for row in rows] == list(
        df["short_period_frequency [rad/s]"])


def test_a_point_is_what_modes_of_the_jsbsim_target_gives(b747_grid):
    """The row and `modes jsbsim:B747 --altitude '40000 ft' --speed '0.8 mach'` (the
    target's own trim and linearisation, another code path) give the same modes."""
    from flightdyn.jsbsim.session import JSBSimCondition
    from flightdyn.jsbsim.target import JSBSimOptions
    from flightdyn.linear.modes import eigen_analysis
    from flightdyn.targets import load_target
    _, df = b747_grid
    tgt = load_target("jsbsim:B747", jsbsim=JSBSimOptions(JSBSimCondition(40000 * FT,
                                                                          mach=0.8)))
    sp = eigen_analysis(tgt.models["longitudinal"]).modes_named("short_period")[0]
    dr = eigen_analysis(tgt.models["lateral"]).modes_named("dutch_roll")[0]
    row = df.iloc[3]
    assert row["short_period_frequency [rad/s]"] == sp.natural_frequency
    assert row["short_period_damping [-]"] == sp.damping_ratio
    assert row["dutch_roll_frequency [rad/s]"] == dr.natural_frequency
