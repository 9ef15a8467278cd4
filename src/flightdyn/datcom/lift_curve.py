"""The wing-alone lift curve C_L(alpha) of DATCOM 4.1.3.3 for two-panel planforms as Digital
DATCOM evaluates it, and the C_L_alpha it prints from it (``aero.datcom_variant =
"digital"``, decks; :func:`two_panel_lift_curve`).

What Digital DATCOM does (read from its source, the public-domain Digital DATCOM, one
subroutine per file in arktools/aircraft-datcom: WTLIFT, LIFTCF, TBFUNX, M31O37; facts, not
code):

* the wing's linear slope is DATCOM 4.1.3.2's Helmbold form of the whole wing (its overall
  aspect ratio, the half-chord sweep whose cosine is the panels' area-weighted mean,
  :func:`~flightdyn.datcom.wing_sideslip.equivalent_sweep`); a cranked wing's (TYPE 3) is
  multiplied by the ratio of figure 4.1.3.2-52 at beta A (WTLIFT);
* the lift at each ALSCHD angle (the wing's angle alpha + i_w; no zero-lift angle) is, for a
  double delta (TYPE 2), C_L = Y a CON with Y from figure 4.1.3.3-56 (solid curve) at |alpha|
  and beta tan(Lambda_LE,i) (sign of alpha) and CON = b_i/((b_w/2) A_i), b_i the inboard
  panel's semispan and A_i its aspect ratio, a the linear slope per rad; for a cranked wing
  the linear a alpha up to the break angle of figure 4.1.3.3-57 (at cot Lambda_LE,i), above
  it a alpha_b + a CON [Y(alpha) - Y(alpha_b)] (LIFTCF);
* the printed C_L_alpha at each angle is the slope, at that angle, of the parabola through
  the lift at it and at the schedule's neighbouring angles (TBFUNX's derivative, called by
  M31O37): so where the curve bends between two schedule angles, the printed slope at the
  lower one is already above the linear slope (ex2's cranked wing at alpha 4 deg: 0.03339
  against 0.02983 per deg).

flightdyn takes the curve at the given C_L: the wing angle where C_L(alpha) = C_L, and the
slope there interpolated linearly between Digital's slopes at the schedule angles (at a
schedule angle, Digital's own). Checked against Digital's print of sample problem 2's cranked
and double-delta wings (tests/test_datcom_reference.py, tests/test_datcom_lift_curve.py).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..estimation import lift
from ..geometry import LiftingSurface
from .charts import lookup

__all__ = ["LiftCurve", "schedule_slopes", "two_panel_lift_curve"]

DEG = math.pi / 180.0


@dataclass(frozen=True)
class LiftCurve:
    """A wing's lift curve at the schedule's angles and the slopes Digital DATCOM prints.

    alphas : the wing's angles alpha + i_w [rad], ascending; CL : the lift on S at them;
    slopes : dC_L/dalpha [per rad] at them (:func:`schedule_slopes`); linear : the linear
    slope [per rad]; source : provenance; warnings : chart warnings."""

    alphas: tuple[float, ...]
    CL: tuple[float, ...]
    slopes: tuple[float, ...]
    linear: float
    source: str
    warnings: tuple[str, ...]

    def slope_at_lift(self, CL: float) -> tuple[float, float]:
        """(wing angle [rad], slope [per rad]) at the lift ``CL``: the angle by linear
        interpolation of the lift table (the curve is linear between chart points; outside
        the table, the end slopes), the slope interpolated linearly between the schedule's."""
        a, c = np.asarray(self.alphas), np.asarray(self.CL)
        if CL <= c[0]:
            alpha = a[0] + (CL - c[0]) / (self.slopes[0] or self.linear)
        elif CL >= c[-1]:
            alpha = a[-1] + (CL - c[-1]) / (self.slopes[-1] or self.linear)
        else:
            alpha = float(np.interp(CL, c, a))
        return float(alpha), float(np.interp(alpha, a, np.asarray(self.slopes)))


def schedule_slopes(alphas, values) -> tuple[float, ...]:
    """The slope at each abscissa as Digital DATCOM's TBFUNX gives it: the derivative, at the
    point, of the parabola through it and its two neighbours (the first and the last point
    take the first and the last three points)."""
    x, y = [float(v) for v in alphas], [float(v) for v in values]
    n = len(x)
    if n < 3:
        s = (y[-1] - y[0]) / (x[-1] - x[0]) if n == 2 else 0.0
        return tuple(s for _ in x)
    out = []
    for k in range(n):
        j = min(max(k, 1), n - 2)
        x0, x1, x2 = x[j - 1], x[j], x[j + 1]
        y0, y1, y2 = y[j - 1], y[j], y[j + 1]
        t = x[k]
        out.append(y0 * (2 * t - x1 - x2) / ((x0 - x1) * (x0 - x2))
                   + y1 * (2 * t - x0 - x2) / ((x1 - x0) * (x1 - x2))
                   + y2 * (2 * t - x0 - x1) / ((x2 - x0) * (x2 - x1)))
    return tuple(out)


