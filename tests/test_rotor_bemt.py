"""Blade element theory and BEMT against tests/data/rotor_cases.json (closed forms and the
Knight & Hefner, Castles & Gray, Caradonna & Tung and Harrington experiments), limits, the
vectorised solver against a scalar loop, and errors."""

import math
from dataclasses import replace

import numpy as np
import pytest

from flightdyn.errors import InputError
from flightdyn.rotorcraft import bemt as B
from flightdyn.rotorcraft.io import load
from flightdyn.rotorcraft.rotor import (Airfoil, Chord, ConvergenceError, OutsideModelError,
                                        Rotor, Twist)

import rotor_reference as rr

CASES = rr.CASES


@pytest.mark.parametrize("cid", [k for k in CASES if k.startswith("BET-01")])
def test_BET01_uniform_inflow_closed_form(cid):
    c = CASES[cid]
    i, e, tol = c["inputs"], c["expected"], c["tolerance"]["rel"]
    got = rr.values(cid)
    CT = got["CT"]
    assert CT == pytest.approx(e["CT"], rel=tol)
    assert got["lambda_"] == pytest.approx(e["lambda_"], rel=tol)
    assert got["CP"] == pytest.approx(e["CP"], rel=tol)
    assert got["FM"] == pytest.approx(e["FM"], rel=tol)
    # inverse (course eq. 8.40 with twist)
    th0 = B.collective_uniform(CT, i["sigma"], i["a"], math.radians(i["theta_tw_deg"]))
    assert th0 == pytest.approx(math.radians(i["theta0_deg"]), rel=1e-12)


def test_BET02_ideal_twist_closed_form():
    c = CASES["BET-02-ideal-twist"]
    i, e, tol = c["inputs"], c["expected"], c["tolerance"]["rel"]
    got = rr.values(c["id"])
    CT = got["CT"]
    assert CT == pytest.approx(e["CT"], rel=tol)
    assert got["lambda_"] == pytest.approx(e["lambda_"], rel=tol)
    assert B.theta_tip_ideal(CT, i["sigma"], i["a"]) == pytest.approx(
        math.radians(i["theta_tip_deg"]), rel=1e-12)


def test_course_eq_840_inverse_untwisted():
    sigma, a, CT = 0.08, 5.73, 0.006
    th = B.collective_uniform(CT, sigma, a)
    assert th == pytest.approx(6 * CT / (sigma * a) + 1.5 * math.sqrt(CT / 2), rel=1e-14)
    assert B.ct_uniform(sigma, a, th)[0] == pytest.approx(CT, rel=1e-12)


def _ideal_rotor(r0=0.0, tip_loss=False, a=5.73, d0=0.01):
    return Rotor(radius=5.0, blades=4, chord=Chord("constant", 0.3), omega=40.0,
                 airfoil=Airfoil(lift_slope=a, d0=d0), twist=Twist("ideal"),
                 root_cutout=r0 * 5.0, tip_loss=tip_loss)


@pytest.mark.parametrize("r0", [0.0, 0.2])
def test_limit_ideal_twist_bemt_equals_momentum(r0):
    """Blade element with ideal twist = momentum theory with the same losses (here: none
    but the root cut-out, applied to both): uniform inflow sqrt(CT / (2 (1 - r0^2))),
    induced power CT lambda, profile sigma cd0 (1 - r0^4) / 8."""
    rot = _ideal_rotor(r0)
    theta_tip = math.radians(8.0)
    sol = B.bemt(rot, [theta_tip / 0.75], n=100)
    CT = sol.CT[0]
    lam_mt = math.sqrt(CT / (2 * (1 - r0 ** 2)))
    assert np.allclose(sol.inflow[0], lam_mt, rtol=1e-9, atol=0)
    assert sol.CP_induced[0] == pytest.approx(CT * lam_mt, rel=1e-9)
    sigma = rot.solidity
    assert sol.CP_profile[0] == pytest.approx(sigma * 0.01 * (1 - r0 ** 4) / 8, rel=1e-3)
    if r0 == 0:
        CTc, lamc = B.ct_ideal_twist(sigma, 5.73, theta_tip)
        assert CT == pytest.approx(CTc, rel=1e-9)
        assert CT ** 1.5 / math.sqrt(2) / sol.CP_induced[0] == pytest.approx(1.0, rel=1e-9)


