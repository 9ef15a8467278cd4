"""JSBSim XML functions and aircraft sections (flightdyn.jsbsim.xml_functions, aero_tables):
the interpreter on hand-made XML, checked against hand-worked values; refusals located."""

import math

import numpy as np
import pytest

from flightdyn.errors import InputError
from flightdyn.jsbsim.aero_tables import read_airframe, structural_to_body
from flightdyn.jsbsim.xml_functions import evaluate_all, parse_xml, read_function
from flightdyn.units import FT, LBM, SLUG


def _function(tmp_path, body: str):
    p = tmp_path / "f.xml"
    p.write_text(f'<?xml version="1.0"?>\n<function name="test/f">\n{body}\n</function>\n')
    return read_function(parse_xml(p))


def _env(values):
    return evaluate_all({}, lambda name: values[name])


def test_operations_by_hand(tmp_path):
    f = _function(tmp_path, """
      <sum>
        <product><property>a</property><value>3</value></product>
        <difference><value>10</value><property>b</property><value>1</value></difference>
        <quotient><value>1</value><property>a</property></quotient>
        <pow><property>a</property><value>2</value></pow>
        <abs><property>-b</property></abs>
      </sum>""")
    # a = 2, b = 4: 6 + (10 - 4 - 1) + 0.5 + 4 + |-4| = 19.5
    assert f.evaluate(_env({"a": 2.0, "b": 4.0})) == pytest.approx(19.5, abs=1e-12)
    assert f.properties() == {"a", "b"}


def test_one_dimensional_table_interpolates_and_clamps(tmp_path):
    f = _function(tmp_path, """
      <table><independentVar>x</independentVar>
        <tableData> -1 10
                     0 20
                     2 40 </tableData></table>""")
    cases = {-5.0: 10.0, -1.0: 10.0, -0.5: 15.0, 1.0: 30.0, 2.0: 40.0, 9.0: 40.0}
    for x, want in cases.items():
        assert f.evaluate(_env({"x": x})) == pytest.approx(want, abs=1e-12)
    xs = np.array(list(cases))
    got = f.evaluate(_env({"x": xs}))
    assert np.allclose(got, list(cases.values()), atol=1e-12)


TABLE_2D = """
      <table>
        <independentVar lookup="column">c</independentVar>
        <independentVar lookup="row">r</independentVar>
        <tableData>
              0    10
          0   1     2
          1   3     5
        </tableData>
      </table>"""


def test_two_dimensional_table_row_column_lookup(tmp_path):
    f = _function(tmp_path, TABLE_2D)
    # bilinear at r = 0.5, c = 5: corners 1, 2, 3, 5 -> (1+2+3+5)/4 = 2.75
    assert f.evaluate(_env({"r": 0.5, "c": 5.0})) == pytest.approx(2.75, abs=1e-12)
    # clamped: r below 0 -> row 0; c above 10 -> column 10
    assert f.evaluate(_env({"r": -3.0, "c": 50.0})) == pytest.approx(2.0, abs=1e-12)
    arr = f.evaluate(_env({"r": np.array([0.5, -3.0, 1.0]), "c": np.array([5.0, 50.0, 0.0])}))
    assert np.allclose(arr, [2.75, 2.0, 3.0], atol=1e-12)


def test_three_dimensional_table(tmp_path):
    f = _function(tmp_path, """
      <table>
        <independentVar lookup="row">r</independentVar>
        <independentVar lookup="column">c</independentVar>
        <independentVar lookup="table">t</independentVar>
        <tableData breakPoint="0">
              0   1
          0   0   0
          1   0   0
        </tableData>
        <tableData breakPoint="2">
              0   1
          0   4   4
          1   8   8
        </tableData>
      </table>""")
    # t = 1 halfway between the planes; in plane 2 at r = 0.5: 6 -> 3
    assert f.evaluate(_env({"r": 0.5, "c": 0.3, "t": 1.0})) == pytest.approx(3.0, abs=1e-12)
    assert f.evaluate(_env({"r": 0.5, "c": 0.3, "t": 7.0})) == pytest.approx(6.0, abs=1e-12)
    got = f.evaluate(_env({"r": np.array([0.5]), "c": np.array([0.3]), "t": np.array([1.0])}))
    assert np.allclose(got, [3.0], atol=1e-12)


def test_named_functions_refer_to_each_other_and_cycles_are_refused(tmp_path):
    g = _function(tmp_path, "<product><property>x</property><value>2</value></product>")
    g = type(g)("test/g", g.node, g.file, g.line)
    f = _function(tmp_path, "<sum><property>test/g</property><value>1</value></sum>")
    env = evaluate_all({"test/g": g, "test/f": f}, lambda name: {"x": 3.0}[name])
    assert env("test/f") == pytest.approx(7.0, abs=1e-12)
    loop = _function(tmp_path, "<property>test/f</property>")
    with pytest.raises(InputError, match="depends on itself"):
        evaluate_all({"test/f": loop}, lambda name: 0.0)("test/f")


def test_unsupported_element_is_named_with_file_and_line(tmp_path):
    with pytest.raises(InputError) as err:
        _function(tmp_path, "<sum>\n<value>1</value>\n<integral>2</integral>\n</sum>")
    e = err.value
    assert e.line == 5 and e.file.endswith("f.xml")
    assert "<integral> is not supported" in str(e) and "product" in str(e)


def test_bad_table_data_is_located(tmp_path):
    with pytest.raises(InputError, match="strictly increasing"):
        _function(tmp_path, "<table><independentVar>x</independentVar>"
                            "<tableData>1 2\n0 3</tableData></table>")
    with pytest.raises(InputError, match="row 1 has 1 values for 2 columns"):
        _function(tmp_path, "<table><independentVar>x</independentVar><independentVar>y"
                            "</independentVar><tableData>0 1\n0 5\n1 2 3</tableData></table>")


