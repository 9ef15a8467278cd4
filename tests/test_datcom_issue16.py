"""Digital DATCOM decks as Digital DATCOM runs them (issue 16, items 1-5): the section slope
of a wing alone's C_m_q, CLALPA given once for several Machs, ZCG, the C_n_r wing terms, and
decks Digital runs that flightdyn used to refuse. Printed values are Digital DATCOM's own
(tests/data/datcom/digital/samples.json); test_datcom_reference.py compares every one."""

import json
import math
from pathlib import Path

import pytest

from flightdyn.datcom import deck_to_case, estimate_deck_file, parse_deck, per_degree

DATA = Path(__file__).parent / "data" / "datcom"
DIGITAL = DATA / "digital"
FT = 0.3048

WING_DECK = """ $FLTCON NMACH=2.0, MACH(1)=0.3,0.6, NALPHA=3.0, ALSCHD(1)=0.0,2.0,4.0,
   RNNUB(1)=2.0E6,4.0E6$
 $OPTINS SREF=24.0, CBARR=2.0, BLREF=12.0$
 $SYNTHS XCG=0.5, ZCG={zcg}, XW=0.0, ZW=0.0$
 $WGPLNF CHRDTP=2.0, SSPNE=6.0, SSPN=6.0, CHRDR=2.0, SAVSI=0.0, CHSTAT=0.25, TYPE={typ}$
 $WGSCHR TOVC=0.12, CLALPA(1)={cla}$
CASEID RECTANGULAR WING
DAMP
NEXT CASE
"""


def _wing(cla=0.1, zcg=0.0, typ=1.0):
    text = WING_DECK.format(cla=cla, zcg=zcg, typ=typ)
    return text


def test_zcg_is_the_geometry_cg_height():
    # DATCOM's Z is positive up, flightdyn's z positive down (deck_geometry docstring)
    di = deck_to_case(parse_deck(_wing(zcg=-0.2)).cases[0], "<deck>")
    assert di.geometry.z_cg == pytest.approx(0.2 * FT)
    di = deck_to_case(parse_deck(_wing(zcg=0.3)).cases[0], "<deck>")
    assert di.geometry.z_cg == pytest.approx(-0.3 * FT)


def test_wing_alone_cmq_takes_the_section_slope():
    # DATCOM 7.1.1.2 as Digital DATCOM evaluates it for a wing alone: C_m_q proportional to
    # the section slope c_l_alpha (the 3-D slope of Helmbold's formula is not: it grows
    # less than in proportion)
    r1, _ = estimate_deck_file(_wing(cla=0.10), text=True, CL=0.2)
    r2, _ = estimate_deck_file(_wing(cla=0.12), text=True, CL=0.2)
    assert r1.value("Cm_q") < 0.0
    assert r2.value("Cm_q") / r1.value("Cm_q") == pytest.approx(1.2, rel=1e-9)
    assert r2.value("CL_alpha") / r1.value("CL_alpha") < 1.15


def test_clalpa_given_once_is_the_slope_at_the_first_mach():
    # CLALPA(1) is the slope at MACH(1); at MACH(2) Digital DATCOM keeps its incompressible
    # value CLALPA(1) sqrt(1 - MACH(1)^2), so the wing's C_L_alpha rises with Mach (sample
    # problem 3: 0.0670 at M 0.6, 0.0690 per deg at M 0.8, samples.json)
    r1, _ = estimate_deck_file(_wing(), text=True, CL=0.2, mach_index=0)
    r2, _ = estimate_deck_file(_wing(), text=True, CL=0.2, mach_index=1)
    assert r2.value("CL_alpha") > r1.value("CL_alpha")
    rec = {(r["mach"], r["alpha_deg"]): r for r in
           json.loads((DIGITAL / "samples.json").read_text())["records"]
           if r["deck"] == "ex3_damp.inp"}
    printed = rec[(0.8, 2.0)]["derivatives_per_deg"]["CL_alpha"]
    res, _ = estimate_deck_file(DIGITAL / "ex3_damp.inp", case=1, mach_index=1,
                                CL=rec[(0.8, 2.0)]["CL"])
    assert per_degree(res)["CL_alpha"] == pytest.approx(printed, rel=0.10)


def test_cnr_wing_of_a_swept_wing_follows_its_lift():
    # sample problem 5 (45 deg swept wing-body, no fin): Digital DATCOM's C_n_r grows from
    # -6.006e-5 to -1.134e-4 per deg between C_L 0 and 0.251 (samples.json)
    pts = {}
    for r in json.loads((DIGITAL / "samples.json").read_text())["records"]:
        if r["deck"] == "ex5.inp":
            res, _ = estimate_deck_file(DIGITAL / "ex5.inp", case=1, CL=r["CL"])
            pts[r["alpha_deg"]] = (per_degree(res)["Cn_r"], r["derivatives_per_deg"]["Cn_r"])
    for ours, printed in pts.values():
        assert ours == pytest.approx(printed, rel=0.10)
    assert not any("not verified" in w
                   for w in estimate_deck_file(DIGITAL / "ex5.inp", case=1, CL=0.1)[0]
                   .derivatives["Cn_r"].warnings)


