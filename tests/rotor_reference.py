"""flightdyn's values for the rotor cases of tests/data/rotor_cases.json, and their agreement.

``values(case_id)`` computes, for each key of the case's ``expected``, flightdyn's value with
the calls the tests make (tests/test_rotor_momentum.py, test_rotor_bemt.py,
test_rotor_forward.py use it, so the tests and the Validation page compute the same thing).
``rows(case_id)`` pairs each published value with flightdyn's, the tolerance its test applies
and whether it is within; ``agreement_table()`` is the rotor table of the generated
Validation page (tools/docs_validation.py).

The formulas are flightdyn's (their docstrings cite the sources); the published values and
tolerances are the case file's.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from dataclasses import dataclass, replace
from functools import cache
from pathlib import Path
from typing import Any

import numpy as np

from flightdyn.rotorcraft import bemt as B
from flightdyn.rotorcraft import forward as F
from flightdyn.rotorcraft import momentum as mt
from flightdyn.rotorcraft.io import load
from flightdyn.units import FT, LBF, SLUG

CASES: dict[str, dict] = {c["id"]: c for c in json.loads(
    (Path(__file__).parent / "data" / "rotor_cases.json").read_text())["cases"]}

#: Castles & Gray descent points (descent / v_h) the windmill-brake branch misses (strict
#: xfails of test_VRS02_castles_gray_descent).
CG_KNOWN_MISS = frozenset({2.17, 2.01})
#: Knight & Hefner points (blades, theta [deg]) BEMT misses (strict xfails).
KH_KNOWN_MISS = frozenset({(4, 4.0), (4, 5.0)})
#: Harrington: FM points above this CT/sigma are strict xfails (FM under-predicted).
HARRINGTON_MISS_ABOVE = 0.03
#: The zero-thrust torque tolerance test_harrington_zero_thrust_torque_is_the_measured_one uses.
HARRINGTON_CQ0_REL = 2e-3


# ------------------------------------------------------------------ flightdyn's values

def _mt01(c: dict) -> dict:
    i = c["inputs"]
    T = i["T_lbf"] * LBF
    rho = i["rho_slug_ft3"] * SLUG / FT ** 3
    A = math.pi * (i["R_ft"] * FT) ** 2
    return {"v_h_fps": mt.hover_induced_velocity(T, rho, A) / FT,
            "P_ideal_hp": mt.ideal_hover_power(T, rho, A) / (550 * FT * LBF)}


def _mt02(c: dict) -> dict:
    return {"vi_over_vh": mt.axial_inflow_ratio(np.array(c["inputs"]["Vc_over_vh"]),
                                                model="momentum")}


def _mt03(c: dict) -> dict:
    CT = c["inputs"]["CT"]
    return {"lambda_h": mt.hover_inflow(CT), "CP_ideal": mt.ideal_power_coefficient(CT)}


def _vrs01(c: dict) -> dict:
    return {"vi_over_vh": mt.leishman_vrs_fit(np.array(c["inputs"]["Vc_over_vh"]),
                                              c["inputs"]["kappa"])}


def castles_gray_descent(descent_over_vh: float) -> float:
    """flightdyn's induced velocity ratio in descent for VRS-02 (Leishman fit, kappa 1.15)."""
    return float(mt.axial_inflow_ratio(-descent_over_vh, model="leishman", kappa=1.15))


def _vrs02(c: dict) -> dict:
    return {"vi_over_vh_from_thrust": np.array(
        [castles_gray_descent(float(d)) for d in c["inputs"]["descent_over_vh"]])}


def _ge01(c: dict) -> dict:
    return {"T_ratio": mt.ground_effect_thrust_ratio(np.array(c["inputs"]["z_over_R"]))}


def _ge02(c: dict) -> dict:
    hD = np.array(c["inputs"]["h_over_D"])
    return {"vi_IGE_over_vi_OGE": mt.induced_velocity_ratio_ige(2 * hD, model="table")}


def _bet01(c: dict) -> dict:
    i = c["inputs"]
    CT, lam = B.ct_uniform(i["sigma"], i["a"], math.radians(i["theta0_deg"]),
                           math.radians(i["theta_tw_deg"]))
    CP = B.cp_uniform(CT, lam, i["sigma"], i["cd0"], i["kappa"])
    return {"CT": CT, "lambda_": lam, "CP": CP, "FM": CT ** 1.5 / math.sqrt(2) / CP}


