"""The shared state of one DATCOM-method estimate (:mod:`flightdyn.datcom.estimate`).

:class:`DatcomContext` is what every part of the estimate reads: the geometry, flight
condition, mass, ``[aero]`` inputs and options, the reference values and the wing planform's
sweeps; the results of the stages that later stages use (:class:`WingTailLift`,
:class:`Trim`, :class:`AeroCentre`, :class:`FinTerms`, attached by ``dataclasses.replace``
as the estimate proceeds); and the two collectors, the derivatives with their provenance
(:meth:`DatcomContext.put`) and the general warnings. The context is frozen; only the two
collectors grow.

The order of the stages is that of :func:`~flightdyn.datcom.estimate.datcom_derivatives`:
lift and downwash -> trim and drag -> aerodynamic centre and C_m_alpha -> speed, pitch-rate
and alpha-dot derivatives -> elevator -> fin terms -> lateral derivatives -> control
surfaces -> propeller.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..properties import FlightCondition, MassProperties
from ..errors import InputError
from ..estimation import lift as lift_methods
from ..estimation.longitudinal import AeroInputs
from ..geometry import AircraftGeometry, LiftingSurface
from .planform import _sweep
from .results import Derivative

from ..units import DEG  # noqa: F401  (re-exported to the datcom parts)


@dataclass(frozen=True)
class WingTailLift:
    """Lift and downwash (``lift, downwash`` stage; course eq. 6.30-6.37, DATCOM 4.3.1.2,
    4.4.1). Lift slopes per rad; ``a_w``, ``a_w0``, ``a_wb``, ``tail_lift`` on the reference
    area S, ``a_h`` on the tailplane's own area."""

    a_w: float              #: wing lift slope at the flight Mach number, on S
    a_w0: float             #: the same at M = 0
    k_wb: float             #: K_WB of course eq. 6.31 (1 without a fuselage)
    tail_cl: float          #: section lift slope of the tailplane
    fin_cl: float           #: section lift slope of the fin
    eta_h: float            #: tail efficiency eta_H
    a_h: float              #: tailplane lift slope (0 without a tailplane)
    S_h: float              #: tailplane area [m^2] (0 without)
    de: float               #: downwash gradient d eps / d alpha
    tail_lift: float        #: the tail's share of C_L_alpha
    wb: dict | None         #: DATCOM 4.3.1.2 wing-body (``body._wing_body_datcom``) or None
    a_wb: float             #: wing-body lift slope
    CLa: float              #: the aircraft's C_L_alpha
    #: the tail's a.c. station for its arms [m] (None: its MAC quarter chord; the exposed
    #: tail's with ``datcom_variant = "digital"``)
    x_ac_h: float | None = None
    eps: float = 0.0        #: downwash angle at the tail [rad] (vortex-sheet method only)
    #: a two-panel wing alone on Digital DATCOM's lift curve (:mod:`flightdyn.datcom.
    #: lift_curve`): the wing's angle alpha + i_w [rad] at the trim lift, and its lift on S
    curve_alpha: float | None = None
    curve_lift: float | None = None


@dataclass(frozen=True)
class Trim:
    """Trim lift, incidence and the drag polar (``trim`` stage; course eq. 6.25-6.26)."""

    gamma: float            #: flight-path angle [rad]
    CL: float               #: trim lift coefficient
    alpha_e: float          #: trim incidence [rad]
    e: float                #: Oswald factor of the polar
    CD: float               #: trim drag coefficient
    CD0: float              #: zero-lift drag coefficient


@dataclass(frozen=True)
class AeroCentre:
    """The wing's aerodynamic centre and the tail arm (``aerodynamic centre`` stage)."""

    h0_w: float             #: MAC quarter chord as a fraction of the MAC
    x_ac_w: float           #: DATCOM 4.1.4.2 chart a.c. station [m] at the flight Mach
    ac_warn: tuple[str, ...]  #: warnings of that chart reading
    h0_chart: float         #: the chart a.c. as a fraction of the MAC
    ac_src: str             #: provenance text of the chart a.c.
    l_t: float              #: tail arm from the cg [m] (0 without a tailplane)
    V_H: float              #: tail volume ratio


