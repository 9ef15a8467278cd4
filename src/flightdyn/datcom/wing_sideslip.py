"""The wing-alone sideslip derivatives C_Y_beta and C_n_beta of DATCOM 5.1.1.1 and 5.1.3.1 as
Digital DATCOM's SUBLAT evaluates them (``aero.datcom_variant = "digital"``, the default for
decks; :mod:`flightdyn.datcom.lateral` keeps the course's low-speed forms for ``"course"``).

What SUBLAT does differently from the low-speed forms (read from its source, the public-domain
Digital DATCOM, one subroutine per file in arktools/aircraft-datcom; facts, not code):

* both terms carry DATCOM's compressibility factors, with B = sqrt(1 - M^2 cos^2 L_c/4):
  (A + 4 cos L)/(A B + 4 cos L) on C_Y_beta/C_L (5.1.1.1) and on C_n_beta/C_L^2 also
  ((A B)^2 + 4 A B cos L - 8 cos^2 L)/(A^2 + 4 A cos L - 8 cos^2 L) (5.1.3.1);
* C_Y_beta is C_L^2 times the chart form with C_L the wing's lift coefficient on the
  reference area (no conversion to the wing's own area);
* C_n_beta is C_L^2 times the chart form on the wing's exposed area and theoretical span,
  (2 SSPN) S_ref/(b_ref S_e), and its x-bar/c is the wing-alone C_m/C_N (about the cg)
  divided once more by CBARR in the deck's length unit (DATCOM's x-bar is positive for the
  a.c. aft of the cg; C_m/C_N has the opposite sign);
* a two-panel planform (TYPE 2 double delta, TYPE 3 cranked) enters C_Y_beta and C_n_beta
  with its overall aspect ratio and the sweep whose cosine is the panels' area-weighted
  mean (:func:`equivalent_sweep`), and C_l_beta (DATCOM 5.1.2.1) panel by panel
  (:func:`two_panel_dihedral_effect`).

Checked against Digital's print of sample problem 2 (the 55 deg swept, cambered, exposed
wing of case 1 and the cranked and double-delta wings of cases 2 and 3) and problem 3's
wing alone (tests/test_datcom_reference.py).
"""

from __future__ import annotations

import math

from dataclasses import dataclass

from ..estimation import lift
from ..geometry import LiftingSurface, Panel
from ._context import DEG, DatcomContext
from .charts import lookup
from .planform import _dihedral, wing_aerodynamic_centre


def equivalent_sweep(w: LiftingSurface, frac: float) -> float:
    """Sweep [rad] of the chord line at ``frac`` as Digital DATCOM's planform routine WTGEOM
    gives it for the whole surface: a single panel's own sweep; for two panels the angle
    whose cosine is the panels' area-weighted mean cosine (DATCOM 5.1.1.1, 5.1.3.1 take it
    for a non-straight-tapered wing, as SUBLAT does)."""
    if len(w.panels) == 1:
        return w.panels[0].sweep(frac)
    cos = (sum(p.area * math.cos(p.sweep(frac)) for p in w.panels)
           / sum(p.area for p in w.panels))
    return math.acos(min(1.0, cos))


def wing_alone_lift(ctx: DatcomContext) -> float:
    """Digital DATCOM's wing-alone lift coefficient on S at the trim alpha: the wing-alone
    lift slope (with the DATCOM wing-body, the exposed panel's C_L_alpha,e S_e/S, Digital's
    DYN(45)) times the wing's angle from zero lift; a two-panel wing alone on Digital's lift
    curve (:mod:`flightdyn.datcom.lift_curve`) its lift there."""
    w, lf = ctx.w, ctx.lift
    if lf.curve_lift is not None:
        return lf.curve_lift
    a_wing = lf.wb["a_e"] if lf.wb is not None else lf.a_w        # per rad, on S
    return a_wing * (ctx.trim.alpha_e + w.incidence - ctx.aero.alpha_zero_lift)


