"""Envelope sweeps (issue 19): axes, points, tables, execution on a pool and on Dask, resume.

The expected values are not our output: the axis values are the unit conversions (1 ft =
0.3048 m exactly, NIST SP 811), the Monte Carlo factors are numpy's seeded draws as
docs/sweep.md defines them, the moment transfer is r x F computed here with numpy, and the
identity tests compare two independent runs of the same request (in this process, on
Dask scheduler/worker processes, on a LocalCluster, resumed from a checkpoint).
"""

from __future__ import annotations

import json
import math
import os
import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

pd = pytest.importorskip("pandas", reason="sweeps return pandas tables (extra 'sweep')")

import flightdyn  # noqa: E402
import flightdyn.sweep as sw  # noqa: E402
from flightdyn.cli import cli  # noqa: E402
from flightdyn.errors import InputError  # noqa: E402
from flightdyn.sweep.grid import parse_values  # noqa: E402
from flightdyn.units import DIMENSIONLESS, LENGTH, SPEED  # noqa: E402

DONE_WHEN = ["sweep", "b747-fc9", "--altitude", "20000:40000:10000ft", "--speed",
             "0.6:0.8:0.1 mach", "--json"]


def _cli(args):
    return CliRunner().invoke(cli, args, catch_exceptions=False)


def _rows(result):
    assert result.exit_code == 0, result.output
    return json.loads(result.stdout)["rows"]


# --- axes --------------------------------------------------------------------------------

def test_ranges_lists_and_units():
    vals, mach, unit = parse_values("0:40000:10000ft", "--altitude", LENGTH)
    assert vals == tuple(k * 10000 * 0.3048 for k in range(5)) and not mach and unit == "m"
    vals, mach, unit = parse_values("0.6:0.8:0.1 mach", "--speed", SPEED, allow_mach=True)
    assert vals == (0.6, 0.7, 0.8) and mach and unit == "-"
    vals, _, _ = parse_values("250 kt, 130", "--speed", SPEED)
    assert vals == (250 * 1852 / 3600, 130.0)  # 1 kt = 1852/3600 m/s; a bare number is SI
    assert parse_values("0.25", "--cg", DIMENSIONLESS)[0] == (0.25,)


@pytest.mark.parametrize("text,match", [
    ("0:40000:-5ft", "STEP must be positive"), ("0:4x:5ft", "must be numbers"),
    ("0:10", "START:STOP:STEP"), ("1,,2", "empty item"), ("1,2 kg", "expected m s"),
])
def test_bad_axis_names_the_flag(text, match):
    with pytest.raises(InputError, match=match) as err:
        parse_values(text, "--speed", SPEED)
    assert err.value.field == "--speed"


# --- points --------------------------------------------------------------------------------

def test_point_is_the_trim_and_linearisation_of_the_6dof_model():
    """One point equals fd.trim + fd.linearize + fd.modes at the same condition."""
    df = fd_sweep("b747-fc9", altitude=[9144.0], speed=[230.0])
    row = df.iloc[0]
    res = flightdyn.trim("b747-fc9", airspeed=230.0, altitude=9144.0)
    lin = flightdyn.linearize("b747-fc9", airspeed=230.0, altitude=9144.0)
    m = flightdyn.modes(lin)
    assert row["trimmed"] and row["eta [rad]"] == res.u[0]
    assert row["short_period_damping [-]"] == m.longitudinal.short_period.damping_ratio
    assert row["dutch_roll_frequency [rad/s]"] == m.lateral.dutch_roll.natural_frequency


def fd_sweep(target, **kw):
    kw.setdefault("jobs", 1)
    return flightdyn.sweep(target, **kw)


def test_untrimmable_point_is_kept_with_its_reason():
    # 450 t at 40,000 ft and Mach 0.5 needs more thrust than the model's maximum
    df = fd_sweep("b747-fc9", altitude="40000ft", speed="0.5,0.8 mach", mass="288773,450000kg")
    assert len(df) == 4
    bad = df[~df["trimmed"]]
    assert len(bad) >= 1
    assert bad["status"].str.contains("thrust").all()
    assert bad["short_period_damping [-]"].isna().all()
    assert df["trimmed"].sum() >= 1


