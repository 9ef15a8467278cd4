"""Benchmark: envelope sweeps (issue 19) -- points per second in one process, on a local
pool and on a local Dask cluster, the chunk size that keeps the scheduler off the critical
path, the cost of each part of a point, and the memory per point.

    python benchmarks/bench_sweep.py            # about 5-10 minutes on 2 cores
    python benchmarks/bench_sweep.py --quick    # a smaller grid
    python benchmarks/bench_sweep.py --json out.json

Measures (the machine may be shared: the load average is printed before and after, and
the figures to compare are the ratios to the one-process run of the same grid):

1. the parts of one point (trim, linearisation, eigen-analysis, rating), medians over
   the grid's points, in this process;
2. linearisation by batched differences (one model call of 2(n+m) = 32 columns, as
   ``eom.linearize.jacobians`` does) against 32 separate calls, and against stacking the
   columns of 16 points into one call (what batching inside a chunk could add);
3. points per second of :func:`flightdyn.sweep.compute`: one process; a local pool of 1
   and 2 workers; a Dask LocalCluster of 1 and 2 worker processes started here (the
   cluster's start-up timed apart), at chunk sizes 1, 4, 16 and 64;
4. the same on a larger grid (2349 points) at the default chunk size: one process, a pool
   of 2 workers, a 2-worker LocalCluster;
5. memory per point: the table's bytes per row and the peak Python allocation of
   evaluating one chunk, per point (tracemalloc).
"""

from __future__ import annotations

import argparse
import datetime as _dt
import json
import os
import platform
import statistics
import sys
import time
import tracemalloc

import numpy as np

import flightdyn.sweep as sw
from flightdyn.sweep import run as sweep_run

TARGET = "b747-fc9"


def _machine() -> dict:
    cpu = platform.processor()
    try:
        for line in open("/proc/cpuinfo", encoding="utf-8"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    import dask
    import numpy
    import scipy
    return {"date": _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
            "python": platform.python_version(), "platform": platform.platform(),
            "cpu": cpu, "cores": os.cpu_count(), "numpy": numpy.__version__,
            "scipy": scipy.__version__, "dask": dask.__version__,
            "load_average": os.getloadavg()}


def _spec(quick: bool):
    alt = "0:40000:10000ft" if quick else "0:40000:2500ft"
    mach = "0.5:0.85:0.05 mach" if quick else "0.5:0.85:0.025 mach"
    return sw.plan(TARGET, altitude=alt, speed=mach, aircraft_class="III", category="B")


def parts_of_a_point(spec, n: int) -> dict:
    """Median seconds of trim, linearisation, eigen-analysis + rating of one point."""
    from flightdyn.atmosphere import speed_of_sound
    from flightdyn.eom.linearize import linearize
    from flightdyn.eom.trim import StraightFlight, trim
    from flightdyn.sweep.point import _modes_and_levels
    from flightdyn.sweep.variants import base_model
    model = base_model(spec.target, None, ())[0]
    alt, mach = spec.axes[0].values, spec.axes[1].values
    t_trim, t_lin, t_modes = [], [], []
    pts = [(h, m) for h in alt for m in mach][:n]
    for h, m in pts:
        V = m * float(speed_of_sound(h))
        t0 = time.perf_counter()
        res = trim(model, StraightFlight(), airspeed=V, altitude=h, raise_on_failure=False)
        t1 = time.perf_counter()
        if not res.converged:
            continue
        lin = linearize(model, res.x, res.u)
        t2 = time.perf_counter()
        _modes_and_levels(spec, lin)
        t3 = time.perf_counter()
        t_trim.append(t1 - t0)
        t_lin.append(t2 - t1)
        t_modes.append(t3 - t2)
    med = {k: statistics.median(v) for k, v in (("trim", t_trim), ("linearise", t_lin),
                                                 ("modes_and_rating", t_modes))}
    med["total"] = sum(med.values())
    return med


def batched_differences(repeats: int = 50) -> dict:
    """Seconds of the 32 perturbed model evaluations of one linearisation: one batched call,
    32 calls, and (per point) 16 points' columns in one call."""
    from flightdyn.eom.linearize import jacobians
    from flightdyn.sweep.variants import base_model
    model = base_model(TARGET, None, ())[0]
    x0, u0 = model.reference["x"], model.reference["controls"]

    def one_batched():
        jacobians(model, x0, u0)

    X = np.repeat(x0[:, None], 32, axis=1)
    U = np.repeat(u0[:, None], 32, axis=1)

    def loop32():
        for j in range(32):
            model.derivatives(0.0, X[:, j], U[:, j])
    X16, U16 = np.tile(X, 16), np.tile(U, 16)

    def stacked16():
        model.derivatives(0.0, X16, U16)

    out = {}
    for name, f in (("batched_32_columns", one_batched), ("32_single_calls", loop32),
                    ("16_points_stacked_per_point", stacked16)):
        f()
        walls = []
        for _ in range(repeats):
            t0 = time.perf_counter()
            f()
            walls.append(time.perf_counter() - t0)
        out[name] = statistics.median(walls) / (16 if "16" in name else 1)
    return out


def _rate(spec, **kw) -> float:
    t0 = time.perf_counter()
    sw.compute(spec, **kw)
    return spec.n_points / (time.perf_counter() - t0)


def throughput(spec, chunks) -> dict:
    out = {"points": spec.n_points}
    sweep_run.POOL_MIN_POINTS = 0  # measure the pool even where a small sweep would not use it
    out["one_process"] = _rate(spec, jobs=1)
    for jobs in (1, 2):
        for c in chunks:
            out[f"pool_{jobs}_chunk_{c}"] = _rate(spec, jobs=jobs, chunk_size=c)
    from distributed import Client, LocalCluster
    for workers in (1, 2):
        t0 = time.perf_counter()
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                               dashboard_address=":0")
        client = Client(cluster)
        client.run(lambda: __import__("flightdyn.sweep.point"))
        out[f"dask_{workers}_startup_s"] = time.perf_counter() - t0
        try:
            for c in chunks:
                out[f"dask_{workers}_chunk_{c}"] = _rate(spec, scheduler=cluster.scheduler_address,
                                                         chunk_size=c)
        finally:
            client.close()
            cluster.close()
    return out