def _factors(ctx: DatcomContext) -> tuple[float, float, float, float]:
    """(A, L, cos L, B) of SUBLAT: the overall aspect ratio, the equivalent quarter-chord
    sweep, its cosine and B = sqrt(1 - M^2 cos^2 L)."""
    L = equivalent_sweep(ctx.w, 0.25)
    cosl = math.cos(L)
    return ctx.A, L, cosl, math.sqrt(1.0 - (ctx.M * cosl) ** 2)


def wing_side_force(ctx: DatcomContext, CL_w: float) -> tuple[float, str]:
    """Wing C_Y_beta [per rad] at the wing's lift coefficient ``CL_w`` on S (DATCOM 5.1.1.1
    as SUBLAT): C_L^2 6 tan L sin L/(pi A (A + 4 cos L)) (A + 4 cos L)/(A B + 4 cos L) -
    0.0001 |Gamma[deg]| per deg. Returns (value, source text)."""
    A, L, cosl, B = _factors(ctx)
    form = 6.0 * math.tan(L) * math.sin(L) / (math.pi * A * (A + 4.0 * cosl))
    comp = (A + 4.0 * cosl) / (A * B + 4.0 * cosl)
    gam = abs(math.degrees(_dihedral(ctx.w)))
    val = comp * form * CL_w ** 2 - 0.0001 * gam / DEG
    return val, (f"wing C_L^2 6 tan L sin L/(pi A (A + 4 cos L)) (A + 4 cos L)/(A B + 4 cos L) "
                 f"- 0.0001 |Gamma[deg]| per deg (DATCOM 5.1.1.1 as Digital DATCOM SUBLAT: "
                 f"C_L = {CL_w:.4g} on S, L = {math.degrees(L):.2f} deg the root-to-tip "
                 f"quarter-chord sweep, A = {A:.3f}, compressibility factor {comp:.4f}; "
                 "datcom_variant 'digital')")


def wing_yawing_moment(ctx: DatcomContext, CL_w: float) -> tuple[float, str]:
    """Wing C_n_beta [per rad] at the wing's lift coefficient ``CL_w`` on S (DATCOM 5.1.3.1
    as SUBLAT, module docstring): C_L^2 [1/(4 pi A) - tan L/(pi A (A + 4 cos L)) (cos L -
    A/2 - A^2/(8 cos L) + 6 x sin L/A)] times the two compressibility factors, on the
    exposed area and the theoretical span; x = (C_m/C_N)/CBARR as SUBLAT takes it, C_m/C_N =
    C_m0/C_L + (x_cg - x_ac)/c with the wing's MAC quarter chord and ``ctx.wing_cm0``;
    ``ctx.deck_chord`` is CBARR in the deck's length unit (without it, CBARR = 1). Returns
    (value, source text)."""
    w, g = ctx.w, ctx.geometry
    A, L, cosl, B = _factors(ctx)
    ref_c = g.reference_geometry().c
    x_ac, ac_how = w.x_ac, "the MAC quarter chord"
    if len(w.panels) == 2:
        x_ac, _ = two_panel_ac(ctx)
        ac_how = "the two panels' a.c. (DATCOM 4.1.4.3 as CMALPH)"
    cm_cn = (ctx.wing_cm0 / CL_w if CL_w else 0.0) + (ctx.x_cg - x_ac) / ref_c
    x = cm_cn / (ctx.deck_chord or 1.0)
    tl, sl = abs(math.tan(L)), abs(math.sin(L))
    form = (1.0 / (4.0 * math.pi * A) - tl / (math.pi * A * (A + 4.0 * cosl))
            * (cosl - A / 2.0 - A * A / (8.0 * cosl) + 6.0 * x * sl / A))
    comp = ((A + 4.0 * cosl) / (A * B + 4.0 * cosl)
            * ((A * B) ** 2 + 4.0 * A * B * cosl - 8.0 * cosl ** 2)
            / (A * A + 4.0 * A * cosl - 8.0 * cosl ** 2))
    wb = ctx.lift.wb if ctx.lift is not None else None
    S_e = wb["exposed"].area if wb else w.area
    val = comp * form * CL_w ** 2 * w.span * ctx.S / (ctx.b * S_e)
    return val, ("wing C_L^2 [1/(4 pi A) - tan L/(pi A (A + 4 cos L)) (cos L - A/2 - A^2/(8 "
                 "cos L) + 6 x sin L/A)] with DATCOM's compressibility factors (DATCOM 5.1.3.1 "
                 f"as Digital DATCOM SUBLAT: C_L = {CL_w:.4g} on S, on the exposed area "
                 f"{S_e:.4g} m^2 and the span, L = {math.degrees(L):.2f} deg, factor "
                 f"{comp:.4f}, x = (C_m/C_N)/CBARR = {x:.4f} as SUBLAT takes it, a.c. at {ac_how}; "
                 "datcom_variant 'digital')")