def test_handling_levels_match_the_rating_of_the_linearised_model():
    df = fd_sweep("b747-fc9", altitude=[12192.0], speed="0.8 mach", aircraft_class="III",
                  category="B")
    lin = flightdyn.linearize("b747-fc9", airspeed=float(df["airspeed [m/s]"][0]),
                              altitude=12192.0)
    rep = flightdyn.handling({"longitudinal": lin.longitudinal, "lateral": lin.lateral},
                             "III", "B")
    assert df["level [-]"][0] == rep.level
    for c in rep.criteria:
        assert df[f"level_{c.name} [-]"][0] == c.level


def test_monte_carlo_draws_are_seeded_per_sample_and_independent_of_chunking():
    kw = dict(altitude="30000,40000ft", perturb=["Cm_q=10%", "Cn_r=5%"], samples=3, seed=7)
    a = fd_sweep("b747-fc9", chunk_size=1, **kw)
    b = fd_sweep("b747-fc9", chunk_size=64, **kw)
    pd.testing.assert_frame_equal(a, b, check_exact=True)
    for k in range(3):
        z = np.random.default_rng([7, k]).standard_normal(2)
        rows = a[a["sample"] == k]
        assert (rows["Cm_q_factor [-]"] == 1 + 0.10 * z[0]).all()
        assert (rows["Cn_r_factor [-]"] == 1 + 0.05 * z[1]).all()


def test_cg_moves_the_static_margin_by_the_shift_and_transfers_the_moment():
    df = fd_sweep("b747-fc9", cg="0.15:0.35:0.1", cg_reference=0.25, static_margin=True)
    k = df["static_margin [MAC]"].to_numpy()
    assert np.allclose(np.diff(k), -0.1, rtol=0, atol=1e-12)  # K_n = h_n - h
    from flightdyn.sweep.variants import ShiftedAero
    base = flightdyn.nonlinear_model("b747-fc9")
    x, u = base.reference["x"].copy(), base.reference["controls"]
    x[4] = 0.05
    a = base.aero.loads(x, u, 0.3)
    s = ShiftedAero(base.aero, 2.0).loads(x, u, 0.3)
    np.testing.assert_allclose(s.moment, a.moment + np.cross([2.0, 0, 0], a.force), rtol=1e-14)


def test_geometry_field_axis_re_estimates_the_geometry(tmp_path):
    df = fd_sweep("navion", derivatives="datcom", set={"wing.span": "9,11 m"})
    assert list(df["wing.span [m]"]) == [9.0, 11.0] and df["trimmed"].all()
    assert df["roll_time_constant [s]"][0] != df["roll_time_constant [s]"][1]


# --- tables --------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def small():
    spec = sw.plan("b747-fc9", altitude="20000:40000:20000ft", speed="0.6,0.8 mach",
                   mass="288773,450000 kg", aircraft_class="III", category="B")
    return spec, sw.compute(spec, jobs=1)


@pytest.mark.parametrize("ext", [".parquet", ".csv"])
def test_table_round_trips(small, tmp_path, ext):
    pytest.importorskip("pyarrow", reason="Parquet needs pyarrow (extra 'sweep')")
    spec, df = small
    p = tmp_path / f"t{ext}"
    sw.write_table(df, p, spec)
    back = sw.read_table(p)
    pd.testing.assert_frame_equal(back, df, check_exact=True, check_dtype=ext == ".parquet")


def test_dataset_on_the_grid(small):
    pytest.importorskip("xarray", reason="the Dataset form needs xarray (extra 'sweep')")
    spec, df = small
    ds = sw.to_dataset(spec, df)
    assert dict(ds.sizes) == {"altitude": 2, "mach": 2, "mass": 2}
    sel = ds["short_period_damping"].sel(altitude=6096.0, mach=0.8, mass=288773.0).item()
    row = df[(df["altitude [m]"] == 6096.0) & (df["mach [-]"] == 0.8)
             & (df["mass [kg]"] == 288773.0)]
    assert sel == row["short_period_damping [-]"].item()


def test_resume_computes_only_the_missing_points(small, tmp_path):
    spec, full = small
    ck = tmp_path / "ck.jsonl"

    class Stop(Exception):
        pass

    def stop_after_first_chunk(done, total):
        if done >= 2:
            raise Stop
    with pytest.raises(Stop):
        sw.compute(spec, jobs=1, chunk_size=2, checkpoint=ck, progress=stop_after_first_chunk)
    lines = ck.read_text(encoding="utf-8").splitlines()
    assert len(lines) == 1 + 2  # the request and the first chunk's rows
    seen = []
    df = sw.compute(spec, jobs=1, chunk_size=2, checkpoint=ck, resume=True,
                    progress=lambda d, t: seen.append(d))
    assert seen[0] == 2  # two points read back, not computed again
    pd.testing.assert_frame_equal(df, full, check_exact=True)
    assert not ck.exists()


