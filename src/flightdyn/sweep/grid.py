"""The axes of a sweep and its grid of points.

An axis is typed as a range ``START:STOP:STEP[UNIT]`` (both ends included, the values
``START + k STEP`` computed from the index, never accumulated), a list ``A,B,C[UNIT]`` or
one value; a unit after the last number applies to every number without its own
(``'0:40000:5000ft'``, ``'0.6:0.8:0.1 mach'``, ``'250 kt, 130 m/s'``). Values are kept in
SI (a Mach axis keeps the Mach number). The grid is the product of the axes in the fixed
order of :data:`AXIS_ORDER`; a point's id is its flat (C-order) index, so a point means
the same thing on every worker and in every chunk.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from ..units import DIMENSIONLESS, format_dimension, parse_quantity

__all__ = ["Axis", "parse_values", "parse_perturb", "parse_set", "grid_shape", "point_values",
           "MAX_POINTS", "AXIS_ORDER"]

#: The largest grid a sweep accepts (a request beyond it is refused before it starts).
MAX_POINTS = 10_000_000

#: The order of the grid axes (the first two with more than one value are the plot axes).
AXIS_ORDER = ("altitude", "speed", "mass", "cg", "set", "condition", "sample")

_HELP = ("a range START:STOP:STEP with an optional unit ('0:40000:5000ft', "
         "'0.3:0.9:0.05 mach'), a list A,B,C ('250 kt, 300 kt') or one value")

_TRAILING_UNIT = re.compile(r"^(?P<body>.*?[0-9.])\s*(?P<unit>[A-Za-z_][^:,]*)?\s*$", re.S)


@dataclass(frozen=True)
class Axis:
    """One axis of the grid: its column name (with unit), values (SI; Mach number for a
    Mach axis; text for conditions), the flag it came from and its kind."""

    column: str
    values: tuple
    flag: str
    kind: str
    #: the geometry/[aero] field of a ``--set`` axis ('wing.span'), else ''
    field: str = ""
    unit: str = ""

    def to_dict(self) -> dict:
        return {"column": self.column, "values": list(self.values), "flag": self.flag,
                "kind": self.kind, "field": self.field, "unit": self.unit}


def _numbers(body: str, unit: str, flag: str, text: str) -> list[tuple[float, str]]:
    """(number, unit) of each item of a list, the trailing unit for an item without one."""
    out = []
    for item in body.split(","):
        item = item.strip()
        if not item:
            raise InputError(f"empty item in '{text}'; expected {_HELP}", field=flag)
        m = re.match(r"^([-+]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][-+]?[0-9]+)?)\s*(.*)$", item)
        if not m:
            raise InputError(f"cannot read '{item}' in '{text}'; expected {_HELP}", field=flag)
        out.append((float(m.group(1)), m.group(2).strip() or unit))
    return out


def _range(body: str, flag: str, text: str) -> list[float]:
    parts = body.split(":")
    if len(parts) != 3:
        raise InputError(f"bad range '{text}': a range is START:STOP:STEP (three numbers); "
                         f"expected {_HELP}", field=flag)
    try:
        start, stop, step = (float(p) for p in parts)
    except ValueError:
        raise InputError(f"bad range '{text}': START, STOP and STEP must be numbers (a unit "
                         f"goes after the last one); expected {_HELP}", field=flag) from None
    if not all(math.isfinite(v) for v in (start, stop, step)):
        raise InputError(f"bad range '{text}': the numbers must be finite", field=flag)
    if not step > 0 or stop < start:
        raise InputError(f"bad range '{text}': STEP must be positive and STOP not below START "
                         f"(got start {start:g}, stop {stop:g}, step {step:g}); expected {_HELP}",
                         field=flag)
    n = int(math.floor((stop - start) / step + 1e-9)) + 1
    if n > MAX_POINTS:
        raise InputError(f"bad range '{text}': {n} values, more than {MAX_POINTS}", field=flag)
    # each value from its index (no accumulated rounding), shown with 12 significant digits
    return [float(f"{start + k * step:.12g}") for k in range(n)]


def parse_values(text, flag: str, dimension, *, allow_mach: bool = False
                 ) -> tuple[tuple[float, ...], bool, str]:
    """The values of one axis in SI, whether they are Mach numbers, and the SI unit.

    ``text`` is the flag's text (module docstring) or a sequence of numbers (taken as SI).
    ``dimension`` is the expected :class:`flightdyn.units.Dimension` (``DIMENSIONLESS``
    for a fraction). InputError (field ``flag``) says what was wrong and what is valid.
    """
    si_unit = format_dimension(dimension) if dimension != DIMENSIONLESS else "-"
    if not isinstance(text, str):
        try:
            vals = tuple(float(v) for v in np.atleast_1d(np.asarray(text, dtype=float)))
        except (TypeError, ValueError):
            raise InputError(f"expected numbers or a text: {_HELP}", field=flag) from None
        if not vals or not all(math.isfinite(v) for v in vals):
            raise InputError("expected one or more finite numbers", field=flag)
        return vals, False, si_unit
    m = _TRAILING_UNIT.match(text.strip())
    if not m:
        raise InputError(f"cannot read '{text}'; expected {_HELP}", field=flag)
    body, unit = m.group("body"), (m.group("unit") or "").strip()
    if ":" in body:
        items = [(v, unit) for v in _range(body, flag, text)]
    else:
        items = _numbers(body, unit, flag, text)
    factors: dict[str, tuple[float, bool]] = {}
    values, machs = [], set()
    for v, u in items:
        if u not in factors:
            try:
                q = parse_quantity(f"1 {u}" if u else 1.0)
            except InputError as exc:
                raise InputError(f"in '{text}': {exc.message}", field=flag) from None
            if q.is_mach and not allow_mach:
                raise InputError(f"a Mach number is not valid here ('{text}')", field=flag)
            if not q.is_mach and u and q.dimension.without_angle() != dimension.without_angle():
                raise InputError(f"'{u}' in '{text}' has units of "
                                 f"{format_dimension(q.dimension)}, expected {si_unit}",
                                 field=flag)
            factors[u] = (q.value, q.is_mach)
        f, mach = factors[u]
        machs.add(mach)
        values.append(v * f)
    if len(machs) > 1:
        raise InputError(f"'{text}' mixes Mach numbers and speeds; give one or the other",
                         field=flag)
    return tuple(values), machs == {True}, "-" if machs == {True} else si_unit


def parse_perturb(items, valid: tuple[str, ...]) -> tuple[tuple[str, float], ...]:
    """``('Cm_q=10%', 'Cn_r=0.05')`` -> ((name, relative standard deviation), ...).

    A percentage or a bare fraction; ``valid`` are the coefficient names that may be
    perturbed (InputError field ``--perturb`` names them)."""
    out: list[tuple[str, float]] = []
    for item in items or ():
        if isinstance(item, tuple):
            name, sd_text = item
        else:
            name, sep, sd_text = str(item).partition("=")
            if not sep:
                raise InputError(f"'{item}': expected NAME=SD, e.g. Cm_q=10% (relative "
                                 "standard deviation)", field="--perturb")
        name = name.strip()
        if name not in valid:
            raise InputError(f"unknown coefficient '{name}'; valid: {', '.join(valid)}",
                             field="--perturb")
        s = str(sd_text).strip()
        try:
            sd = float(s[:-1]) / 100.0 if s.endswith("%") else float(s)
        except ValueError:
            raise InputError(f"'{item}': the standard deviation must be a number or a "
                             "percentage (10%)", field="--perturb") from None
        if not (math.isfinite(sd) and sd >= 0):
            raise InputError(f"'{item}': the standard deviation must be finite and not "
                             "negative", field="--perturb")
        if any(n == name for n, _ in out):
            raise InputError(f"'{name}' is perturbed twice", field="--perturb")
        out.append((name, sd))
    return tuple(out)


def parse_set(item: str) -> tuple[str, str]:
    """``'wing.span=10:12:0.5m'`` -> ('wing.span', '10:12:0.5m')."""
    name, sep, values = str(item).partition("=")
    name = name.strip()
    if not sep or not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*\.[A-Za-z_][A-Za-z0-9_]*", name):
        raise InputError(f"'{item}': expected TABLE.FIELD=VALUES, e.g. wing.span=10:12:0.5m",
                         field="--set")
    return name, values


def grid_shape(axes: tuple[Axis, ...]) -> tuple[int, ...]:
    """The number of values of each axis; their product is the number of points."""
    shape = tuple(len(a.values) for a in axes)
    n = math.prod(shape)
    if n > MAX_POINTS:
        raise InputError(f"the grid has {n} points, more than {MAX_POINTS}; sweep fewer values",
                         field="axes")
    return shape


def point_values(axes: tuple[Axis, ...], shape: tuple[int, ...], point: int) -> tuple:
    """The axis values of point ``point`` (its flat C-order index)."""
    idx = np.unravel_index(point, shape) if shape else ()
    return tuple(a.values[int(i)] for a, i in zip(axes, idx))
