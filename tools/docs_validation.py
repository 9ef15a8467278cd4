"""The validation page of the site, generated from the test data while the site is built.

Nothing on the page is typed by hand: each table reads the published values where the
tests read them (the catalogue's ``[published_modes]``, tests/data/*.json and *.csv,
tests/datcom_reference.py, tests/rotor_reference.py), computes flightdyn's value now, and
prints the difference.
``python tools/docs_validation.py`` prints the page (the mkdocs hook tools/docs_hooks.py
publishes it as ``validation/reference-cases.md``).
"""

from __future__ import annotations

import csv
import json
import math
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "tests" / "data"
MODES = ("short_period", "phugoid", "dutch_roll", "roll", "spiral")
#: the quantities of tests/data/ussa1976_table.csv: printed unit -> SI factor
_TO_SI = {"K": 1.0, "mb": 100.0, "kg/m^3": 1.0, "m/s": 1.0, "Pa s": 1.0}


def _pct(computed: float, printed: float) -> str:
    if printed == 0:
        return "-"
    return f"{100.0 * (computed - printed) / abs(printed):+.2f} %"


def _g(x: float) -> str:
    return f"{x:.4g}"


def _mode_rows(name: str) -> list[str]:
    from flightdyn import catalog
    from flightdyn.linear.modes import eigen_analysis
    ac = catalog.load(name)
    pm = ac.published_modes
    found = {}
    for model in ac.models(pitch_gravity=pm.get("convention", "complete")).values():
        for mode in eigen_analysis(model).modes:
            found.setdefault(mode.name.value, mode)
    rows = []
    for mode_name in MODES:
        ref, mode = pm.get(mode_name), found.get(mode_name)
        if not ref or mode is None:
            continue
        pairs = []
        if "natural_frequency" in ref:
            pairs.append(("omega_n [rad/s]", mode.natural_frequency, ref["natural_frequency"]))
        if "damping_ratio" in ref:
            pairs.append(("zeta [-]", mode.damping_ratio, ref["damping_ratio"]))
        if "inverse_time_constant" in ref:
            pairs.append(("1/T [1/s]", 1.0 / mode.time_constant, ref["inverse_time_constant"]))
        if "eigenvalue" in ref:
            lam = mode.eigenvalues[0]
            pairs.append(("Re lambda [1/s]", lam.real, ref["eigenvalue"][0]))
            if ref["eigenvalue"][1]:
                pairs.append(("Im lambda [rad/s]", abs(lam.imag), abs(ref["eigenvalue"][1])))
        rows += [f"| `{name}` | {mode_name} | {q} | {_g(p)} | {_g(c)} | {_pct(c, p)} |"
                 for q, c, p in pairs]
    return rows


def published_modes() -> str:
    """Every catalogue entry with ``[published_modes]``: printed and computed modes."""
    from flightdyn import catalog
    head = ["| aircraft | mode | quantity | published | flightdyn | difference |",
            "| --- | --- | --- | ---: | ---: | ---: |"]
    rows, sources = [], []
    for name in catalog.names():
        ac = catalog.load(name)
        pm = ac.published_modes
        if not any(pm.get(m) for m in MODES):
            continue
        rows += _mode_rows(name)
        conv = pm.get("convention", "complete")
        sources.append(f"- `{name}`: {pm.get('where', '(no table named)')}; pitch-gravity "
                       f"convention `{conv}`. Sources: " + "; ".join(s.document + (f", {s.where}" if s.where else "") for s in ac.sources))
    return "\n".join(head + rows + ["", "Where each row comes from:", ""] + sources)


def approximations() -> str:
    """Etkin & Reid's worked approximations (tests/data/approximation_reference.json)."""
    from flightdyn import catalog
    from flightdyn.linear.approximations import approximations as approx
    ref = json.loads((DATA / "approximation_reference.json").read_text())["etkin_reid_747"]
    printed = ref["printed"]
    models = catalog.load("b747-etkin").models()
    est = approx(models["longitudinal"]) + approx(models["lateral"])

    def one(mode: str, method: str):
        return next(e for e in est if e.mode == mode and e.method.startswith(method))

    lan = one("phugoid", "lanchester")
    roll = one("roll", "reduced-order").eigenvalues[0].real
    mr, ms = (one(m, "roll-spiral").eigenvalues[0].real for m in ("roll", "spiral"))
    dr = one("dutch_roll", "reduced-order").eigenvalues[0]
    where = ref["where"]
    rows = [("Lanchester phugoid period [s]", 2 * math.pi / lan.natural_frequency,
             printed["lanchester_period_s"], where["lanchester"]),
            ("roll subsidence L'_p [1/s]", roll, printed["roll_eigenvalue"], where["roll"]),
            ("McRuer roll root [1/s]", mr, printed["roll_spiral_mcruer"]["roll"],
             where["roll_spiral_mcruer"]),
            ("McRuer spiral root [1/s]", ms, printed["roll_spiral_mcruer"]["spiral"],
             where["roll_spiral_mcruer"]),
            ("Dutch roll Re lambda [1/s]", dr.real, printed["dutch_roll"]["eigenvalue"][0],
             where["dutch_roll"]),
            ("Dutch roll Im lambda [rad/s]", abs(dr.imag),
             printed["dutch_roll"]["eigenvalue"][1], where["dutch_roll"])]
    lines = [f"Source: {ref['source']}.", "",
             "| approximation | published | flightdyn | difference | where |",
             "| --- | ---: | ---: | ---: | --- |"]
    lines += [f"| {q} | {_g(p)} | {_g(c)} | {_pct(c, p)} | {w} |" for q, c, p, w in rows]
    return "\n".join(lines)


