"""The table of a sweep: a pandas DataFrame (one row a point, units in the column names),
an xarray Dataset on the grid axes, and the files: Parquet (pyarrow), CSV, JSON.

Every float is written in a form that reads back to the same bits (Parquet's doubles;
CSV and JSON in the shortest round-trip text), so a table written and read back is equal
to the one computed (tested).
"""

from __future__ import annotations

import math
import os
from pathlib import Path

from ..errors import InputError
from .point import SweepSpec, columns

__all__ = ["to_dataframe", "to_dataset", "write_table", "read_table", "json_document",
           "TABLE_FORMATS"]

#: Table file formats by extension.
TABLE_FORMATS = (".parquet", ".csv", ".json")


def _pandas():
    try:
        import pandas
    except ImportError:
        raise InputError("a sweep's table needs pandas: pip install 'flightdyn[sweep]'",
                         field="pandas") from None
    return pandas


def to_dataframe(spec: SweepSpec, rows) -> "pandas.DataFrame":
    """The rows (dicts, any order) as a DataFrame ordered by point id, with the sweep's
    request in ``df.attrs['sweep']``."""
    pd = _pandas()
    rows = sorted(rows, key=lambda r: r["point"])
    cols = columns(spec)
    df = pd.DataFrame.from_records([[r.get(c, math.nan) for c in cols] for r in rows],
                                   columns=cols)
    df["point"] = df["point"].astype("int64")
    df["trimmed"] = df["trimmed"].astype(bool)
    for a in spec.axes:
        if a.kind == "sample":
            df[a.column] = df[a.column].astype("int64")
    df.attrs["sweep"] = spec.to_dict()
    return df


def to_dataset(spec: SweepSpec, df) -> "xarray.Dataset":
    """The table on the grid: one dimension an axis (its values as coordinates), one data
    variable a result column (units in the variable's ``units`` attribute)."""
    try:
        import xarray as xr
    except ImportError:
        raise InputError("the Dataset form needs xarray: pip install 'flightdyn[sweep]'",
                         field="xarray") from None
    import numpy as np
    dims = [a.column.split(" [")[0] for a in spec.axes]
    shape = spec.shape
    data = {}
    for col in df.columns:
        if col in {a.column for a in spec.axes}:
            continue
        name, _, unit = col.partition(" [")
        values = df[col].to_numpy()
        if len(values) != math.prod(shape):
            raise InputError("the table does not hold every point of the grid", field="table")
        data[name] = (dims, values.reshape(shape), {"units": unit.rstrip("]") or "-"})
    coords = {d: (d, np.asarray(a.values), {"units": a.unit}) for d, a in zip(dims, spec.axes)}
    return xr.Dataset(data, coords=coords, attrs={"target": spec.target})


def _plain(v):
    """A JSON value: NaN -> None, numpy scalars -> Python."""
    if hasattr(v, "item"):
        v = v.item()
    if isinstance(v, float) and not math.isfinite(v):
        return None
    return v


def json_document(spec: SweepSpec, df, label: str = "") -> dict:
    """The JSON form: the request, the axes and one object a row (null where a value does
    not exist)."""
    rows = [{c: _plain(v) for c, v in zip(df.columns, rec)}
            for rec in df.itertuples(index=False, name=None)]
    return {"target": label or spec.target, "points": len(rows),
            "not_trimmed": int((~df["trimmed"]).sum()),
            "axes": [a.to_dict() for a in spec.axes], "columns": list(df.columns),
            "rows": rows}


def write_table(df, path: str | os.PathLike, spec: SweepSpec | None = None) -> None:
    """Write the table as Parquet, CSV or JSON by the file's extension."""
    p = Path(path)
    ext = p.suffix.lower()
    if ext == ".parquet":
        try:
            import pyarrow  # noqa: F401
        except ImportError:
            raise InputError("Parquet output needs pyarrow: pip install 'flightdyn[sweep]'",
                             field="--output") from None
        df.to_parquet(p, index=False, engine="pyarrow")
    elif ext == ".csv":
        df.to_csv(p, index=False)
    elif ext == ".json":
        import json
        if spec is None:
            raise InputError("a JSON table needs its sweep request", field="--output")
        p.write_text(json.dumps(json_document(spec, df), indent=1, allow_nan=False) + "\n",
                     encoding="utf-8")
    else:
        raise InputError(f"cannot write a table as '{ext or p.name}'; use one of: "
                         + ", ".join(TABLE_FORMATS), field="--output")


def read_table(path: str | os.PathLike):
    """A table written by :func:`write_table` (Parquet or CSV) as a DataFrame."""
    pd = _pandas()
    p = Path(path)
    if p.suffix.lower() == ".parquet":
        return pd.read_parquet(p, engine="pyarrow")
    if p.suffix.lower() == ".csv":
        # pandas >= 3 reads floats exactly by default (and deprecates the option)
        exact = {} if int(pd.__version__.split(".")[0]) >= 3 else {"float_precision":
                                                                   "round_trip"}
        return pd.read_csv(p, **exact)
    raise InputError(f"cannot read a table from '{p.name}'; give a .parquet or .csv file",
                     field="path")
