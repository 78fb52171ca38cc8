"""``rotor-ss reproduce``: every table and figure of the two source documents that the toolkit computes.

:func:`reproduce` writes ``REPORT.md`` (Markdown), ``comparisons.json`` (every
compared number: the document's value, the toolkit's, the deviation) and the
figures as PNG files into one directory. Each section puts the document's
printed numbers (``rotor_ss.data.thesis_tables``, scanning errors corrected
where they are typed in) beside the toolkit's, with the deviation; tables
lost in the scan (thesis Tables 3a-3c, 7, 9, 12; report 001 Tables 1, 3) are
said to be lost and the toolkit's values are given anyway.

Where the toolkit computes a number two ways, the report shows both:

* the thesis's own method (its three-point fit of Appendix A, its Table 11
  coefficients), which reproduces the printed numbers, and
* the converged values (the exact Whitehead coefficients, a least-squares
  transient fit with three lags, the frequency-domain flutter solution), which
  say how far the printed numbers are from the physics.

Nothing is cached on disk; the whole report takes about a minute on two
cores (figures included).
"""

from __future__ import annotations

import json
import pathlib
import time
from dataclasses import dataclass

import numpy as np

__all__ = ["reproduce", "ReproductionReport", "FIGURES"]

#: File name -> what it reproduces. Every one is written by :func:`reproduce`.
FIGURES = {
    "thesis_fig02_simple_fit.png": "Thesis Figure 2: simple fit (2-13) and fit (2-19) of Whitehead's A_D, stagger 0",
    **{f"thesis_fig04{c}_stagger0_{t}.png": f"Thesis Figure 4{c}: A-bar_{t[-1]} fitted vs exact, stagger 0, "
       f"s/c = 1, eta = 0" for c, t in zip("abcd", ("A_A", "A_B", "A_C", "A_D"))},
    **{f"thesis_fig05{c}_stagger45_{name}.png": f"Thesis Figure 5{c}: "
       f"{name.replace('Adbar', 'A-double-bar').replace('Abar', 'A-bar')} fitted vs exact, stagger 45, "
       f"s/c = 1, eta = 0" for c, name in zip("abcdefgh", ("Abar_A", "Adbar_A", "Abar_B", "Adbar_B", "Abar_C",
                                                           "Adbar_C", "Abar_D", "Adbar_D"))},
    **{f"thesis_fig06{c}_theodorsen_{t}.png": f"Thesis Figure 6{c}: Theodorsen {t} fitted vs exact, eta = 0"
       for c, t in zip("abcd", ("A_A", "A_B", "A_C", "A_D"))},
    "thesis_fig07_locus_tuned.png": "Thesis Figure 7: stability locus, isolated airfoil and tuned cascade",
    "thesis_fig08_damping_vs_decay.png": "Thesis Figure 8: damping required for flutter vs transient decay rate",
    "thesis_fig09_locus_one_blade.png": "Thesis Figure 9: stability locus, blade 0 mistuned 5 %",
    "thesis_fig10_locus_alternate.png": "Thesis Figure 10: stability locus, 5 % alternately mistuned",
    "thesis_fig11_mistuning_eigenvalues.png": "Thesis Figure 11: effect of mistuning on the eigenvalues",
    "thesis_fig12_alternate_sweep.png": "Thesis Figure 12: flutter speed vs alternate mistuning 0-10 %",
    "thesis_fig13_flutter_modes.png": "Thesis Figure 13: flutter modes of tuned and mistuned rotors",
    "thesis_fig15_kussner.png": "Thesis Figure 15: Kussner function",
    "thesis_fig16_forced_one_blade.png": "Thesis Figure 16: frequency response, tuned and blade 0 mistuned, n = 1",
    "thesis_fig17_forced_eigenvalues.png": "Thesis Figure 17: eigenvalue shift of the forced mode by mistuning",
    "thesis_fig18_forced_alternate.png": "Thesis Figure 18: frequency response, 5 % alternately mistuned",
    "thesis_fig19_forced_alternate_blades.png": "Thesis Figure 19: blade amplitudes, alternately mistuned",
    "thesis_fig20_22_modal_amplitudes.png": "Thesis Figures 20-22: modal amplitudes, n = 1",
    "thesis_fig23_impulse.png": "Thesis Figure 23: transient response to an impulse on blade 0",
    "damping_vs_interblade_phase.png": "Aerodynamic damping vs interblade phase angle (torsion, thesis (B8))",
    "report001_fig05_bending_damping.png": "Report 001 Figure 5: aerodynamic damping, pure bending",
    "report001_fig07_torsion_damping.png": "Report 001 Figure 7: aerodynamic damping, pure torsion",
    "report001_fig08_static_unbalance.png": "Report 001 Figure 8: flutter speed vs static unbalance",
}

NU = 86.2
RANGE = (0.5, 10.0)


# ------------------------------------------------------------------------------ formatting
def _zero(x, digits):
    """x with values that round to zero made +0 (no '-0.0000')."""
    return 0.0 if abs(x) < 0.5 * 10.0 ** -digits else x


def _fmt(v, digits=4):
    if v is None:
        return "lost"
    if isinstance(v, str):
        return v
    if isinstance(v, (complex, np.complexfloating)):
        return f"{_zero(v.real, digits):.{digits}f}{_zero(v.imag, digits):+.{digits}f}i"
    if isinstance(v, (int, np.integer)):
        return str(v)
    if not np.isfinite(v):
        return "-"
    return f"{_zero(v, digits):.{digits}f}"


def _dev(doc, ours, relative=False):
    """Deviation toolkit - document (complex: the modulus; relative: of |doc|)."""
    if doc is None or ours is None or isinstance(doc, str) or isinstance(ours, str):
        return None
    d = ours - doc
    if relative:
        return float(abs(d) / abs(doc)) if abs(doc) > 0 else float(abs(d))
    if isinstance(d, (complex, np.complexfloating)):
        return float(abs(d))
    return float(d)


def _dev_text(d, relative=False):
    if d is None:
        return "-"
    if relative:
        return f"{100 * d:.2f} %"
    return f"{d:+.4f}" if abs(d) >= 5e-5 else "0"


@dataclass
class Comparison:
    """One number of a document beside the toolkit's."""

    source: str
    item: str
    document: object
    toolkit: object
    deviation: float | None
    relative: bool = False
    note: str = ""

    def as_dict(self):
        def plain(v):
            if isinstance(v, (complex, np.complexfloating)):
                return [float(v.real), float(v.imag)]
            if isinstance(v, (np.floating, np.integer)):
                return v.item()
            return v
        return {"source": self.source, "item": self.item, "document": plain(self.document),
                "toolkit": plain(self.toolkit), "deviation": self.deviation, "relative": self.relative,
                "note": self.note}


def _summarize(comparisons):
    """Per source: (numbers compared, largest |deviation|, largest with noted entries aside, relative?, noted).

    An entry lost in the scan (no document value, no deviation) is listed in the report but not compared.
    """
    out = {}
    for c in comparisons:
        if c.deviation is None:
            continue
        n, worst, clean, rel, noted = out.get(c.source, (0, 0.0, 0.0, False, 0))
        d = abs(c.deviation)
        out[c.source] = (n + 1, max(worst, d), clean if c.note else max(clean, d), rel or c.relative,
                         noted + bool(c.note))
    return out


@dataclass
class ReproductionReport:
    """What :func:`reproduce` wrote.

    Attributes
    ----------
    directory : pathlib.Path
    report : pathlib.Path
        ``REPORT.md``.
    comparisons : list of Comparison
        Every number of the documents the report shows, lost ones (``deviation`` None) included.
    figures : dict
        File name -> caption of every PNG written.
    seconds : float
    """

    directory: pathlib.Path
    report: pathlib.Path
    comparisons: list
    figures: dict
    seconds: float

    @property
    def compared(self):
        """How many printed numbers stand beside the toolkit's with a deviation."""
        return sum(c.deviation is not None for c in self.comparisons)

    def summary(self):
        """Per source table: (numbers compared, largest absolute deviation)."""
        return {source: (n, worst) for source, (n, worst, *_) in _summarize(self.comparisons).items()}


