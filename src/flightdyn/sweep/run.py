"""Running a sweep: in this process, on a local process pool, or on a Dask cluster.

The points are cut into chunks of consecutive ids; a chunk is one task
(:func:`flightdyn.sweep.point.evaluate_chunk`). The chunk size balances the scheduling
cost of a task (about 4 ms on a local Dask cluster, as much as a point) against the load
balance at the end of the run: by default a chunk is an eighth of a worker's share, at
least 8 and at most 64 points (benchmarks/bench_sweep.py measures the figures behind the
choice; docs/performance.md records them).

Resuming: rows are appended to a checkpoint file (JSON lines, one row a line, floats in
their shortest round-trip text, so a resumed table is bitwise the table of one run)
whose first line is the request; ``resume=True`` reads it, checks that the request is the
same and computes only the points it does not hold.
"""

from __future__ import annotations

import json
import math
import os
from pathlib import Path
from typing import Callable, Iterable

from ..errors import InputError
from .point import SweepSpec, evaluate_chunk

__all__ = ["default_chunk_size", "chunks_of", "run_points", "read_checkpoint", "Checkpoint"]

_MAGIC = "flightdyn-sweep-checkpoint-1"

#: Below this many points a local sweep runs in this process: starting a pool of worker
#: processes (each imports numpy, scipy and flightdyn) costs about as much as computing
#: this many points (benchmarks/bench_sweep.py).
POOL_MIN_POINTS = 200


def default_chunk_size(n_points: int, workers: int) -> int:
    """An eighth of a worker's share of the points, within 8..64 (module docstring)."""
    share = math.ceil(n_points / max(1, workers) / 8)
    return max(1, min(64, max(8, share), n_points))


def chunks_of(points: list[int], size: int) -> list[list[int]]:
    """``points`` cut into consecutive chunks of at most ``size`` ids."""
    return [points[i:i + size] for i in range(0, len(points), size)]


# --- checkpoint -----------------------------------------------------------------------------

def _spec_doc(spec: SweepSpec) -> str:
    return json.dumps(spec.to_dict(), sort_keys=True)


def read_checkpoint(path: str | os.PathLike, spec: SweepSpec) -> dict[int, dict]:
    """The rows a checkpoint holds by point id; InputError if it is another request's."""
    p = Path(path)
    rows: dict[int, dict] = {}
    with open(p, encoding="utf-8") as fh:
        head = fh.readline()
        try:
            doc = json.loads(head)
        except json.JSONDecodeError:
            doc = None
        if not isinstance(doc, dict) or doc.get("format") != _MAGIC:
            raise InputError("not a sweep checkpoint (its first line is not the request)",
                             file=str(p), line=1)
        if json.dumps(doc.get("spec"), sort_keys=True) != _spec_doc(spec):
            raise InputError("the checkpoint is of another sweep (target, axes or options "
                             "differ); delete it or run without --resume", file=str(p), line=1)
        for line in fh:
            if not line.endswith("\n"):
                break  # the last line of an interrupted write
            row = json.loads(line)
            rows[int(row["point"])] = row
    return rows


class Checkpoint:
    """Appends rows to a checkpoint file (module docstring), flushed after each chunk."""

    def __init__(self, path: str | os.PathLike, spec: SweepSpec, *, append: bool) -> None:
        self.path = Path(path)
        if append:  # drop a half-written last line, so that the next row starts a line
            data = self.path.read_bytes()
            keep = data.rfind(b"\n") + 1
            if keep < len(data):
                with open(self.path, "r+b") as fh:
                    fh.truncate(keep)
        self._fh = open(self.path, "a" if append else "w", encoding="utf-8")
        if not append:
            self._fh.write(json.dumps({"format": _MAGIC, "spec": spec.to_dict()}) + "\n")
            self._fh.flush()

    def write(self, rows: Iterable[dict]) -> None:
        for row in rows:
            self._fh.write(json.dumps(row) + "\n")
        self._fh.flush()

    def close(self) -> None:
        self._fh.close()


# --- executors ------------------------------------------------------------------------------

def _run_here(spec, chunks, on_rows) -> None:
    for c in chunks:
        on_rows(evaluate_chunk(spec, c))