def test_resume_refuses_another_sweeps_checkpoint(small, tmp_path):
    spec, _ = small
    ck = tmp_path / "ck.jsonl"
    sw.compute(spec, jobs=1, checkpoint=ck, keep_checkpoint=True)
    other = sw.plan("b747-fc9", altitude="20000ft")
    with pytest.raises(InputError, match="another sweep"):
        sw.compute(other, checkpoint=ck, resume=True, jobs=1)


def test_cli_resume_from_a_partial_checkpoint(tmp_path):
    out = tmp_path / "r.csv"
    args = ["sweep", "b747-fc9", "--altitude", "20000,40000ft", "--speed", "0.6,0.8 mach",
            "--jobs", "1", "--quiet", "-o", str(out)]
    r = _cli(args)
    assert r.exit_code == 0, r.output
    full = out.read_text(encoding="utf-8")
    # a checkpoint as an interrupted run leaves it: the request, one row, half a line
    spec = sw.plan("b747-fc9", altitude="20000,40000ft", speed="0.6,0.8 mach")
    ck = Path(f"{out}.partial.jsonl")
    sw.compute(spec, jobs=1, checkpoint=ck, keep_checkpoint=True)
    lines = ck.read_text(encoding="utf-8").splitlines(keepends=True)
    ck.write_text("".join(lines[:2]) + lines[2][:10], encoding="utf-8")
    out.unlink()
    # interrupted again after one more row: the half line is gone, every line is a row
    seen = []

    class Stop(Exception):
        pass

    def stop(done, total):
        seen.append(done)
        if len(seen) > 1:
            raise Stop
    with pytest.raises(Stop):
        sw.compute(spec, jobs=1, chunk_size=1, checkpoint=ck, resume=True, progress=stop)
    lines = ck.read_text(encoding="utf-8").splitlines()
    assert len(lines) == 3 and all(json.loads(line) for line in lines)
    r = _cli(args + ["--resume"])
    assert r.exit_code == 0, r.output
    assert out.read_text(encoding="utf-8") == full and not ck.exists()


# --- the command line --------------------------------------------------------------------

@pytest.mark.parametrize("args,flag,valid", [
    (["--altitude", "0:40000:-5ft"], "--altitude", "START:STOP:STEP"),
    (["--set", "wing.spam=10:12:0.5m", "--derivatives", "datcom"], "--set", "wing.span"),
    (["--perturb", "Cm_qq=10%", "--samples", "2"], "--perturb", "Cm_q"),
    (["--scheduler", "nonsense"], "--scheduler", "tcp://"),
])
def test_cli_errors_exit_2_naming_the_flag_and_what_is_valid(args, flag, valid):
    target = "navion" if "--set" in args else "b747-fc9"
    r = CliRunner().invoke(cli, ["sweep", target, *args, "--json", "--jobs", "1"])
    assert r.exit_code == 2, r.output
    assert "Traceback" not in r.output
    assert f"error: {flag}" in r.output and valid in r.output


def test_cli_jsbsim_target_needs_its_flight_condition():
    r = CliRunner().invoke(cli, ["sweep", "jsbsim:c172x", "--json"])
    assert r.exit_code == 2 and "give --altitude and --speed" in r.output


def test_cli_plot_and_parquet(tmp_path):
    pytest.importorskip("pyarrow", reason="Parquet needs pyarrow (extra 'sweep')")
    out, plot = tmp_path / "s.parquet", tmp_path / "s.png"
    r = _cli(["sweep", "b747-fc9", "--altitude", "20000:40000:10000ft", "--speed",
              "0.6:0.8:0.1 mach", "--class", "III", "--category", "B", "--jobs", "1",
              "-o", str(out), "--plot", str(plot)])
    assert r.exit_code == 0, r.output
    assert plot.stat().st_size > 10_000 and plot.read_bytes()[:4] == b"\x89PNG"
    df = sw.read_table(out)
    assert len(df) == 9 and set(df["level [-]"]) <= {1.0, 2.0, 3.0}


# --- Dask: the same rows ---------------------------------------------------------------------

