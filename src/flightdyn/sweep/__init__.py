"""Flight-envelope sweeps: trims, linearisations, modes and handling-qualities levels over a
grid of altitude, speed, mass, cg, condition, geometry fields and Monte Carlo samples.

:func:`plan` turns what a user types (``'0:40000:5000ft'``, ``'0.6:0.8:0.1 mach'``,
``{'wing.span': '10:12:0.5m'}``, ``['Cm_q=10%']``) into a :class:`SweepSpec`;
:func:`compute` runs it (this process, a local pool on every core, or a Dask cluster) and
returns the table; :func:`sweep` is the two; the package itself is callable as
:func:`sweep` (``fd.sweep(...)``). The parts:

- :mod:`.grid`: axes, ranges and lists with units, point ids;
- :mod:`.variants`: the model of a point (geometry edits, mass, cg, perturbed coefficients);
- :mod:`.point`: one point's trim, linearisation, modes and levels; the target kinds;
- :mod:`.run`: chunks, executors, the checkpoint a sweep resumes from;
- :mod:`.table`: DataFrame, Dataset, Parquet/CSV/JSON; :mod:`.plots`: the maps.

See docs/sweep.md.
"""

from __future__ import annotations

import os
import sys
import types
from pathlib import Path
from typing import Any, Callable, Mapping, Sequence

from ..errors import InputError
from .grid import Axis, parse_perturb, parse_set, parse_values
from .point import SweepSpec, columns, evaluate_chunk, kind_of
from .run import Checkpoint, read_checkpoint, run_points
from .table import json_document, read_table, to_dataframe, to_dataset, write_table

__all__ = ["sweep", "plan", "compute", "SweepSpec", "Axis", "evaluate_chunk", "columns",
           "to_dataframe", "to_dataset", "write_table", "read_table", "json_document"]


def _checked(values, kind: str, flag: str):
    from ..validation import check
    for v in values:
        check(kind, v, field=flag)
    return values


def _axis(text, flag: str, kind: str, dim, column: str, rng: str | None,
          allow_mach: bool = False) -> Axis:
    values, mach, unit = parse_values(text, flag, dim, allow_mach=allow_mach)
    if mach:
        column, rng = "mach [-]", None
        for v in values:
            if not 0 < v < 10:
                raise InputError(f"Mach {v:g} is outside 0 to 10", field=flag)
    if rng:
        _checked(values, rng, flag)
    return Axis(column=column, values=values, flag=flag, kind=kind, unit=unit)


