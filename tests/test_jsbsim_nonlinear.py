"""flightdyn's 6-DOF on JSBSim's XML aerodynamics against JSBSim itself (issue 18,
"Nonlinear"): the loads at JSBSim's trim, the mass properties, the trim and a 10 s
elevator doublet of the bundled c172x, B747 and f16.

Every expected value comes from JSBSim (its properties at its own trim, its own doublet
run), never from flightdyn's output. The tolerances and the model differences behind them
are stated at the constants below and in docs/jsbsim-nonlinear.md.
"""

import math

import numpy as np
import pytest

from flightdyn.errors import InputError
from flightdyn.units import FT, KT, LBF, SLUG

jsbsim = pytest.importorskip("jsbsim", reason="the jsbsim package is not installed "
                             "(pip install 'flightdyn[jsbsim]'); CI installs it")

from flightdyn.jsbsim.aero_tables import read_airframe  # noqa: E402
from flightdyn.jsbsim.engine_tables import PoweredTableAero  # noqa: E402
from flightdyn.jsbsim.paths import locate  # noqa: E402
from flightdyn.jsbsim.session import JSBSimCondition, open_session  # noqa: E402
from flightdyn.jsbsim.table_aircraft import operating_point, table_aircraft  # noqa: E402
from flightdyn.jsbsim.table_check import compare_doublet  # noqa: E402
from flightdyn.jsbsim.table_model import TableAero  # noqa: E402

#: The stated conditions: straight and level, gear up (cruise configuration), JSBSim's
#: full trim through flightdyn.jsbsim.session.
CONDITIONS = {
    "c172x": JSBSimCondition(altitude=4000.0 * FT, airspeed=90.0 * KT),
    "B747": JSBSimCondition(altitude=40000.0 * FT, mach=0.8),
    "f16": JSBSimCondition(altitude=10000.0 * FT, mach=0.6),
}

#: Trim tolerances. flightdyn's Earth is flat and does not rotate; JSBSim's rotates
#: (WGS84): at JSBSim's trim state flightdyn's model has a residual w' of about 0.034 m/s^2
#: (2 Omega V, Coriolis) and u' up to 0.003 m/s^2, i.e. 0.35 % of g in the lift, so alpha
#: may differ by up to ~0.0005 rad and the elevator that balances it by as much again;
#: the thrust (turbine tables, or the c172x's thrust per throttle from JSBSim's trim) and
#: the engine moments are JSBSim's at its trim, so the throttle differs only by the drag
#: change of that alpha difference (< 1 %).
ALPHA_TOL = 1.0e-3  # rad
ELEVATOR_TOL = 1.0e-3  # rad
THROTTLE_REL_TOL = 0.01

#: Doublet tolerances: max |flightdyn - JSBSim| of the change from trim over 10 s, as a
#: fraction of JSBSim's peak change (alpha, q, theta), for V the larger of that and
#: V_TOL. Model differences: the flat non-rotating Earth (above: 0.003 m/s^2 along the path
#: is 0.03 m/s in 10 s, more than 5 % of the B747's 0.12 m/s speed change); the c172x's
#: thrust per throttle constant where JSBSim's propeller thrust changes with airspeed (5 %
#: during the doublet); steady turbine thrust where JSBSim's spools lag; the f16's leading-edge flap held at its
#: trim value where JSBSim's FCS schedules it with alpha; JSBSim's alpha' and cl-squared
#: taken from the previous step; its Adams-Bashforth integration at 1/120 s against
#: flightdyn's RK4 at 1/40 s.
RESPONSE_REL_TOL = 0.05
V_TOL = 0.05  # m/s


def _trimmed_fdm(name: str):
    """A JSBSim FDM of the bundled aircraft, trimmed by JSBSim at CONDITIONS[name] with
    the gear up."""
    s = open_session(f"jsbsim:{name}")
    s.set_condition(CONDITIONS[name])
    s.set("gear/gear-cmd-norm", 0.0)
    s.run_ic()
    s.trim()
    return s.fdm


@pytest.fixture(scope="module")
def comparisons():
    """compare_doublet of each aircraft, run once for the trim and doublet tests."""
    return {n: compare_doublet(_trimmed_fdm(n), read_airframe(locate(f"jsbsim:{n}").xml))
            for n in CONDITIONS}


@pytest.mark.parametrize("name", sorted(CONDITIONS))
def test_aero_loads_equal_jsbsims_at_its_trim(name):
    fdm = _trimmed_fdm(name)
    airframe = read_airframe(locate(f"jsbsim:{name}").xml)
    model = table_aircraft(airframe, operating_point(fdm, airframe))
    x, u = model.reference["x"], model.reference["controls"]
    aero = getattr(model.aero, "aero", model.aero)  # without the turbines' thrust
    a = aero.loads(x, u, model.density(model.reference["altitude"]))
    F = [fdm[f"forces/fb{k}-aero-lbs"] * LBF for k in "xyz"]
    M = [fdm[f"moments/{k}-aero-lbsft"] * LBF * FT for k in "lmn"]
    scale_F = float(np.linalg.norm(F))
    scale_M = scale_F * airframe.metrics.c
    # the same functions of the same state: agreement to JSBSim's unit-conversion digits
    assert np.allclose(a.force, F, rtol=0, atol=2e-6 * scale_F)
    assert np.allclose(a.moment, M, rtol=0, atol=2e-6 * scale_M)
    # the lift coefficient of the axis sums, squared, is JSBSim's aero/cl-squared
    rho = model.density(model.reference["altitude"])
    CL = aero.coefficients(x, u, rho)["LIFT"]
    assert CL ** 2 == pytest.approx(fdm["aero/cl-squared"], rel=1e-5)


