"""DATCOM-method derivatives (flightdyn.datcom).

Reference values: tests/data/datcom_reference_cases.json, copied from the project's
reference set (its DATCOM cases, copied into tests/data/datcom_reference_cases.json) with each case's source: Digital DATCOM
sample problems of AFFDL-TR-79-3032 (ex3, ex5; public domain) and the Navion (Nelson's
published derivatives; geometry of the SUAVE Navion model, catalog/geometry/navion.toml).
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import pytest

from flightdyn.datcom.charts import chart, lookup
from flightdyn.datcom.estimate import DERIVATIVE_NAMES, apparent_mass_factor, body_volume
from flightdyn.errors import InputError
from flightdyn.estimation import lift_curve_slope
from flightdyn.geometry import Fuselage
from flightdyn.io.estimate_file import load_estimate, loads_estimate
from flightdyn.io.geometry_file import _catalog_dir
from flightdyn.linear.modes import ModeName, Stability, eigen_analysis

DATA = Path(__file__).parent / "data"
CASES = {c["id"]: c for c in
         json.loads((DATA / "datcom_reference_cases.json").read_text())["cases"]}
NAVION_TEXT = _catalog_dir().joinpath("navion.toml").read_text()
PER_DEG = math.pi / 180.0


# ------------------------------------------------------------------ charts
def test_chart_grid_points_are_reproduced():
    """Interpolation returns the tabulated value at a grid point (Digital DATCOM SUBLAT data
    copied into flightdyn/datcom/data/clbeta_tables.json)."""
    data = json.loads((Path(__file__).parents[1] / "src/flightdyn/datcom/data/"
                       "clbeta_tables.json").read_text())
    t = data["fig_5_1_2_1_28B_ClbCL_A"]
    for i, lam in enumerate(t["taper"]):
        for j, a in enumerate(t["aspect_ratio"]):
            v, w = lookup("5.1.2.1-28B", lam, a)
            assert v == pytest.approx(t["values"][i][j]) and w == []


def test_chart_descending_axes_are_sorted_and_midpoints_interpolate():
    c = chart("7.1.3.3-6")
    assert list(c.grids[1]) == sorted(c.grids[1])
    v1, _ = lookup("5.1.2.1-28B", 0.5, 4.0)
    v2, _ = lookup("5.1.2.1-28B", 0.5, 5.0)
    vm, _ = lookup("5.1.2.1-28B", 0.5, 4.5)
    assert vm == pytest.approx(0.5 * (v1 + v2))


def _ac_tables():
    return json.loads((Path(__file__).parents[1] / "src/flightdyn/datcom/data/"
                       "wing_ac_tables.json").read_text())


def test_wing_ac_chart_grid_points_are_reproduced():
    """Figures 4.1.4.2-26A/B (Digital DATCOM CMALPH DATA Y22A, Y22B; wing_ac_tables.json):
    every stored point is returned by the chart lookup, 216 values each, with spot values of
    the DATA statements (first and last of each, the taper-1 A tan = 1 curve)."""
    d = _ac_tables()
    for fig, key, ab in (("4.1.4.2-26A", "fig_4_1_4_2_26A_xac_cr_subsonic", "tan_LE_over_beta"),
                         ("4.1.4.2-26B", "fig_4_1_4_2_26B_xac_cr_subsonic", "beta_over_tan_LE")):
        t = d[key]
        assert t["axes_order"] == ["taper", "A_tan_LE", ab]
        n = 0
        for i, lam in enumerate(t["taper"]):
            for j, p in enumerate(t["A_tan_LE"]):
                for k, x in enumerate(t[ab]):
                    v, w = lookup(fig, lam, p, x)
                    assert v == pytest.approx(t["values"][i][j][k]) and w == []
                    n += 1
        assert n == 216
    assert lookup("4.1.4.2-26A", 0.0, 6.0, 0.0)[0] == pytest.approx(0.68)      # Y22A(1)
    assert lookup("4.1.4.2-26A", 1.0, 1.0, 1.0)[0] == pytest.approx(0.46)      # Y22A(216)
    assert lookup("4.1.4.2-26A", 1.0, 1.0, 0.4)[0] == pytest.approx(0.483)
    assert lookup("4.1.4.2-26B", 0.0, 6.0, 1.0)[0] == pytest.approx(0.78)      # Y22B(1)
    assert lookup("4.1.4.2-26B", 1.0, 1.0, 0.0)[0] == pytest.approx(0.32)      # Y22B(216)
    # the two parts meet at tan/beta = beta/tan = 1 (within the 0.02 digitising steps noted)
    for lam in (0.0, 0.25, 0.5, 1.0):
        for p in (1.0, 2.5, 4.0, 6.0):
            assert lookup("4.1.4.2-26A", lam, p, 1.0)[0] == pytest.approx(
                lookup("4.1.4.2-26B", lam, p, 1.0)[0], abs=0.021)


def test_wing_ac_low_speed_limit_is_the_mac_quarter_chord():
    """At M = 0 and tan(L_LE) < 1 the chart is within 0.03 c_r of the MAC quarter chord
    A tan(1 + 2 lam)/12 + (1 + lam + lam^2)/(6 (1 + lam)) on all its curves; a straight wing
    (A tan below the lowest curve) keeps its MAC quarter chord within 0.02 c_r, said in a
    warning; an aft-swept wing's a.c. moves aft with Mach."""
    from flightdyn.datcom.estimate import wing_aerodynamic_centre
    from flightdyn.geometry import LiftingSurface
    for lam in (0.0, 0.2, 0.25, 0.333, 0.5, 1.0):
        for p in (1.0, 2.0, 3.0, 4.0, 5.0, 6.0):
            geo = p * (1 + 2 * lam) / 12 + (1 + lam + lam * lam) / (6 * (1 + lam))
            assert lookup("4.1.4.2-26A", lam, p, 0.0)[0] == pytest.approx(geo, abs=0.0301)
    for lam, sweep in ((0.5, 0.0), (1.0, 0.0), (0.4, 3.0)):
        w = LiftingSurface.trapezoidal(10.0, 2.0, 2.0 * lam, sweep_le=math.radians(sweep),
                                       x_apex=1.0)
        x, xr, warn = wing_aerodynamic_centre(w, 0.1)
        assert x == pytest.approx(w.x_ac, abs=0.0201 * 2.0)
        assert xr == pytest.approx((x - 1.0) / 2.0)
        assert any("outside the curves" in m for m in warn)
    w = LiftingSurface.trapezoidal(4.0, 2.0, 0.8, sweep_le=math.radians(40.0))
    x0, xr0, warn = wing_aerodynamic_centre(w, 0.0)
    assert warn == [] and xr0 == pytest.approx((w.x_ac - w.x_apex) / 2.0, abs=0.03)
    x6 = wing_aerodynamic_centre(w, 0.6)[0]
    x8 = wing_aerodynamic_centre(w, 0.8)[0]
    assert x0 < x6 < x8


def test_chart_refuses_to_extrapolate_silently():
    v, w = lookup("5.1.2.1-28B", 0.5, 12.0)
    edge, _ = lookup("5.1.2.1-28B", 0.5, 8.0)
    assert v == pytest.approx(edge)
    assert w and "outside the chart" in w[0] and "5.1.2.1-28B" in w[0]


# ------------------------------------------------------------------ Digital DATCOM ex3
def test_ex3_wing_alone_lift_slope():
    """Exposed ex3 wing at M 0.6 on S_ref = 2.25 (Digital DATCOM ex3.out, WING ALONE CLA):
    course eq. 6.32 within the case's 2 %."""
    c = CASES["datcom_ex3_wing_alone_CLa_M0.6"]
    p = c["inputs"]["exposed_panel"]
    M = c["inputs"]["M"]
    cla_sec = 0.131 / PER_DEG  # CLALPA of the deck, per rad at M
    beta = math.sqrt(1 - M * M)
    a = lift_curve_slope(p["A_e"], math.atan(p["tan_sweep_c2"]), M, cla_sec * beta)
    assert a * p["S_e"] / 2.25 * PER_DEG == pytest.approx(c["expected"], rel=c["tol_rel"])