def scaling(quick: bool) -> dict:
    """Points per second of a larger grid at the default chunk size: one process, a pool of
    2 workers, a 2-worker LocalCluster (started apart): where the workers' start-up is
    amortised."""
    spec = sw.plan(TARGET, altitude="0:40000:1000ft" if quick else "0:40000:500ft",
                   speed="0.5:0.85:0.0125 mach", aircraft_class="III", category="B")
    out = {"points": spec.n_points, "one_process": _rate(spec, jobs=1),
           "pool_2": _rate(spec, jobs=2)}
    from distributed import Client, LocalCluster
    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                           dashboard_address=":0")
    client = Client(cluster)
    client.run(lambda: __import__("flightdyn.sweep.point"))
    try:
        out["dask_2"] = _rate(spec, scheduler=cluster.scheduler_address, jobs=2)
    finally:
        client.close()
        cluster.close()
    return out


def memory_per_point(spec) -> dict:
    df = sw.compute(spec, jobs=1)
    chunk = list(range(min(64, spec.n_points)))
    sw.evaluate_chunk(spec, chunk)  # warm (model cache)
    tracemalloc.start()
    rows = sw.evaluate_chunk(spec, chunk)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    return {"table_bytes_per_row": float(df.memory_usage(deep=True).sum() / len(df)),
            "peak_python_bytes_per_point_in_a_chunk": peak / len(rows)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--json", default=None)
    args = ap.parse_args()
    spec = _spec(args.quick)
    chunks = (1, 16) if args.quick else (1, 4, 16, 64)
    sw.compute(spec, jobs=1)  # warm: the model cache and every import
    result = {"machine": _machine()}
    result["parts_s"] = parts_of_a_point(spec, 40)
    result["differences_s"] = batched_differences()
    result["points_per_s"] = throughput(spec, chunks)
    result["scaling_points_per_s"] = scaling(args.quick)
    result["memory"] = memory_per_point(spec)
    result["load_average_after"] = os.getloadavg()
    text = json.dumps(result, indent=2)
    print(text)
    if args.json:
        with open(args.json, "w", encoding="utf-8") as fh:
            fh.write(text + "\n")


if __name__ == "__main__":
    sys.exit(main())