def atmosphere() -> str:
    """USSA 1976 Tables I and III (tests/data/ussa1976_table.csv) against flightdyn.atmosphere,
    per quantity: rows, largest relative difference and its altitude."""
    from flightdyn.atmosphere import isa
    with (DATA / "ussa1976_table.csv").open(newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    worst: dict[str, tuple[int, float, float]] = {}
    for r in rows:
        z, q = float(r["geometric_altitude_m"]), r["quantity"]
        want = float(r["printed_value"]) * _TO_SI[r["printed_unit"]]
        state = isa(z)
        # 80-86 km: Table I prints the molecular-scale temperature (docs/theory pages, the
        # note in flightdyn.atmosphere), and Table III's viscosity follows from it
        field = "molecular_scale_temperature" if q == "temperature" and 80e3 < z < 86e3 else q
        err = abs(getattr(state, field) - want) / abs(want)
        n, e, at = worst.get(q, (0, -1.0, z))
        worst[q] = (n + 1, err, z) if err > e else (n + 1, e, at)
    lines = ["| quantity | table | rows | largest relative difference | at [m] |",
             "| --- | --- | ---: | ---: | ---: |"]
    tables = {r["quantity"]: r["table"] for r in rows}
    for q, (n, e, at) in worst.items():
        lines.append(f"| {q} | {tables[q]} | {n} | {e:.2e} | {at:,.0f} |")
    return "\n".join(lines)


def _tests_module(name: str):
    """A helper module of tests/ (the one source of the values the tests check)."""
    import importlib
    sys.path.insert(0, str(ROOT / "tests"))
    try:
        return importlib.import_module(name)
    finally:
        sys.path.remove(str(ROOT / "tests"))


def datcom() -> str:
    """Digital DATCOM's printed sample outputs against flightdyn's DATCOM-method estimate
    (the table of tests/datcom_reference.py, which docs/datcom.md also carries)."""
    return _tests_module("datcom_reference").agreement_table()


def rotor_cases() -> str:
    """The rotor cases of tests/data/rotor_cases.json: per expected value the published
    value, flightdyn's (computed now by tests/rotor_reference.py, with the calls
    tests/test_rotor_*.py make), the difference, the test's tolerance and whether it is
    within; each case's source, and in words what its test checks where that is not a
    comparison of each value."""
    return _tests_module("rotor_reference").agreement_table()


def page() -> str:
    """The whole validation page (Markdown)."""
    return "\n".join([
        "# Reference cases and the agreement measured",
        "",
        "Generated while the site was built (tools/docs_validation.py): each published value",
        "is read from the test data, flightdyn's value is computed now, and the difference is",
        "(flightdyn - published) / |published|. The tolerances each test applies are stated",
        "in the test files named below; [what checking the data taught](../reference-data.md)",
        "explains the known misses (e.g. CR-2144's FC7 phugoid).",
        "",
        "## Modes of the catalogue aircraft (tests/test_reference_modes.py)",
        "",
        published_modes(),
        "",
        "## Reduced-order approximations, Etkin & Reid's 747 (tests/test_approximations.py)",
        "",
        approximations(),
        "",
        "## U.S. Standard Atmosphere 1976 (tests/test_atmosphere.py)",
        "",
        atmosphere(),
        "",
        "## Digital DATCOM sample problems (tests/test_datcom_reference.py)",
        "",
        "Printed derivatives of Digital DATCOM's sample decks against flightdyn's DATCOM-method",
        "estimate: how many agree within 10 % and within 20 % ([DATCOM methods](../datcom.md)).",
        "",
        datcom(),
        "",
        "## Rotor cases (tests/test_rotor_*.py)",
        "",
        "Each value of tests/data/rotor_cases.json against flightdyn's (tests/rotor_reference.py,",
        "the values the tests check), with the tolerance its test applies; \"known miss\" marks",
        "the tests' strict expected failures ([rotorcraft](../rotorcraft.md)).",
        "",
        rotor_cases(),
        "",
    ])


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT / "src"))
    print(page())