class _Writer:
    def __init__(self, directory, tight=True):
        self.dir = pathlib.Path(directory)
        self.tight = tight
        self.lines = []
        self.comparisons = []
        self.figures = {}

    # markdown
    def h(self, level, text):
        self.lines += ["", "#" * level + " " + text, ""]

    def p(self, text):
        self.lines += [text, ""]

    def table(self, header, rows):
        self.lines.append("| " + " | ".join(header) + " |")
        self.lines.append("|" + "|".join(["---"] * len(header)) + "|")
        for row in rows:
            self.lines.append("| " + " | ".join(str(c) for c in row) + " |")
        self.lines.append("")

    def compare(self, source, item, doc, ours, digits=4, relative=False, note=""):
        """Record one comparison; returns the cells (document, toolkit, deviation)."""
        d = _dev(doc, ours, relative)
        self.comparisons.append(Comparison(source, item, doc, ours, d, relative, note))
        if isinstance(doc, (float, int, np.floating, np.integer)) and not isinstance(doc, bool):
            doc_text = f"{float(doc):.6g}"                  # as printed (the data keep the printed digits)
        else:
            doc_text = _fmt(doc, 3)
        return doc_text, _fmt(ours, digits), _dev_text(d, relative)

    def cell(self, source, item, doc, ours, digits=4, relative=False, note=""):
        """One cell 'document / toolkit (deviation)'."""
        a, b, d = self.compare(source, item, doc, ours, digits, relative, note)
        return f"{a} / {b} ({d})"

    def figure(self, name, cplt, caption):
        from ..plot import save
        save(cplt, self.dir / name, tight=self.tight)
        self.figures[name] = caption
        self.lines += [f"![{caption}]({name})", "", f"*{caption}*", ""]


def _c(s):
    from ..data.thesis_tables import c
    return c(s)


# ------------------------------------------------------------------------------ context
class _Memo:
    """A model whose ``coefficients`` answers a repeated call from memory (the coefficient figures ask
    for the same (k, beta) grid once per panel)."""

    def __init__(self, aero):
        self.aero, self._seen = aero, {}

    def coefficients(self, k, beta=0.0, axis=0.0):
        k, beta = np.asarray(k, dtype=float), np.asarray(beta, dtype=float)
        key = (k.shape, k.tobytes(), beta.shape, beta.tobytes(), float(axis))
        if key not in self._seen:
            self._seen[key] = self.aero.coefficients(k, beta, axis=axis)
        return self._seen[key]


class _Context:
    """Aerodynamic models and fits used by several sections (computed once, in memory)."""

    def __init__(self, quick=False):
        import rotor_ss as rs
        from ..data import thesis_tables as tt
        self.rs, self.tt = rs, tt
        self.quick = bool(quick)
        self.cas0 = rs.WhiteheadCascade(gap_chord=1.0, stagger_deg=0.0)
        self.cas45 = rs.WhiteheadCascade(gap_chord=1.0, stagger_deg=45.0)
        self.iso = rs.IsolatedAirfoil()
        self.table_betas = np.deg2rad([0, 36, 72, 108, 144, 180])
        self.n9 = rs.interblade_phase_angles(9)
        self._cache = {}

    def n(self, full, quick):
        """Points of a figure's curve: ``full``, or ``quick`` in the quick report (no compared number uses it)."""
        return quick if self.quick else full

    def get(self, name, make):
        if name not in self._cache:
            self._cache[name] = make()
        return self._cache[name]

    # fits ---------------------------------------------------------------------------------
    def three_point(self, stagger):
        aero = self.cas0 if stagger == 0 else self.cas45
        return self.get(f"tp{stagger}", lambda: self.rs.fit_transient(aero, self.table_betas, axis=0.0,
                                                                      method="three-point", b2_from="A7"))

    def lsq_le(self, stagger):
        aero = self.cas0 if stagger == 0 else self.cas45
        return self.get(f"lsq_le{stagger}", lambda: self.rs.fit_transient(aero, self.table_betas, axis=0.0,
                                                                          method="least-squares", lags=3))

    def printed(self, table):
        def make():
            arrays = self.tt.transient_arrays(self.tt.TABLE_1 if table == 1 else self.tt.TABLE_2)
            arrays = {k: np.nan_to_num(v) for k, v in arrays.items()}      # the one lost entry (Table 1) -> 0
            return self.rs.TransientAero.from_table(**arrays)
        return self.get(f"printed{table}", make)

    @property
    def lsq9(self):
        return self.get("lsq9", lambda: self.rs.fit_transient(self.cas45, self.n9, axis=0.5,
                                                              method="least-squares", lags=3))

    @property
    def fit11(self):
        return self.get("fit11", lambda: self.rs.TransientAero.from_table(**self.tt.table_11_arrays(), axis=0.5))

    @property
    def iso_mid(self):
        return self.get("iso_mid", lambda: self.rs.fit_transient(self.iso, [0.0], axis=0.5,
                                                                 method="least-squares", lags=3))

    def rotor(self, name, n=9, level=0.05):
        rs = self.rs
        if name == "tuned":
            return rs.Rotor(n, NU, elastic_axis=0.5)
        if name == "one blade":
            return rs.Rotor.one_blade_mistuned(n, NU, 1.0 + level, elastic_axis=0.5)
        return rs.Rotor.alternate_mistuned(n, NU, 1.0 + level, elastic_axis=0.5)

    def flutter(self, name, fit="lsq"):
        f = self.lsq9 if fit == "lsq" else self.fit11
        return self.get(f"flutter_{name}_{fit}", lambda: self.rs.find_flutter(self.rotor(name), f, RANGE))

    def exact(self, name):
        return self.get(f"exact_{name}", lambda: self.rs.frequency_domain_flutter(self.rotor(name), self.cas45))


# ------------------------------------------------------------------------------ thesis tables
_COLS = ("B2", "B1", "B0", "G", "g0", "B2~", "B1~", "B0~", "G~")


def _fit_row(fit, i, typ, tt):
    r, s = tt.TYPE_INDEX[typ]
    return (fit.B2[i, r, s], fit.B1[i, r, s], fit.B0[i, r, s], fit.G[i, 0, r, s], fit.g[i, 0],
            fit.B2_tilde[i, r, s], fit.B1_tilde[i, r, s], fit.B0_tilde[i, r, s], fit.G_tilde[i, 0, r, s])


def _tables_1_2(w, ctx):
    tt = ctx.tt
    for number, stagger, table in ((1, 0, tt.TABLE_1), (2, 45, tt.TABLE_2)):
        fit = ctx.three_point(stagger)
        w.h(2, f"Thesis Table {number}: transient Whitehead coefficients, stagger {stagger} deg, s/c = 1, eta = 0")
        w.p(f"Toolkit: the three-point fit of Appendix A (`fit_transient(..., method='three-point', "
            f"b2_from='A7')`, g0 = mean of the (A12) roots) of the exact Whitehead coefficients. The thesis "
            f"chose g0 'by trial and error' and adjusted some coefficients by hand, so differences of a few "
            f"thousandths are expected. Each cell: document / toolkit (deviation). Largest error of this fit "
            f"over 0 <= k <= 1: {fit.max_error:.4f}.")
        rows = []
        betas = list(np.round(np.rad2deg(fit.beta)).astype(int))
        for b in sorted(table):
            i = betas.index(b)
            for typ in tt.TYPES:
                ours = _fit_row(fit, i, typ, tt)
                cells = [w.cell(f"thesis Table {number}", f"beta={b} type {typ} {col}", doc, float(val), 4)
                         for col, doc, val in zip(_COLS, table[b][typ], ours)]
                rows.append([f"{b}", typ] + cells)
        w.table(["beta, deg", "type"] + list(_COLS), rows)


