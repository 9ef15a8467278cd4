"""Stability and control derivatives from geometry by DATCOM methods (course ch. 6 and 7).

:func:`datcom_derivatives` estimates the non-dimensional derivatives (per radian,
stability axes, as in Etkin & Reid and Roskam) of a conventional aircraft -- wing,
fuselage, aft horizontal tail, one fin -- and records for every derivative its value, the
method (course equation, DATCOM section or figure) and a breakdown by component (wing,
body, horizontal tail, fin). Conventions: x forward, z down; eta (elevator) positive
trailing edge down; xi (aileron) positive with the right aileron trailing edge down, so
that Cl_da < 0; zeta (rudder) positive trailing edge to port, so that Cn_dr < 0 and
CY_dr > 0 (course eq. 7.15, 7.35; Cook's conventions).

Sources: course = AERO0003 summary (chapters 6, 7); DATCOM = USAF Stability and Control
DATCOM (Hoak et al.), section numbers of the 1978 edition as used by Digital DATCOM; Etkin &
Reid, *Dynamics of Flight*, 3rd ed.; Roskam, *Methods for Estimating Stability and Control
Derivatives of Conventional Subsonic Airplanes* (1971); Nelson, *Flight Stability and
Automatic Control*, 2nd ed. Equation numbers of the books are not checked; course equation
numbers are those of the summary.

Charts come from the public-domain Digital DATCOM (:mod:`flightdyn.datcom.charts`).
What is *not* estimated or is simplified (each reported as a warning on the derivative it
affects): the wing C_m_q K factor is Digital DATCOM's constant 0.7; the wing a.c. of DATCOM
4.1.4.2 (figures 4.1.4.2-26A/B, course Fig. 6.6) is used for C_m_q and C_m_u only, the lift
and static-moment terms keeping the MAC quarter chord; flap effectiveness is thin-aerofoil theory (course Figs. 6.11-6.15 not
used); spoilers, flaps and the propeller terms (course eq. 7.66-7.73) are not estimated.

Wing-body (``aero.wing_body_lift = "datcom"``, the default here): lift by DATCOM 4.3.1.2,
[K_N + K_W(B) + K_B(W)] on the exposed panel with the slender-body factors of Pitts,
Nielsen & Kaattari (NACA Report 1307); aerodynamic centre by DATCOM 4.3.2.1 (the three
lifts at their centres, the exposed wing's at its MAC quarter chord); Multhopp's body moment (course eq. 6.43) for the afterbody only;
C_L_q and C_m_q by DATCOM 7.3.1.1-2 with the body terms of 7.1.1.1-2 (Digital DATCOM
DYNBOD's reference conversion). ``"course"`` keeps K_WB (course eq. 6.30-6.31).

Lateral: the body's yawing moment by the K_N nomograph of course eq. 7.56 (DATCOM 5.2.3.1,
:func:`body_yawing_moment`); the fin as DATCOM's theoretical vertical panel (down to the body
centre line) with the body and horizontal-tail end-plate factors of DATCOM 5.3.1.1
(figures 5.3.1.1-22A to -22D, :func:`_tail_end_plate`); sample problem 3's printed fin, body
and full-configuration sideslip derivatives are reproduced within 1 %.

Layout: this module runs the estimate (:func:`datcom_derivatives`) and assembles the result;
the parts share one :class:`~flightdyn.datcom._context.DatcomContext`:

* :mod:`.results` -- :class:`Derivative`, :class:`DatcomResult`, :data:`DERIVATIVE_NAMES`;
* :mod:`._context` -- the context and the stage results it carries;
* :mod:`.planform` -- methods on one lifting surface (a.c., C_m_q, leading-edge suction);
* :mod:`.body` -- the fuselage: volume, wing-body, body-alone, yawing moment, its terms;
* :mod:`.fin` -- the theoretical fin, its end plates, lift slope and arms;
* :mod:`.longitudinal` -- C_L_alpha ... C_m_alphadot; :mod:`.lateral` -- C_Y_beta ... C_Y_r;
* :mod:`.controls` -- elevator, aileron, rudder, flap and spoiler.
"""

from __future__ import annotations

import math
from dataclasses import replace

