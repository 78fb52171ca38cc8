"""`rotor-ss reproduce`: the report holds every comparable printed number of thesis Tables 1-11 and report 001
Tables 2 and 4 with the document's value and the deviation, says which tables are lost (and gives the
toolkit's values), and every listed figure exists. Run once per session, with --quick (the figures' curves on
coarser grids; every compared number is the full report's), beside the other tests (tests/background.py)."""

import json
import pathlib
import sys

import numpy as np
import pytest

from rotor_ss.app import cli
from rotor_ss.data import thesis_tables as tt
from rotor_ss.app.reproduce import FIGURES

from . import background


def _report_job():
    """`rotor-ss reproduce --json --quick` (coarser figure curves, the same numbers), run as a script in the
    background scripts' shared interpreter."""
    return background.Job((sys.executable, str(pathlib.Path(__file__).with_name("cli_main.py")), "reproduce", "--out",
                           "{folder}/report", "--json", "--quick"),
                          env={"MPLBACKEND": "Agg", "ROTOR_SS_PROGRESS": "0"}, timeout=600, script=True)


def background_jobs(items):
    """The report, made beside the other tests (tests/background.py) when a selected test reads it."""
    return {"reproduce": _report_job()} if any("report" in item.fixturenames for item in items) else {}


@pytest.fixture(scope="session")
def report():
    done = background.result("reproduce", _report_job())
    assert done.process.returncode == 0, done.process.stderr[-3000:]
    summary = json.loads(done.process.stdout)
    out = done.folder / "report"
    data = json.loads((out / "comparisons.json").read_text())
    text = (out / "REPORT.md").read_text()
    return {"dir": out, "base": done.folder, "summary": summary, "comparisons": data["comparisons"], "text": text,
            "seconds": done.cpu_seconds, "wall_seconds": done.seconds, "figures": data["figures"]}


def _by_source(report, source):
    return [c for c in report["comparisons"] if c["source"] == source]


def _doc(value):
    return complex(*value) if isinstance(value, list) else value


def _assert_all_compared(report, source, expected):
    """Every expected (item, document value) is compared, with a deviation."""
    rows = {c["item"]: c for c in _by_source(report, source)}
    missing = [item for item in expected if item not in rows]
    assert not missing, (source, missing[:5])
    for item, value in expected.items():
        row = rows[item]
        assert row["deviation"] is not None, (source, item)
        assert abs(_doc(row["document"]) - value) < 1e-12, (source, item, row["document"], value)
    return {item: rows[item] for item in expected}      # the printed (not lost) entries


def test_nothing_left_behind(report):
    """The report's directory only (no hidden temporary beside it); its cost is measured in benchmarks/."""
    print(f"reproduce: {report['seconds']:.1f} s of CPU ({report['wall_seconds']:.1f} s wall), "
          f"{len(report['comparisons'])} numbers compared")
    assert sorted(p.name for p in report["base"].iterdir()) == ["report"]          # no temporary directory


def test_every_compared_number_has_a_tolerance_and_a_verdict(report):
    """Issue 14: REPORT.md gets a tolerance column and a verdict per row. Each comparison carries the tolerance
    its printed digits allow (half a unit of the last digit; more only where the source's allowance says why)
    and a verdict; the known scanning errors of seeds/README.md are marked as such, not as failures; every
    table row with compared numbers shows both."""
    rows = report["comparisons"]
    verdicts = {c["verdict"] for c in rows}
    assert verdicts <= {"pass", "FAIL", "scan error", "document error", "lost", "not judged"}
    for c in rows:
        if c["verdict"] in ("pass", "FAIL"):
            assert c["tolerance"] is not None and c["tolerance"] >= 0
            assert (abs(c["deviation"]) <= c["tolerance"]) == (c["verdict"] == "pass"), c
    # Table 10 prints four decimals: half a unit is the tolerance, and the toolkit's basis meets it
    t10 = _by_source(report, "thesis Table 10")
    assert all(c["tolerance"] == pytest.approx(5e-5) and c["verdict"] == "pass" for c in t10)
    # the last-digit error of Table 4 (type B, beta = 36, k = .1, seeds/README.md) is a scan error
    scan = [c for c in rows if c["verdict"] == "scan error"]
    assert [(c["source"], c["item"]) for c in scan] == [("thesis Tables 4a-4h (exact)", "B beta=36 bar k=0.1")]
    assert all(c["verdict"] == "document error" for c in rows if c["note"])
    assert all(c["verdict"] == "lost" for c in rows if c["document"] is None)
    # the report: a tolerance and a verdict column beside the compared numbers, and the count in the summary
    text = report["text"]
    section = text.split("## Thesis Table 10")[1].split("\n## ")[0]
    assert "| tolerance | verdict |" in section and section.count("| pass |") == 9
    failed = sum(c["verdict"] == "FAIL" for c in rows)
    assert f"Verdicts: {failed} of {report['summary']['compared']} compared numbers fail their tolerance" in text
    assert "scan error: exact deviation (seeds/README.md)" in text.split("## Thesis Tables 4a-4h")[1].split("\n## ")[0]