def test_ex3_wing_body_tail_lift_slope():
    """ex3 wing-body-tail CL_alpha (course: K_WB C_La,W + eta S_H/S C_La,H (1 - d eps/d alpha))
    against Digital DATCOM's 0.06695/deg, within the case's 6 %."""
    wb = CASES["datcom_ex3_WB_CLa_M0.6"]
    c = CASES["datcom_ex3_WBT_CLa_M0.6"]
    ht = c["inputs"]["HT"]
    M = 0.6
    beta = math.sqrt(1 - M * M)
    a_h = lift_curve_slope(ht["A"], math.atan(ht["tan_sweep_c2"]), M, 0.131 / PER_DEG * beta)
    cla_wb = wb["inputs"]["K_WB"] * wb["inputs"]["CLa_theoretical_wing_on_Sref_per_rad"]
    assert cla_wb * PER_DEG == pytest.approx(wb["expected"], rel=wb["tol_rel"])
    total = cla_wb + c["inputs"]["eta_H"] * ht["S"] / 2.25 * a_h * (1 - c["inputs"]["de_da_used"])
    assert total * PER_DEG == pytest.approx(c["expected"], rel=c["tol_rel"])


# ------------------------------------------------------------------ body terms
def test_apparent_mass_factor_lamb_limits():
    """k2 - k1 of a prolate spheroid: 0 for a sphere, -> 1 for a slender body; Lamb's table
    (Hydrodynamics art. 373) gives k1 = 0.045, k2 = 0.918 at l/d = 6.01 (a/b = 6.01)."""
    assert apparent_mass_factor(1.0001) == pytest.approx(0.0, abs=1e-3)
    assert apparent_mass_factor(1e4) == pytest.approx(1.0, abs=1e-3)
    assert apparent_mass_factor(6.01) == pytest.approx(0.918 - 0.045, abs=2e-3)


def test_body_volume_of_a_cylinder_with_cones():
    f = Fuselage(length=10.0, width=2.0, height=2.0, nose_length=2.0, tail_length=3.0)
    exact = math.pi * (5.0 + 2.0 / 3.0 + 3.0 / 3.0)  # r = 1: cylinder 5 m + two cones
    assert body_volume(f) == pytest.approx(exact, rel=1e-4)


# ------------------------------------------------------------------ the Navion
@pytest.fixture(scope="module")
def navion():
    return load_estimate("navion", method="datcom")


#: Bounds: the reference set's suggested tolerances for the Navion
#: (navion_full_aircraft, suggested_tolerance_vs_published), relative unless a factor.
NAVION_TOL = {"CL_alpha": ("CLalpha", 0.2), "Cm_alpha": ("Cm_alpha", 0.5),
              "Cm_q": ("Cmq", 0.5), "CY_beta": ("CY_beta", 0.35), "Cl_beta": ("Cl_beta", 0.35),
              "Cl_p": ("Cl_p", 0.25), "Cl_r": ("Cl_r", 0.5), "Cn_r": ("Cn_r", 0.4)}
NAVION_FACTOR = {"CL_q": ("CLq", 2.0), "Cm_alphadot": ("Cmalphadot", 2.5),
                 "Cn_beta": ("Cn_beta", 2.0), "Cn_p": ("Cn_p", 3.0)}


def test_navion_derivatives_within_the_stated_bounds(navion):
    pub = CASES["navion_full_aircraft"]["expected_published_nelson"]
    for ours, (key, tol) in NAVION_TOL.items():
        assert navion.value(ours) == pytest.approx(pub[key], rel=tol), ours
    for ours, (key, fac) in NAVION_FACTOR.items():
        ratio = navion.value(ours) / pub[key]
        assert 1 / fac <= ratio <= fac, (ours, ratio)   # includes the sign


def test_navion_modes_have_the_right_character(navion):
    """Stable short period, phugoid, Dutch roll and roll subsidence, and a stable (slowly
    convergent) spiral as with Nelson's derivatives (T = 122 s)."""
    lon = {m.name: m for m in eigen_analysis(navion.aircraft.longitudinal_model()).modes}
    lat = {m.name: m for m in eigen_analysis(navion.aircraft.lateral_model()).modes}
    for modes, name in ((lon, ModeName.SHORT_PERIOD), (lon, ModeName.PHUGOID),
                        (lat, ModeName.DUTCH_ROLL), (lat, ModeName.ROLL)):
        assert modes[name].stability is Stability.STABLE, name
    assert 0.5 < lon[ModeName.SHORT_PERIOD].damping_ratio < 0.9
    assert lat[ModeName.DUTCH_ROLL].damping_ratio > 0.1
    assert lat[ModeName.SPIRAL].stability is Stability.STABLE


def test_provenance_and_breakdown(navion):
    for n in DERIVATIVE_NAMES:
        d = navion.derivatives[n]
        assert d.method and d.source
        assert d.value == pytest.approx(sum(d.components.values()))
    b = navion.breakdown()
    assert {"wing", "fin", "horizontal_tail", "body"} <= set(b)
    assert navion.derivatives["Cn_beta"].components["body"] < 0 < \
        navion.derivatives["Cn_beta"].components["fin"]
    # Cm_u from the chart a.c. against Mach; the Navion's straight wing (A tan L_LE < 1) is
    # below the chart's curves, which is said
    cm_u = navion.derivatives["Cm_u"]
    assert "4.1.4.2-26" in cm_u.source
    assert any("outside the curves" in w for w in cm_u.warnings)


def test_controls_with_aileron_and_rudder_data():
    text = NAVION_TEXT.replace("elevator_chord_ratio = 0.4", "elevator_chord_ratio = 0.4\n"
                               "aileron_chord_ratio = 0.25\naileron_span = [0.6, 0.95]\n"
                               "rudder_chord_ratio = 0.4")
    r = loads_estimate(text, file="n.toml", method="datcom")
    assert r.value("Cl_da") < 0
    assert r.value("CY_dr") > 0 and r.value("Cn_dr") < 0
    with pytest.raises(InputError, match="aileron_span"):
        loads_estimate(text.replace("[0.6, 0.95]", "[0.95, 0.6]"), file="n.toml",
                       method="datcom")


def test_datcom_rejects_a_static_table_and_works_without_a_fin():
    with pytest.raises(InputError, match="static"):
        loads_estimate(NAVION_TEXT + '\n[static]\na = 4.4\n', file="n.toml", method="datcom")
    start = NAVION_TEXT.index("\n[vertical_tail]\n")
    end = NAVION_TEXT.index("\n[fuselage]\n")
    r = loads_estimate(NAVION_TEXT[:start] + NAVION_TEXT[end:], file="n.toml", method="datcom")
    assert any("no fin" in w for w in r.warnings)
    assert "fin" not in r.derivatives["Cn_beta"].components
    assert r.value("Cn_beta") < 0  # the body alone is directionally unstable


def _run(*args):
    return subprocess.run([sys.executable, "-m", "flightdyn", *args], capture_output=True,
                          text=True, timeout=120)


