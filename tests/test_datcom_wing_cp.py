"""The wing's centre of pressure moving with alpha (DATCOM 4.1.4.3), its alpha_CLmax (DATCOM
4.1.3.4) and the body's viscous crossflow (DATCOM 4.2.2.1): flightdyn.datcom.wing_cp and
body._body_crossflow_cma, against Digital DATCOM's printed parts of sample problem 3."""

import math
import re
from pathlib import Path

import pytest

from flightdyn.datcom import estimate_deck_file, per_degree
from flightdyn.datcom.body import _body_alone, _body_crossflow_cma, _wing_body_datcom
from flightdyn.datcom.charts import chart, lookup
from flightdyn.datcom.deck import deck_to_case, load_deck
from flightdyn.datcom.wing_cp import _chart_quadratic, alpha_clmax, wing_cma_change
from flightdyn.units import FT

DIGITAL = Path(__file__).parent / "data" / "datcom" / "digital"


def _ex3():
    p = DIGITAL / "ex3_damp.inp"
    inp = deck_to_case(list(load_deck(p).cases)[0], str(p))
    return inp.geometry


def test_quadratic_extrapolation_meets_the_chart_and_is_quadratic():
    g = chart("4.1.4.3-23A").grids[0]
    # on the grid: the chart's own value
    for x in g[:3]:
        assert _chart_quadratic("4.1.4.3-23A", x, 0.3)[0] == pytest.approx(
            lookup("4.1.4.3-23A", x, 0.3)[0], abs=1e-12)
    # below it: the parabola through the first three lines (its second difference is
    # constant: equal steps give equal second differences)
    xs = [g[0] - 0.05, g[0] - 0.10, g[0] - 0.15]
    ys = [_chart_quadratic("4.1.4.3-23A", x, 0.3)[0] for x in xs]
    y0, y1, y2 = (lookup("4.1.4.3-23A", x, 0.3)[0] for x in g[:3])
    d2_chart = y0 - 2 * y1 + y2                 # steps of 0.1
    d2_out = ys[2] - 2 * ys[1] + ys[0]          # steps of 0.05: a quarter of it
    assert d2_out == pytest.approx(d2_chart / 4.0, abs=1e-12)
    w = _chart_quadratic("4.1.4.3-23A", xs[0], 0.3)[1]
    assert any("quadratically" in m for m in w)


def test_alpha_clmax_by_the_high_aspect_ratio_method():
    # ex3's exposed wing: L_LE = atan(1.1357) = 48.64 deg, Delta y 1.3 (below figure
    # 4.1.3.4-21A's 1.4: its edge), c_lmax 0.82, M 0.6; chart values read by hand:
    # C_Lmax/c_lmax 1.15 + 0.04 * 3.64/5 (21A at 1.4), Delta C_Lmax -0.10 + 0.08 * 8.64/20
    # (22 at Delta y 2, M 0.6), Delta alpha 9.76 - 0.125 * 2.33 deg (21B between 1.2 and 2)
    L = math.atan(1.1357)
    cla = 3.24                                   # any slope per rad on the wing's own area
    got, _ = alpha_clmax(L, 0.6, cla, 0.82, 1.3, 0.0)
    ratio = 1.15 + 0.04 * (math.degrees(L) - 45.0) / 5.0
    dcl = -0.10 + 0.08 * (math.degrees(L) - 40.0) / 20.0
    da12 = 8.7 + (10.15 - 8.7) * (math.degrees(L) - 45.0) / 5.0
    da20 = 6.7 + (7.7 - 6.7) * (math.degrees(L) - 45.0) / 5.0
    dal = da12 + (da20 - da12) * (1.3 - 1.2) / 0.8
    want = (ratio * 0.82 + dcl) / cla + math.radians(dal)
    assert got == pytest.approx(want, rel=2e-3)


def _ex3_wing_change(alpha_deg: float) -> float:
    g = _ex3()
    S, c = 2.25 * FT ** 2, 0.822 * FT
    wb = _wing_body_datcom(g.wing, g.fuselage, S, c, 0.6, 0.131 * 180 / math.pi * 0.8,
                           body_radius=0.21 * FT)
    # Digital's exposed-wing slope 0.04664 per deg (its print), the cg as the reference
    d, _, _ = wing_cma_change(wb["exposed"], S, 0.04664 * 180 / math.pi, wb["xr_e_mac"],
                              g.x_cg, c, math.radians(alpha_deg), 0.0, 0.6, 1.3, 0.82)
    return d / (180 / math.pi)


_AT_2 = ("at 2 deg flightdyn's change is 19 % below Digital's printed one (-0.50e-3 against "
         "-0.62e-3 per deg): there tan(alpha)/tan(alpha_CLmax) = 0.08, below figure "
         "4.1.4.3-23A's first line 0.2, where both extrapolate quadratically, and Digital "
         "prints the slope of the parabola through its schedule's 0, 2 and 4 deg (-0.56e-3 "
         "with flightdyn's moment); not resolved")


@pytest.mark.parametrize("alpha, printed_change", [
    pytest.param(2.0, -8.36e-3 + 7.74e-3, marks=pytest.mark.xfail(strict=True, reason=_AT_2)),
    (4.0, -9.10e-3 + 7.74e-3)])
def test_ex3_wing_alone_cma_change_against_digital_datcom(alpha, printed_change):
    # Digital's printed wing-alone CMA of sample problem 3 (exposed wing): -7.74e-3,
    # -8.36e-3, -9.10e-3 per deg at alpha 0, 2, 4 deg; its change with alpha within 10 %
    assert _ex3_wing_change(alpha) == pytest.approx(printed_change, rel=0.10)
    assert _ex3_wing_change(0.0) == pytest.approx(0.0, abs=1e-6)


