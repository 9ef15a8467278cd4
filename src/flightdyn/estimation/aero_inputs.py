"""The ``[aero]`` inputs of a geometry estimate: what geometry alone does not give.

:class:`AeroInputs` holds the aerodynamic inputs of :func:`flightdyn.estimation.
longitudinal.estimate_longitudinal` and of the DATCOM-method estimate (drag polar, section
slopes, control chords and spans, devices, method choices) and checks every field on
construction, each error naming its field ``aero.NAME``; the checks are one function per
group of fields.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Callable

from ..derivatives.first_principles import Kinematics
from ..errors import InputError
from ..validation import finite, positive
from . import lift

__all__ = ["AeroInputs", "DOWNWASH_METHODS", "WING_BODY_LIFT_METHODS", "DATCOM_VARIANTS",
           "ELEVATOR_NOSES"]

DOWNWASH_METHODS = ("datcom", "lifting-line")
WING_BODY_LIFT_METHODS = ("datcom", "course")
#: Where DATCOM's own method and the course's form differ in the DATCOM-method estimate:
#: ``"digital"`` DATCOM as Digital DATCOM applies it, ``"course"`` the course summary's form.
DATCOM_VARIANTS = ("course", "digital")


#: Nose shapes of a balanced elevator (DATCOM 6.1.3; Digital DATCOM $SYMFLP NTYPE 1, 2, 3).
ELEVATOR_NOSES = ("round", "elliptic", "sharp")


def _span_fractions(field: str, value) -> tuple[float, float]:
    """(inner, outer) span stations as fractions of the semispan, 0 <= inner < outer <= 1."""
    try:
        y1, y2 = (finite(field, v) for v in value)
    except (TypeError, ValueError):
        raise InputError("must be two fractions of the semispan [inner, outer]",
                         field=field) from None
    if not 0.0 <= y1 < y2 <= 1.0:
        raise InputError(f"needs 0 <= inner < outer <= 1 (fractions of the semispan), "
                         f"got [{y1:g}, {y2:g}]", field=field)
    return y1, y2


@dataclass(frozen=True)
class AeroInputs:
    """Aerodynamic inputs that geometry alone does not give (the ``[aero]`` table).

    Parameters
    ----------
    CD0 : float, optional
        Zero-lift drag coefficient of the parabolic polar (course eq. 6.25).
    CD : float, optional
        Or the trim drag coefficient itself (give one of CD0 and CD).
    oswald : float, optional
        Oswald factor e, 0 < e <= 1 (else Raymer's fit, :func:`lift.oswald_factor`).
    le_radius : float, optional
        DATCOM method: the wing section's leading-edge radius as a fraction of the chord
        (Digital DATCOM's LERI). With it, the K of DATCOM 7.1.2.3 (wing C_Y_p, C_n_p) comes
        from DATCOM 4.1.5.2's drag due to lift with leading-edge suction as Digital DATCOM's
        CDRAG computes it; without it, from the parabolic polar with ``oswald`` (a warning).
    section_lift_slope, tail_section_lift_slope : float
        Incompressible section lift-curve slopes of the wing and tail [1/rad]
        (default 2 pi, thin-aerofoil theory).
    section_delta_y, section_cl_max : float, optional
        DATCOM method, ``datcom_variant = "digital"``: the wing section's leading-edge
        sharpness parameter Delta y (percent chord) and maximum lift coefficient (a deck's
        DELTAY and CLMAX). With both, the wing's C_m_alpha varies with alpha through the
        centre of pressure of DATCOM 4.1.4.3 and the alpha_CLmax of DATCOM 4.1.3.4
        (:mod:`flightdyn.datcom.wing_cp`).
    fin_section_lift_slope : float, optional
        Incompressible section lift-curve slope of the fin [1/rad] (DATCOM method; default the
        tail's).
    tail_efficiency : float
        Tail dynamic-pressure ratio eta_H, 0 < . <= 1 (default 0.9).
    elevator_chord_ratio : float, optional
        Elevator chord over tail chord, for a2; needed unless a2 is given.
    elevator_span_ratio : float
        Elevator span over tail span (default 1).
    alpha_zero_lift : float
        Wing zero-lift angle relative to its root chord [rad] (default 0).
    downwash : str
        ``"datcom"`` (course eq. 6.33-6.37, default) or ``"lifting-line"``.
    fuselage_moment : bool
        Apply Multhopp's fuselage shift of h0 when a fuselage is given (default True).
    dCL_dM, dCD_dM, dCm_dM : float
        Mach derivatives (default 0).
    kinematics : str
        ``"course"`` or ``"exact"`` (see :class:`Kinematics`).
    added_mass : bool
        Include the readable added-mass terms (first-principles module).
    cmq_wing_factor : float, optional
        DATCOM's K factor of the wing pitch damping (course eq. 6.59, Fig. 6.9), 0 < K <= 1
        (DATCOM method only; 1 when not given).
    aileron_chord_ratio : float, optional
        Aileron chord over wing chord (DATCOM method).
    aileron_span : (float, float), optional
        Inner and outer ends of the aileron as fractions of the wing semispan.
    rudder_chord_ratio : float, optional
        Rudder chord over fin chord (DATCOM method).
    wing_body_lift : str
        Wing-body lift and aerodynamic centre of the DATCOM method (:mod:`flightdyn.datcom`):
        ``"datcom"`` (default; DATCOM 4.3.1.2 / 4.3.2.1, [K_N + K_W(B) + K_B(W)] on the
        exposed wing, slender-body factors of NACA Report 1307) or ``"course"`` (course eq.
        6.30-6.31, K_WB on the whole wing, and Multhopp's body moment). The first-principles
        estimator always uses K_WB.
    datcom_variant : str
        DATCOM method, where DATCOM (as Digital DATCOM applies it) and the course's forms
        differ: ``"course"`` (default for geometry files) or ``"digital"`` (the default for
        Digital DATCOM decks, :mod:`flightdyn.datcom.from_deck`). Today: the fin's yaw-rate
        terms C_n_r, C_l_r, C_Y_r with the sidewash factor (1 + d sigma/d beta) eta_v
        (DATCOM 7.4.3.1-3) or without it (course eq. 7.15, 7.25, 7.35); the fin's roll-rate
        terms C_Y_p, C_n_p (DATCOM 7.4.2.1, 7.4.2.3 or course eq. 7.15, 7.35); the wing's
        C_Y_beta, C_n_beta and a two-panel wing's C_l_beta as Digital's SUBLAT evaluates
        them (:mod:`flightdyn.datcom.wing_sideslip`) or the low-speed forms; with
        ``downwash = "datcom"``, the downwash at the tail by DATCOM 4.4.1's vortex-sheet
        method (:mod:`flightdyn.datcom.downwash`) and the tail's arms to the exposed tail's
        MAC quarter chord, or the course's closed form (eq. 6.33-6.37) and the tail's MAC
        quarter chord.
    flap_chord_ratio : float, optional
        DATCOM method: a plain trailing-edge wing flap (chord ratio) for C_L_df ...
    flap_span : (float, float), optional
        ... between these fractions of the wing semispan.
    spoiler : dict, optional
        DATCOM method: one spoiler, keys ``projection`` (h/c), ``position`` (x_s/c of its
        lip) and ``span`` (inner, outer fractions of the semispan), for its rolling moment.
    elevator_span : (float, float), optional
        DATCOM method: inner and outer ends of the elevator as fractions of the tail
        semispan (instead of 0 .. elevator_span_ratio).
    tail_section : str, optional
        NACA designation of the tailplane section (e.g. ``"0012"``,
        :func:`flightdyn.datcom.naca.section_from_naca`): with ``elevator_chord_ratio`` the
        elevator hinge-moment derivatives b1, b2 are estimated (DATCOM 6.1.3, 6.1.6;
        :mod:`flightdyn.datcom.hinge`) for the controls-free analysis.
    elevator_section : dict, optional
        DATCOM method, instead of ``tail_section``: the tail section's numbers as a Digital
        DATCOM deck gives them, ``thickness_ratio`` (TOVC), ``tan_half_te`` (PHETE),
        optional ``tan_half_te_95`` (PHETEP) and ``hinge_thickness`` (TC over c_f).
    elevator_balance_ratio : float
        Nose (overhang) balance c_b/c_f of the elevator, 0 <= . < 1 (default 0, none).
    elevator_nose : str
        Nose shape of a balanced elevator: ``"round"`` (default), ``"elliptic"`` or
        ``"sharp"`` (DATCOM figures 6.1.3.1-12A, 6.1.3.2-13).
    propeller : dict, optional
        DATCOM method: the propeller(s) for Ribner's normal-force terms, with keys
        ``diameter`` [m], ``blades`` (2, 3, 4 or 6), ``blade_angle`` at 0.75 R [rad], ``x``
        (station of the disk, same datum as the geometry [m]) and ``count`` (default 1).
    """

    CD0: float | None = None
    CD: float | None = None
    oswald: float | None = None
    section_lift_slope: float = lift.TWO_PI
    tail_section_lift_slope: float | None = None
    fin_section_lift_slope: float | None = None
    tail_efficiency: float = 0.9
    elevator_chord_ratio: float | None = None
    elevator_span_ratio: float = 1.0
    alpha_zero_lift: float = 0.0
    downwash: str = "datcom"
    fuselage_moment: bool = True
    dCL_dM: float = 0.0
    dCD_dM: float = 0.0
    dCm_dM: float = 0.0
    kinematics: str = "course"
    added_mass: bool = False
    cmq_wing_factor: float | None = None
    aileron_chord_ratio: float | None = None
    aileron_span: tuple[float, float] | None = None
    rudder_chord_ratio: float | None = None
    wing_body_lift: str = "datcom"
    datcom_variant: str = "course"
    propeller: dict | None = None
    flap_chord_ratio: float | None = None
    flap_span: tuple[float, float] | None = None
    spoiler: dict | None = None
    le_radius: float | None = None
    section_delta_y: float | None = None
    section_cl_max: float | None = None
    elevator_span: tuple[float, float] | None = None
    tail_section: str | None = None
    elevator_section: dict | None = None
    elevator_balance_ratio: float = 0.0
    elevator_nose: str = "round"

    def __post_init__(self) -> None:
        """Check and normalise every field (located errors ``aero.NAME``)."""
        put = lambda k, v: object.__setattr__(self, k, v)  # noqa: E731
        for check in (_check_drag, _check_slopes_and_fractions, _check_controls,
                      _check_devices, _check_options):
            check(self, put)


def _check_drag(self: "AeroInputs", put: Callable[[str, Any], None]) -> None:
    """The drag: exactly one of CD0 and CD, positive."""
    if (self.CD0 is None) == (self.CD is None):
        raise InputError("give the drag as CD0 (zero-lift drag of the polar) or CD (trim "
                         "drag coefficient), exactly one of them", field="aero.CD0")
    for k in ("CD0", "CD"):
        if getattr(self, k) is not None:
            v = finite(f"aero.{k}", getattr(self, k))
            if not v > 0.0:
                raise InputError(f"must be positive, got {v!r}", field=f"aero.{k}")
            put(k, v)


def _check_slopes_and_fractions(self: "AeroInputs", put: Callable[[str, Any], None]) -> None:
    """Section slopes, Oswald factor, tail efficiency, elevator span ratio, leading-edge radius."""
    for k in ("section_lift_slope",):
        put(k, positive(f"aero.{k}", getattr(self, k)))
    for k in ("tail_section_lift_slope", "fin_section_lift_slope"):
        if getattr(self, k) is not None:
            put(k, positive(f"aero.{k}", getattr(self, k)))
    for k in ("oswald", "tail_efficiency", "elevator_span_ratio"):
        v = getattr(self, k)
        if v is not None:
            v = finite(f"aero.{k}", v)
            if not 0.0 < v <= 1.0:
                raise InputError(f"must be in (0, 1], got {v!r}", field=f"aero.{k}")
            put(k, v)
    if self.le_radius is not None:
        v = finite("aero.le_radius", self.le_radius)
        if not 0.0 < v < 0.5:
            raise InputError(f"the leading-edge radius is a fraction of the chord in "
                             f"(0, 0.5), got {v!r}", field="aero.le_radius")
        put("le_radius", v)
    for k in ("section_delta_y", "section_cl_max"):
        if getattr(self, k) is not None:
            put(k, positive(f"aero.{k}", getattr(self, k)))


def _check_controls(self: "AeroInputs", put: Callable[[str, Any], None]) -> None:
    """Control chord ratios, spans, the elevator's balance, nose and section, the flap."""
    if self.elevator_chord_ratio is not None:
        lift.flap_effectiveness(self.elevator_chord_ratio)  # validates
    for k in ("aileron_chord_ratio", "rudder_chord_ratio", "flap_chord_ratio"):
        v = getattr(self, k)
        if v is not None:
            v = finite(f"aero.{k}", v)
            if not 0.0 < v <= 1.0:
                raise InputError(f"chord ratio must be in (0, 1], got {v!r}",
                                 field=f"aero.{k}")
            put(k, v)
    for k in ("aileron_span", "flap_span", "elevator_span"):
        if getattr(self, k) is not None:
            put(k, _span_fractions(f"aero.{k}", getattr(self, k)))
    put("elevator_balance_ratio", finite("aero.elevator_balance_ratio",
                                         self.elevator_balance_ratio))
    if not 0.0 <= self.elevator_balance_ratio < 1.0:
        raise InputError(f"the nose balance is c_b/c_f in [0, 1), got "
                         f"{self.elevator_balance_ratio!r}",
                         field="aero.elevator_balance_ratio")
    if self.elevator_nose not in ELEVATOR_NOSES:
        raise InputError(f"unknown elevator nose shape {self.elevator_nose!r}; valid: "
                         f"{', '.join(ELEVATOR_NOSES)}", field="aero.elevator_nose")
    if self.elevator_section is not None:
        es = dict(self.elevator_section)
        for k in ("thickness_ratio", "tan_half_te"):
            if k not in es:
                raise InputError(f"elevator_section needs '{k}'",
                                 field=f"aero.elevator_section.{k}")
        for k, v in es.items():
            if k not in ("thickness_ratio", "tan_half_te", "tan_half_te_95",
                         "hinge_thickness"):
                raise InputError(f"unknown elevator_section key '{k}'",
                                 field="aero.elevator_section")
            es[k] = finite(f"aero.elevator_section.{k}", v)
            if not 0.0 <= es[k] < 1.0:
                raise InputError(f"must be in [0, 1), got {v!r}",
                                 field=f"aero.elevator_section.{k}")
        put("elevator_section", es)
    if self.tail_section is not None and not isinstance(self.tail_section, str):
        raise InputError("tail_section is a NACA designation such as \"0012\"",
                         field="aero.tail_section")
    if (self.flap_chord_ratio is None) != (self.flap_span is None):
        raise InputError("a wing flap needs both flap_chord_ratio and flap_span",
                         field="aero.flap_span" if self.flap_span is None
                         else "aero.flap_chord_ratio")


def _check_devices(self: "AeroInputs", put: Callable[[str, Any], None]) -> None:
    """The spoiler and the propeller tables."""
    if self.spoiler is not None:
        sp = dict(self.spoiler)
        for k in ("projection", "position", "span"):
            if k not in sp:
                raise InputError(f"the spoiler needs '{k}'", field=f"aero.spoiler_{k}")
        for k in ("projection", "position"):
            sp[k] = finite(f"aero.spoiler_{k}", sp[k])
            if not 0.0 < sp[k] < 1.0:
                raise InputError(f"must be a fraction of the chord in (0, 1), got "
                                 f"{sp[k]!r}", field=f"aero.spoiler_{k}")
        sp["span"] = _span_fractions("aero.spoiler_span", sp["span"])
        put("spoiler", sp)
    if self.propeller is not None:
        pr = dict(self.propeller)
        for k in ("diameter", "blades", "blade_angle", "x"):
            if k not in pr:
                raise InputError(f"the propeller needs '{k}'", field=f"aero.propeller_{k}")
        pr["diameter"] = positive("aero.propeller_diameter", pr["diameter"])
        pr["blade_angle"] = finite("aero.propeller_blade_angle", pr["blade_angle"])
        pr["x"] = finite("aero.propeller_x", pr["x"])
        for k in ("blades", "count"):
            v = pr.get(k, 1)
            if isinstance(v, bool) or not float(v).is_integer() or v < 1:
                raise InputError(f"must be a positive whole number, got {v!r}",
                                 field=f"aero.propeller_{k}")
            pr[k] = int(v)
        put("propeller", pr)


def _check_options(self: "AeroInputs", put: Callable[[str, Any], None]) -> None:
    """The pitch-damping factor, zero-lift angle, Mach derivatives and the method choices."""
    if self.cmq_wing_factor is not None:
        v = finite("aero.cmq_wing_factor", self.cmq_wing_factor)
        if not 0.0 < v <= 1.0:
            raise InputError(f"must be in (0, 1], got {v!r}", field="aero.cmq_wing_factor")
        put("cmq_wing_factor", v)
    for k in ("alpha_zero_lift", "dCL_dM", "dCD_dM", "dCm_dM"):
        put(k, finite(f"aero.{k}", getattr(self, k)))
    if abs(self.alpha_zero_lift) > math.radians(20):
        raise InputError(f"zero-lift angle {math.degrees(self.alpha_zero_lift):.1f} deg is "
                         "implausible (|alpha_0L| <= 20 deg)", field="aero.alpha_zero_lift")
    if self.downwash not in DOWNWASH_METHODS:
        raise InputError(f"must be one of {', '.join(DOWNWASH_METHODS)}, got "
                         f"{self.downwash!r}", field="aero.downwash")
    if self.datcom_variant not in DATCOM_VARIANTS:
        raise InputError(f"datcom_variant must be one of {', '.join(DATCOM_VARIANTS)}, got "
                         f"{self.datcom_variant!r}", field="aero.datcom_variant")
    if self.wing_body_lift not in WING_BODY_LIFT_METHODS:
        raise InputError(f"must be one of {', '.join(WING_BODY_LIFT_METHODS)}, got "
                         f"{self.wing_body_lift!r}", field="aero.wing_body_lift")
    try:
        Kinematics(self.kinematics)
    except ValueError:
        raise InputError(f"must be one of {', '.join(k.value for k in Kinematics)}, got "
                         f"{self.kinematics!r}", field="aero.kinematics") from None
    for k in ("fuselage_moment", "added_mass"):
        if not isinstance(getattr(self, k), bool):
            raise InputError(f"must be true or false, got {getattr(self, k)!r}",
                             field=f"aero.{k}")