def _panel_chart(A: float, lam: float, L_c2: float, M: float) -> tuple[float, list[str]]:
    """(C_l_beta/C_L) [per deg] of one panel: figures 5.1.2.1-27 x -28A + -28B at its aspect
    ratio, taper and half-chord sweep, or -2/(3 A) per rad below A = 1 (as SUBLAT)."""
    if A < 1.0:
        return -2.0 / (3.0 * A) * DEG, []
    kml, w1 = lookup("5.1.2.1-28A", A / math.cos(L_c2), M * math.cos(L_c2))
    swp, w2 = lookup("5.1.2.1-27", lam, A, abs(math.degrees(L_c2)))
    swp *= math.copysign(1.0, L_c2) if L_c2 != 0 else 1.0
    cla_, w3 = lookup("5.1.2.1-28B", lam, A)
    return swp * kml + cla_, w1 + w2 + w3


@dataclass(frozen=True)
class TwoPanels:
    """Digital DATCOM's panels of a two-panel wing (WTGEOM, WTLIFT; DATCOM 4.1.3.4): the
    inboard panel and the outboard panel extended inboard over half the inboard span, as
    surfaces, their areas S_i, S_e (both halves), aspect ratios 4 b^2/S and lift slopes
    a_i, a_o [per rad, on their own areas] by DATCOM 4.1.3.2's Helmbold form at each
    panel's half-chord sweep."""

    inboard: LiftingSurface
    outboard: LiftingSurface
    S_i: float
    A_i: float
    a_i: float
    S_e: float
    A_e: float
    a_o: float


def two_panels(ctx: DatcomContext) -> TwoPanels:
    """The two panels of the (two-panel) wing, :class:`TwoPanels`."""
    w, M, cla = ctx.w, ctx.M, ctx.aero.section_lift_slope
    pi_, po = w.panels[0], w.panels[1]
    b_i, b_o = pi_.span, po.span
    S_i = 2.0 * pi_.area                                  # both halves
    A_i = 4.0 * b_i ** 2 / S_i
    a_i = lift.lift_curve_slope(A_i, pi_.sweep(0.5), M, cla)
    b_e = 0.5 * b_i + b_o                                 # outboard panel extended inboard
    c_e = po.tip_chord + b_e * (po.root_chord - po.tip_chord) / b_o
    S_e = (c_e + po.tip_chord) * b_e
    A_e = 4.0 * b_e ** 2 / S_e
    a_o = lift.lift_curve_slope(A_e, po.sweep(0.5), M, cla)
    x_e = (w.x_apex + b_i * math.tan(pi_.sweep_le) - 0.5 * b_i * math.tan(po.sweep_le))
    inner = LiftingSurface((Panel(b_i, pi_.root_chord, pi_.tip_chord, pi_.sweep_le),),
                           w.x_apex, w.z_apex, w.incidence, False, True, "wing")
    outer = LiftingSurface((Panel(b_e, c_e, po.tip_chord, po.sweep_le),), x_e, w.z_apex,
                           w.incidence, False, True, "wing")
    return TwoPanels(inner, outer, S_i, A_i, a_i, S_e, A_e, a_o)