def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def dask_scheduler(tmp_path_factory):
    """A `dask scheduler` and a `dask worker` process on 127.0.0.1 that import this
    flightdyn (PYTHONPATH of the tested source tree)."""
    pytest.importorskip("distributed", reason="Dask runs need dask distributed (extra 'dask')")
    port = _free_port()
    env = dict(os.environ, PYTHONPATH=str(Path(flightdyn.__file__).resolve().parents[1]))
    log = tmp_path_factory.mktemp("dask")
    dask = [sys.executable, "-m", "distributed.cli.dask_scheduler"]
    procs = [subprocess.Popen(dask + ["--host", "127.0.0.1", "--port", str(port),
                                      "--no-dashboard"], env=env, cwd=log,
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)]
    address = f"tcp://127.0.0.1:{port}"
    try:
        procs.append(subprocess.Popen(
            [sys.executable, "-m", "distributed.cli.dask_worker", address, "--nworkers", "2",
             "--nthreads", "1", "--no-dashboard"], env=env, cwd=log,
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        from distributed import Client
        with Client(address, timeout=60) as c:
            c.wait_for_workers(2, timeout=120)
        yield address
    finally:
        for p in reversed(procs):
            p.terminate()
        for p in procs:
            try:
                p.wait(timeout=30)
            except subprocess.TimeoutExpired:
                p.kill()


def test_done_when_local_and_dask_give_identical_rows(dask_scheduler):
    local = _rows(_cli(DONE_WHEN))
    remote = _rows(_cli(DONE_WHEN + ["--scheduler", dask_scheduler]))
    assert len(local) == 9 and remote == local
    assert all(r["trimmed"] for r in local)


def test_grid_with_monte_carlo_is_bitwise_the_same_on_dask(dask_scheduler):
    spec = sw.plan("b747-fc9", altitude="30000,40000ft", speed="0.7,0.8 mach",
                   perturb=["Cm_q=15%"], samples=3, seed=11, aircraft_class="III",
                   category="B")
    here = sw.compute(spec, jobs=1)
    there = sw.compute(spec, scheduler=dask_scheduler, chunk_size=3)
    pd.testing.assert_frame_equal(here, there, check_exact=True)


def test_local_cluster_started_by_the_sweep_gives_the_same_table(small):
    pytest.importorskip("distributed", reason="Dask runs need dask distributed (extra 'dask')")
    spec, df = small
    pd.testing.assert_frame_equal(sw.compute(spec, scheduler="auto", jobs=2, chunk_size=2),
                                  df, check_exact=True)


def test_local_pool_gives_the_same_table(monkeypatch, small):
    import flightdyn.sweep.run as run
    monkeypatch.setattr(run, "POOL_MIN_POINTS", 0)  # use the pool even for 8 points
    spec, df = small
    pd.testing.assert_frame_equal(sw.compute(spec, jobs=2, chunk_size=2), df, check_exact=True)


def test_condition_axis_trims_each_condition():
    df = fd_sweep("b747-fc9", condition=["level", "turn:30deg", "climb:2deg"])
    assert list(df["condition"]) == ["level", "turn:30deg", "climb:2deg"] and df["trimmed"].all()
    n = df["load_factor [-]"].to_numpy()
    assert n[0] == pytest.approx(1.0, abs=1e-9)
    turn = flightdyn.trim("b747-fc9", "turn:30deg")  # the point is that trim
    assert n[1] == turn.load_factor and df["phi [rad]"][1] == turn.x[6]
    assert n[1] > 1.1  # a banked turn pulls more than 1 g
    assert df["theta [rad]"][2] - df["alpha [rad]"][2] == pytest.approx(math.radians(2),
                                                                      abs=1e-9)


def test_progress_bar_on_a_terminal_hidden_by_quiet(monkeypatch):
    from flightdyn.cli import output as cli_output
    monkeypatch.setattr(cli_output, "_stderr_is_terminal", lambda: True)
    args = ["sweep", "b747-fc9", "--altitude", "30000,40000ft", "--jobs", "1", "--json"]
    shown = CliRunner().invoke(cli, args)
    assert shown.exit_code == 0 and "sweep 2 points" in shown.stderr
    quiet = CliRunner().invoke(cli, args + ["--quiet"])
    assert quiet.exit_code == 0 and "sweep 2 points" not in quiet.stderr
    assert json.loads(quiet.stdout)["points"] == 2