def _table_3(w, ctx):
    tt = ctx.tt
    k = np.array(tt.K_TABLE)
    kk = np.where(k == 0, 1e-9, k)
    A_bar, _ = ctx.rs.standing_wave(ctx.cas0, kk[None, :], ctx.table_betas[:, None], axis=0.0)
    tp_bar, _ = ctx.three_point(0).standing_wave(k, warn=False)
    pr_bar, _ = ctx.printed(1).standing_wave(k, warn=False)
    w.h(2, "Thesis Tables 3a-3c: exact Whitehead coefficients vs approximate, stagger 0, types A_A, A_B, A_C "
           "(lost in the scan)")
    w.p("The tables are lost; the toolkit's values: exact (Whitehead) and approximate (the printed Table 1 "
        "through (2-19), and the toolkit's three-point fit). At stagger 0 A-double-bar vanishes.")
    for letter, typ in zip("abc", ("A", "B", "C")):
        r, s = tt.TYPE_INDEX[typ]
        rows = []
        for bi, b in enumerate((0, 36, 72, 108, 144, 180)):
            for ki, kv in enumerate(k):
                exact = "-" if (kv == 0 and b == 0) else _fmt(complex(A_bar[bi, ki, r, s]), 4)
                rows.append([b, f"{kv:g}", exact, _fmt(complex(pr_bar[bi, ki, r, s]), 4),
                             _fmt(complex(tp_bar[bi, ki, r, s]), 4)])
        w.h(3, f"Table 3{letter} (lost): A-bar_{typ}")
        w.table(["beta, deg", "k", "exact (toolkit)", "approx from printed Table 1", "approx, toolkit fit"], rows)
    w.h(2, "Thesis Table 3d: exact Whitehead coefficients vs approximate, type A_D, stagger 0, s/c = 1, eta = 0")
    w.p("Columns: exact (document / toolkit's Whitehead / deviation), approx (document / printed Table 1 "
        "through (2-19) / deviation), approx of the toolkit's three-point fit (value / deviation from the "
        "document's approx). The k = 0, beta = 0 exact entry is printed '- -' (the toolkit returns the k -> 0+ "
        "limit).")
    rows = []
    betas = [0, 36, 72, 108, 144, 180]
    for b, (exact, approx) in tt.TABLE_3D.items():
        bi = betas.index(b)
        for ki, kv in enumerate(k):
            doc_e = None if exact[ki] is None else _c(exact[ki])
            doc_a = _c(approx[ki])
            e = w.compare("thesis Table 3d (exact)", f"beta={b} k={kv:g}", doc_e, complex(A_bar[bi, ki, 1, 1]))
            a = w.compare("thesis Table 3d (approx)", f"beta={b} k={kv:g}", doc_a, complex(pr_bar[bi, ki, 1, 1]))
            t = _dev(doc_a, complex(tp_bar[bi, ki, 1, 1]))
            rows.append([b, f"{kv:g}", *e, *a, _fmt(complex(tp_bar[bi, ki, 1, 1])), _dev_text(t)])
    w.table(["beta", "k", "exact doc", "exact toolkit", "|dev|", "approx doc", "approx (Table 1)", "|dev|",
             "approx (toolkit fit)", "|dev|"], rows)


def _table_4(w, ctx):
    tt = ctx.tt
    k = np.array(tt.K_TABLE)
    kk = np.where(k == 0, 1e-9, k)
    A_bar, A_dbar = ctx.rs.standing_wave(ctx.cas45, kk[None, :], ctx.table_betas[:, None], axis=0.0)
    tp = ctx.three_point(45).standing_wave(k, warn=False)
    pr = ctx.printed(2).standing_wave(k, warn=False)
    w.h(2, "Thesis Tables 4a-4h: exact Whitehead coefficients vs approximate, stagger 45 deg, s/c = 1, eta = 0")
    w.p("Read by their contents (the captions are shifted in the scan). For each type, angle and part "
        "(A-bar, A-double-bar): exact (document / toolkit / |dev|), approx (document / printed Table 2 through "
        "(2-19) / |dev|) and the toolkit's three-point fit. The type C, beta = 36, A-double-bar approx column "
        "does not follow from Table 2's printed B1~, G~ (noted in the data).")
    betas = [0, 36, 72, 108, 144, 180]
    rows = []
    for (typ, b, part), (exact, approx) in tt.TABLE_4.items():
        bi = betas.index(b)
        r, s = tt.TYPE_INDEX[typ]
        P = 0 if part == "bar" else 1
        ex = (A_bar, A_dbar)[P]
        for ki, kv in enumerate(k):
            doc_e = None if exact[ki] is None else _c(exact[ki])
            doc_a = None if approx[ki] is None else _c(approx[ki])
            ours_e = complex(ex[bi, ki, r, s])
            e = w.compare("thesis Tables 4a-4h (exact)", f"{typ} beta={b} {part} k={kv:g}", doc_e, ours_e)
            note = ("this approx column does not follow from Table 2's printed B1~, G~ (it does from 0.042, -0.030)"
                    if (typ, b, part) == ("C", 36, "dbar") else "")
            a = w.compare("thesis Tables 4a-4h (approx)", f"{typ} beta={b} {part} k={kv:g}", doc_a,
                          complex(pr[P][bi, ki, r, s]), note=note)
            t = complex(tp[P][bi, ki, r, s])
            name = f"A{'-bar' if part == 'bar' else '-dbar'}_{typ}"
            rows.append([name, b, f"{kv:g}", *e, *a, _fmt(t), _dev_text(_dev(doc_a, t))])
    w.table(["coefficient", "beta", "k", "exact doc", "exact toolkit", "|dev|", "approx doc", "approx (Table 2)",
             "|dev|", "approx (toolkit fit)", "|dev|"], rows)


def _table_5_6(w, ctx):
    tt, rs = ctx.tt, ctx.rs
    tp = ctx.get("tp_iso", lambda: rs.fit_transient(ctx.iso, 0.0, method="three-point", b2_from="A7"))
    rat = rs.transient_from_rational_theodorsen(*tt.TABLE_5_RATIONAL_C, axis=0.0)
    w.h(2, "Thesis Table 5: transient Theodorsen coefficients, eta = 0")
    w.p(f"First half: the toolkit's three-point fit of Theodorsen's coefficients (b2_from='A7', g0 by the mean "
        f"rule: {tp.g[0, 0]:.4f}; the thesis's 0.130 was chosen by trial and error). Second half: exactly from "
        "the thesis's C(p) = (.55 p + .15)/(p + .15). Cells: document / toolkit (deviation).")
    for label, fit, table in (("fitted", tp, tt.TABLE_5_FITTED), ("from C(p) = (.55 p + .15)/(p + .15)", rat,
                                                                   tt.TABLE_5_RATIONAL)):
        rows = []
        for typ in tt.TYPES:
            r, s = tt.TYPE_INDEX[typ]
            ours = (fit.B2[0, r, s], fit.B1[0, r, s], fit.B0[0, r, s], fit.G[0, 0, r, s], fit.g[0, 0])
            rows.append([typ] + [w.cell(f"thesis Table 5 ({'fitted' if fit is tp else 'C(p)'})",
                                        f"type {typ} {col}", doc, float(v), 4)
                                 for col, doc, v in zip(("B2", "B1", "B0", "G1", "g0"), table[typ], ours)])
        w.h(3, f"Table 5, {label}")
        w.table(["type", "B2", "B1", "B0", "G1", "g0"], rows)
    k = np.array(tt.K_TABLE)
    exact = ctx.iso.coefficients(k, axis=0.0)
    printed5 = rs.TransientAero.from_table([0.0], **{name: [[[tt.TABLE_5_FITTED[t][i] for t in "AB"],
                                                             [tt.TABLE_5_FITTED[t][i] for t in "CD"]]]
                                                     for i, name in enumerate(("B2", "B1", "B0"))},
                                           G=[[[[tt.TABLE_5_FITTED[t][3] for t in "AB"],
                                                [tt.TABLE_5_FITTED[t][3] for t in "CD"]]]],
                                           g=[tt.TABLE_5_FITTED["A"][4]])
    approx = printed5.approximate(k, warn=False)[0][0]
    ours = tp.approximate(k, warn=False)[0][0]
    w.h(2, "Thesis Table 6: exact Theodorsen coefficients vs approximate, eta = 0")
    w.p("Exact: document / toolkit's Theodorsen (2-48) / deviation. Approx: document / printed Table 5 "
        "through (2-19) / deviation, and the toolkit's three-point fit. The whole k = .25 exact row disagrees "
        "with Theodorsen's function (as if F(.25) = 0.672 had been used instead of 0.693), and the k = 0 A_C "
        "exact entry printed 0.000+i0.060 is 0 (corrected in the data): a known scanning/computation error.")
    rows = []
    for typ, (ex_doc, ap_doc) in tt.TABLE_6.items():
        r, s = tt.TYPE_INDEX[typ]
        for ki, kv in enumerate(k):
            note = "k = .25 row: error in the document" if ki == tt.TABLE_6_BAD_ROW else ""
            e = w.compare("thesis Table 6 (exact)", f"A_{typ} k={kv:g}", _c(ex_doc[ki]), complex(exact[ki, r, s]),
                          note=note)
            a = w.compare("thesis Table 6 (approx)", f"A_{typ} k={kv:g}", _c(ap_doc[ki]), complex(approx[ki, r, s]))
            t = complex(ours[ki, r, s])
            rows.append([f"A_{typ}", f"{kv:g}", *e, *a, _fmt(t), _dev_text(_dev(_c(ap_doc[ki]), t)), note])
    w.table(["type", "k", "exact doc", "exact toolkit", "|dev|", "approx doc", "approx (Table 5)", "|dev|",
             "approx (toolkit fit)", "|dev|", "note"], rows)