from ..aircraft import Aircraft, FlightCondition, MassProperties, ReferenceGeometry
from ..derivatives.sets import CoefficientLateral, DerivativeSet
from ..estimation import lift
from ..estimation.longitudinal import AeroInputs
from ..geometry import AircraftGeometry
from ._context import DatcomContext, experimental_lift_alpha
from .controls import ailerons, elevator, flap, rudder, spoiler
from .fin import fin_terms
from .lateral import lateral_derivatives
from .longitudinal import longitudinal_derivatives
from .propeller import propeller_derivatives
from .results import DERIVATIVE_NAMES, METHOD, DatcomResult, Derivative

# Names that lived in this module before the estimate was split into the modules above; kept
# importable from flightdyn.datcom.estimate (tests and callers use several of them).
from ._context import DEG, _reynolds_per_length  # noqa: F401
from .body import (_body_alone, _exposed_wing, _section_area, _wing_body_datcom,  # noqa: F401
                   apparent_mass_factor, body_volume, body_yawing_moment)
from .fin import _exposed_fin, _tail_end_plate, _theoretical_fin  # noqa: F401
from .planform import (_aileron_integral, _dihedral, _straight_tapered_ac, _sweep,  # noqa: F401
                       _twist, _wing_cmq, a_h_ratio, suction_oswald, twist_drag_factors,
                       wing_aerodynamic_centre)

__all__ = ["Derivative", "DatcomResult", "datcom_derivatives", "DERIVATIVE_NAMES", "METHOD"]


def datcom_derivatives(geometry: AircraftGeometry, condition: FlightCondition,
                       mass: MassProperties | None, aero: AeroInputs, *,
                       CL: float | None = None, CD0_wing: float | None = None,
                       alpha_given: bool = False, reynolds_per_length: float | None = None,
                       fin_body_radius: float | None = None,
                       wing_body_radius: float | None = None,
                       tail_body_radius: float | None = None,
                       experimental: dict | None = None,
                       wing_cm0: float = 0.0, deck_chord: float | None = None,
                       planform_type: int = 1,
                       alpha_schedule: tuple[float, ...] | None = None,
                       name: str | None = None, title: str | None = None) -> DatcomResult:
    """Estimate the complete non-dimensional derivative set (module docstring).

    Needs the wing planform and the cg; the horizontal tail, the fin and the fuselage are
    optional (their terms are then left out, with a warning). The trim lift coefficient is
    m g cos(gamma) / (q S), or ``CL`` when given. Without ``mass`` the result has no
    ``aircraft`` (derivatives only). ``reynolds_per_length`` [1/m] (else V/nu of the ISA at
    the condition) is used for the leading-edge suction of the wing's K factor (with
    ``aero.le_radius``; DATCOM 7.1.2.3 from 4.1.5.2, :func:`suction_oswald`) and for the body's
    Reynolds-number factor K_R,l (:func:`body_yawing_moment`). ``fin_body_radius`` [m] is
    DATCOM's r1 of the fin, the part of the theoretical fin inside the body (a deck's SSPN -
    SSPNE); by default the fuselage's half depth at the fin's MAC quarter chord.
    ``wing_body_radius`` [m] likewise is the body's half width at the wing, where the exposed
    panel begins (a deck's wing SSPN - SSPNE); by default the fuselage's equivalent radius at
    the wing root's quarter chord. ``tail_body_radius`` [m] the same at the tailplane (a
    deck's $HTPLNF SSPN - SSPNE), where the exposed tail of ``datcom_variant = "digital"``
    begins (:mod:`flightdyn.datcom.downwash`). ``experimental``: measured wing-body slopes
    that replace the estimate's, as Digital DATCOM substitutes a deck's $EXPRnn data
    (``{"CLa_wb" | "Cma_wb": (alphas [rad], values [1/rad], card name)}``), and its
    wing-body lift ``"CL_wb"`` per angle, which sets the lateral derivatives' angle of
    attack (:func:`_experimental_lift_point`).
    ``wing_cm0`` (the wing's zero-lift C_m on S and c) and
    ``deck_chord`` (a deck's CBARR in the deck's own length unit) enter the wing's C_n_beta
    as Digital DATCOM's SUBLAT takes it (``aero.datcom_variant = "digital"``,
    :mod:`flightdyn.datcom.wing_sideslip`). ``planform_type`` (a deck's wing TYPE: 1
    straight tapered, 2 double delta, 3 cranked) and ``alpha_schedule`` (its ALSCHD [rad])
    give a two-panel wing alone its lift curve of DATCOM 4.1.3.3 as Digital DATCOM evaluates
    it (``"digital"``, :mod:`flightdyn.datcom.lift_curve`).
    """
    ctx = DatcomContext.build(geometry, condition, mass, aero, CL=CL, CD0_wing=CD0_wing,
                              alpha_given=alpha_given,
                              reynolds_per_length=reynolds_per_length,
                              fin_body_radius=fin_body_radius,
                              wing_body_radius=wing_body_radius,
                              tail_body_radius=tail_body_radius,
                              experimental=experimental)
    ctx = replace(ctx, wing_cm0=float(wing_cm0), deck_chord=deck_chord,
                  planform_type=int(planform_type),
                  alpha_schedule=tuple(alpha_schedule) if alpha_schedule else None)
    ctx = longitudinal_derivatives(ctx)      # CL_alpha ... Cm_alphadot
    elevator(ctx)                            # CL_de, Cm_de
    ctx = replace(ctx, fin=fin_terms(ctx))
    lateral_derivatives(ctx, _experimental_lift_point(ctx))   # CY_beta ... CY_r
    ailerons(ctx)                            # Cl_da, Cn_da
    rudder(ctx)                              # CY_dr, Cn_dr, Cl_dr
    flap(ctx)                                # CL_df, Cm_df
    spoiler(ctx)                             # Cl_sp
    if aero.propeller is not None:
        _add_propeller(ctx)
    return _result(ctx, name, title)


