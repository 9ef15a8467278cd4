"""Digital DATCOM input decks through flightdyn's DATCOM-method estimator.

:func:`estimate_deck` takes one case of a for005 deck (:mod:`flightdyn.datcom.deck`), one
of its Mach numbers and altitudes, and runs :func:`flightdyn.datcom.estimate.datcom_derivatives`
on its geometry:

* flight condition: ISA at ALT(i) and MACH(i) (LOOP = 1 pairs them; with LOOP = 2 or 3 any
  pair may be chosen); VINF, PINF, TINF override the ISA values where given;
* section lift slopes: CLALPA of $WGSCHR / $HTSCHR / $VTSCHR at that Mach (per rad at M;
  converted to the incompressible value c_l_alpha(M) beta that
  :func:`flightdyn.estimation.lift.lift_curve_slope` takes), else 2 pi;
* trim lift coefficient: from WT ($FLTCON) at that condition, else the ``CL`` given; with
  neither, the estimate is made at every ALSCHD angle of attack, as Digital DATCOM prints
  it (:func:`estimate_deck`'s ``by_alpha``);
* drag: ``CD0`` given, or -- by default -- Digital DATCOM's zero-lift drag build-up
  (:func:`flightdyn.datcom.drag.zero_lift_drag`: skin friction, form factors, R_LS, body
  base drag) from the deck's t/c, x/c of maximum thickness, exposed semispans and RNNUB,
  with the wing's own share used in the wing's C_n_r (DATCOM 7.1.3.3);
* the wing's leading-edge radius LERI ($WGSCHR) and RNNUB: the K of DATCOM 7.1.2.3 (wing
  C_Y_p, C_n_p) from DATCOM 4.1.5.2's drag due to lift with leading-edge suction, as Digital
  DATCOM's CDRAG (``aero.le_radius``; RNNUB, else V/nu of the ISA, for the Reynolds number);
* no inertia: the result's ``aircraft`` is None (derivatives only; no modes).

Printed derivatives follow the deck's DERIV card on request (:func:`per_degree`): DATCOM
prints every derivative, the rate ones included, per degree unless DERIV RAD.
"""

from __future__ import annotations

import math
from dataclasses import replace

from ..properties import FlightCondition
from ..errors import InputError
from ..estimation.longitudinal import AeroInputs
from ..validation import check
from .deck import DatcomInput, deck_to_case, load_deck, parse_deck
from .deck_schema import DIM_UNITS
from .estimate import DatcomResult, datcom_derivatives
from .results import AlphaPoint

__all__ = ["estimate_deck", "estimate_deck_file", "per_degree", "by_alpha_table"]

#: The columns of Digital DATCOM's static and dynamic derivative prints (its labels) and
#: flightdyn's names, in its order.
STATIC_COLUMNS = (("CLA", "CL_alpha"), ("CMA", "Cm_alpha"), ("CYB", "CY_beta"),
                  ("CNB", "Cn_beta"), ("CLB", "Cl_beta"))
DYNAMIC_COLUMNS = (("CLQ", "CL_q"), ("CMQ", "Cm_q"), ("CLAD", "CL_alphadot"),
                   ("CMAD", "Cm_alphadot"), ("CLP", "Cl_p"), ("CYP", "CY_p"), ("CNP", "Cn_p"),
                   ("CNR", "Cn_r"), ("CLR", "Cl_r"))


def _line(inp: DatcomInput, nl: str, var: str) -> int | None:
    """Line of ``nl.var`` in the deck of ``inp`` (None when unknown)."""
    v = inp.case.get(nl, var) if inp.case is not None else None
    return None if v is None else v.line


def _cl_alpha(sec: dict, i: int, machs) -> float | None:
    v = (sec or {}).get("cl_alpha")
    if v is None:
        return None
    vals = v if isinstance(v, (tuple, list)) else (v,)
    j = min(i, len(vals) - 1)
    return float(vals[j]) * math.sqrt(1.0 - min(machs[j], 0.99) ** 2)