def test_tables_1_and_2_every_printed_coefficient(report):
    cols = ("B2", "B1", "B0", "G", "g0", "B2~", "B1~", "B0~", "G~")
    for number, table in ((1, tt.TABLE_1), (2, tt.TABLE_2)):
        expected = {f"beta={b} type {t} {col}": v for b, types in table.items() for t, row in types.items()
                    for col, v in zip(cols, row) if v is not None}
        assert len(expected) == (215 if number == 1 else 216)                      # Table 1: one entry lost
        rows = _assert_all_compared(report, f"thesis Table {number}", expected)
        worst = max(abs(r["deviation"]) for r in rows.values())
        print(f"Table {number}: {len(rows)} coefficients, largest deviation {worst:.4f}")
        assert worst < 0.02           # the thesis chose g0 by trial and error (test_transient's TOL_TABLES)


def test_tables_3d_and_4_exact_and_approx_columns(report):
    k = tt.K_TABLE
    for source, table in (("thesis Table 3d", tt.TABLE_3D),):
        for col, part in ((0, "exact"), (1, "approx")):
            expected = {f"beta={b} k={k[i]:g}": tt.c(v[col][i]) for b, v in table.items() for i in range(5)
                        if v[col][i] is not None}
            rows = _assert_all_compared(report, f"{source} ({part})", expected)
            assert max(abs(r["deviation"]) for r in rows.values()) < 0.0015
    for col, part in ((0, "exact"), (1, "approx")):
        expected = {f"{t} beta={b} {p} k={k[i]:g}": tt.c(v[col][i]) for (t, b, p), v in tt.TABLE_4.items()
                    for i in range(5) if v[col][i] is not None}
        rows = _assert_all_compared(report, f"thesis Tables 4a-4h ({part})", expected)
        bad = {i: r["deviation"] for i, r in rows.items() if abs(r["deviation"]) > 0.003}
        # exact: the converged Whitehead solution; approx: Table 2 through (2-19), except the one row that
        # does not follow from Table 2's printed coefficients (type C, beta = 36, A-double-bar)
        assert all(i.startswith("C beta=36 dbar") for i in bad), bad
        if part == "exact":
            assert not bad


def test_tables_5_and_6(report):
    for source, table in (("thesis Table 5 (fitted)", tt.TABLE_5_FITTED), ("thesis Table 5 (C(p))", tt.TABLE_5_RATIONAL)):
        expected = {f"type {t} {col}": v for t, row in table.items() for col, v in zip(("B2", "B1", "B0", "G1", "g0"), row)}
        rows = _assert_all_compared(report, source, expected)
        if "C(p)" in source:
            assert max(abs(r["deviation"]) for r in rows.values()) <= 0.0005 + 1e-9
    for col, part in ((0, "exact"), (1, "approx")):
        expected = {f"A_{t} k={tt.K_TABLE[i]:g}": tt.c(v[col][i]) for t, v in tt.TABLE_6.items() for i in range(5)}
        rows = _assert_all_compared(report, f"thesis Table 6 ({part})", expected)
        good = [r["deviation"] for i, r in rows.items() if "k=0.25" not in i or part == "approx"]
        assert max(good) < (0.0011 if part == "exact" else 0.003)


def test_tables_8_10_11(report):
    rows = _by_source(report, "thesis Table 8")
    assert len(rows) == len(tt.TABLE_8_N9) and all(r["deviation"] == 0 for r in rows)
    expected = {f"P[{j},{c}]": float(tt.TABLE_10[j, c]) for j in range(9) for c in range(9)}
    rows = _assert_all_compared(report, "thesis Table 10", expected)
    assert max(abs(r["deviation"]) for r in rows.values()) < 1e-4
    cols = ("B2", "B1", "B0", "G", "g0", "B2~", "B1~", "B0~", "G~")
    expected = {f"beta={b} {col}": v for b, row in tt.TABLE_11.items() for col, v in zip(cols, row)}
    rows = _assert_all_compared(report, "thesis Table 11", expected)
    assert max(abs(r["deviation"]) for r in rows.values()) < 0.003


def test_report_001_tables_2_and_4(report):
    for number, table, name in ((2, tt.REPORT_001_TABLE_2, "l_h"), (4, tt.REPORT_001_TABLE_4, "m_alpha")):
        expected = {}
        for k, (C, value) in table.items():
            expected[f"C({k:g})"] = tt.c(C)
            expected[f"{name}({k:g})"] = tt.c(value)
        rows = _assert_all_compared(report, f"report 001 Table {number}", expected)
        assert all(r["relative"] for r in rows.values())
        assert max(r["deviation"] for r in rows.values()) < 0.01          # three significant digits


