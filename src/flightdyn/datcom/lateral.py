"""Lateral-directional derivatives of the DATCOM-method estimate
(:mod:`flightdyn.datcom.estimate`), in the order the estimate takes them:

* sideslip: C_Y_beta (DATCOM 5.1.1.1, course eq. 7.15, 7.48), C_l_beta (DATCOM 5.1.2.1,
  5.2.2.1, course eq. 7.25), C_n_beta (DATCOM 5.1.3.1, 5.2.3.1, course eq. 7.35, 7.56);
* roll rate: C_l_p (DATCOM 7.1.2.2, course eq. 7.51-7.52); the wing's leading-edge-suction
  factor K of DATCOM 7.1.2.3 (:func:`wing_rate_factor`); C_n_p (DATCOM 7.1.2.3, course
  eq. 7.57-7.59), C_Y_p (DATCOM 7.1.2.1);
* yaw rate: C_l_r (DATCOM 7.1.3.2, course eq. 7.54), C_n_r (DATCOM 7.1.3.3), C_Y_r (course
  eq. 7.15).

The fin's part of each uses :class:`~flightdyn.datcom._context.FinTerms`
(:func:`flightdyn.datcom.fin.fin_terms`); the body's parts are in
:mod:`flightdyn.datcom.body`; the aileron and rudder derivatives in
:mod:`flightdyn.datcom.controls`. Sources as in :mod:`flightdyn.datcom.estimate`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from ..estimation import lift
from ._context import DEG, DatcomContext, _reynolds_per_length
from .body import body_directional, body_side_force, body_sweep_factor, wing_position_dihedral
from .charts import lookup
from .planform import _dihedral, _twist, suction_oswald, twist_drag_factors
from .tail_roll import fin_roll_rate, fin_tail_roll_damping, roll_damping_chart
from .wing_sideslip import (two_panel_dihedral_effect, wing_alone_lift, wing_side_force,
                            wing_yawing_moment)


@dataclass(frozen=True)
class RollDamping:
    """What C_l_p's wing chart leaves for the other wing rate derivatives."""

    kap: float              #: kappa = section lift slope / (2 pi)
    beta_m: float           #: sqrt(1 - M^2)
    chart_v: float          #: beta C_l_p / kappa of figures 7.1.2.2-20A..D
    scale: float            #: (S_w/S)(b_w/b)^2, the charts' wing area and span on S, b
    zr: float               #: z_w / (b_w/2)
    CD0_w: float            #: the wing's zero-lift drag coefficient


@dataclass(frozen=True)
class RateFactor:
    """The wing's lift and the leading-edge-suction factor K of DATCOM 7.1.2.3."""

    x_w: float              #: wing angle from zero lift [rad]
    CL_wa: float            #: wing-alone C_L on S
    CL_own: float           #: the same on the wing's own area
    K_np: float             #: K
    k_src: str              #: provenance text of K
    warnings: tuple[str, ...]      #: warnings of the suction and twist terms and of K
    k_warns: tuple[str, ...]       #: the warning that K comes from the polar, if it does
    e_k: float = 1.0               #: span efficiency of the wing's drag due to lift, own area
    twist_term: float = 0.0        #: the twist drag's term per unit C_L,own (with the suction)


def lateral_derivatives(ctx: DatcomContext, at: DatcomContext | None = None) -> None:
    """Run the lateral stages (module docstring) in order. ``at``, when given, is the
    context at the point's angle of attack with a deck's experimental wing-body lift
    (:func:`flightdyn.datcom.estimate._experimental_lift_point`, Digital DATCOM's schedule
    angle): every stage runs there, C_l_beta with the trim C_L (which carries the measured
    lift, as Digital's), the others with the estimated lift at that angle (Digital's
    C_Y_p, C_n_p and C_l_r of sample problem 7 are those of problem 8, the same aircraft
    without $EXPR01)."""
    if at is not None:
        side_force(at)
        dihedral_effect(replace(at, trim=replace(at.trim, CL=ctx.trim.CL)))
        ctx = at
    else:
        side_force(ctx)
        dihedral_effect(ctx)
    directional_stability(ctx)
    rd = roll_damping(ctx)
    kf = wing_rate_factor(ctx)
    roll_rate_yawing_moment(ctx, rd, kf)
    roll_rate_side_force(ctx, rd, kf)
    yaw_rate_rolling_moment(ctx, rd, kf)
    yaw_damping(ctx, rd, kf)