def test_cli_derivatives_datcom_json_and_modes():
    r = _run("derivatives", "navion", "--derivatives", "datcom", "--json", "--breakdown")
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    assert doc["method"] == "datcom" and doc["axes"] == "stability"
    assert set(DERIVATIVE_NAMES) <= set(doc["derivatives"])
    assert all(isinstance(v, float) for v in doc["derivatives"].values())
    assert "fin" in doc["breakdown"] and doc["provenance"]["Cl_beta"]["source"]
    r = _run("modes", "navion", "--derivatives", "datcom", "--json")
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    assert set(doc) == {"longitudinal", "lateral"}
    assert doc["lateral"]["derivative_method"] == "datcom"


# ------------------------------------------------------------------ Digital DATCOM decks
SPROB = DATA / "datcom" / "sprob.in"


def test_ex3_deck_through_the_estimator():
    """Sample problem 3 (configuration build-up, case 8 of sprob.in = ex3 case 1) read from
    its deck and estimated: wing-body-tail CL_alpha against Digital DATCOM's ex3.out
    0.06695/deg within the case's 6 %; the reference area is the deck's SREF = 2.25 ft^2."""
    from flightdyn.datcom import estimate_deck_file, per_degree
    r, inp = estimate_deck_file(SPROB, case=8, CD0=0.02, CL=0.0)
    assert inp.geometry.reference_geometry().S == pytest.approx(2.25 * 0.3048 ** 2)
    c = CASES["datcom_ex3_WBT_CLa_M0.6"]
    assert per_degree(r)["CL_alpha"] == pytest.approx(c["expected"], rel=c["tol_rel"])
    assert r.aircraft is None  # a deck has no inertia: derivatives only


def test_ex5_roll_damping_through_the_deck():
    """Sample problem 5 (wing-body damping, case 15 of sprob.in) at M 0.6: Cl_p from DATCOM
    figures 7.1.2.2-20A..D against Digital DATCOM's ex5.out -0.005144/deg within the case's
    10 %. (The body adds nothing to Cl_p, so the wing-body value is the wing's.)"""
    from flightdyn.datcom import estimate_deck_file, per_degree
    r, _ = estimate_deck_file(SPROB, case=15, CD0=0.02, CL=0.0)
    c = CASES["datcom_ex5_WB_dynamic_M0.6"]
    assert per_degree(r)["Cl_p"] == pytest.approx(c["expected"]["Clp_alpha0"],
                                                  rel=c["tol_rel"])


def test_ex5_yaw_damping_with_the_estimated_zero_lift_drag():
    """Sample problem 5 without a given C_D0: the zero-lift drag build-up
    (flightdyn.datcom.drag; its wing C_D0 0.00640 is Digital DATCOM's printed value to 1 %)
    feeds the wing's C_n_r (figures 7.1.3.3-6/-7): -6.0e-5/deg against ex5.out's -6.006e-5
    within the case's 10 %."""
    from flightdyn.datcom import estimate_deck_file, per_degree
    r, _ = estimate_deck_file(SPROB, case=15, CL=0.0)
    c = CASES["datcom_ex5_WB_dynamic_M0.6"]
    assert per_degree(r)["Cn_r"] == pytest.approx(c["expected"]["Cnr_alpha0"], rel=c["tol_rel"])
    assert any("zero-lift drag build-up" in w for w in r.warnings)


def test_deck_errors_name_the_missing_inputs():
    from flightdyn.datcom import estimate_deck_file
    # without WT a deck is estimated at its ALSCHD angles (issue 16); without either, the
    # error names both
    assert len(estimate_deck_file(SPROB, case=8, CD0=0.02)[0].by_alpha) == 9
    text = SPROB.read_text()
    cut = text.index(" $FLTCON NALPHA=9.0")
    with pytest.raises(InputError, match="WT.*ALSCHD"):
        estimate_deck_file(" $FLTCON NMACH=1.0,MACH(1)=0.60$\n" + text[cut:].split(
            "\n", 2)[2], text=True, case=1, CD0=0.02)
    with pytest.raises(InputError, match="no wing"):   # a $LARWB lifting body: no geometry
        estimate_deck_file(SPROB, case=21, CD0=0.02, CL=0.0)
    with pytest.raises(InputError, match="case 99"):
        estimate_deck_file(SPROB, case=99, CD0=0.02, CL=0.0)


def test_cli_derivatives_on_a_deck():
    r = _run("derivatives", str(SPROB), "--derivatives", "datcom", "--case", "8", "--cd0", "0.02",
             "--cl", "0", "--json")
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    assert doc["deck"]["case"] == 8 and doc["deck"]["mach"] == pytest.approx(0.6)
    assert doc["derivatives_per_degree"]["CL_alpha"] == pytest.approx(
        doc["derivatives"]["CL_alpha"] * PER_DEG)
    r = _run("derivatives", str(SPROB), "--derivatives", "datcom", "--case", "8", "--json")
    assert r.returncode == 0 and len(json.loads(r.stdout)["by_alpha"]) == 9, r.stderr
    r = _run("derivatives", str(SPROB), "--derivatives", "datcom", "--case", "15", "--cl", "0",
             "--json")
    assert r.returncode == 0, r.stderr
    assert any("zero-lift drag" in w for w in json.loads(r.stdout)["warnings"])


# ------------------------------------------------------------------ wing-body (DATCOM 4.3.1.2)
def test_wing_body_interference_closed_forms():
    """Slender-body K_W(B), K_B(W) (NACA Report 1307): K_W(B) + K_B(W) = (1 + d/b)^2, the
    limits 1 and 2, and DATCOM figures 4.3.1.2-10A/B as tabulated in Digital DATCOM WBLIFT
    (K_W(B) = 1.16, 1.36 and K_B(W) = 0.29, 0.62 at d/b = 0.2, 0.4) within 0.015."""
    from flightdyn.estimation.lift import wing_body_interference
    kw, kb = wing_body_interference(0.0)
    assert (kw, kb) == pytest.approx((1.0, 0.0))
    for t in (0.05, 0.2, 0.5, 0.9):
        kw, kb = wing_body_interference(t)
        assert kw + kb == pytest.approx((1 + t) ** 2)
    assert wing_body_interference(0.999)[0] == pytest.approx(2.0, abs=2e-3)
    kw, kb = wing_body_interference(1e-4)          # first order: K_B(W) = (4/pi) d/b
    assert kb == pytest.approx(4e-4 / math.pi, rel=1e-3)
    assert kw == pytest.approx(1 + (2 - 4 / math.pi) * 1e-4, rel=1e-7)
    for t, kw_ref, kb_ref in ((0.2, 1.16, 0.29), (0.4, 1.36, 0.62)):
        kw, kb = wing_body_interference(t)
        assert kw == pytest.approx(kw_ref, abs=0.015) and kb == pytest.approx(kb_ref, abs=0.015)
    with pytest.raises(InputError):
        wing_body_interference(1.0)


def test_body_carryover_centre_limits():
    """DATCOM 4.3.2.1: x'/c_re = 0.5 min(1, A(1 + lambda) tan L_LE / 4) when slender, 1/4 for
    an unswept wing at beta A >= 4."""
    from flightdyn.estimation.lift import body_carryover_centre
    assert body_carryover_centre(0.0, 2.0, 0.0, 1.0, 0.8, 0.1, 3.0, 0.3, 1.0) == \
        pytest.approx(0.25)
    assert body_carryover_centre(6.0, 8.0, 0.5, 0.0, 0.0, 0.1, 10.0, 1.0, 1.0) == \
        pytest.approx(0.25)


@pytest.fixture(scope="module")
def ex3():
    from flightdyn.datcom import estimate_deck_file, per_degree
    r, _ = estimate_deck_file(SPROB, case=8, CD0=0.02, CL=0.0)
    return r, per_degree(r)


@pytest.fixture(scope="module")
def ex5():
    from flightdyn.datcom import estimate_deck_file, per_degree
    r, _ = estimate_deck_file(SPROB, case=15, CD0=0.02, CL=0.0)
    return r, per_degree(r)