def estimate_deck(inp: DatcomInput, *, mach_index: int = 0, altitude_index: int | None = None,
                  CD0: float | None = None, CL: float | None = None,
                  file: str = "<deck>", **aero_kw) -> DatcomResult:
    """DATCOM-method derivatives of one deck case at MACH(mach_index), ALT(altitude_index).

    ``CD0`` is estimated when not given (module docstring). The derivatives are at the trim
    C_L of WT, or at ``CL`` when given; with neither, they are estimated at every angle of
    ALSCHD (the result's ``by_alpha``, one :class:`~flightdyn.datcom.results.AlphaPoint`
    each: the lift linear, C_L = C_L_alpha (alpha + i_w - alpha_0), or with a deck's
    experimental wing-body lift ($EXPRnn CLWB) CLWB plus the tail's lift, as Digital DATCOM
    prints it (:func:`_schedule_lift`), the moment C_m = C_m0 +
    C_m_alpha C_L/C_L_alpha with the wing's C_m0 of DATCOM 4.1.4.1 from the section's CMO)
    and the result itself is the point nearest alpha = 0.
    ``aero_kw`` go to :class:`AeroInputs` (e.g. ``elevator_chord_ratio``, ``oswald``).
    An input error of the estimate itself (a geometry the methods cannot take) names the
    deck ``file`` and the line of the case.
    """
    try:
        if CL is None and inp.weight is None:
            return _estimate_by_alpha(inp, mach_index, altitude_index, CD0, file, aero_kw)
        return _estimate_deck(inp, mach_index, altitude_index, CD0, CL, file, aero_kw)
    except InputError as exc:
        if exc.file:
            raise
        raise type(exc)(exc.message + " (in the geometry or condition of this deck case)",
                        file=file, line=inp.case.line if inp.case is not None else None,
                        field=exc.field) from None


def _estimate_deck(inp: DatcomInput, mach_index: int, altitude_index: int | None,
                   CD0: float | None, CL: float | None, file: str,
                   aero_kw: dict) -> DatcomResult:
    g = inp.geometry
    body_alone = _check_geometry(inp, file)
    cond, mach, alt, ia = _condition(inp, mach_index, altitude_index, file)
    if CD0 is not None:
        CD0 = check("coefficient", CD0, field="CD0")
    drag_notes: list[str] = []
    CD0_wing = None
    if CD0 is None:
        CD0, CD0_wing, drag_notes = _deck_drag(inp, mach_index, mach, alt)
    CL = _trim_lift(inp, cond, CL, mach_index, ia, file)
    rn = inp.reynolds_per_length[mach_index] if inp.reynolds_per_length else None
    if body_alone:
        from .body_alone import body_alone_derivatives
        res = body_alone_derivatives(g, cond, CD0=CD0, CL=CL, reynolds_per_length=rn)
    else:
        aero = AeroInputs(CD0=CD0, **_aero_keywords(inp, mach_index, aero_kw))
        # DATCOM's r1 of the fin (figures 5.3.1.1-22A, -22D): the part of the theoretical
        # panel inside the body, SSPN - SSPNE of $VTPLNF, as Digital DATCOM's SUBLAT takes it
        vtp = inp.planforms.get("vertical_tail") or {}
        r1 = (g.vertical_tail.semispan - vtp["exposed_semispan"]
              if g.vertical_tail is not None and vtp.get("exposed_semispan") else None)
        # and the wing's: the exposed panel begins at the body side SSPN - SSPNE of $WGPLNF
        wgp = inp.planforms.get("wing") or {}
        r_w = (g.wing.semispan - wgp["exposed_semispan"]
               if wgp.get("exposed_semispan") and g.fuselage is not None else None)
        # and the tailplane's, SSPN - SSPNE of $HTPLNF
        htp = inp.planforms.get("horizontal_tail") or {}
        r_h = (g.horizontal_tail.semispan - htp["exposed_semispan"]
               if htp.get("exposed_semispan") and g.horizontal_tail is not None
               and g.fuselage is not None else None)
        res = datcom_derivatives(g, cond, None, aero, CL=CL, CD0_wing=CD0_wing,
                                 reynolds_per_length=rn, fin_body_radius=r1,
                                 wing_body_radius=r_w, tail_body_radius=r_h,
                                 experimental=_experimental_data(inp, mach_index),
                                 wing_cm0=_wing_cm0(inp)[0],
                                 deck_chord=g.reference_geometry().c / DIM_UNITS[inp.dim],
                                 planform_type=wgp.get("type", 1),
                                 alpha_schedule=tuple(inp.alphas) or None,
                                 name=inp.caseid or "deck case",
                                 title=inp.caseid or "Digital DATCOM deck case")
    notes = [f"deck case at Mach {mach:g}, altitude {alt:g} m (ISA), C_L = {CL:.4g}"] + drag_notes
    return replace(res, warnings=res.warnings + tuple(notes) + tuple(inp.notes))


