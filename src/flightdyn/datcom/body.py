"""The fuselage in the DATCOM-method estimate (:mod:`flightdyn.datcom.estimate`): its
volume and sections, the apparent-mass factor, the body-alone and wing-body lift and
aerodynamic centre (DATCOM 4.2.1.1, 4.2.2.1, 4.3.1.2, 4.3.2.1), the body's yawing moment
(DATCOM 5.2.3.1, course eq. 7.56), and the body's contributions to the derivatives:

* C_m_alpha: Multhopp's body moment (course eq. 6.42-6.43), the afterbody only with the
  DATCOM wing-body (:func:`body_pitching_moment`);
* C_L_q, C_m_q: DATCOM 7.1.1.1-2 body terms (:func:`body_pitch_rate`);
* C_Y_beta: course eq. 7.48 (:func:`body_side_force`);
* C_l_beta: the K_f correction of the sweep term and the wing's vertical position, DATCOM
  5.2.2.1 (:func:`body_sweep_factor`, :func:`wing_position_dihedral`);
* C_n_beta: :func:`body_directional` (:func:`body_yawing_moment`).

Sources as in :mod:`flightdyn.datcom.estimate`.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ..estimation import lift
from ..geometry import LiftingSurface
from ._context import DEG, DatcomContext, _reynolds_per_length
from .charts import lookup
from .planform import _sweep, wing_aerodynamic_centre

__all__ = ["body_volume", "apparent_mass_factor", "body_yawing_moment"]


def body_volume(f) -> float:
    """Fuselage volume [m^3]: elliptic sections of width w(x) and height w(x) h/w."""
    x = np.linspace(0.0, f.length, 401)
    wx = np.asarray(f.width_at(x))
    return float(np.trapezoid(math.pi / 4.0 * wx * wx * f.height / f.width, x))


def apparent_mass_factor(fineness: float) -> float:
    """Munk's k2 - k1 for a prolate spheroid of fineness ratio l/d (Lamb, *Hydrodynamics*,
    6th ed., art. 373; Munk, NACA Report 184, 1924)::

        e = sqrt(1 - 1/f^2),  L = ln((1 + e)/(1 - e))
        alpha0 = 2 (1 - e^2)/e^3 (L/2 - e),  beta0 = 1/e^2 - (1 - e^2)/(2 e^3) L
        k1 = alpha0/(2 - alpha0),  k2 = beta0/(2 - beta0)
    """
    fr = max(float(fineness), 1.0001)
    e = math.sqrt(1.0 - 1.0 / (fr * fr))
    L = math.log((1.0 + e) / (1.0 - e))
    a0 = 2.0 * (1.0 - e * e) / e ** 3 * (0.5 * L - e)
    b0 = 1.0 / (e * e) - (1.0 - e * e) / (2.0 * e ** 3) * L
    return b0 / (2.0 - b0) - a0 / (2.0 - a0)


def _section_area(f, distance):
    """Cross-section area [m^2] at ``distance`` aft of the nose (elliptic, as body_volume)."""
    wx = np.asarray(f.width_at(distance))
    return math.pi / 4.0 * wx * wx * f.height / f.width


def _exposed_wing(w: LiftingSurface, y_cut: float) -> LiftingSurface:
    """The wing outboard of ``y_cut`` (the body side): panels cut there, apex at the exposed
    root leading edge (DATCOM's exposed panel, S_e, c_re, A_e)."""
    from ..geometry import Panel
    panels, y0, x_le = [], 0.0, w.x_apex
    for p in w.panels:
        y1 = y0 + p.span
        if y1 <= y_cut:
            x_le += p.span * math.tan(p.sweep_le)
        elif y0 >= y_cut:
            panels.append(p)
        else:
            frac = (y_cut - y0) / p.span
            c_cut = p.root_chord + (p.tip_chord - p.root_chord) * frac
            x_le += (y_cut - y0) * math.tan(p.sweep_le)
            panels.append(Panel(y1 - y_cut, c_cut, p.tip_chord, p.sweep_le, p.dihedral,
                                p.twist))
        y0 = y1
    return LiftingSurface(tuple(panels), x_le, w.z_apex, w.incidence, False, True, "wing")


def _body_alone(f, S: float, c: float, x_cg: float):
    """Body-alone lift and moment slopes (DATCOM 4.2.1.1, 4.2.2.1, as Digital DATCOM BODYRT
    evaluates them): slender-body lift up to x0, where the flow separates,

        C_L_alpha,B = 2 (k2 - k1) S0 / S,
        C_m_alpha,B = 2 (k2 - k1) [V(x0) - S0 (x0 - x_cg)] / (S c)     (about the cg)

    x0 = 0.378 l + 0.527 x1 (DATCOM 4.2.1.1; x1 where dS/dx is most negative, l if S never
    decreases), k2 - k1 Lamb's factor at the fineness l/d_max (the curve of DATCOM figure
    4.2.1.1-20). Returns a dict with these and the volume, its centroid, S_max, base area."""
    L = f.length
    xx = np.linspace(0.0, L, 801)
    Sx = _section_area(f, xx)
    dS = np.gradient(Sx, xx)
    x1 = float(xx[int(np.argmin(dS))]) if dS.min() < 0.0 else L
    x0 = min(L * (0.378 + 0.527 * x1 / L), L)
    S0 = float(np.interp(x0, xx, Sx))
    m = xx <= x0
    V0 = float(np.trapezoid(Sx[m], xx[m]))
    Smax = float(Sx.max())
    k = apparent_mass_factor(L / math.sqrt(4.0 * Smax / math.pi))
    xm = x_cg - f.x_nose
    vol = float(np.trapezoid(Sx, xx))
    return {"CLa": 2.0 * k * S0 / S, "Cma": 2.0 * k * (V0 - S0 * (x0 - xm)) / (S * c),
            "k": k, "x0": x0, "S0": S0, "volume": vol,
            "x_centroid": float(np.trapezoid(Sx * xx, xx)) / vol, "S_max": Smax,
            "S_base": max(float(Sx[-1]), 0.3 * Smax), "x_m": xm, "length": L}


def _body_crossflow_cma(f, S: float, c: float, x_cg: float, alpha: float, M: float
                        ) -> tuple[float, str, list[str]]:
    """The body's viscous-crossflow part of C_m_alpha [1/rad] at ``alpha`` (DATCOM 4.2.2.1,
    as Digital DATCOM's BODYRT): C_m = -2 sin(alpha)|sin(alpha)| eta c_dc
    integral_x0^l r (x - x_m) dx / (S c) aft of x0, where the slender-body lift ends
    (:func:`_body_alone`), r the half width, x_m the cg; eta from figure 4.2.1.2-35A at the
    fineness l/d_max, c_dc from figure 4.2.1.2-35B at M |sin alpha|; its local slope is
    -4 |sin alpha| cos(alpha) eta c_dc (integral)/(S c) (c_dc taken constant over the
    step). Returns (the slope, a phrase, warnings)."""
    b = _body_alone(f, S, c, x_cg)
    L, x0, xm = b["length"], b["x0"], b["x_m"]
    xx = np.linspace(x0, L, 401)
    r = 0.5 * np.asarray(f.width_at(xx))
    integral = float(np.trapezoid(r * (xx - xm), xx))
    fr = L / math.sqrt(4.0 * b["S_max"] / math.pi)
    eta, w1 = lookup("4.2.1.2-35A", fr)
    cdc, w2 = lookup("4.2.1.2-35B", M * abs(math.sin(alpha)))
    k = eta * cdc * integral / (S * c)
    slope = -4.0 * abs(math.sin(alpha)) * math.cos(alpha) * k
    how = (f"the body's viscous crossflow {slope:+.4g}/rad at alpha {math.degrees(alpha):.3g} "
           f"deg (DATCOM 4.2.2.1 as Digital's BODYRT: eta {eta:.3f}, figure 4.2.1.2-35A at "
           f"l/d {fr:.3g}; c_dc {cdc:.3f}, figure 4.2.1.2-35B; aft of x0 = {x0:.4g} m)")
    return slope, how, w1 + w2


def _wing_body_datcom(w: LiftingSurface, f, S: float, c: float, M: float, cla_sec: float,
                      body_radius: float | None = None):
    """Wing-body lift slope and aerodynamic centre by DATCOM 4.3.1.2 and 4.3.2.1.

    C_L_alpha,WB = [K_N + K_W(B) + K_B(W)] C_L_alpha,e S_e/S, i.e. the sum of

    * the nose ahead of the exposed root leading edge: C_L_alpha,N = 2 (k2 - k1) S_N/S
      (slender-body theory, Munk; DATCOM 4.2.1.1 for the nose as the body), acting at
      x_N = l_N - V_N/S_N from the nose tip (slender-body centre of pressure, DATCOM
      4.2.2.1; V_N the nose volume, S_N its base at the wing);
    * the wing in the presence of the body K_W(B) C_L_alpha,e S_e/S at the exposed panel's
      MAC quarter chord (``x_ac``; ``x_ac_chart`` has it at the DATCOM 4.1.4.2 a.c. at M,
      figures 4.1.4.2-26A/B for the exposed planform, :func:`wing_aerodynamic_centre`, whose
      x_ac/c_re is ``xr_e``);
    * the body lift due to the wing K_B(W) C_L_alpha,e S_e/S at x' aft of the exposed root
      leading edge (DATCOM 4.3.2.1, :func:`lift.body_carryover_centre`);

    K_W(B), K_B(W) of slender-body theory (NACA Report 1307, :func:`lift.wing_body_interference`)
    at d/b, d the body's equivalent diameter at the wing root quarter chord (or twice
    ``body_radius`` when given: a deck's SSPN - SSPNE, the body side where Digital DATCOM's
    exposed panel begins), b the span."""
    if body_radius is not None:
        d = 2.0 * float(body_radius)
    else:
        x_d = w.x_apex + 0.25 * w.panels[0].root_chord - f.x_nose
        d = math.sqrt(4.0 * float(_section_area(f, x_d)) / math.pi)
    tau = d / w.span
    kw, kb = lift.wing_body_interference(tau)
    e = _exposed_wing(w, 0.5 * d)
    A_e, lam_e = e.aspect_ratio, e.taper_ratio
    a_e = lift.lift_curve_slope(A_e, _sweep(e, 0.5), M, cla_sec) * e.area / S
    c_re = e.panels[0].root_chord
    l_N = e.x_apex - f.x_nose
    xx = np.linspace(0.0, l_N, 401)
    Sx = _section_area(f, xx)
    S_N = float(Sx[-1])
    V_N = float(np.trapezoid(Sx, xx))
    d_N = math.sqrt(4.0 * S_N / math.pi)
    k_n = apparent_mass_factor(l_N / d_N) if d_N > 0 else 0.0
    cla_n = 2.0 * k_n * S_N / S
    x_n = f.x_nose + l_N - (V_N / S_N if S_N > 0 else 0.0)
    xp = lift.body_carryover_centre(math.sqrt(1.0 - M * M) * A_e, A_e, lam_e,
                                    math.tan(_sweep(e, 0.0)), math.tan(_sweep(e, 0.25)), tau,
                                    w.span, d, c_re)
    x_bw = e.x_apex + xp * c_re
    x_ac_e, xr_e, ac_w = wing_aerodynamic_centre(e, M, "exposed wing")
    parts = {"nose": (cla_n, x_n), "wing_in_body": (kw * a_e, e.x_ac),
             "body_due_to_wing": (kb * a_e, x_bw)}
    cla = sum(v for v, _ in parts.values())
    x_ac = sum(v * x for v, x in parts.values()) / cla
    x_ac_chart = x_ac + kw * a_e * (x_ac_e - e.x_ac) / cla
    return {"CLa": cla, "x_ac": x_ac, "parts": parts, "K_WB": kw, "K_BW": kb,
            "K_N": cla_n / a_e, "d_b": tau, "exposed": e, "a_e": a_e, "d": d,
            "k_nose": k_n, "x_carryover": xp, "x_ac_e": x_ac_e, "xr_e": xr_e,
            "xr_e_mac": (e.x_ac - e.x_apex) / c_re, "x_ac_chart": x_ac_chart,
            "ac_warnings": ac_w}


def body_yawing_moment(f, x_cg: float, S: float, b: float,
                       reynolds_per_length: float) -> dict[str, Any]:
    """Body contribution to C_n_beta [per rad] by DATCOM 5.2.3.1, course eq. 7.56::

        C_n_beta,B = -(180/pi) K_N K_R,l (S_BS/S)(l_B/b)

    K_N [per deg] from the nomograph of figure 5.2.3.1-8, entered (as Digital DATCOM's
    SUBLAT chains its three tables 8A -> 8B -> 8C, extra_tables.json) with l_B^2/S_BS and
    x_m/l_B (x_m the moment reference, the cg, aft of the nose), then sqrt(h1/h2) (body
    depths at l_B/4 and 3 l_B/4), then h/w (maximum depth over maximum width); K_R,l from
    figure 5.2.3.1-9, the body-length Reynolds number Re_l = (Re/l) l_B, which Digital
    DATCOM evaluates as K_R,l = 1 + ln(Re_l/1e6)/4.86. S_BS is the body's projected side
    area: the fuselage's ``side_area`` when given, else the depth distribution (the width
    sections scaled by h/w, as this package's sections are elliptic of constant h/w)
    integrated, else :attr:`Fuselage.side_area_estimate`. Arguments outside the figures are
    clamped with a warning (:func:`lookup`)."""
    L = f.length
    h_w = f.height / f.width
    if f.side_area is not None:
        sbs, how = f.side_area, "given"
    elif f.sections is not None:
        stations, widths = zip(*f.sections)
        sbs, how = h_w * float(np.trapezoid(widths, stations)), "the sections' depth integrated"
    else:
        sbs, how = f.side_area_estimate, "straight nose and tail tapers"
    h1, h2 = (float(f.width_at(q * L)) * h_w for q in (0.25, 0.75))
    ws: list[str] = []
    if h2 <= 0.0:
        ws.append("body yawing moment: the body depth at 3 l_B/4 is zero; sqrt(h1/h2) is "
                  "taken at the chart's edge")
        r12 = float("inf")
    else:
        r12 = math.sqrt(h1 / h2)
    xm_l = (x_cg - f.x_nose) / L
    s1, w1 = lookup("5.2.3.1-8A", L * L / sbs, xm_l)
    s2, w2 = lookup("5.2.3.1-8B", min(r12, 1e6), s1)
    kn, w3 = lookup("5.2.3.1-8C", h_w, s2)
    re_l = reynolds_per_length * L
    krl, w4 = lookup("5.2.3.1-9", math.log10(re_l))
    ws += w1 + w2 + w3 + w4
    cnb = -kn * krl * (sbs / S) * (L / b) / DEG
    return {"Cn_beta": cnb, "K_N": kn, "K_Rl": krl, "Re_l": re_l, "S_BS": sbs,
            "S_BS_how": how, "lB2_over_SBS": L * L / sbs, "xm_over_lB": xm_l,
            "sqrt_h1_over_h2": r12, "h_over_w": h_w, "stages": (s1, s2), "warnings": ws}


# ------------------------------------------------------------------ contributions
def body_pitching_moment(ctx: DatcomContext) -> float:
    """The body's C_m_alpha [per rad] by Multhopp's method (course eq. 6.42-6.43): the
    whole body with the course's K_WB wing-body, the afterbody only with the DATCOM 4.3.1.2
    wing-body (whose a.c. carries the nose and the body under the wing); 0 without a
    fuselage or with ``aero.fuselage_moment`` off."""
    w, ht, f, aero = ctx.w, ctx.ht, ctx.f, ctx.aero
    lf = ctx.lift
    wb, de, S, c = lf.wb, lf.de, ctx.S, ctx.c
    dh_body, body_cma = 0.0, 0.0
    x_tail_or_end = ht.x_ac if ht is not None else f.x_nose + f.length if f else 0.0
    if f is not None and aero.fuselage_moment and wb is None:
        xs, ws = f.width_distribution()
        body_cma, dh_body = lift.fuselage_ac_shift(
            xs, ws, x_wing_le=w.x_apex, x_wing_te=w.x_apex + w.panels[0].root_chord,
            x_wing_ac=w.x_ac, x_tail_ac=x_tail_or_end,
            de_dalpha=de, wing_lift_slope=lf.a_w, area=S,
            span=w.span, chord=c)
        body_cma = -lf.k_wb * lf.a_w * dh_body
    elif f is not None and aero.fuselage_moment:
        # DATCOM's wing-body a.c. carries the nose (= Multhopp's forebody term without the
        # wing's upwash: the nose lift 2 (k2 - k1) q alpha S_N at l_N - V_N/S_N has the
        # moment 2 (k2 - k1) q alpha V_N about the wing, Multhopp's forebody sum) and the
        # body under the wing (K_B(W)); only the afterbody behind the exposed root trailing
        # edge, in the wing's downwash, is left to Multhopp's method (course eq. 6.43)
        ex = wb["exposed"]
        x_te = ex.x_apex + ex.panels[0].root_chord
        xs, ws = f.width_distribution()
        if x_te < x_tail_or_end and x_te < xs[-1]:
            aft = [(x, wd) for x, wd in zip(xs, ws) if x > x_te]
            xs_a = [x_te] + [x for x, _ in aft]
            ws_a = [float(np.interp(x_te, xs, ws))] + [wd for _, wd in aft]
            body_cma, _ = lift.fuselage_ac_shift(
                xs_a, ws_a, x_wing_le=ex.x_apex, x_wing_te=x_te, x_wing_ac=ex.x_ac,
                x_tail_ac=x_tail_or_end, de_dalpha=de, wing_lift_slope=lf.a_wb, area=S,
                span=w.span, chord=c)
    return body_cma


def body_pitch_rate(ctx: DatcomContext) -> tuple[float, float, str, list[str]]:
    """The body's C_L_q and C_m_q [per rad] by DATCOM 7.1.1.1-2 as Digital DATCOM's DYNBOD
    evaluates them (with the DATCOM wing-body only)::

        C_L_q,B = 2 C_L_alpha,B (1 - x_m/l_B)
        C_m_q,B = 2 C_m_alpha,B [(1 - x_m/l_B)^2 - V_B/(S_max l_B) (x_c/l_B - x_m/l_B)]
                  / (1 - x_m/l_B - V_B/(S_max l_B))

    with the body-alone slopes of DATCOM 4.2.1.1/4.2.2.1 (:func:`_body_alone`), times
    (S_b/S)(l_B/c)^2. Returns (C_L_q,B, C_m_q,B, provenance text, warnings)."""
    f, S, c, x_cg = ctx.f, ctx.S, ctx.c, ctx.x_cg
    qw: list[str] = []
    bd = _body_alone(f, S, c, x_cg)
    lb, xm_l = bd["length"], bd["x_m"] / bd["length"]
    vr = bd["volume"] / (bd["S_max"] * lb)
    conv = bd["S_base"] / S * (lb / c) ** 2
    clq_b = 2.0 * bd["CLa"] * (1.0 - xm_l) * conv
    den_q = 1.0 - xm_l - vr
    cmq_b = (2.0 * bd["Cma"] * ((1.0 - xm_l) ** 2 - vr * (bd["x_centroid"] / lb - xm_l))
             / den_q) * conv if abs(den_q) > 1e-9 else 0.0
    if cmq_b > 0.0:
        # a positive (anti-damping) body C_m_q means the method is outside its range:
        # DATCOM gives it for nose-cylinder bodies, and its denominator 1 - x_m/l -
        # V/(S_max l) changes sign for a strongly tapering fuselage
        qw.append(f"body C_m_q left out: DATCOM's body pitch-damping method (nose-cylinder "
                  f"bodies) gives {cmq_b:+.3g} (denominator {den_q:.3g}) for this fuselage, "
                  "outside its range")
        cmq_b = 0.0
    body_q_src = (
        "; body DATCOM 7.1.1.1-2 (Digital DATCOM DYNBOD): C_L_q,B = 2 C_L_alpha,B "
        "(1 - x_m/l_B), C_m_q,B = 2 C_m_alpha,B [(1 - x_m/l_B)^2 - V_B/(S_max l_B) (x_c/l_B "
        "- x_m/l_B)] / (1 - x_m/l_B - V_B/(S_max l_B)), body-alone slopes of DATCOM "
        f"4.2.1.1/4.2.2.1 (C_L_alpha,B = {bd['CLa']:.4g}, C_m_alpha,B = {bd['Cma']:.4g} "
        "per rad), times (S_b/S)(l_B/c)^2")
    qw.append("body pitch-rate terms: the reference conversion (S_b/S)(l_B/c)^2 of body-"
              "alone slopes already on S is Digital DATCOM's (DYNBOD); it is what reproduces "
              "its sample problem 5, not checked against the DATCOM text")
    return clq_b, cmq_b, body_q_src, qw


def body_side_force(ctx: DatcomContext) -> tuple[float, list[str]]:
    """The body's C_Y_beta [per rad], -2 K_i S_0/S (course eq. 7.48; K_i of DATCOM figure
    5.2.1.1-7); (0, []) without a fuselage. Returns (value, warnings)."""
    f, S = ctx.f, ctx.S
    cy_b_body, bw = 0.0, []
    if f is not None:
        # x0 from x1 (DATCOM 4.2.1.1 fit, x0/l = 0.378 + 0.527 x1/l; x1 where dS/dx is most
        # negative); S0 the cross-section there (course eq. 7.48)
        xx = np.linspace(0.0, f.length, 401)
        S_x = math.pi / 4 * np.asarray(f.width_at(xx)) ** 2 * f.height / f.width
        x1 = float(xx[int(np.argmin(np.gradient(S_x, xx)))])
        x0 = f.length * (0.378 + 0.527 * x1 / f.length)
        S0 = float(np.interp(x0, xx, S_x))
        # K_i of DATCOM figure 5.2.1.1-7 against z_w/(d/2), z positive up as in DATCOM
        # (a low wing is z < 0); the sign convention of the table is not verified
        K_i, wi = lookup("5.2.1.1-7", -ctx.Z_w / (0.5 * f.equivalent_diameter))
        bw += wi + [f"body: K_i = {K_i:.3f} (DATCOM figure 5.2.1.1-7, Digital DATCOM SUBLAT; "
                    "the sign of its z_w argument is not verified)"]
        cy_b_body = -2.0 * K_i * S0 / S
    return cy_b_body, bw


def body_sweep_factor(ctx: DatcomContext) -> tuple[float, list[str], str]:
    """The body's correction K_f of the wing's sweep term in C_l_beta (DATCOM 5.2.2.1,
    figure 5.2.2.1-26, Digital DATCOM SUBLAT); (1, [], "") without a fuselage. Returns
    (K_f, warnings, provenance text)."""
    w, f, A, L_c2 = ctx.w, ctx.f, ctx.A, ctx.L_c2
    kf, w7, kf_txt = 1.0, [], ""
    if f is not None:
        # DATCOM 5.2.2.1: the body's correction K_f of the sweep term (figure 5.2.2.1-26,
        # Digital DATCOM SUBLAT), l_f from the nose to the wing tip's half chord
        tip_le = w.x_apex + sum(p.span * math.tan(p.sweep_le) for p in w.panels)
        l_f = tip_le + 0.5 * w.panels[-1].tip_chord - f.x_nose
        kf, w7 = lookup("5.2.2.1-26", A / math.cos(L_c2), l_f / w.span)
        kf_txt = (f"; with the fuselage, the sweep term times K_f = {kf:.3f} (DATCOM 5.2.2.1, "
                  f"figure 5.2.2.1-26 at A/cos L_c/2 = {A / math.cos(L_c2):.3f}, l_f/b = "
                  f"{l_f / w.span:.3f}, l_f from the nose to the wing tip's half chord)")
    return kf, w7, kf_txt


def wing_position_dihedral(ctx: DatcomContext) -> float:
    """The wing's vertical position on the body in C_l_beta [per rad], 1.2 sqrt(A) (z_w/b)
    (2d/b) per deg (DATCOM 5.2.2.1): + for a low wing (z_w > 0); 0 without a fuselage."""
    w, f, A = ctx.w, ctx.f, ctx.A
    clb_zw = 0.0
    if f is not None:
        # wing vertical position on the body (DATCOM 5.2.2.1): + for a low wing (z_w > 0)
        clb_zw = 1.2 * math.sqrt(A) / 57.3 * (ctx.Z_w / w.span) * (2.0 * f.equivalent_diameter
                                                                   / w.span) / DEG
    return clb_zw


def body_directional(ctx: DatcomContext) -> tuple[float, str, list[str]]:
    """The body's C_n_beta [per rad] by the K_N nomograph (course eq. 7.56, DATCOM 5.2.3.1,
    :func:`body_yawing_moment`); (0, "no fuselage", []) without one. Returns (value,
    provenance text, warnings)."""
    f = ctx.f
    cnb_body, nb_src, nbw = 0.0, "no fuselage", []
    if f is not None:
        rn_l, rn_txt = _reynolds_per_length(ctx.condition, ctx.V0, ctx.reynolds_per_length)
        nb = body_yawing_moment(f, ctx.x_cg, ctx.S, ctx.b, rn_l)
        cnb_body, nbw = nb["Cn_beta"], nb["warnings"]
        nb_src = (f"body -(180/pi) K_N K_R,l (S_BS/S)(l_B/b) (course eq. 7.56, DATCOM 5.2.3.1): "
                  f"K_N = {nb['K_N']:.5f} per deg from figure 5.2.3.1-8 (l_B^2/S_BS = "
                  f"{nb['lB2_over_SBS']:.3f}, x_m/l_B = {nb['xm_over_lB']:.3f}, sqrt(h1/h2) = "
                  f"{nb['sqrt_h1_over_h2']:.3f}, h/w = {nb['h_over_w']:.3f}), K_R,l = "
                  f"{nb['K_Rl']:.3f} from figure 5.2.3.1-9 at Re_l = {nb['Re_l']:.3g} "
                  f"({rn_txt}), S_BS = {nb['S_BS']:.4g} m^2 ({nb['S_BS_how']})")
    return cnb_body, nb_src, nbw
