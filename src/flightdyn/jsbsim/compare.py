"""Two aircraft models side by side: their modes and their derivatives, and the
differences between the models that explain the differences between the numbers.

Made for the catalogue's NASA CR-2144 747 against JSBSim's bundled B747 (issue 18;
docs/jsbsim.md): both are 747 models, built from different data at different weights, so
every difference is reported as a difference of the models, never as an error of either.
Works on any two resolved targets (:class:`flightdyn.targets.Target`) with longitudinal
and lateral models; derivatives are compared in Cook's normalised body-axis form
(:func:`flightdyn.derivatives.convert.to_normalised`, Cook, 2nd ed., Table 2.1) when both
targets carry them.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..frozen import freeze_fields
from ..derivatives.convert import to_axes, to_normalised
from ..frames import Axes
from ..linear.modes import eigen_analysis

__all__ = ["Comparison", "compare"]

#: Mode characteristics compared, with their units.
_MODE_FIELDS = (("natural_frequency", "rad/s"), ("damping_ratio", "-"),
                ("time_constant", "s"))


@dataclass(frozen=True)
class Comparison:
    """``modes``: per axis and mode name, each target's characteristics; ``derivatives``:
    per name, each target's normalised body-axis value (None where one has none);
    ``differences``: the model differences (condition, weight, reference geometry, FCS,
    source of the derivatives) that the numbers inherit."""

    labels: tuple[str, str]
    modes: dict
    derivatives: dict
    differences: tuple[str, ...]
    facts: dict

    def __post_init__(self) -> None:
        freeze_fields(self, 'modes', 'derivatives', 'facts')  # read-only, all the way down

    def to_dict(self) -> dict:
        return {"targets": list(self.labels), "modes": self.modes,
                "derivatives": self.derivatives, "differences": list(self.differences),
                "facts": self.facts,
                "units": {"natural_frequency": "rad/s", "damping_ratio": "-",
                          "time_constant": "s", "derivatives": "Cook's normalised form, "
                          "body axes (1)", "weight": "N", "altitude": "m",
                          "airspeed": "m/s", "S": "m^2", "b": "m", "c": "m"}}


def _modes(tgt) -> dict:
    out = {}
    for axis in ("longitudinal", "lateral"):
        model = tgt.models.get(axis)
        if model is None:
            continue
        res = eigen_analysis(model)
        out[axis] = {m.name.value: {f: getattr(m, f) for f, _ in _MODE_FIELDS}
                     for m in res.modes if m.name.value != "unidentified"}
    return out


def _facts(tgt) -> dict:
    """Condition, weight, reference geometry and FCS of a target, SI."""
    lin = getattr(tgt, "linearization", None)
    if lin is not None:
        r, t = lin.reference, lin.trim
        return {"altitude": t.altitude, "airspeed": t.airspeed, "mach": t.mach,
                "weight": t.weight, "S": r["S"], "b": r["b"], "c": r["c"],
                "alpha": t.alpha, "fcs": lin.fcs, "source": f"JSBSim {lin.method}"}
    ac = tgt.aircraft
    if ac is None:
        return {}
    c, m, g = ac.condition, ac.mass, ac.geometry
    return {"altitude": c.altitude, "airspeed": c.airspeed, "mach": None,
            "weight": m.mass * c.gravity if m else None, "S": g.S if g else None,
            "b": g.b if g else None, "c": g.c if g else None, "alpha": c.alpha,
            "fcs": "none (bare airframe data)", "source": tgt.method}


def _normalised(tgt):
    lin = getattr(tgt, "linearization", None)
    if lin is not None:
        from .derivatives import recovered_derivatives
        return recovered_derivatives(lin)[1]
    ac = tgt.aircraft
    if ac is None or ac.geometry is None:
        return None
    d = ac.derivatives
    if d.axes is not Axes.BODY:
        d = to_axes(d, Axes.BODY, ac.condition, ac.mass)
    return to_normalised(d, ac.condition, ac.geometry, ac.mass)


def _differences(labels, fa: dict, fb: dict) -> list[str]:
    out = []
    for key, what, unit, scale in (("weight", "weight", "lbf", 4.4482216152605),
                                   ("altitude", "altitude", "ft", 0.3048),
                                   ("airspeed", "true airspeed", "m/s", 1.0),
                                   ("S", "reference wing area", "ft^2", 0.3048 ** 2),
                                   ("b", "reference span", "ft", 0.3048),
                                   ("c", "reference chord", "ft", 0.3048)):
        a, b = fa.get(key), fb.get(key)
        if a is None or b is None or abs(a - b) <= 1e-3 * max(abs(a), abs(b)):
            continue
        out.append(f"{what}: {labels[0]} {a / scale:.6g} {unit}, {labels[1]} {b / scale:.6g} "
                   f"{unit} ({100 * (b - a) / a:+.1f} %)")
    for key, what in (("fcs", "flight control system"), ("source", "model source")):
        if fa.get(key) != fb.get(key):
            out.append(f"{what}: {labels[0]} {fa.get(key)}; {labels[1]} {fb.get(key)}")
    return out


def compare(a, b) -> Comparison:
    """Compare two resolved targets (``flightdyn.targets.load_target`` results)."""
    labels = (a.label, b.label)
    ma, mb = _modes(a), _modes(b)
    modes = {}
    for axis in sorted(set(ma) | set(mb)):
        names = list(dict.fromkeys(list(ma.get(axis, {})) + list(mb.get(axis, {}))))
        modes[axis] = {n: {labels[0]: ma.get(axis, {}).get(n), labels[1]: mb.get(axis, {}).get(n)}
                       for n in names}
    da, db = _normalised(a), _normalised(b)
    derivs = {}
    for part in ("longitudinal", "lateral"):
        ra = getattr(da, part, None) if da is not None else None
        rb = getattr(db, part, None) if db is not None else None
        names = type(ra or rb).field_names() if (ra or rb) is not None else ()
        for n in names:
            va = getattr(ra, n) if ra is not None else None
            vb = getattr(rb, n) if rb is not None else None
            if va or vb:
                derivs[n] = {labels[0]: va, labels[1]: vb}
    fa, fb = _facts(a), _facts(b)
    diffs = _differences(labels, fa, fb)
    for t in (a, b):
        if getattr(t, "linearization", None) is not None:
            diffs.append(f"derivatives of {t.label} are concise (recovered from a static "
                         "linearisation: w-dot effects folded into the q and w terms, w-dot "
                         "derivatives 0)")
    diffs.append("the numbers differ because the models differ (data sources, weight, "
                 "reference geometry, FCS): neither is the other's error")
    return Comparison(labels, modes, derivs, tuple(diffs), {labels[0]: fa, labels[1]: fb})