# ------------------------------------------------------------------ sideslip
def side_force(ctx: DatcomContext) -> None:
    """C_Y_beta = wing + body + fin (puts ``CY_beta``).

    Wing: DATCOM 5.1.1.1, C_L^2 6 tan L sin L/(pi A (A + 4 cos L)) (quarter-chord sweep, on
    the wing's own area and lift) - 0.0001 |Gamma[deg]| per deg (dihedral); body course eq.
    7.48 (:func:`~flightdyn.datcom.body.body_side_force`); fin course eq. 7.15."""
    w, S, A, L_c4, cosl, fn = ctx.w, ctx.S, ctx.A, ctx.L_c4, ctx.cosl, ctx.fin
    if ctx.aero.datcom_variant == "digital":
        cy_b_wing, wtxt = wing_side_force(ctx, wing_alone_lift(ctx))
    else:
        CL_w_own = ctx.trim.CL * S / w.area
        tl4, sl4 = math.tan(L_c4), math.sin(L_c4)
        cy_b_cl2 = (CL_w_own ** 2 * 6.0 * tl4 * sl4 / (math.pi * A * (A + 4.0 * cosl))
                    * w.area / S)
        cy_b_wing = cy_b_cl2 - 0.0001 * abs(math.degrees(_dihedral(w))) / DEG
        wtxt = ("wing C_L,w^2 6 tan L sin L/(pi A (A + 4 cos L)) (S_w/S) - 0.0001 |Gamma[deg]| "
                f"per deg (DATCOM 5.1.1.1; C_L^2 term {cy_b_cl2:.3g})")
    cy_b_body, bw = body_side_force(ctx)
    ctx.put("CY_beta", {"wing": cy_b_wing, "body": cy_b_body, "fin": -fn.k}, "wing + body + fin",
            wtxt + "; body -2 K_i S_0/S (course eq. 7.48); fin -C_L_alpha,F (1 + d sigma/d beta) eta_v S_F/S (course eq. 7.15). "
            + fn.fin_src, bw + list(fn.warnings))


def dihedral_effect(ctx: DatcomContext) -> None:
    """C_l_beta = wing charts + body position + fin (puts ``Cl_beta``).

    Wing: C_L((Cl_b/C_L)_L K_ML + (Cl_b/C_L)_A) + theta tan L (dCl_b/theta tan L) + Gamma
    (Cl_b/Gamma) K_MG (DATCOM 5.1.2.1, figures 5.1.2.1-27 to -30B) on the wing's own lift,
    area and span (S_w b_w)/(S b), as Digital DATCOM's SUBLAT converts it; the sweep term times the
    body's K_f (DATCOM 5.2.2.1); wing-body 1.2 sqrt(A) (z_w/b)(2d/b) per deg (DATCOM
    5.2.2.1); fin -C_Y_beta,F z_F/b (course eq. 7.25)."""
    w, S, b, M, A, lam = ctx.w, ctx.S, ctx.b, ctx.M, ctx.A, ctx.lam
    L_c2, L_c4, fn = ctx.L_c2, ctx.L_c4, ctx.fin
    CLw = ctx.trim.CL  # wing lift coefficient ~ aircraft C_L
    kml, w1 = lookup("5.1.2.1-28A", A / math.cos(L_c2), M * math.cos(L_c2))
    swp, w2 = lookup("5.1.2.1-27", lam, A, abs(math.degrees(L_c2)))
    swp *= math.copysign(1.0, L_c2) if L_c2 != 0 else 1.0
    cla_, w3 = lookup("5.1.2.1-28B", lam, A)
    gam, w4 = lookup("5.1.2.1-29", lam, abs(math.degrees(L_c2)), A)
    kmg, w5 = lookup("5.1.2.1-30A", A / math.cos(L_c2), M * math.cos(L_c2))
    tw, w6 = lookup("5.1.2.1-30B", lam, A)
    theta_deg = math.degrees(_twist(w))
    gamma_deg = math.degrees(_dihedral(w))
    kf, w7, kf_txt = body_sweep_factor(ctx)
    # the charts are per unit of the wing's own lift, on its own area and span (DATCOM
    # 5.1.2.1): C_L S/S_w times (S_w b_w)/(S b), as Digital DATCOM's SUBLAT converts them
    clb_w_deg = ((CLw * S / w.area * (swp * kml * kf + cla_) + theta_deg * math.tan(L_c4) * tw
                  + gamma_deg * gam * kmg) * w.area * w.span / (S * b))
    clb_w = clb_w_deg / DEG
    if ctx.aero.datcom_variant == "digital" and len(w.panels) == 2 and ctx.f is None:
        clb_w, tp_txt, tp_w = two_panel_dihedral_effect(ctx, CLw)
        kf_txt += "; " + tp_txt
        w7 = w7 + tp_w
    clb_zw = wing_position_dihedral(ctx)
    ctx.put("Cl_beta", {"wing": clb_w, "wing_body": clb_zw, "fin": -fn.k * fn.z_Fs / b},
            "wing charts + body position + fin",
            "wing: C_L((Cl_b/C_L)_L K_ML + (Cl_b/C_L)_A) + theta tan L (dCl_b/theta tan L) + "
            "Gamma (Cl_b/Gamma) K_MG (DATCOM 5.1.2.1, figures 5.1.2.1-27 to -30B, Digital "
            "DATCOM SUBLAT tables); wing-body 1.2 sqrt(A) (z_w/b)(2d/b) per deg (DATCOM "
            "5.2.2.1); fin -C_Y_beta,F z_F/b (course eq. 7.25)" + kf_txt,
            w1 + w2 + w3 + w4 + w5 + w6 + w7)