def _table_7(w, ctx):
    w.h(2, "Thesis Table 7: multiblade modes present at flutter, N = 9, stagger 45, s/c = 1, eta = 0.5 (lost)")
    w.p("The table is lost (Section 3.4 calls it Table 8). The toolkit's values, least-squares fit: the "
        "fraction of the flutter mode's squared amplitude in each traveling wave beta_r = 40 r deg "
        "(r > 4 backward) and the amplitude |q| of each standing-wave coordinate (largest 1). The text: tuned "
        "and alternate predominantly 40 deg, one blade mistuned predominantly 80 deg.")
    rows = []
    for name in ("tuned", "one blade", "alternate"):
        res = ctx.flutter(name)
        rows.append([name] + [f"{v:.3f}" for v in res.traveling_wave_content]
                    + [f"{res.interblade_phase_deg:+.0f}"])
    w.table(["rotor"] + [f"r={r} ({40 * r if r <= 4 else 40 * r - 360:+d} deg)" for r in range(9)]
            + ["dominant beta, deg"], rows)
    res = ctx.flutter("tuned")
    names = list(res.coordinate_names)
    rows = [[name] + [f"{v:.3f}" for v in ctx.flutter(name).standing_wave_content]
            for name in ("tuned", "one blade", "alternate")]
    w.table(["rotor"] + names, rows)


def _table_8(w, ctx):
    tt, rs = ctx.tt, ctx.rs
    table = rs.engine_order_table(9, 31)
    w.h(2, "Thesis Table 8: structural modes responding to engine-order excitation, tuned rotor, N = 9")
    rows = []
    for r, orders in tt.TABLE_8_N9.items():
        ours = table[r]
        same = ours[:len(orders)] == orders
        w.comparisons.append(Comparison("thesis Table 8", f"r={r}", str(orders), str(ours[:len(orders)]),
                                        0.0 if same else 1.0))
        rows.append([r, ", ".join(map(str, orders)) + ", ...", ", ".join(map(str, ours)),
                     "same" if same else "DIFFERENT"])
    w.table(["r", "engine orders n (document)", "toolkit (n <= 31, aliasing rule (4-12))", "deviation"], rows)


def _table_10(w, ctx):
    tt, rs = ctx.tt, ctx.rs
    P = rs.standing_wave_basis(9)
    w.h(2, "Thesis Table 10: the basic P matrix for N = 9")
    w.p("Cells: document / toolkit (deviation). Scanning errors corrected in the data: '.1' in column 4 of "
        "row 0 is 1, '-.9660' is -.8660, '.7661' is .7660.")
    rows = []
    for j in range(9):
        rows.append([j] + [w.cell("thesis Table 10", f"P[{j},{c}]", float(tt.TABLE_10[j, c]), float(P[j, c]), 4)
                           for c in range(9)])
    w.table(["blade j", "1", "cos b1", "sin b1", "cos b2", "sin b2", "cos b3", "sin b3", "cos b4", "sin b4"], rows)


def _table_9(w, ctx):
    rs = ctx.rs
    w.h(2, "Thesis Table 9: exact aerodynamic damping vs approximate values (lost)")
    w.p("The table is lost. The toolkit's values for the three least stable waves (40, 80, 120 deg forward), "
        "nu = 86.2, midchord: zeta_A from the exact Whitehead coefficients (B8) (computed at the angles "
        "themselves; the thesis interpolated Whitehead's multiples of 36 deg), from the thesis's Table 11 "
        "coefficients (B9), and from the least-squares fit.")
    k = np.array([0.1, 0.2, 0.3, 0.4, 0.5, 0.75, 1.0])
    rows = []
    for b in (40, 80, 120):
        beta = np.deg2rad(b)
        z_exact = rs.aerodynamic_damping(ctx.cas45, k, beta, inertia_ratio=NU, axis=0.5)
        z_11 = rs.aerodynamic_damping(ctx.fit11, k, beta, inertia_ratio=NU, axis=0.5)
        z_ls = rs.aerodynamic_damping(ctx.lsq9, k, beta, inertia_ratio=NU, axis=0.5)
        for i, kv in enumerate(k):
            rows.append([b, f"{kv:g}", f"{z_exact[i]:+.5f}", f"{z_11[i]:+.5f}", f"{z_ls[i]:+.5f}"])
    w.table(["beta, deg", "k", "zeta_A exact (B8)", "zeta_A Table 11 (B9)", "zeta_A least squares"], rows)


def _table_11(w, ctx):
    tt, rs = ctx.tt, ctx.rs
    ours = ctx.printed(2).interpolate(ctx.n9).transfer_axis(0.5)
    own = ctx.get("tp9", lambda: rs.fit_transient(ctx.cas45, ctx.n9, axis=0.5, method="three-point",
                                                  b2_from="A7"))
    w.h(2, "Thesis Table 11: transient Whitehead coefficients for torsional flutter, type D, N = 9, "
           "stagger 45, s/c = 1, eta = 0.5")
    w.p("Toolkit (the thesis's method): the printed Table 2 interpolated linearly in beta "
        "(`TransientAero.interpolate`) and moved to midchord (`transfer_axis`). Cells: document / toolkit "
        "(deviation). The last column group is the toolkit's own three-point fit at the N = 9 angles, "
        "for information (its max error over 0 <= k <= 1: "
        f"{own.max_error:.4f}; the least-squares fit with three lags: {ctx.lsq9.max_error:.5f}).")
    rows = []
    for i, b in enumerate(sorted(tt.TABLE_11)):
        vals = _fit_row(ours, i, "D", tt)
        mine = _fit_row(own, i, "D", tt)
        rows.append([b] + [w.cell("thesis Table 11", f"beta={b} {col}", doc, float(v), 4)
                           for col, doc, v in zip(_COLS, tt.TABLE_11[b], vals)]
                    + [" ".join(f"{v:.3f}" for v in mine)])
    w.table(["beta, deg"] + list(_COLS) + ["toolkit three-point fit (same columns)"], rows)


def _table_12(w, ctx):
    rs = ctx.rs
    w.h(2, "Thesis Table 12: aerodynamic influence coefficients, N = 9, s/c = 1, stagger 45, eta = 0.5 (lost)")
    w.p("The table is lost. The toolkit's values (5-7)-(5-14): the moment on blade i due to the motion of blade "
        "j = 0, m_i = 2 pi rho U^2 b^2 {E2 (b/U)^2 alpha_0'' + E1 (b/U) alpha_0' + E0 alpha_0 + sum_m H_m "
        "int exp(-g_m U (t - t') / b) alpha_0' dt'}, from the thesis's own Table 11 coefficients (as Table 12 "
        "was made) and from the least-squares fit; the isolated airfoil (Theodorsen, from the thesis's "
        "C(p) = (.55 p + .15)/(p + .15)) for comparison. The matrices are circulant (cyclic symmetry).")
    for label, fit in (("Table 11 coefficients", ctx.fit11), ("least-squares fit, 3 lags", ctx.lsq9)):
        table = rs.influence_coefficients(fit, 9).table(0)
        head = ["blade i", "E2", "E1", "E0"] + [f"H (g = {g:.3f})" for g in table.g]
        rows = [[int(i), f"{table.E2[n]:+.4f}", f"{table.E1[n]:+.4f}", f"{table.E0[n]:+.4f}"]
                + [f"{h:+.4f}" for h in table.H[n]] for n, i in enumerate(table.blade)]
        w.h(3, f"Table 12 (lost), {label}")
        w.table(head, rows)
    t = rs.isolated_influence_coefficients().table(0)
    w.h(3, "Table 12 (lost), isolated airfoil")
    w.table(["", "E2", "E1", "E0"] + [f"H (g = {g:.3f})" for g in t.g],
            [["self", f"{t.E2[0]:+.4f}", f"{t.E1[0]:+.4f}", f"{t.E0[0]:+.4f}"] + [f"{h:+.4f}" for h in t.H[0]]])