def _run_pool(spec, chunks, on_rows, jobs: int) -> None:
    import multiprocessing
    from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
    ctx = multiprocessing.get_context("spawn")  # no fork of a process that may hold threads
    with ProcessPoolExecutor(max_workers=jobs, mp_context=ctx) as pool:
        pending = {pool.submit(evaluate_chunk, spec, c) for c in chunks}
        try:
            while pending:
                done, pending = wait(pending, return_when=FIRST_COMPLETED)
                for f in done:
                    on_rows(f.result())
        except BaseException:
            for f in pending:
                f.cancel()
            raise


def _client(scheduler: str, jobs: int):
    try:
        from distributed import Client, LocalCluster
    except ImportError:
        raise InputError("--scheduler needs dask distributed: pip install "
                         "'flightdyn[dask]'", field="--scheduler") from None
    if scheduler == "auto":
        cluster = LocalCluster(n_workers=jobs, threads_per_worker=1, processes=True,
                               dashboard_address=":0")  # any free port, never a clash
        return Client(cluster), cluster
    if not scheduler.startswith(("tcp://", "tls://", "inproc://", "ws://", "wss://")):
        raise InputError(f"'{scheduler}': give 'auto' or a scheduler address such as "
                         "tcp://127.0.0.1:8786", field="--scheduler")
    try:
        return Client(scheduler, timeout=20), None
    except OSError as exc:
        raise InputError(f"cannot reach the Dask scheduler at {scheduler}: {exc}",
                         field="--scheduler") from None


def _run_dask(spec, chunks, on_rows, scheduler: str, jobs: int) -> None:
    from distributed import as_completed
    client, cluster = _client(scheduler, jobs)
    try:
        spec_f = client.scatter(spec, broadcast=True)
        futures = client.map(evaluate_chunk, [spec_f] * len(chunks), chunks, pure=False)
        for fut in as_completed(futures):
            try:
                rows = fut.result()
            except (ImportError, RuntimeError) as exc:
                if isinstance(exc, RuntimeError) and "deserializ" not in str(exc):
                    raise
                raise InputError("the Dask scheduler or its workers cannot load the sweep's "
                                 f"task ({str(exc).splitlines()[0]}): install the same "
                                 "flightdyn (with its sweep package) where the scheduler and "
                                 "the workers run", field="--scheduler") from None
            on_rows(rows)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def _pool_min_points(spec: SweepSpec) -> int:
    """:data:`POOL_MIN_POINTS`, or the target kind's own (a kind whose point costs more
    pays a pool's start from fewer points: ``pool_min_points``), the smaller of the two."""
    from .point import KINDS, kind_of
    own = getattr(KINDS[kind_of(spec.target)], "pool_min_points", POOL_MIN_POINTS)
    return min(POOL_MIN_POINTS, own)


def run_points(spec: SweepSpec, points: list[int], *, jobs: int | None = None,
               scheduler: str | None = None, chunk_size: int | None = None,
               on_rows: Callable[[list[dict]], None]) -> None:
    """Compute ``points`` and give each chunk's rows to ``on_rows`` as it completes
    (in completion order; the caller orders the table by point id)."""
    if jobs is None:
        jobs = os.cpu_count() or 1
    if not (isinstance(jobs, int) and jobs >= 1):
        raise InputError(f"--jobs must be a whole number >= 1, got {jobs!r}", field="--jobs")
    if chunk_size is None:
        chunk_size = default_chunk_size(len(points), jobs)
    if not (isinstance(chunk_size, int) and chunk_size >= 1):
        raise InputError(f"--chunk-size must be a whole number >= 1, got {chunk_size!r}",
                         field="--chunk-size")
    chunks = chunks_of(points, chunk_size)
    if not chunks:
        return
    if scheduler:
        _run_dask(spec, chunks, on_rows, scheduler, jobs)
    elif jobs == 1 or len(chunks) == 1 or len(points) < _pool_min_points(spec):
        _run_here(spec, chunks, on_rows)
    else:
        _run_pool(spec, chunks, on_rows, min(jobs, len(chunks)))
