"""JSBSim's XML functions as a small interpreter over a parsed, frozen tree.

JSBSim writes every aerodynamic coefficient as a ``<function>`` element: an expression tree
of ``<product>``, ``<sum>``, ``<difference>``, ``<quotient>``, ``<pow>``, ``<abs>``,
``<value>``, ``<property>`` and ``<table>`` elements (JSBSim Reference Manual, "Functions"
and "Tables"; the classes FGFunction and FGTable of JSBSim's source). This module reads
those elements into frozen nodes and evaluates them against a mapping of property values;
nothing of the file is executed or passed to ``eval``. An element the interpreter does not
know is refused with its file, line and the list of what is supported
(:data:`SUPPORTED`).

Semantics, as JSBSim's FGFunction/FGTable define them:

* ``product``, ``sum``: of all arguments; ``difference``: the first minus the others;
  ``quotient``: first / second; ``pow``: first ** second; ``abs``, ``sin``, ``cos``,
  ``tan``: of the single argument; ``atan2``: atan2(first, second); ``min``, ``max``.
* ``property``: the property's value; a leading ``-`` negates it.
* ``table``: linear interpolation in 1, 2 or 3 independent variables, **clamped** at the
  ends of every breakpoint list (FGTable::GetValue holds the end value outside the
  table). The first ``independentVar`` is the row, the second the column and the third the
  table (``breakPoint``) variable unless ``lookup="row|column|table"`` says otherwise. A
  1-D table's data are (key, value) pairs; a 2-D table's first line is the column
  breakpoints and each further line a row key followed by its values; a 3-D table is a
  list of 2-D ``<tableData breakPoint="...">`` blocks, each with its own breakpoints.

Values are numpy arrays or floats, so one evaluation serves a batch of states.
"""

from __future__ import annotations

import math
from bisect import bisect_right
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from xml.parsers import expat

import numpy as np

from ..errors import InputError

__all__ = [
    "MAX_XML_BYTES",
    "SUPPORTED",
    "Function",
    "Node",
    "Operation",
    "Property",
    "Table",
    "Table3D",
    "Value",
    "XmlElement",
    "parse_xml",
    "read_function",
]

#: The largest XML file read [bytes] (the bundled aircraft are below 200 kB).
MAX_XML_BYTES = 16 * 1024 * 1024

#: The operation elements the interpreter evaluates, with their arities (None: any >= 1).
OPERATIONS: dict[str, int | None] = {
    "product": None, "sum": None, "difference": None, "min": None, "max": None,
    "quotient": 2, "pow": 2, "atan2": 2, "abs": 1, "sin": 1, "cos": 1, "tan": 1,
}
#: Every element a function may contain (``p``, ``v``, ``t`` are JSBSim's short forms).
SUPPORTED = tuple(sorted(OPERATIONS)) + ("value", "v", "property", "p", "table", "t")


@dataclass(frozen=True)
class XmlElement:
    """One element of an XML file: tag, attributes, stripped text, children and the line
    it starts on (the file is named in :attr:`file` for error messages)."""

    tag: str
    attrib: tuple[tuple[str, str], ...]
    text: str
    children: tuple[XmlElement, ...]
    line: int
    file: str

    def get(self, name: str, default: str | None = None) -> str | None:
        return dict(self.attrib).get(name, default)

    def find(self, tag: str) -> XmlElement | None:
        return next((c for c in self.children if c.tag == tag), None)

    def findall(self, tag: str) -> tuple[XmlElement, ...]:
        return tuple(c for c in self.children if c.tag == tag)

    def error(self, message: str, field: str | None = None) -> InputError:
        """An :class:`InputError` located at this element."""
        return InputError(message, file=self.file, line=self.line, field=field or self.tag)

    def number(self) -> float:
        """The element's text as a number, or an error naming the element."""
        try:
            v = float(self.text)
        except ValueError:
            raise self.error(f"<{self.tag}> must hold a number, got {self.text[:40]!r}") from None
        if not math.isfinite(v):
            raise self.error(f"<{self.tag}> must be finite, got {self.text!r}")
        return v