def _bet02(c: dict) -> dict:
    i = c["inputs"]
    CT, lam = B.ct_ideal_twist(i["sigma"], i["a"], math.radians(i["theta_tip_deg"]))
    return {"CT": CT, "lambda_": lam}


@cache
def knight_hefner(nb: int) -> dict[float, tuple[float, float]]:
    """BEMT (n = 400) of the catalogue's kh-<nb> rotor at the case's collectives:
    theta [deg] -> (CT, CQ)."""
    i = CASES[f"HOVER-KH-{nb}blade"]["inputs"]
    sol = B.bemt(load(f"kh-{nb}"), np.radians(i["theta_deg"]), n=400)
    return {float(t): (float(ct), float(cq)) for t, ct, cq in zip(i["theta_deg"], sol.CT, sol.CP)}


def _kh(c: dict) -> dict:
    got = knight_hefner(c["inputs"]["blades"])
    ct, cq = (np.array([got[float(t)][k] for t in c["inputs"]["theta_deg"]]) for k in (0, 1))
    with np.errstate(divide="ignore", invalid="ignore"):
        fm = np.where(cq > 0, np.abs(ct) ** 1.5 / math.sqrt(2) / cq, np.nan)
    return {"CT": ct, "CQ": cq, "FM_derived": fm}


@cache
def caradonna_tung_thrust() -> tuple[float, ...]:
    """BEMT (n = 200) CT of the caradonna-tung rotor at each point of HOVER-CT-integrated."""
    rot = load("caradonna-tung")
    return tuple(float(B.bemt(replace(rot, omega=p["rpm"] * math.pi / 30),
                              [math.radians(p["theta_deg"])], n=200).CT[0])
                 for p in CASES["HOVER-CT-integrated"]["inputs"]["points"])


def _ct_integrated(c: dict) -> dict:
    return {"CT": np.array(caradonna_tung_thrust())}


def _ct_spanwise(c: dict) -> dict:
    sol = B.bemt(load("caradonna-tung"), [math.radians(8)], n=400)
    return {"cl": np.interp(c["inputs"]["r_over_R"], sol.r, sol.cl[0])}


def _castles_gray_hover(c: dict) -> dict:
    i = c["inputs"]
    rot = load("castles-gray")
    rot = replace(rot, omega=i["rpm"] * math.pi / 30,
                  airfoil=replace(rot.airfoil, lift_slope=i["lift_slope"]))
    sol = B.bemt(rot, np.r_[0.0, np.radians(i["theta75_deg"])], n=200)
    return {"CT": sol.CT[1:], "dCQ": sol.CP[1:] - sol.CP[0]}


@cache
def _harrington_values() -> tuple[tuple[float, ...], float]:
    c = CASES["HOVER-HARRINGTON-R1-FM"]
    rot = load("harrington-1")
    sol = B.bemt(rot, np.radians(np.linspace(0.0, 16.0, 161)), n=200)
    cts = np.array(c["inputs"]["CT_over_sigma"]) * rot.solidity
    fm = tuple(float(f) for f in np.interp(cts, sol.CT, sol.FM))
    zero = B.bemt(rot, [0.0], n=400)
    return fm, float(zero.CQ[0])


def _harrington(c: dict) -> dict:
    fm, cq0 = _harrington_values()
    return {"FM_single": np.array(fm), "CQ0_single_rotor": cq0}


def _ff03(c: dict) -> dict:
    i = c["inputs"]
    return {"lambda_": F.glauert_inflow(i["CT"], np.array(i["mu"]),
                                        np.radians(i["alpha_TPP_deg"]))}


def _ff04(c: dict) -> dict:
    i = c["inputs"]
    b = F.flapping_closed_form(np.array(i["mu"]), i["lambda_down"],
                               math.radians(i["theta0_root_deg"]),
                               math.radians(i["theta_tw_deg"]), i["lock_number"])
    return dict(zip(("beta0_deg", "beta1c_deg", "beta1s_deg"), (np.degrees(x) for x in b)))


