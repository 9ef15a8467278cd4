"""JSBSim sessions (flightdyn.jsbsim.session): quiet loading, conditions, JSBSim's trim in SI.

Unit conversions are checked against JSBSim's own properties in its other units (knots,
degrees, metres), never against flightdyn's output.
"""

import math

import pytest

from flightdyn.errors import InputError

jsbsim = pytest.importorskip("jsbsim", reason="the jsbsim package is not installed "
                             "(pip install 'flightdyn[jsbsim]'); CI installs it")

from flightdyn.jsbsim.session import (JSBSimCondition, JSBSimTrimError, open_session,  # noqa: E402
                                      quiet, trimmed)

KT = 1852.0 / 3600.0  # m/s per knot (exact, by definition of the international knot)
G0 = 9.80665          # standard gravity [m/s^2] (CGPM 1901), JSBSim's weight = mass * g0


@pytest.fixture(scope="module")
def b747():
    return trimmed("jsbsim:B747", JSBSimCondition(altitude=40000 * 0.3048, mach=0.8))


def test_b747_trim_is_converged_and_level(b747):
    t = b747.trim_result
    assert t.converged
    assert max(abs(v) for v in t.residual.values()) < 1e-2
    assert t.mach == pytest.approx(0.8, abs=1e-6)
    assert t.theta - t.alpha == pytest.approx(0.0, abs=1e-6)  # gamma = theta - alpha, level
    assert 0 < t.alpha < math.radians(10) and len(t.throttle) == 4
    # JSBSim's bundled B747 weighs about 551,000 lb with its default fuel (issue 18)
    assert t.weight / 4.4482216152605 == pytest.approx(551098, rel=1e-3)


def test_units_agree_with_jsbsims_own_properties(b747):
    t, g = b747.trim_result, b747.get
    assert t.airspeed == pytest.approx(g("velocities/vtrue-kts") * KT, rel=1e-9)
    assert t.alpha == pytest.approx(math.radians(g("aero/alpha-deg")), rel=1e-9)
    assert t.altitude == pytest.approx(g("position/h-sl-meters"), rel=1e-9)
    assert t.weight / t.mass == pytest.approx(G0, rel=1e-4)


def test_c172x_climb_holds_the_flight_path_angle():
    s = trimmed("jsbsim:c172x", JSBSimCondition(altitude=1000, airspeed=50,
                                                gamma=math.radians(2)))
    t = s.trim_result
    assert t.converged and t.gamma == pytest.approx(math.radians(2), abs=1e-4)
    assert 0 < t.throttle[0] <= 1


def test_f16_turn_holds_the_bank():
    s = trimmed("jsbsim:f16", JSBSimCondition(altitude=3000, airspeed=200,
                                              bank=math.radians(30)))
    assert s.trim_result.converged
    assert s.trim_result.phi == pytest.approx(math.radians(30), abs=1e-6)


def test_untrimmable_condition_is_an_error_or_flagged():
    cond = JSBSimCondition(altitude=1000, airspeed=20, gamma=math.radians(3))
    with pytest.raises(JSBSimTrimError, match="did not converge"):
        trimmed("jsbsim:c172x", cond)
    assert not trimmed("jsbsim:c172x", cond, strict=False).trim_result.converged


def test_weight_by_fuel_and_its_limits():
    s = trimmed("jsbsim:B747", JSBSimCondition(altitude=12192, mach=0.8,
                                               weight=560000 * 4.4482216152605))
    assert s.get("inertia/weight-lbs") == pytest.approx(560000, rel=1e-6)
    with pytest.raises(InputError, match="out of reach by fuel.*hold at most"):
        trimmed("jsbsim:B747", JSBSimCondition(altitude=12192, mach=0.8,
                                               weight=636636 * 4.4482216152605))


def test_condition_validation():
    with pytest.raises(InputError, match="airspeed or the Mach"):
        JSBSimCondition(altitude=1000)
    with pytest.raises(InputError, match="bank"):
        JSBSimCondition(altitude=1000, mach=0.5, bank=math.radians(85))


def test_opening_is_quiet(capfd):
    open_session("jsbsim:c172x")
    out, err = capfd.readouterr()
    assert out == "" and err == ""


def test_quiet_keeps_what_was_written(capfd):
    import os
    with quiet() as got:
        os.write(1, b"from C\n")
    assert got.text == "from C\n"
    assert capfd.readouterr().out == ""
