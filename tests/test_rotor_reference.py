"""The rotor table of the Validation page (tests/rotor_reference.py) says what the tests find:
every value it marks outside its tolerance is one of the tests' strict xfails, every xfail
point is marked outside, and every case of tests/data/rotor_cases.json is on it."""

import rotor_reference as rr


def test_every_case_is_on_the_page_with_its_source():
    table = rr.agreement_table()
    for cid in rr.CASES:
        assert f"| {cid} |" in table and f"- {cid} (" in table
        assert rr.rows(cid), cid


def test_the_verdicts_are_the_tests_outcomes():
    rows = [r for cid in rr.CASES for r in rr.rows(cid)]
    misses = [r for r in rows if r.verdict.split()[0] == "no"]
    assert all("known miss" in r.verdict for r in misses)
    # the strict xfails of test_rotor_momentum.py and test_rotor_bemt.py
    n_cg = len(rr.CG_KNOWN_MISS)
    n_kh = len(rr.KH_KNOWN_MISS)
    fm = rr.CASES["HOVER-HARRINGTON-R1-FM"]["inputs"]["CT_over_sigma"]
    n_harrington = sum(a > rr.HARRINGTON_MISS_ABOVE for a in fm)
    assert len(misses) == n_cg + n_kh + n_harrington == 12
    assert sum(r.verdict == "yes" for r in rows) > 100


def test_a_value_outside_its_tolerance_is_marked():
    """The verdict is computed, not assumed: the same value against a published one 20 % off
    is outside rel 0.15 and inside rel 0.35."""
    assert rr._verdict(1.2, 1.0, ("rel", 0.15, ""))[1] == "no"
    assert rr._verdict(1.2, 1.0, ("rel", 0.35, "")) == ("rel 0.35", "yes")
    assert rr._verdict(1.0, 1.0, "not checked") == ("-", "not checked")
