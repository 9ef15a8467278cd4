"""DATCOM chart data: tables digitised from the public-domain USAF Digital DATCOM.

The tables are in ``flightdyn/datcom/data/``: the wing dihedral-effect charts (DATCOM
figures 5.1.2.1-27 to -30B, from Digital DATCOM's subroutine SUBLAT) and the wing
yaw-damping charts (figures 7.1.3.3-6 and -7, subroutine SUBRYW), copied from the project's
DATCOM reference set; and, in ``extra_tables.json``, read from the
Digital DATCOM source (arktools/aircraft-datcom, one subroutine per file; file, lines and
decoding of each table recorded there): roll damping (7.1.2.2-20A..D, -24), the body
side-force factor K_i (5.2.1.1-7), the wing-body dihedral factor K_f (5.2.2.1-26), the twist drag factors v and beta w
(4.1.5.2-42, -48), the body yawing-moment factors K_N (5.2.3.1-8A..C)
and K_R,l (5.2.3.1-9), the fin's effective-aspect-ratio factors (5.3.1.1-22A
to -22D) and the aileron yawing-moment factor (6.2.2.1-9); and, in ``wing_ac_tables.json``, the
subsonic wing aerodynamic centre x_ac/c_r (figures 4.1.4.2-26A/B, subroutine CMALPH); and, in
``rate_tables.json``, the wing rate charts: C_Y_p (7.1.2.1-9A..C) and the C_n_p twist term
(7.1.2.3-12) of subroutine SUBRYW, C_l_r (7.1.3.2-10, its sweep scales -10S/-10I, and the twist
term -11) of subroutine CLRDER; and, in ``suction_tables.json``, the wing drag-due-to-lift
inputs of subroutine CDRAG (DATCOM 4.1.5.2): the leading-edge suction parameter of figure
4.1.5.2-53B and the K_W(B) of figure 4.3.1.2-10A as tables, and figure 4.1.5.2-53A, which
Digital DATCOM codes as a polynomial fit (subroutine FIG53A), as its coefficients, evaluated by
:func:`suction_parameter_53a`; in ``lift_curve_tables.json``, the two-panel wings' lift
curve of subroutines WTLIFT and LIFTCF (figures 4.1.3.2-52, 4.1.3.3-56, -57); and, in
``cp_tables.json``, the wing's centre of pressure with alpha (DATCOM 4.1.4.3, figures
4.1.4.3-21A to -24B-1, subroutine CMALPH) and its alpha_CLmax (4.1.3.4-21A, -21B, -22,
subroutine WTLIFT), and the body's crossflow factors (4.2.1.2-35A, -35B, subroutine BODYRT). Labels
are Digital DATCOM's (1976 DATCOM figure numbering; its 7.1.2.2 is roll damping).

:func:`lookup` interpolates linearly on the chart's grid (axes sorted ascending) and
**never extrapolates silently**: an argument outside the grid is clamped to the edge and a
warning naming the chart, the argument and its range is returned with the value.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources

import numpy as np
from scipy.interpolate import RegularGridInterpolator

from ..frozen import deep_freeze

__all__ = ["Chart", "chart", "lookup", "CHARTS", "suction_parameter_53a", "suction_parameter"]

#: name -> (file, key, axis keys in the order of the values array)
CHARTS = {
    "5.1.2.1-27": ("clbeta_tables.json", "fig_5_1_2_1_27_ClbCL_sweep",
                   ("taper", "aspect_ratio", "sweep_c2_deg")),
    "5.1.2.1-28A": ("clbeta_tables.json", "fig_5_1_2_1_28A_K_M_Lambda",
                    ("A_over_cos_Lc2", "M_cos_Lc2")),
    "5.1.2.1-28B": ("clbeta_tables.json", "fig_5_1_2_1_28B_ClbCL_A", ("taper", "aspect_ratio")),
    "5.1.2.1-29": ("clbeta_tables.json", "fig_5_1_2_1_29_Clb_Gamma",
                   ("taper", "sweep_c2_deg", "aspect_ratio")),
    "5.1.2.1-30A": ("clbeta_tables.json", "fig_5_1_2_1_30A_K_M_Gamma",
                    ("A_over_cos_Lc2", "M_cos_Lc2")),
    "5.1.2.1-30B": ("clbeta_tables.json", "fig_5_1_2_1_30B_dClb_theta_tanLc4",
                    ("taper", "aspect_ratio")),
    "7.1.3.3-6": ("cnr_tables.json", "fig_7_1_3_3_6_intermediate",
                  ("x_bar_over_c", "sweep_c4_deg", "aspect_ratio")),
    "7.1.3.3-6D": ("cnr_tables.json", "fig_7_1_3_3_6D_Cnr_over_CL2", ("taper", "trade")),
    "7.1.3.3-7": ("cnr_tables.json", "fig_7_1_3_3_7_Cnr_over_CD0",
                  ("x_bar_over_c", "sweep_c4_deg", "aspect_ratio")),
    # extra_tables.json (Digital DATCOM SUBRYW, SUBLAT, LATFLP; Digital's figure numbers)
    "7.1.2.2-20A": ("extra_tables.json", "fig_7_1_2_2_20A_Clp_taper_0_0",
                    ("beta_A_over_kappa", "sweep_beta_deg")),
    "7.1.2.2-20B": ("extra_tables.json", "fig_7_1_2_2_20B_Clp_taper_0_25",
                    ("beta_A_over_kappa", "sweep_beta_deg")),
    "7.1.2.2-20C": ("extra_tables.json", "fig_7_1_2_2_20C_Clp_taper_0_5",
                    ("beta_A_over_kappa", "sweep_beta_deg")),
    "7.1.2.2-20D": ("extra_tables.json", "fig_7_1_2_2_20D_Clp_taper_1_0",
                    ("beta_A_over_kappa", "sweep_beta_deg")),
    "7.1.2.2-24": ("extra_tables.json", "fig_7_1_2_2_24_ClpCDL_over_CL2",
                   ("sweep_c4_deg", "aspect_ratio")),
    "5.2.1.1-7": ("extra_tables.json", "fig_5_2_1_1_7_K_i", ("zw_over_half_d",)),
    "5.2.2.1-26": ("extra_tables.json", "fig_5_2_2_1_26_K_f", ("A_over_cos_c2", "lf_over_b")),
    # wing drag due to lift with linear twist, DATCOM 4.1.5.2 (Digital DATCOM CDRAG)
    "4.1.5.2-42": ("extra_tables.json", "fig_4_1_5_2_42_v",
                   ("taper", "sweep_beta_deg", "beta_A")),
    "4.1.5.2-48": ("extra_tables.json", "fig_4_1_5_2_48_w",
                   ("taper", "sweep_beta_deg", "beta_A")),
    # body yawing moment, DATCOM 5.2.3.1 (Digital DATCOM SUBLAT): the K_N nomograph as
    # Digital chains it (8A -> 8B -> 8C), and K_R,l (Digital's closed form, stored exactly
    # as a two-point table in log10 Re_l)
    "5.2.3.1-8A": ("extra_tables.json", "fig_5_2_3_1_8A_KN_stage1",
                   ("lB2_over_SBS", "xm_over_lB")),
    "5.2.3.1-8B": ("extra_tables.json", "fig_5_2_3_1_8B_KN_stage2",
                   ("sqrt_h1_over_h2", "stage1")),
    "5.2.3.1-8C": ("extra_tables.json", "fig_5_2_3_1_8C_KN", ("h_over_w", "stage2")),
    "5.2.3.1-9": ("extra_tables.json", "fig_5_2_3_1_9_K_Rl", ("log10_Re_lB",)),
    "5.3.1.1-22A": ("extra_tables.json", "fig_5_3_1_1_22A_Av_B_over_Av", ("taper", "bv_over_2r1")),
    "5.3.1.1-22B": ("extra_tables.json", "fig_5_3_1_1_22B_Av_HB_over_Av_B",
                    ("x_over_cv", "minus_zh_over_bv")),
    "5.3.1.1-22C": ("extra_tables.json", "fig_5_3_1_1_22C_K_H", ("Sh_over_Sv",)),
    "5.3.1.1-22D": ("extra_tables.json", "fig_5_3_1_1_22D_k_v", ("bv_over_2r1",)),
    "6.2.2.1-9": ("extra_tables.json", "fig_6_2_2_1_9_K_aileron_yaw",
                  ("taper", "aspect_ratio", "eta_inboard")),
    # wing_ac_tables.json (Digital DATCOM CMALPH): x_ac/c_r from the root-chord leading edge
    "4.1.4.2-26A": ("wing_ac_tables.json", "fig_4_1_4_2_26A_xac_cr_subsonic",
                    ("taper", "A_tan_LE", "tan_LE_over_beta")),
    "4.1.4.2-26B": ("wing_ac_tables.json", "fig_4_1_4_2_26B_xac_cr_subsonic",
                    ("taper", "A_tan_LE", "beta_over_tan_LE")),
    # rate_tables.json (Digital DATCOM SUBRYW, CLRDER): wing C_Y_p, C_n_p twist term, C_l_r
    "7.1.2.1-9A": ("rate_tables.json", "fig_7_1_2_1_9A_CYp_trans", ("aspect_ratio",)),
    "7.1.2.1-9B": ("rate_tables.json", "fig_7_1_2_1_9B_CYp_change", ("sweep_c4_deg", "trans")),
    "7.1.2.1-9C": ("rate_tables.json", "fig_7_1_2_1_9C_CYp_over_CL", ("taper", "change")),
    "7.1.2.3-12": ("rate_tables.json", "fig_7_1_2_3_12_dCnp_dtheta", ("taper", "aspect_ratio")),
    "7.1.3.2-10": ("rate_tables.json", "fig_7_1_3_2_10_Clr_intermediate",
                   ("taper", "aspect_ratio")),
    "7.1.3.2-10S": ("rate_tables.json", "fig_7_1_3_2_10_UNITS", ("sweep_c4_deg",)),
    "7.1.3.2-10I": ("rate_tables.json", "fig_7_1_3_2_10_UNITI", ("sweep_c4_deg",)),
    "7.1.3.2-11": ("rate_tables.json", "fig_7_1_3_2_11_dClr_dtheta", ("taper", "aspect_ratio")),
    # suction_tables.json (Digital DATCOM CDRAG): drag due to lift with leading-edge suction
    "4.1.5.2-53B": ("suction_tables.json", "fig_4_1_5_2_53B_R", ("Z",)),
    "4.3.1.2-10A": ("suction_tables.json", "fig_4_3_1_2_10A_KWB", ("d_over_b",)),
    # lift_curve_tables.json (Digital DATCOM WTLIFT, LIFTCF): two-panel wings' lift curve
    "4.1.3.2-52": ("lift_curve_tables.json", "fig_4_1_3_2_52_CL_ratio_cranked", ("beta_A",)),
    "4.1.3.3-56": ("lift_curve_tables.json", "fig_4_1_3_3_56_CL_double_delta",
                   ("alpha_deg", "beta_tan_LE")),
    "4.1.3.3-57": ("lift_curve_tables.json", "fig_4_1_3_3_57_alpha_break", ("cot_LE",)),
    # cp_tables.json (Digital DATCOM CMALPH, WTLIFT): the wing's centre of pressure with
    # alpha (DATCOM 4.1.4.3) and its alpha_CLmax (DATCOM 4.1.3.4, high aspect ratio)
    "4.1.4.3-21A": ("cp_tables.json", "fig_4_1_4_3_21A_xcp1", ("delta_y",)),
    "4.1.4.3-21B": ("cp_tables.json", "fig_4_1_4_3_21B_C3", ("taper",)),
    "4.1.4.3-22A": ("cp_tables.json", "fig_4_1_4_3_22A_xcp2", ("aspect_ratio", "C3p1_A_tan_LE")),
    "4.1.4.3-22B": ("cp_tables.json", "fig_4_1_4_3_22B_stability_index", ("A_tan_LE", "taper")),
    "4.1.4.3-23A": ("cp_tables.json", "fig_4_1_4_3_23A_dxcp3", ("tan_ratio", "stability_index")),
    "4.1.4.3-24A": ("cp_tables.json", "fig_4_1_4_3_24A_aspect_ratio_index", ("A_cos_LE", "taper")),
    "4.1.4.3-24B-1": ("cp_tables.json", "fig_4_1_4_3_24B1_dxcp4",
                      ("tan_ratio", "aspect_ratio_index")),
    "4.1.3.4-21A": ("cp_tables.json", "fig_4_1_3_4_21A_CLmax_over_clmax",
                    ("delta_y", "sweep_le_deg")),
    "4.1.3.4-21B": ("cp_tables.json", "fig_4_1_3_4_21B_dalpha_CLmax", ("delta_y", "sweep_le_deg")),
    "4.1.3.4-22": ("cp_tables.json", "fig_4_1_3_4_22_dCLmax_mach",
                   ("sweep_le_deg", "delta_y", "mach")),
    # the body's viscous crossflow (DATCOM 4.2.1.2, 4.2.2.1; Digital DATCOM BODYRT)
    "4.2.1.2-35A": ("cp_tables.json", "fig_4_2_1_2_35A_eta", ("fineness",)),
    "4.2.1.2-35B": ("cp_tables.json", "fig_4_2_1_2_35B_cdc", ("M_sin_alpha",)),
}

#: the polynomial fit of figure 4.1.5.2-53A (Digital DATCOM FIG53A), in suction_tables.json
FIG53A_KEY = ("suction_tables.json", "fig_4_1_5_2_53A_R_fit")


@dataclass(frozen=True)
class Chart:
    """One digitised chart: its DATCOM figure, meaning, axes and interpolator."""

    figure: str
    meaning: str
    axes: tuple[str, ...]
    grids: tuple[tuple[float, ...], ...]
    source: str
    _interp: object

    def __call__(self, *args: float) -> tuple[float, list[str]]:
        return lookup(self.figure, *args)


@lru_cache(maxsize=None)
def _load(file: str) -> dict:
    text = resources.files("flightdyn.datcom").joinpath("data", file).read_text(encoding="utf-8")
    return deep_freeze(json.loads(text))


@lru_cache(maxsize=None)
def chart(figure: str) -> Chart:
    """The chart of a DATCOM figure number (keys of :data:`CHARTS`)."""
    file, key, axes = CHARTS[figure]
    d = _load(file)
    entry = d[key]
    src = d.get("source", "")
    if isinstance(src, dict):
        src = "; ".join(f"{k}: {v}" for k, v in src.items() if isinstance(v, str))
    grids = []
    values = np.asarray(entry["values"], dtype=float)
    for i, ax in enumerate(axes):
        g = np.asarray(entry[ax.split("(")[0]], dtype=float)
        order = np.argsort(g)
        values = np.take(values, order, axis=i)
        grids.append(tuple(float(v) for v in g[order]))
    interp = RegularGridInterpolator(tuple(np.asarray(g) for g in grids), values,
                                     method="linear", bounds_error=True)
    return Chart(figure, str(entry.get("meaning", "")), axes, tuple(grids), str(src), interp)


def lookup(figure: str, *args: float, extrapolate: tuple[str, ...] = ()
           ) -> tuple[float, list[str]]:
    """Value of a chart at ``args`` (in the chart's axis order) and the warnings.

    Arguments outside the chart are clamped to its edge, with a warning: DATCOM's charts
    do not cover them. The axes named in ``extrapolate`` are instead extrapolated linearly
    from the chart's last two grid lines, also with a warning: used only where Digital
    DATCOM extrapolates the same table (its TLINEX) and its sample output confirms it.
    """
    c = chart(figure)
    if len(args) != len(c.axes):
        raise ValueError(f"chart {figure} takes {len(c.axes)} arguments {c.axes}")
    point, warnings, outside = [], [], False
    for a, g, name in zip(args, c.grids, c.axes):
        lo, hi = g[0], g[-1]
        v = float(a)
        short = name.split('(')[0]
        if not math.isfinite(v):
            raise ValueError(f"DATCOM figure {figure}: {short} = {v} is not a finite number")
        if v < lo - 1e-12 or v > hi + 1e-12:
            if short in extrapolate:
                warnings.append(f"DATCOM figure {figure}: {short} = {v:.4g} is outside the "
                                f"chart ({lo:g} to {hi:g}); extrapolated linearly, as Digital "
                                "DATCOM does")
                outside = True
            else:
                warnings.append(f"DATCOM figure {figure}: {short} = {v:.4g} is outside the "
                                f"chart ({lo:g} to {hi:g}); the edge value is used")
                v = min(max(v, lo), hi)
        else:
            v = min(max(v, lo), hi)     # round-off within 1e-12 of an edge: on the edge
        point.append(v)
    interp = _extrapolator(figure) if outside else c._interp
    return float(np.asarray(interp(np.array([point])))[0]), warnings


@lru_cache(maxsize=None)
def _extrapolator(figure: str) -> RegularGridInterpolator:
    c = chart(figure)
    base = c._interp
    return RegularGridInterpolator(base.grid, base.values, method="linear",
                                   bounds_error=False, fill_value=None)


def suction_parameter_53a(rv: float, z: float) -> tuple[float, list[str]]:
    """Leading-edge suction parameter R of DATCOM figure 4.1.5.2-53A at the vortex Reynolds
    number ``rv`` and ``z`` = A lambda / cos(Lambda_LE), as Digital DATCOM's FIG53A computes it
    (fig53a.f lines 11-35): a fifth-degree polynomial in log10(RV) per curve (no constant
    term), linear between the curves in Z, the Z = 10 curve above it, negative values set to
    0. Returns the value and the warnings (Z < 0 is clamped to 0; RV above the figure's
    1.3e5, where Digital uses figure 53B instead, is evaluated with a warning)."""
    file, key = FIG53A_KEY
    d = _load(file)[key]
    zz = [float(v) for v in d["Z"]]
    coef = list(zip(*(d[k] for k in ("A", "B", "C", "D", "E"))))
    warnings: list[str] = []
    rv, z = float(rv), float(z)
    if rv <= 0.0:
        return 0.0, warnings
    if rv > float(d["RV_max"]):
        warnings.append(f"DATCOM figure 4.1.5.2-53A: RV = {rv:.4g} is above its range "
                        f"({d['RV_max']:g}); Digital DATCOM uses figure 53B there")
    if z < zz[0]:
        warnings.append(f"DATCOM figure 4.1.5.2-53A: Z = {z:.4g} is below the chart (0); the "
                        "edge value is used")
        z = zz[0]
    x = np.log10(rv)

    def curve(m: int) -> float:
        a, b, c, dd, e = coef[m]
        return float(a * x ** 5 + b * x ** 4 + c * x ** 3 + dd * x ** 2 + e * x)

    r = None
    for m in range(len(zz) - 1):
        if zz[m] <= z < zz[m + 1]:
            ym = curve(m)
            if abs(z - zz[m]) <= 0.001:
                r = ym
            else:
                r = ym + (z - zz[m]) / (zz[m + 1] - zz[m]) * (curve(m + 1) - ym)
            break
    if r is None:               # Z >= 10: the last curve (fig53a.f statement 1060)
        r = curve(len(zz) - 1)
    return max(r, 0.0), warnings


def suction_parameter(rv: float, z: float) -> tuple[float, list[str]]:
    """R of DATCOM figure 4.1.5.2-53 as Digital DATCOM's CDRAG picks it: figure 53A (the
    FIG53A fit) for RV <= 1.3e5, else the figure 53B table at Z (cdrag.f statements
    before 1030)."""
    file, key = FIG53A_KEY
    if float(rv) > float(_load(file)[key]["RV_max"]):
        return lookup("4.1.5.2-53B", z)
    return suction_parameter_53a(rv, z)