def _experimental_data(inp: DatcomInput, mach_index: int) -> dict | None:
    """The wing-body slopes CLAWB, CMAWB of the case's $EXPRnn, nn the Mach number's index
    (Digital DATCOM's experimental data, one namelist per Mach number), per rad: one value,
    or one per ALSCHD angle, and its wing-body lift CLWB per ALSCHD angle (``CL_wb``).
    Digital substitutes them for its estimates; None without."""
    case = inp.case
    if case is None:
        return None
    nl = f"EXPR{mach_index + 1:02d}"
    per = 180.0 / math.pi if inp.deriv_unit == "deg" else 1.0
    out = {}
    for var, key, k in (("CLAWB", "CLa_wb", per), ("CMAWB", "Cma_wb", per),
                        ("CLWB", "CL_wb", 1.0)):
        v = case.get(nl, var)
        if v is not None and v.data:
            out[key] = (tuple(inp.alphas), tuple(float(x) * k for x in v.data),
                        f"${nl} {var} (line {v.line})")
    return out or None


def _check_geometry(inp: DatcomInput, file: str) -> bool:
    """Whether the case is a body alone; an InputError if it has neither wing nor body."""
    g = inp.geometry
    body_alone = g is not None and g.wing is None and g.fuselage is not None
    if g is None or (g.wing is None and not body_alone):
        raise InputError("this deck case has no wing ($WGPLNF) and no body ($BODY): the "
                         "DATCOM-method estimate needs a wing or a body", file=file,
                         field="WGPLNF")
    return body_alone


def _condition(inp: DatcomInput, mach_index: int, altitude_index: int | None, file: str
               ) -> tuple[FlightCondition, float, float, int]:
    """The ISA condition of MACH(mach_index), ALT(altitude index), checked subsonic; returns
    (condition, Mach, altitude, altitude index)."""
    if not inp.machs:
        raise InputError("the case gives no MACH in $FLTCON", file=file, field="FLTCON.MACH")
    if not 0 <= mach_index < len(inp.machs):
        raise InputError(f"Mach index {mach_index + 1} is outside 1..{len(inp.machs)}",
                         file=file, field="FLTCON.MACH")
    alts = inp.altitudes or (0.0,)
    ia = mach_index if altitude_index is None and inp.loop == 1 else (altitude_index or 0)
    ia = min(ia, len(alts) - 1) if altitude_index is None else ia
    if not 0 <= ia < len(alts):
        raise InputError(f"altitude index {ia + 1} is outside 1..{len(alts)}", file=file,
                         field="FLTCON.ALT")
    mach, alt = inp.machs[mach_index], alts[ia]
    line = _line(inp, "FLTCON", "MACH")
    if not mach < 1.0:
        raise InputError(f"MACH({mach_index + 1}) = {mach:g}: the DATCOM-method estimate is "
                         "subsonic (0 < Mach < 1)", file=file, line=line, field="FLTCON.MACH")
    try:
        cond = FlightCondition.from_mach(alt, mach)
    except InputError as exc:
        raise InputError(exc.message, file=file, line=line, field="FLTCON.MACH") from None
    return cond, mach, alt, ia


