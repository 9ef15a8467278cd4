"""The fin in the DATCOM-method estimate (:mod:`flightdyn.datcom.estimate`): DATCOM's
theoretical vertical panel and the part above the body (DATCOM 5.3.1.1, Digital DATCOM
VTPLNF), the body's and the tailplane's end-plate effects on its aspect ratio (figures
5.3.1.1-22A to -22D), and the fin's lift slope, sidewash and arms in stability axes
(course eq. 7.7-7.13; :func:`fin_terms`), which every lateral derivative's fin part uses.

Sources as in :mod:`flightdyn.datcom.estimate`.
"""

from __future__ import annotations

import math

from ..estimation import lift
from ..geometry import LiftingSurface
from ._context import DatcomContext, FinTerms
from .body import body_volume
from .charts import lookup
from .planform import _sweep


def fin_terms(ctx: DatcomContext) -> FinTerms:
    """The fin's lift slope, sidewash factor and arms (:class:`FinTerms`).

    Fin geometry in stability axes (course eq. 7.12-7.35). DATCOM 5.3.1.1 takes the
    theoretical vertical panel, its leading and trailing edges carried down to the body
    centre line (as Digital DATCOM's VTPLNF: area, span and MAC of that panel), the body's
    end-plate effect in A_v(B)/A_v (figure 5.3.1.1-22A) and its cover of the panel's root in
    k_v (figure 5.3.1.1-22D), both against b_v/(2 r1), r1 the body's half depth at the fin;
    the forces act at the theoretical panel's MAC quarter chord. Without a fin a stand-in
    keeps the geometry defined (its components are dropped by
    :meth:`~flightdyn.datcom._context.DatcomContext.put`) and a general warning says so."""
    vt, f, S, A, M = ctx.vt, ctx.f, ctx.S, ctx.A, ctx.M
    x_cg, z_cg, alpha_e = ctx.x_cg, ctx.z_cg, ctx.trim.alpha_e
    fw: list[str] = []
    if vt is None:
        ctx.general.append("no fin: its terms are left out")
        # a stand-in so that the fin geometry below stays defined; every fin component is
        # dropped by put() when there is no fin
        fin = LiftingSurface.trapezoidal(1.0, 1.0, 1.0, vertical=True, x_apex=x_cg + 1.0,
                                         name="vertical_tail")
    else:
        fin, wt = _theoretical_fin(vt)
        fw += wt
    l_F = fin.x_ac - x_cg
    z_F = z_cg - (fin.z_apex - fin.y_mac)  # height of the fin's MAC c/4 above the cg
    ca, sa = math.cos(alpha_e), math.sin(alpha_e)
    l_Fs = l_F * ca + z_F * sa
    z_Fs = z_F * ca - l_F * sa
    S_F = fin.area
    A_F, k_v, fin_ar, wa, r1 = _fin_aspect_ratio(ctx, fin)
    fw += wa
    c1 = lift.lift_curve_slope(A_F, _sweep(fin, 0.5), M, ctx.lift.fin_cl)
    Z_w = ctx.Z_w
    if f is not None:
        area_avg = body_volume(f) / f.length
        d_avg = math.sqrt(area_avg / 0.7854)   # course eq. 7.11
    else:
        d_avg = None
    side = 0.724 + 3.06 * (S_F / S) / (1.0 + ctx.cosl) + 0.009 * A
    if d_avg:
        side += 0.4 * Z_w / d_avg
    fin_src = (f"fin C_L_alpha (course eq. 7.7, {fin_ar}) = {c1:.3f}; "
               f"sidewash (1 + d sigma/d beta) eta_v = {side:.3f} (course eq. 7.10-7.11, "
               "DATCOM 5.3.1.1; the course prints it as d sigma/d beta = -0.276 + ...)")
    k = k_v * c1 * side * S_F / S if vt is not None else 0.0
    # rate terms: the fin's incidence changes by -p z_F/V and r l_F/V (course eq. 7.12-7.13);
    # in the derivations of eq. 7.15, 7.25, 7.35 only the sideslip term carries the sidewash
    # factor; DATCOM 7.4.3.1-3 (and Digital DATCOM, issue 16) apply it to the yaw-rate terms
    # too, which use k; the roll-rate terms use kr, c1 alone (d sigma/d p neglected)
    kr = k_v * c1 * S_F / S if vt is not None else 0.0
    return FinTerms(fin, ca, sa, l_Fs, z_Fs, c1, k, kr, fin_src, tuple(fw), r1, z_F)


