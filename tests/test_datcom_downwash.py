"""DATCOM 4.4.1's vortex-sheet downwash (flightdyn.datcom.downwash), the default of decks
(datcom_variant = "digital"), against the chart relations worked by hand and Digital
DATCOM's printed downwash of sample problem 3."""

import math
import re
from pathlib import Path

import pytest

from flightdyn.datcom import estimate_deck_file, per_degree
from flightdyn.datcom.downwash import (
    FIG_4_4_1_68B,
    effective_aspect_ratio,
    span_average_factor,
    vortex_downwash,
    vortex_plane_gradient,
)

EX3 = Path(__file__).parent / "data" / "datcom" / "digital" / "ex3_damp.inp"


def test_effective_aspect_ratio_linear_range_and_above():
    # below 0.4/k (k = 1.4 - cos L + 0.04 tan L) the wing keeps its aspect ratio and span
    assert effective_aspect_ratio(4.0, 0.5, math.radians(45.0), 0.3) == (1.0, 1.0)
    # above it, worked by hand: k = 0.732893, A_eff/A = 1/6 + (5/6)(1.4 - 0.8 k) = 0.844738,
    # b_eff/b = 2 (0.844738)/(1.5 + 0.5 (0.844738)) = 0.878852
    ra, rb = effective_aspect_ratio(4.0, 0.5, math.radians(45.0), 0.8)
    assert ra == pytest.approx(0.844738, rel=1e-5)
    assert rb == pytest.approx(0.878852, rel=1e-5)


def test_vortex_plane_gradient_limits():
    # far behind the wing only the trailing vortices count: 1.62 C_L_alpha/(pi A)
    far = vortex_plane_gradient(4.0, 4.0, 1e6)
    assert far == pytest.approx(1.62 * 4.0 / (math.pi * 4.0), rel=1e-9)
    # nearer the wing the bound vortex adds to it, more the nearer
    near, mid = vortex_plane_gradient(4.0, 4.0, 0.5), vortex_plane_gradient(4.0, 4.0, 2.0)
    assert near > mid > far


def test_span_average_factor_reads_figure_68b():
    t = FIG_4_4_1_68B
    # the chart's own nodes (figure 4.4.1-68B as tabulated): tail in the vortex plane at
    # b_H/b_v = 0.8 gives 1.36; a/(b_v/2) = 1 at b_H/b_v = 1.5 gives 0.27
    assert span_average_factor(0.0, 0.8) == pytest.approx(1.36)
    assert span_average_factor(1.0, 1.5) == pytest.approx(0.27)
    # half way between two nodes, linear
    assert span_average_factor(0.1, 0.8) == pytest.approx(0.5 * (1.36 + 1.036))
    # above or below the vortices alike; clamped to the chart's edges
    assert span_average_factor(-0.1, 0.8) == span_average_factor(0.1, 0.8)
    assert span_average_factor(3.0, 3.0) == pytest.approx(t["ratio"][-1][-1])


def test_vortex_downwash_is_the_integral_times_the_span_factor():
    kw = {"alpha_0": 0.0, "lift_slope": 3.5, "A": 3.7, "taper": 0.33, "taper_theory": 0.3,
          "sweep_c4": math.radians(45.0), "tan_le": 1.06, "semispan": 0.457,
          "root_chord": 0.354, "tip_chord": 0.105, "arm": 0.48, "tail_height": 0.0,
          "tail_span": 0.41}
    r = vortex_downwash(math.radians(3.0), **kw)
    # A_eff = A in the chart's linear range: d eps/d alpha in the vortex plane is constant,
    # so eps = F (d eps/d alpha)_v alpha
    assert r.A_eff == pytest.approx(3.7)
    assert r.eps == pytest.approx(r.span_factor * r.de_vortex * math.radians(3.0), rel=1e-9)
    assert r.de_vortex == pytest.approx(vortex_plane_gradient(3.5, 3.7, 0.48 / 0.457))
    # a tail above the wake sees less downwash (figure 4.4.1-68B)
    high = vortex_downwash(math.radians(3.0), **{**kw, "tail_height": 0.2})
    assert high.de_dalpha < r.de_dalpha


def _de(res) -> float:
    m = re.search(r"d eps/d alpha = ([0-9.]+)\)", res.derivatives["CL_alpha"].source)
    assert m, res.derivatives["CL_alpha"].source
    return float(m.group(1))


def test_ex3_downwash_against_digital_datcom():
    # Digital DATCOM's sample problem 3 (AFFDL-TR-79-3032, ex3.out, the wing-body-tail table)
    # prints D(EPSLON)/D(ALPHA) = 0.617 at alpha 0, M 0.6 (the project's reference set,
    # shared/reference/datcom/cases.json "datcom_ex3_downwash_M0.6")
    res, _ = estimate_deck_file(EX3, case=1, mach_index=0, CL=0.0)
    assert "vortex-sheet" in res.derivatives["CL_alpha"].source
    assert _de(res) == pytest.approx(0.617, rel=0.03)
    # the course's closed form stays for datcom_variant = "course" (its K_A K_lambda K_H fit)
    course, _ = estimate_deck_file(EX3, case=1, mach_index=0, CL=0.0,
                                   datcom_variant="course")
    assert "course eq. 6.33-6.37" in course.derivatives["CL_alpha"].source
    assert _de(course) < 0.6