def directional_stability(ctx: DatcomContext) -> None:
    """C_n_beta = fin + body + wing (puts ``Cn_beta``).

    Fin course eq. 7.35, 7.46; body course eq. 7.56 (DATCOM 5.2.3.1,
    :func:`~flightdyn.datcom.body.body_directional`); wing DATCOM 5.1.3.1, C_L^2 [1/(4 pi A) -
    tan L/(pi A (A + 4 cos L)) (cos L - A/2 - A^2/(8 cos L) + 6 x sin L/A)], x = (x_ac -
    x_cg)/c of the wing (its MAC quarter chord), positive for the a.c. aft of the cg; on the
    wing's area and span."""
    w, S, b, A, L_c4, cosl, fn = ctx.w, ctx.S, ctx.b, ctx.A, ctx.L_c4, ctx.cosl, ctx.fin
    cnb_body, nb_src, nbw = body_directional(ctx)
    if ctx.aero.datcom_variant == "digital":
        cnb_wing, wtxt = wing_yawing_moment(ctx, wing_alone_lift(ctx))
    else:
        CL_w_own = ctx.trim.CL * S / w.area
        tl4, sl4 = math.tan(L_c4), math.sin(L_c4)
        x_bar = (w.x_ac - ctx.x_cg) / w.mac
        cnb_wing = (CL_w_own ** 2 * (1.0 / (4.0 * math.pi * A) - tl4 / (math.pi * A * (
            A + 4.0 * cosl)) * (cosl - A / 2.0 - A * A / (8.0 * cosl) + 6.0 * x_bar * sl4 / A))
            * w.area * w.span / (S * b))
        wtxt = ("wing C_L,w^2 [1/(4 pi A) - tan L/(pi A (A + 4 cos L)) (cos L - A/2 - A^2/(8 "
                "cos L) + 6 x sin L/A)] (S_w b_w)/(S b) (DATCOM 5.1.3.1, low-speed form; x = "
                f"{x_bar:.3f}, the wing's a.c. aft of the cg over its MAC)")
    ctx.put("Cn_beta", {"fin": fn.k * fn.l_Fs / b, "body": cnb_body, "wing": cnb_wing},
            "fin + body + wing",
            "fin C_L_alpha,F (1 + d sigma/d beta) eta_v S_F l_F/(S b) (course eq. 7.35, 7.46); "
            + nb_src + "; " + wtxt, list(fn.warnings) + nbw)


# ------------------------------------------------------------------ roll rate
def roll_damping(ctx: DatcomContext) -> RollDamping:
    """C_l_p = wing chart + drag term + fin (puts ``Cl_p``).

    Wing: beta C_l_p/kappa from DATCOM figures 7.1.2.2-20A..D (Digital DATCOM SUBRYW,
    interpolated in taper) at beta A/kappa and Lambda_beta, times kappa/beta (course eq.
    7.51) and the dihedral factor (eq. 7.52); drag-due-to-lift term (Cl_p)_CDL/C_L^2 C_L^2 -
    C_D0/8 (figure 7.1.2.2-24); fin and horizontal tail by
    :func:`~flightdyn.datcom.tail_roll.fin_tail_roll_damping` (DATCOM 7.4.2.2 or course eq.
    7.25)."""
    w, aero, S, b, M, A, lam = ctx.w, ctx.aero, ctx.S, ctx.b, ctx.M, ctx.A, ctx.lam
    L_c4, fn, CL = ctx.L_c4, ctx.fin, ctx.trim.CL
    kap = aero.section_lift_slope / lift.TWO_PI
    beta_m = math.sqrt(1.0 - M * M)
    chart_v, Ab, sweep_beta, pw = roll_damping_chart(A, lam, L_c4, M, kap)
    scale = (w.area / S) * (w.span / b) ** 2   # chart on the wing's own area and span
    clp0 = chart_v * kap / beta_m * scale
    zr = ctx.Z_w / (w.span / 2.0)
    sg = math.sin(_dihedral(w))
    fac = 1.0 - 2.0 * zr * sg + 3.0 * zr * zr * sg * sg   # course eq. 7.52
    cdl, w10 = lookup("7.1.2.2-24", abs(math.degrees(L_c4)), A)
    CD0_w = ctx.trim.CD0 if ctx.CD0_wing is None else ctx.CD0_wing   # the wing's own share
    clp_drag = (cdl * CL * CL - 0.125 * CD0_w) * scale
    tr = fin_tail_roll_damping(ctx)
    comps = {"wing": clp0 * fac + clp_drag, "fin": tr.fin}
    if tr.tail:
        comps["horizontal_tail"] = tr.tail
    ctx.put("Cl_p", comps, "wing chart + drag term + fin" + (" + horizontal tail" if tr.tail
                                                               else ""),
            f"wing: (beta Cl_p/kappa) = {chart_v:.4f} at beta A/kappa = {Ab:.2f}, Lambda_beta = "
            f"{sweep_beta:.1f} deg (DATCOM figures 7.1.2.2-20A..D, Digital DATCOM SUBRYW, "
            "interpolated in taper), times kappa/beta (course eq. 7.51) and the dihedral factor "
            "(eq. 7.52); drag-due-to-lift term (Cl_p)_CDL/C_L^2 C_L^2 - C_D0/8 (figure "
            "7.1.2.2-24); " + tr.src, pw + w10 + tr.warnings)
    return RollDamping(kap, beta_m, chart_v, scale, zr, CD0_w)


