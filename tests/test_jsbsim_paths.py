"""Locating JSBSim aircraft (flightdyn.jsbsim.paths): the jsbsim: prefix, folders, files."""

import pytest

from flightdyn.errors import InputError

jsbsim = pytest.importorskip("jsbsim", reason="the jsbsim package is not installed "
                             "(pip install 'flightdyn[jsbsim]'); CI installs it")

from flightdyn.jsbsim import is_jsbsim_target, locate  # noqa: E402
from flightdyn.jsbsim.paths import bundled_names  # noqa: E402


def test_bundled_name_is_case_insensitive_and_labelled():
    ac = locate("jsbsim:b747")
    assert ac.name == "B747" and ac.bundled and ac.xml.is_file()
    assert ac.label == "jsbsim:B747"
    assert (ac.root / "engine").is_dir()


def test_folder_and_file_give_the_same_aircraft():
    ac = locate("jsbsim:c172x")
    assert locate(str(ac.xml.parent)).xml == ac.xml
    assert locate(str(ac.xml)).xml == ac.xml
    assert locate(str(ac.xml)).root == ac.root


def test_recognition():
    ac = locate("jsbsim:f16")
    assert is_jsbsim_target("jsbsim:anything")
    assert is_jsbsim_target(str(ac.xml)) and is_jsbsim_target(str(ac.xml.parent))
    assert not is_jsbsim_target("b747-fc5")


def test_unknown_name_lists_the_bundled_ones():
    with pytest.raises(InputError, match="bundled: .*B747"):
        locate("jsbsim:no-such-plane")
    assert {"B747", "c172x", "f16"} <= set(bundled_names())


def test_missing_path_says_what_a_folder_must_hold(tmp_path):
    with pytest.raises(InputError, match="FOLDER_NAME.xml"):
        locate(str(tmp_path / "nothing"))
