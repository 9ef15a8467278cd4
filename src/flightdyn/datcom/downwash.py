"""Downwash at an aft tail by DATCOM 4.4.1's vortex-sheet method, the method Digital DATCOM's
DWASH applies by default (its TWASH = 2 option is the empirical closed form of
:func:`flightdyn.estimation.lift.downwash_gradient`, which the course uses).

The wing's trailing vortex sheet is replaced by a pair of vortices of the effective span
(DATCOM 4.4.1, USAF Stability and Control DATCOM, Hoak et al., 1978 revision):

1. effective aspect ratio A_eff and span b_eff of the wing (figure 4.4.1-66) against
   alpha/alpha_CLmax, the taper ratio and the quarter-chord sweep
   (:func:`effective_aspect_ratio`);
2. the downwash gradient in the plane of the vortices, d eps/d alpha at the tail's distance
   (figure 4.4.1-67, :func:`vortex_plane_gradient`), with the wing's lift-curve slope at the
   flight Mach number (its compressibility);
3. the vortices' height above the wing root chord at the tail and their lateral spacing
   b_v there, the sheet partly rolled up (DATCOM 4.4.1's vortex-sheet relations, the
   roll-up distance 0.56 A/C_L);
4. the average downwash over the tail's span against the tail's height above the vortices
   and b_H/b_v (figure 4.4.1-68B, :func:`span_average_factor`).

eps(alpha) is the integral of the vortex-plane gradient from the zero-lift angle times the
span-average factor at alpha; d eps/d alpha is its slope (:func:`vortex_downwash`). SI and
radians throughout.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from .body import _exposed_wing, _section_area
from .planform import _sweep

__all__ = ["FIG_4_4_1_68B", "VortexDownwash", "effective_aspect_ratio", "exposed_tail",
           "span_average_factor", "tail_vortex_downwash", "vortex_downwash",
           "vortex_plane_gradient"]

#: Figure 4.4.1-68B (DATCOM 4.4.1, "average downwash acting on an aft lifting surface at low
#: speeds"): the ratio of the tail's span-average downwash to that in the plane of the
#: vortices, against a/(b_v/2) (rows; a the tail's height above the vortices) and b_H/b_v
#: (columns), as tabulated in Digital DATCOM's DWASH (its X157B1, X157B2, Y4157B).
FIG_4_4_1_68B = {
    "a_over_half_bv": (0.0, 0.2, 0.6, 1.0),
    "bh_over_bv": (0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.833, 1.0, 1.1, 1.2, 1.3, 1.4, 1.5),
    "ratio": (
        (1.0, 1.03, 1.068, 1.11, 1.176, 1.26, 1.36, 1.34, 1.20, 1.11, 1.0, 0.88, 0.74, 0.6),
        (0.96, 0.96, 0.965, 0.976, 0.98, 1.016, 1.036, 1.04, 0.946, 0.88, 0.8, 0.69, 0.58,
         0.46),
        (0.74, 0.73, 0.72, 0.71, 0.69, 0.67, 0.644, 0.638, 0.582, 0.56, 0.52, 0.48, 0.44,
         0.4),
        (0.5, 0.5, 0.5, 0.49, 0.476, 0.46, 0.448, 0.44, 0.4, 0.372, 0.352, 0.32, 0.3,
         0.27),
    ),
}


@dataclass(frozen=True)
class VortexDownwash:
    """The downwash at the tail by DATCOM 4.4.1's vortex-sheet method at one angle of attack
    (:func:`vortex_downwash`)."""

    eps: float               #: downwash angle at the tail [rad]
    de_dalpha: float         #: its slope d eps / d alpha
    de_vortex: float         #: d eps/d alpha in the plane of the vortices (figure 4.4.1-67)
    span_factor: float       #: the tail's span average over that (figure 4.4.1-68B)
    A_eff: float             #: effective aspect ratio (figure 4.4.1-66)
    b_eff: float             #: effective span [m]
    b_v: float               #: vortex spacing at the tail [m]
    height: float            #: tail height above the vortices [m]
    distance: float          #: from the wing's quarter chord at b_eff/2 to the tail [m]


def effective_aspect_ratio(A: float, taper: float, sweep_c4: float,
                           alpha_ratio: float) -> tuple[float, float]:
    """(A_eff/A, b_eff/b) of figure 4.4.1-66 (DATCOM 4.4.1), in the closed form Digital
    DATCOM's DWASH evaluates the chart by::

        k = 1.4 - cos L + 0.04 tan L
        A_eff/A = 1                                  for alpha_ratio < 0.4/k
                = lam/3 + (1 - lam/3)(1.4 - k alpha_ratio)  above
        b_eff/b = 2 (A_eff/A) / (1 + lam + (A_eff/A)(1 - lam))

    with L the quarter-chord sweep, lam the taper ratio and alpha_ratio =
    (alpha - alpha_0)/(alpha_CLmax - alpha_0). ``A`` is not used (the ratios only)."""
    del A
    k = 1.4 - math.cos(sweep_c4) + 0.04 * math.tan(sweep_c4)
    r = abs(float(alpha_ratio))
    ratio = 1.0 if r < 0.4 / k else taper / 3.0 + (1.0 - taper / 3.0) * (1.4 - k * r)
    return ratio, 2.0 * ratio / (1.0 + taper + ratio * (1.0 - taper))


def vortex_plane_gradient(lift_slope: float, A_eff: float, two_l_over_b: float) -> float:
    """d eps/d alpha in the plane of the vortices at a distance l aft (figure 4.4.1-67,
    DATCOM 4.4.1), as Digital DATCOM's DWASH evaluates the chart::

        d0 = 1.62 C_L_alpha / (pi A_eff)           (far downstream)
        t  = 2 l/b + sqrt((sqrt(1 + 4/A_eff^2) - 1)/2)
        d eps/d alpha = d0 + (1 - d0) / (A_eff t sqrt(1 + t^2))

    ``lift_slope`` the wing's C_L_alpha [1/rad] at the flight Mach number (the chart's
    compressibility enters through it), ``two_l_over_b`` the distance over the semispan."""
    if A_eff <= 0.0:
        raise InputError(f"the effective aspect ratio must be positive, got {A_eff!r}",
                         field="wing")
    d0 = 1.62 * lift_slope / (math.pi * A_eff)
    t = two_l_over_b + math.sqrt(0.5 * (math.sqrt(1.0 + 4.0 / (A_eff * A_eff)) - 1.0))
    return d0 + (1.0 - d0) / (A_eff * t * math.sqrt(1.0 + t * t))


def span_average_factor(a_over_half_bv: float, bh_over_bv: float) -> float:
    """Figure 4.4.1-68B (DATCOM 4.4.1): the tail's span-average downwash over that in the
    plane of the vortices, bilinear in the table :data:`FIG_4_4_1_68B`, clamped to its edges
    (as Digital DATCOM reads it) and not below 0."""
    t = FIG_4_4_1_68B
    ra, rb = np.asarray(t["a_over_half_bv"]), np.asarray(t["bh_over_bv"])
    z = np.asarray(t["ratio"])
    a = min(max(abs(a_over_half_bv), ra[0]), ra[-1])
    b = min(max(bh_over_bv, rb[0]), rb[-1])
    col = np.array([np.interp(b, rb, row) for row in z])
    return max(float(np.interp(a, ra, col)), 0.0)


def _vortex_state(alpha_w: float, *, alpha_0: float, lift_slope: float, A: float,
                  taper: float, taper_theory: float, sweep_c4: float, tan_le: float,
                  semispan: float, root_chord: float, tip_chord: float, dihedral_rise,
                  arm: float, tail_height: float, tail_span: float,
                  alpha_ratio: float) -> tuple[float, float, float, float, float, float, float]:
    """At the wing angle ``alpha_w`` (from the root chord): (d eps/d alpha at the vortex
    plane, A_eff, b_eff, b_v, height, distance, span factor) by DATCOM 4.4.1 (module
    docstring)."""
    ra, rb = effective_aspect_ratio(A, taper, sweep_c4, alpha_ratio)
    A_eff, b_eff = A * ra, 2.0 * semispan * rb
    dv = vortex_plane_gradient(lift_slope, A_eff, arm / semispan)
    CL = lift_slope * (alpha_w - alpha_0)
    y_v = 0.5 * b_eff
    c_v = root_chord + (tip_chord - root_chord) * y_v / semispan
    # from the wing's quarter chord at b_eff/2 (where the vortex leaves the wing) to the
    # tail; ``arm`` runs from the root chord's trailing edge
    x = arm + root_chord - (y_v * tan_le + 0.25 * c_v)
    height = tail_height - x * (alpha_w - 0.41 * CL / (math.pi * A_eff)) - dihedral_rise(y_v)
    b_ru = (0.78 + 0.10 * (taper_theory - 0.40) + 0.003 * math.degrees(sweep_c4)) * b_eff
    if CL == 0.0:
        b_v = b_eff
    else:
        e_ru = 0.56 * A / CL          # roll-up distance over the semispan
        b_v = b_eff - (b_eff - b_ru) * math.sqrt(abs(x / (semispan * e_ru)))
    f = span_average_factor(2.0 * height / b_v, tail_span / b_v)
    return dv, A_eff, b_eff, b_v, height, x, f


def vortex_downwash(alpha_w: float, *, alpha_0: float, lift_slope: float, A: float,
                    taper: float, taper_theory: float, sweep_c4: float, tan_le: float,
                    semispan: float, root_chord: float, tip_chord: float,
                    dihedral_rise=lambda y: 0.0, arm: float, tail_height: float,
                    tail_span: float, alpha_stall: float | None = None,
                    step: float = math.radians(1.0)) -> VortexDownwash:
    """The downwash at the tail by DATCOM 4.4.1's vortex-sheet method (module docstring).

    ``alpha_w`` the wing's angle of attack from its root chord, ``alpha_0`` its zero-lift
    angle [rad]; ``lift_slope`` its C_L_alpha [1/rad] at the flight Mach number on the area
    of the planform ``A``, ``taper`` describe (Digital DATCOM: the exposed wing with K_W(B));
    ``taper_theory`` the theoretical planform's taper (the rolled-up vortex span
    b_v,ru/b_eff = 0.78 + 0.10 (lam - 0.4) + 0.003 L_c/4[deg]); ``semispan``, ``root_chord``,
    ``tip_chord``, ``tan_le`` the theoretical wing's; ``dihedral_rise(y)`` the wing's rise
    at span station y [m]; ``arm`` and ``tail_height`` the tail's a.c. aft of and above the
    wing root chord's trailing edge in the root chord's axes [m]; ``tail_span`` b_H [m].
    ``alpha_stall`` the wing's alpha_CLmax for figure 4.4.1-66 (None: A_eff = A, the chart's
    linear range). eps(alpha) = F(alpha) int_{alpha_0}^{alpha} (d eps/d alpha)_v, F of
    figure 4.4.1-68B; d eps/d alpha its central difference over +- ``step``."""
    kw = {"alpha_0": alpha_0, "lift_slope": lift_slope, "A": A, "taper": taper,
          "taper_theory": taper_theory, "sweep_c4": sweep_c4, "tan_le": tan_le,
          "semispan": semispan, "root_chord": root_chord, "tip_chord": tip_chord,
          "dihedral_rise": dihedral_rise, "arm": arm, "tail_height": tail_height,
          "tail_span": tail_span}

    def ratio(a):
        if alpha_stall is None or alpha_stall == alpha_0:
            return 0.0
        return (a - alpha_0) / (alpha_stall - alpha_0)

    def eps(a):
        grid = np.linspace(alpha_0, a, max(min(int(abs(math.degrees(a - alpha_0)) + 1.5),
                                               21), 2))
        dv = [_vortex_state(g, alpha_ratio=ratio(g), **kw)[0] for g in grid]
        st = _vortex_state(a, alpha_ratio=ratio(a), **kw)
        return float(np.trapezoid(dv, grid)) * st[6], st

    e0, st = eps(alpha_w)
    de = (eps(alpha_w + step)[0] - eps(alpha_w - step)[0]) / (2.0 * step)
    dv, A_eff, b_eff, b_v, height, x, f = st
    return VortexDownwash(e0, de, dv, f, A_eff, b_eff, b_v, height, x)


# ------------------------------------------------------------------ the estimate's use
def exposed_tail(ctx):
    """The tailplane outboard of the body side (``ctx.tail_body_radius``, else the fuselage's
    equivalent radius at the tail root's quarter chord; the whole tail without a fuselage):
    DATCOM's exposed tail, whose MAC quarter chord is the tail's a.c. for its arms in
    ``datcom_variant = "digital"`` (Digital DATCOM's ATH(30), the samples' implied arm)."""
    ht, f = ctx.ht, ctx.f
    if f is None:
        return ht
    r = ctx.tail_body_radius
    if r is None:
        x_d = ht.x_apex + 0.25 * ht.panels[0].root_chord - f.x_nose
        r = 0.5 * math.sqrt(4.0 * float(_section_area(f, x_d)) / math.pi)
    r = min(max(float(r), 0.0), 0.95 * ht.semispan)
    return _exposed_wing(ht, r) if r > 0.0 else ht


def _rise(w, y: float) -> float:
    """The wing's dihedral rise [m] at span station y (panels root to tip)."""
    z, y0 = 0.0, 0.0
    for p in w.panels:
        if y <= y0:
            break
        z += min(p.span, y - y0) * math.tan(p.dihedral)
        y0 += p.span
    return z


def tail_vortex_downwash(ctx, alpha: float, a_w: float, wb: dict | None,
                         x_ac_h: float) -> tuple[VortexDownwash | None, str]:
    """:func:`vortex_downwash` for the estimate's wing and tail at the body angle of attack
    ``alpha`` [rad]: the wing of Digital DATCOM's DWASH -- with the DATCOM 4.3.1.2 wing-body
    (``wb``) the exposed wing's C_L_alpha times K_W(B) on the exposed area, its aspect ratio
    and taper; else the whole wing's ``a_w`` (on S) -- at its root-chord angle alpha + i_w;
    the tail's a.c. at ``x_ac_h`` (station, m) on the tail's root chord height, both in the
    wing root chord's axes from its trailing edge. Returns the result and a provenance
    text, or (None, the reason) for a tail not behind the wing root's trailing edge."""
    w, ht, aero, S = ctx.w, ctx.ht, ctx.aero, ctx.S
    if wb is not None:
        e = wb["exposed"]
        slope, A, lam = wb["a_e"] * S / e.area * wb["K_WB"], e.aspect_ratio, e.taper_ratio
        what = "the exposed wing's C_L_alpha K_W(B), A_e, lam_e"
    else:
        slope, A, lam = a_w * S / w.area, w.aspect_ratio, w.taper_ratio
        what = "the wing's C_L_alpha, A, lam"
    c_r, i_w, i_h = w.panels[0].root_chord, w.incidence, ht.incidence
    # z positive down in the geometry: heights here positive up
    x_te, up_te = w.x_apex + c_r * math.cos(i_w), -(w.z_apex + c_r * math.sin(i_w))
    d_h = x_ac_h - ht.x_apex
    dx = ht.x_apex + d_h * math.cos(i_h) - x_te
    dz = -(ht.z_apex + d_h * math.sin(i_h)) - up_te
    arm = dx * math.cos(i_w) - dz * math.sin(i_w)
    height = dx * math.sin(i_w) + dz * math.cos(i_w)
    if arm <= 0.0:
        return None, ("the tail's a.c. is not aft of the wing root's trailing edge, where "
                      "DATCOM 4.4.1's vortex-sheet method begins")
    res = vortex_downwash(alpha + i_w, alpha_0=aero.alpha_zero_lift, lift_slope=slope, A=A,
                          taper=lam, taper_theory=w.taper_ratio, sweep_c4=_sweep(w, 0.25),
                          tan_le=math.tan(_sweep(w, 0.0)), semispan=w.semispan,
                          root_chord=c_r, tip_chord=w.panels[-1].tip_chord,
                          dihedral_rise=lambda y: _rise(w, y), arm=arm, tail_height=height,
                          tail_span=ht.span)
    src = (f"DATCOM 4.4.1 vortex-sheet method (Digital DATCOM DWASH) at alpha = "
           f"{math.degrees(alpha):.2f} deg with {what} = {slope:.4f}/rad, {A:.3f}, {lam:.3f}: "
           f"A_eff = {res.A_eff:.3f} (figure 4.4.1-66, linear range), d eps/d alpha "
           f"{res.de_vortex:.3f} in the vortex plane at 2l/b = {arm / w.semispan:.3f} "
           f"(figure 4.4.1-67), tail {res.height:+.4g} m above the vortices of spacing "
           f"b_v = {res.b_v:.4g} m, span average {res.span_factor:.3f} (figure 4.4.1-68B); "
           f"eps = {math.degrees(res.eps):.3f} deg")
    return res, src