@pytest.mark.parametrize("name", sorted(CONDITIONS))
def test_mass_balance_read_from_the_file_equals_jsbsims(name):
    fdm = _trimmed_fdm(name)
    m = read_airframe(locate(f"jsbsim:{name}").xml).mass
    assert m.mass == pytest.approx(fdm["inertia/mass-slugs"] * SLUG, rel=1e-6)
    for k, axis in enumerate("xyz"):
        assert m.cg[k] == pytest.approx(fdm[f"inertia/cg-{axis}-in"] * FT / 12, abs=1e-6)
    J = np.array(m.inertia) / (SLUG * FT * FT)
    # JSBSim reports the products negated in the structural frame (see aero_tables)
    assert J[0, 0] == pytest.approx(fdm["inertia/ixx-slugs_ft2"], rel=1e-6)
    assert J[1, 1] == pytest.approx(fdm["inertia/iyy-slugs_ft2"], rel=1e-6)
    assert J[2, 2] == pytest.approx(fdm["inertia/izz-slugs_ft2"], rel=1e-6)
    scale = J[0, 0]
    assert J[0, 2] == pytest.approx(fdm["inertia/ixz-slugs_ft2"], abs=1e-6 * scale)
    assert -J[0, 1] == pytest.approx(fdm["inertia/ixy-slugs_ft2"], abs=1e-6 * scale)
    assert -J[1, 2] == pytest.approx(fdm["inertia/iyz-slugs_ft2"], abs=1e-6 * scale)


@pytest.mark.parametrize("name", sorted(CONDITIONS))
def test_trim_against_jsbsim(comparisons, name):
    c = comparisons[name]
    (a_fd, a_js), (e_fd, e_js), (t_fd, t_js) = (c.trim[k] for k in
                                                ("alpha", "elevator", "throttle"))
    assert abs(a_fd - a_js) < ALPHA_TOL
    assert abs(e_fd - e_js) < ELEVATOR_TOL
    assert abs(t_fd - t_js) < THROTTLE_REL_TOL * t_js


@pytest.mark.parametrize("name", sorted(CONDITIONS))
def test_elevator_doublet_against_jsbsim(comparisons, name):
    c = comparisons[name]
    assert c.t[-1] == pytest.approx(10.0)
    assert c.elevator_range[1] - c.elevator_range[0] > math.radians(1.0)  # it was flown
    for k in ("alpha", "q", "theta"):
        assert c.peak[k] > 0.01  # the doublet moved it (rad, rad/s)
        assert c.max_difference[k] < RESPONSE_REL_TOL * c.peak[k], k
    assert c.max_difference["V"] < max(RESPONSE_REL_TOL * c.peak["V"], V_TOL)
    assert c.to_dict()["units"]["q"] == "rad/s"


def test_batch_evaluation_equals_one_state_at_a_time():
    fdm = _trimmed_fdm("f16")
    airframe = read_airframe(locate("jsbsim:f16").xml)
    model = table_aircraft(airframe, operating_point(fdm, airframe))
    x0, u0 = model.reference["x"], model.reference["controls"]
    X = np.stack([x0, x0 * [1.1, 1, 1.5, 1, 1, 1, 1, 1, 1, 1, 1, 1.2], x0], axis=1)
    X[4, 2] = 0.2  # a pitch rate
    U = np.stack([u0, u0 + [0.05, 0.01, -0.02, 0], u0], axis=1)
    rho = model.density(-X[-1])
    batch = model.aero.loads(X, U, rho)
    for k in range(3):
        one = model.aero.loads(X[:, k], U[:, k], float(rho[k]))
        assert np.allclose(batch.force[:, k], one.force, rtol=1e-12, atol=1e-9)
        assert np.allclose(batch.moment[:, k], one.moment, rtol=1e-12, atol=1e-9)


def test_a_property_nobody_sets_is_named_with_file_and_line():
    airframe = read_airframe(locate("jsbsim:B747").xml)
    with pytest.raises(InputError, match="fcs/flap-pos-deg.*gear/gear-pos-norm") as err:
        TableAero(airframe, airframe.mass.cg, held={})
    assert err.value.file.endswith("B747.xml") and err.value.line > 0


@pytest.mark.parametrize("name", ["B747", "f16"])
def test_turbine_thrust_tables_give_jsbsims_thrust_at_its_trim(name):
    fdm = _trimmed_fdm(name)
    airframe = read_airframe(locate(f"jsbsim:{name}").xml)
    model = table_aircraft(airframe, operating_point(fdm, airframe))
    assert isinstance(model.aero, PoweredTableAero)
    x, u = model.reference["x"], model.reference["controls"]
    F, _ = model.aero.thrust(x, u[3])
    n = len(airframe.thrusters)
    want = sum(fdm[f"propulsion/engine[{i}]/thrust-lbs"] for i in range(n)) * LBF
    # Mach from flightdyn's ISA speed of sound (tabulated within 3e-6) against JSBSim's
    assert float(np.linalg.norm(F)) == pytest.approx(want, rel=1e-5)
    # and the thrust changes with Mach as JSBSim's MilThrust table says: not a constant
    x2 = x.copy()
    x2[:3] *= 1.1
    F2, _ = model.aero.thrust(x2, u[3])
    assert abs(float(np.linalg.norm(F2)) / float(np.linalg.norm(F)) - 1.0) > 1e-3