def wing_rate_factor(ctx: DatcomContext) -> RateFactor:
    """The wing's lift and the leading-edge-suction factor K of DATCOM 7.1.2.3 for the wing
    rate derivatives C_n_p, C_Y_p, C_l_r.

    These are computed by DATCOM 7.1.2.3, 7.1.2.1, 7.1.3.2 as Digital DATCOM assembles them
    (SUBRYW, CLRDER; tables in rate_tables.json). They are stability-axis derivatives at the
    trim alpha, as Digital's (its CLRDER rotates the fin's arms by alpha; DATCOM's C_n_p
    carries the stability-axis -C_l_p tan(alpha) term), so no axis conversion is applied.
    The wing's lift coefficient is Digital's wing-alone one: the wing-alone lift slope (with
    the DATCOM wing-body, the exposed panel's C_L_alpha,e S_e/S, Digital's DYN(45)) times the
    wing's angle from zero lift; the charts are on the wing's own area and span (C_L,own =
    C_L,w S/S_w), converted to S and b as C_l_p is."""
    w, aero, S, A = ctx.w, ctx.aero, ctx.S, ctx.A
    lf, tr = ctx.lift, ctx.trim
    rw: list[str] = []
    a_wing = lf.wb["a_e"] if lf.wb is not None else lf.a_w  # per rad, on S
    x_w = tr.alpha_e + w.incidence - aero.alpha_zero_lift   # wing angle from zero lift
    CL_wa = wing_alone_lift(ctx)                             # wing-alone C_L on S
    CL_own = CL_wa * S / w.area
    twist_term = 0.0
    if aero.le_radius is not None:
        e_k, twist_term, k_how, sw = _suction_efficiency(ctx, a_wing)
        rw += sw
        k_warns: list[str] = []
    else:
        e_k = tr.e
        k_how = f"from the parabolic polar, e = {tr.e:.3f}"
        k_warns = ["K (DATCOM 7.1.2.3) comes from the parabolic polar C_L^2/(pi e A): give the "
                   "wing section's leading-edge radius (aero.le_radius, a fraction of the "
                   "chord; Digital DATCOM's LERI) for DATCOM 4.1.5.2's leading-edge suction, "
                   "as Digital DATCOM takes it"]
    k_pol = 1.0 / (math.pi * e_k * A)
    if abs(x_w) > 1e-9:
        # K of DATCOM 7.1.2.3 (SUBRYW statements 1110-1150): [d(C_L tan x)/d alpha - d(C_D -
        # C_D0)/d alpha] / [d(C_L tan x)/d alpha - d(C_L^2/(pi A))/d alpha], x = alpha -
        # alpha_0, with C_D - C_D0 = C_L^2/(pi e_k A) (e_k from the leading-edge suction above,
        # else the parabolic polar's e) plus, with the suction, the twist term; analytic
        # derivatives of the linear lift, all divided by dC_L,own/d alpha
        tx = math.tan(x_w) + x_w / math.cos(x_w) ** 2
        K_np = ((tx - 2.0 * k_pol * CL_own - twist_term)
                / (tx - 2.0 * CL_own / (math.pi * A)))
    else:
        K_np = 1.0   # Digital DATCOM's value at C_L = 0 (the ratio is 0/0 there)
    if not 0.0 <= K_np <= 1.0:
        rw.append(f"wing K factor (DATCOM 7.1.2.3) = {K_np:.3f} is outside 0..1 (e = {e_k:.3f})")
    k_src = (f"K = {K_np:.3f} (DATCOM 7.1.2.3's leading-edge-suction factor {k_how}; 1 at "
             "C_L = 0)")
    return RateFactor(x_w, CL_wa, CL_own, K_np, k_src, tuple(rw), tuple(k_warns), e_k,
                      twist_term)