@dataclass(frozen=True)
class FinTerms:
    """The fin in stability axes (``lateral`` stage; course eq. 7.7-7.35, DATCOM 5.3.1.1)."""

    fin: LiftingSurface     #: DATCOM's theoretical panel (a stand-in when there is no fin)
    ca: float               #: cos(alpha_e)
    sa: float               #: sin(alpha_e)
    l_Fs: float             #: fin arm aft of the cg, stability axes [m]
    z_Fs: float             #: fin height above the cg, stability axes [m]
    c1: float               #: fin lift slope C_L_alpha,F (course eq. 7.7)
    k: float                #: k_v C_L_alpha,F (1 + d sigma/d beta) eta_v S_F/S
    kr: float               #: k_v C_L_alpha,F S_F/S (roll-rate terms: no sidewash factor)
    fin_src: str            #: provenance text of the fin lift slope and sidewash
    warnings: tuple[str, ...]
    r1: float = 0.0         #: body half depth at the fin, DATCOM 5.3.1.1's r1 [m] (0: no body)
    z_F: float = 0.0        #: fin height above the cg, body axes [m] (DATCOM 7.4.2.1's z_p)


@dataclass(frozen=True)
class DatcomContext:
    """Inputs, reference values, stage results and collectors of one estimate (module
    docstring). Build it with :meth:`build`."""

    geometry: AircraftGeometry
    condition: FlightCondition
    mass: MassProperties | None
    aero: AeroInputs
    CL_given: float | None          #: the caller's trim C_L (else from the weight)
    alpha_given: bool
    CD0_wing: float | None
    reynolds_per_length: float | None
    fin_body_radius: float | None
    wing_body_radius: float | None
    S: float                        #: reference area [m^2]
    b: float                        #: reference span [m]
    c: float                        #: wing MAC [m]
    M: float                        #: Mach number
    rho: float                      #: air density [kg/m^3]
    V0: float                       #: airspeed [m/s]
    qbar: float                     #: dynamic pressure [Pa]
    A: float                        #: wing aspect ratio
    lam: float                      #: wing taper ratio
    L_c2: float                     #: wing half-chord sweep [rad]
    L_c4: float                     #: wing quarter-chord sweep [rad]
    L_le: float                     #: wing leading-edge sweep [rad]
    cosl: float                     #: cos(L_c4)
    out: dict = field(default_factory=dict)      #: {name: Derivative}, in estimate order
    general: list = field(default_factory=list)  #: warnings not tied to one derivative
    lift: WingTailLift | None = None
    trim: Trim | None = None
    centre: AeroCentre | None = None
    fin: FinTerms | None = None
    #: the body's half width at the tailplane, where its exposed panel begins (a deck's
    #: $HTPLNF SSPN - SSPNE; None: the fuselage's equivalent radius there)
    tail_body_radius: float | None = None
    #: a deck's experimental wing-body data ($EXPRnn), which replace the estimate: key
    #: (``CLa_wb``, ``Cma_wb``; ``CL_wb``, the lift) -> (alphas [rad], values [1/rad], card)
    experimental: dict | None = None
    wing_cm0: float = 0.0           #: the wing's zero-lift C_m on S, c (a deck's CMO, 4.1.4.1)
    deck_chord: float | None = None  #: a deck's CBARR in its own length unit (SUBLAT's x)
    #: a deck's wing planform TYPE (1 straight tapered, 2 double delta, 3 cranked)
    planform_type: int = 1
    #: a deck's angle-of-attack schedule ALSCHD [rad] (the lift curve of DATCOM 4.1.3.3)
    alpha_schedule: tuple[float, ...] | None = None

    @classmethod
    def build(cls, geometry: AircraftGeometry, condition: FlightCondition,
              mass: MassProperties | None, aero: AeroInputs, *, CL: float | None,
              CD0_wing: float | None, alpha_given: bool, reynolds_per_length: float | None,
              fin_body_radius: float | None,
              wing_body_radius: float | None,
              tail_body_radius: float | None = None,
              experimental: dict | None = None) -> "DatcomContext":
        """Check that the configuration is covered and set up the reference values."""
        g = geometry
        if g.wing is None:
            raise InputError("the DATCOM estimate needs the wing planform ([wing])",
                             field="wing")
        if g.h is None:
            raise InputError("the cg position is needed ([cg] with h or x_cg)", field="cg")
        w = g.wing
        ref = g.reference_geometry()
        S, b, c = ref.S, ref.b, w.mac
        M = condition.mach
        rho, V0 = condition.rho, condition.airspeed
        qbar = 0.5 * rho * V0 * V0
        general: list[str] = list(g.warnings)
        if g.canard:
            general.append("canard: the foreplane's terms are the horizontal tail's methods "
                           "with its arm ahead of the cg and no downwash at it; the wing's "
                           "upwash at the foreplane and the foreplane's downwash on the wing "
                           "(DATCOM 4.4.1 covers an aft tail only) are not included")
        general += lift_methods.validity_warnings(mach=M, sweep_le=_sweep(w, 0.0),
                                                  aspect_ratio=w.aspect_ratio,
                                                  taper_ratio=w.taper_ratio)
        A, lam = w.aspect_ratio, w.taper_ratio
        L_c2, L_c4, L_le = _sweep(w, 0.5), _sweep(w, 0.25), _sweep(w, 0.0)
        return cls(g, condition, mass, aero, CL, alpha_given, CD0_wing, reynolds_per_length,
                   fin_body_radius, wing_body_radius, S, b, c, M, rho, V0, qbar, A, lam,
                   L_c2, L_c4, L_le, math.cos(L_c4), {}, general,
                   tail_body_radius=tail_body_radius, experimental=experimental)

    # the components, as the geometry holds them
    @property
    def w(self) -> LiftingSurface:
        return self.geometry.wing

    @property
    def ht(self) -> LiftingSurface | None:
        return self.geometry.horizontal_tail

    @property
    def vt(self) -> LiftingSurface | None:
        return self.geometry.vertical_tail

    @property
    def f(self):
        return self.geometry.fuselage

    @property
    def x_cg(self) -> float:
        return self.geometry.x_cg

    @property
    def z_cg(self) -> float:
        return self.geometry.z_cg

    @property
    def Z_w(self) -> float:
        """Wing root below the fuselage centre line (datum z = 0), positive down [m]."""
        return self.w.z_apex - 0.0

    @property
    def present(self) -> dict[str, bool]:
        return {"horizontal_tail": self.ht is not None, "fin": self.vt is not None,
                "body": self.f is not None}

    def put(self, name, comps, method, source, warnings=()) -> None:
        """Record a derivative: the sum of its components (those of absent parts dropped),
        its method, source and warnings."""
        present = self.present
        comps = {k: v for k, v in comps.items() if present.get(k, True)}
        self.out[name] = Derivative(name, float(sum(comps.values())), method, source,
                                    {k: float(v) for k, v in comps.items()}, tuple(warnings))


