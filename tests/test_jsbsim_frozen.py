"""The JSBSim results are read-only all the way down (house rule: no mutable dict inside a
shared or cached object): the tables read from the XML, JSBSim's trim and the
linearisation a TARGET caches."""

import pytest

pytest.importorskip("jsbsim", reason="the jsbsim package is not installed "
                    "(pip install 'flightdyn[jsbsim]'); CI installs it")

from flightdyn.jsbsim import locate  # noqa: E402
from flightdyn.jsbsim.aero_tables import read_airframe  # noqa: E402
from flightdyn.jsbsim.session import JSBSimCondition  # noqa: E402
from flightdyn.jsbsim.target import JSBSimOptions  # noqa: E402
from flightdyn.targets import load_target  # noqa: E402
from flightdyn.units import FT  # noqa: E402


def _refuses(mapping, key):
    with pytest.raises(TypeError, match="read-only"):
        mapping[key] = 0.0


def test_the_xml_tables_are_read_only():
    aero = read_airframe(locate("jsbsim:c172x").xml).aero
    name = next(iter(aero.functions))
    _refuses(aero.functions, name)
    _refuses(aero.axes, "LIFT")


def test_trim_and_linearisation_are_read_only():
    opts = JSBSimOptions(JSBSimCondition(altitude=5000 * FT, airspeed=50.0))
    lin = load_target("jsbsim:c172x", jsbsim=opts).linearization
    for mapping in (lin.coupling, lin.input_gains, lin.reference, lin.trim.residual):
        _refuses(mapping, next(iter(mapping)))
    assert lin.to_dict()["coupling"] == dict(lin.coupling)