def _fin_aspect_ratio(ctx: DatcomContext, fin: LiftingSurface
                      ) -> tuple[float, float, str, list[str], float]:
    """The fin's effective aspect ratio and k_v with a body (DATCOM 5.3.1.1), else the fin
    with its image (course eq. 7.7 note, k_v = 1). Returns (A_F, k_v, description,
    warnings, r1), r1 the body's half depth at the fin (0 without a body)."""
    vt, ht, f = ctx.vt, ctx.ht, ctx.f
    S_F = fin.area
    b_v = fin.semispan
    k_v, r1 = 1.0, 0.0
    fw: list[str] = []
    if f is not None and vt is not None:
        # DATCOM 5.3.1.1: A_eff = (A_v(B)/A_v) A_v [1 + K_H (A_v(HB)/A_v(B) - 1)], A_v = b_v^2/S_v
        # of the single theoretical panel (figures 5.3.1.1-22A to -22D, Digital DATCOM SUBLAT
        # tables and its label 1290)
        if ctx.fin_body_radius is not None:
            r1, r1_how = float(ctx.fin_body_radius), "given"
        else:
            x_loc = fin.x_ac - f.x_nose
            r1 = 0.5 * f.height * float(f.width_at(x_loc)) / f.width
            r1_how = "the fuselage's half depth at the fin's MAC quarter chord"
        A_v = b_v ** 2 / S_F
        bv2r1 = b_v / (2.0 * max(r1, 1e-9))
        # figure 5.3.1.1-22A has curves for taper 1 and taper <= 0.6 (the lower one is used
        # below 0.6, as the figure says; Digital DATCOM interpolates between the two)
        fab, wa = lookup("5.3.1.1-22A", min(max(fin.taper_ratio, 0.6), 1.0), bv2r1)
        k_v, wk = lookup("5.3.1.1-22D", bv2r1)
        fhb, kh, ht_txt, wh = _tail_end_plate(fin, ht)
        A_F = A_v * fab * (1.0 + kh * (fhb - 1.0))
        fw += wa + wk + wh
        fin_ar = (f"A_eff = A_v (A_v(B)/A_v) [1 + K_H (A_v(HB)/A_v(B) - 1)] = {A_v:.3f} x "
                  f"{fab:.3f} x [1 + {kh:.3f} ({fhb:.3f} - 1)] = {A_F:.3f} (DATCOM 5.3.1.1, "
                  f"figures 5.3.1.1-22A to -22C; b_v/(2 r1) = {bv2r1:.3f}, r1 = {r1:.4g} m, "
                  f"{r1_how}; {ht_txt}), k_v = {k_v:.3f} (figure 5.3.1.1-22D), theoretical "
                  f"panel S_v = {S_F:.4g} m^2, b_v = {b_v:.4g} m")
    else:
        A_F = 2.0 * b_v ** 2 / S_F
        fin_ar = f"A_F = {A_F:.2f}, the fin with its image (course eq. 7.7 note)"
    return A_F, k_v, fin_ar, fw, r1


def _theoretical_fin(vt: LiftingSurface) -> tuple[LiftingSurface, list[str]]:
    """DATCOM's theoretical vertical panel (DATCOM 5.3.1.1, Digital DATCOM's VTPLNF): the
    fin with its leading and trailing edges carried down to the body centre line (z = 0, the
    geometry's datum). A fin rooted at or below the centre line, or of several panels, is
    used as given (a warning for the latter two)."""
    ws: list[str] = []
    if len(vt.panels) > 1:
        ws.append("fin: a multi-panel fin is used as given (DATCOM 5.3.1.1 takes one "
                  "straight-tapered theoretical panel)")
        return vt, ws
    gap = -vt.z_apex                      # root height above the centre line (z down)
    if gap <= 1e-12:
        if gap < -1e-12:
            ws.append("fin: its root is below the body centre line; the fin is used as given")
        return vt, ws
    p = vt.panels[0]
    slope = (p.tip_chord - p.root_chord) / p.span         # chord change per unit height
    c_root = p.root_chord - slope * gap
    x_apex = vt.x_apex - gap * math.tan(p.sweep_le)
    fin = LiftingSurface.trapezoidal(p.span + gap, c_root, p.tip_chord, sweep_le=p.sweep_le,
                                     x_apex=x_apex, z_apex=0.0, vertical=True,
                                     name=vt.name or "vertical_tail")
    ws.append(f"fin: carried down to the body centre line as DATCOM's theoretical panel "
              f"(root {gap:.3g} m lower, root chord {c_root:.3g} m)")
    return fin, ws


