"""Maps of a sweep over its first two axes (those with more than one value): the mode
frequencies and damping ratios as filled contours, and the handling-qualities level map,
with the level boundaries (levels 1|2 and 2|3) drawn on every panel. The other axes are
taken at their first value (said in the title). With one such axis the panels are curves.
Points that did not trim are blank. Imported by callers (the CLI's ``--plot``), never by
the computation.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import InputError
from ..figures import save_figure

__all__ = ["plot_sweep", "MAP_COLUMNS"]

#: The panels: (column, title).
MAP_COLUMNS = (
    ("short_period_frequency [rad/s]", "short period $\\omega_n$ [rad/s]"),
    ("short_period_damping [-]", "short period $\\zeta$"),
    ("phugoid_damping [-]", "phugoid $\\zeta$"),
    ("dutch_roll_frequency [rad/s]", "Dutch roll $\\omega_n$ [rad/s]"),
    ("dutch_roll_damping [-]", "Dutch roll $\\zeta$"),
    ("level [-]", "handling-qualities level (worst)"),
)


def _slice(spec, df):
    """(plot axes, their positions, the table at the first value of every other axis)."""
    free = [i for i, a in enumerate(spec.axes) if len(a.values) > 1
            and a.kind not in ("condition",)]
    if not free:
        raise InputError("a sweep plot needs an axis with two or more numeric values",
                         field="--plot")
    free = free[:2]
    mask = np.ones(len(df), dtype=bool)
    fixed = []
    for i, a in enumerate(spec.axes):
        if i in free:
            continue
        mask &= (df[a.column] == a.values[0]).to_numpy()
        if len(a.values) > 1:
            fixed.append(f"{a.column.split(' [')[0]} = {a.values[0]}")
    return [spec.axes[i] for i in free], df[mask], fixed


def plot_sweep(spec, df, path=None):
    """The figure of mode and level maps (module docstring); saved to ``path`` if given."""
    from matplotlib.figure import Figure
    axes, sub, fixed = _slice(spec, df)
    panels = [(c, t) for c, t in MAP_COLUMNS if c in sub.columns]
    ncol = 3
    nrow = math.ceil(len(panels) / ncol)
    fig = Figure(figsize=(5.0 * ncol, 4.0 * nrow), layout="constrained")
    title = f"{spec.target}: sweep of {len(df)} points"
    if fixed:
        title += " (at " + ", ".join(fixed) + ")"
    fig.suptitle(title)
    level = sub["level [-]"].to_numpy(dtype=float) if "level [-]" in sub.columns else None
    for k, (col, name) in enumerate(panels):
        ax = fig.add_subplot(nrow, ncol, k + 1)
        values = sub[col].to_numpy(dtype=float)
        if len(axes) == 1:
            _curve(ax, axes[0], sub, values, col, level)
        else:
            _map(ax, axes, sub, values, col, level)
        ax.set_title(name)
    save_figure(fig, path)
    return fig


def _curve(ax, axis, sub, values, col, level):
    x = sub[axis.column].to_numpy(dtype=float)
    ax.plot(x, values, "o-")
    ax.set_xlabel(axis.column)
    if level is not None and col != "level [-]":
        for xv, yv, lv in zip(x, values, level):
            if np.isfinite(lv) and np.isfinite(yv):
                ax.annotate(f"L{int(lv)}", (xv, yv), fontsize=7)


def _map(ax, axes, sub, values, col, level):
    ax_x, ax_y = axes
    xs = np.asarray(ax_x.values, dtype=float)
    ys = np.asarray(ax_y.values, dtype=float)
    grid = np.full((len(ys), len(xs)), np.nan)
    lgrid = np.full_like(grid, np.nan)
    xi = {v: i for i, v in enumerate(ax_x.values)}
    yi = {v: i for i, v in enumerate(ax_y.values)}
    for j, (x, y) in enumerate(zip(sub[ax_x.column], sub[ax_y.column])):
        grid[yi[y], xi[x]] = values[j]
        if level is not None:
            lgrid[yi[y], xi[x]] = level[j]
    X, Y = np.meshgrid(xs, ys)
    data = np.ma.masked_invalid(grid)
    if col == "level [-]":
        cs = ax.contourf(X, Y, data, levels=[0.5, 1.5, 2.5, 3.5],
                         colors=["#4caf50", "#ffc107", "#f44336"])
        cb = ax.figure.colorbar(cs, ax=ax, ticks=[1, 2, 3])
        cb.set_label("level")
    elif data.count() >= 1:
        lo, hi = float(np.nanmin(grid)), float(np.nanmax(grid))
        cs = ax.contourf(X, Y, data, levels=12 if hi > lo else [lo - 1e-12, hi + 1e-12],
                         cmap="viridis")
        ax.figure.colorbar(cs, ax=ax)
    if level is not None and np.isfinite(lgrid).sum() >= 4 and np.nanmax(lgrid) > np.nanmin(lgrid):
        b = ax.contour(X, Y, np.ma.masked_invalid(lgrid), levels=[1.5, 2.5], colors="k",
                       linestyles=["--", "-"], linewidths=1.2)
        ax.clabel(b, fmt={1.5: "L1|L2", 2.5: "L2|L3"}, fontsize=7)
    ax.plot(X.ravel(), Y.ravel(), "k.", markersize=2)
    ax.set_xlabel(ax_x.column)
    ax.set_ylabel(ax_y.column)
