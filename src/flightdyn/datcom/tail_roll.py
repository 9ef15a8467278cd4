"""The tail's roll-rate terms of the DATCOM-method estimate (:mod:`flightdyn.datcom.lateral`):
the fin's C_Y_p and C_n_p (DATCOM 7.4.2.1, 7.4.2.3) and the fin's and horizontal tail's C_l_p
(DATCOM 7.4.2.2) as Digital DATCOM applies them (``aero.datcom_variant = "digital"``, decks:
its CLRDER and SUBRYW, read for facts from the public-domain source), or the course's eq.
7.15, 7.25 and 7.35 (``"course"``, geometry files); and the roll-damping chart of DATCOM
7.1.2.2 shared with the wing.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..estimation import lift
from ._context import DatcomContext
from .charts import lookup
from .planform import _sweep


def roll_damping_chart(A: float, lam: float, L_c4: float, M: float,
                       kap: float) -> tuple[float, float, float, list[str]]:
    """beta C_l_p/kappa of a lifting surface on its own area and span from DATCOM figures
    7.1.2.2-20A..D (Digital DATCOM SUBRYW's tables, interpolated linearly in taper 0, 0.25,
    0.5, 1) at beta A/kappa and Lambda_beta = atan(tan L_c/4 / beta). Returns (value, beta
    A/kappa, Lambda_beta [deg], warnings)."""
    beta_m = math.sqrt(1.0 - M * M)
    Ab = beta_m * A / kap
    sweep_beta = math.degrees(math.atan(math.tan(L_c4) / beta_m))
    tapers = (0.0, 0.25, 0.5, 1.0)
    vals, pw = [], []
    for fig in ("7.1.2.2-20A", "7.1.2.2-20B", "7.1.2.2-20C", "7.1.2.2-20D"):
        v_, w_ = lookup(fig, Ab, sweep_beta)
        vals.append(v_)
        pw += w_
    return float(np.interp(min(max(lam, 0.0), 1.0), tapers, vals)), Ab, sweep_beta, pw


@dataclass(frozen=True)
class FinRollRate:
    """The fin's roll-rate terms and their sources (:func:`fin_roll_rate`)."""

    CY_p: float
    Cn_p: float
    CY_p_src: str
    Cn_p_src: str


def fin_roll_rate(ctx: DatcomContext) -> FinRollRate:
    """The fin's C_Y_p and C_n_p [per rad of p b/2V, stability axes].

    ``aero.datcom_variant = "digital"`` (decks): DATCOM 7.4.2.1 and 7.4.2.3 as Digital
    DATCOM CLRDER/SUBRYW apply them, with the fin's own side-force derivative (C_Y_beta)_V
    = -k_v C_L_alpha,F (1 + d sigma/d beta) eta_v S_F/S (DATCOM 5.3.1.1, figure
    5.3.1.1-22A..D),

        (C_Y_p)_V = 2 (C_Y_beta)_V (z cos alpha - l sin alpha - z_p)/b,
        (C_n_p)_V = -(2/b^2) (l cos alpha + z sin alpha)(z cos alpha - l sin alpha - z_p)
                    (C_Y_beta)_V,

    l, z the fin's MAC quarter chord aft of and above the cg in body axes and z_p = z (as
    Digital evaluates it: both terms from its one fin height), so both vanish at alpha = 0.
    ``"course"`` (geometry files): course eq. 7.15 and 7.35, 2 C_L_alpha,F (S_F/S) z_F/b and
    -2 C_L_alpha,F (S_F/S) l_F z_F/b^2 with the stability-axis arms (d sigma/d p neglected).
    """
    fn, b = ctx.fin, ctx.b
    if ctx.aero.datcom_variant == "digital":
        dz = fn.z_Fs - fn.z_F                      # z cos(alpha) - l sin(alpha) - z_p
        return FinRollRate(
            -2.0 * fn.k * dz / b, 2.0 * fn.k * fn.l_Fs * dz / b ** 2,
            "2 (C_Y_beta)_V (z cos alpha - l sin alpha - z_p)/b (DATCOM 7.4.2.1 as Digital "
            f"DATCOM applies it, z_p = z; z cos alpha - l sin alpha - z_p = {dz:.4g} m; "
            "datcom_variant 'digital')",
            "-2 (C_Y_beta)_V (l cos alpha + z sin alpha)(z cos alpha - l sin alpha - z_p)/b^2 "
            f"(DATCOM 7.4.2.3 as Digital DATCOM applies it, z_p = z; {dz:.4g} m; "
            "datcom_variant 'digital')")
    return FinRollRate(
        2.0 * fn.kr * fn.z_Fs / b, -2.0 * fn.kr * fn.l_Fs * fn.z_Fs / b ** 2,
        "2 C_L_alpha,F (S_F/S) z_F/b (course eq. 7.15; d sigma/d p neglected; "
        "datcom_variant 'course')",
        "-2 C_L_alpha,F (S_F/S) l_F z_F / b^2 (course eq. 7.35; datcom_variant 'course')")


