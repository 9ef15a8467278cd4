"""Digital DATCOM's printed derivatives for its sample decks against flightdyn's estimate of
the same points: the records of tests/data/datcom/digital/samples.json (Digital DATCOM's
own print, per deg; README there), the known method differences that explain a larger gap,
and the agreement table of docs/datcom.md.

Used by tests/test_datcom_reference.py (one test per deck, case, Mach, alpha and derivative)
and by tools/datcom_agreement.py (writes the table into docs/datcom.md).
"""

from __future__ import annotations

import json
import math
import re
from functools import lru_cache
from pathlib import Path

DIGITAL = Path(__file__).parent / "data" / "datcom" / "digital"
#: The agreement the tests ask for: 10 % of Digital DATCOM's printed value.
TOLERANCE = 0.10
#: The markers of the generated table in docs/datcom.md.
BEGIN, END = "<!-- agreement-table:begin -->", "<!-- agreement-table:end -->"

# ------------------------------------------------------------------ known differences
# Each entry: (deck regex, cases, Machs, derivatives, alphas [deg] or None for all, reason).
# A point matched here is a strict xfail: it must miss the 10 % (if it agrees, the entry is
# wrong and the test says so). The reasons name the DATCOM section and the difference; they
# are explained at length in docs/datcom.md ("Remaining differences").
_NONLINEAR_LIFT = ("Digital prints the local slope of its non-linear C_L(alpha) and C_m(alpha) "
                   "(DATCOM 4.1.3.3, 4.1.4.3 with the section's camber and CLMAX); flightdyn's "
                   "lift and moment are linear in alpha")
_CMA_ALPHA = ("C_m_alpha at alpha 4 deg with the tail: Digital's tail term grows with alpha "
              "through its wake's dynamic pressure (DATCOM 4.4.1, its DYPRLS: Q/QINF 0.909 at "
              "alpha 0, 0.995 at 4 deg) and the slope of its downwash table over the "
              "schedule (0.572 at 4 deg against flightdyn's 0.603); flightdyn takes q_H/q_inf "
              "= 1 and the local slope; the wing-body part agrees (issue 16 item 6)")
_ALPHA0_P = ("Digital's printed alpha = 0 row of C_Y_p and C_n_p is its value at the schedule's "
             "previous angle, -2 deg (flightdyn's DATCOM 7.1.2.1, 7.1.2.3 and 7.4.2.1, 7.4.2.3 "
             "at -2 deg give it within 2 %; at alpha = 0 both the fin term and the wing's K "
             "C_L,w term are 0); not traced in its source")
_TRANSONIC = ("a transonic point for Digital DATCOM (printed in its transonic format, DATCOM "
              "4.1.3.2 / 4.1.4.2 transonic methods, and its tail rate terms with them); "
              "flightdyn's methods, the vortex-sheet downwash of DATCOM 4.4.1 included, are "
              "subsonic")
_CNP_WING = ("wing C_n_p (DATCOM 7.1.2.3) at C_L 0.125: 9 % above Digital's; the K factor's "
             "drag-due-to-lift term, not traced")

KNOWN: tuple[tuple, ...] = (
    (r"ex2", {1}, {0.6}, {"CL_alpha", "Cm_alpha"}, {2.0, 4.0}, _NONLINEAR_LIFT),
    (r"ex3_damp|ex8_damp", {1}, {0.6}, {"Cm_alpha"}, {4.0}, _CMA_ALPHA),
    (r"ex3_damp|ex7_damp|ex8_damp", {1}, {0.6}, {"CY_p", "Cn_p"}, {0.0}, _ALPHA0_P),
    (r"ex3_damp", {1}, {0.8}, {"Cm_alpha", "CL_q", "Cm_q", "CL_alphadot", "Cm_alphadot",
                               "CY_p", "Cn_p", "Cn_r", "Cl_r"}, None, _TRANSONIC),
    (r"ex5", {1}, {0.6}, {"Cn_p"}, {2.0}, _CNP_WING),
)