# ------------------------------------------------------------------------------ report 001 tables
def _report_001_tables(w, ctx):
    tt, rs = ctx.tt, ctx.rs
    from ..aero.notation import to_dugundji
    k_rows = np.array([1.0, 0.5, 0.25, 0.1])
    for number, idx, name, table in ((2, 0, "l_h", tt.REPORT_001_TABLE_2), (4, 3, "m_alpha", tt.REPORT_001_TABLE_4)):
        w.h(2, f"Report 001 Table {number}: values of {name} from Theodorsen's single-airfoil theory"
               + (" (midchord)" if number == 4 else ""))
        w.p("About three significant digits are printed: the deviation is relative. Cells: document / toolkit "
            "(relative deviation)." + (" The k = .25 row of Table 2 is lost." if number == 2 else ""))
        rows = []
        for kv in k_rows:
            C = complex(rs.theodorsen(kv))
            value = complex(to_dugundji(ctx.iso.coefficients(kv, axis=0.5), kv, axis=0.5)[idx])
            if kv in table:
                C_doc, v_doc = (_c(s) for s in table[kv])
                rows.append([f"{kv:g}", w.cell(f"report 001 Table {number}", f"C({kv:g})", C_doc, C, 4,
                                               relative=True),
                             w.cell(f"report 001 Table {number}", f"{name}({kv:g})", v_doc, value, 4, relative=True),
                             f"{1 / kv:g}"])
            else:
                rows.append([f"{kv:g}", f"lost / {_fmt(C)}", f"lost / {_fmt(value)}", f"{1 / kv:g}"])
        w.table(["k", "C(k)", name, "V / (b omega)"], rows)
    # lost Tables 1 and 3: the toolkit's Whitehead values
    beta_deg = np.arange(-135, 181, 45)
    for number, idx, name in ((1, 0, "l_h"), (3, 3, "m_alpha")):
        w.h(2, f"Report 001 Table {number}: values of {name} from Whitehead's cascade theory (lost)")
        w.p(f"The table is lost; the toolkit's values, s/c = 1, {'midchord' if number == 3 else 'any axis'}, "
            f"with zeta_A per unit {'mass ratio (mu zeta_A = -l_hI / 2, (49))' if number == 1 else 'inertia ratio (mu r_a^2 zeta_A = -m_aI / 2, (57))'}.")
        rows = []
        for stagger, aero in ((0, ctx.cas0), (45, ctx.cas45)):
            A = aero.coefficients(k_rows[:, None], np.deg2rad(beta_deg)[None, :], axis=0.5)
            vals = to_dugundji(A, k_rows[:, None], axis=0.5)[idx]
            for bi, b in enumerate(beta_deg):
                rows.append([stagger, b] + [f"{_fmt(complex(vals[ki, bi]), 3)} ({-vals[ki, bi].imag / 2:+.3f})"
                                            for ki in range(k_rows.size)])
        w.table(["stagger, deg", "beta, deg"] + [f"k = {kv:g} (V/b omega = {1 / kv:g}): {name} (zeta_A)"
                                                 for kv in k_rows], rows)


# ------------------------------------------------------------------------------ text numbers
def _text_numbers(w, ctx):
    rs, tt = ctx.rs, ctx.tt
    w.h(2, "Numbers in the text: Sections 3.1-3.4 and 4.1")
    ref = tt.SECTION_3_3
    rows = []

    def change(a, b):
        return a / b - 1.0
    for key, name in (("one_blade_N9", "one blade"), ("alternate_N9", "alternate")):
        du11 = change(ctx.flutter(name, "t11").u_bar, ctx.flutter("tuned", "t11").u_bar)
        dk11 = change(ctx.flutter(name, "t11").k, ctx.flutter("tuned", "t11").k)
        du = change(ctx.flutter(name).u_bar, ctx.flutter("tuned").u_bar)
        dk = change(ctx.flutter(name).k, ctx.flutter("tuned").k)
        due = change(ctx.exact(name).u_bar, ctx.exact("tuned").u_bar)
        dke = change(ctx.exact(name).k, ctx.exact("tuned").k)
        for what, doc, t11, ls, ex in (("u_bar", ref[key]["flutter_u_bar_change"], du11, du, due),
                                       ("k", ref[key]["flutter_k_change"], dk11, dk, dke)):
            a, b, d = w.compare("thesis Section 3.3", f"{name} 5 %: flutter {what} change (Table 11)", doc, t11, 4)
            w.compare("thesis Section 3.3 (converged)", f"{name} 5 %: flutter {what} change (least squares)",
                      doc, ls, 4)
            rows.append([f"N = 9, {name} 5 %: flutter {what}", f"{100 * doc:+.0f} %", f"{100 * t11:+.1f} %",
                         f"{100 * (t11 - doc):+.1f} points", f"{100 * ls:+.1f} %", f"{100 * ex:+.1f} %"])
    fit5 = ctx.printed(2).transfer_axis(0.5).interpolate(rs.interblade_phase_angles(5))
    t5 = rs.find_flutter(rs.Rotor(5, NU), fit5, RANGE)
    o5 = rs.find_flutter(rs.Rotor.one_blade_mistuned(5, NU, 1.05), fit5, RANGE)
    for what, doc, val in (("u_bar", ref["one_blade_N5"]["flutter_u_bar_change"], change(o5.u_bar, t5.u_bar)),
                           ("k", ref["one_blade_N5"]["flutter_k_change"], change(o5.k, t5.k))):
        w.compare("thesis Section 3.3", f"N = 5 one blade 5 %: flutter {what} change (Table 2)", doc, val, 4)
        rows.append([f"N = 5, one blade 5 %: flutter {what} (Table 2 at 0, 72, 144 deg)", f"{100 * doc:+.0f} %",
                     f"{100 * val:+.1f} %", f"{100 * (val - doc):+.1f} points", "-", "-"])
    w.p("Flutter changes by mistuning (Section 3.3). 'Table 11' is the StateSpace model with the thesis's own "
        "coefficients (this reproduces the thesis's numbers); 'least squares' the toolkit's converged fit "
        "(3 lags, max error < 1e-3) and 'exact' the frequency-domain solution with the exact Whitehead "
        "coefficients (no fit). The thesis's one-lag three-point fit overstates the benefit of mistuning by "
        "a few points.")
    w.table(["quantity", "document", "toolkit (Table 11)", "deviation", "least squares", "exact"], rows)
    rows = []
    for key, freqs in (("one_blade_N9", rs.one_blade_frequencies(9, 1.05)),
                       ("alternate_N9", rs.alternate_frequencies(9, 1.05))):
        d = ref[key]
        hi, lo = float(freqs.max()), float(freqs.min())
        rounded = np.where(freqs == freqs.max(), round(hi, 3), round(lo, 3))
        rows.append([key.replace("_N9", "").replace("_", " ")] + [
            w.cell("thesis Section 3.3", f"{key} omega_high", d["omega_high"], hi, 4),
            w.cell("thesis Section 3.3", f"{key} omega_low", d["omega_low"], lo, 4),
            w.cell("thesis Section 3.3", f"{key} I_ave (rounded frequencies)", d["I_ave"],
                   rs.average_inertia(rounded), 4),
            f"{rs.average_inertia(freqs):.4f}"])
    w.p("Mistuned frequencies (3-23)-(3-25) and average inertias (3-24). The thesis's I_ave follow from the "
        "rounded frequencies; unrounded they are the last column.")
    w.table(["pattern", "omega_high", "omega_low", "I_ave / I_0 (rounded freq.)", "I_ave unrounded"], rows)
    # Section 3.1, 3.2 facts
    iso = rs.find_flutter(rs.Rotor(1, NU), ctx.iso_mid, (0.0, 4.0))
    tuned = ctx.flutter("tuned")
    beta, p = rs.traveling_wave_eigenvalues(rs.Rotor(9, NU), ctx.lsq9, [5.0])
    unstable = [f"{np.rad2deg(b):.0f}" for b in beta[p[0].real > 0]]
    rows = [["3.1: isolated airfoil, nu = 86.2, midchord, u_bar <= 4", "no flutter", iso.kind],
            ["3.2: first mode to flutter (tuned)", "40 deg forward",
             f"{tuned.interblade_phase_deg:.0f} deg {tuned.direction}, u_bar = {tuned.u_bar:.4f}, k = {tuned.k:.4f}"],
            ["3.2: modes unstable at u_bar = 5", "three forward waves", ", ".join(unstable) + " deg (forward)"],
            ["3.4: one blade mistuned, dominant phase angle", "80 deg",
             f"{ctx.flutter('one blade').interblade_phase_deg:.0f} deg"],
            ["3.4: alternate, dominant phase angle", "40 deg", f"{ctx.flutter('alternate').interblade_phase_deg:.0f} deg"]]
    for r in rows[1:2]:
        w.comparisons.append(Comparison("thesis Section 3.2", r[0], 40.0, tuned.interblade_phase_deg,
                                        tuned.interblade_phase_deg - 40.0))
    w.table(["statement (Section)", "document", "toolkit"], rows)
    # Section 4.1
    w.h(3, "Section 4.1: the quasi-steady forcing criterion (4-2)")
    d = tt.SECTION_4_1
    rows = [[f"n = {n}", w.cell("thesis Section 4.1", f"minimum R/b, n = {n}", v,
                                float(rs.quasi_steady_radius(n)), 3)]
            for n, v in d["min_R_over_b"].items()]
    w.table(["engine order", "minimum R / b: document / toolkit (deviation)"], rows)
    verdict = {n: rs.quasi_steady_check(d["R_over_b"], n, warn=False).valid for n in d["min_R_over_b"]}
    w.p(f"For NASA Test Rotor 12, R / b = {d['R_over_b']:g} (toolkit): "
        + ", ".join(f"n = {n} {'satisfies' if ok else 'does not satisfy'} (4-2)" for n, ok in verdict.items())
        + " (the thesis: n = 1 does, n = 2 does not).")
    zeta = _forced_damping(ctx)
    w.p(f"Tuned rotor, engine order n = 1 (backward 40 deg wave), at u_bar = {_forced_u_bar(ctx):.4f} where "
        "the forced mode's eigenvalue damping is the thesis's 0.0079 (least-squares fit):")
    w.table(["quantity", "document / toolkit (deviation)"],
            [["zeta from the half-power points (4-15)",
              w.cell("thesis Section 4.1", "half-power damping", d["zeta_half_power"], zeta[0], 4)],
             ["zeta of the forced mode's eigenvalue",
              w.cell("thesis Section 4.1", "eigenvalue damping", d["zeta_eigenvalue"], zeta[1], 4)]])
    above = 100 * (d["zeta_half_power"] / d["zeta_eigenvalue"] - 1)
    w.p(f"For damping this light the half-power width and the eigenvalue give the same zeta (here "
        f"{zeta[0]:.5f} and {zeta[1]:.5f}); the thesis's half-power value is {above:.0f} % above its own "
        "eigenvalue damping.")