def test_ex3_wing_body_lift_by_datcom_4312_through_the_deck(ex3):
    """[K_N + K_W(B) + K_B(W)] C_L_alpha,e S_e/S against ex3.out's wing-body 0.06258/deg (case
    tolerance 6 %; about 1 % here, against 4 % low with the K_WB shortcut)."""
    r, pd = ex3
    c = CASES["datcom_ex3_WB_CLa_M0.6"]
    wb = r.derivatives["CL_alpha"].components["wing_body"] * PER_DEG
    assert wb == pytest.approx(c["expected"], rel=0.02)
    assert "4.3.1.2" in r.derivatives["CL_alpha"].source
    assert "NACA Report 1307" in r.derivatives["CL_alpha"].source


def test_ex3_pitch_stiffness_through_the_deck(ex3):
    """Wing-body-tail Cm_alpha about XCG with the DATCOM 4.3.2.1 wing-body a.c. against
    ex3.out's -0.01168/deg within the case's 25 %."""
    r, pd = ex3
    c = CASES["datcom_ex3_WBT_Cma_M0.6"]
    assert pd["Cm_alpha"] == pytest.approx(c["expected"], rel=c["tol_rel"])
    assert "4.3.2.1" in r.derivatives["Cm_alpha"].source


def test_ex5_lift_due_to_pitch_rate_through_the_deck(ex5):
    """Wing-body C_L_q (DATCOM 7.3.1.1 with the 7.1.1.1 body term) against ex5.out's
    0.0484/deg within the case's 10 %; the body term is a component of its own."""
    r, pd = ex5
    c = CASES["datcom_ex5_WB_dynamic_M0.6"]
    assert pd["CL_q"] == pytest.approx(c["expected"]["CLq"], rel=c["tol_rel"])
    assert r.derivatives["CL_q"].components["body"] > 0
    assert r.derivatives["Cm_q"].components["body"] < 0


def test_ex5_pitch_damping_through_the_deck(ex5):
    """Wing-body C_m_q (DATCOM 7.3.1.2 with the 7.1.1.2 body term) against ex5.out's
    -0.01968/deg within the case's 10 %: the exposed wing's x-bar is taken to its a.c. of
    DATCOM figure 4.1.4.2-26 (-0.01741/deg, 11.5 % low, with the MAC quarter chord)."""
    r, pd = ex5
    c = CASES["datcom_ex5_WB_dynamic_M0.6"]
    assert pd["Cm_q"] == pytest.approx(c["expected"]["Cmq"], rel=c["tol_rel"])
    assert "4.1.4.2" in r.derivatives["Cm_q"].source


def test_ex3_chart_ac_moves_the_wing_body_ac_aft_and_gives_cm_u():
    """The exposed ex3 wing (A_e 3.7, L_LE 48.6 deg) has its chart a.c. at M 0.6 about 0.05 c_re
    aft of its MAC quarter chord; used in C_m_alpha's wing-body a.c. it would take ex3's
    C_m_alpha out of its 25 % (reported, not used). C_m_u = -C_L M d(x_ac,WB/c)/dM < 0
    (tuck) at C_L = 0.3, and 0 at C_L = 0."""
    from flightdyn.datcom import estimate_deck_file, per_degree
    from flightdyn.datcom.estimate import _wing_body_datcom
    r, inp = estimate_deck_file(SPROB, case=8, CD0=0.02, CL=0.3)
    g = inp.geometry
    c = g.wing.mac
    cla_sec = 0.131 / PER_DEG * 0.8
    r_b = g.wing.semispan - inp.planforms["wing"]["exposed_semispan"]   # the deck's body side
    wb = _wing_body_datcom(g.wing, g.fuselage, g.reference_geometry().S, c, 0.6, cla_sec, r_b)
    assert wb["xr_e"] - wb["xr_e_mac"] == pytest.approx(0.05, abs=0.01)
    assert wb["x_ac_chart"] > wb["x_ac"]
    cma_chart = (r.derivatives["Cm_alpha"].value + r.derivatives["CL_alpha"].components[
        "wing_body"] * (wb["x_ac"] - wb["x_ac_chart"]) / c) * PER_DEG
    ref = CASES["datcom_ex3_WBT_Cma_M0.6"]
    assert abs(cma_chart / ref["expected"] - 1) > ref["tol_rel"]   # why it is not used
    assert per_degree(r)["Cm_alpha"] == pytest.approx(ref["expected"], rel=ref["tol_rel"])
    wb1 = _wing_body_datcom(g.wing, g.fuselage, g.reference_geometry().S, c, 0.61, cla_sec,
                            r_b)
    cm_u = -0.3 * 0.6 * (wb1["x_ac_chart"] - wb["x_ac_chart"]) / c / 0.01
    assert r.value("Cm_u") == pytest.approx(cm_u, rel=1e-9) and cm_u < 0
    r0, _ = estimate_deck_file(SPROB, case=8, CD0=0.02, CL=0.0)
    assert r0.value("Cm_u") == 0.0


def test_wing_body_lift_course_option_keeps_k_wb(ex3):
    """wing_body_lift = 'course' restores K_WB C_L_alpha,W (course eq. 6.30-6.31)."""
    from flightdyn.datcom import estimate_deck_file
    r, _ = estimate_deck_file(SPROB, case=8, CD0=0.02, CL=0.0, wing_body_lift="course")
    wb = r.derivatives["CL_alpha"].components["wing_body"] * PER_DEG
    assert wb == pytest.approx(0.05999, rel=2e-3)
    assert "K_WB" in r.derivatives["CL_alpha"].source
    with pytest.raises(InputError, match="wing_body_lift"):
        loads_estimate(NAVION_TEXT.replace("[aero]\n", '[aero]\nwing_body_lift = "x"\n'),
                       file="n.toml", method="datcom")


def test_propeller_and_controls_from_the_aero_table():
    """[aero] propeller_* fields add Ribner's normal-force terms (flightdyn.datcom.propeller)
    as a 'propeller' component: a tractor ahead of the cg is destabilising in pitch and yaw.
    The elevator, aileron and rudder use DATCOM's flap effectiveness (flightdyn.datcom.flaps):
    below the thin-aerofoil value for the same chord ratio."""
    from flightdyn.estimation import flap_effectiveness
    text = NAVION_TEXT.replace("elevator_chord_ratio = 0.4", "elevator_chord_ratio = 0.4\n"
                               'propeller_diameter = "2.1 m"\npropeller_blades = 2\n'
                               'propeller_blade_angle = "20 deg"\npropeller_x = "0 m"\n'
                               "rudder_chord_ratio = 0.4")
    r = loads_estimate(text, file="n.toml", method="datcom")
    assert r.derivatives["Cm_alpha"].components["propeller"] > 0
    assert r.derivatives["Cn_beta"].components["propeller"] < 0
    assert r.derivatives["CY_beta"].components["propeller"] < 0
    assert "Ribner" in r.derivatives["Cn_beta"].source
    assert "tau" in r.derivatives["CL_de"].source
    with pytest.raises(InputError, match="propeller"):
        loads_estimate(text.replace('propeller_blades = 2\n', ''), file="n.toml",
                       method="datcom")
    with pytest.raises(InputError, match="whole number"):
        loads_estimate(text.replace('propeller_blades = 2', 'propeller_blades = 2.5'),
                       file="n.toml", method="datcom")
    # the rudder's section effectiveness is below Glauert's thin-aerofoil value
    import re
    tau_r = float(re.search(r"section tau = ([0-9.]+)", r.derivatives["CY_dr"].source).group(1))
    assert tau_r <= flap_effectiveness(0.4) + 1e-9