def _deck_drag(inp: DatcomInput, mach_index: int, mach: float, alt: float
               ) -> tuple[float, float | None, list[str]]:
    """The zero-lift drag build-up of the deck's geometry (:func:`flightdyn.datcom.drag.
    zero_lift_drag` with its sections, exposed spans and RNNUB); returns (C_D0, the wing's
    share, notes)."""
    from .drag import zero_lift_drag
    g = inp.geometry
    notes: list[str] = []
    names = [k for k in ("wing", "horizontal_tail", "vertical_tail") if getattr(g, k) is not None]
    secs = {k: inp.section.get(k) or {} for k in names}
    for k in names:
        if "t_over_c" not in secs[k]:
            notes.append(f"no thickness ratio for the {k.replace('_', ' ')} section (no TOVC in "
                         "$xxSCHR and no NACA card that gives one): its zero-lift drag is the "
                         "flat-plate skin friction alone (t/c = 0 in the form factor of DATCOM "
                         "4.1.5.1); give TOVC, a NACA card, or the zero-lift drag (--cd0)")
    rn = inp.reynolds_per_length[mach_index] if inp.reynolds_per_length else None
    dr = zero_lift_drag(
        g, mach=mach, altitude=alt, reynolds_per_length=rn,
        thickness_ratio={k: secs[k].get("t_over_c", 0.0) for k in names},
        max_thickness_position={k: secs[k].get("x_over_c", 0.3) for k in names},
        exposed_span={k: inp.planforms[k]["exposed_semispan"] for k in names
                      if (inp.planforms.get(k) or {}).get("exposed_semispan")},
        wetted_area="digital")
    wing = dr.components.get("wing") if g.wing is not None else None
    notes.insert(0, f"C_D0 = {dr.total:.5f} from the zero-lift drag build-up "
                    f"(flightdyn.datcom.drag" + (f"; wing {wing:.5f})" if wing is not None
                                                 else ")"))
    return dr.total, wing, notes + list(dr.warnings)


def _trim_lift(inp: DatcomInput, cond: FlightCondition, CL: float | None, mach_index: int,
               ia: int, file: str) -> float:
    """The given C_L (checked), else W/(q S) from WT."""
    if CL is not None:
        return check("coefficient", CL, field="CL")
    if inp.weight is None:
        raise InputError("the deck gives no weight (WT in $FLTCON): give the trim lift "
                         "coefficient (--cl)", file=file, field="FLTCON.WT")
    CL = inp.weight / (cond.dynamic_pressure * inp.geometry.reference_geometry().S)
    try:
        return check("coefficient", CL, field="FLTCON.WT")
    except InputError as exc:
        raise InputError(f"the trim lift coefficient C_L = W/(q S) from WT at MACH("
                         f"{mach_index + 1}) and ALT({ia + 1}) is out of range: "
                         f"{exc.message}; give the trim lift coefficient (--cl)",
                         file=file, line=_line(inp, "FLTCON", "WT"),
                         field="FLTCON.WT") from None


def _aero_keywords(inp: DatcomInput, mach_index: int, aero_kw: dict) -> dict:
    """The AeroInputs keywords of the deck: its $SYMFLP / $ASYFLP controls, the section
    slopes of CLALPA, the wing's LERI, Digital's variant of DATCOM; the caller's ``aero_kw``
    win."""
    kw = {**inp.controls, **aero_kw}     # the $SYMFLP / $ASYFLP devices; the caller's win
    kw.setdefault("datcom_variant", "digital")   # DATCOM as Digital DATCOM applies it
    # q_H/q_inf = 1: a deck gives no tail efficiency. Digital computes the wake's loss
    # (DATCOM 4.4.1, its DYPRLS: ex3 prints Q/QINF 0.909 at alpha 0, 1.0 from 8 deg) on a
    # tail lift slope of its own; the theoretical tail's slope at the full dynamic pressure
    # reproduces its printed tail terms within 5 % (docs/datcom.md), the wake loss is not
    # modelled
    kw.setdefault("tail_efficiency", 1.0)
    for role, key in (("wing", "section_lift_slope"),
                      ("horizontal_tail", "tail_section_lift_slope"),
                      ("vertical_tail", "fin_section_lift_slope")):
        s = _cl_alpha(inp.section.get(role), mach_index, inp.machs)
        if s is not None:
            kw.setdefault(key, s)
    wsec = inp.section.get("wing") or {}
    leri = wsec.get("le_radius")
    if leri is not None and float(leri) > 0.0:
        kw.setdefault("le_radius", float(leri))
    # the section's Delta y and c_lmax (at MACH(i), the last given beyond): the wing's
    # centre of pressure with alpha (DATCOM 4.1.4.3, flightdyn.datcom.wing_cp)
    dy, clm = wsec.get("delta_y"), wsec.get("cl_max")
    if isinstance(clm, (tuple, list)):
        clm = clm[min(mach_index, len(clm) - 1)] if clm else None
    if dy is not None and clm is not None and float(dy) > 0.0 and float(clm) > 0.0:
        kw.setdefault("section_delta_y", float(dy))
        kw.setdefault("section_cl_max", float(clm))
    return kw