def _forced_damping(ctx):
    """Half-power damping (4-15) of the tuned n = 1 forced response at the Section 4.1 u_bar, and the forced
    mode's eigenvalue damping."""
    resp = ctx.rs.engine_order_response(ctx.rotor("tuned"), ctx.lsq9, _forced_u_bar(ctx), 1,
                                        np.linspace(0.9, 1.1, 401))
    hp = resp.half_power_damping()
    return hp.damping_ratio, hp.eigenvalue_damping_ratio


# ------------------------------------------------------------------------------ figures
def _figures_coefficients(w, ctx):
    from .. import plot
    rs = ctx.rs
    w.h(2, "Figures 2, 4-6: fitted against exact coefficients")
    # Figure 2: the simple fit (2-13) B0 = A_R(0), k B1 = A_I (matched at k = .1) against (2-19)
    betas = np.deg2rad([0.0, 72.0, 144.0])
    k = np.linspace(0.0, 1.0, ctx.n(51, 21))
    A_bar, _ = rs.standing_wave(ctx.cas0, np.array([1e-9, 0.1])[None, :], betas[:, None], axis=0.0)
    B0 = A_bar[:, 0].real
    B1 = A_bar[:, 1].imag / 0.1
    simple = rs.TransientAero.from_table(betas, B2=np.zeros((3, 2, 2)), B1=B1, B0=B0, axis=0.0)
    tp = ctx.three_point(0).select(betas)
    cas0, cas45, iso = _Memo(ctx.cas0), _Memo(ctx.cas45), _Memo(ctx.iso)       # one solve per grid, not per panel
    comp = plot.coefficient_comparison(cas0, {"simple fit (2-13)": simple, "fit (2-19), three-point": tp},
                                       betas, entry=(1, 1), part="bar", k=k)
    w.figure("thesis_fig02_simple_fit.png", plot.coefficient_plot(comp, title="Figure 2: fitting Whitehead's moment "
                                                                  "A_D (= 2 C_Malpha), stagger 0, s/c = 1, eta = 0"),
             FIGURES["thesis_fig02_simple_fit.png"])
    fits0 = {"three-point (Appendix A)": ctx.three_point(0), "least squares, 3 lags": ctx.lsq_le(0)}
    for c, (entry, t) in zip("abcd", (((0, 0), "A_A"), ((0, 1), "A_B"), ((1, 0), "A_C"), ((1, 1), "A_D"))):
        comp = plot.coefficient_comparison(cas0, fits0, ctx.table_betas, entry=entry, part="bar", k=k)
        name = f"thesis_fig04{c}_stagger0_{t}.png"
        w.figure(name, plot.coefficient_plot(comp, title=FIGURES[name]), FIGURES[name])
    fits45 = {"three-point (Appendix A)": ctx.three_point(45), "least squares, 3 lags": ctx.lsq_le(45)}
    for c, (entry, part) in zip("abcdefgh", [(e, p) for e in ((0, 0), (0, 1), (1, 0), (1, 1))
                                             for p in ("bar", "dbar")]):
        comp = plot.coefficient_comparison(cas45, fits45, ctx.table_betas, entry=entry, part=part, k=k)
        name = [n for n in FIGURES if n.startswith(f"thesis_fig05{c}")][0]
        w.figure(name, plot.coefficient_plot(comp, title=FIGURES[name]), FIGURES[name])
    tp_iso = ctx.get("tp_iso", lambda: rs.fit_transient(ctx.iso, 0.0, method="three-point", b2_from="A7"))
    rat = rs.transient_from_rational_theodorsen(*ctx.tt.TABLE_5_RATIONAL_C, axis=0.0)
    lsq_iso = ctx.get("lsq_iso_le", lambda: rs.fit_transient(ctx.iso, [0.0], axis=0.0, method="least-squares",
                                                             lags=3))
    fits_iso = {"three-point (Table 5)": tp_iso, "C(p) = (.55p+.15)/(p+.15)": rat, "least squares, 3 lags": lsq_iso}
    for c, (entry, t) in zip("abcd", (((0, 0), "A_A"), ((0, 1), "A_B"), ((1, 0), "A_C"), ((1, 1), "A_D"))):
        comp = plot.coefficient_comparison(iso, fits_iso, [0.0], entry=entry, part="plus", k=k)
        name = f"thesis_fig06{c}_theodorsen_{t}.png"
        w.figure(name, plot.coefficient_plot(comp, title=FIGURES[name]), FIGURES[name])


