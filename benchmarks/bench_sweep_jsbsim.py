"""Benchmark: sweeps of a JSBSim aircraft (issues 19 + 18) -- the parts of a point and
points per second with 1 and 2 workers (local pool, Dask LocalCluster).

    python benchmarks/bench_sweep_jsbsim.py            # about 2 minutes on 2 cores
    python benchmarks/bench_sweep_jsbsim.py --json out.json

Measures, on jsbsim:B747 (altitude 20,000 to 40,000 ft x Mach 0.6 to 0.85):

1. the parts of one point (loading the aircraft into a new FGFDMExec, setting the
   condition and JSBSim's trim, flightdyn's central differences through the FDM, modes
   and rating), medians over the grid's points, in this process;
2. points per second of :func:`flightdyn.sweep.compute` on 66 and 264 points: one
   process, a local pool of 2 workers (its start included; forced below the pool
   threshold), a Dask LocalCluster of 2 workers (its start timed apart), default chunks.

The machine may be shared: the load average is printed before and after.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import time
from pathlib import Path

import flightdyn.sweep as sw
from flightdyn.sweep import run as sweep_run

TARGET = "jsbsim:B747"


def _spec(n_alt: int):
    step = 20000 / (n_alt - 1)
    return sw.plan(TARGET, altitude=f"20000:40000:{step:.12g}ft", speed="0.6:0.85:0.025 mach",
                   aircraft_class="III", category="B")


def parts_of_a_point(spec, n: int = 20) -> dict:
    from flightdyn.jsbsim.linearize import linearize
    from flightdyn.jsbsim.session import JSBSimCondition, open_session
    from flightdyn.sweep.point import _modes_and_levels, _values
    t = {"open": [], "trim": [], "linearise": [], "modes_and_rating": []}
    for p in range(min(n, spec.n_points)):
        v = _values(spec, p)
        t0 = time.perf_counter()
        s = open_session(TARGET)
        t1 = time.perf_counter()
        s.set_condition(JSBSimCondition(altitude=v["altitude"], mach=v["mach"]))
        s.trim()
        t2 = time.perf_counter()
        lin = linearize(s)
        t3 = time.perf_counter()
        _modes_and_levels(spec, lin)
        t4 = time.perf_counter()
        for k, a, b in (("open", t0, t1), ("trim", t1, t2), ("linearise", t2, t3),
                        ("modes_and_rating", t3, t4)):
            t[k].append(b - a)
    out = {k: statistics.median(v) * 1e3 for k, v in t.items()}
    out["point"] = sum(out.values())
    return out


def _rate(spec, **kw) -> float:
    t0 = time.perf_counter()
    df = sw.compute(spec, **kw)
    dt = time.perf_counter() - t0
    assert df["trimmed"].all(), df[~df["trimmed"]]["status"].tolist()
    return spec.n_points / dt


def throughput(spec) -> dict:
    out = {"points": spec.n_points, "one_process": _rate(spec, jobs=1)}
    saved = sweep_run.POOL_MIN_POINTS
    sweep_run.POOL_MIN_POINTS = 0
    try:
        out["pool_2"] = _rate(spec, jobs=2)
    finally:
        sweep_run.POOL_MIN_POINTS = saved
    from distributed import Client, LocalCluster
    t0 = time.perf_counter()
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=":0") as cluster, Client(cluster) as client:
        client.run(lambda: __import__("flightdyn.sweep.point"))  # imports timed as start
        out["dask_start_s"] = time.perf_counter() - t0
        out["dask_2"] = _rate(spec, scheduler=cluster.scheduler_address, jobs=2)
    return out


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--json", default=None)
    args = ap.parse_args()
    from bench_sweep import _machine  # the same machine description as bench_sweep.py
    small, large = _spec(6), _spec(24)
    res = {"machine": _machine(), "load_before": os.getloadavg(),
           "parts_ms": parts_of_a_point(small), "small": throughput(small),
           "large": throughput(large), "load_after": os.getloadavg()}
    print(json.dumps(res, indent=2))
    if args.json:
        Path(args.json).write_text(json.dumps(res, indent=2) + "\n", encoding="utf-8")


if __name__ == "__main__":
    main()