def _navion_with(extra: str):
    from importlib import resources

    from flightdyn.io.estimate_file import loads_estimate
    text = resources.files("flightdyn.catalog").joinpath("geometry/navion.toml").read_text()
    text = text.replace("elevator_chord_ratio = 0.4", "elevator_chord_ratio = 0.4\n" + extra)
    return loads_estimate(text, file="navion.toml", method="datcom")


def test_rudder_acts_on_the_fin_above_the_body():
    # the Navion's published C_Y_dr is 0.157 per rad (catalog/data/navion.toml: Nelson, Flight
    # Stability and Automatic Control, 2nd ed., the Navion example); the rudder on the fin
    # above the body's half depth gives it within 10 % (the panel was cut at a chart ratio
    # before: 0.0099)
    r = _navion_with("rudder_chord_ratio = 0.4")
    assert r.value("CY_dr") == pytest.approx(0.157, rel=0.10)
    assert r.value("Cn_dr") < 0.0


def test_a_propeller_keeps_the_aircraft_name():
    r = _navion_with('rudder_chord_ratio = 0.4\npropeller_diameter = "2.1 m"\n'
                     'propeller_blades = 2\npropeller_blade_angle = "20 deg"\n'
                     'propeller_x = "0 m"')
    assert r.aircraft.name != "Cm_alpha"
    assert "propeller" in r.derivatives["Cm_alpha"].components


# ------------------------------------------------------------------ decks Digital runs
def test_planform_type_0_runs_as_type_1():
    # sample problem 3 as distributed has VTPLNF TYPE=0.0; Digital DATCOM prints its TYPE = 1
    # output (tests/data/datcom/digital/README.md)
    text = (DIGITAL / "ex3.inp").read_text().replace("SAVSI=28.1,\n   CHSTAT=.25, SWAFP=0.0, "
                                                     "TWISTA=0.0, TYPE=1.0$",
                                                     "SAVSI=28.1,\n   CHSTAT=.25, SWAFP=0.0, "
                                                     "TWISTA=0.0, TYPE=0.0$")
    assert "TYPE=0.0$" in text
    r0, i0 = estimate_deck_file(text, text=True, case=1, CL=0.2)
    r1, _ = estimate_deck_file(DIGITAL / "ex3.inp", case=1, CL=0.2)
    assert r0.value("Cn_beta") == r1.value("Cn_beta")
    assert any("TYPE = 0 taken as 1" in n for n in i0.notes)


def test_nalpha_beyond_the_alschd_values_runs():
    text = _wing().replace("NALPHA=3.0", "NALPHA=4.0")
    di = deck_to_case(parse_deck(text).cases[0], "<deck>")
    assert di.alphas == pytest.approx([math.radians(a) for a in (0.0, 2.0, 4.0)])
    assert any("NALPHA = 4 but ALSCHD gives 3 values" in n for n in di.notes)


def test_canard_deck_runs_through_the_deck_path():
    # sample problem 4 case 1 (body + wing + canard, M 0.6): $WGPLNF is the foreplane
    res, inp = estimate_deck_file(DATA / "sprob.in", case=13, CL=0.2)
    assert inp.geometry.canard
    assert any("mapped as a canard" in n for n in inp.notes)
    # a foreplane ahead of the cg is destabilising and adds pitch damping
    assert res.derivatives["Cm_alpha"].components["horizontal_tail"] > 0.0
    assert res.derivatives["Cm_q"].components["horizontal_tail"] < 0.0


def test_sections_without_thickness_are_noted_not_refused():
    text = _wing().replace(" $WGSCHR TOVC=0.12, CLALPA(1)=0.1$\n", "")
    res, _ = estimate_deck_file(text, text=True, CL=0.2)
    assert any("flat-plate skin friction alone" in w for w in res.warnings)