def _suction_efficiency(ctx: DatcomContext, a_wing: float
                        ) -> tuple[float, float, str, list[str]]:
    """The wing's span efficiency e_k for K from Digital DATCOM's wing drag due to lift
    (CDRAG, DATCOM 4.1.5.2 with leading-edge suction,
    :func:`~flightdyn.datcom.planform.suction_oswald`) on its planform: the exposed panel
    with a body, scaled by K_W(B); with the linear-twist term of DATCOM 4.1.5.2 (figures
    4.1.5.2-42, -48; :func:`~flightdyn.datcom.planform.twist_drag_factors`) for a
    straight-tapered planform. Returns (e_k, twist term, description, warnings)."""
    w, aero, M, A, wb = ctx.w, ctx.aero, ctx.M, ctx.A, ctx.lift.wb
    rw: list[str] = []
    twist_term, twist_txt = 0.0, ""
    # Digital DATCOM's wing drag due to lift (CDRAG, DATCOM 4.1.5.2 with leading-edge
    # suction), on its planform: the exposed panel with a body, scaled by K_W(B)
    rn_l, rn_txt = _reynolds_per_length(ctx.condition, ctx.V0, ctx.reynolds_per_length)
    plan = wb["exposed"] if wb is not None else w
    sd = suction_oswald(plan, M, rn_l, aero.le_radius, a_wing * ctx.S / plan.area,
                        wb["d_b"] if wb is not None else None)
    # SUBRYW differentiates (C_D - C_D0) S/S_w = K_W(B)^2 C_L^2 S^2/(S_w S_p pi A_p e) with
    # C_L the wing-alone lift on S: the equivalent parabolic polar's e on the wing is
    e_k = sd["e"] * plan.area * plan.aspect_ratio / (sd["K_WB"] ** 2 * w.area * A)
    rw += sd["warnings"]
    twist_w = _twist(w)
    if abs(twist_w) > 1e-9 and len(plan.panels) == 1:
        # DATCOM 4.1.5.2 linear-twist terms as CDRAG adds them: on S_ref, 2 pi theta C_L v
        # + (2 pi theta)^2 w S_p/S_ref with C_L = K_W(B) C_L,w; on the wing's own area the
        # alpha-derivative of the first is 2 pi theta v K_W(B) dC_L,own/d alpha, the second
        # is constant in alpha
        tf = twist_drag_factors(plan, M)
        rw += tf["warnings"]
        twist_term = 2.0 * math.pi * twist_w * tf["v"] * sd["K_WB"]
        twist_txt = (f"; twist {math.degrees(twist_w):.2f} deg: 2 pi theta v K_W(B) = "
                     f"{twist_term:.5f} with v = {tf['v']:.5f} (figure 4.1.5.2-42 at "
                     f"Lambda_beta = {tf['sweep_beta_deg']:.2f} deg, beta A = "
                     f"{tf['beta_A']:.3f}, taper {plan.taper_ratio:.3f}; the (2 pi theta)^2 w "
                     f"term, w = {tf['w']:.5f} from figure 4.1.5.2-48, does not vary with "
                     "alpha)")
    elif abs(twist_w) > 1e-9:
        rw.append("wing K factor: the twist terms of DATCOM 4.1.5.2 (figures 4.1.5.2-42, "
                  "-48) are for a straight-tapered planform (as in Digital DATCOM) and are "
                  "not included for this cranked wing")
    k_how = (f"from DATCOM 4.1.5.2's drag due to lift with leading-edge suction as Digital "
             f"DATCOM CDRAG computes it (suction_tables.json): R = {sd['R']:.3f} (figure "
             f"4.1.5.2-53{'A' if sd['RV'] <= 1.3e5 else 'B'}) at RV = {sd['RV']:.4g}, Z = "
             f"{sd['Z']:.3f} (LE radius {aero.le_radius:g} c, {rn_txt}, "
             f"{'exposed panel' if wb is not None else 'wing'} MAC {plan.mac:.4g} m), e = "
             f"{sd['e']:.3f} on that planform with K_W(B) = {sd['K_WB']:.3f} (figure "
             f"4.3.1.2-10A), i.e. e = {e_k:.3f} on the wing")
    k_how += twist_txt
    return e_k, twist_term, k_how, rw


