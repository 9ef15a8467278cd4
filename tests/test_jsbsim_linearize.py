"""Linear models of JSBSim aircraft (flightdyn.jsbsim.linearize / .target, issue 18).

Cross-checks: flightdyn's central differences through the FDM against JSBSim's own
FGLinearization; input scalings against JSBSim's properties (surface position per
normalised command); the bare airframe against the B747's XML yaw damper (gain 2.0 on
r above 11 psf dynamic pressure, B747.xml 'Yaw Damper Rate'). Expected values come from
JSBSim or from its XML files, never from flightdyn's own output.
"""

import math

import numpy as np
import pytest

jsbsim = pytest.importorskip("jsbsim", reason="the jsbsim package is not installed "
                             "(pip install 'flightdyn[jsbsim]'); CI installs it")

from flightdyn.errors import InputError  # noqa: E402
from flightdyn.jsbsim.linearize import linearize  # noqa: E402
from flightdyn.jsbsim.session import JSBSimCondition, trimmed  # noqa: E402
from flightdyn.jsbsim.target import JSBSimOptions, load  # noqa: E402
from flightdyn.linear.modes import eigen_analysis  # noqa: E402

B747_FC = JSBSimCondition(altitude=40000 * 0.3048, mach=0.8)
C172_FC = JSBSimCondition(altitude=1000, mach=0.15)
F16_FC = JSBSimCondition(altitude=3000, mach=0.6)


@pytest.fixture(scope="module")
def b747():
    s = trimmed("jsbsim:B747", B747_FC)
    return s, linearize(s), linearize(s, method="jsbsim")


@pytest.fixture(scope="module")
def c172x():
    s = trimmed("jsbsim:c172x", C172_FC)
    return s, linearize(s)


@pytest.fixture(scope="module")
def f16():
    s = trimmed("jsbsim:f16", F16_FC)
    return s, linearize(s)


def _roots(model):
    return np.sort_complex(np.linalg.eigvals(model.A))


def test_b747_central_differences_agree_with_fglinearization(b747):
    _, own, js = b747
    for axis in ("longitudinal", "lateral"):
        a, b = getattr(own, axis), getattr(js, axis)
        scale = np.max(np.abs(b.A))
        assert np.max(np.abs(a.A - b.A)) < 1e-4 * scale, axis
        assert np.max(np.abs(a.B - b.B)) < 1e-3 * np.max(np.abs(b.B)), axis
        assert np.allclose(_roots(a), _roots(b), rtol=1e-3, atol=1e-6), axis


def test_c172x_with_propeller_rpm_state_agrees(c172x):
    s, own = c172x
    js = linearize(s, method="jsbsim")  # its Rpm0 state eliminated as quasi-steady
    for axis, tol in (("longitudinal", 0.01), ("lateral", 0.01)):
        ra, rb = _roots(getattr(own, axis)), _roots(getattr(js, axis))
        # the fast modes (short period, roll, Dutch roll) agree closely; the phugoid
        # differs through rpm frozen (differences) vs quasi-steady (JSBSim's rpm state)
        fast = np.abs(rb) > 0.5
        assert np.allclose(ra[fast], rb[fast], rtol=tol), axis


def test_models_have_cook_signals_and_si_units(b747):
    _, own, _ = b747
    lon, lat = own.longitudinal, own.lateral
    assert lon.states == ("u", "w", "q", "theta") and lon.inputs == ("eta", "tau")
    assert lat.states == ("v", "p", "r", "phi", "psi") and lat.inputs == ("xi", "zeta")
    assert lon.input_units == ("rad", "N") and lat.input_units == ("rad", "rad")
    assert lon.airspeed == pytest.approx(own.trim.airspeed)


def test_gravity_and_kinematics_rows_match_jsbsims_properties(b747):
    s, own, _ = b747
    g = s.get("accelerations/gravity-ft_sec2") * 0.3048  # gravitation, no Earth rotation
    th = s.get("attitude/theta-rad")
    # apparent gravity: less the centrifugal term omega^2 r cos^2(lat) of the rotating
    # Earth (WGS-84 rate 7.292115e-5 rad/s; JSBSim integrates in the rotating frame)
    r = s.get("position/radius-to-vehicle-ft") * 0.3048
    lat = s.get("position/lat-gc-rad")
    g_app = g - 7.292115e-5 ** 2 * r * math.cos(lat) ** 2
    lon = own.longitudinal
    # u' = ... - g cos(theta_e) theta, theta' = q (wings level; Cook eq. 4.1)
    assert lon.A[0, 3] == pytest.approx(-g_app * math.cos(th), rel=2e-4)
    assert lon.A[3, 2] == pytest.approx(1.0, rel=1e-9)
    # w' = ... + U_e q: the q column of the w row is U_e (Cook, 2nd ed., eq. 4.1)
    assert lon.A[1, 2] == pytest.approx(s.get("velocities/u-fps") * 0.3048, rel=1e-3)