def test_text_numbers_of_sections_3_3_and_4_1(report):
    rows = {c["item"]: c for c in _by_source(report, "thesis Section 3.3")}
    for name in ("one blade", "alternate"):
        for what in ("u_bar", "k"):
            row = rows[f"{name} 5 %: flutter {what} change (Table 11)"]
            assert abs(row["deviation"]) < 0.02                             # Table 11 reproduces Section 3.3
    assert "N = 5 one blade 5 %: flutter u_bar change (Table 2)" in rows
    assert any("omega_high" in i for i in rows) and any("I_ave" in i for i in rows)
    rows = {c["item"]: c for c in _by_source(report, "thesis Section 4.1")}
    assert abs(rows["minimum R/b, n = 1"]["deviation"]) < 0.05 and abs(rows["minimum R/b, n = 2"]["deviation"]) < 0.05
    assert abs(rows["half-power damping"]["deviation"]) < 0.15 * 0.0086
    # (4-2) for NASA Test Rotor 12 (R / b = 11), computed, as the thesis states it
    assert "n = 1 satisfies (4-2), n = 2 does not satisfy (4-2)" in report["text"]


def test_lost_tables_are_said_lost_and_computed(report):
    text = report["text"]
    for heading in ("Thesis Tables 3a-3c", "Thesis Table 7", "Thesis Table 9", "Thesis Table 12",
                    "Report 001 Table 1", "Report 001 Table 3"):
        line = next((ln for ln in text.splitlines() if ln.startswith("## " + heading)), None)
        assert line is not None and "lost" in line, heading
    section = text.split("## Thesis Table 7")[1].split("\n## ")[0]
    assert "| tuned |" in section and "| one blade |" in section              # computed mode content
    section = text.split("## Thesis Table 12")[1].split("\n## ")[0]
    assert "| 8 |" in section and "isolated airfoil" in section
    section = text.split("## Report 001 Table 3")[1].split("\n## ")[0]
    assert section.count("\n| 45 |") == 8


def test_every_figure_exists(report):
    assert set(report["figures"]) == set(FIGURES)
    for name in FIGURES:
        data = (report["dir"] / name).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10_000, name
        assert f"]({name})" in report["text"], name
    for fig in ("Figure 7", "Figure 9", "Figure 10", "Figure 12", "Figure 13", "Figure 15", "Figure 16",
                "Figure 23", "Figure 2", "Figure 4a", "Figure 5h", "Figure 6d", "Report 001 Figure 5",
                "Report 001 Figure 7", "Report 001 Figure 8"):
        assert any(fig in caption for caption in report["figures"].values()), fig


def test_summary_table(report):
    summary = report["summary"]["summary"]
    for source in ("thesis Table 1", "thesis Table 2", "thesis Table 3d (exact)", "thesis Tables 4a-4h (exact)",
                   "thesis Table 5 (fitted)", "thesis Table 6 (exact)", "thesis Table 8", "thesis Table 10",
                   "thesis Table 11", "report 001 Table 2", "report 001 Table 4"):
        assert summary[source]["compared"] > 0, source
        assert f"| {source} |" in report["text"]
    # entries lost in the scan are shown (toolkit value, 'lost') but not counted as compared
    lost = [c for c in report["comparisons"] if c["document"] is None]
    assert lost and all(c["deviation"] is None for c in lost)
    assert report["summary"]["compared"] == len(report["comparisons"]) - len(lost) > 1000
    assert sum(s["compared"] for s in summary.values()) == report["summary"]["compared"]
    assert summary["thesis Table 1"]["compared"] == 215                             # B1 at beta = 144 lost
    assert f"{report['summary']['compared']} printed numbers compared" in report["text"]
    assert np.isfinite(report["summary"]["seconds"])


def test_a_failing_section_fails_the_report_and_writes_nothing(tmp_path, monkeypatch):
    """Regression: an error in the forced-response figures was swallowed into a 'not drawn' note; now it
    fails the report (status 2 from the command) and nothing is left behind."""
    from rotor_ss.app import reproduce as rp

    def broken(w, ctx):
        raise ValueError("broken section")
    monkeypatch.setattr(rp, "_SECTIONS", (("Table 8", rp._table_8), ("broken", broken)))
    with pytest.raises(ValueError, match="broken section"):
        rp.reproduce(tmp_path / "report", show_progress=False)
    assert not list(tmp_path.iterdir())
    assert cli.main(["reproduce", "--out", str(tmp_path / "report")]) == 2
    assert not list(tmp_path.iterdir())