def _figures_flutter(w, ctx):
    from .. import plot
    rs = ctx.rs
    w.h(2, "Figures 7-13: flutter as pole analysis (N = 9, stagger 45, s/c = 1, eta = 0.5, nu = 86.2, zeta = 0)")
    w.p("Least-squares fit (3 lags) of the exact Whitehead coefficients; the isolated airfoil with a "
        "least-squares fit of Theodorsen's coefficients.")
    u = np.linspace(0.0, 5.0, ctx.n(251, 61))
    tuned = rs.stability_locus(ctx.rotor("tuned"), ctx.lsq9, u)
    iso = rs.stability_locus(rs.Rotor(1, NU), ctx.iso_mid, np.linspace(0.0, 4.0, ctx.n(201, 41)))
    t = ctx.flutter("tuned")
    w.figure("thesis_fig07_locus_tuned.png",
             plot.stability_locus_plot(tuned, isolated=iso, title=f"Figure 7: tuned cascade (solid) and isolated "
                                       f"airfoil (dashed); flutter at u_bar = {t.u_bar:.3f}, 40 deg forward"),
             FIGURES["thesis_fig07_locus_tuned.png"])
    # Figure 8: damping required (exact, B8) vs transient decay rate
    uu = np.linspace(0.5, 3.5, ctx.n(31, 11))
    beta, p = rs.traveling_wave_eigenvalues(ctx.rotor("tuned"), ctx.lsq9, uu)
    req, dec, labels = [], [], []
    for r in (1, 2, 3):
        kk = p[:, r].imag / uu
        req.append(rs.aerodynamic_damping(ctx.cas45, kk, beta[r], inertia_ratio=NU, axis=0.5))
        dec.append(-p[:, r].real)
        labels.append(f"beta = {np.rad2deg(beta[r]):.0f} deg forward")
    w.figure("thesis_fig08_damping_vs_decay.png",
             plot.decay_rate_plot(uu, np.array(req), np.array(dec), labels,
                                  title="Figure 8: zeta_A from the exact coefficients at k = gamma / u_bar (B8) and "
                                        "the decay rate of the transient model"),
             FIGURES["thesis_fig08_damping_vs_decay.png"])
    for name, fig, key in (("one blade", "Figure 9: blade 0 mistuned 5 % (solid) and tuned (dashed)",
                            "thesis_fig09_locus_one_blade.png"),
                           ("alternate", "Figure 10: 5 % alternately mistuned (solid) and tuned (dashed)",
                            "thesis_fig10_locus_alternate.png")):
        loc = rs.stability_locus(ctx.rotor(name), ctx.lsq9, u)
        res = ctx.flutter(name)
        w.figure(key, plot.stability_locus_plot(loc, reference=tuned, title=f"{fig}; flutter at u_bar = "
                                                f"{res.u_bar:.3f} (labels: dominant traveling wave)"),
                 FIGURES[key])
    u11 = 3.5
    systems = {f"{n} (u_bar = {u11:g})": rs.cascade_ss(ctx.rotor(n), ctx.lsq9, u11)
               for n in ("tuned", "one blade", "alternate")}
    w.figure("thesis_fig11_mistuning_eigenvalues.png",
             plot.eigenvalue_plot(systems, title=f"Figure 11: eigenvalues at u_bar = {u11:g}, tuned and mistuned 5 %"),
             FIGURES["thesis_fig11_mistuning_eigenvalues.png"])
    levels = np.linspace(0.0, 0.10, 11)
    patterns = np.stack([rs.alternate_frequencies(9, 1.0 + lv) for lv in levels])     # one batched sweep each
    results = rs.flutter_sweep(ctx.rotor("tuned"), ctx.lsq9, patterns, RANGE, progress=False)
    results11 = rs.flutter_sweep(ctx.rotor("tuned"), ctx.fit11, patterns, RANGE, progress=False)
    cp = plot.flutter_sweep_plot(results, levels=levels, title="Figure 12: effect of alternate mistuning on flutter",
                                 marks={"thesis at 5 %: +61 % over its tuned rotor (Table 11)":
                                        (0.05, 1.61 * results11.u_bar[0])})
    top = cp.axes[0, 0]
    top.plot(100 * levels, results11.u_bar, "^--", color="0.4", label="thesis's Table 11 coefficients")
    top.legend(fontsize=8)
    w.figure("thesis_fig12_alternate_sweep.png", cp, FIGURES["thesis_fig12_alternate_sweep.png"])
    w.table(["alternate mistuning, %"] + [f"{100 * v:.0f}" for v in levels],
            [["flutter u_bar (least squares)"] + [f"{u:.3f}" for u in results.u_bar],
             ["flutter k (least squares)"] + [f"{k:.3f}" for k in results.k],
             ["flutter u_bar (Table 11)"] + [f"{u:.3f}" for u in results11.u_bar]])
    modes = {n: ctx.flutter(n) for n in ("tuned", "one blade", "alternate")}
    w.figure("thesis_fig13_flutter_modes.png",
             plot.flutter_mode_plot(modes, title="Figure 13: flutter modes (amplitude and phase of each blade)"),
             FIGURES["thesis_fig13_flutter_modes.png"])


def _figures_chapter_4(w, ctx):
    from .. import plot
    rs = ctx.rs
    w.h(2, "Figures 15-23: forced and transient response (Chapter 4)")
    s = np.linspace(0.0, 40.0, ctx.n(161, 41))
    resp = {"exact": rs.step_gust_response(s, axis=0.5)}
    for method in ("sears-sparks", "jones"):
        resp[method] = rs.step_gust_response(s, axis=0.5, method=method)
    w.figure("thesis_fig15_kussner.png",
             plot.kussner_plot(resp, title="Figure 15: Kussner's function; the moment about midchord after a "
                                           "step in angle of attack is psi(s) / 2 (4-1)"),
             FIGURES["thesis_fig15_kussner.png"])
    _figures_responses(w, ctx, _forced_u_bar(ctx))


def _forced_u_bar(ctx):
    """u_bar where the tuned rotor's backward 40 deg wave has eigenvalue damping 0.0079 (Section 4.1)."""
    from scipy.optimize import brentq
    rs = ctx.rs
    rotor = ctx.rotor("tuned")

    def zeta(u):
        _, p = rs.traveling_wave_eigenvalues(rotor, ctx.lsq9, [u])
        q = p[0, 8]                                      # r = 8: the backward 40 deg wave
        return -q.real / abs(q) - ctx.tt.SECTION_4_1["zeta_eigenvalue"]
    return ctx.get("u_forced", lambda: brentq(zeta, 0.2, 3.0, xtol=1e-8))


def _figures_responses(w, ctx, u_f):
    """Figures 16-23: Bode amplitude and phase of blade and modal responses, the eigenvalue shift of the forced
    mode, the impulse ring-down."""
    from .. import plot
    rs = ctx.rs
    omega = np.linspace(0.9, 1.1, ctx.n(401, 101))
    frd = {n: rs.engine_order_response(ctx.rotor(n), ctx.lsq9, u_f, 1, omega) for n in
           ("tuned", "one blade", "alternate")}
    w.figure("thesis_fig16_forced_one_blade.png",
             plot.frequency_response_plot({"tuned": frd["tuned"], "one blade": frd["one blade"]},
                                          outputs=["alpha[0]", "alpha[1]", "alpha[8]"],
                                          title="Figure 16: n = 1, tuned and blade 0 mistuned 5 %"),
             FIGURES["thesis_fig16_forced_one_blade.png"])
    # Figure 17: eigenvalue shift of the forced (backward 40 deg) mode by mistuning, at the forced u_bar
    systems = {f"{n}": rs.cascade_ss(ctx.rotor(n), ctx.lsq9, u_f) for n in ("tuned", "one blade", "alternate")}
    w.figure("thesis_fig17_forced_eigenvalues.png",
             plot.eigenvalue_plot(systems, title=f"Figure 17: eigenvalues at the forced response's u_bar = {u_f:.3f} "
                                                 f"(backward 40 deg mode damping 0.0079 when tuned)"),
             FIGURES["thesis_fig17_forced_eigenvalues.png"])
    w.figure("thesis_fig18_forced_alternate.png",
             plot.frequency_response_plot({"alternate": frd["alternate"]}, outputs=["alpha[0]", "alpha[1]"],
                                          title="Figure 18: n = 1, 5 % alternately mistuned"),
             FIGURES["thesis_fig18_forced_alternate.png"])
    w.figure("thesis_fig19_forced_alternate_blades.png",
             plot.frequency_response_plot({"alternate": frd["alternate"]}, plot_phase=False,
                                          title="Figure 19: blade amplitudes, 5 % alternately mistuned"),
             FIGURES["thesis_fig19_forced_alternate_blades.png"])
    w.figure("thesis_fig20_22_modal_amplitudes.png",
             plot.modal_response_plot({"tuned": frd["tuned"], "alternate": frd["alternate"]},
                                      title="Figures 20-22: modal amplitudes, n = 1"),
             FIGURES["thesis_fig20_22_modal_amplitudes.png"])
    tau = np.linspace(0.0, 600.0, ctx.n(3001, 601))
    imp = rs.blade_impulse_response(ctx.rotor("tuned"), ctx.lsq9, u_f, blade=0, timepts=tau)
    w.figure("thesis_fig23_impulse.png", plot.impulse_plot(imp, title="Figure 23: impulse on blade 0, tuned"),
             FIGURES["thesis_fig23_impulse.png"])