# ------------------------------------------------------------------ decks without WT
def test_a_deck_without_wt_is_estimated_at_every_alschd_angle():
    res, inp = estimate_deck_file(DIGITAL / "ex5.inp", case=1)
    assert [p.alpha for p in res.by_alpha] == list(inp.alphas)
    # Digital DATCOM prints C_L = 0.125 and 0.251 at 2 and 4 deg (samples.json, ex5)
    printed = {r["alpha_deg"]: r["CL"] for r in
               json.loads((DIGITAL / "samples.json").read_text())["records"]
               if r["deck"] == "ex5.inp"}
    for p in res.by_alpha:
        a = round(math.degrees(p.alpha), 6)
        if printed.get(a):
            assert p.CL == pytest.approx(printed[a], rel=0.10)
    assert res.alpha_e == pytest.approx(0.0, abs=1e-12)   # the point nearest alpha = 0
    d = res.by_alpha[3].to_dict()
    assert set(d) == {"alpha_deg", "CL", "CD", "Cm", "derivatives"}
    assert d["derivatives"]["Cn_r"] == res.by_alpha[3].derivatives["Cn_r"]
    # with a C_L the trim-point set is as before, no by_alpha
    assert estimate_deck_file(DIGITAL / "ex5.inp", case=1, CL=0.2)[0].by_alpha == ()


