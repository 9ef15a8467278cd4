"""Derivatives recovered from JSBSim linearisations (flightdyn.jsbsim.derivatives).

Reference values are the constants of JSBSim's bundled B747.xml (jsbsim 1.3.3), in Cook's
normalisation (Cook, *Flight Dynamics Principles*, 2nd ed., Table 2.1): a JSBSim moment
term qbar S c Cmq (c/2V) q is (rho V S c^2 / 2) (Cmq / 2) q, so Cook's m_q is Cmq/2; the
concise m_q also holds the alpha-dot term (Cmadot/2), which a static linearisation folds in.
"""

import pytest

jsbsim = pytest.importorskip("jsbsim", reason="the jsbsim package is not installed "
                             "(pip install 'flightdyn[jsbsim]'); CI installs it")

from flightdyn.jsbsim.derivatives import derivatives_document, recovered_derivatives  # noqa: E402
from flightdyn.jsbsim.session import JSBSimCondition  # noqa: E402
from flightdyn.jsbsim.target import JSBSimOptions, load  # noqa: E402

FC = JSBSimCondition(altitude=40000 * 0.3048, mach=0.8)


@pytest.fixture(scope="module")
def b747_bare():
    return load("jsbsim:B747", JSBSimOptions(FC, bare_airframe=True))


def test_pitch_and_roll_damping_match_the_xml(b747_bare):
    _, nd = recovered_derivatives(b747_bare)
    # B747.xml: Cmq -21, Cmadot -4 (per c/2V); Clp -0.4 (per b/2V)
    assert nd.longitudinal.M_q == pytest.approx((-21.0 - 4.0) / 2, rel=1e-3)
    assert nd.lateral.L_p == pytest.approx(-0.4 / 2, rel=1e-3)


def test_aileron_power_matches_the_xml_table(b747_bare):
    _, nd = recovered_derivatives(b747_bare)
    # B747.xml Clda: per rad of fcs/left-aileron-pos-rad, table over Mach 0 -> 0.1, 2 -> 0.033
    clda = 0.1 + (0.033 - 0.1) * 0.8 / 2.0
    assert nd.lateral.L_xi == pytest.approx(clda, rel=1e-3)


def test_dimensional_and_normalised_forms_with_units(b747_bare):
    dim, nd = recovered_derivatives(b747_bare)
    ref = b747_bare.reference
    # <metrics> of B747.xml: wingarea 5648 ft^2, wingspan 211.5 ft, chord 27.31 ft
    assert ref["S"] == pytest.approx(5648 * 0.3048 ** 2, rel=1e-9)
    assert ref["b"] == pytest.approx(211.5 * 0.3048, rel=1e-9)
    assert ref["c"] == pytest.approx(27.31 * 0.3048, rel=1e-9)
    doc = derivatives_document(b747_bare)
    assert doc["dimensional"]["units"]["M_q"] == dim.units()["M_q"]
    assert doc["normalised"]["form"] == "normalised"
    assert doc["axes"] == "body" and any("concise" in n for n in doc["notes"])
    assert nd.longitudinal.M_w < 0  # statically stable