def plan(target: str | os.PathLike, *, altitude: Any = None, speed: Any = None,
         mass: Any = None, cg: Any = None, condition: str | Sequence[str] | None = None,
         set: Mapping[str, Any] | Sequence[str] | None = None,  # noqa: A002 - the flag
         derivatives: str | None = None, perturb: Sequence[str] = (), samples: int = 0,
         seed: int = 0, aircraft_class: str | None = None, category: str | None = None,
         specification: str = "MIL-F-8785C", static_margin: bool = False,
         cg_reference: float | None = None) -> SweepSpec:
    """The sweep request, checked (InputError naming the flag and what is valid).

    Axes (each a text with units as on the command line, or numbers in SI): ``altitude``
    [m], ``speed`` (true airspeed [m/s] or ``'... mach'``), ``mass`` [kg], ``cg``
    [fraction of the MAC, from ``cg_reference`` or the geometry's cg], ``condition``
    (trim conditions: 'level', 'climb:3deg', 'turn:30deg' ...), ``set`` (geometry or
    [aero] fields of a geometry target: ``{'wing.span': '10:12:0.5m'}`` or
    ``['wing.span=10:12:0.5m']``). Monte Carlo: ``perturb`` (``'Cm_q=10%'``: relative
    standard deviations of the coefficients), ``samples`` (an axis of that many samples)
    and ``seed``. Ratings: ``aircraft_class`` and ``category`` (both or neither);
    ``static_margin`` adds K_n.

    A JSBSim aircraft (``jsbsim:NAME``, a JSBSim folder or XML file) is trimmed by JSBSim
    at each point: ``altitude`` and ``speed`` are required, ``mass`` is reached by the
    fuel, ``condition`` is level, climb/descent:GAMMA or turn:BANK; ``cg``, ``set``,
    ``perturb``, ``derivatives``, ``static_margin`` and ``cg_reference`` do not apply
    (InputError naming the flag; docs/sweep.md, "JSBSim aircraft").
    """
    from ..eom.trim import parse_condition
    from ..units import DIMENSIONLESS, LENGTH, MASS, SPEED
    target = os.fspath(target)
    if kind_of(target) == "jsbsim":
        _check_jsbsim_request(target, altitude=altitude, speed=speed, cg=cg, set=set,
                              derivatives=derivatives, perturb=perturb,
                              static_margin=static_margin, cg_reference=cg_reference,
                              condition=condition)
    axes: list[Axis] = []
    if altitude is not None:
        axes.append(_axis(altitude, "--altitude", "altitude", LENGTH, "altitude [m]",
                          "altitude"))
    if speed is not None:
        axes.append(_axis(speed, "--speed", "speed", SPEED, "speed [m/s]", "airspeed",
                          allow_mach=True))
    if mass is not None:
        axes.append(_axis(mass, "--mass", "mass", MASS, "mass [kg]", "mass"))
    if cg is not None:
        axes.append(_axis(cg, "--cg", "cg", DIMENSIONLESS, "cg [MAC]", "cg_fraction"))
    items = list(set.items()) if isinstance(set, Mapping) else [parse_set(s) for s in set or ()]
    for field, text in items:
        values, unit = _set_values(text)
        axes.append(Axis(column=f"{field} [{unit}]", values=values, flag="--set", kind="set",
                         field=field, unit=unit))
    if condition is not None:
        conds = (condition,) if isinstance(condition, str) else tuple(condition)
        for c in conds:
            parse_condition(c)
        axes.append(Axis(column="condition", values=conds, flag="--condition",
                         kind="condition"))
    pert = parse_perturb(perturb, _perturbable())
    if pert and not (isinstance(samples, int) and samples >= 1):
        raise InputError("--perturb needs --samples N (N >= 1 Monte Carlo samples)",
                         field="--samples")
    if samples and not pert:
        raise InputError("--samples needs at least one --perturb NAME=SD", field="--perturb")
    if samples:
        axes.append(Axis(column="sample", values=tuple(range(samples)), flag="--samples",
                         kind="sample"))
    if bool(aircraft_class) != bool(category):
        raise InputError("give both --class and --category (or neither)",
                         field="--class" if not aircraft_class else "--category")
    if aircraft_class:
        from ..handling.report import AircraftClass, Category
        from ..options import parse_option
        aircraft_class = parse_option(AircraftClass, aircraft_class, "aircraft class").value
        category = parse_option(Category, category, "category").value
    spec = SweepSpec(target=target, axes=tuple(axes), derivatives=derivatives, perturb=pert,
                     seed=int(seed), aircraft_class=aircraft_class, category=category,
                     specification=specification, static_margin=bool(static_margin),
                     cg_reference=cg_reference)
    spec.shape  # the size check
    _check_model(spec)
    return spec


def _check_jsbsim_request(target: str, *, altitude, speed, condition, **given) -> None:
    """A JSBSim aircraft's sweep: the flags that change flightdyn's own model refused
    (naming each), --altitude and --speed required, the conditions JSBSim trims, the
    aircraft located (InputError naming the flag or the target)."""
    from .point import JSBSIM_NOT_APPLICABLE
    bad = [JSBSIM_NOT_APPLICABLE[k] for k, v in given.items()
           if v not in (None, False, (), [], {})]
    if bad:
        raise InputError(f"{', '.join(bad)} {'does' if len(bad) == 1 else 'do'} not apply to a "
                         f"JSBSim aircraft ({target}): "
                         "its XML is the model (no cg shift, geometry edit, perturbed "
                         "coefficient, derivative source or static margin of flightdyn's); "
                         "valid axes: --altitude, --speed, --mass, --condition",
                         field=bad[0])
    missing = [f for f, v in (("--altitude", altitude), ("--speed", speed)) if v is None]
    if missing:
        raise InputError(f"a JSBSim aircraft is trimmed at a flight condition: give "
                         f"{' and '.join(missing)} (e.g. --altitude '20000:40000:10000ft' "
                         "--speed '0.6:0.8:0.1 mach')", field=missing[0])
    from ..jsbsim.paths import locate, require_jsbsim
    from ..jsbsim.target import condition_angles
    for c in ((condition,) if isinstance(condition, str) else tuple(condition or ())):
        condition_angles(c, field="--condition")
    require_jsbsim()
    try:
        locate(target)
    except InputError as exc:
        raise InputError(exc.message, field="target") from None


def _set_values(text) -> tuple[tuple[float, ...], str]:
    """A ``--set`` axis: its values in SI and the SI unit of their dimension (numbers are
    taken as SI, unit '-')."""
    from ..units import DIMENSIONLESS, format_dimension, parse_quantity
    from .grid import _TRAILING_UNIT
    dim = DIMENSIONLESS
    if isinstance(text, str):
        m = _TRAILING_UNIT.match(text.strip())
        unit = (m.group("unit") or "").strip() if m else ""
        if unit:
            try:
                dim = parse_quantity(f"1 {unit}").dimension
            except InputError as exc:
                raise InputError(f"in '{text}': {exc.message}", field="--set") from None
    values, _, _ = parse_values(text, "--set", dim)
    return values, "-" if dim == DIMENSIONLESS else format_dimension(dim)


