"""Stability and control derivatives recovered from a JSBSim linearisation.

The body-axis concise models of :mod:`flightdyn.jsbsim.linearize` are read back into
Cook's dimensional derivatives by inverting the concise form of the course (eq. 2.51-2.60;
Cook, *Flight Dynamics Principles*, 2nd ed., section 4.2, as :mod:`flightdyn.linear.builder`
writes it)::

    X_u = m a_uu, X_w = m a_uw, X_q = m (a_uq + W_e), Z_q = m (a_wq - U_e), M_* = Iy a_q*
    Y_v = m a_vv, Y_p = m (a_vp - W_e), Y_r = m (a_vr + U_e)
    L_* = Ix a_p* - Ixz a_r*,  N_* = Iz a_r* - Ixz a_p*   (course eq. 2.57-2.58)

and the control columns the same way (per radian of surface, per newton of thrust). The
acceleration derivatives (w-dot, u-dot) are not separable from a static linearisation:
their effect is folded into the others (concise derivatives), and they are reported as 0.
Cook's dimensionless form follows by :func:`flightdyn.derivatives.convert.to_normalised`
with the XML's reference area, span and chord and JSBSim's density at the trim.
"""

from __future__ import annotations

from ..derivatives.convert import to_normalised
from ..derivatives.sets import (DerivativeForm, DerivativeSet, LateralDerivatives,
                                LongitudinalDerivatives)
from ..frames import Axes
from ..properties import FlightCondition, MassProperties, ReferenceGeometry

__all__ = ["recovered_derivatives", "derivatives_document"]


def _dimensional(lin) -> DerivativeSet:
    ref = lin.reference
    m, Ix, Iy, Iz, Ixz = ref["mass"], ref["Ix"], ref["Iy"], ref["Iz"], ref["Ixz"]
    lon, lat = lin.longitudinal, lin.lateral
    A, B = lon.A, lon.B
    U_e, W_e = lon.meta["U_e"], lon.meta["W_e"]
    eta = B[:, 0] if lon.input_units[0] == "rad" else [0.0] * 4
    tau = B[:, 1] if lon.input_units[1] == "N" else [0.0] * 4
    lon_d = LongitudinalDerivatives(
        X_u=m * A[0, 0], X_w=m * A[0, 1], X_q=m * (A[0, 2] + W_e), X_eta=m * eta[0],
        X_tau=m * tau[0], Z_u=m * A[1, 0], Z_w=m * A[1, 1], Z_q=m * (A[1, 2] - U_e),
        Z_eta=m * eta[1], Z_tau=m * tau[1], M_u=Iy * A[2, 0], M_w=Iy * A[2, 1],
        M_q=Iy * A[2, 2], M_eta=Iy * eta[2], M_tau=Iy * tau[2])
    A, B = lat.A, lat.B
    cols = [B[:, j] if lat.input_units[j] == "rad" else [0.0] * 5 for j in range(2)]

    def LN(row_p, row_r):
        return Ix * row_p - Ixz * row_r, Iz * row_r - Ixz * row_p

    L_v, N_v = LN(A[1, 0], A[2, 0])
    L_p, N_p = LN(A[1, 1], A[2, 1])
    L_r, N_r = LN(A[1, 2], A[2, 2])
    L_xi, N_xi = LN(cols[0][1], cols[0][2])
    L_zeta, N_zeta = LN(cols[1][1], cols[1][2])
    lat_d = LateralDerivatives(
        Y_v=m * A[0, 0], Y_p=m * (A[0, 1] - W_e), Y_r=m * (A[0, 2] + U_e),
        Y_xi=m * cols[0][0], Y_zeta=m * cols[1][0], L_v=L_v, L_p=L_p, L_r=L_r, L_xi=L_xi,
        L_zeta=L_zeta, N_v=N_v, N_p=N_p, N_r=N_r, N_xi=N_xi, N_zeta=N_zeta)
    return DerivativeSet(DerivativeForm.DIMENSIONAL, Axes.BODY, lon_d, lat_d)


def recovered_derivatives(lin) -> tuple[DerivativeSet, DerivativeSet]:
    """(dimensional, normalised) body-axis derivative sets of a
    :class:`~flightdyn.jsbsim.linearize.JSBSimLinearization` (module docstring)."""
    ref = lin.reference
    t = lin.trim
    dim = _dimensional(lin)
    cond = FlightCondition(altitude=t.altitude, airspeed=t.airspeed, alpha=t.alpha,
                           theta=t.theta, density=ref["density"],
                           speed_of_sound=ref["speed_of_sound"], gravity=ref["gravity"])
    geo = ReferenceGeometry(S=ref["S"], b=ref["b"], c=ref["c"])
    mass = MassProperties(mass=ref["mass"], Ix=ref["Ix"], Iy=ref["Iy"], Iz=ref["Iz"],
                          Ixz=ref["Ixz"])
    return dim, to_normalised(dim, cond, geo, mass)


def derivatives_document(lin) -> dict:
    """The JSON document of ``derivatives jsbsim:NAME``: both forms with their units, the
    reference values they were made with, the trim and the linearisation's notes."""
    dim, nd = recovered_derivatives(lin)
    return {"aircraft": lin.trim.aircraft, "source": "JSBSim linearisation "
            f"({lin.method}), FCS {lin.fcs}", "axes": "body",
            "dimensional": dim.to_dict(), "normalised": nd.to_dict(),
            "reference": dict(lin.reference), "trim": lin.trim.to_dict(),
            "notes": list(lin.notes) + [
                "concise derivatives: w-dot and u-dot effects are folded into the others "
                "(a static linearisation cannot separate them), reported as 0",
                "normalised as Cook, 2nd ed., Table 2.1 (rho V S/2, rho V S c/2 ...), with "
                "the XML's metrics; thrust derivatives are per newton, unscaled"]}