def _compute(cid: str) -> Callable[[dict], dict] | None:
    table = {"MT-01": _mt01, "MT-02": _mt02, "MT-03": _mt03, "VRS-01": _vrs01,
             "VRS-02": _vrs02, "GE-01": _ge01, "GE-02": _ge02, "BET-01": _bet01,
             "BET-02": _bet02, "HOVER-KH": _kh, "HOVER-CT-integrated": _ct_integrated,
             "HOVER-CT-spanwise": _ct_spanwise, "HOVER-CG": _castles_gray_hover,
             "HOVER-HARRINGTON": _harrington, "FF-03": _ff03, "FF-04": _ff04}
    return next((f for k, f in table.items() if cid.startswith(k)), None)


def values(cid: str) -> dict[str, Any]:
    """flightdyn's values for the case's ``expected`` keys it computes (a float or an array
    shaped as the expected list); keys flightdyn does not compute are absent."""
    f = _compute(cid)
    return f(CASES[cid]) if f else {}


# ------------------------------------------------------------------ agreement

@dataclass(frozen=True)
class Row:
    """One published value against flightdyn's: ``verdict`` is "yes", "no", "no (known miss:
    strict xfail)" or "not checked" (the test does not compare it)."""

    case: str
    quantity: str
    at: str
    published: float
    computed: float
    tolerance: str
    verdict: str


#: What the test checks, in words, where it is not a comparison of each expected value.
IN_WORDS = {
    "VRS-03-johnson-2005-params": (
        "model parameters of Johnson's 2005 vortex-ring model, no oracle values; flightdyn does "
        "not implement that model (flightdyn.rotorcraft.momentum), so nothing is compared"),
    "HOVER-CT-integrated": (
        "every blade-element method over-predicts this rotor: the test asks 1.0 < CT_bemt / "
        "CT_measured < 1.45 at each point, and the ratios CT(12 deg)/CT(8 deg) and "
        "CT(8 deg)/CT(5 deg) at 1250 rpm within 15 % of the measured ratios"),
    "HOVER-HARRINGTON-R1-FM": (
        "FM of the single rotor within abs 0.03 at each CT/sigma (from CT/sigma 0.035 on a "
        "strict xfail: BEMT under-predicts FM), and the zero-thrust torque CQ0 within rel 2e-3; "
        "the coaxial FM and the maximum CT are not compared (flightdyn models no coaxial rotor "
        "and no stall boundary)"),
    "HOVER-KH-2blade": "FM_derived is not compared (it follows from CT and CQ)",
}
IN_WORDS["HOVER-KH-3blade"] = IN_WORDS["HOVER-KH-4blade"] = IN_WORDS["HOVER-KH-2blade"]


def _labels(c: dict, n: int) -> list[str]:
    for k, v in c["inputs"].items():
        if isinstance(v, list) and len(v) == n and k != "run":
            if v and isinstance(v[0], dict):
                return [", ".join(f"{a} {b}" for a, b in list(p.items())[:2]) for p in v]
            return [f"{k} {x}" for x in v]
    return [f"point {j + 1}" for j in range(n)]


def _within(got: float, want: float, kind: str, tol: float) -> bool:
    err = abs(got - want)
    return bool(err <= tol * abs(want) if kind == "rel" else err <= tol)


def _rule(cid: str, key: str, j: int, c: dict) -> tuple[str, float, str] | str:
    """The test's tolerance for expected[key][j]: (kind, value, note) or the reason it is not
    checked."""
    tol, i = c.get("tolerance") or {}, c["inputs"]
    if cid.startswith("VRS-02"):
        d = float(i["descent_over_vh"][j])
        return ("rel", 0.15 if d <= 1.5 else 0.35, "miss" if d in CG_KNOWN_MISS else "")
    if cid.startswith("HOVER-KH"):
        th = float(i["theta_deg"][j])
        miss = "miss" if (i["blades"], th) in KH_KNOWN_MISS else ""
        if key == "CT":
            return ("rel", tol["rel_CT"], miss) if th >= 6 else ("abs", 2e-4, miss)
        if key == "CQ" and th >= 6:
            return ("rel", tol["rel_CQ"], miss)
        return "not checked"
    if cid.startswith("HOVER-CG"):
        if not 6 <= i["theta75_deg"][j] <= 11:
            return "not checked"
        return ("rel", tol[f"rel_{key}"], "")
    if cid.startswith("HOVER-HARRINGTON"):
        if key == "CQ0_single_rotor":
            return ("rel", HARRINGTON_CQ0_REL, "")
        miss = "miss" if i["CT_over_sigma"][j] > HARRINGTON_MISS_ABOVE else ""
        return ("abs", tol["abs_FM"], miss)
    if "rel" in tol:
        return ("rel", tol["rel"], "")
    return ("abs", tol["abs"], "")