def test_linear_twist_bemt_no_loss_close_to_closed_form():
    rot = Rotor(radius=5.0, blades=4, chord=Chord("constant", 0.4), omega=40.0,
                airfoil=Airfoil(lift_slope=5.73, d0=0.01), twist=Twist("linear", math.radians(-8)),
                tip_loss=False)
    th0 = math.radians(12.0)
    sol = B.bemt(rot, [th0 + 0.75 * math.radians(-8)], n=400)
    CTc, _ = B.ct_uniform(rot.solidity, 5.73, th0, math.radians(-8))
    # non-uniform BEMT inflow gives slightly less thrust than uniform inflow (Leishman 3.4)
    assert sol.CT[0] == pytest.approx(CTc, rel=0.03)


def _kh_points(nb):
    c = CASES[f"HOVER-KH-{nb}blade"]
    return [(nb, th, ct, cq) for th, ct, cq in zip(c["inputs"]["theta_deg"], c["expected"]["CT"],
                                                   c["expected"]["CQ"])]


_KH_MISS = pytest.mark.xfail(strict=True, reason=(
    "4 blades at 4-5 deg: BEMT over-predicts CT by 2.4-3.0e-4 (the case's own Leishman-BEMT "
    "reference misses by the same amount)"))
_KH = [pytest.param(*p, marks=_KH_MISS) if (p[0], p[1]) in rr.KH_KNOWN_MISS else p
       for nb in (2, 3, 4) for p in _kh_points(nb)]


@pytest.fixture(scope="module")
def kh_solutions():
    out = {}
    for nb in (2, 3, 4):
        c = CASES[f"HOVER-KH-{nb}blade"]
        rot = load(f"kh-{nb}")
        i = c["inputs"]
        assert rot.radius == pytest.approx(i["R_m"]) and rot.blades == i["blades"]
        assert rot.root_cutout == pytest.approx(i["root_cutout_m"])
        assert rot.solidity == pytest.approx(i["sigma"], rel=1e-3)
        assert rot.omega == pytest.approx(i["rpm"] * math.pi / 30)
        out[nb] = rr.knight_hefner(nb)
    return out


@pytest.mark.parametrize("nb,theta,CT,CQ", _KH)
def test_knight_hefner_hover(kh_solutions, nb, theta, CT, CQ):
    """Tolerance (case): rel 0.10 on CT and 0.12 on CQ for theta >= 6 deg; below, abs 2e-4
    on CT."""
    ct, cq = kh_solutions[nb][theta]
    if theta >= 6:
        assert ct == pytest.approx(CT, rel=0.10)
        assert cq == pytest.approx(CQ, rel=0.12)
    else:
        assert ct == pytest.approx(CT, abs=2e-4)


def test_knight_hefner_matches_case_reference_bemt(kh_solutions):
    """Our BEMT is the same model as the case's 'Leishman-form BEMT' reference (a check of the
    implementation, not of the physics)."""
    for nb in (2, 3, 4):
        c = CASES[f"HOVER-KH-{nb}blade"]
        for th, ref in zip(c["inputs"]["theta_deg"], c["reference_model"]["CT_bemt_leishman_prandtl"]):
            assert kh_solutions[nb][th][0] == pytest.approx(ref, rel=0.01)