def test_external_entities_are_not_read(tmp_path):
    p = tmp_path / "e.xml"
    p.write_text('<?xml version="1.0"?>\n<!DOCTYPE f [<!ENTITY x SYSTEM "file:///etc/passwd">]>'
                 '\n<function><value>&x;</value></function>\n')
    with pytest.raises(InputError):
        read_function(parse_xml(p))


AIRCRAFT = """<?xml version="1.0"?>
<fdm_config name="box">
  <metrics>
    <wingarea unit="M2"> 10 </wingarea>
    <wingspan unit="FT"> 20 </wingspan>
    <chord> 2 </chord>
    <location name="AERORP" unit="IN"> <x> 12 </x> <y> 0 </y> <z> 0 </z> </location>
  </metrics>
  <mass_balance negated_crossproduct_inertia="true">
    <ixx unit="KG*M2"> 100 </ixx> <iyy unit="KG*M2"> 200 </iyy> <izz unit="KG*M2"> 300 </izz>
    <ixz unit="KG*M2"> -5 </ixz>
    <emptywt unit="KG"> 900 </emptywt>
    <location name="CG" unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
    <pointmass name="p"> <weight unit="KG"> 100 </weight>
      <location unit="M"> <x> 1 </x> <y> 0 </y> <z> 0 </z> </location> </pointmass>
  </mass_balance>
  <propulsion>
    <engine file="e"><thruster file="t">
      <location unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
      <orient unit="DEG"> <pitch> 2 </pitch> </orient></thruster></engine>
  </propulsion>
  <aerodynamics>
    <alphalimits unit="RAD"><min>-0.1</min><max>0.3</max></alphalimits>
    <axis name="LIFT"><function name="aero/coefficient/CL">
      <product><property>aero/qbar-psf</property><value>1</value></product></function></axis>
    <axis name="PITCH"/>
  </aerodynamics>
</fdm_config>
"""


def test_airframe_units_mass_and_inertia_by_hand(tmp_path):
    p = tmp_path / "box.xml"
    p.write_text(AIRCRAFT)
    a = read_airframe(p)
    assert a.metrics.S == pytest.approx(10.0) and a.metrics.b == pytest.approx(20 * FT)
    assert a.metrics.c == pytest.approx(2 * FT)  # JSBSim's default unit of <chord> is FT
    assert a.metrics.aero_rp[0] == pytest.approx(FT)  # 12 in
    assert a.mass.mass == pytest.approx(1000.0)
    # cg 0.1 m aft (structural x); the point mass 0.9 m aft of it, the empty mass 0.1 m
    # forward: Iyy = 200 + 900 * 0.1^2 + 100 * 0.9^2 = 290; Ixz of the negated-product file
    # enters the tensor as J13 = -5
    J = np.array(a.mass.inertia)
    assert a.mass.cg[0] == pytest.approx(0.1)
    assert J[1, 1] == pytest.approx(290.0) and J[2, 2] == pytest.approx(390.0)
    assert J[0, 0] == pytest.approx(100.0) and J[0, 2] == pytest.approx(-5.0)
    assert a.thrusters[0].pitch == pytest.approx(math.radians(2))
    assert a.aero.force_axes == "LIFT_DRAG" and a.aero.ignored == (("alphalimits", 23),)
    assert set(a.aero.functions) == {"aero/coefficient/CL"}


def test_structural_to_body_flips_x_and_z():
    r = structural_to_body([10.0, 2.0, 3.0], [4.0, 1.0, 1.0])
    assert np.allclose(r, [-6.0, 1.0, -2.0])


def test_unit_factors_are_the_exact_definitions():
    # 1 lb = 0.45359237 kg and 1 ft = 0.3048 m exactly; a slug is 1 lbf s^2/ft
    assert LBM == 0.45359237 and FT == 0.3048
    assert SLUG == pytest.approx(14.593902937, rel=1e-9)


def test_mixed_axis_systems_are_refused(tmp_path):
    p = tmp_path / "mix.xml"
    p.write_text(AIRCRAFT.replace('<axis name="PITCH"/>', '<axis name="X"/>'))
    with pytest.raises(InputError, match="mix JSBSim's axis systems"):
        read_airframe(p)


def test_three_dimensional_table_with_its_own_grid_in_each_plane(tmp_path):
    f = _function(tmp_path, """
      <table>
        <independentVar lookup="row">r</independentVar>
        <independentVar lookup="column">c</independentVar>
        <independentVar lookup="table">t</independentVar>
        <tableData breakPoint="0">
              0   1
          0   0   0
          1   0   0
        </tableData>
        <tableData breakPoint="10">
              0   2
          0   2   2
          4   6   6
        </tableData>
      </table>""")
    # plane t = 10 at r = 1: 2 + (6 - 2) / 4 = 3; t = 5 halfway to it: 1.5
    assert f.evaluate(_env({"r": 1.0, "c": 0.5, "t": 5.0})) == pytest.approx(1.5, abs=1e-12)
    got = f.evaluate(_env({"r": np.array([1.0, 1.0]), "c": np.array([0.5, 9.0]),
                           "t": np.array([5.0, 20.0])}))
    assert np.allclose(got, [1.5, 3.0], atol=1e-12)


def test_declared_properties_are_held_at_their_value(tmp_path):
    p = tmp_path / "decl.xml"
    p.write_text(AIRCRAFT.replace("<aerodynamics>", '<aerodynamics>\n<property value="0.25">'
                                  'aero/my-flag</property>'))
    a = read_airframe(p)
    assert a.aero.declared == {"aero/my-flag": 0.25}