def test_cli_derivatives_json_by_alpha_without_wt_or_cl():
    import subprocess
    import sys
    r = subprocess.run([sys.executable, "-m", "flightdyn", "derivatives",
                        str(DIGITAL / "ex6.inp"), "--method", "datcom", "--json"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    assert [p["alpha_deg"] for p in doc["by_alpha"]] == pytest.approx(
        [-2.0, 0.0, 2.0, 4.0, 8.0, 12.0, 16.0, 20.0, 24.0])
    assert all(set(p["derivatives"]) >= {"CL_alpha", "Cn_beta"} for p in doc["by_alpha"])
    r = subprocess.run([sys.executable, "-m", "flightdyn", "derivatives",
                        str(DIGITAL / "ex6.inp"), "--method", "datcom"],
                       capture_output=True, text=True, timeout=120, env={
                           **__import__("os").environ, "COLUMNS": "160"})
    assert r.returncode == 0, r.stderr
    assert "CLA" in r.stdout and "CNR" in r.stdout


def test_fin_yaw_rate_terms_by_variant():
    # decks: DATCOM 7.4.3.1-3 as Digital DATCOM applies them, the sidewash factor on the
    # fin's yaw-rate terms; datcom_variant = "course" keeps course eq. 7.15, 7.25, 7.35
    from flightdyn.errors import InputError
    # (the same downwash in both, so that both trim at the same alpha: the variants' downwash
    # differs too, DATCOM 4.4.1's vortex sheet against the course's closed form)
    dig, _ = estimate_deck_file(DIGITAL / "ex3_damp.inp", case=1, CL=0.134,
                                downwash="lifting-line")
    crs, _ = estimate_deck_file(DIGITAL / "ex3_damp.inp", case=1, CL=0.134,
                                datcom_variant="course", downwash="lifting-line")
    f = {n: dig.derivatives[n].components["fin"] / crs.derivatives[n].components["fin"]
         for n in ("Cn_r", "Cl_r", "CY_r")}
    assert f["Cn_r"] > 1.0
    assert f["Cl_r"] == pytest.approx(f["Cn_r"], rel=1e-12)
    assert f["CY_r"] == pytest.approx(f["Cn_r"], rel=1e-12)
    assert "sidewash factor" in dig.derivatives["Cn_r"].source
    with pytest.raises(InputError, match="datcom_variant"):
        estimate_deck_file(DIGITAL / "ex3_damp.inp", case=1, CL=0.1, datcom_variant="x")


def test_fin_roll_rate_terms_by_variant():
    # decks: DATCOM 7.4.2.1, 7.4.2.3 as Digital DATCOM applies them, the arm
    # z cos(alpha) - l sin(alpha) - z_p with z_p = z; the fin's part of Digital's print is
    # sample problem 3's total less its wing-body's (ex5) at alpha 2 deg: C_Y_p 0.0008286 -
    # 0.0004277, C_n_p -0.0001783 + 0.00001763 per deg
    dig, _ = estimate_deck_file(DIGITAL / "ex3_damp.inp", case=1, CL=0.134)
    fin = {n: dig.derivatives[n].components["fin"] * math.pi / 180 for n in ("CY_p", "Cn_p")}
    assert fin["CY_p"] == pytest.approx(0.0008286 - 0.0004277, rel=0.02)
    assert fin["Cn_p"] == pytest.approx(-0.0001783 + 0.00001763, rel=0.03)
    assert "DATCOM 7.4.2.1" in dig.derivatives["CY_p"].source
    # at alpha = 0 the arm vanishes; the course's eq. 7.15 and 7.35 keep 2 C_L_alpha,F z_F/b
    d0, _ = estimate_deck_file(DIGITAL / "ex3_damp.inp", case=1, CL=0.0)
    c0, _ = estimate_deck_file(DIGITAL / "ex3_damp.inp", case=1, CL=0.0,
                               datcom_variant="course")
    assert d0.derivatives["CY_p"].components["fin"] == pytest.approx(0.0, abs=1e-12)
    assert d0.derivatives["Cn_p"].components["fin"] == pytest.approx(0.0, abs=1e-12)
    assert c0.derivatives["CY_p"].components["fin"] > 0.0
    assert c0.derivatives["Cn_p"].components["fin"] < 0.0
    assert "course eq. 7.15" in c0.derivatives["CY_p"].source


def test_fin_and_tail_roll_damping_by_variant():
    # decks: DATCOM 7.4.2.2 as Digital applies it, the fin 2 (C_Y_beta)_V z (z - z_p)/b^2
    # (0 at alpha = 0) and the tailplane 0.5 (C_l_p)_H (S_H/S)(b_H/b)^2; the tail's part of
    # Digital's print is sample problem 3's total less its wing-body's (ex5): -0.005249 +
    # 0.005144 at alpha 0, -0.005221 + 0.005158 at alpha 2 deg (per deg)
    for CL, want in ((0.0, -0.005249 + 0.005144), (0.134, -0.005221 + 0.005158)):
        dig, _ = estimate_deck_file(DIGITAL / "ex3_damp.inp", case=1, CL=CL)
        c = dig.derivatives["Cl_p"].components
        assert (c["fin"] + c["horizontal_tail"]) * math.pi / 180 == pytest.approx(want, rel=0.1)
    crs, _ = estimate_deck_file(DIGITAL / "ex3_damp.inp", case=1, CL=0.0,
                                datcom_variant="course")
    c = crs.derivatives["Cl_p"].components
    assert "horizontal_tail" not in c and c["fin"] < 0.0     # course eq. 7.25


def test_wing_sideslip_terms_by_variant():
    # decks: DATCOM 5.1.1.1 and 5.1.3.1 as Digital DATCOM's SUBLAT evaluates them; a
    # two-panel wing takes the sweep whose cosine is the panels' area-weighted mean cosine
    # (Digital's WTGEOM): ex2 case 3's wing, LE 75.1 deg over 0.48 ft (chords 4.01, 2.24 ft)
    # and 55 deg over 1.11 ft (2.24, 0.64 ft)
    from flightdyn.datcom.wing_sideslip import equivalent_sweep
    inp = deck_to_case(parse_deck((DIGITAL / "ex2.inp").read_text()).cases[2], "ex2")

    def c4(span, cr, ct, le):      # quarter-chord sweep of a trapezoid from its LE sweep
        return math.atan(math.tan(math.radians(le)) - 0.25 * (cr - ct) / span)
    s_i, s_o = 0.48 * (4.01 + 2.24) / 2, 1.11 * (2.24 + 0.64) / 2
    cos = (s_i * math.cos(c4(0.48, 4.01, 2.24, 75.1))
           + s_o * math.cos(c4(1.11, 2.24, 0.64, 55.0))) / (s_i + s_o)
    assert equivalent_sweep(inp.geometry.wing, 0.25) == pytest.approx(math.acos(cos), rel=1e-9)
    dig, _ = estimate_deck_file(DIGITAL / "ex2.inp", case=1, CL=0.135)
    crs, _ = estimate_deck_file(DIGITAL / "ex2.inp", case=1, CL=0.135,
                                datcom_variant="course")
    assert "SUBLAT" in dig.derivatives["CY_beta"].source
    assert "SUBLAT" not in crs.derivatives["CY_beta"].source
    # the course's form on the wing's own area: (S/S_w) times the reference-area form,
    # without the compressibility factor
    ratio = crs.derivatives["CY_beta"].value / dig.derivatives["CY_beta"].value
    assert ratio > 1.3


def test_a_body_alone_deck_runs():
    # sample problem 1 (body alone; NALPHA = 11): the body's DATCOM 4.2.1.1, 4.2.2.1, 5.2.1.1
    # and 5.2.3.1 terms: lift, a destabilising moment (Munk), side force -C_L_alpha,B and an
    # unstable yawing moment
    res, inp = estimate_deck_file(DATA / "sprob.in", case=1)
    assert inp.geometry.wing is None and len(res.by_alpha) == 11
    v = res.derivatives
    assert v["CL_alpha"].value > 0.0 and v["Cm_alpha"].value > 0.0
    assert v["CY_beta"].value == -v["CL_alpha"].value
    assert v["Cn_beta"].value < 0.0
    assert v["Cl_p"].method == "not estimated"


def test_a_case_without_geometry_says_so_before_the_angles():
    # sample problem 10 ($TRNJET, no WT, no ALSCHD, no wing or body)
    from flightdyn.errors import InputError
    with pytest.raises(InputError, match="no wing .* and no body"):
        estimate_deck_file(DATA / "sprob.in", case=22)
