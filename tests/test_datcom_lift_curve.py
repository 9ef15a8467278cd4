"""The two-panel wing's lift curve as Digital DATCOM evaluates it (flightdyn.datcom.lift_curve):
its slopes against Digital DATCOM's print of sample problem 2 (tests/data/datcom/digital/
samples.json, Digital's own output) and the parabolic slope rule against exact parabolas."""

import json
import math
from pathlib import Path

import pytest

from flightdyn.datcom.deck import deck_to_case, load_deck
from flightdyn.datcom.from_deck import _aero_keywords
from flightdyn.datcom.lift_curve import schedule_slopes, two_panel_lift_curve

DIGITAL = Path(__file__).parent / "data" / "datcom" / "digital"


def test_schedule_slopes_exact_for_a_parabola():
    # TBFUNX's rule is the derivative of the parabola through three points: exact for any
    # quadratic, at uneven spacing and at the ends
    xs = [-6.0, -4.0, -2.0, 0.0, 2.0, 4.0, 8.0, 12.0]
    ys = [0.3 + 0.7 * x - 0.05 * x * x for x in xs]
    for x, s in zip(xs, schedule_slopes(xs, ys)):
        assert s == pytest.approx(0.7 - 0.1 * x, abs=1e-12)


def _curve(case: int):
    path = DIGITAL / "ex2.inp"
    inp = deck_to_case(list(load_deck(path).cases)[case - 1], str(path))
    w = inp.geometry.wing
    kw = _aero_keywords(inp, 0, {})
    return inp, two_panel_lift_curve(w, inp.planforms["wing"]["type"],
                                     inp.geometry.reference_geometry().S, inp.machs[0],
                                     kw["section_lift_slope"],
                                     [a + w.incidence for a in inp.alphas])


@pytest.mark.parametrize("case", [2, 3])
def test_two_panel_slopes_at_the_schedule_against_digital(case):
    # Digital DATCOM's printed CLA of ex2's cranked (case 2) and double-delta (case 3) wing at
    # alpha 0, 2, 4 deg, M 0.6 (samples.json); the curve's slopes at those schedule angles
    recs = [r for r in json.loads((DIGITAL / "samples.json").read_text())["records"]
            if r["deck"] == "ex2.inp" and r["case"] == case and r["mach"] == 0.6]
    inp, curve = _curve(case)
    i_w = inp.geometry.wing.incidence
    assert len(recs) == 3
    for r in recs:
        k = min(range(len(curve.alphas)),
                key=lambda j: abs(curve.alphas[j] - i_w - math.radians(r["alpha_deg"])))
        per_deg = curve.slopes[k] * math.pi / 180.0
        assert per_deg == pytest.approx(r["derivatives_per_deg"]["CL_alpha"], rel=0.01)
        # and its lift at that angle is Digital's printed C_L (3 digits)
        assert curve.CL[k] == pytest.approx(r["CL"], abs=0.0015)


def test_cranked_wing_is_linear_below_its_break():
    # figure 4.1.3.3-57: a 75.1 deg inboard leading edge breaks at 7 deg; below it the lift is
    # the linear slope times the wing angle (no zero-lift angle in LIFTCF's cranked branch)
    _, curve = _curve(2)
    for a, cl in zip(curve.alphas, curve.CL):
        if math.degrees(a) <= 7.0:
            assert cl == pytest.approx(curve.linear * a, rel=1e-12, abs=1e-15)
    above = [(a, cl) for a, cl in zip(curve.alphas, curve.CL) if math.degrees(a) > 7.0]
    a, cl = above[0]
    assert cl > curve.linear * a          # the inboard panel's vortex lift (figure 4.1.3.3-56)