@dataclass(frozen=True)
class TailRollDamping:
    """The fin's and horizontal tail's C_l_p [per rad] (:func:`fin_tail_roll_damping`)."""

    fin: float
    tail: float
    src: str
    warnings: list


def fin_tail_roll_damping(ctx: DatcomContext) -> TailRollDamping:
    """The tail's C_l_p [per rad of p b/2V, stability axes].

    ``aero.datcom_variant = "digital"`` (decks), DATCOM 7.4.2.2 as Digital DATCOM's CLRDER
    and SUBRYW evaluate it: the fin 2 (C_Y_beta)_V (z/b)((z - z_p)/b) with z = z_p cos
    alpha - l_p sin alpha the stability-axis height and z_p the body-axis one (0 at alpha =
    0), and the horizontal tail 0.5 (C_l_p)_H (S_H/S)(b_H/b)^2, (C_l_p)_H its own roll damping
    from the charts of DATCOM 7.1.2.2 (figures 7.1.2.2-20A..D, :func:`roll_damping_chart`,
    with the tail's section slope; the drag-due-to-lift term left out). ``"course"``: the fin
    -2 C_L_alpha,F (S_F/S)(z_F/b)^2 (course eq. 7.25), no tail term."""
    fn, b, ht, M = ctx.fin, ctx.b, ctx.ht, ctx.M
    if ctx.aero.datcom_variant != "digital":
        return TailRollDamping(-2.0 * fn.kr * (fn.z_Fs / b) ** 2, 0.0,
                               "fin -2 C_L_alpha,F (S_F/S) (z_F/b)^2 (course eq. 7.25; "
                               "datcom_variant 'course')", [])
    fin = -2.0 * fn.k * fn.z_Fs * (fn.z_Fs - fn.z_F) / b ** 2
    src = ("fin 2 (C_Y_beta)_V (z/b)((z - z_p)/b) (DATCOM 7.4.2.2 as Digital DATCOM CLRDER, "
           f"z - z_p = {fn.z_Fs - fn.z_F:.4g} m; datcom_variant 'digital')")
    if ht is None:
        return TailRollDamping(fin, 0.0, src, [])
    kap = ctx.lift.tail_cl / lift.TWO_PI
    chart_v, Ab, sb, tw = roll_damping_chart(ht.aspect_ratio, ht.taper_ratio, _sweep(ht, 0.25),
                                             M, kap)
    clp_h = chart_v * kap / math.sqrt(1.0 - M * M)
    tail = 0.5 * clp_h * (ht.area / ctx.S) * (ht.span / b) ** 2
    src += (f"; horizontal tail 0.5 (C_l_p)_H (S_H/S)(b_H/b)^2, (C_l_p)_H = {clp_h:.4f} per rad "
            f"on its own area and span (figures 7.1.2.2-20A..D at beta A/kappa = {Ab:.2f}, "
            f"Lambda_beta = {sb:.1f} deg; DATCOM 7.4.2.2 as Digital DATCOM SUBRYW)")
    return TailRollDamping(fin, tail, src, tw)