@pytest.mark.parametrize("cid", ["HOVER-CG-run15_1200rpm", "HOVER-CG-run16_1600rpm"])
def test_castles_gray_hover(cid):
    c = CASES[cid]
    i = c["inputs"]
    got = rr.values(cid)
    checked = 0
    for k, t in enumerate(i["theta75_deg"]):
        if not 6 <= t <= 11:
            continue
        assert got["CT"][k] == pytest.approx(c["expected"]["CT"][k], rel=c["tolerance"]["rel_CT"])
        dcq = got["dCQ"][k]
        assert dcq == pytest.approx(c["expected"]["dCQ"][k], rel=c["tolerance"]["rel_dCQ"])
        checked += 1
    assert checked >= 2


def test_caradonna_tung_thrust_overprediction_band():
    """Case tolerance: 1.0 < CT_bemt / CT_measured < 1.45 (every blade-element method
    over-predicts this rotor); ratios CT12/CT8 and CT8/CT5 within 15 % of the measured."""
    c = CASES["HOVER-CT-integrated"]
    got = {}
    cts = rr.values(c["id"])["CT"]
    for p, meas, ct in zip(c["inputs"]["points"], c["expected"]["CT"], cts, strict=True):
        assert 1.0 < ct / meas < 1.45
        got[(p["theta_deg"], p["rpm"])] = (ct, meas)
    r12 = got[(12, 1250)][0] / got[(8, 1250)][0]
    r85 = got[(8, 1250)][0] / got[(5, 1250)][0]
    assert r12 == pytest.approx(got[(12, 1250)][1] / got[(8, 1250)][1], rel=0.15)
    assert r85 == pytest.approx(got[(8, 1250)][1] / got[(5, 1250)][1], rel=0.15)


def test_caradonna_tung_spanwise_lift():
    c = CASES["HOVER-CT-spanwise-cl-8deg"]
    cl = rr.values(c["id"])["cl"]
    assert np.allclose(cl, c["expected"]["cl"], rtol=c["tolerance"]["rel"], atol=0)


def _harrington():
    c = CASES["HOVER-HARRINGTON-R1-FM"]
    fm = rr.values(c["id"])["FM_single"]
    out = []
    for a, f, m in zip(c["inputs"]["CT_over_sigma"], fm, c["expected"]["FM_single"]):
        point = (float(a), float(f), float(m))
        # strict: a point that starts to agree shows as XPASS and fails
        if a > rr.HARRINGTON_MISS_ABOVE:
            point = pytest.param(*point, marks=pytest.mark.xfail(strict=True, reason=(
                f"FM under-predicted by {m - f:.3f} (assumed polar and root cut-out of the "
                "Harrington rotor; see docs/rotorcraft.md)")))
        out.append(point)
    return out


@pytest.mark.parametrize("ct_sigma,fm,measured", _harrington())
def test_harrington_figure_of_merit(ct_sigma, fm, measured):
    """Case tolerance abs 0.03 on FM. The catalogue's cd0 reproduces the measured zero-thrust
    torque; its d2 = 1.25 (as for the other model rotors), lift slope and root cut-out are
    assumptions (no sourced polar found). The BEMT under-predicts FM from CT/sigma ~ 0.035
    on: reported as expected failures, not hidden, and not tuned away."""
    assert fm == pytest.approx(measured, abs=0.03)


def test_harrington_zero_thrust_torque_is_the_measured_one():
    c = CASES["HOVER-HARRINGTON-R1-FM"]
    sol = B.bemt(load("harrington-1"), [0.0], n=400)
    assert abs(sol.CT[0]) < 1e-15
    assert sol.CQ[0] == pytest.approx(c["expected"]["CQ0_single_rotor"],
                                      rel=rr.HARRINGTON_CQ0_REL)
    assert rr.values(c["id"])["CQ0_single_rotor"] == sol.CQ[0]  # the value the page shows


def test_vectorised_sweep_equals_scalar_loop():
    rot = load("kh-3")
    th = np.radians(np.linspace(0, 12, 25))
    sol = B.bemt(rot, th, n=100)
    for k, t in enumerate(th):
        one = B.bemt(rot, [t], n=100)
        assert one.CT[0] == pytest.approx(sol.CT[k], rel=1e-10, abs=1e-15)
        assert one.CP[0] == pytest.approx(sol.CP[k], rel=1e-10)