def _figures_report_001(w, ctx):
    from .. import plot
    rs = ctx.rs
    w.h(2, "Report 001 Figures 5, 7, 8 and damping against interblade phase angle")
    v = np.linspace(0.5, 10.0, ctx.n(39, 20))
    beta = np.deg2rad(np.arange(-135, 181, 45))
    # per unit mass ratio (mu = 1: the sweep's zeta_A is mu zeta_A), the bending of a bending-torsion blade
    unit = rs.Rotor.bending_torsion(8, mass_ratio=1.0, radius_of_gyration=0.5, bending_frequency_ratio=1.0,
                                    elastic_axis=0.5)
    sweeps = {f"stagger {s} deg, s/c = 1": rs.damping_sweep(unit, a, v, beta, dof="bending")
              for s, a in ((0, ctx.cas0), (45, ctx.cas45))}
    sweeps["Theodorsen (isolated airfoil)"] = rs.damping_sweep(unit, ctx.iso, v, [0.0], dof="bending")
    w.figure("report001_fig05_bending_damping.png",
             plot.damping_sweep_plot(sweeps, title="Report 001 Figure 5: pure bending, zeta_A > 0 everywhere (no "
                                                   "bending flutter)"),
             FIGURES["report001_fig05_bending_damping.png"])
    blade = ctx.rotor("tuned")
    sweeps = {f"stagger {s} deg, s/c = 1, midchord": rs.damping_sweep(blade, a, v, beta, dof="torsion")
              for s, a in ((0, ctx.cas0), (45, ctx.cas45))}
    sweeps["Theodorsen, midchord"] = rs.damping_sweep(blade, ctx.iso, v, [0.0], dof="torsion")
    onset = sweeps["stagger 45 deg, s/c = 1, midchord"].onset()
    w.figure("report001_fig07_torsion_damping.png",
             plot.damping_sweep_plot(sweeps, title="Report 001 Figure 7: pure torsion about midchord, nu = 86.2: "
                                                   "forward waves flutter at stagger 45 deg (report 001: beta ~ 90 "
                                                   "deg above V/(omega b) ~ 3), none at stagger 0"),
             FIGURES["report001_fig07_torsion_damping.png"])
    rows = [[f"{np.rad2deg(b):.0f}", "-" if np.isnan(o) else f"{o:.3f}"] for b, o in zip(beta, onset)]
    w.p("Onset V / (omega b) of torsion flutter per phase angle, stagger 45 deg (report 001 Section 7: "
        "'beta ~ 90 deg above V / (omega b) ~ 3'; '-' = stable up to 10):")
    w.table(["beta, deg", "onset V / (omega b)"], rows)
    fine = np.deg2rad(np.arange(0, 361, ctx.n(10, 20)))
    sw = rs.damping_sweep(blade, ctx.cas45, np.array([1.5, 2.5, 3.0, 4.0, 6.0]), fine, dof="torsion")
    w.figure("damping_vs_interblade_phase.png",
             plot.damping_vs_phase_plot(sw, reduced_velocities=[1.5, 2.5, 3.0, 4.0, 6.0],
                                        title="zeta_A against interblade phase angle, torsion about midchord, "
                                              "stagger 45 deg, s/c = 1, nu = 86.2"),
             FIGURES["damping_vs_interblade_phase.png"])
    x = np.linspace(-0.1, 0.3, ctx.n(9, 5))
    bt = rs.Rotor.bending_torsion(12, mass_ratio=100.0, radius_of_gyration=0.5, bending_frequency_ratio=0.5,
                                  elastic_axis=0.5)
    sweep = rs.static_unbalance_sweep(bt, ctx.cas45, x, k=np.geomspace(0.1, 1.5, ctx.n(30, 15)))
    w.figure("report001_fig08_static_unbalance.png",
             plot.static_unbalance_plot(sweep, title="Report 001 Figure 8 (its trend; the figure is from Ref. 6): "
                                                     "N = 12, stagger 45, s/c = 1, midchord, mu = 100, r_alpha = 0.5, "
                                                     "omega_h/omega_alpha = 0.5"),
             FIGURES["report001_fig08_static_unbalance.png"])


# ------------------------------------------------------------------------------ driver
_SECTIONS = (("Tables 1 and 2", _tables_1_2), ("Tables 3a-3d", _table_3), ("Tables 4a-4h", _table_4),
             ("Tables 5 and 6", _table_5_6), ("Table 7", _table_7), ("Table 8", _table_8),
             ("Table 9", _table_9), ("Table 10", _table_10), ("Table 11", _table_11), ("Table 12", _table_12),
             ("report 001 Tables 1-4", _report_001_tables), ("text numbers", _text_numbers),
             ("Figures 2, 4-6", _figures_coefficients), ("Figures 7-13", _figures_flutter),
             ("Figures 15-23", _figures_chapter_4), ("report 001 figures", _figures_report_001))


def reproduce(out_dir, show_progress=None, log=None, quick=False):
    """Regenerate the documents' tables and figures into ``out_dir`` (``rotor-ss reproduce --out DIR``).

    Everything is written into a temporary directory beside ``out_dir`` and
    moved into place only when the whole report succeeded, so a failure
    leaves nothing half-written.

    Parameters
    ----------
    out_dir : str or path
        Output directory (created; existing files of the same names are replaced).
    show_progress : bool, optional
        Progress bar over the sections (tqdm, if installed).
    log : callable, optional
        Called with a line of text per section.
    quick : bool
        Draw the figures' curves on coarser grids (every table, compared number and figure is still
        there; a check of the whole report in about half the time).

    Returns
    -------
    ReproductionReport
    """
    import warnings

    from ..plot import use_agg
    use_agg()

    from .output import AtomicDirectory
    from .._progress import progress
    from .._warnings import FitRangeWarning
    start = time.perf_counter()
    out = pathlib.Path(out_dir)
    with AtomicDirectory(out) as tmp:
        w = _Writer(tmp.tmp, tight=not quick)
        ctx = _Context(quick)
        import rotor_ss
        w.lines += ["# rotor_ss: reproduction of the two source documents", "",
                    f"Generated by `rotor-ss reproduce` (rotor_ss {rotor_ss.__version__}).", "",
                    "* Thesis: *Flutter and forced response of mistuned rotors using standing wave analysis* "
                    "(shared/seeds/000_*).",
                    "* Report 001: *Flutter analysis of a tuned rotor with rigid and flexible disks* "
                    "(shared/seeds/001_*).", "",
                    "Every printed number of thesis Tables 1-11 and report 001 Tables 2 and 4 that the toolkit "
                    "computes stands beside the toolkit's value with the deviation (toolkit - document; for "
                    "complex numbers the modulus). Tables lost in the scan (thesis 3a-3c, 7, 9, 12; report 001 "
                    "Tables 1 and 3) are marked lost and the toolkit's values are given; so are single entries "
                    "lost in the scan ('lost', not counted as compared). The printed values carry the "
                    "corrections of the known scanning errors (`rotor_ss/data/thesis_tables.py`).",
                    "", "SUMMARY_PLACEHOLDER"]
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", FitRangeWarning)
            for title, section in progress(_SECTIONS, desc="rotor-ss reproduce", enable=show_progress):
                t0 = time.perf_counter()
                section(w, ctx)
                if log:
                    log(f"{title}: {time.perf_counter() - t0:.1f} s")
        seconds = time.perf_counter() - start
        report = ReproductionReport(directory=out, report=out / "REPORT.md", comparisons=w.comparisons,
                                    figures=dict(w.figures), seconds=seconds)

        def show(d, rel):
            return f"{100 * d:.2f} %" if rel else f"{d:.4f}"
        rows = [[s, n, show(d, rel), show(clean, rel) + (f" ({noted} noted)" if noted else "")]
                for s, (n, d, clean, rel, noted) in _summarize(w.comparisons).items()]
        lines = ["## Summary", "", f"{report.compared} printed numbers compared, {len(w.figures)} figures "
                 f"written ({seconds:.0f} s). 'Noted' entries are errors of the document itself (a row computed "
                 "with a wrong F(k), a column that does not follow from its own table), explained where they "
                 "appear. Section 3.3 (converged) compares the thesis's mistuning effects with the converged "
                 "model: a difference of the physics, not of reproduction.", "",
                 "| source | numbers compared | largest deviation | largest, noted entries aside |",
                 "|---|---|---|---|"]
        lines += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
        lines += ["", "Figures: " + ", ".join(f"[{n}]({n})" for n in w.figures), ""]
        text = "\n".join(w.lines).replace("SUMMARY_PLACEHOLDER", "\n".join(lines))
        tmp.path("REPORT.md").write_text(text + "\n", encoding="utf-8")
        tmp.path("comparisons.json").write_text(json.dumps({"comparisons": [c.as_dict() for c in w.comparisons],
                                                            "figures": w.figures}, indent=1), encoding="utf-8")
    return report