def _reynolds_per_length(condition, V0: float, given: float | None) -> tuple[float, str]:
    """Reynolds number per unit length [1/m]: the given one, else V/nu of the ISA at the
    condition's altitude; and a phrase saying which."""
    if given is None:
        from ..atmosphere import isa
        rn = V0 / float(isa(condition.altitude).kinematic_viscosity)
        return rn, f"Re/l = V/nu = {rn:.4g} 1/m (ISA)"
    return float(given), f"Re/l = {float(given):.4g} 1/m (given)"


def experimental_lift_alpha(ctx: DatcomContext, CL: float, tail_slope: float = 0.0
                            ) -> tuple[float, str] | None:
    """The angle of attack [rad] at which a deck's experimental wing-body lift C_L,WB(alpha)
    ($EXPRnn CLWB, per ALSCHD angle; DATCOM's experimental-data option, manual namelist
    $EXPRnn) plus the tail's linear lift ``tail_slope`` (alpha + i_w - alpha_0) is ``CL``,
    on the rising part of the table, interpolated linearly between its angles: Digital
    DATCOM's schedule angle of a printed C_L that carries the measured lift. Returns (alpha,
    the card's name), or None without CLWB or where the sum does not rise over two angles
    or more."""
    exp = (ctx.experimental or {}).get("CL_wb")
    if exp is None or len(exp[1]) < 2:
        return None
    alphas, values, card = exp
    n = min(len(alphas), len(values))
    top = int(np.argmax(values[:n])) + 1
    a = np.asarray(alphas[:top], dtype=float)
    total = (np.asarray(values[:top], dtype=float)
             + tail_slope * (a + ctx.w.incidence - ctx.aero.alpha_zero_lift))
    if top < 2 or np.any(np.diff(total) <= 0.0):
        return None
    return float(np.interp(CL, total, a)), card
