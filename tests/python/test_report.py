"""The committed reproduction report (docs/reproduction.md, written by `cargo xtask demo`)
against the packed FMU of today: its Table 5 and its recomputed reductions must be what step4
gives now, to the printed precision, and the paper's surge ordering must hold in them."""

import re

import numpy as np
import pytest
import scenarios
from conftest import ROOT, simulate

REPORT = ROOT / "docs" / "reproduction.md"
README = ROOT / "README.md"
ALGORITHMS = list(scenarios.ALGORITHMS)
HEAD = ["Algorithm", "", "Surge (m)", "Sway (m)", "Heave (m)", "Roll (°)", "Pitch (°)", "Yaw (°)"]


@pytest.fixture(scope="module")
def report():
    if not REPORT.exists():
        pytest.fail(f"{REPORT} does not exist: run `cargo xtask demo`")
    return REPORT.read_text(encoding="utf-8")


def table_after(text, marker):
    """The Markdown table that follows `<!-- marker -->`: (header cells, body rows of cells)."""
    assert f"<!-- {marker} -->" in text, f"no table marked {marker}"
    rows = []
    for line in text.split(f"<!-- {marker} -->", 1)[1].strip().splitlines():
        if not line.startswith("|"):
            break
        rows.append([c.strip() for c in line.strip()[1:-1].split("|")])
    return rows[0], rows[2:]


def table5(text):
    """algorithm -> axis -> (max cell, min cell), as printed."""
    head, rows = table_after(text, "table5:ours")
    assert head == HEAD
    out, current = {}, None
    for cells in rows:
        current = cells[0] or current
        for axis, cell in zip(scenarios.AXES, cells[2:]):
            out.setdefault(current, {}).setdefault(axis, {})[cells[1]] = cell
    return {a: {ax: (b["max"], b["min"]) for ax, b in row.items()} for a, row in out.items()}


def close_to_printed(value, printed):
    """`value` rounds to `printed`: within half a unit of its last digit (plus float noise)."""
    digits = len(printed.split(".")[1]) if "." in printed else 0
    return abs(value - float(printed)) <= 0.5 * 10.0**-digits + 1e-9


@pytest.fixture(scope="module")
def measured(fmu_path):
    """algorithm -> axis -> (max, min) of step4 with the reproduction settings, m and deg."""
    out = {}
    for a in ALGORITHMS:
        r = simulate(fmu_path, a, "step4")
        out[a] = {}
        for ax in scenarios.AXES:
            x = np.asarray(r[f"platform.{ax}"], dtype=float)
            if ax in ("roll", "pitch", "yaw"):
                x = scenarios.deg(x)
            out[a][ax] = (float(x.max()), float(x.min()))
    return out


def test_the_report_lists_all_four_algorithms(report):
    assert list(table5(report)) == ALGORITHMS


@pytest.mark.parametrize("algorithm", ALGORITHMS)
def test_committed_table5_row_matches_the_fmu(report, measured, algorithm):
    printed = table5(report)[algorithm]
    for ax in scenarios.AXES:
        for value, text in zip(measured[algorithm][ax], printed[ax]):
            assert close_to_printed(value, text), (
                f"{algorithm} {ax}: the FMU gives {value:.4f}, docs/reproduction.md prints {text}; "
                "run `cargo xtask demo` and commit docs/"
            )


def test_committed_reductions_match_the_fmu(report, measured):
    """The 'ours' rows of the recomputed [P] §7 reductions."""
    head, rows = table_after(report, "reductions")
    others = head[1:]
    assert others == ["classical", "adaptive", "optimal"]
    ours = {r[0].strip("*").split(",")[0]: r[1:] for r in rows if r[0].endswith("ours**")}
    assert set(ours) == {"surge", "heave"}
    for q, cells in ours.items():
        cns = max(abs(v) for v in measured["cnsBased"][q])
        for other, cell in zip(others, cells):
            ref = max(abs(v) for v in measured[other][q])
            text = cell.strip("*")
            if ref == 0.0:
                assert text == "–", (q, other, text)
                continue
            printed = re.fullmatch(r"(-?\d+\.\d+) %", text)
            assert printed, (q, other, text)
            assert close_to_printed(100.0 * (ref - cns) / ref, printed.group(1)), (q, other, text)


def test_the_papers_surge_ordering_holds_in_the_committed_numbers(report):
    """[P] §5 and Table 5: cnsBased < adaptive < optimal < classical."""
    surge = {a: max(abs(float(c)) for c in row["surge"]) for a, row in table5(report).items()}
    assert surge["cnsBased"] < surge["adaptive"] < surge["optimal"] < surge["classical"], surge


def test_readme_shows_the_reports_table5(report):
    readme = README.read_text(encoding="utf-8")
    begin = "<!-- demo:table5 begin (cargo xtask demo writes this block) -->"
    assert begin in readme
    block = readme.split(begin, 1)[1].split("<!-- demo:table5 end -->", 1)[0].strip()
    ours = report.split("<!-- table5:ours -->", 1)[1].strip()
    assert block and ours.startswith(block), "README's Table 5 is not the report's: run `cargo xtask demo`"
    assert "docs/reproduction.md" in readme


def test_every_figure_of_the_report_and_the_readme_is_committed(report):
    for base, text in ((REPORT.parent, report), (ROOT, README.read_text(encoding="utf-8"))):
        images = re.findall(r"!\[[^\]]*\]\(([^)]+\.png)\)", text)
        assert images
        for src in images:
            path = base / src
            assert path.is_file(), f"{path} is missing"
            assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", path
