"""`cargo xtask assess --tradeoff`: what cnsMpc's perceived error without preview costs in quick
reversals (issue 21; docs/algorithms.md §12.9).

Without a preview the planner does not know whether a held cue ends slowly or is reversed at
once, and a tilt larger than the one it keeps by default is what a quicker reversal outruns. The
library has no quick reversal after a held cue; the S-bends of "Beyond the library"
(scenarios/generate.py, `PROBES`) have. This study runs cnsMpc without preview with the
parameters that buy a lower library error — the masking factor `cnsMpc.tilt.masking` and the
held-force share `cnsMpc.tilt.forceShare.*` — over the library's 27 runs and the 9 S-bend runs
(6-DOF, FD301, the user envelope), and writes for each variant the mean perceived specific-force
error, the runs meeting every target, and the largest wrong-way cue of the S-bends, with a figure
of one against the other (OUT/tradeoff.md, OUT/figures/tradeoff.png; with --docs
DOCS/tradeoff.md and DOCS/figures/tradeoff.png).
"""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import metrics  # noqa: E402

#: Issue 21's target for cnsMpc's mean perceived specific-force error without preview, m/s².
ISSUE_TARGET = 1.40

#: The variants: a label and the cnsMpc parameters set (the rest at the FMU's defaults).
VARIANTS = [
    ("defaults", {}),
    ("masking 0.6", {"cnsMpc.tilt.masking": 0.6}),
    ("masking 1.0", {"cnsMpc.tilt.masking": 1.0}),
    ("masking 1.2", {"cnsMpc.tilt.masking": 1.2}),
    ("share 0.05", {"cnsMpc.tilt.forceShare.roll": 0.05, "cnsMpc.tilt.forceShare.pitch": 0.05}),
    ("share 0.1", {"cnsMpc.tilt.forceShare.roll": 0.1, "cnsMpc.tilt.forceShare.pitch": 0.1}),
    ("share 0.2", {"cnsMpc.tilt.forceShare.roll": 0.2, "cnsMpc.tilt.forceShare.pitch": 0.2}),
    ("share 0.3", {"cnsMpc.tilt.forceShare.roll": 0.3, "cnsMpc.tilt.forceShare.pitch": 0.3}),
    ("masking 1.0, share 0.3", {"cnsMpc.tilt.masking": 1.0, "cnsMpc.tilt.forceShare.roll": 0.3,
                                "cnsMpc.tilt.forceShare.pitch": 0.3}),
]


def summary(library, probes):
    """One variant's row from its library metrics and its S-bend metrics (lists of the runs'
    metric dicts): mean perceived error, runs passing, largest S-bend wrong-way cue, S-bend
    runs within the wrong-way target, and the envelope and probe of that largest cue."""
    target = metrics.TARGETS["wrongWay"]
    worst = max(probes, key=lambda p: p[1]["wrongWay"])
    return {
        "error": sum(m["perceivedForceRms"] for m in library) / len(library),
        "passing": sum(bool(m["pass"]) for m in library),
        "runs": len(library),
        "sbend": worst[1]["wrongWay"],
        "sbend_at": worst[0],
        "sbend_within": sum(p[1]["wrongWay"] <= target for p in probes),
        "sbend_runs": len(probes),
    }


def run(fmu, envs, workers, base, work, run_library, library, probe_library):
    """{label: summary} of every variant (cnsMpc without preview)."""
    scen = library()
    probes = probe_library(work / "probes")
    rows = {}
    for n, (label, params) in enumerate(VARIANTS, 1):
        print(f"tradeoff: {n}/{len(VARIANTS)} {label}", flush=True)
        b = {**(base or {}), **params}
        lib, _ = run_library(fmu, ["cnsMpc"], envs, scen, workers, b, traces=False, quiet=True)
        pro, _ = run_library(fmu, ["cnsMpc"], envs, probes, workers, b, traces=False, quiet=True,
                             folder=work / "probes")
        rows[label] = summary(list(lib.values()), [((env, name), m) for (env, _, name), m in pro.items()])
    return rows


def figure(path, rows):
    """Library error against the S-bends' largest wrong-way cue, the two targets drawn."""
    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    target = metrics.TARGETS["wrongWay"]
    for label, r in rows.items():
        ok = r["passing"] == r["runs"]
        ax.plot(r["sbend"], r["error"], "o" if ok else "x", color="tab:blue" if ok else "tab:red", ms=8)
        ax.annotate(label, (r["sbend"], r["error"]), textcoords="offset points", xytext=(6, 4), fontsize=8)
    ax.axvline(target, color="0.4", ls="--", lw=1)
    ax.axhline(ISSUE_TARGET, color="0.4", ls=":", lw=1)
    ax.text(target, ax.get_ylim()[0], " S-bend wrong-way target", va="bottom", fontsize=8, color="0.3")
    ax.text(ax.get_xlim()[1], ISSUE_TARGET, "issue 21's target ", ha="right", va="bottom", fontsize=8, color="0.3")
    ax.set_xlabel("largest wrong-way cue in the 9 S-bend runs (m/s²)")
    ax.set_ylabel("mean perceived specific-force error, library (m/s²)")
    ax.set_title("cnsMpc without preview: library error against quick reversals\n"
                 "o every library target met on the 27 runs, x a target missed", fontsize=10)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def section(rows, command, figure_rel):
    """The Markdown of the study."""
    target = metrics.TARGETS["wrongWay"]
    lines = ["# cnsMpc without preview: the library's error against quick reversals", "",
             f"Written by `{command}` (tools/assess/tradeoff.py); docs/algorithms.md §12.9 explains the "
             "parameters, docs/assessment.md the S-bends (\"Beyond the library\") and the library.", "",
             "Without a preview the planner cannot tell a held cue that will end slowly from one about to "
             "be reversed: a larger sustained tilt lowers the library's error (which has no quick reversal "
             "after a held cue) and is what a quicker reversal outruns. Each row is cnsMpc without "
             "preview with the parameters named set, over the library's 27 runs and the 9 S-bend runs "
             "(6-DOF, FD301, the user envelope).", "",
             f"![library error against the S-bends' wrong-way cue]({figure_rel})", "",
             "| variant | mean perceived error, library (m/s²) | library runs meeting every target | "
             "largest S-bend wrong-way cue (m/s²) | where | S-bend runs within the wrong-way target |",
             "|---|---|---|---|---|---|"]
    for label, r in rows.items():
        err = f"**{r['error']:.3f}**" if r["error"] > ISSUE_TARGET else f"{r['error']:.3f}"
        sb = f"**{r['sbend']:.2f}**" if r["sbend"] > target else f"{r['sbend']:.2f}"
        env, name = r["sbend_at"]
        lines.append(f"| {label} | {err} | {r['passing']}/{r['runs']} | {sb} | {env} {name} | "
                     f"{r['sbend_within']}/{r['sbend_runs']} |")
    both = [label for label, r in rows.items()
            if r["error"] <= ISSUE_TARGET and r["passing"] == r["runs"] and r["sbend"] <= target]
    lines += ["", f"Bold: above issue 21's {ISSUE_TARGET:.2f} m/s², or above the wrong-way target of "
              f"{target} m/s². Variants meeting issue 21's target, every library target and the S-bends' "
              f"wrong-way target: {', '.join(both) if both else 'none'}."]
    return "\n".join(lines) + "\n"