def parse_xml(path: str | Path) -> XmlElement:
    """Parse an XML file into frozen :class:`XmlElement` nodes with line numbers (expat,
    no external entities or DTDs loaded; files above :data:`MAX_XML_BYTES` refused)."""
    path = Path(path)
    size = path.stat().st_size
    if size > MAX_XML_BYTES:
        raise InputError(f"{size} bytes is larger than the {MAX_XML_BYTES} bytes read from a "
                         "JSBSim XML file", file=str(path))
    data = path.read_bytes()
    parser = expat.ParserCreate()
    stack: list[list] = [["", (), [], [], 0]]

    def start(tag, attrs):
        stack.append([tag, tuple(attrs.items()), [], [], parser.CurrentLineNumber])

    def end(tag):
        t, attrib, text, kids, line = stack.pop()
        stack[-1][3].append(XmlElement(t, attrib, "".join(text).strip(), tuple(kids), line,
                                       str(path)))

    def chars(s):
        stack[-1][2].append(s)

    def no_entities(*_args):
        raise InputError("external entities are not read", file=str(path),
                         line=parser.CurrentLineNumber)

    parser.StartElementHandler, parser.EndElementHandler = start, end
    parser.CharacterDataHandler = chars
    parser.ExternalEntityRefHandler = no_entities
    parser.EntityDeclHandler = lambda *a: no_entities()
    try:
        parser.Parse(data, True)
    except expat.ExpatError as exc:
        raise InputError(f"not well-formed XML: {expat.errors.messages[exc.code]}",
                         file=str(path), line=exc.lineno) from None
    return stack[0][3][0]


# -- the tree ------------------------------------------------------------------------------
Env = Callable[[str], object]


@dataclass(frozen=True)
class Value:
    """A constant."""

    value: float

    def evaluate(self, env: Env):
        return self.value

    def properties(self) -> frozenset[str]:
        return frozenset()


@dataclass(frozen=True)
class Property:
    """A property reference; ``sign`` is -1 for JSBSim's ``-name`` form."""

    name: str
    sign: float = 1.0

    def evaluate(self, env: Env):
        v = env(self.name)
        return v if self.sign > 0 else -v

    def properties(self) -> frozenset[str]:
        return frozenset((self.name,))


def _reduce(kind: str, vals: list):
    if kind == "product":
        out = vals[0]
        for v in vals[1:]:
            out = out * v
        return out
    if kind == "sum":
        out = vals[0]
        for v in vals[1:]:
            out = out + v
        return out
    if kind == "difference":
        out = vals[0]
        for v in vals[1:]:
            out = out - v
        return out
    if kind in ("min", "max"):
        pick = np.minimum if kind == "min" else np.maximum
        out = vals[0]
        for v in vals[1:]:
            out = pick(out, v)
        return out
    a = vals[0]
    if kind == "quotient":
        return a / vals[1]
    if kind == "pow":
        return a ** vals[1]
    if kind == "atan2":
        if isinstance(a, float) and isinstance(vals[1], float):
            return math.atan2(a, vals[1])
        return np.arctan2(a, vals[1])
    if isinstance(a, float):
        return abs(a) if kind == "abs" else getattr(math, kind)(a)
    return {"abs": np.abs, "sin": np.sin, "cos": np.cos, "tan": np.tan}[kind](a)


@dataclass(frozen=True)
class Operation:
    """An operation element (:data:`OPERATIONS`) over its argument nodes."""

    kind: str
    args: tuple

    def evaluate(self, env: Env):
        return _reduce(self.kind, [a.evaluate(env) for a in self.args])

    def properties(self) -> frozenset[str]:
        return frozenset().union(*(a.properties() for a in self.args))


def _weights(breaks: np.ndarray, x):
    """Index i and fraction f of x in ``breaks`` with x clamped to the ends (FGTable)."""
    x = np.clip(np.asarray(x, dtype=float), breaks[0], breaks[-1])
    i = np.clip(np.searchsorted(breaks, x, side="right") - 1, 0, len(breaks) - 2)
    f = (x - breaks[i]) / (breaks[i + 1] - breaks[i])
    return i, f


def _weight(bp: tuple[float, ...], x: float) -> tuple[int, float]:
    """:func:`_weights` for one float (the fast path of a single state)."""
    if x <= bp[0]:
        return 0, 0.0
    if x >= bp[-1]:
        return len(bp) - 2, 1.0
    i = bisect_right(bp, x) - 1
    return i, (x - bp[i]) / (bp[i + 1] - bp[i])