def test_wing_flap_and_spoiler_outputs():
    """[aero] flap_* give C_L_df by DATCOM 6.1.4.1 (course eq. 6.69) with C_m_df = 0 (eq.
    6.70); spoiler_* the rolling-moment increment of a right-wing spoiler (DATCOM 6.2.1.1):
    positive (right wing down). A flap over a wider span lifts more."""
    extra = ("flap_chord_ratio = 0.25\nflap_span = [0.1, 0.6]\nspoiler_projection = 0.1\n"
             "spoiler_position = 0.7\nspoiler_span = [0.4, 0.8]\n")
    text = NAVION_TEXT.replace("elevator_chord_ratio = 0.4",
                               "elevator_chord_ratio = 0.4\n" + extra)
    r = loads_estimate(text, file="n.toml", method="datcom")
    assert r.value("CL_df") > 0 and r.value("Cm_df") == 0.0
    assert r.value("Cl_sp") > 0
    wide = loads_estimate(text.replace("flap_span = [0.1, 0.6]", "flap_span = [0.1, 0.9]"),
                          file="n.toml", method="datcom")
    assert wide.value("CL_df") > r.value("CL_df")
    with pytest.raises(InputError, match="flap_span"):
        loads_estimate(text.replace("flap_span = [0.1, 0.6]\n", ""), file="n.toml",
                       method="datcom")
    with pytest.raises(InputError, match="spoiler_projection"):
        loads_estimate(text.replace("spoiler_projection = 0.1", "spoiler_projection = 1.5"),
                       file="n.toml", method="datcom")


# ------------------------------------------------------------------ wing rate charts (SUBRYW, CLRDER)
def test_rate_tables_against_the_json():
    """Figures 7.1.2.1-9A..C, 7.1.2.3-12 and 7.1.3.2-10/-11 (rate_tables.json, decoded from
    Digital DATCOM's SUBRYW and CLRDER DATA statements): grid values as stored, and the
    intermediate values of Digital's DUMP DYN for sample problem 5 (A 3.984, taper 0.298,
    L_c/4 45 deg): TRANS 0.4847, CHANGE 2.01527."""
    from importlib import resources
    from flightdyn.datcom.charts import lookup
    d = json.loads(resources.files("flightdyn.datcom").joinpath(
        "data", "rate_tables.json").read_text())
    t9b = d["fig_7_1_2_1_9B_CYp_change"]
    assert t9b["values"][3] == [1.76, 4.13]            # 45 deg: packed word 122176413
    assert lookup("7.1.2.1-9B", 45.0, 4.5)[0] == pytest.approx(4.13)
    t9c = d["fig_7_1_2_1_9C_CYp_over_CL"]
    assert t9c["values"][0] == [1.53, -0.677]          # word 1123153677
    assert lookup("7.1.2.1-9C", 1.0, -0.963)[0] == pytest.approx(-0.38)
    t12 = d["fig_7_1_2_3_12_dCnp_dtheta"]
    assert t12["values"][0][0] == pytest.approx(-0.000968)   # word -1166968781
    assert t12["values"][0][7] == pytest.approx(0.000113)    # word -176319113
    assert lookup("7.1.2.3-12", 1.0, 2.02)[0] == pytest.approx(-0.000968)
    assert lookup("7.1.2.3-12", 0.0, 12.0)[0] == pytest.approx(0.000994)
    assert lookup("7.1.3.2-10", 0.5, 4.0)[0] == pytest.approx(6.8)
    assert lookup("7.1.3.2-10S", 45.0)[0] == pytest.approx(0.04444444444)
    assert lookup("7.1.3.2-10I", 37.5)[0] == pytest.approx(0.5 * (0.07857142857 + 0.1))
    assert lookup("7.1.3.2-11", 0.7, 10.0)[0] == pytest.approx(0.0043)
    trans = lookup("7.1.2.1-9A", 3.984)[0]
    assert trans == pytest.approx(0.4847, abs=2e-4)
    assert lookup("7.1.2.1-9B", 45.0, 0.4847)[0] == pytest.approx(2.01527, abs=1e-5)
    v, w = lookup("7.1.3.2-10", 0.5, 12.0)
    assert v == pytest.approx(7.95) and w and "outside" in w[0]


def _ex5_at_2deg(**kw):
    from flightdyn.datcom import estimate_deck_file, per_degree
    r0, _ = estimate_deck_file(SPROB, case=15, CL=0.0)
    CL = r0.value("CL_alpha") * math.radians(2.0)
    r, _ = estimate_deck_file(SPROB, case=15, CL=CL, **kw)
    return r, per_degree(r)


def test_ex5_roll_due_to_yaw_rate_at_2deg_through_the_deck():
    """Wing C_l_r by DATCOM 7.1.3.2 (figure 7.1.3.2-10, Digital DATCOM CLRDER) with the wing-
    alone C_L at alpha = 2 deg against ex5.out's 6.158e-4/deg within the case's 10 % (-0.9 %;
    the former C_L/4 strip theory with the wing-body C_L gave 5.42e-4, -12 %)."""
    r, pd = _ex5_at_2deg()
    c = CASES["datcom_ex5_WB_dynamic_M0.6"]
    assert pd["Cl_r"] == pytest.approx(c["expected"]["Clr_alpha2"], rel=c["tol_rel"])
    assert "7.1.3.2" in r.derivatives["Cl_r"].source


def test_suction_tables_against_the_json():
    """Figures 4.1.5.2-53A (Digital DATCOM's FIG53A polynomial fit), -53B and 4.3.1.2-10A
    (CDRAG DATA statements) in suction_tables.json: the coefficients as stored, the fit
    evaluated by hand, the curve interpolation in Z and the RV switch to 53B at 1.3e5."""
    from importlib import resources
    from flightdyn.datcom.charts import suction_parameter, suction_parameter_53a
    d = json.loads(resources.files("flightdyn.datcom").joinpath(
        "data", "suction_tables.json").read_text())
    fit = d["fig_4_1_5_2_53A_R_fit"]
    assert fit["Z"] == [0.0, 1.0, 2.0, 4.0, 10.0]
    assert fit["A"][0] == 8.98425e-03 and fit["E"][4] == 0.471355   # fig53a.f DATA A, E
    assert fit["D"][1] == -9.04994e-02

    def poly(m, rv):
        x = math.log10(rv)
        return sum(fit[k][m] * x ** (5 - j) for j, k in enumerate("ABCDE"))
    assert suction_parameter_53a(1e4, 1.0)[0] == pytest.approx(poly(1, 1e4))
    assert suction_parameter_53a(1e4, 1.5)[0] == pytest.approx(0.5 * (poly(1, 1e4)
                                                                      + poly(2, 1e4)))
    assert suction_parameter_53a(1e4, 25.0)[0] == pytest.approx(poly(4, 1e4))
    assert suction_parameter_53a(1e3, 0.0)[0] == 0.0            # negative fit set to 0
    assert suction_parameter_53a(0.0, 1.0)[0] == 0.0
    assert suction_parameter(1.3e5, 2.0)[0] == pytest.approx(poly(2, 1.3e5))
    t53b = d["fig_4_1_5_2_53B_R"]
    assert t53b["values"][0] == 0.72956 and t53b["values"][-1] == 0.96977
    assert suction_parameter(2e5, 5.0)[0] == pytest.approx(0.5 * (0.95850 + 0.96226))
    assert lookup("4.1.5.2-53B", 3.0)[0] == pytest.approx(0.94530)
    assert lookup("4.3.1.2-10A", 0.14)[0] == pytest.approx(1.112)   # ex3's printed K-W(B)
    assert d["fig_4_3_1_2_10A_KWB"]["values"][-1] == 2.0


