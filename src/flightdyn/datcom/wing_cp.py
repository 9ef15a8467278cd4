"""The wing's centre of pressure moving with alpha (DATCOM 4.1.4.3) and the alpha_CLmax it
is scaled by (DATCOM 4.1.3.4), as Digital DATCOM's CMALPH and WTLIFT evaluate them.

DATCOM 4.1.4.3 (the subsonic wing pitching moment beyond the linear range) puts the
wing's normal force at a centre of pressure that moves from the aerodynamic centre at
alpha = 0 towards its value at alpha_CLmax:

    x_cp/c_r = (x_ac/c_r) cos(alpha) + [(x_cp/c_r)_ref + Delta_3 + Delta_4] sin(alpha)
    (x_cp/c_r)_ref = [(x_cp/c_r)_1 + (x_cp/c_r)_2] / sin(alpha_CLmax) - (x_ac/c_r)/tan(alpha_CLmax)

so that x_cp = (x_cp)_1 + (x_cp)_2 at alpha_CLmax when the Delta terms vanish; with
(x_cp/c_r)_1 from figure 4.1.4.3-21A (section leading-edge parameter Delta y), (x_cp/c_r)_2
from figure 4.1.4.3-22A (A and (C3 + 1) A tan L_LE, C3 of figure 4.1.4.3-21B), Delta_3 from
figure 4.1.4.3-23A (tan alpha / tan alpha_CLmax and the stability index of figure
4.1.4.3-22B) and Delta_4 from figure 4.1.4.3-24B-1 (the same ratio and the aspect-ratio index
of figure 4.1.4.3-24A); C_m = C_N (x_ref - x_cp)/c (DATCOM 4.1.4.3; Digital DATCOM
cmalph.f statement 1210). Where tan alpha / tan alpha_CLmax is below the charts' 0.2
Digital extrapolates figures 23A and 24B-1 quadratically through their first three lines
(its TLINEX with the flag 2), and so does :func:`_chart_quadratic`.

alpha_CLmax by DATCOM 4.1.3.4's high-aspect-ratio method (Digital's WTLIFT):
C_Lmax = (C_Lmax/c_lmax) c_lmax + Delta C_Lmax (figures 4.1.3.4-21A, -22) and
alpha_CLmax = C_Lmax/C_L_alpha + alpha_0 + Delta alpha_CLmax (figure 4.1.3.4-21B).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from .charts import chart, lookup

__all__ = ["WingCentreOfPressure", "alpha_clmax", "centre_of_pressure"]


def _chart_quadratic(figure: str, x: float, other: float) -> tuple[float, list[str]]:
    """Chart value at (x, other), x on the chart's first axis; below (above) that axis the
    value is the quadratic through the first (last) three grid lines, as Digital DATCOM's
    TLINEX extrapolates with its flag 2; ``other`` is clamped (flag 0)."""
    g = chart(figure).grids[0]
    if g[0] <= x <= g[-1]:
        return lookup(figure, x, other)
    xs = g[:3] if x < g[0] else g[-3:]
    ys, warnings = [], []
    for xi in xs:
        v, w = lookup(figure, xi, other)
        ys.append(v)
        warnings += w
    y = 0.0
    for i in range(3):
        li = 1.0
        for j in range(3):
            if j != i:
                li *= (x - xs[j]) / (xs[i] - xs[j])
        y += li * ys[i]
    warnings.append(f"DATCOM figure {figure}: {x:.4g} is outside the chart ({g[0]:g} to "
                    f"{g[-1]:g}); extrapolated quadratically through its three end lines, as "
                    "Digital DATCOM does")
    return y, warnings


def alpha_clmax(sweep_le: float, M: float, cla_own: float, cl_max: float, delta_y: float,
                alpha0: float) -> tuple[float, list[str]]:
    """alpha_CLmax [rad] of a high-aspect-ratio wing by DATCOM 4.1.3.4 (as Digital DATCOM's
    WTLIFT): C_Lmax = (C_Lmax/c_lmax)(Delta y, L_LE) c_lmax + Delta C_Lmax(L_LE, Delta y, M)
    (figures 4.1.3.4-21A, -22) and alpha_CLmax = C_Lmax/C_L_alpha + alpha_0 + Delta
    alpha_CLmax(Delta y, L_LE) (figure 4.1.3.4-21B); ``cla_own`` the wing's lift slope on
    its own area [1/rad], ``cl_max`` the section's, ``delta_y`` in percent chord; the
    charts are for high aspect ratio (the caller checks it)."""
    L = math.degrees(sweep_le)
    ratio, w1 = lookup("4.1.3.4-21A", delta_y, L)
    dcl, w2 = lookup("4.1.3.4-22", L, delta_y, M)
    dal, w3 = lookup("4.1.3.4-21B", delta_y, L)
    CLmax = ratio * cl_max + dcl
    return CLmax / cla_own + alpha0 + math.radians(dal), w1 + w2 + w3


@dataclass(frozen=True)
class WingCentreOfPressure:
    """The wing's centre-of-pressure law of DATCOM 4.1.4.3 (see the module docstring):
    x_cp/c_r = ``xac`` cos(alpha) + (``xref`` + Delta_3 + Delta_4) sin(alpha)."""

    xac: float                  #: x_ac/c_r (alpha = 0)
    xref: float                 #: (x_cp/c_r)_ref
    alpha_clmax: float          #: [rad]
    stability_index: float      #: figure 4.1.4.3-22B
    aspect_ratio_index: float   #: figure 4.1.4.3-24A
    warnings: tuple[str, ...]

    def at(self, alpha: float) -> tuple[float, list[str]]:
        """x_cp/c_r at the wing's angle ``alpha`` [rad], |tan alpha| <= tan alpha_CLmax
        (figures 4.1.4.3-23A and -24B-1 at |tan alpha|/tan alpha_CLmax)."""
        r = abs(math.tan(alpha)) / math.tan(self.alpha_clmax)
        d3, w3 = _chart_quadratic("4.1.4.3-23A", r, self.stability_index)
        d4, w4 = _chart_quadratic("4.1.4.3-24B-1", r, self.aspect_ratio_index)
        x = self.xac * math.cos(alpha) + (self.xref + d3 + d4) * math.sin(alpha)
        return x, w3 + w4


def centre_of_pressure(A: float, taper: float, sweep_le: float, xac: float, delta_y: float,
                       alpha_max: float) -> WingCentreOfPressure:
    """The DATCOM 4.1.4.3 centre-of-pressure law of a straight-tapered wing (aspect ratio
    ``A``, ``taper``, leading-edge sweep [rad]) whose a.c. is ``xac`` root chords aft of the
    root leading edge, section Delta y ``delta_y``, alpha_CLmax ``alpha_max`` [rad]:
    (x_cp/c_r)_1 (figure 4.1.4.3-21A), C3 (-21B), (x_cp/c_r)_2 (-22A at A and (C3 + 1) A
    tan L_LE), the stability index (-22B at A tan L_LE and taper), the aspect-ratio index
    (-24A at A cos L_LE and taper)."""
    t = math.tan(sweep_le)
    x1, w1 = lookup("4.1.4.3-21A", delta_y)
    c3, w2 = lookup("4.1.4.3-21B", taper)
    x2, w3 = lookup("4.1.4.3-22A", A, (c3 + 1.0) * A * t)
    si, w4 = lookup("4.1.4.3-22B", A * t, taper)
    ari, w5 = lookup("4.1.4.3-24A", A * math.cos(sweep_le), taper)
    xref = (x1 + x2) / math.sin(alpha_max) - xac / math.tan(alpha_max)
    return WingCentreOfPressure(xac, xref, alpha_max, si, ari, tuple(w1 + w2 + w3 + w4 + w5))



def wing_cma_change(wing, S: float, a_S: float, xac: float, x_ref: float, c: float,
                    alpha: float, alpha0: float, M: float, delta_y: float, cl_max: float
                    ) -> tuple[float | None, str, list[str]]:
    """The change of a straight-tapered wing's C_m_alpha [1/rad] at the wing's angle
    ``alpha`` [rad] from its linear value a (x_ref - x_ac)/c, by DATCOM 4.1.4.3:
    d/d alpha [C_N (x_ref - x_cp(alpha))/c] - a (x_ref - x_ac)/c with C_N = a (alpha -
    alpha0) (``a_S`` the wing's lift slope on the reference area ``S``, per rad, at Mach
    ``M``; ``xac`` its a.c. in root chords aft of the root leading edge; ``x_ref`` the moment
    reference station and ``c`` the reference chord [m]; x_cp from the wing's apex), the
    local slope by a central difference of +-0.05 deg; alpha_CLmax by :func:`alpha_clmax`
    with the slope on the wing's own area.

    Returns (the change or None where the method does not apply, a phrase, warnings). Not
    applied (None): a wing of more than one panel; A cos L_LE < 2, where DATCOM 4.1.3.4's
    low-aspect-ratio branch (A < 3/((C1 + 1) cos L_LE)) may apply and alpha_CLmax is not
    estimated here (C1 of figure 4.1.3.4-24A up to 0.5 is assumed); A cos L_LE > 6, where
    Digital's CMALPH keeps the moment linear (its test A > 6/((C1 + 1) cos L_LE), taken with
    C1 = 0); |alpha| beyond alpha_CLmax (figures 4.1.4.3-23B and -24B-2 not tabulated)."""
    from .planform import _sweep
    if len(wing.panels) != 1:
        return None, "a wing of more than one panel: C_m_alpha kept linear", []
    A, lam, L = wing.aspect_ratio, wing.taper_ratio, _sweep(wing, 0.0)
    acos = A * math.cos(L)
    if not 2.0 <= acos <= 6.0:
        return None, (f"A cos L_LE = {acos:.3g} outside 2 to 6: C_m_alpha kept linear "
                      "(DATCOM 4.1.4.3 as Digital's CMALPH applies it)"), []
    am, warnings = alpha_clmax(L, M, a_S * S / wing.area, cl_max, delta_y, alpha0)
    if abs(alpha) >= am:
        return None, (f"alpha {math.degrees(alpha):.3g} deg beyond the wing's alpha_CLmax "
                      f"{math.degrees(am):.3g} deg: C_m_alpha kept linear"), warnings
    cp = centre_of_pressure(A, lam, L, xac, delta_y, am)
    warnings += list(cp.warnings)
    c_r = wing.panels[0].root_chord

    def cm(a: float) -> float:
        x, w = cp.at(a)
        warnings.extend(v for v in w if v not in warnings)
        return a_S * (a - alpha0) * (x_ref - wing.x_apex - x * c_r) / c

    h = math.radians(0.05)
    slope = (cm(alpha + h) - cm(alpha - h)) / (2.0 * h)
    linear = a_S * (x_ref - wing.x_apex - xac * c_r) / c
    how = (f"alpha_CLmax {math.degrees(am):.3g} deg (DATCOM 4.1.3.4), (x_cp/c_r)_ref "
           f"{cp.xref:.4f}, stability index {cp.stability_index:.3f}, aspect-ratio index "
           f"{cp.aspect_ratio_index:.3f} (DATCOM 4.1.4.3)")
    return slope - linear, how, warnings