def two_panel_lift_curve(w: LiftingSurface, planform_type: int, S: float, M: float,
                         section_lift_slope: float, wing_alphas) -> LiftCurve:
    """The lift curve of a two-panel wing alone (TYPE 2 double delta, 3 cranked) at the wing
    angles ``wing_alphas`` [rad] (the deck's ALSCHD + i_w), DATCOM 4.1.3.2 and 4.1.3.3
    (figures 4.1.3.2-52, 4.1.3.3-56 solid curve, 4.1.3.3-57) as Digital DATCOM's WTLIFT and
    LIFTCF evaluate them (module docstring). ``S`` the reference area [m^2], ``M`` the Mach
    number (below 0.7: the figure's dashed curves for M >= 0.7 are not digitised; the caller
    checks), ``section_lift_slope`` the incompressible section slope [per rad]."""
    from .wing_sideslip import equivalent_sweep
    if planform_type not in (2, 3) or len(w.panels) != 2:
        raise ValueError("two_panel_lift_curve takes a TYPE 2 or 3 planform of two panels")
    warnings: list[str] = []
    beta = math.sqrt(1.0 - M * M)
    A = w.aspect_ratio
    a = lift.lift_curve_slope(A, equivalent_sweep(w, 0.5), M, section_lift_slope) * w.area / S
    how = (f"Helmbold (DATCOM 4.1.3.2) of the whole wing, A = {A:.3f}, area-weighted "
           f"half-chord sweep, {a * DEG:.5f} per deg")
    if planform_type == 3:
        r, wr = lookup("4.1.3.2-52", beta * A)
        warnings += wr
        a *= r
        how += f", times {r:.4f} of figure 4.1.3.2-52 (cranked, beta A = {beta * A:.3f})"
    inner = w.panels[0]
    b_i, b_w2 = inner.span, w.semispan
    A_i = 4.0 * b_i ** 2 / (2.0 * inner.area)
    con = b_i / (b_w2 * A_i)
    btan = beta * math.tan(inner.sweep_le)

    def fig56(alpha_deg: float) -> float:
        v, wv = lookup("4.1.3.3-56", abs(alpha_deg), btan)
        warnings.extend(x for x in wv if x not in warnings)
        return math.copysign(v, alpha_deg)

    if planform_type == 2:
        def cl(al: float) -> float:
            return fig56(math.degrees(al)) * a * con
        how += (f"; double delta: C_L = Y a b_i/((b_w/2) A_i) with Y of figure 4.1.3.3-56 "
                f"(solid) at beta tan(Lambda_LE,i) = {btan:.3f}, b_i/((b_w/2) A_i) = "
                f"{con:.4f}")
    else:
        a_b, wb = lookup("4.1.3.3-57", 1.0 / math.tan(inner.sweep_le))
        warnings += wb
        y_b = fig56(a_b)

        def cl(al: float) -> float:
            d = math.degrees(al)
            if d <= a_b:
                return a * al
            return a * a_b * DEG + a * con * (fig56(d) - y_b)
        how += (f"; cranked: linear to the break {a_b:.3g} deg of figure 4.1.3.3-57, above it "
                f"a alpha_b + a b_i/((b_w/2) A_i) [Y(alpha) - Y(alpha_b)], Y of figure "
                f"4.1.3.3-56 (solid) at beta tan(Lambda_LE,i) = {btan:.3f}, b_i/((b_w/2) A_i) "
                f"= {con:.4f}")
    al = []
    for x in sorted(float(x) for x in wing_alphas if abs(x) <= 20.0 * DEG + 1e-9):
        if not al or x - al[-1] > 1e-6:       # a repeated angle once (TBFUNX warns on it)
            al.append(x)
    if len(al) < len(wing_alphas):
        warnings.append("wing lift curve: the schedule's angles beyond figure 4.1.3.3-56's "
                        "20 deg are left out")
    if len(al) < 3:
        raise ValueError("two_panel_lift_curve needs three schedule angles within 20 deg")
    CL = [cl(x) for x in al]
    src = ("wing alone, lift curve of DATCOM 4.1.3.3 as Digital DATCOM's WTLIFT/LIFTCF: "
           + how + "; the slope as Digital prints it, the parabola through the schedule's "
           "neighbouring angles (TBFUNX), interpolated at the trim lift; datcom_variant "
           "'digital'")
    return LiftCurve(tuple(al), tuple(CL), schedule_slopes(al, CL), a, src, tuple(warnings))