def test_ex3_alphadot_and_pitch_damping_against_digital_datcom():
    # Digital DATCOM's print of ex3 with a DAMP card, M 0.6, alpha 0 (samples.json), per deg
    res, _ = estimate_deck_file(EX3, case=1, mach_index=0, CL=0.0)
    d = per_degree(res)
    assert d["CL_alphadot"] == pytest.approx(0.03027, rel=0.10)
    assert d["Cm_alphadot"] == pytest.approx(-0.06755, rel=0.10)
    assert d["Cm_q"] == pytest.approx(-0.1334, rel=0.10)


def test_experimental_wing_body_slopes_replace_the_estimate():
    # ex3 case 2's $EXPR01 (the first Mach's card) gives CLAWB = 0.0575 and CMAWB = -0.0050
    # per deg: Digital DATCOM substitutes them for its wing-body estimates, and so does the
    # deck path; case 1 has no experimental data
    deck = EX3.with_name("ex3.inp")
    res, _ = estimate_deck_file(deck, case=2, mach_index=0, CL=0.0)
    cla, cma = res.derivatives["CL_alpha"], res.derivatives["Cm_alpha"]
    assert cla.components["wing_body"] == pytest.approx(0.0575 * 180.0 / math.pi, rel=1e-12)
    assert cma.components["wing_body"] == pytest.approx(-0.0050 * 180.0 / math.pi, rel=1e-12)
    assert "$EXPR01 CLAWB" in cla.source and "$EXPR01 CMAWB" in cma.source
    one, _ = estimate_deck_file(deck, case=1, mach_index=0, CL=0.0)
    assert "experimental" not in one.derivatives["CL_alpha"].source
    assert one.derivatives["CL_alpha"].components["wing_body"] != pytest.approx(
        cla.components["wing_body"], rel=0.01)


def test_a_tail_ahead_of_the_wing_trailing_edge_falls_back_to_the_closed_form():
    # the vortex-sheet method starts at the wing root's trailing edge: a tail whose a.c. lies
    # ahead of it gets the course's closed form, with a warning
    from dataclasses import replace

    from flightdyn.datcom import estimate_deck
    from flightdyn.datcom.deck import deck_to_case, load_deck
    inp = deck_to_case(load_deck(EX3).cases[0], str(EX3))
    g = inp.geometry
    w = g.wing
    te = w.x_apex + w.root_chord
    ht = replace(g.horizontal_tail, x_apex=te - 0.04 - (g.horizontal_tail.x_ac
                                                       - g.horizontal_tail.x_apex))
    assert w.x_ac < ht.x_ac < te
    res = estimate_deck(replace(inp, geometry=replace(g, horizontal_tail=ht, h=None)), CL=0.1)
    assert "course eq. 6.33-6.37" in res.derivatives["CL_alpha"].source
    assert any("trailing edge" in m for m in res.warnings)


@pytest.mark.parametrize("alpha, printed", [(2.0, 1.234), (4.0, 2.413)])
def test_ex3_downwash_angle_against_digital_datcom(alpha, printed):
    # Digital DATCOM's sample problem 3, case 1, M 0.6: its wing-body-horizontal tail table
    # prints EPSLON = 1.234 and 2.413 deg at alpha 2 and 4 deg (sprob.out of the public
    # Digital DATCOM distribution, arktools/aircraft-datcom data/sprob.out at fffc009, the
    # page at character 160000); the deck path at the C_L that trims at that alpha
    res, _ = estimate_deck_file(EX3, case=1, mach_index=0, CL=0.0)
    for _ in range(8):
        res, _ = estimate_deck_file(EX3, case=1, mach_index=0,
                                    CL=res.value("CL_alpha") * math.radians(alpha))
    assert math.degrees(res.alpha_e) == pytest.approx(alpha, abs=1e-4)
    m = re.search(r"eps = ([0-9.]+) deg", res.derivatives["CL_alpha"].source)
    assert float(m.group(1)) == pytest.approx(printed, rel=0.03)


def test_wing_body_moment_by_variant():
    # decks: the wing-body C_m_alpha as Digital builds it, the body-alone moment (DATCOM
    # 4.2.2.1) plus the wing's parts; Digital prints -1.864e-3 per deg for sample problem 5
    # at alpha 0 (samples.json); the course variant keeps the nose term with Multhopp's
    # afterbody
    ex5 = EX3.with_name("ex5.inp")
    dig, _ = estimate_deck_file(ex5, case=1, CL=0.0)
    crs, _ = estimate_deck_file(ex5, case=1, CL=0.0, datcom_variant="course")
    assert "body-alone C_m_alpha" in dig.derivatives["Cm_alpha"].source
    assert "Multhopp" in crs.derivatives["Cm_alpha"].source
    assert per_degree(dig)["Cm_alpha"] == pytest.approx(-1.864e-3, rel=0.10)