def roll_rate_yawing_moment(ctx: DatcomContext, rd: RollDamping, kf: RateFactor) -> None:
    """C_n_p = wing (DATCOM 7.1.2.3) + fin (puts ``Cn_p``).

    Wing (K - 1) C_l_p,W tan(alpha - alpha_0) + (b_w/b)^2 (S_w/S) [K (c_np/C_L)_M C_L,w +
    (Delta C_n_p/theta) theta] as Digital DATCOM SUBRYW assembles it, (c_np/C_L)_M by course
    eq. 7.57-7.59, the twist term from figure 7.1.2.3-12; stability axes; fin by
    :func:`~flightdyn.datcom.tail_roll.fin_roll_rate` (DATCOM 7.4.2.3 or course eq. 7.35)."""
    g, w, b, M, A, lam = ctx.geometry, ctx.w, ctx.b, ctx.M, ctx.A, ctx.lam
    L_c4, cosl, fn = ctx.L_c4, ctx.cosl, ctx.fin
    theta_w = math.degrees(_twist(w))                        # deg, negative for washout
    clp_w = ctx.out["Cl_p"].components["wing"]               # on S, b (per rad)
    B = math.sqrt(1.0 - (M * math.cos(L_c4)) ** 2)
    tl = math.tan(L_c4)
    cnp0 = -(1.0 / 6.0) * (A + 6.0 * (A + cosl) * ((ctx.centre.h0_w - g.h) * tl / A
                                                   + tl * tl / 12.0)) \
        / (A + 4.0 * cosl)                                  # course eq. 7.59
    cnpM = ((A + 4.0 * cosl) / (A * B + 4.0 * cosl)
            * (A * B + 0.5 * (A * B + cosl) * tl * tl) / (A + 0.5 * (A + cosl) * tl * tl)
            * cnp0)                                         # course eq. 7.58
    dcnp_t, wt1 = lookup("7.1.2.3-12", lam, A)
    cnp_w = ((kf.K_np - 1.0) * clp_w * math.tan(kf.x_w)
             + rd.scale * (kf.K_np * cnpM * kf.CL_own + dcnp_t * theta_w))
    fr = fin_roll_rate(ctx)
    ctx.put("Cn_p", {"wing": cnp_w, "fin": fr.Cn_p}, "wing DATCOM 7.1.2.3 + fin",
            "wing (K - 1) C_l_p,W tan(alpha - alpha_0) + (b_w/b)^2 (S_w/S) [K (c_np/C_L)_M C_L,w "
            "+ (Delta C_n_p/theta) theta] (DATCOM 7.1.2.3 as Digital DATCOM SUBRYW assembles it; "
            f"(c_np/C_L)_M = {cnpM:.4f} by course eq. 7.57-7.59, twist term {dcnp_t:.4g} per deg "
            f"from figure 7.1.2.3-12 (rate_tables.json), theta = {theta_w:.2f} deg; {kf.k_src}; "
            f"C_L,w = {kf.CL_wa:.4f}, the wing-alone lift at alpha - alpha_0 = "
            f"{math.degrees(kf.x_w):.2f} deg); stability axes; fin " + fr.Cn_p_src,
            list(kf.warnings) + wt1 + list(kf.k_warns))


def roll_rate_side_force(ctx: DatcomContext, rd: RollDamping, kf: RateFactor) -> None:
    """C_Y_p = wing (DATCOM 7.1.2.1) + fin (puts ``CY_p``).

    Wing (b_w/b)(S_w/S) [3 sin Gamma (1 - 4 z/b sin Gamma) (C_l_p)_{Gamma=0} + K
    (C_Y_p/C_L)_M C_L,w] as Digital DATCOM SUBRYW assembles it, (C_Y_p/C_L) at C_L = 0, M = 0
    from figures 7.1.2.1-9A..C with DATCOM's compressibility factor; fin by
    :func:`~flightdyn.datcom.tail_roll.fin_roll_rate` (DATCOM 7.4.2.1 or course eq. 7.15)."""
    w, S, b, M, A, lam = ctx.w, ctx.S, ctx.b, ctx.M, ctx.A, ctx.lam
    L_c4, cosl, fn = ctx.L_c4, ctx.cosl, ctx.fin
    gam_w = _dihedral(w)
    clp_g0 = rd.chart_v * rd.kap / rd.beta_m                 # (C_l_p)_{Gamma=0}, own
    B = math.sqrt(1.0 - (M * math.cos(L_c4)) ** 2)
    trans, wy1 = lookup("7.1.2.1-9A", A)
    change, wy2 = lookup("7.1.2.1-9B", math.degrees(L_c4), trans)
    # figure 9C is a straight line in CHANGE for each taper (two points): extended beyond them
    ch1, ch2 = 4.53, -0.963
    y1, wy3 = lookup("7.1.2.1-9C", lam, ch1)
    y2, _ = lookup("7.1.2.1-9C", lam, ch2)
    cyp_cl0 = y2 + (y1 - y2) * (change - ch2) / (ch1 - ch2)
    if not ch2 <= change <= ch1:
        wy3 = wy3 + [f"DATCOM figure 7.1.2.1-9C: change = {change:.3g} is outside its two points "
                     "(-0.963 to 4.53); the chart's straight line is extended"]
    cyp_clM = ((A + 4.0 * cosl) * (A * B + cosl) / ((A * B + 4.0 * cosl) * (A + cosl))
               * cyp_cl0)
    cyp_g = 3.0 * math.sin(gam_w) * (1.0 - 2.0 * rd.zr * math.sin(gam_w)) * clp_g0
    cyp_w = (w.area / S) * (w.span / b) * (cyp_g + kf.K_np * cyp_clM * kf.CL_own)
    fr = fin_roll_rate(ctx)
    ctx.put("CY_p", {"wing": cyp_w, "fin": fr.CY_p}, "wing DATCOM 7.1.2.1 + fin",
            "wing (b_w/b)(S_w/S) [3 sin Gamma (1 - 4 z/b sin Gamma) (C_l_p)_{Gamma=0} + K "
            "(C_Y_p/C_L)_M C_L,w] (DATCOM 7.1.2.1 as Digital DATCOM SUBRYW assembles it; "
            f"(C_Y_p/C_L) = {cyp_cl0:.4f} at C_L = 0, M = 0 from figures 7.1.2.1-9A..C "
            f"(rate_tables.json), {cyp_clM:.4f} with DATCOM's compressibility factor; "
            f"{kf.k_src}; C_L,w = {kf.CL_wa:.4f}); fin " + fr.CY_p_src,
            list(kf.warnings) + wy1 + wy2 + wy3 + list(kf.k_warns))