def _estimate_by_alpha(inp: DatcomInput, mach_index: int, altitude_index: int | None,
                       CD0: float | None, file: str, aero_kw: dict) -> DatcomResult:
    """The estimate at every ALSCHD angle of a deck without WT (:func:`estimate_deck`)."""
    _check_geometry(inp, file)
    if not inp.alphas:
        raise InputError("the deck gives no weight (WT in $FLTCON) and no angles of attack "
                         "(ALSCHD): give the trim lift coefficient (--cl)", file=file,
                         field="FLTCON.ALSCHD")
    first = _estimate_deck(inp, mach_index, altitude_index, CD0, 0.0, file, aero_kw)
    CLa = first.value("CL_alpha")
    aero = AeroInputs(CD0=1.0, **aero_kw)          # the zero-lift angle the estimate uses
    i_w = inp.geometry.wing.incidence if inp.geometry.wing is not None else 0.0
    cm0, cm0_how = _wing_cm0(inp)
    clwb = _schedule_lift(inp, mach_index, aero_kw, first)
    points, results = [], []
    for j, a in enumerate(inp.alphas):
        CL = CLa * (a + i_w - aero.alpha_zero_lift)
        if clwb is not None and j < len(clwb[0]):
            CL = clwb[0][j] + clwb[1] * (a + i_w - aero.alpha_zero_lift)
        res = _estimate_deck(inp, mach_index, altitude_index, CD0, CL, file, aero_kw)
        cm = cm0 + res.value("Cm_alpha") * CL / res.value("CL_alpha")
        points.append(AlphaPoint(a, CL, res.CD, cm,
                                 {k: d.value for k, d in res.derivatives.items()}))
        results.append(res)
    k = min(range(len(points)), key=lambda i: abs(points[i].alpha))
    lift_how = ("C_L = CLWB + C_L_alpha,tail (alpha + i_w - alpha_0), the experimental "
                "wing-body lift and the tail's, as Digital DATCOM's" if clwb is not None else
                "the lift linear, C_L = C_L_alpha (alpha + i_w - alpha_0)")
    note = (f"no WT and no C_L given: the derivatives at each of the {len(points)} ALSCHD "
            f"angles (by_alpha), with {lift_how}, and C_m = C_m0 + C_m_alpha C_L/C_L_alpha, {cm0_how}; this set is at "
            f"alpha = {math.degrees(points[k].alpha):g} deg")
    return replace(results[k], by_alpha=tuple(points),
                   warnings=results[k].warnings + (note,))


def _schedule_lift(inp: DatcomInput, mach_index: int, aero_kw: dict, first: DatcomResult
                   ) -> tuple[tuple[float, ...], float] | None:
    """A deck's experimental wing-body lift CLWB per ALSCHD angle ($EXPRnn) and the tail's
    lift slope of the estimate (its share of C_L_alpha): Digital DATCOM's C_L at each angle
    is CLWB plus the tail's lift (DATCOM's experimental-data option), so the by-alpha
    estimate is made at that C_L (``datcom_variant = "digital"``; None otherwise)."""
    exp = (_experimental_data(inp, mach_index) or {}).get("CL_wb")
    if exp is None or aero_kw.get("datcom_variant", "digital") != "digital":
        return None
    tail = first.derivatives["CL_alpha"].components.get("horizontal_tail", 0.0)
    return exp[1], tail