def two_panel_ac(ctx: DatcomContext) -> tuple[float, list[str]]:
    """The aerodynamic centre [station, m] of a two-panel wing, DATCOM 4.1.4.3 as Digital
    DATCOM's CMALPH evaluates it: each panel's a.c. from figures 4.1.4.2-26A/B
    (:func:`~flightdyn.datcom.planform.wing_aerodynamic_centre`) weighted by its lift,
    x_ac = (a_i S_i x_i + a_o S_e x_o)/(a_i S_i + a_o S_e), with the panels of
    :func:`two_panels`. Returns (x_ac, warnings)."""
    tp = two_panels(ctx)
    x_i, _, wi = wing_aerodynamic_centre(tp.inboard, ctx.M, "inboard panel")
    x_o, _, wo = wing_aerodynamic_centre(tp.outboard, ctx.M, "outboard panel")
    li, lo = tp.a_i * tp.S_i, tp.a_o * tp.S_e
    return (li * x_i + lo * x_o) / (li + lo), wi + wo


def two_panel_dihedral_effect(ctx: DatcomContext, CL: float) -> tuple[float, str, list[str]]:
    """Wing C_l_beta [per rad] of a two-panel planform without a body at the lift ``CL`` on
    S, DATCOM 5.1.2.1 panel by panel with the panels' lift of DATCOM 4.1.3.4, as Digital
    DATCOM's SUBLAT, WTGEOM and WTLIFT evaluate it::

        C_l_beta = C_L [a_i (S_i/S) f_i (b_i/b_w) + a_o (S_o'/S) f_o]
                   / [a_i S_i/S + a_o S_o'/S] (b_w/b)

    the inboard panel (span b_i of the semispan b_w/2, area S_i) with the chart value f_i at
    its theoretical aspect ratio 4 b_i^2/S_i,th, taper and half-chord sweep, its lift slope
    a_i (DATCOM 4.1.3.2's Helmbold form) at its own aspect ratio; the outboard panel
    extended inboard over half the inboard span (area S_o', aspect ratio 4 b_o'^2/S_o',
    taper c_t/c_o') for f_o and a_o, at the outboard panel's half-chord sweep; f from figures
    5.1.2.1-27, -28A and -28B (-2/(3 A) below A = 1). Returns (value, source, warnings)."""
    w, S, M = ctx.w, ctx.S, ctx.M
    tp = two_panels(ctx)
    pi_, po = w.panels[0], w.panels[1]
    b_i, b_o, S_i, A_i, a_i = pi_.span, po.span, tp.S_i, tp.A_i, tp.a_i
    S_e, A_e, a_o, c_e = tp.S_e, tp.A_e, tp.a_o, tp.outboard.panels[0].root_chord
    L_i, L_o = pi_.sweep(0.5), po.sweep(0.5)
    f_i, wi = _panel_chart(A_i, pi_.tip_chord / pi_.root_chord, L_i, M)
    f_o, wo = _panel_chart(A_e, po.tip_chord / c_e, L_o, M)
    span = b_i + b_o
    num = a_i * S_i / S * f_i * b_i / span + a_o * S_e / S * f_o
    den = a_i * S_i / S + a_o * S_e / S
    val = CL * num / den * w.span / ctx.b / DEG
    return val, ("wing DATCOM 5.1.2.1 panel by panel with the panels' lift of DATCOM "
                 "4.1.3.4, as Digital DATCOM SUBLAT/WTGEOM/WTLIFT: inboard A = "
                 f"{A_i:.3f}, C_l_beta/C_L = {f_i:.5f} per deg, lift slope {a_i:.3f}; "
                 f"outboard panel extended inboard over half the inboard span: A = {A_e:.3f}, "
                 f"C_l_beta/C_L = {f_o:.5f} per deg, lift slope {a_o:.3f}; "
                 "datcom_variant 'digital'"), wi + wo