# ------------------------------------------------------------------ experimental lift
def _experimental_lift_point(ctx: DatcomContext) -> DatcomContext | None:
    """The point as Digital DATCOM runs it when the deck gives its experimental wing-body
    lift C_L,WB(alpha) ($EXPRnn CLWB) and ``datcom_variant = "digital"``: the schedule angle
    alpha at which C_L,WB(alpha) plus the tail's lift (its linear share of the estimate,
    C_L_alpha,tail (alpha + i_w - alpha_0)) is the trim C_L, with the trim state at that
    angle and the estimated lift there, C_L_alpha (alpha + i_w - alpha_0), and the fin's
    arms rotated to it (:func:`~flightdyn.datcom.fin.fin_terms`), for the lateral
    derivatives (:func:`~flightdyn.datcom.lateral.lateral_derivatives`). Digital's printed
    C_L carries C_L,WB (DATCOM's experimental-data option, manual namelist $EXPRnn) while
    its lateral derivatives are at the schedule angle. None where it does not apply (no
    CLWB, a given alpha, another variant, C_L,WB plus the tail not rising over two angles
    or more; :func:`~flightdyn.datcom._context.experimental_lift_alpha`)."""
    if ctx.alpha_given or ctx.aero.datcom_variant != "digital":
        return None
    found = experimental_lift_alpha(ctx, ctx.trim.CL, ctx.lift.tail_lift)
    if found is None:
        return None
    alpha, card = found
    x0 = ctx.w.incidence - ctx.aero.alpha_zero_lift
    CL_est = ctx.lift.CLa * (alpha + x0)
    ctx_x = replace(ctx, trim=replace(ctx.trim, alpha_e=alpha, CL=CL_est))
    ctx_x = replace(ctx_x, fin=fin_terms(ctx_x))
    ctx.general.append(
        f"lateral derivatives at alpha = {math.degrees(alpha):.3g} deg, where the "
        f"experimental wing-body lift {card} plus the tail's is the trim C_L "
        f"{ctx.trim.CL:.4g} (Digital DATCOM's schedule angle); there C_l_beta takes that "
        f"C_L, the other lateral derivatives the estimated lift {CL_est:.4g}")
    return ctx_x