# ------------------------------------------------------------------ yaw rate
def yaw_rate_rolling_moment(ctx: DatcomContext, rd: RollDamping, kf: RateFactor) -> None:
    """C_l_r = wing (DATCOM 7.1.3.2) + fin (puts ``Cl_r``).

    Wing (b_w/b)^2 (S_w/S) [C_L,w (C_l_r/C_L)_{C_L=0,M} + (Delta C_l_r/Gamma) Gamma + (Delta
    C_l_r/theta) theta] as Digital DATCOM CLRDER assembles it: (C_l_r/C_L)_{C_L=0,M=0} from
    figure 7.1.3.2-10 times DATCOM's compressibility factor, Delta C_l_r/Gamma = pi A sin
    L/(12 (A + 4 cos L)) (course eq. 7.54), the twist term from figure 7.1.3.2-11; fin 2
    C_L_alpha,F (S_F/S) l_F z_F/b^2 (course eq. 7.25)."""
    w, b, M, A, lam = ctx.w, ctx.b, ctx.M, ctx.A, ctx.lam
    L_c4, cosl, fn = ctx.L_c4, ctx.cosl, ctx.fin
    k_r, kr_txt = _fin_yaw_rate_lift(ctx)
    theta_w = math.degrees(_twist(w))                        # deg, negative for washout
    gam_w = _dihedral(w)
    B = math.sqrt(1.0 - (M * math.cos(L_c4)) ** 2)
    tl = math.tan(L_c4)
    dclr_g = (1.0 / 12.0) * math.pi * A * math.sin(L_c4) / (A + 4.0 * cosl)  # eq. 7.54
    unit, wr1 = lookup("7.1.3.2-10", lam, A)
    L_c4_deg = math.degrees(L_c4)
    u_s, wr2 = lookup("7.1.3.2-10S", L_c4_deg)
    u_i, _ = lookup("7.1.3.2-10I", L_c4_deg)
    if L_c4 < 0.0:
        wr2 = wr2 + ["C_l_r: forward sweep; Digital DATCOM's CLRDER gives no C_l_r for it, the "
                     "unswept line of figure 7.1.3.2-10 is used"]
    clr_cl0 = u_i + u_s * unit
    AB_ = A * B
    con = ((1.0 + A * (1.0 - B * B) / (2.0 * B * (AB_ + 2.0 * cosl))
            + (AB_ + 2.0 * cosl) / (AB_ + 4.0 * cosl) * tl * tl / 8.0)
           / (1.0 + (A + 2.0 * cosl) / (A + 4.0 * cosl) * tl * tl / 8.0))
    dclr_t, wr3 = lookup("7.1.3.2-11", lam, A)
    clr_w = rd.scale * (clr_cl0 * con * kf.CL_own + dclr_g * gam_w + dclr_t * theta_w)
    ctx.put("Cl_r", {"wing": clr_w, "fin": 2.0 * k_r * fn.l_Fs * fn.z_Fs / b ** 2},
            "wing DATCOM 7.1.3.2 + fin",
            "wing (b_w/b)^2 (S_w/S) [C_L,w (C_l_r/C_L)_{C_L=0,M} + (Delta C_l_r/Gamma) Gamma + "
            "(Delta C_l_r/theta) theta] (DATCOM 7.1.3.2 as Digital DATCOM CLRDER assembles it; "
            f"(C_l_r/C_L)_{{C_L=0,M=0}} = {clr_cl0:.4f} from figure 7.1.3.2-10 (rate_tables.json) "
            f"times DATCOM's compressibility factor {con:.4f}; Delta C_l_r/Gamma = pi A sin L/(12 "
            f"(A + 4 cos L)) (course eq. 7.54); twist {dclr_t:.4g} per deg (figure 7.1.3.2-11), "
            f"theta = {theta_w:.2f} deg; C_L,w = {kf.CL_wa:.4f}, the wing-alone lift); fin 2 "
            f"{kr_txt} l_F z_F/b^2 (course eq. 7.25; DATCOM 7.4.3.2)", wr1 + wr2 + wr3)