@dataclass(frozen=True)
class Table:
    """A 1- or 2-dimensional table: ``variables`` are the (row, column) property names,
    ``breaks`` their breakpoints and ``data`` the values (shape (rows,) or (rows,
    columns)); read-only arrays."""

    variables: tuple[str, ...]
    breaks: tuple[np.ndarray, ...]
    data: np.ndarray

    def __post_init__(self) -> None:
        object.__setattr__(self, "_bp", tuple(tuple(b.tolist()) for b in self.breaks))
        object.__setattr__(self, "_list", self.data.tolist())

    def _scalar(self, keys: list[float]) -> float:
        bp, d = self._bp, self._list
        i, fi = _weight(bp[0], keys[0])
        if len(keys) == 1:
            return d[i] + fi * (d[i + 1] - d[i])
        j, fj = _weight(bp[1], keys[1])
        a, b = d[i], d[i + 1]
        return ((1 - fi) * (a[j] + fj * (a[j + 1] - a[j]))
                + fi * (b[j] + fj * (b[j + 1] - b[j])))

    def evaluate(self, env: Env):
        keys = [env(v) for v in self.variables]
        if all(isinstance(k, float) for k in keys):
            return self._scalar(keys)
        if len(keys) == 1:
            return np.interp(keys[0], self.breaks[0], self.data)  # np.interp clamps
        i, fi = _weights(self.breaks[0], keys[0])
        j, fj = _weights(self.breaks[1], keys[1])
        D = self.data
        return ((1 - fi) * ((1 - fj) * D[i, j] + fj * D[i, j + 1])
                + fi * ((1 - fj) * D[i + 1, j] + fj * D[i + 1, j + 1]))

    def properties(self) -> frozenset[str]:
        return frozenset(self.variables)


@dataclass(frozen=True)
class Table3D:
    """A 3-dimensional table: 2-D ``planes`` (each with its own row and column
    breakpoints, as JSBSim allows) at the ``breaks`` of the table variable ``variable``,
    interpolated linearly between the planes and clamped at the ends."""

    variable: str
    breaks: np.ndarray
    planes: tuple[Table, ...]

    def __post_init__(self) -> None:
        object.__setattr__(self, "_bp", tuple(self.breaks.tolist()))

    def evaluate(self, env: Env):
        key = env(self.variable)
        if isinstance(key, float):
            k, fk = _weight(self._bp, key)
            lo, hi = self.planes[k].evaluate(env), self.planes[k + 1].evaluate(env)
            return lo + fk * (hi - lo)
        k, fk = _weights(self.breaks, key)
        vals = np.stack([np.broadcast_to(p.evaluate(env), np.shape(fk)) for p in self.planes])
        lo = np.take_along_axis(vals, np.asarray(k)[np.newaxis], 0)[0]
        hi = np.take_along_axis(vals, np.asarray(k + 1)[np.newaxis], 0)[0]
        return lo + fk * (hi - lo)

    def properties(self) -> frozenset[str]:
        return frozenset((self.variable,)).union(*(p.properties() for p in self.planes))


@dataclass(frozen=True)
class Function:
    """A named ``<function>``: its property name (may be empty), the expression and where
    it was read (file, line)."""

    name: str
    node: object
    file: str
    line: int

    def evaluate(self, env: Env):
        return self.node.evaluate(env)

    def properties(self) -> frozenset[str]:
        return self.node.properties()


Node = Value | Property | Operation | Table | Table3D


# -- reading -------------------------------------------------------------------------------
def _numbers(el: XmlElement, text: str) -> list[list[float]]:
    rows = []
    for k, line in enumerate(text.splitlines()):
        parts = line.split()
        if not parts:
            continue
        try:
            rows.append([float(p) for p in parts])
        except ValueError:
            raise InputError(f"table data must be numbers, got {line.strip()[:60]!r}",
                             file=el.file, line=el.line + k, field="tableData") from None
    return rows


def _increasing(el: XmlElement, b: list[float], what: str) -> np.ndarray:
    a = np.array(b, dtype=float)
    if len(a) < 2 or np.any(np.diff(a) <= 0) or not np.all(np.isfinite(a)):
        raise el.error(f"the {what} breakpoints must be at least two finite, strictly "
                       f"increasing numbers, got {b[:8]}", field="tableData")
    return a


def _table_2d(el: XmlElement) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    rows = _numbers(el, el.text)
    if len(rows) < 3:
        raise el.error("a 2-D table needs a line of column breakpoints and at least two rows",
                       field="tableData")
    cols = _increasing(el, rows[0], "column")
    for k, r in enumerate(rows[1:]):
        if len(r) != len(cols) + 1:
            raise el.error(f"row {k + 1} has {len(r) - 1} values for {len(cols)} columns",
                           field="tableData")
    keys = _increasing(el, [r[0] for r in rows[1:]], "row")
    return keys, cols, np.array([r[1:] for r in rows[1:]], dtype=float)