# ------------------------------------------------------------------ propeller
def _add_propeller(ctx: DatcomContext) -> None:
    """Add the propeller's normal-force terms to C_Y_beta, C_n_beta, C_L_alpha and C_m_alpha
    (Ribner via DATCOM 4.6.1, course eq. 7.66-7.73; :mod:`flightdyn.datcom.propeller`), the
    thrust balancing the drag in level flight, with the wing's upwash at a disk ahead of its
    a.c. (horseshoe vortex)."""
    w, out, S, b, c = ctx.w, ctx.out, ctx.S, ctx.b, ctx.c
    x_cg = ctx.x_cg
    pr = ctx.aero.propeller
    n_p = pr["count"]
    thrust = ctx.trim.CD * ctx.qbar * S / n_p   # level flight: thrust balances the drag
    l_p = x_cg - pr["x"]
    upw = (lift.horseshoe_upwash_gradient(w.x_ac - pr["x"], ctx.lift.a_w, S, w.span)
           if pr["x"] < w.x_ac else 0.0)
    pd_ = propeller_derivatives(thrust, ctx.rho, ctx.V0, pr["diameter"], pr["blade_angle"],
                                pr["blades"], l_p, S=S, b=b, c=c, n_propellers=n_p,
                                upwash_gradient=upw)
    psrc = ("propeller normal force, Ribner via DATCOM 4.6.1 (course eq. 7.66-7.73; "
            f"flightdyn.datcom.propeller): thrust {thrust:.4g} N per propeller (= drag), "
            f"l_p = {l_p:.3g} m")
    for dname, val in (("CY_beta", pd_.CY_beta), ("Cn_beta", pd_.Cn_beta),
                       ("CL_alpha", pd_.CL_alpha), ("Cm_alpha", pd_.Cm_alpha)):
        d0 = out[dname]
        comps = dict(d0.components, propeller=val)
        out[dname] = Derivative(dname, float(sum(comps.values())), d0.method + " + propeller",
                                d0.source + "; " + psrc, comps,
                                d0.warnings + tuple(pd_.warnings))


# ------------------------------------------------------------------ aircraft
def _result(ctx: DatcomContext, name: str | None, title: str | None) -> DatcomResult:
    """The neutral point, the stability-axis coefficient set and (with the mass) the
    aircraft."""
    g, out, tr, condition, mass = ctx.geometry, ctx.out, ctx.trim, ctx.condition, ctx.mass
    CL, CD, alpha_e, M = tr.CL, tr.CD, tr.alpha_e, ctx.M
    general = ctx.general
    v = {n: out[n].value for n in out}
    # neutral point (controls fixed): where Cm_alpha = 0, h_n = h - Cm_alpha / CL_alpha
    # (course eq. 6.38-6.40)
    h_n = g.h - v["Cm_alpha"] / v["CL_alpha"]
    lat = CoefficientLateral(CY_beta=v["CY_beta"], CY_p=v["CY_p"], CY_r=v["CY_r"], CY_da=0.0,
                             CY_dr=v["CY_dr"], Cl_beta=v["Cl_beta"], Cl_p=v["Cl_p"],
                             Cl_r=v["Cl_r"], Cl_da=v["Cl_da"], Cl_dr=v["Cl_dr"],
                             Cn_beta=v["Cn_beta"], Cn_p=v["Cn_p"], Cn_r=v["Cn_r"],
                             Cn_da=v["Cn_da"], Cn_dr=v["Cn_dr"])
    ds = DerivativeSet.from_lift_drag(CL=CL, CD=CD, CL_alpha=v["CL_alpha"],
                                      CD_alpha=v["CD_alpha"], Cm_alpha=v["Cm_alpha"],
                                      CL_q=v["CL_q"], Cm_q=v["Cm_q"],
                                      CL_alphadot=v["CL_alphadot"],
                                      Cm_alphadot=v["Cm_alphadot"], CL_u=v["CL_u"],
                                      CD_u=v["CD_u"], Cm_u=v["Cm_u"], CL_de=v["CL_de"],
                                      Cm_de=v["Cm_de"], lateral=lat)
    cond = replace(condition, alpha=0.0, theta=tr.gamma)   # stability axes
    if mass is None:
        return DatcomResult(METHOD, out, CL, CD, alpha_e, M, None, tuple(general),
                            neutral_point=h_n, cg=g.h)
    m_s = mass.in_axes("stability", alpha_e)
    ac = Aircraft(name=name or g.name or "geometry",
                  title=title or f"{g.name or 'aircraft'}: derivatives by DATCOM methods",
                  condition=cond, derivatives=ds,
                  geometry=ReferenceGeometry(S=ctx.S, b=ctx.b, c=ctx.c), mass=m_s,
                  sources=g.sources,
                  notes=g.notes + ("derivatives: DATCOM-method estimate (flightdyn.datcom)",))
    return DatcomResult(METHOD, out, CL, CD, alpha_e, M, ac, tuple(general),
                        neutral_point=h_n, cg=g.h)