def test_ex3_body_alone_cma_with_crossflow_against_digital_datcom():
    # Digital's printed body-alone CMA of sample problem 3: 4.95e-3 per deg at alpha 0,
    # 4.64e-3 at 4 deg
    g = _ex3()
    S, c = 2.25 * FT ** 2, 0.822 * FT
    lin = _body_alone(g.fuselage, S, c, g.x_cg)["Cma"]
    cross0, _, _ = _body_crossflow_cma(g.fuselage, S, c, g.x_cg, 0.0, 0.6)
    cross4, _, _ = _body_crossflow_cma(g.fuselage, S, c, g.x_cg, math.radians(4.0), 0.6)
    assert cross0 == 0.0
    assert (lin + cross0) / (180 / math.pi) == pytest.approx(4.95e-3, rel=0.03)
    assert (lin + cross4) / (180 / math.pi) == pytest.approx(4.64e-3, rel=0.03)


def test_course_variant_keeps_cm_alpha_constant_in_alpha():
    p = DIGITAL / "ex5.inp"
    cm = [per_degree(estimate_deck_file(p, case=1, mach_index=0, CL=cl,
                                        datcom_variant="course")[0])["Cm_alpha"]
          for cl in (0.0, 0.25)]
    assert cm[0] == pytest.approx(cm[1], rel=1e-9)
    dig = [per_degree(estimate_deck_file(p, case=1, mach_index=0, CL=cl)[0])["Cm_alpha"]
           for cl in (0.0, 0.25)]
    assert dig[1] < dig[0]                       # more stable with alpha, as Digital's


def test_low_aspect_ratio_and_two_panel_wings_stay_linear():
    # ex2's wings (A = 1.8 swept 55 deg; cranked and double delta): A cos L_LE below 2 or
    # two panels, where DATCOM 4.1.3.4's low-aspect-ratio branch applies: not changed
    p = DIGITAL / "ex2.inp"
    deck = load_deck(p)
    for case in deck.cases:
        w = deck_to_case(case, str(p)).geometry.wing
        d, how, _ = wing_cma_change(w, w.area, 3.0, 0.6, w.x_apex + w.panels[0].root_chord,
                                    w.mac, math.radians(4.0), 0.0, 0.6, 1.3, 0.82)
        assert d is None and "kept linear" in how


def test_experimental_wing_body_lift_sets_the_moments_alpha():
    # ex7's $EXPR01 CLWB is 0.204 at alpha 0 and 0.330 at 2 deg, and Digital DATCOM prints
    # C_L 0.204 and 0.339 there (CLWB plus the tail's lift): at the C_L halfway between the
    # printed ones, 0.2715, the moment's change with alpha is taken at Digital's 1 deg, not
    # at C_L/C_L_alpha (0.05 deg: the tail's lift, 0.009 at 2 deg, estimated within 10 %)
    p = DIGITAL / "ex7_damp.inp"
    res, _ = estimate_deck_file(p, case=1, mach_index=0, CL=0.2715)
    src = res.derivatives["Cm_alpha"].source
    m = re.search(r"the moment's alpha ([-0-9.e]+) deg", src)
    assert m and "CLWB" in src
    assert float(m.group(1)) == pytest.approx(1.0, abs=0.05)


@pytest.mark.parametrize("alpha, printed_CL", [(2.0, 0.339), (4.0, 0.469)])
def test_experimental_wing_body_lift_sets_the_lateral_alpha(alpha, printed_CL):
    # at Digital DATCOM's printed C_L of ex7 (its CLWB plus the tail's lift) the lateral
    # derivatives are taken at the schedule angle Digital printed them at
    p = DIGITAL / "ex7_damp.inp"
    res, _ = estimate_deck_file(p, case=1, mach_index=0, CL=printed_CL)
    note = next(w for w in res.warnings if w.startswith("lateral derivatives at alpha"))
    m = re.match(r"lateral derivatives at alpha = ([-0-9.e]+) deg", note)
    assert "CLWB" in note
    assert float(m.group(1)) == pytest.approx(alpha, abs=0.05)


def test_by_alpha_with_experimental_lift_is_at_digitals_lift():
    # ex7 gives no WT: the by-alpha estimate at each ALSCHD angle is at CLWB plus the
    # tail's lift, Digital DATCOM's printed C_L (samples.json), and its lateral derivatives
    # agree with the printed ones as the point-by-point runs at that C_L do (10 %)
    import json
    recs = json.loads((DIGITAL / "samples.json").read_text(encoding="utf-8"))["records"]
    dig = {r["alpha_deg"]: r for r in recs if r["deck"] == "ex7_damp.inp" and r["mach"] == 0.6}
    res, _ = estimate_deck_file(DIGITAL / "ex7_damp.inp", case=1, mach_index=0)
    checked = 0
    for p in res.by_alpha:
        r = dig.get(round(math.degrees(p.alpha), 6))
        if r is None or r["alpha_deg"] not in (2.0, 4.0):
            continue
        assert p.CL == pytest.approx(r["CL"], rel=0.01)
        for name in ("CY_p", "Cn_p", "Cl_r", "Cl_beta"):
            assert math.radians(p.derivatives[name]) == pytest.approx(
                float(r["derivatives_per_deg"][name]), rel=0.10)
        checked += 1
    assert checked == 2