def test_ex5_suction_oswald_is_digitals():
    """DATCOM 4.1.5.2 with leading-edge suction as Digital DATCOM's CDRAG computes it, for
    sample problem 5 (exposed panel from the deck's SSPNE, LERI 0.0025, RNNUB 4.26e6/ft):
    RV = 6497, Z = 1.855, R = 0.552 (figure 53A), K_W(B) = 1.112 (the value sample problem 3
    prints) and e = 0.561, the value Digital's DUMP DYN implies (DYN(118)/DYN(138) = 2.979 =
    K_W(B)^2 S_w A_w/(S_e A_e e)); e = 0.336 on the theoretical wing (0.3357 implied)."""
    r, _ = _ex5_at_2deg()
    src = r.derivatives["CY_p"].source
    assert "R = 0.552" in src and "e = 0.561" in src and "e = 0.336 on the wing" in src
    assert "RV = 6497" in src and "Z = 1.855" in src and "K_W(B) = 1.112" in src
    assert not any("parabolic polar" in w for w in r.derivatives["CY_p"].warnings)


def test_ex5_side_force_due_to_roll_rate_at_2deg_through_the_deck():
    """Wing C_Y_p by DATCOM 7.1.2.1 (figures 7.1.2.1-9A..C, SUBRYW) at alpha = 2 deg with the
    K of DATCOM 7.1.2.3 from the deck's leading-edge radius (DATCOM 4.1.5.2 leading-edge
    suction, Digital DATCOM CDRAG; K = 0.469 against Digital's 0.4654, its DUMP DYN(158)):
    ex5.out's 4.277e-4/deg within the case's 10 % (-0.7 %; 8.2e-4 with the parabolic polar's
    K = 0.90)."""
    r, pd = _ex5_at_2deg()
    c = CASES["datcom_ex5_WB_dynamic_M0.6"]
    assert pd["CY_p"] == pytest.approx(c["expected"]["Cyp_alpha2"], rel=c["tol_rel"])
    assert "7.1.2.1" in r.derivatives["CY_p"].source
    assert "K = 0.469" in r.derivatives["CY_p"].source


def test_k_factor_without_le_radius_keeps_the_polar_and_warns(navion):
    """A geometry file without [aero] le_radius keeps the parabolic polar's K (with a
    warning); with it, the K comes from the leading-edge suction. The input is validated."""
    assert any("le_radius" in w for w in navion.derivatives["CY_p"].warnings)
    assert "parabolic polar" in navion.derivatives["Cn_p"].source
    text = NAVION_TEXT.replace("elevator_chord_ratio = 0.4",
                               "elevator_chord_ratio = 0.4\nle_radius = 0.0158")
    r = loads_estimate(text, file="n.toml", method="datcom")
    assert "leading-edge suction" in r.derivatives["Cn_p"].source
    assert not any("le_radius" in w for w in r.derivatives["CY_p"].warnings)
    with pytest.raises(InputError, match="leading-edge radius"):
        loads_estimate(text.replace("le_radius = 0.0158", "le_radius = 0.7"), file="n.toml",
                       method="datcom")


# ------------------------------------------------------------------ body yawing moment, fin
EX3_LAT = json.loads((DATA / "datcom" / "ex3_lateral.json").read_text())


def _ex3_lat(mach_index=0):
    from flightdyn.datcom import estimate_deck_file
    r, _ = estimate_deck_file(SPROB, case=8, CD0=0.02, CL=0.0, mach_index=mach_index)
    return r


@pytest.mark.parametrize("mach_index,key", [(0, "mach_0.6"), (1, "mach_0.8")])
def test_ex3_body_yawing_moment_by_the_K_N_nomograph(mach_index, key):
    """Body C_n_beta by course eq. 7.56 (DATCOM 5.2.3.1: K_N from figure 5.2.3.1-8, K_R,l
    from the body-length Reynolds number) against the wing-body CNB that sample problem 3
    prints (sprob.out): -1.845e-3/deg at Mach 0.6 (RNNUB 4.26e6/ft) and -1.941e-3 at 0.8
    (6.4e6/ft; only K_R,l changes). The same method and charts as Digital DATCOM's SUBLAT,
    so the tolerance is the charts' interpolation, 1 %."""
    r = _ex3_lat(mach_index)
    body = r.derivatives["Cn_beta"].components["body"] * PER_DEG
    assert body == pytest.approx(EX3_LAT[key]["wing_body"]["CNB"], rel=0.01)
    src = r.derivatives["Cn_beta"].source
    assert "K_N" in src and "5.2.3.1" in src and "7.56" in src


def test_ex3_fin_sideslip_derivatives_with_the_tail_end_plate():
    """Fin C_Y_beta, C_n_beta, C_l_beta (course eq. 7.15, 7.25, 7.35; DATCOM 5.3.1.1 on the
    theoretical panel with figures 5.3.1.1-22A to -22D) against sample problem 3's printed
    vertical-tail configuration at Mach 0.6 (-1.440e-2, 5.713e-3, -1.755e-3 per deg at
    alpha = 0), within 2 %. The horizontal tail sits at the fin root with x/c_v = 0.98, beyond
    figure 22B's 0.8: the figure is extrapolated linearly there, as Digital DATCOM does; the
    agreement (0.2 %) is what confirms the reading of x/c_v (leading edge of the fin to the
    tail's a.c. over the fin chord at the tail)."""
    r = _ex3_lat()
    vt = EX3_LAT["mach_0.6"]["vertical_tail"]
    comp = {n: r.derivatives[n].components["fin"] * PER_DEG
            for n in ("CY_beta", "Cn_beta", "Cl_beta")}
    assert comp["CY_beta"] == pytest.approx(vt["CYB"], rel=0.02)
    assert comp["Cn_beta"] == pytest.approx(vt["CNB"], rel=0.02)
    assert comp["Cl_beta"] == pytest.approx(vt["CLB_alpha0"], rel=0.02)
    src = r.derivatives["CY_beta"].source
    assert "22B" in src and "K_H" in src and "theoretical panel" in src
    assert any("extrapolated linearly" in w for w in r.derivatives["Cn_beta"].warnings)


def test_ex3_full_configuration_sideslip_derivatives():
    """Wing-body-fin-tailplane C_Y_beta, C_n_beta and C_l_beta at alpha = 0 against sample
    problem 3's printed full configuration (-1.601e-2, 3.869e-3, -1.755e-3 per deg) within
    2 %; the body side force (course eq. 7.48, -2 K_i S_0/S) against its printed body-alone
    lift slope at alpha = 0 (C_Y_beta,B = -C_L_alpha,B in Digital DATCOM) within 2 %."""
    from flightdyn.datcom import per_degree
    r = _ex3_lat()
    pd = per_degree(r)
    full = EX3_LAT["mach_0.6"]["wing_body_vertical_horizontal"]
    assert pd["CY_beta"] == pytest.approx(full["CYB"], rel=0.02)
    assert pd["Cn_beta"] == pytest.approx(full["CNB"], rel=0.02)
    assert pd["Cl_beta"] == pytest.approx(full["CLB_alpha0"], rel=0.02)
    body = r.derivatives["CY_beta"].components["body"] * PER_DEG
    assert -body == pytest.approx(EX3_LAT["mach_0.6"]["body_alone"]["CLA_alpha0"], rel=0.02)