def _wing_cm0(inp: DatcomInput) -> tuple[float, str]:
    """The wing's zero-lift pitching moment on S and c, DATCOM 4.1.4.1 for an untwisted
    wing of constant section: C_m0 = A cos^2(L_c/4) / (A + 2 cos L_c/4) c_m0 (S_w c_w)/(S c),
    c_m0 the section's CMO; 0 without CMO. Returns (C_m0, a phrase saying which)."""
    cm0_sec = (inp.section.get("wing") or {}).get("cm0")
    if cm0_sec is None or inp.geometry.wing is None:
        return 0.0, "C_m0 = 0 (no wing section CMO)"
    g = inp.geometry
    w = g.wing
    ref = g.reference_geometry()
    A, cosl = w.aspect_ratio, math.cos(w.panels[0].sweep(0.25))
    cm0 = A * cosl ** 2 / (A + 2.0 * cosl) * float(cm0_sec) * w.area * w.mac / (ref.S * ref.c)
    return cm0, (f"C_m0 = {cm0:.4g} the wing's, DATCOM 4.1.4.1 from CMO = {float(cm0_sec):g} "
                 "(untwisted, no compressibility factor; the body's and tail's C_m0 not "
                 "included)")


def estimate_deck_file(path_or_text: str, *, case: int | None = None, text: bool = False,
                       **kw) -> tuple[DatcomResult, DatcomInput]:
    """Read a deck (path, or text with ``text=True``), pick ``case`` (1-based; default the
    first case with a wing) and estimate it (:func:`estimate_deck`)."""
    file = "<deck>" if text else str(path_or_text)
    deck = parse_deck(path_or_text, file) if text else load_deck(path_or_text)
    cases = list(deck.cases)
    if case is None:
        idx = next((i for i, c in enumerate(cases) if "WGPLNF" in c.namelists), None)
        if idx is None:
            raise InputError("no case of the deck has a wing ($WGPLNF)", file=file)
    else:
        idx = case - 1
        if not 0 <= idx < len(cases):
            raise InputError(f"case {case} does not exist: the deck has {len(cases)} cases",
                             file=file, field="--case")
    inp = _case_input(cases[idx], file)
    return estimate_deck(inp, file=file, **kw), inp


def _case_input(case, file: str) -> DatcomInput:
    """The case mapped as :func:`deck_to_case` does; a body-canard-wing deck (DATCOM inputs
    the foreplane as $WGPLNF and the wing as $HTPLNF, manual Table 1; Digital DATCOM runs it
    as a wing and tail) whose cg cannot lie on $WGPLNF's MAC is mapped with ``canard=True``,
    with a note, instead of refused."""
    try:
        return deck_to_case(case, file)
    except InputError as exc:
        if exc.field != "SYNTHS.XCG" or not {"WGPLNF", "HTPLNF"} <= set(case.namelists):
            raise
        try:
            inp = deck_to_case(case, file, canard=True)
        except InputError:
            raise exc from None
    note = ("mapped as a canard: the cg is off $WGPLNF's MAC range, so $WGPLNF is taken as "
            "the foreplane and $HTPLNF as the wing (DATCOM's input of a body-canard-wing)")
    return replace(inp, notes=inp.notes + (note,))


def per_degree(res: DatcomResult) -> dict[str, float]:
    """The derivatives per degree, as Digital DATCOM prints them (DERIV DEG): every angle
    and rate derivative divided by 57.3; the speed derivatives (per unit u/V) unchanged."""
    f = math.pi / 180.0
    return {k: (d.value if k in ("CL_u", "CD_u", "Cm_u") else d.value * f)
            for k, d in res.derivatives.items()}


def by_alpha_table(res: DatcomResult, unit: str = "deg", dynamic: bool = False
                   ) -> tuple[list[str], list[list[float]]]:
    """The by-alpha estimate as Digital DATCOM prints it, one row per ALSCHD angle: ALPHA
    [deg], CL, CD, CM and the static derivatives of :data:`STATIC_COLUMNS` (its first
    table), or with ``dynamic`` ALPHA and the :data:`DYNAMIC_COLUMNS` (its DAMP table); per
    degree (``unit="deg"``, DERIV DEG, Digital's default) or per radian (``"rad"``). Returns
    (column labels, rows); no rows without ``by_alpha``."""
    f = math.pi / 180.0 if unit == "deg" else 1.0
    cols = DYNAMIC_COLUMNS if dynamic else STATIC_COLUMNS
    first = ["ALPHA"] if dynamic else ["ALPHA", "CL", "CD", "CM"]
    head = first + [lab for lab, _ in cols]
    rows = [([math.degrees(p.alpha)] if dynamic else [math.degrees(p.alpha), p.CL, p.CD, p.Cm])
            + [p.derivatives[n] * f for _, n in cols] for p in res.by_alpha]
    return head, rows
