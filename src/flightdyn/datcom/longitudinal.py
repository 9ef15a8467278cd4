"""Longitudinal derivatives of the DATCOM-method estimate (:mod:`flightdyn.datcom.estimate`),
in the order the estimate takes them:

* lift and downwash: C_L_alpha of the wing-body and tail (course eq. 6.30-6.37, DATCOM
  4.1.3.2, 4.3.1.2, 4.4.1; :func:`lift_and_downwash`);
* trim: C_L, alpha_e and the parabolic polar, C_D_alpha (course eq. 6.25-6.26;
  :func:`trim_and_drag`);
* aerodynamic centre: the wing's a.c. (DATCOM 4.1.4.2) and C_m_alpha (course eq. 6.38-6.43,
  DATCOM 4.3.2.1; :func:`static_stability`);
* speed derivatives C_L_u, C_D_u, C_m_u (course eq. 6.46-6.51; :func:`speed_derivatives`);
* pitch rate C_L_q, C_m_q (DATCOM 7.1.1.1-2, 7.3.1.1-2, course eq. 6.59-6.60;
  :func:`pitch_rate_derivatives`);
* alpha-dot C_L_alphadot, C_m_alphadot (course eq. 6.62-6.67; :func:`alphadot_derivatives`).

The elevator derivatives are in :mod:`flightdyn.datcom.controls`. Sources as in
:mod:`flightdyn.datcom.estimate`.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from ..errors import InputError
from ..estimation import lift
from ._context import AeroCentre, DatcomContext, Trim, WingTailLift, experimental_lift_alpha
from .body import (_body_alone, _body_crossflow_cma, _wing_body_datcom, body_pitch_rate,
                   body_pitching_moment)
from .downwash import exposed_tail, tail_vortex_downwash
from .planform import _sweep, _wing_cmq, a_h_ratio, wing_aerodynamic_centre
from .wing_cp import wing_cma_change


def longitudinal_derivatives(ctx: DatcomContext) -> DatcomContext:
    """Run the longitudinal stages (module docstring) in order; returns the context with
    its lift, trim and aerodynamic-centre results attached."""
    ctx = replace(ctx, lift=lift_and_downwash(ctx))
    ctx = replace(ctx, trim=trim_and_drag(ctx))
    ctx = replace(ctx, centre=static_stability(ctx))
    speed_derivatives(ctx)
    pitch_rate_derivatives(ctx)
    alphadot_derivatives(ctx)
    return ctx


# ------------------------------------------------------------------ lift, downwash
def lift_and_downwash(ctx: DatcomContext) -> WingTailLift:
    """C_L_alpha = wing-body + tail (puts ``CL_alpha``).

    Wing: course eq. 6.30-6.32 (Helmbold/DATCOM 4.1.3.2); wing-body by DATCOM 4.3.1.2 (the
    default, :func:`~flightdyn.datcom.body._wing_body_datcom`) or K_WB of course eq. 6.31
    (``aero.wing_body_lift = "course"``), or a deck's experimental slope ($EXPRnn CLAWB);
    tail eta_H S_H/S C_L_alpha,H (1 - d eps/d alpha) with the downwash of DATCOM 4.4.1's
    vortex-sheet method (``datcom_variant = "digital"``, :mod:`flightdyn.datcom.downwash`),
    of course eq. 6.33-6.37 (its closed form) or of the lifting line."""
    w, ht, f, aero = ctx.w, ctx.ht, ctx.f, ctx.aero
    S, c, M, A, lam, L_c2, L_c4 = ctx.S, ctx.c, ctx.M, ctx.A, ctx.lam, ctx.L_c2, ctx.L_c4
    a_w = lift.lift_curve_slope(A, L_c2, M, aero.section_lift_slope) * w.area / S
    a_w0 = lift.lift_curve_slope(A, L_c2, 0.0, aero.section_lift_slope) * w.area / S
    curve = _two_panel_curve(ctx)
    curve_alpha = curve_lift = None
    if curve is not None:
        curve_alpha, a_w, curve_src, curve_warn = curve
        curve_lift = _trim_lift(ctx)
    k_wb = lift.wing_body_factor(f.equivalent_diameter, w.span) if f is not None else 1.0
    tail_cl = aero.tail_section_lift_slope or aero.section_lift_slope
    fin_cl = aero.fin_section_lift_slope or tail_cl
    eta_h = aero.tail_efficiency
    wb = None
    if f is not None and aero.wing_body_lift == "datcom":
        wb = _wing_body_datcom(w, f, S, c, M, aero.section_lift_slope, ctx.wing_body_radius)
    a_wb = wb["CLa"] if wb is not None else k_wb * a_w
    a_wb_exp, exp_src = _experimental(ctx, "CLa_wb", a_wb)
    if a_wb_exp is not None:
        a_wb = a_wb_exp
    x_ac_h, eps = None, 0.0
    if ht is None:
        ctx.general.append("no horizontal tail: its terms are left out")
        a_h = S_h = 0.0
        de, de_src = 0.0, "no tail"
    else:
        a_h = lift.lift_curve_slope(ht.aspect_ratio, _sweep(ht, 0.5), M, tail_cl)
        S_h = ht.area
        l_h_ac = ht.x_ac - w.x_ac
        h_h = w.z_apex - ht.z_apex
        de = None
        if ctx.geometry.canard:
            de, de_src = 0.0, "a foreplane ahead of the wing: no downwash at it"
        elif aero.downwash == "datcom" and aero.datcom_variant == "digital":
            x_ac_h = exposed_tail(ctx).x_ac
            de, eps, de_src = _digital_downwash(ctx, a_w, wb, a_wb,
                                                eta_h * S_h / S * a_h, x_ac_h)
            if de is None:
                ctx.general.append(f"downwash: {de_src}; the course's closed form (eq. "
                                   "6.33-6.37) is used instead")
                x_ac_h = None
        elif aero.downwash != "datcom":
            de = lift.downwash_gradient_lifting_line(a_w * S / w.area, A)
            de_src = "lifting line: 2 a / (pi A)"
        if de is None:
            de = lift.downwash_gradient(A, lam, L_c4, h_h, l_h_ac, w.span,
                                        lift_slope_ratio=a_w / a_w0)
            de_src = "course eq. 6.33-6.37 (DATCOM 4.4.1)"
    tail_lift = eta_h * S_h / S * a_h * (1.0 - de)
    tail_src = f"tail with eta_H = {eta_h:g} and {de_src} (d eps/d alpha = {de:.3f})"
    if a_wb_exp is not None:
        ctx.put("CL_alpha", {"wing_body": a_wb, "horizontal_tail": tail_lift},
                "wing-body (experimental) + tail", exp_src + "; " + tail_src)
    elif wb is not None:
        wb_src = (f"DATCOM 4.3.1.2: [K_N + K_W(B) + K_B(W)] C_L_alpha,e S_e/S with K_W(B) = "
                  f"{wb['K_WB']:.4f}, K_B(W) = {wb['K_BW']:.4f} (slender-body theory, NACA "
                  f"Report 1307, d/b = {wb['d_b']:.4f}), K_N = {wb['K_N']:.4f} (nose "
                  f"2 (k2 - k1) S_N/S, k2 - k1 = {wb['k_nose']:.3f}); exposed panel S_e/S = "
                  f"{wb['exposed'].area / S:.4f}, A_e = {wb['exposed'].aspect_ratio:.3f} "
                  "(Helmbold/DATCOM 4.1.3.2, course eq. 6.32)")
        ctx.put("CL_alpha", {"wing_body": a_wb, "horizontal_tail": tail_lift},
                "wing-body + tail", wb_src + "; " + tail_src)
    elif curve is not None:
        ctx.put("CL_alpha", {"wing_body": a_wb, "horizontal_tail": tail_lift},
                "wing lift curve (DATCOM 4.1.3.3) + tail",
                f"{curve_src} (wing angle {math.degrees(curve_alpha):.3f} deg); " + tail_src,
                curve_warn)
    else:
        ctx.put("CL_alpha", {"wing_body": a_wb, "horizontal_tail": tail_lift},
                "wing-body + tail", "course eq. 6.30-6.32 (Helmbold/DATCOM 4.1.3.2), K_WB eq. "
                "6.31 (wing_body_lift = 'course'); " + tail_src)
    CLa = ctx.out["CL_alpha"].value
    return WingTailLift(a_w, a_w0, k_wb, tail_cl, fin_cl, eta_h, a_h, S_h, de, tail_lift, wb,
                        a_wb, CLa, x_ac_h, eps, curve_alpha, curve_lift)


def _two_panel_curve(ctx: DatcomContext) -> tuple[float, float, str, tuple] | None:
    """A two-panel wing alone (a deck's TYPE 2 or 3 without a body, ``datcom_variant =
    "digital"``) on Digital DATCOM's lift curve of DATCOM 4.1.3.3
    (:func:`~flightdyn.datcom.lift_curve.two_panel_lift_curve`): (the wing's angle [rad],
    the slope there [per rad, on S], source, warnings) at the trim lift (or at the given
    alpha). None where it does not apply."""
    if (ctx.aero.datcom_variant != "digital" or ctx.planform_type not in (2, 3)
            or ctx.f is not None or not ctx.alpha_schedule or len(ctx.w.panels) != 2):
        return None
    if ctx.M >= 0.7:
        ctx.general.append("two-panel wing: figure 4.1.3.3-56's curves for M >= 0.7 are not "
                           "digitised; the lift is linear (DATCOM 4.1.3.2)")
        return None
    from .lift_curve import two_panel_lift_curve
    w = ctx.w
    try:
        curve = two_panel_lift_curve(w, ctx.planform_type, ctx.S, ctx.M,
                                     ctx.aero.section_lift_slope,
                                     [a + w.incidence for a in ctx.alpha_schedule])
    except ValueError as exc:
        ctx.general.append(f"two-panel wing lift curve not used: {exc}")
        return None
    if ctx.alpha_given:
        al = ctx.condition.alpha + w.incidence
        slope = float(np.interp(al, curve.alphas, curve.slopes))
    else:
        al, slope = curve.slope_at_lift(_trim_lift(ctx))
    return al, slope, curve.source, curve.warnings


def _experimental(ctx: DatcomContext, key: str, estimate: float) -> tuple[float | None, str]:
    """A wing-body value of the deck's experimental data (``ctx.experimental``: ``key`` ->
    (alphas [rad], values [1/rad], card name)), which Digital DATCOM substitutes for its
    estimate (DATCOM's experimental-data option, manual namelist $EXPRnn): one value, or
    interpolated at the trim alpha of the estimated slope ``estimate``. (None, "") when
    the deck gives none."""
    exp = (ctx.experimental or {}).get(key)
    if exp is None:
        return None, ""
    alphas, values, card = exp
    if len(values) == 1:
        v, at = values[0], ""
    else:
        alpha = (ctx.condition.alpha if ctx.alpha_given else
                 _trim_lift(ctx) / estimate - ctx.w.incidence + ctx.aero.alpha_zero_lift)
        v = float(np.interp(alpha, alphas[:len(values)], values))
        at = f" at alpha = {math.degrees(alpha):.2f} deg"
    return v, (f"experimental wing-body value {card}{at}: {v:.5g}/rad (Digital DATCOM "
               f"substitutes it for its estimate {estimate:.5g}/rad)")


def _digital_downwash(ctx: DatcomContext, a_w: float, wb: dict | None, a_wb: float,
                      tail_factor: float, x_ac_h: float) -> tuple[float, float, str]:
    """d eps/d alpha, eps and the provenance by DATCOM 4.4.1's vortex-sheet method
    (:func:`~flightdyn.datcom.downwash.tail_vortex_downwash`, as Digital DATCOM's DWASH) at
    the trim angle of attack, which depends on the tail's lift and so on the downwash:
    C_L_alpha = a_WB + ``tail_factor`` (1 - d eps/d alpha) and alpha = C_L/C_L_alpha - i_w +
    alpha_0 are iterated with it (or at the given alpha)."""
    de = 0.5
    for _ in range(6):
        if ctx.alpha_given:
            alpha = ctx.condition.alpha
        else:
            alpha = (_trim_lift(ctx) / (a_wb + tail_factor * (1.0 - de)) - ctx.w.incidence
                     + ctx.aero.alpha_zero_lift)
        res, src = tail_vortex_downwash(ctx, alpha, a_w, wb, x_ac_h)
        if res is None:
            return None, 0.0, src
        if abs(res.de_dalpha - de) < 1e-9:
            break
        de = res.de_dalpha
    return res.de_dalpha, res.eps, src + " (datcom_variant 'digital')"


# ------------------------------------------------------------------ trim
def _trim_lift(ctx: DatcomContext) -> float:
    """The trim C_L: the given one, else m g cos(gamma)/(q S) (course eq. 6.25)."""
    CL = ctx.CL_given
    if CL is None:
        if ctx.mass is None:
            raise InputError("give the mass or the trim lift coefficient", field="mass")
        return (ctx.mass.mass * ctx.condition.gravity * math.cos(ctx.condition.gamma)
                / (ctx.qbar * ctx.S))
    from ..validation import finite
    return finite("CL", CL)


def trim_and_drag(ctx: DatcomContext) -> Trim:
    """Trim C_L = m g cos(gamma)/(q S) (or the given one), alpha_e, the parabolic polar and
    C_D_alpha = 2 C_L C_L_alpha/(pi e A) (course eq. 6.25-6.26; puts ``CD_alpha``)."""
    condition, aero, w = ctx.condition, ctx.aero, ctx.w
    A, CLa = ctx.A, ctx.lift.CLa
    gamma = condition.gamma
    CL = _trim_lift(ctx)
    if ctx.alpha_given:
        alpha_e = condition.alpha
    elif ctx.lift.curve_alpha is not None:        # on Digital's lift curve (DATCOM 4.1.3.3)
        alpha_e = ctx.lift.curve_alpha - w.incidence
    else:
        alpha_e = CL / CLa - w.incidence + aero.alpha_zero_lift
    if abs(alpha_e) > math.radians(10.0):
        ctx.general.append(f"trim incidence {math.degrees(alpha_e):.1f} deg is above 10 deg: "
                           "the linear (attached-flow) methods lose accuracy")
    e = aero.oswald if aero.oswald is not None else lift.oswald_factor(A, ctx.L_le)
    if aero.CD is not None:
        CD, CD0 = aero.CD, max(aero.CD - CL * CL / (math.pi * e * A), 1e-6)
    else:
        CD0 = aero.CD0
        CD = CD0 + CL * CL / (math.pi * e * A)
    ctx.put("CD_alpha", {"wing": 2.0 * CL * CLa / (math.pi * e * A)}, "parabolic polar",
            f"course eq. 6.25-6.26: 2 C_L C_L_alpha / (pi e A), e = {e:.3f}")
    return Trim(gamma, CL, alpha_e, e, CD, CD0)


# ------------------------------------------------------------------ aerodynamic centre
def static_stability(ctx: DatcomContext) -> AeroCentre:
    """The wing's aerodynamic centre, the tail arm and C_m_alpha (puts ``Cm_alpha``).

    The wing's a.c.: the MAC quarter chord (h0) for the lift and static-moment terms, as
    Digital DATCOM's CMALPH takes it for a straight-tapered wing above its aspect-ratio
    limit (and as reproduces sample problems 3 and 5); the DATCOM 4.1.4.2 chart a.c. at the
    flight Mach number (figures 4.1.4.2-26A/B; h0_chart, a fraction of the MAC aft of its
    leading edge) for C_m_q's x-bar and, through its shift with Mach, for C_m_u.
    C_m_alpha: course eq. 6.38-6.40 with Multhopp's body moment (eq. 6.42-6.43), or with the
    DATCOM wing-body the wing-body a.c. of DATCOM 4.3.2.1."""
    g, w, ht, M, S, c = ctx.geometry, ctx.w, ctx.ht, ctx.M, ctx.S, ctx.c
    lf = ctx.lift
    wb, a_wb = lf.wb, lf.a_wb
    h0_w = (w.x_ac - w.x_le_mac) / w.mac
    x_ac_w, xr_w, ac_warn = wing_aerodynamic_centre(w, M)
    h0_chart = (x_ac_w - w.x_le_mac) / w.mac
    ac_src = (f"wing a.c. by DATCOM 4.1.4.2 (figures 4.1.4.2-26A/B at M = {M:.3g}, Digital "
              f"DATCOM CMALPH): x_ac/c_r = {xr_w:.4f} from the root-chord apex, h0 = "
              f"{h0_chart:.4f} against the MAC quarter chord {h0_w:.4f}")
    x_cg = g.x_cg
    body_cma = body_pitching_moment(ctx)
    wb_warn: list[str] = []
    # the tail's a.c.: its MAC quarter chord, or the exposed tail's (datcom_variant 'digital')
    l_t = (lf.x_ac_h if lf.x_ac_h is not None else ht.x_ac) - x_cg if ht is not None else 0.0
    V_H = lf.S_h * l_t / (S * c)
    tail_cm = -lf.eta_h * V_H * lf.a_h * (1.0 - lf.de)
    cma_exp, cma_src = _experimental(ctx, "Cma_wb", a_wb * (x_cg - wb["x_ac"]) / c + body_cma
                                     if wb is not None else a_wb * (g.h - h0_w) + body_cma)
    if cma_exp is not None:
        ctx.put("Cm_alpha", {"wing_body": cma_exp, "horizontal_tail": tail_cm},
                "wing-body (experimental) + tail", cma_src + "; tail course eq. 6.38-6.40")
    elif wb is None and lf.curve_alpha is not None:
        # a two-panel wing alone on Digital's lift curve: its two panels' a.c. (DATCOM
        # 4.1.4.3 as CMALPH, wing_sideslip.two_panel_ac)
        from .wing_sideslip import two_panel_ac
        x_ac2, wb_warn = two_panel_ac(ctx)
        ctx.put("Cm_alpha", {"wing_body": a_wb * (x_cg - x_ac2) / c, "body": body_cma,
                             "horizontal_tail": tail_cm},
                "C_L_alpha (x_cg - x_ac)/c, two-panel a.c.", "DATCOM 4.1.4.3 as Digital "
                "DATCOM's CMALPH: the a.c. of the two panels (figures 4.1.4.2-26A/B, each "
                f"panel's weighted by its lift) at {x_ac2:.4g} m, with the slope of the wing's "
                "lift curve (DATCOM 4.1.3.3); the centre of pressure's travel with alpha "
                "(CMALPH's figures 4.1.4.3-21A to -24B) is not modelled; datcom_variant "
                "'digital'; tail course eq. 6.38-6.40", wb_warn)
    elif wb is None:
        # Cm_alpha = C_L_alpha,WB (h - h0) - eta V_H a_h (1 - d eps/d alpha) (course eq.
        # 6.38-6.40)
        ctx.put("Cm_alpha", {"wing_body": a_wb * (g.h - h0_w), "body": body_cma,
                             "horizontal_tail": tail_cm},
                "dC_m/dC_L C_L_alpha about the cg", "course eq. 6.38-6.40 with the body shift "
                "of the aerodynamic centre by Multhopp's method, eq. 6.42-6.43 (upwash ahead of "
                "the wing from the wing's horseshoe vortex), h0 the MAC quarter chord (the "
                + ac_src + ", is not used here)", wb_warn)
    else:
        wb_warn.append(
            "wing-body a.c.: the exposed wing's lift acts at its MAC quarter chord, as in "
            "Digital DATCOM's CMALPH for a straight-tapered wing above its aspect-ratio limit; "
            f"at DATCOM figure 4.1.4.2-26's a.c. (x_ac/c_re = {wb['xr_e']:.4f} against "
            f"{wb['xr_e_mac']:.4f}) x_ac,WB would be {wb['x_ac_chart']:.4g} m instead of "
            f"{wb['x_ac']:.4g} m (C_m_alpha,WB {a_wb * (x_cg - wb['x_ac_chart']) / c:+.4g} "
            f"instead of {a_wb * (x_cg - wb['x_ac']) / c:+.4g} per rad); sample problem 3 is "
            "reproduced with the MAC quarter chord (docs/datcom.md)")
        parts = wb["parts"]
        if ctx.aero.datcom_variant == "digital" and ctx.aero.fuselage_moment:
            _digital_wing_body_moment(ctx, parts, tail_cm, wb_warn)
            return AeroCentre(h0_w, x_ac_w, tuple(ac_warn), h0_chart, ac_src, l_t, V_H)
        ctx.put("Cm_alpha", {"wing_body": a_wb * (x_cg - wb["x_ac"]) / c, "body": body_cma,
                             "horizontal_tail": tail_cm},
                "C_L_alpha,WB (x_cg - x_ac,WB)/c + afterbody + tail",
                "DATCOM 4.3.2.1: x_ac,WB = sum of the nose (slender body, l_N - V_N/S_N), the "
                "wing-in-body (exposed MAC c/4) and body-due-to-wing (x'/c_re = "
                f"{wb['x_carryover']:.3f}, figures 4.3.2.1-36B/-37) lifts, each at its centre, "
                f"over C_L_alpha,WB: x_ac,WB = {wb['x_ac']:.4g} m (nose {parts['nose'][1]:.4g}, "
                f"wing {parts['wing_in_body'][1]:.4g}, carry-over "
                f"{parts['body_due_to_wing'][1]:.4g}); body: the afterbody behind the wing by "
                "Multhopp's method (course eq. 6.43; its forebody part is the nose term, not "
                "added twice); tail course eq. 6.38-6.40", wb_warn)
    return AeroCentre(h0_w, x_ac_w, tuple(ac_warn), h0_chart, ac_src, l_t, V_H)


def _digital_wing_body_moment(ctx: DatcomContext, parts: dict, tail_cm: float,
                              wb_warn: list[str]) -> None:
    """C_m_alpha with the DATCOM 4.3.1.2 wing-body as Digital DATCOM builds it (``datcom_variant
    = "digital"``; puts ``Cm_alpha``): the body-alone C_m_alpha of DATCOM 4.2.2.1
    (:func:`~flightdyn.datcom.body._body_alone`, slender body about the cg) plus the wing in
    the body K_W(B) C_L_alpha,e at the exposed MAC quarter chord and the body lift due to the
    wing K_B(W) C_L_alpha,e at x' (DATCOM 4.3.2.1, figures 4.3.2.1-36B/-37), and the tail.
    On sample problem 5 this reproduces Digital's printed wing-body CMA at alpha 0 within
    4 % (-1.80e-3 against -1.856e-3 per deg), where the nose term with Multhopp's afterbody
    gives -1.51e-3. Its change with alpha (at :func:`_moment_alpha`): the body's viscous
    crossflow of DATCOM 4.2.2.1 (:func:`~flightdyn.datcom.body._body_crossflow_cma`) and,
    with the section's DELTAY and CLMAX, K_W(B) times the exposed wing's change by its
    centre of pressure of DATCOM 4.1.4.3 (:func:`~flightdyn.datcom.wing_cp.wing_cma_change`),
    as Digital's BODYRT and CMALPH."""
    x_cg, c = ctx.x_cg, ctx.c
    body = _body_alone(ctx.f, ctx.S, c, x_cg)["Cma"]
    wing = sum(a * (x_cg - x) / c for k, (a, x) in parts.items() if k != "nose")
    comps = {"wing_body": wing, "body": body, "horizontal_tail": tail_cm}
    cp_how = "the wing's centre of pressure fixed (no section DELTAY and CLMAX)"
    aero, wb = ctx.aero, ctx.lift.wb
    alpha_m, alpha_how = _moment_alpha(ctx)
    cross, cross_how, w = _body_crossflow_cma(ctx.f, ctx.S, c, x_cg, alpha_m, ctx.M)
    comps["body"] += cross
    wb_warn += w
    if aero.section_delta_y is not None and aero.section_cl_max is not None:
        # DATCOM 4.1.4.3: the exposed wing's centre of pressure moving with alpha, times
        # K_W(B) as the wing's lift in the body
        alpha_w = alpha_m + ctx.w.incidence
        d, how, w = wing_cma_change(wb["exposed"], ctx.S, wb["a_e"], wb["xr_e_mac"], x_cg, c,
                                    alpha_w, aero.alpha_zero_lift, ctx.M,
                                    aero.section_delta_y, aero.section_cl_max)
        wb_warn += w
        if d is None:
            cp_how = how
        else:
            comps["wing_body"] += wb["K_WB"] * d
            cp_how = (f"plus K_W(B) times the exposed wing's C_m_alpha change with alpha, "
                      f"{wb['K_WB'] * d:+.4g}/rad, from its centre of pressure (DATCOM "
                      f"4.1.4.3, figures 4.1.4.3-21A to -24B-1, as Digital's CMALPH: {how})")
    ctx.put("Cm_alpha", comps,
            "body alone + wing in body + body due to wing + tail",
            "DATCOM 4.3.2.1 as Digital DATCOM builds it (datcom_variant 'digital'): the "
            f"body-alone C_m_alpha {body:.4g}/rad (DATCOM 4.2.2.1, slender body about the cg), "
            f"the wing in the body at the exposed MAC quarter chord "
            f"({parts['wing_in_body'][1]:.4g} m) and the body due to the wing at x' "
            f"({parts['body_due_to_wing'][1]:.4g} m, figures 4.3.2.1-36B/-37), {cp_how}; "
            f"{cross_how}{alpha_how}; "
            "tail course eq. 6.38-6.40", wb_warn)


def _moment_alpha(ctx: DatcomContext) -> tuple[float, str]:
    """The angle of attack [rad] of the wing-body moment's change with alpha: the trim
    alpha, or, when the deck gives its experimental wing-body lift C_L,WB(alpha) ($EXPRnn
    CLWB), the angle at which that lift plus the tail's is the trim C_L (on its rising
    part, :func:`~flightdyn.datcom._context.experimental_lift_alpha`), since Digital
    DATCOM's moment is at its schedule's angle while that C_L carries the measured lift.
    Returns (alpha, a phrase: empty for the trim alpha)."""
    found = experimental_lift_alpha(ctx, ctx.trim.CL, ctx.lift.tail_lift)
    if found is None:
        return ctx.trim.alpha_e, ""
    alpha, card = found
    return alpha, (f"; the moment's alpha {math.degrees(alpha):.3g} deg, where the "
                   f"experimental wing-body lift {card} plus the tail's is the trim C_L "
                   f"{ctx.trim.CL:.4g}")


# ------------------------------------------------------------------ speed derivatives
def speed_derivatives(ctx: DatcomContext) -> None:
    """C_L_u (Prandtl-Glauert, course eq. 6.46-6.47), C_D_u (the polar at M and M + dM,
    course eq. 6.48-6.49) and C_m_u (the a.c. shift with Mach, course eq. 6.50-6.51)."""
    w, ht, f, aero = ctx.w, ctx.ht, ctx.f, ctx.aero
    S, c, M, A, L_c2 = ctx.S, ctx.c, ctx.M, ctx.A, ctx.L_c2
    lf, tr, ce = ctx.lift, ctx.trim, ctx.centre
    wb, CL = lf.wb, tr.CL
    CL_u = M * M / (1.0 - M * M) * CL
    ctx.put("CL_u", {"wing_body": CL_u}, "Prandtl-Glauert", "course eq. 6.46-6.47")
    dM = 0.01
    if M + dM < 1.0:
        a_wp = lift.lift_curve_slope(A, L_c2, M + dM, aero.section_lift_slope) * w.area / S
        clp = CL * (lf.a_wb * a_wp / lf.a_w
                    + (lf.tail_lift * a_h_ratio(ht, M, dM, lf.tail_cl) if ht is not None
                       else 0.0)) / lf.CLa
        cd_p = tr.CD0 + clp * clp / (math.pi * tr.e * A)
        CD_u = M * (cd_p - tr.CD) / dM
    else:
        CD_u = 0.0
    ctx.put("CD_u", {"wing": CD_u}, "drag polar at M and M + dM",
            "course eq. 6.48-6.49 (C_L from eq. 6.32 at the same incidence, C_D from the polar "
            "6.25; no drag rise)", ["no compressibility drag rise is modelled"] if M > 0.6
            else [])
    # C_m_u = d C_m / d(u/V) = M d C_m/d M = -C_L M d(x_ac/c)/dM (course eq. 6.50-6.51: the
    # wing's a.c. at M and M + dM; x positive aft, so an aft shift with speed gives C_m_u < 0,
    # the tuck). The factor M makes it per unit u/V as C_D_u of eq. 6.48 (the summary prints
    # eq. 6.50 without it). With the DATCOM wing-body, the a.c. is the wing-body's (4.3.2.1),
    # which holds the exposed wing's chart a.c.
    mw: list[str] = []
    if M + dM < 1.0:
        if wb is not None:
            x0_u = wb["x_ac_chart"]
            x1_u = _wing_body_datcom(w, f, S, c, M + dM, aero.section_lift_slope,
                                     ctx.wing_body_radius)["x_ac_chart"]
            what_u = ("wing-body a.c. x_ac,WB (DATCOM 4.3.2.1 with the exposed wing's lift at "
                      "its chart a.c.)")
            mw += wb["ac_warnings"]
        else:
            x0_u = ce.x_ac_w
            x1_u, _, w_u = wing_aerodynamic_centre(w, M + dM)
            what_u = "wing a.c."
            mw += list(ce.ac_warn) + w_u
        dxdm = (x1_u - x0_u) / c / dM
        cm_u = -CL * M * dxdm + 0.0
        ctx.put("Cm_u", {"wing" if wb is None else "wing_body": cm_u}, "a.c. shift with Mach",
                f"course eq. 6.50-6.51: -C_L M d(x_ac/c)/dM, the {what_u} from DATCOM 4.1.4.2 "
                f"(figures 4.1.4.2-26A/B, x_ac/c_r against tan(Lambda_LE)/beta) at M = {M:.3g} "
                f"and M + {dM:g}: d(x_ac/c)/dM = {dxdm:+.4g} (x aft positive); the factor M "
                "makes it per unit u/V as C_D_u (eq. 6.48)", list(dict.fromkeys(mw)))
    else:
        ctx.put("Cm_u", {"wing": 0.0}, "not estimated", "course eq. 6.50-6.51 need M + dM < 1",
                ["Cm_u not estimated (transonic)"])


# ------------------------------------------------------------------ pitch rate
def pitch_rate_derivatives(ctx: DatcomContext) -> None:
    """C_L_q and C_m_q: wing (:func:`_wing_pitch_rate`, or :func:`_wing_body_pitch_rate`
    with the DATCOM wing-body), body (:func:`~flightdyn.datcom.body.body_pitch_rate`, with
    the DATCOM wing-body only) and tail: C_L_q,H = 2 C_L_alpha,H eta_H V_H (course section
    6.4.2), C_m_q,H = -2 C_L_alpha,H eta_H V_H l_t/c (course eq. 6.60)."""
    lf, ce, c = ctx.lift, ctx.centre, ctx.c
    wb, a_h, eta_h, V_H = lf.wb, lf.a_h, lf.eta_h, ce.V_H
    clq_h = 2.0 * a_h * eta_h * V_H
    K = ctx.aero.cmq_wing_factor
    kw = []
    if K is None:
        K = 0.7
        kw.append("K = 0.7, the constant Digital DATCOM uses for course Fig. 6.9 (subroutine "
                  "SUBPAW; no chart); give cmq_wing_factor in [aero] to change it")
    qw, clq_b, cmq_b, body_q_src = [], 0.0, 0.0, ""
    if wb is not None:
        clq_w, cmq_w, clq_src, cmq_src = _wing_body_pitch_rate(ctx, K)
        clq_b, cmq_b, body_q_src, qw = body_pitch_rate(ctx)
        kw.append("wing C_m_q: X_w from the cg to the exposed wing's a.c. of DATCOM figure "
                  "4.1.4.2-26 (C_L_q keeps the MAC quarter chord, as Digital DATCOM's SUBPAW "
                  "takes CMALPH's a.c. for C_L_q and a separate dC_m/dC_L, DYN(21), not traced, "
                  "for C_m_q); sample problem 5's wing-body C_m_q is then within 3 % of Digital "
                  "DATCOM's, the exposed wing alone 25 % below its wing alone (-0.0110 against "
                  "-0.01465/deg)")
    else:
        clq_w, cmq_w, clq_src, cmq_src = _wing_pitch_rate(ctx, K)
        if ctx.f:
            qw.append("wing: the body's C_L_q (DATCOM 7.1.1.1 body term) is not included "
                      "(wing_body_lift = 'course')")
    ctx.put("CL_q", {"wing": clq_w, "body": clq_b, "horizontal_tail": clq_h},
            "wing + body + tail",
            clq_src + body_q_src + "; tail 2 C_L_alpha,H eta_H V_H (course section 6.4.2)", qw)
    cmq_h = -2.0 * a_h * eta_h * V_H * ce.l_t / c
    ctx.put("Cm_q", {"wing": cmq_w, "body": cmq_b, "horizontal_tail": cmq_h},
            "wing + body + tail", cmq_src + body_q_src + "; tail eq. 6.60",
            kw + qw + (wb["ac_warnings"] if wb is not None else list(ce.ac_warn)))


def _wing_pitch_rate(ctx: DatcomContext, K: float) -> tuple[float, float, str, str]:
    """The wing's C_L_q and C_m_q (``wing_body_lift = "course"``): C_L_q,W = (1/2 + 2 X_w/c)
    C_L_alpha,W(M=0) (A + 2 cos L)/(A B + 2 cos L), B = sqrt(1 - M^2 cos^2 L) (DATCOM
    7.1.1.1, course section 6.4.2); C_m_q,W by course eq. 6.59 (DATCOM 7.1.1.2,
    :func:`~flightdyn.datcom.planform._wing_cmq`). Returns (C_L_q, C_m_q, the two sources)."""
    g, w, lf, ce = ctx.geometry, ctx.w, ctx.lift, ctx.centre
    S, c, M, A, L_c4, cosl = ctx.S, ctx.c, ctx.M, ctx.A, ctx.L_c4, ctx.cosl
    # X_w: distance from the cg to the wing's aerodynamic centre, positive for the a.c. aft
    # of the cg (DATCOM 7.1.1.1-2's x-bar; the course names it (h - h0) c without a sign
    # convention): a wing ahead of the cg loses lift in a nose-up pitch rate
    xw = (ce.h0_w - g.h) * c
    xw_m = (ce.h0_chart - g.h) * c        # C_m_q's x-bar (DATCOM 7.1.1.2) at the chart a.c.
    B_q = math.sqrt(1.0 - (M * cosl) ** 2)
    clq_w = (0.5 + 2.0 * xw / c) * lf.a_w0 * (A + 2.0 * cosl) / (A * B_q + 2.0 * cosl)
    clq_src = ("wing (1/2 + 2 X_w/c) C_L_alpha,W(M=0) (A + 2 cos L)/(A B + 2 cos L), "
               "B = sqrt(1 - M^2 cos^2 L), X_w from the cg to the wing a.c., positive aft "
               "(DATCOM 7.1.1.1, course section 6.4.2)")
    # the lift slope of eq. 6.59: for a wing alone (no body) Digital DATCOM evaluates DATCOM
    # 7.1.1.2 with the section slope c_l_alpha (a deck's CLALPA sqrt(1 - MACH(1)^2), the
    # incompressible value); with a body and the course's K_WB the wing's own (M = 0, on its
    # area): with the section slope there, sample problem 5 would give -0.0245/deg against
    # Digital DATCOM's -0.01465/deg (docs/datcom.md)
    if ctx.f is None:
        cla_q, what_q = ctx.aero.section_lift_slope, "the section lift slope c_l_alpha"
    else:
        cla_q, what_q = lf.a_w0 * S / w.area, "wing lift slope at M = 0"
    cmq_w0, mach_q = _wing_cmq(cla_q, A, L_c4, xw_m / c, B_q, K)
    cmq_w = cmq_w0 * mach_q * w.area / S * (w.mac / c) ** 2
    cmq_src = (f"wing course eq. 6.59 (DATCOM 7.1.1.2, K = {K:g}, {what_q} = {cla_q:.4f}/rad"
               f") times DATCOM's compressibility factor {mach_q:.3f}, X_w to the " + ce.ac_src)
    return clq_w, cmq_w, clq_src, cmq_src


def _wing_body_pitch_rate(ctx: DatcomContext, K: float) -> tuple[float, float, str, str]:
    """The wing-body's C_L_q and C_m_q by DATCOM 7.3.1.1-2: the exposed wing (its a.c., MAC,
    area, aspect ratio and sweep) times K_W(B) + K_B(W); its C_m_q (7.3.1.2) is the exposed
    wing's own, course eq. 6.59 (DATCOM 7.1.1.2) with X_w to the exposed wing's chart a.c.
    Returns (C_L_q, C_m_q, the two sources)."""
    wb, aero = ctx.lift.wb, ctx.aero
    S, c, M, x_cg = ctx.S, ctx.c, ctx.M, ctx.x_cg
    ex = wb["exposed"]
    A_q, c_q, L_q = ex.aspect_ratio, ex.mac, _sweep(ex, 0.25)
    a_q0 = lift.lift_curve_slope(A_q, _sweep(ex, 0.5), 0.0, aero.section_lift_slope) \
        * ex.area / S
    xw_q = ex.x_ac - x_cg          # C_L_q: the exposed MAC quarter chord (Digital's C(6))
    xw_m = wb["x_ac_e"] - x_cg     # C_m_q: DATCOM 7.1.1.2's x-bar at the chart a.c.
    cos_q = math.cos(L_q)
    B_qe = math.sqrt(1.0 - (M * cos_q) ** 2)
    kk = wb["K_WB"] + wb["K_BW"]
    clq_w = kk * (0.5 + 2.0 * xw_q / c_q) * a_q0 * (A_q + 2.0 * cos_q) \
        / (A_q * B_qe + 2.0 * cos_q) * c_q / c
    clq_src = (f"wing-body DATCOM 7.3.1.1: [K_W(B) + K_B(W)] = {kk:.4f} times the exposed "
               "wing's (1/2 + 2 X_w/c_e) C_L_alpha,e(M=0) (A_e + 2 cos L)/(A_e B + 2 cos L) "
               "(c_e/c), X_w from the cg to the exposed wing's a.c. (DATCOM 7.1.1.1, course "
               "section 6.4.2), at the exposed MAC quarter chord")
    # C_m_q of the exposed wing, course eq. 6.59 (DATCOM 7.1.1.2)
    cmq_w0, mach_q = _wing_cmq(a_q0 * S / ex.area, A_q, L_q, xw_m / c_q, B_qe, K)
    cmq_w = kk * cmq_w0 * mach_q * ex.area / S * (c_q / c) ** 2
    cmq_src = (f"wing-body DATCOM 7.3.1.2: [K_W(B) + K_B(W)] = {kk:.4f} times the exposed "
               f"wing's course eq. 6.59 (DATCOM 7.1.1.2, K = {K:g}, its lift slope at M = 0) "
               f"with DATCOM's compressibility factor {mach_q:.3f}, (S_e/S)(c_e/c)^2, X_w "
               f"to the exposed wing's a.c. x_ac/c_re = {wb['xr_e']:.4f} (DATCOM 4.1.4.2, "
               f"figures 4.1.4.2-26A/B at M = {M:.3g}; its MAC quarter chord "
               f"{wb['xr_e_mac']:.4f})")
    return clq_w, cmq_w, clq_src, cmq_src


# ------------------------------------------------------------------ alpha-dot
def alphadot_derivatives(ctx: DatcomContext) -> None:
    """C_L_alphadot and C_m_alphadot from the tail's downwash lag (course eq. 6.62-6.67; the
    wing terms are left out)."""
    lf, ce, c = ctx.lift, ctx.centre, ctx.c
    a_h, eta_h, V_H, de = lf.a_h, lf.eta_h, ce.V_H, lf.de
    ctx.put("CL_alphadot", {"horizontal_tail": 2.0 * a_h * eta_h * V_H * de},
            "tail downwash lag", "course eq. 6.62, 6.64 (wing term of eq. 6.63 is for "
            "triangular wings: not applied)")
    ctx.put("Cm_alphadot", {"horizontal_tail": -2.0 * a_h * eta_h * V_H * ce.l_t / c * de},
            "tail downwash lag", "course eq. 6.65-6.67 (wing term negligible, eq. 6.66)")