def _verdict(got: float, want: float, rule: tuple[str, float, str] | str) -> tuple[str, str]:
    if isinstance(rule, str):
        return "-", rule
    kind, tol, miss = rule
    ok = _within(got, want, kind, tol)
    return f"{kind} {tol:g}", ("yes" if ok else "no") + (" (known miss: strict xfail)"
                                                        if miss else "")


def _ct_band_rows(c: dict, got: np.ndarray) -> list[Row]:
    cid, meas = c["id"], c["expected"]["CT"]
    rows = []
    for lab, g, m in zip(_labels(c, len(meas)), got, meas):
        rows.append(Row(cid, "CT", lab, m, float(g), "1.0 < ratio < 1.45",
                        "yes" if 1.0 < g / m < 1.45 else "no"))
    at = {(p["theta_deg"], p["rpm"]): k for k, p in enumerate(c["inputs"]["points"])}
    for hi, lo in ((12, 8), (8, 5)):
        a, b = at[(hi, 1250)], at[(lo, 1250)]
        want, have = meas[a] / meas[b], float(got[a] / got[b])
        rows.append(Row(cid, f"CT({hi} deg)/CT({lo} deg)", "rpm 1250", want, have, "rel 0.15",
                        "yes" if _within(have, want, "rel", 0.15) else "no"))
    return rows


def rows(cid: str) -> list[Row]:
    """Each published value of the case against flightdyn's, with the test's tolerance."""
    c, got = CASES[cid], values(cid)
    if not got:  # nothing flightdyn computes: what is checked is said in words
        return [Row(cid, "(see the case below)", "", math.nan, math.nan, "-", "not checked")]
    if cid.startswith("HOVER-CT-integrated"):
        return _ct_band_rows(c, got["CT"])
    out = []
    for key, have in got.items():
        want = c["expected"][key]
        if np.ndim(want) == 0:
            tol, verdict = _verdict(float(have), float(want), _rule(cid, key, 0, c))
            out.append(Row(cid, key, "", float(want), float(have), tol, verdict))
            continue
        for j, (lab, h, w) in enumerate(zip(_labels(c, len(want)), np.ravel(have), want)):
            if w is None:  # no published value at this point
                continue
            tol, verdict = _verdict(float(h), float(w), _rule(cid, key, j, c))
            out.append(Row(cid, key, lab, float(w), float(h), tol, verdict))
    return out


def _num(x: float) -> str:
    return f"{x:.5g}" if np.isfinite(x) else "-"


def _diff(r: Row) -> str:
    if r.published == 0 or not (np.isfinite(r.computed) and np.isfinite(r.published)):
        return "-"
    return f"{100.0 * (r.computed - r.published) / abs(r.published):+.2f} %"


def agreement_table() -> str:
    """The rotor table of the Validation page: per case its source, then per expected value
    published, flightdyn, relative difference, tolerance and within (Markdown)."""
    head = ["| case | quantity | at | published | flightdyn | difference | tolerance | within |",
            "| --- | --- | --- | ---: | ---: | ---: | --- | --- |"]
    lines, sources = list(head), ["", "Where each case comes from, and what its test checks:", ""]
    count = {"yes": 0, "no": 0, "miss": 0}
    for cid, c in CASES.items():
        for r in rows(cid):
            lines.append(f"| {r.case} | {r.quantity} | {r.at} | {_num(r.published)} | "
                         f"{_num(r.computed)} | {_diff(r)} | {r.tolerance} | {r.verdict} |")
            if r.verdict != "not checked":
                count["miss" if "known miss" in r.verdict else r.verdict] += 1
        src = str(c.get("source", "")).replace("|", "/").replace("\n", " ").rstrip(". ")
        words = f" Checked: {IN_WORDS[cid]}." if cid in IN_WORDS else ""
        sources.append(f"- {cid} ({c.get('source_type', '')}): {src}.{words}")
    summary = (f"Of {sum(count.values())} values the tests compare, {count['yes']} are within "
               f"the test's tolerance, {count['miss']} are known misses (strict xfails of the "
               f"tests) and {count['no']} miss otherwise.")
    return "\n".join([summary, ""] + lines + sources)