def _perturbable():
    from .variants import PERTURBABLE
    return PERTURBABLE


def _check_model(spec: SweepSpec) -> None:
    """Build the first point's model now, so that a bad target, method or --set field is
    one error before anything runs, not one row a point (a JSBSim aircraft: located in
    :func:`_check_jsbsim_request`)."""
    if kind_of(spec.target) == "jsbsim":
        return
    from .variants import base_model, point_model
    sets = tuple((a.field, a.values[0], a.unit) for a in spec.axes if a.kind == "set")
    base, h_ref, _ = base_model(spec.target, spec.derivatives, sets)
    cg = spec.axis("cg")
    if cg is not None:
        point_model(base, cg=cg.values[0],
                    cg_ref=spec.cg_reference if spec.cg_reference is not None else h_ref)


def compute(spec: SweepSpec, *, jobs: int | None = None, scheduler: str | None = None,
            chunk_size: int | None = None, checkpoint: str | os.PathLike | None = None,
            resume: bool = False, progress: Callable[[float, float], None] | None = None,
            keep_checkpoint: bool = False):
    """Run ``spec`` and return its DataFrame (one row a point, ordered by id).

    ``jobs``: local worker processes (default every core; 1 runs here). ``scheduler``:
    ``'auto'`` (a local Dask cluster of ``jobs`` workers) or a scheduler address
    (``'tcp://host:8786'``). ``checkpoint``: a file the rows are appended to as chunks
    finish; with ``resume`` the rows it already holds are kept and only the others
    computed. The checkpoint is removed at the end unless ``keep_checkpoint``.
    ``progress(done, total)`` is called after each chunk (points).
    """
    from ..progress import check_progress
    check_progress(progress)
    rows: dict[int, dict] = {}
    if resume:
        if checkpoint is None:
            raise InputError("resuming needs the checkpoint file (an output file)",
                             field="--resume")
        if Path(checkpoint).is_file():
            rows = read_checkpoint(checkpoint, spec)
    todo = [p for p in range(spec.n_points) if p not in rows]
    ck = Checkpoint(checkpoint, spec, append=bool(rows) or (resume and Path(
        checkpoint).is_file())) if checkpoint is not None else None
    total = spec.n_points
    if progress is not None:
        progress(len(rows), total)

    def on_rows(chunk_rows):
        for r in chunk_rows:
            rows[r["point"]] = r
        if ck is not None:
            ck.write(chunk_rows)
        if progress is not None:
            progress(len(rows), total)
    try:
        run_points(spec, todo, jobs=jobs, scheduler=scheduler, chunk_size=chunk_size,
                   on_rows=on_rows)
    finally:
        if ck is not None:
            ck.close()
    df = to_dataframe(spec, rows.values())
    if ck is not None and not keep_checkpoint:
        Path(checkpoint).unlink(missing_ok=True)
    return df


def sweep(target: str | os.PathLike, *, jobs: int | None = None, scheduler: str | None = None,
          chunk_size: int | None = None, checkpoint: str | os.PathLike | None = None,
          resume: bool = False, progress: Callable[[float, float], None] | None = None,
          as_dataset: bool = False, **request: Any):
    """Sweep ``target`` over a grid (the request's keywords are :func:`plan`'s) and return
    the pandas DataFrame, one row a point with the units in the column names (or, with
    ``as_dataset``, the xarray Dataset on the grid axes). Execution as :func:`compute`.

    Example
    -------
    >>> df = fd.sweep("b747-fc9", altitude="20000:40000:10000ft",
    ...               speed="0.6:0.8:0.1 mach", aircraft_class="III", category="B")  # doctest: +SKIP
    >>> df[["altitude [m]", "mach [-]", "short_period_damping [-]", "level [-]"]]  # doctest: +SKIP
    """
    spec = plan(target, **request)
    df = compute(spec, jobs=jobs, scheduler=scheduler, chunk_size=chunk_size,
                 checkpoint=checkpoint, resume=resume, progress=progress)
    return to_dataset(spec, df) if as_dataset else df


class _CallableModule(types.ModuleType):
    """The package, callable: ``fd.sweep(...)`` is :func:`sweep` whether or not
    ``flightdyn.sweep`` was imported before (a function of the package's name would be
    shadowed by the subpackage as soon as it is imported; as :mod:`flightdyn.handling`)."""

    def __call__(self, target, **options):
        return sweep(target, **options)


sys.modules[__name__].__class__ = _CallableModule