def known_difference(deck: str, case: int, mach: float, name: str, alpha: float) -> str | None:
    """The reason a point is known to miss the tolerance, or None."""
    stem = deck.removesuffix(".inp")
    for pat, cases, machs, names, alphas, why in KNOWN:
        if (re.fullmatch(pat, stem) and case in cases and mach in machs and name in names
                and (alphas is None or alpha in alphas)):
            return why
    return None


# ------------------------------------------------------------------ the points
def records() -> list[dict]:
    return json.loads((DIGITAL / "samples.json").read_text(encoding="utf-8"))["records"]


def points() -> list[dict]:
    """Every printed derivative of a subsonic record (NDM left out: nothing printed)."""
    out = []
    for r in records():
        if not r["mach"] < 1.0:
            continue
        for name, v in r["derivatives_per_deg"].items():
            if v == "NDM":
                continue
            out.append({"deck": r["deck"], "case": r["case"], "mach": r["mach"],
                        "alpha": r["alpha_deg"], "CL": r["CL"], "name": name,
                        "digital": float(v), "transonic": r["transonic"],
                        "id": f"{r['deck'].removesuffix('.inp')}-c{r['case']}-M{r['mach']:g}"
                              f"-a{r['alpha_deg']:g}-{name}"})
    return out


@lru_cache(maxsize=None)
def ours(deck: str, case: int, mach: float, CL: float) -> dict[str, float]:
    """flightdyn's derivatives per degree at the record's point, as its ``flightdyn_cmd``
    runs it (the deck, case, Mach and the printed C_L)."""
    from flightdyn.datcom import estimate_deck_file, per_degree
    from flightdyn.datcom.deck import deck_to_case, load_deck
    path = DIGITAL / deck
    inp = deck_to_case(list(load_deck(path).cases)[case - 1], str(path))
    mi = [round(m, 9) for m in inp.machs].index(round(mach, 9))
    res, _ = estimate_deck_file(path, case=case, mach_index=mi, CL=CL)
    return per_degree(res)


def relative_error(p: dict) -> float:
    v = ours(p["deck"], p["case"], p["mach"], p["CL"])[p["name"]]
    d = p["digital"]
    if d == 0.0:
        return 0.0 if v == 0.0 else math.inf
    return abs(v - d) / abs(d)


# ------------------------------------------------------------------ the table
def agreement_table() -> str:
    """Markdown: per deck and per derivative, the number of printed values n and how many
    agree within 10 % and 20 %, and the totals."""
    rows = [(p["deck"].removesuffix(".inp"), p["name"], relative_error(p)) for p in points()]

    def count(sel):
        n = len(sel)
        a = sum(1 for e in sel if e <= 0.10)
        b = sum(1 for e in sel if e <= 0.20)
        return f"{n} | {a} ({100 * a / n:.0f} %) | {b} ({100 * b / n:.0f} %)"

    lines = ["| deck | n | within 10 % | within 20 % |", "| --- | ---: | ---: | ---: |"]
    for deck in sorted({r[0] for r in rows}):
        lines.append(f"| {deck} | " + count([e for d, _, e in rows if d == deck]) + " |")
    lines.append("| **all** | " + count([e for *_, e in rows]) + " |")
    lines += ["", "| derivative | n | within 10 % | within 20 % |",
              "| --- | ---: | ---: | ---: |"]
    order = list(dict.fromkeys(r[1] for r in rows))
    for name in order:
        lines.append(f"| {name} | " + count([e for _, n, e in rows if n == name]) + " |")
    return "\n".join(lines)


def with_table(doc: str, table: str) -> str:
    """``doc`` (docs/datcom.md's text) with ``table`` between the markers."""
    i, j = doc.index(BEGIN) + len(BEGIN), doc.index(END)
    return doc[:i] + "\n" + table + "\n" + doc[j:]