def test_body_yawing_moment_reynolds_factor_and_side_area():
    """K_R,l = 1 + ln(Re_l / 1e6)/4.86 (Digital DATCOM's closed form of figure 5.2.3.1-9);
    a given side area is used as given, and C_n_beta,B scales with S_BS l_B/(S b) through
    K_N(l_B^2/S_BS) as eq. 7.56 says."""
    from flightdyn.datcom.estimate import body_yawing_moment
    f = Fuselage(8.0, 1.0, 1.2, nose_length=2.0, tail_length=3.0)
    a = body_yawing_moment(f, 3.0, 16.0, 10.0, 5e6)
    assert a["K_Rl"] == pytest.approx(1.0 + math.log(40.0) / 4.86, rel=1e-9)
    assert a["S_BS"] == pytest.approx(f.side_area_estimate)
    assert a["h_over_w"] == pytest.approx(1.2)
    kn = lookup("5.2.3.1-8C", 1.2, lookup("5.2.3.1-8B", a["sqrt_h1_over_h2"],
                                          lookup("5.2.3.1-8A", 64.0 / a["S_BS"], 3.0 / 8.0)[0])[0])[0]
    assert a["K_N"] == pytest.approx(kn)
    assert a["Cn_beta"] == pytest.approx(-kn * a["K_Rl"] * a["S_BS"] * 8.0 / (16.0 * 10.0)
                                         / PER_DEG)
    assert a["Cn_beta"] < 0.0                       # the body is destabilising
    g = body_yawing_moment(Fuselage(8.0, 1.0, 1.2, side_area=7.0, nose_length=2.0,
                                    tail_length=3.0), 3.0, 16.0, 10.0, 5e6)
    assert g["S_BS"] == 7.0 and g["S_BS_how"] == "given"
    assert not a["warnings"]
    far = body_yawing_moment(f, 7.9, 16.0, 10.0, 5e6)        # x_m/l_B beyond 0.8
    assert any("5.2.3.1-8A" in w for w in far["warnings"])


def test_tail_end_plate_cases_and_the_extrapolation_policy():
    """Figure 5.3.1.1-22B/C: no tailplane or one below the fin root, no effect; a T-tail
    reads the -1 column (1.7 for every x/c_v); x/c_v ahead of 0.5 is clamped, aft of 0.8
    extrapolated linearly from the last two curves (as Digital DATCOM's TLINEX), at most to
    1, each with a warning."""
    from flightdyn.datcom.estimate import _tail_end_plate
    from flightdyn.geometry import LiftingSurface
    fin = LiftingSurface.trapezoidal(2.0, 2.0, 1.0, sweep_le=0.3, x_apex=10.0, vertical=True)
    assert _tail_end_plate(fin, None)[:2] == (1.0, 0.0)

    def ht(x, z):
        return LiftingSurface.trapezoidal(3.0, 1.2, 0.8, x_apex=x, z_apex=z)
    low = _tail_end_plate(fin, ht(10.5, 0.3))
    assert low[:2] == (1.0, 0.0) and "below the fin root" in low[2]
    t_tail = ht(10.0 + 2.0 * math.tan(0.3) + 0.4, -2.0)
    fhb, kh, _, w = _tail_end_plate(fin, t_tail)
    assert fhb == pytest.approx(1.7)
    assert kh == pytest.approx(lookup("5.3.1.1-22C", t_tail.area / fin.area)[0])
    fwd = _tail_end_plate(fin, ht(9.0, 0.0))                 # tail a.c. ahead of the fin
    assert fwd[0] == pytest.approx(1.05) and any("edge value" in x for x in fwd[3])
    aft = ht(11.55, 0.0)                                       # x/c_v = 0.90
    x_cv = (aft.x_ac - 10.0) / 2.0
    assert 0.8 < x_cv <= 1.0
    v, wa = lookup("5.3.1.1-22B", x_cv, 0.0, extrapolate=("x_over_cv",))
    assert v == pytest.approx(1.29 + (x_cv - 0.8) / 0.1 * (1.29 - 1.22))
    assert _tail_end_plate(fin, aft)[0] == pytest.approx(v)
    assert any("extrapolated linearly" in x for x in wa)


def test_fin_rooted_above_the_centre_line_is_carried_down():
    """DATCOM's theoretical vertical panel reaches the body centre line: a fin drawn from
    z = -0.5 m is extended along its leading and trailing edges (same taper line)."""
    from flightdyn.datcom.estimate import _theoretical_fin
    from flightdyn.geometry import LiftingSurface
    vt = LiftingSurface.trapezoidal(2.0, 2.0, 1.0, sweep_le=0.3, x_apex=10.0, z_apex=-0.5,
                                    vertical=True)
    fin, w = _theoretical_fin(vt)
    assert fin.z_apex == 0.0 and fin.semispan == pytest.approx(2.5)
    assert fin.panels[0].root_chord == pytest.approx(2.25)
    assert fin.x_apex == pytest.approx(10.0 - 0.5 * math.tan(0.3))
    assert fin.area == pytest.approx(2.5 * (2.25 + 1.0) / 2.0)
    assert w and "centre line" in w[0]
    same, w2 = _theoretical_fin(LiftingSurface.trapezoidal(2.0, 2.0, 1.0, vertical=True))
    assert same.semispan == 2.0 and not w2


@pytest.mark.parametrize("alpha", [2.0, 4.0, 8.0])
def test_ex3_wing_dihedral_effect_and_fin_roll_moment_against_alpha(alpha):
    """Sample problem 3 at Mach 0.6 (sprob.out, per deg), within 2 %: the wing's C_l_beta from
    the charts of DATCOM 5.1.2.1 (figures 5.1.2.1-27 to -28B) and its C_L^2 side force of
    DATCOM 5.1.1.1 at the printed wing-alone lift (C_L = 0.04664 alpha) against the printed
    wing-alone CLB and CYB (the deck's geometry without its body and tails); with the body, the sweep term times K_f (DATCOM 5.2.2.1, figure
    5.2.2.1-26, l_f from the nose to the wing tip's half chord) at the printed wing-body lift
    (0.06258 alpha) against the printed wing-body CLB (K_f = 0.901: without it 8 % high); the
    fin's C_l_beta in stability axes at alpha (z_F cos alpha - l_F sin alpha, course eq.
    7.25) against the printed vertical-tail CLB."""
    from dataclasses import replace
    from flightdyn.aircraft import FlightCondition
    from flightdyn.datcom import estimate_deck_file
    from flightdyn.datcom.deck import load_deck, deck_to_case
    from flightdyn.datcom.estimate import datcom_derivatives
    from flightdyn.estimation import AeroInputs
    ref = EX3_LAT["mach_0.6"]
    key = f"{alpha:.1f}"
    inp = deck_to_case(load_deck(SPROB).cases[7], str(SPROB))
    bare = replace(inp.geometry, fuselage=None, horizontal_tail=None, vertical_tail=None,
                   h=None)
    cond = FlightCondition.from_mach(0.0, 0.6)
    aero = AeroInputs(CD0=0.02, section_lift_slope=0.131 * 180 / math.pi * 0.8)
    r = datcom_derivatives(bare, cond, None, aero, CL=ref["wing_alone"]["CLA_alpha0"] * alpha)
    wing = r.derivatives["Cl_beta"].components["wing"] * PER_DEG
    assert wing == pytest.approx(ref["wing_alone"]["CLB_by_alpha"][key], rel=0.02)
    # the wing's C_L^2 side force, DATCOM 5.1.1.1, against the printed wing-alone CYB
    cy = r.derivatives["CY_beta"].components["wing"] * PER_DEG
    assert cy == pytest.approx(ref["wing_alone"]["CYB_by_alpha"][key], rel=0.02)
    r, _ = estimate_deck_file(SPROB, case=8, CD0=0.02, CL=0.06258 * alpha)
    wb = r.derivatives["Cl_beta"].components["wing"] * PER_DEG
    assert wb == pytest.approx(ref["wing_body"]["CLB_by_alpha"][key], rel=0.02)
    assert "K_f = 0.901" in r.derivatives["Cl_beta"].source
    # the trim C_L of this alpha: C_L_alpha varies a little with alpha (the vortex-sheet
    # downwash of DATCOM 4.4.1, a deck's default), so C_L = C_L_alpha(alpha) alpha is found
    # by fixed-point iteration
    r, _ = estimate_deck_file(SPROB, case=8, CD0=0.02, CL=0.0)
    for _ in range(8):
        r, _ = estimate_deck_file(SPROB, case=8, CD0=0.02,
                                  CL=r.value("CL_alpha") * math.radians(alpha))
    assert math.degrees(r.alpha_e) == pytest.approx(alpha, abs=1e-6)
    fin = r.derivatives["Cl_beta"].components["fin"] * PER_DEG
    assert fin == pytest.approx(ref["vertical_tail"]["CLB_by_alpha"][key], rel=0.02)


