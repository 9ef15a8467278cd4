"""Forward flight: Glauert inflow and flapping against tests/data/rotor_cases.json, the
numerical harmonic balance against the closed form, the hover limit and the trim."""

import math

import numpy as np
import pytest

from flightdyn.errors import InputError
from flightdyn.rotorcraft import bemt as B
from flightdyn.rotorcraft import forward as F
from flightdyn.rotorcraft.io import load
from flightdyn.rotorcraft.rotor import Airfoil, Chord, Helicopter, OutsideModelError, Rotor, Twist

import rotor_reference as rr

CASES = rr.CASES


def test_FF03_glauert_inflow():
    c = CASES["FF-03-glauert-inflow"]
    lam = rr.values(c["id"])["lambda_"]
    assert np.allclose(lam, c["expected"]["lambda_"], rtol=c["tolerance"]["rel"], atol=0)


def test_glauert_robust_any_mu_and_angle():
    mu = np.linspace(0, 0.5, 26)[:, None]
    al = np.radians(np.linspace(-20, 20, 21))[None, :]
    for CT in (0.0, 0.002, 0.01, -0.004):
        lam = F.glauert_inflow(CT, mu, al)
        res = lam - mu * np.tan(al) - CT / (2 * np.sqrt(mu ** 2 + lam ** 2 + 1e-300))
        ok = (mu ** 2 + lam ** 2) > 0
        assert np.all(np.abs(np.where(ok, res, 0.0)) < 1e-12)
    with pytest.raises(InputError):
        F.glauert_inflow(0.006, -0.1)


def test_FF04_flapping_closed_form():
    c = CASES["FF-04-flapping-closed-form"]
    e, tol = c["expected"], c["tolerance"]["rel"]
    got = rr.values(c["id"])
    assert np.allclose(got["beta0_deg"], e["beta0_deg"], rtol=tol, atol=0)
    assert np.allclose(got["beta1c_deg"], e["beta1c_deg"], rtol=tol, atol=0)
    assert np.allclose(got["beta1s_deg"], e["beta1s_deg"], rtol=tol, atol=0)


@pytest.mark.parametrize("mu", [0.1, 0.2, 0.3])
def test_harmonic_balance_against_closed_form(mu):
    """Cross-check of two of our models (not a reference case): the numerical harmonic
    balance keeps the terms the closed form truncates (its 0.04 mu^3 coning term is
    empirical), so agreement is to 1e-6 on beta1c and 3 % on beta0 and beta1s."""
    th0, tw, lam, g = math.radians(12), math.radians(-10), 0.04, 8.0
    b0, b1c, b1s = F.flapping_closed_form(mu, lam, th0, tw, g)
    r = F.flap_response(mu, lam, th0, tw, g)
    assert r.beta1c == pytest.approx(b1c, rel=1e-6)
    assert r.beta0 == pytest.approx(b0, rel=0.03)
    assert r.beta1s == pytest.approx(b1s, rel=0.03)


def test_cyclic_pitch_phase_lag():
    """Hover, centrally hinged: the flap response lags the cyclic by 90 deg (course 8.6.2):
    theta = -B1 sin psi gives beta1c = B1; theta = -A1 cos psi gives beta1s = -A1. An offset
    hinge (nu > 1) lags by less than 90 deg (Leishman sec. 4.7)."""
    th0 = math.radians(8)
    base = F.flap_response(0.0, 0.05, th0, 0.0, 8.0)
    r = F.flap_response(0.0, 0.05, th0, 0.0, 8.0, B1=math.radians(2))
    assert r.beta1c - base.beta1c == pytest.approx(math.radians(2), rel=1e-9)
    assert abs(r.beta1s - base.beta1s) < 1e-12
    r = F.flap_response(0.0, 0.05, th0, 0.0, 8.0, A1=math.radians(2))
    assert r.beta1s - base.beta1s == pytest.approx(-math.radians(2), rel=1e-9)
    e = F.flap_response(0.0, 0.05, th0, 0.0, 8.0, B1=math.radians(2), hinge_offset=0.05)
    assert e.nu == pytest.approx(F.flap_frequency(0.05)) and e.nu > 1
    # less than 90 deg of lag: part of the response stays in phase with the input -B1 sin psi
    assert e.beta1c > 0 and e.beta1s < -1e-4


def _simple_heli(r0=0.0, e=0.0):
    rot = Rotor(radius=7.0, blades=4, chord=Chord("constant", 0.4), omega=30.0,
                airfoil=Airfoil(lift_slope=5.73, d0=0.01), twist=Twist("linear", math.radians(-8)),
                root_cutout=r0 * 7.0, lock_number=8.0, hinge_offset=e, tip_loss=False)
    return Helicopter(rotor=rot, mass=5000.0, flat_plate_area=2.0)


def test_hover_is_the_mu_to_zero_limit_of_forward_flight():
    assert F.glauert_inflow(0.006, 0.0, 0.0) == pytest.approx(math.sqrt(0.003), rel=1e-14)
    assert F.glauert_inflow(0.006, 1e-7, 0.0) == pytest.approx(math.sqrt(0.003), rel=1e-9)
    h = _simple_heli()
    t0 = F.trim(h, 0.0)
    rot = h.rotor
    th0 = B.collective_uniform(t0.CT, rot.solidity, 5.73, math.radians(-8))
    assert t0.theta0 == pytest.approx(th0, rel=1e-9)
    assert abs(t0.A1) < 1e-12 and abs(t0.B1) < 1e-12
    lam = math.sqrt(t0.CT / 2)
    assert t0.beta0 == pytest.approx(8.0 * (th0 / 8 + math.radians(-8) / 10 - lam / 6),
                                     rel=1e-9)
    t1 = F.trim(h, 0.01)
    assert t1.theta0 == pytest.approx(t0.theta0, rel=1e-5)
    assert abs(t1.B1) < 1e-4


@pytest.mark.parametrize("e", [0.0, 0.05])
def test_trim_is_consistent_with_flap_response(e):
    h = _simple_heli(e=e)
    t = F.trim(h, 50.0)
    assert t.alpha_tpp == pytest.approx(math.atan(0.5 * 1.225 * 50 ** 2 * 2.0 / h.weight))
    assert t.B1 > 0  # forward cyclic to tilt the disc forward against blow-back
    r = F.flap_response(t.mu, t.lambda_total, t.theta0, math.radians(-8), 8.0, A1=t.A1,
                        B1=t.B1, hinge_offset=e, sigma=h.rotor.solidity, a=5.73)
    assert abs(r.beta1c) < 1e-10 and abs(r.beta1s) < 1e-10
    assert r.beta0 == pytest.approx(t.beta0, rel=1e-9)
    assert r.CT == pytest.approx(t.CT, rel=1e-9)


def test_trim_shipped_helicopters_and_limits():
    for name in ("uh-60a", "r22"):
        h = load(name)
        t = F.trim(h, 60.0)
        assert math.radians(3) < t.theta75 < math.radians(15)
        assert 0 < t.alpha_tpp < math.radians(10)
        d = t.to_dict()
        assert {"collective", "A1", "B1", "coning", "alpha_tpp", "mu"} <= set(d)
    with pytest.raises(OutsideModelError):
        F.trim(load("r22"), 150.0)
    with pytest.raises(InputError):
        F.trim(load("r22"), -1.0)


def test_advance_ratio():
    assert F.advance_ratio(50.0, 200.0, math.radians(5)) == pytest.approx(
        50 * math.cos(math.radians(5)) / 200)