def yaw_damping(ctx: DatcomContext, rd: RollDamping, kf: RateFactor) -> None:
    """C_n_r = wing charts + fin and C_Y_r = fin (puts ``Cn_r``, ``CY_r``).

    Wing, DATCOM 7.1.3.3 as Digital DATCOM SUBRYW assembles it (statement 1170):
    (b_w/b)^2 (S_w/S) [(C_n_r/C_L^2) C_L,w^2 + (C_n_r/C_D0) C_D0,w] on the wing's own area,
    C_L,w the wing-alone lift of :func:`wing_rate_factor` and C_D0,w = C_D,w - C_L,w^2/(pi A)
    the wing's drag less its ideal induced drag: its zero-lift drag plus the part of the drag
    due to lift that the leading-edge suction of DATCOM 4.1.5.2 does not recover,
    C_L,w^2 (1/(pi A e_k) - 1/(pi A)) (and the twist term), as SUBRYW's CDOO. C_n_r/C_L^2
    from figure 7.1.3.3-6: the left chart (A, Lambda_c/4, x-bar/c; x-bar the wing a.c. aft of
    the cg) gives Digital's intermediate TRADE, the right one C_n_r/C_L^2 linear in taper and
    TRADE (packed table Y7133A; its layout, TRADE varying fastest, checked against Digital's
    YUP unpacking: TLIP2X reads element j + N2 (i - 1), i the taper, j the TRADE index);
    C_n_r/C_D0 from figure 7.1.3.3-7 (tables in cnr_tables.json). Fin -2 C_L_alpha,F (S_F/S)
    (l_F/b)^2 (course eq. 7.35); C_Y_r fin 2 C_L_alpha,F (S_F/S) l_F/b (course eq. 7.15).
    """
    g, w, S, b, A, lam, L_c4, fn = (ctx.geometry, ctx.w, ctx.S, ctx.b, ctx.A, ctx.lam,
                                    ctx.L_c4, ctx.fin)
    k_r, kr_txt = _fin_yaw_rate_lift(ctx)
    CLw = kf.CL_own            # the wing-alone lift on the wing's own area
    xbar = (ctx.centre.h0_w - g.h)  # ac aft of cg, fraction of c
    r1, w7 = lookup("7.1.3.3-6", xbar, abs(math.degrees(L_c4)), A)
    cnr_cl2, w8 = lookup("7.1.3.3-6D", lam, r1)
    cnr_cd0, w9 = lookup("7.1.3.3-7", xbar, abs(math.degrees(L_c4)), A)
    cd0_eff = (rd.CD0_w * S / w.area
               + CLw * CLw * (1.0 / (math.pi * A * kf.e_k) - 1.0 / (math.pi * A))
               + kf.twist_term * CLw)
    cnr_w = (w.span / b) ** 2 * (w.area / S) * (cnr_cl2 * CLw ** 2 + cnr_cd0 * cd0_eff)
    ctx.put("Cn_r", {"wing": cnr_w, "fin": -2.0 * k_r * (fn.l_Fs / b) ** 2}, "wing charts + fin",
            "wing (b_w/b)^2 (S_w/S) [(Cn_r/C_L^2) C_L,w^2 + (Cn_r/C_D0) C_D0,w] (DATCOM 7.1.3.3, "
            f"figures 7.1.3.3-6/-7 as Digital DATCOM SUBRYW: TRADE = {r1:.4f}, Cn_r/C_L^2 = "
            f"{cnr_cl2:.5f}, Cn_r/C_D0 = {cnr_cd0:.4f}; C_L,w = {CLw:.4f} the wing-alone lift "
            f"on S_w, C_D0,w = {cd0_eff:.5f} the wing's drag less C_L,w^2/(pi A), e = "
            f"{kf.e_k:.3f}); fin -2 {kr_txt} (l_F/b)^2 (course eq. 7.35; DATCOM 7.4.3.3)",
            w7 + w8 + w9)
    ctx.put("CY_r", {"fin": 2.0 * k_r * fn.l_Fs / b}, "fin", f"fin 2 {kr_txt} l_F/b (course "
            "eq. 7.15, 7.22; DATCOM 7.4.3.1)")


def _fin_yaw_rate_lift(ctx: DatcomContext) -> tuple[float, str]:
    """The fin's lift factor of its yaw-rate terms C_n_r, C_l_r, C_Y_r and its description:
    with ``aero.datcom_variant = "digital"`` (decks) k_v C_L_alpha,F (1 + d sigma/d beta)
    eta_v S_F/S, the sidewash factor on the rate terms as DATCOM 7.4.3.1-3 and Digital
    DATCOM apply it; with ``"course"`` k_v C_L_alpha,F S_F/S (course eq. 7.15, 7.25, 7.35
    carry the sidewash on the sideslip term only)."""
    fn = ctx.fin
    if ctx.aero.datcom_variant == "digital":
        return fn.k, ("C_L_alpha,F (1 + d sigma/d beta) eta_v (S_F/S) (the sidewash factor, "
                      "datcom_variant 'digital')")
    return fn.kr, "C_L_alpha,F (S_F/S) (no sidewash factor, datcom_variant 'course')"