def _exposed_fin(fin: LiftingSurface, r1: float) -> LiftingSurface:
    """The part of a single-panel theoretical fin (rooted on the body centre line) above
    height ``r1`` [m], the body's half depth there; at least a tenth of the fin is kept (a
    guard against a fuselage drawn taller than the fin, not data)."""
    p = fin.panels[0]
    if len(fin.panels) > 1 or r1 <= 0.0:
        return fin
    h = min(r1, 0.9 * p.span)
    c_h = p.root_chord + (p.tip_chord - p.root_chord) * h / p.span
    return LiftingSurface.trapezoidal(p.span - h, c_h, p.tip_chord, sweep_le=p.sweep_le,
                                      x_apex=fin.x_apex + h * math.tan(p.sweep_le),
                                      z_apex=fin.z_apex - h, vertical=True, name=fin.name)


def _tail_end_plate(fin: LiftingSurface, ht: LiftingSurface | None
                    ) -> tuple[float, float, str, list[str]]:
    """The horizontal tail's end-plate effect on the fin's effective aspect ratio, DATCOM
    5.3.1.1 (as Digital DATCOM's SUBLAT, label 1290): A_v(HB)/A_v(B) from figure 5.3.1.1-22B
    against z_H/b_v (the tailplane's root-chord plane above the fin's theoretical root, as a
    negative fraction of the fin span: 0 at the root, -1 a T-tail) and x/c_v, and K_H from
    figure 5.3.1.1-22C against S_H/S_v. Returns (A_v(HB)/A_v(B), K_H, description, warnings).

    x/c_v is the distance from the fin's leading edge to the tailplane's aerodynamic centre
    over the fin chord, both at the tailplane's height. Digital DATCOM's slots STB(9)/STB(10)
    were not traced; this reading is checked by sample problem 3, whose x/c_v = 0.98 lies
    beyond the figure's 0.8: extrapolated linearly in x/c_v, as Digital DATCOM's TLINEX does
    (A_v(HB)/A_v(B) = 1.42), the fin's C_Y_beta is the printed one to 0.2 % (clamped at 0.8,
    1.29, it is 5 % low). So the figure is extrapolated aft of 0.8, up to x/c_v = 1 (the
    tail's a.c. at the fin's trailing edge), with a warning; ahead of 0.5 its edge is used
    (Digital extrapolates there too, to unphysical values). As in Digital DATCOM, a tailplane
    below the fin's root (z_H > 0) or no tailplane gives no effect (factor 1)."""
    if ht is None:
        return 1.0, 0.0, "no horizontal tail: no end-plate effect", []
    p = fin.panels[0]
    b_v = fin.semispan
    height = fin.z_apex - ht.z_apex              # tailplane root above the fin root (z down)
    if height < -1e-12:
        return 1.0, 0.0, ("horizontal tail below the fin root: no end-plate effect (as "
                          "Digital DATCOM)"), []
    eta = min(max(height / b_v, 0.0), 1.0)
    c_v = p.root_chord + (p.tip_chord - p.root_chord) * eta
    x_le = fin.x_apex + eta * b_v * math.tan(p.sweep_le)
    x_cv = (ht.x_ac - x_le) / c_v
    # Digital DATCOM extrapolates the figure linearly in x/c_v on both sides; here only
    # aft of it, up to x/c_v = 1 (the tail's a.c. at the fin's trailing edge), where the
    # curves rise with x/c_v as the figure's do; ahead of 0.5 the edge curve is used (a
    # linear extrapolation there gives unphysical factors: 0.49 at the Navion's -0.15)
    fhb, w1 = lookup("5.3.1.1-22B", min(x_cv, 1.0), -eta,
                     extrapolate=("x_over_cv",) if x_cv > 0.8 else ())
    if x_cv > 1.0:
        w1.append(f"DATCOM figure 5.3.1.1-22B: x/c_v = {x_cv:.3g} is beyond the fin's "
                  "trailing edge; taken as 1")
    kh, w2 = lookup("5.3.1.1-22C", ht.area / fin.area)
    txt = (f"horizontal tail end plate: A_v(HB)/A_v(B) = {fhb:.3f} (figure 5.3.1.1-22B at "
           f"z_H/b_v = {-eta:.3f}, x/c_v = {x_cv:.3f}; x/c_v read as fin leading edge to tail "
           f"a.c. over the fin chord at the tail), K_H = {kh:.3f} (figure "
           f"5.3.1.1-22C at S_H/S_v = {ht.area / fin.area:.3f})")
    return fhb, kh, txt, w1 + w2
