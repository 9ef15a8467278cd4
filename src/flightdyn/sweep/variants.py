"""The nonlinear model of one sweep point: the target's 6-DOF model, re-estimated for a
geometry edit (``--set``), then changed in mass, cg position and perturbed coefficients.

- **Geometry edits** (``--set wing.span=11m``): the field's value is replaced in the
  geometry file's text (the line ``span = ...`` of its ``[wing]`` table, so every error
  still names the file, line and field) and the derivatives are estimated again by the
  chosen method (DATCOM or first principles).
- **Mass**: the rigid body's mass, with the inertia tensor scaled by the same ratio (the
  radii of gyration kept; the data sets give one inertia per condition, so this is the
  assumption, stated in the sweep's notes).
- **cg** (fraction of the MAC, ``h``): the aerodynamic loads of the data set act at its
  reference cg ``h_ref``; about a cg moved aft by ``d = (h - h_ref) c`` the moment is
  ``M' = M + r x F`` with ``r = (d, 0, 0)`` from the new cg to the old (body axes x
  forward): ``M_y' = M_y - d F_z``, ``M_z' = M_z + d F_y`` -- the moment-transfer rule
  of Etkin & Reid, *Dynamics of Flight*, 3rd ed., section 2.3 (``C_m = C_m_ac + C_L
  (h - h_ac)`` in coefficient form). The thrust line's point moves with it
  (``x_T' = x_T + d``). The inertia about the new cg is not changed.
- **Monte Carlo**: each perturbed coefficient of the
  :class:`~flightdyn.eom.aero.CoefficientAeroModel` is multiplied by ``1 + s z`` with
  ``s`` its relative standard deviation and ``z`` standard normal, drawn from
  ``numpy.random.default_rng([seed, sample])``: sample k is the same aircraft at every
  point of the grid, whatever the chunking or the worker.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, fields, replace
from functools import lru_cache
from pathlib import Path

import numpy as np

from ..errors import InputError

__all__ = ["ShiftedAero", "PERTURBABLE", "base_model", "point_model", "set_field_text",
           "settable_fields"]


def _perturbable() -> tuple[str, ...]:
    from ..eom.aero import CoefficientAeroModel
    skip = {"S", "b", "c", "V0", "alpha0", "polar_K", "notes"}
    return tuple(f.name for f in fields(CoefficientAeroModel) if f.name not in skip)


#: The coefficients ``--perturb`` accepts (those of CoefficientAeroModel, per rad).
PERTURBABLE = _perturbable()


@dataclass(frozen=True)
class ShiftedAero:
    """An aerodynamic model whose moments are referred to a cg ``dx`` [m] aft of the one
    of ``base`` (module docstring: M' = M + r x F, r = (dx, 0, 0))."""

    base: object
    dx: float

    def loads(self, x, controls, rho):
        from ..eom.aero import AeroLoads
        a = self.base.loads(x, controls, rho)
        F, M = a.force, np.array(a.moment, dtype=float, copy=True)
        M[1] = M[1] - self.dx * F[2]
        M[2] = M[2] + self.dx * F[1]
        K = a.accel_matrix
        if K is not None:
            K = np.array(K, dtype=float, copy=True)
            if K.ndim == 2:
                K[4] = K[4] - self.dx * K[2]
                K[5] = K[5] + self.dx * K[1]
            else:
                K[:, 4] = K[:, 4] - self.dx * K[:, 2]
                K[:, 5] = K[:, 5] + self.dx * K[:, 1]
        return AeroLoads(F, M, K)


# --- geometry edits -------------------------------------------------------------------------

def _geometry_text(target: str) -> tuple[str, str, str]:
    """(text, file name, default name) of a geometry file or a shipped geometry."""
    p = Path(target)
    if p.suffix.lower() == ".toml" or p.is_file():
        from ..io.aircraft_file import read_text
        text, p = read_text(p)
        return text, str(p), p.stem
    from ..io.geometry_file import _catalog_dir, catalog_geometry_names
    key = target.lower()
    if key not in catalog_geometry_names():
        raise InputError(f"'{target}' is not a geometry file or a shipped geometry "
                         f"({', '.join(catalog_geometry_names())}); --set edits a geometry",
                         field="--set")
    return _catalog_dir().joinpath(f"{key}.toml").read_text(encoding="utf-8"), key, key


def _field_line(text: str, field: str) -> tuple[int, int] | None:
    """(start, end) offsets of the value of ``table.key = value`` in a TOML text, or None."""
    table, key = field.split(".", 1)
    section = None
    pos = 0
    for line in text.splitlines(keepends=True):
        head = re.match(r"\s*\[([^\[\]]+)\]\s*(#.*)?$", line)
        if head:
            section = head.group(1).strip()
        elif section == table:
            m = re.match(r"(\s*" + re.escape(key) + r"\s*=\s*)(\"[^\"]*\"|'[^']*'|[-+0-9.eE]+)",
                         line)
            if m:
                return pos + m.end(1), pos + m.end(2)
        pos += len(line)
    return None


def settable_fields(text: str) -> tuple[str, ...]:
    """The scalar fields of a geometry file's tables that ``--set`` may change."""
    out, section = [], None
    for line in text.splitlines():
        head = re.match(r"\s*\[([^\[\]]+)\]\s*(#.*)?$", line)
        if head:
            section = head.group(1).strip()
            continue
        m = re.match(r"\s*([A-Za-z_][A-Za-z0-9_]*)\s*=\s*(\"[-+0-9.]|[-+0-9.])", line)
        if m and section and "." not in section and section not in ("sources",):
            out.append(f"{section}.{m.group(1)}")
    return tuple(out)


def set_field_text(text: str, field: str, value: float, unit: str) -> str:
    """``text`` with the value of ``field`` replaced by ``'VALUE UNIT'`` (SI)."""
    span = _field_line(text, field)
    if span is None:
        raise InputError(f"unknown field '{field}'; valid (the scalar fields of this file): "
                         f"{', '.join(settable_fields(text))}", field="--set")
    shown = repr(float(value)) + ("" if unit in ("-", "") else f" {unit}")
    return text[:span[0]] + f'"{shown}"' + text[span[1]:]


# --- the models -----------------------------------------------------------------------------

def base_model(target: str, derivatives: str | None, sets: tuple = ()):
    """(NonlinearAircraft, reference cg h or None, notes) of ``target``; ``sets`` are
    ((field, SI value, SI unit), ...) geometry edits. Cached per process, a file's by its
    modification time and size too (an edited file is read again)."""
    p = Path(target)
    try:
        st = p.stat() if p.is_file() else None
    except OSError:
        st = None
    stamp = (st.st_mtime_ns, st.st_size) if st is not None else None
    return _base_model(target, stamp, derivatives, sets)


@lru_cache(maxsize=32)
def _base_model(target: str, stamp, derivatives: str | None, sets: tuple):
    from ..eom.model import NonlinearAircraft
    if sets:
        from ..io.estimate_file import loads_estimate
        text, file, name = _geometry_text(target)
        for field, value, unit in sets:
            text = set_field_text(text, field, value, unit)
        est = loads_estimate(text, file=file, default_name=name,
                             method=derivatives or "first-principles")
        ac, h = est.aircraft, getattr(est, "h", None)
    else:
        from ..targets import load_target
        tgt = load_target(target, method=derivatives)
        if tgt.aircraft is None:
            raise InputError(f"{target}: a sweep needs an aircraft (a catalogue name, an "
                             "aircraft file or a geometry), not a matrix model", field="target")
        ac = tgt.aircraft
        h = getattr(tgt.estimate, "h", None) if tgt.estimate is not None else None
    model = NonlinearAircraft.from_aircraft(ac)
    return model, h, tuple(model.reference.get("notes", ()))


def point_model(base, *, mass: float | None = None, cg: float | None = None,
                cg_ref: float | None = None, perturb: tuple = (), seed: int = 0,
                sample: int | None = None):
    """``base`` (a NonlinearAircraft) with the point's mass [kg], cg [fraction of MAC,
    measured from ``cg_ref``] and Monte Carlo sample. Returns (model, factors) with the
    factor of each perturbed coefficient."""
    model = base
    factors: dict[str, float] = {}
    if perturb and sample is not None:
        z = np.random.default_rng([int(seed), int(sample)]).standard_normal(len(perturb))
        factors = {name: 1.0 + sd * float(zi) for (name, sd), zi in zip(perturb, z)}
        aero = replace(model.aero, **{n: getattr(model.aero, n) * f for n, f in factors.items()})
        model = replace(model, aero=aero)
    if mass is not None:
        from ..eom.rigid_body import RigidBody
        r = mass / model.body.mass
        model = replace(model, body=RigidBody(mass, model.body.inertia * r, model.body.g))
    if cg is not None:
        if cg_ref is None:
            raise InputError("a cg axis needs the cg position the derivatives refer to, and this "
                             "target states none: give --cg-ref (fraction of the MAC)",
                             field="--cg")
        dx = (cg - cg_ref) * model.aero.c
        if dx != 0.0:
            model = replace(model, aero=ShiftedAero(model.aero, dx),
                            thrust=replace(model.thrust, x_offset=model.thrust.x_offset + dx))
    return model, factors


def static_margin(model) -> float:
    """Controls-fixed static margin about the cg, K_n = h_n - h = -C_m_alpha / C_L_alpha
    (Etkin & Reid, *Dynamics of Flight*, 3rd ed., section 2.3; course section 1.3), of the
    point's coefficient model (C_m_alpha about the moved cg: C_m_alpha + C_L_alpha d/c)."""
    aero, d = model.aero, 0.0
    if isinstance(aero, ShiftedAero):
        aero, d = aero.base, aero.dx
    if not getattr(aero, "CL_alpha", 0.0):
        return math.nan
    return -(aero.Cm_alpha + aero.CL_alpha * d / aero.c) / aero.CL_alpha