def test_solve_collective_and_hover_result():
    rot = load("kh-4")
    th = B.solve_collective(rot, 0.004)
    assert B.bemt(rot, [th]).CT[0] == pytest.approx(0.004, rel=1e-9)
    res = B.hover(rot, 1.225, thrust=0.004 * 1.225 * rot.area * rot.tip_speed ** 2)
    assert res.CT == pytest.approx(0.004, rel=1e-9)
    d = res.to_dict()
    for k in ("CT", "CQ", "CP", "FM", "collective", "inflow"):
        assert k in d
    assert d["CP"] == d["CQ"]
    assert res.FM == pytest.approx(res.CT ** 1.5 / math.sqrt(2) / res.CP)


def test_climb_needs_more_collective_and_power():
    rot = load("kh-3")
    T = 0.004 * 1.225 * rot.area * rot.tip_speed ** 2
    h = B.hover(rot, thrust=T)
    c = B.hover(rot, thrust=T, climb_rate=3.0)
    assert c.collective > h.collective and c.power > h.power


def test_thrust_beyond_stall_is_an_error():
    rot = load("kh-2")
    with pytest.raises(OutsideModelError, match="thrust beyond stall"):
        B.solve_collective(rot, 0.02)


def test_tabulated_polar_and_outside_table():
    al = np.radians([-10, 0, 10, 14, 20])
    af = Airfoil(table_alpha=tuple(al), table_cl=(-1.0, 0.0, 1.0, 1.2, 0.8),
                 table_cd=(0.02, 0.01, 0.02, 0.04, 0.2))
    rot = Rotor(radius=1.0, blades=3, chord=Chord("constant", 0.06), omega=100.0, airfoil=af,
                root_cutout=0.15)
    lin = replace(rot, airfoil=Airfoil(lift_slope=math.degrees(0.1), d0=0.01))
    a = B.bemt(rot, [math.radians(6)]).CT[0]
    b = B.bemt(lin, [math.radians(6)]).CT[0]
    assert a == pytest.approx(b, rel=0.05)
    with pytest.raises(OutsideModelError, match="outside the aerofoil table"):
        B.bemt(rot, [math.radians(40)])


def test_descent_is_outside_bemt():
    with pytest.raises(OutsideModelError):
        B.bemt(load("kh-2"), [0.1], lambda_c=-0.01)


def test_non_convergence_is_reported(monkeypatch):
    with pytest.raises(ConvergenceError, match="did not converge"):
        B.bemt(load("kh-2"), np.radians([4, 8, 12]), max_iter=1)


def test_bad_arguments():
    rot = load("kh-2")
    with pytest.raises(InputError):
        B.bemt(rot, [0.1], n=2)
    with pytest.raises(InputError):
        B.hover(rot)


# --- collectives solved in blocks, with progress ---------------------------------------------

def test_a_sweep_in_blocks_equals_one_block_and_reports_its_progress(monkeypatch):
    """bemt solves its collectives in independent blocks (BLOCK_COLLECTIVES); the blocked
    sweep agrees with the whole sweep solved as one block to the inflow tolerance, and
    progress(done, total) counts the collectives solved, ending at the total."""
    rotor = load("kh-2")
    th = np.radians(np.linspace(0.5, 12.0, 150))
    calls = []
    blocked = B.bemt(rotor, th, n=60, progress=lambda d, t: calls.append((d, t)))
    monkeypatch.setattr(B, "BLOCK_COLLECTIVES", 10_000)
    whole = B.bemt(rotor, th, n=60)
    np.testing.assert_allclose(blocked.CT, whole.CT, rtol=1e-9, atol=0)
    np.testing.assert_allclose(blocked.CP, whole.CP, rtol=1e-9, atol=0)
    assert blocked.inflow.shape == whole.inflow.shape == (150, 60)
    assert [d for d, _ in calls] == [64, 128, 150] and {t for _, t in calls} == {150}