def _read_table(el: XmlElement) -> Table | Table3D:
    ivars = el.findall("independentVar")
    if not 1 <= len(ivars) <= 3:
        raise el.error(f"a table needs 1 to 3 <independentVar> elements, got {len(ivars)}")
    order = {"row": 0, "column": 1, "table": 2}
    slots: dict[int, str] = {}
    for k, iv in enumerate(ivars):
        look = iv.get("lookup", ("row", "column", "table")[k])
        if look not in order or order[look] in slots:
            raise iv.error(f"lookup must be one of row, column, table (each once), got {look!r}")
        slots[order[look]] = iv.text
    if sorted(slots) != list(range(len(ivars))):
        raise el.error("a table's lookups must be row, then column, then table")
    variables = tuple(slots[k] for k in range(len(ivars)))
    datas = el.findall("tableData")
    if not datas:
        raise el.error("a table needs <tableData>")
    if len(variables) == 1:
        rows = _numbers(datas[0], datas[0].text)
        if any(len(r) != 2 for r in rows):
            raise datas[0].error("a 1-D table needs two numbers a line (key value)")
        keys = _increasing(datas[0], [r[0] for r in rows], "row")
        data = np.array([r[1] for r in rows], dtype=float)
        breaks: tuple = (keys,)
    elif len(variables) == 2:
        keys, cols, data = _table_2d(datas[0])
        breaks = (keys, cols)
    else:
        try:
            tb = [float(d.get("breakPoint", "")) for d in datas]
        except ValueError:
            raise datas[0].error("each <tableData> of a 3-D table needs a numeric "
                                 "breakPoint attribute") from None
        planes = []
        for d in datas:
            k, c, v = _table_2d(d)
            for a in (k, c, v):
                a.setflags(write=False)
            planes.append(Table(variables[:2], (k, c), v))
        bt = _increasing(datas[0], tb, "breakPoint")
        bt.setflags(write=False)
        return Table3D(variables[2], bt, tuple(planes))
    for b in breaks:
        b.setflags(write=False)
    data.setflags(write=False)
    return Table(variables, breaks, data)


def _read_node(el: XmlElement) -> object:
    tag = el.tag
    if tag in ("value", "v"):
        return Value(el.number())
    if tag in ("property", "p"):
        name = el.text
        if not name:
            raise el.error("a <property> element needs a property name")
        return Property(name[1:], -1.0) if name.startswith("-") else Property(name)
    if tag in ("table", "t"):
        return _read_table(el)
    if tag in OPERATIONS:
        args = tuple(_read_node(c) for c in el.children if c.tag != "description")
        n = OPERATIONS[tag]
        if (n is None and not args) or (n is not None and len(args) != n):
            want = "at least one argument" if n is None else f"{n} argument(s)"
            raise el.error(f"<{tag}> takes {want}, got {len(args)}")
        return Operation(tag, args)
    raise el.error(f"<{tag}> is not supported in a JSBSim function by flightdyn's reader; "
                   f"supported: {', '.join(SUPPORTED)}")


def read_function(el: XmlElement) -> Function:
    """A ``<function name=...>`` element as a :class:`Function` (its one expression child,
    after any ``<description>``)."""
    body = [c for c in el.children if c.tag != "description"]
    if len(body) != 1:
        raise el.error(f"a <function> holds one expression element, got {len(body)}")
    return Function(el.get("name", "") or "", _read_node(body[0]), el.file, el.line)


def evaluate_all(functions: Mapping[str, Function], base: Callable[[str], object]
                 ) -> Callable[[str], object]:
    """An environment that gives a named function's value (evaluated once, on first use)
    or else ``base(name)``; a function that refers to itself is refused."""
    cache: dict[str, object] = {}
    busy: set[str] = set()

    def env(name: str):
        if name in cache:
            return cache[name]
        f = functions.get(name)
        if f is None:
            return base(name)
        if name in busy:
            raise InputError(f"function {name!r} depends on itself", file=f.file, line=f.line)
        busy.add(name)
        try:
            cache[name] = val = f.evaluate(env)
        finally:
            busy.discard(name)
        return val
    return env