def test_ex5_yawing_due_to_roll_rate_at_2deg_through_the_deck():
    """Wing C_n_p by DATCOM 7.1.2.3 at alpha = 2 deg against ex5.out's -1.763e-5/deg within
    the case's 10 %: -1.93e-5 (+9.5 %). A near-cancellation of (K - 1) C_l_p tan alpha and
    K C_L (c_np/C_L) that hangs on K: 0.469 here from the analytic derivatives of the linear
    lift, 0.4654 in Digital (DUMP DYN(158)) from three-point derivatives of its tables; with
    the fuselage's own width at the wing instead of the deck's SSPNE (e 0.337, K 0.471) it was
    +15 %."""
    r, pd = _ex5_at_2deg()
    c = CASES["datcom_ex5_WB_dynamic_M0.6"]
    assert pd["Cn_p"] == pytest.approx(c["expected"]["Cnp_alpha2"], rel=c["tol_rel"])


def test_twist_drag_factors_and_the_k_factor():
    """DATCOM 4.1.5.2's linear-twist factors (figures 4.1.5.2-42, -48 from Digital DATCOM
    CDRAG, extra_tables.json): at a grid node the stored values (w stored as beta w);
    between nodes the chart interpolation. With the leading-edge suction (le_radius), the
    Navion's -3 deg washout adds 2 pi theta v K_W(B) to K's drag derivative: v > 0 and
    theta < 0 raise K, so C_n_p and C_Y_p move towards their untwisted values' K = 1 side."""
    from importlib import resources
    from flightdyn.datcom.estimate import twist_drag_factors
    from flightdyn.geometry import LiftingSurface
    d = json.loads(resources.files("flightdyn.datcom").joinpath(
        "data", "extra_tables.json").read_text())
    v_t, w_t = d["fig_4_1_5_2_42_v"], d["fig_4_1_5_2_48_w"]
    assert len(v_t["values"]) == 9 and len(v_t["values"][0]) == 4
    assert len(v_t["values"][0][0]) == 12 and len(w_t["values"][0][0]) == 10
    # a planform at a node: taper 0.5, unswept (Lambda_beta = 0), beta A = 4 at M = 0.6
    p = LiftingSurface.trapezoidal(7.5, 2.0, 1.0, sweep_c4=0.0)     # A = 5, taper 0.5
    tf = twist_drag_factors(p, 0.6)
    assert tf["beta_A"] == pytest.approx(4.0, rel=1e-9)
    assert tf["sweep_beta_deg"] == pytest.approx(0.0, abs=1e-9)
    it, iv = v_t["taper"].index(0.5), v_t["sweep_beta_deg"].index(0.0)
    assert tf["v"] == pytest.approx(v_t["values"][it][iv][v_t["beta_A"].index(4.0)])
    iw = w_t["sweep_beta_deg"].index(0.0)
    assert tf["w"] == pytest.approx(w_t["values"][it][iw][w_t["beta_A"].index(4.0)] / 0.8)
    text = NAVION_TEXT.replace("elevator_chord_ratio = 0.4",
                               "elevator_chord_ratio = 0.4\nle_radius = 0.0158")
    r = loads_estimate(text, file="n.toml", method="datcom")
    r0 = loads_estimate(text.replace('twist = "-3 deg"', 'twist = "0 deg"'), file="n.toml",
                        method="datcom")
    src = r.derivatives["Cn_p"].source
    assert "figure 4.1.5.2-42" in src and "2 pi theta v K_W(B)" in src
    assert "4.1.5.2-42" not in r0.derivatives["Cn_p"].source
    import re
    k = float(re.search(r"K = ([0-9.]+) \(DATCOM 7.1.2.3", src).group(1))
    k0 = float(re.search(r"K = ([0-9.]+) \(DATCOM 7.1.2.3",
                         r0.derivatives["Cn_p"].source).group(1))
    assert k > k0


def test_wing_yawing_moment_closed_form():
    """The wing's C_n_beta of DATCOM 5.1.3.1 (low-speed form), by hand for sample problem 3's
    wing at C_L = 0.5 (A = 3.984, L_c/4 = 45 deg, x the wing's MAC quarter chord aft of the cg
    over its MAC). Sample problem 3 prints 1.36e-3 C_L^2 per deg for its wing alone, 13 % above
    this form; Digital DATCOM's SUBLAT adds its own x-bar (a C_m/C_L ratio over CBARR), area
    and Mach factors, which are not followed (docs/datcom.md)."""
    from dataclasses import replace
    from flightdyn.aircraft import FlightCondition
    from flightdyn.datcom.deck import load_deck, deck_to_case
    from flightdyn.datcom.estimate import datcom_derivatives
    from flightdyn.estimation import AeroInputs
    inp = deck_to_case(load_deck(SPROB).cases[7], str(SPROB))
    g = replace(inp.geometry, fuselage=None, horizontal_tail=None, vertical_tail=None, h=None)
    w = g.wing
    r = datcom_derivatives(g, FlightCondition.from_mach(0.0, 0.6), None,
                           AeroInputs(CD0=0.02), CL=0.5)
    S, b = g.reference_geometry().S, g.reference_geometry().b
    A, lam4 = w.aspect_ratio, w.panels[0].sweep(0.25)
    c4, t4, s4 = math.cos(lam4), math.tan(lam4), math.sin(lam4)
    xb = (w.x_ac - g.x_cg) / w.mac
    cl = 0.5 * S / w.area
    hand = cl ** 2 * (1 / (4 * math.pi * A) - t4 / (math.pi * A * (A + 4 * c4))
                      * (c4 - A / 2 - A * A / (8 * c4) + 6 * xb * s4 / A)) * w.area * w.span / (S * b)
    assert r.derivatives["Cn_beta"].components["wing"] == pytest.approx(hand, rel=1e-12)
    assert hand > 0.0                                   # stabilising for this swept wing
    assert "5.1.3.1" in r.derivatives["Cn_beta"].source


def test_ex5_k_factor_against_digitals_dump():
    """The leading-edge-suction factor K of DATCOM 7.1.2.3 at alpha = 2 deg for sample
    problem 5 against Digital DATCOM's DUMP DYN (sprob.out: KAY(3) = DYN(158) = 0.4654, the
    ratio of its three-point derivatives DYN(98), DYN(118), DYN(138)) within 1 %: 0.469 here
    from the analytic derivatives of the linear lift."""
    import re
    ref = EX3_LAT["ex5_dump_dyn"]
    k_dig = ((ref["dCLtan_dalpha_per_deg"] - ref["dCDL_dalpha_per_deg"])
             / (ref["dCLtan_dalpha_per_deg"] - ref["dCL2piA_dalpha_per_deg"]))
    assert k_dig == pytest.approx(ref["K"], rel=1e-5)     # the dump is self-consistent
    r, _ = _ex5_at_2deg()
    k = float(re.search(r"K = ([0-9.]+) \(DATCOM 7.1.2.3", r.derivatives["Cn_p"].source)
              .group(1))
    assert k == pytest.approx(ref["K"], rel=0.01)