def test_input_scaling_against_jsbsims_surface_properties(b747):
    s, own, _ = b747
    # B747.xml 'Elevator Control' aerosurface_scale: fcs/pitch-trim-sum (the elevator
    # command plus pitch trim, negative at this trim) -> fcs/elevator-pos-rad, range
    # min -0.35 rad: the ratio of JSBSim's two properties
    per_norm = s.get("fcs/elevator-pos-rad") / s.get("fcs/pitch-trim-sum")
    assert per_norm == pytest.approx(0.35, rel=1e-9)
    assert own.input_gains["eta"] == pytest.approx(per_norm, rel=1e-6)
    assert own.input_gains["tau"] > 0  # newtons of total thrust per unit throttle


def test_b747_modes_are_identified(b747):
    _, own, _ = b747
    lon = eigen_analysis(own.longitudinal)
    lat = eigen_analysis(own.lateral)
    assert lon.short_period is not None and lon.phugoid is not None
    assert lat.dutch_roll is not None and lat.roll is not None and lat.spiral is not None
    assert 0.5 < lon.short_period.natural_frequency < 3
    assert lon.phugoid.natural_frequency < 0.2


@pytest.mark.parametrize("which", ["c172x", "f16"])
def test_c172x_and_f16_modes(which, c172x, f16):
    _, own = {"c172x": c172x, "f16": f16}[which]
    lon = eigen_analysis(own.longitudinal)
    lat = eigen_analysis(own.lateral)
    assert lon.short_period is not None and lon.phugoid is not None
    assert lat.roll is not None
    assert all(r.real < 1e-6 for r in np.linalg.eigvals(own.longitudinal.A))


def test_decoupling_is_stated(b747, c172x):
    _, own, _ = b747
    assert own.coupling["largest"] < 1e-3  # B747 wings level, no propeller
    _, c = c172x
    # the c172x propeller couples the axes (trimmed with a small bank): said, not hidden
    assert c.coupling["largest"] > 1e-3
    assert any("coupled" in n for n in c.notes)


def test_bare_airframe_opens_the_b747_yaw_damper():
    fc = load("jsbsim:B747", JSBSimOptions(B747_FC))
    bare = load("jsbsim:B747", JSBSimOptions(B747_FC, bare_airframe=True))
    s = trimmed("jsbsim:B747", B747_FC)
    # B747.xml: 'Yaw Damper Rate' gain 2.0 (normalised rudder per rad/s of r) above 11 psf
    # dynamic pressure; 'Rudder Control' aerosurface_scale range -0.35..0.35 rad
    rudder_per_norm = 0.35
    assert s.get("aero/qbar-psf") > 11
    assert "zeta <- r" in bare.fcs
    got = float(bare.fcs.split("zeta <- r ")[1].split()[0])
    assert got == pytest.approx(2.0 * rudder_per_norm, rel=1e-2)
    dr = eigen_analysis(fc.lateral).dutch_roll.damping_ratio
    dr_bare = eigen_analysis(bare.lateral).dutch_roll.damping_ratio
    assert dr_bare < dr  # the yaw damper damps the Dutch roll
    assert np.allclose(fc.longitudinal.A, bare.longitudinal.A)


def test_bare_airframe_names_what_it_cannot_open(f16):
    bare = load("jsbsim:f16", JSBSimOptions(F16_FC, bare_airframe=True))
    assert "eta <- " in bare.fcs and "NOT opened" in bare.fcs


def test_fglinearization_refused_in_a_turn():
    s = trimmed("jsbsim:B747", JSBSimCondition(altitude=12192, mach=0.8,
                                               bank=math.radians(20)))
    with pytest.raises(InputError, match="banked"):
        linearize(s, method="jsbsim")
    turn = linearize(s)
    assert turn.coupling["largest"] > 1e-3  # a turn couples the axes
