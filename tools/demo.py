"""The paper reproduced, from the packed FMU: `cargo xtask demo` runs this script.

It drives `MotionCueing.fmu` through fmpy on the named scenarios of docs/interface.md (`step4`,
`rampStepRamp2`) for the four algorithms and writes a report with the paper's numbers and ours
side by side:

- [P] Table 5 (the workspace of the 4 m/s² step) beside ours, the differences, and the
  reduction percentages of [P] §7 recomputed from our runs;
- figures in the manner of [P] Fig. 14 (platform motion, step4), Fig. 19 (platform motion of the
  VOR experiment) and Fig. 20 (VOR, vehicle side against simulator side, rampStepRamp2), and the
  VOR of each algorithm;
- the perception error (RMS and peak of `perception.error.*`) per algorithm and scenario;
- [P] Table 6 (VOR peaks) beside ours;
- where our numbers differ from the paper, and why (docs/algorithms.md §9);
- every parameter that differs from the paper or fills a gap in it, generated from the FMU's
  modelDescription.xml (the "[source: …]" suffix of each description), and the errata of [P]
  we resolved (docs/algorithms.md §9.5).

    python tools/demo.py --fmu target/fmu/MotionCueing.fmu --out target/demo [--docs docs]

writes OUT/report.md, OUT/report.html and OUT/figures/*.png; with --docs DIR it also writes
DIR/reproduction.md with DIR/figures/*.png, and refreshes the Table 5 block of README.md
between its `<!-- demo:table5 -->` markers.

The numbers quoted from [P] are in PAPER_* below, copied from the paper's text; every other
number in the report is measured by this script.
"""

import argparse
import html
import math
import os
import pathlib
import re
import shlex
import shutil
import sys
import time as clock

print("demo: loading numpy, matplotlib and fmpy (the first run also builds matplotlib's font cache)",
      file=sys.stderr, flush=True)

import matplotlib  # noqa: E402

matplotlib.use("Agg")

import fmpy  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from fmpy import read_model_description  # noqa: E402

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))

import scenarios  # noqa: E402
from scenarios import ALGORITHMS, AXES  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]

# --------------------------------------------------------------------------------------------
# Quoted from [P] ("Central Nervous System (CNS) Based Motion Control").

#: [P] Table 5, "Workspace form acceleration of 4 m/s2", as printed: algorithm -> axis ->
#: (max, min); axes the paper prints as "-" (no motion) are absent. Metres for surge, sway and
#: heave, degrees for roll, pitch and yaw.
PAPER_TABLE5_PRINTED = {
    "classical": {"surge": ("+2.10", "-2.10"), "heave": ("+0.20", "-0.81"), "pitch": ("+24.4", "-1.00")},
    "adaptive": {"surge": ("+0.18", "-0.18"), "heave": ("+0.03", "-0.82"), "pitch": ("+22.2", "0")},
    "optimal": {"surge": ("+1.20", "-1.20"), "heave": ("+0.35", "-0.39"), "pitch": ("+13.0", "-2.02")},
    "cnsBased": {"surge": ("+0.07", "-0.07"), "heave": ("+0.02", "-0.39"), "pitch": ("+22.5", "-0.21")},
}
PAPER_TABLE5 = {a: {ax: (float(hi), float(lo)) for ax, (hi, lo) in row.items()}
                for a, row in PAPER_TABLE5_PRINTED.items()}

#: [P] §7: "CNS-based motion control decreased surge motion up to 97.67%, 61.11% and 94.17%
#: compared to classical, adaptive and optimal washout filter ... On heave motion, CNS-based
#: motion control required distance equal to optimal washout filter but reduced distance up to
#: 51.19% and 52.44% compared to classical and adaptive washout filters".
PAPER_REDUCTION = {
    "surge": {"classical": 97.67, "adaptive": 61.11, "optimal": 94.17},
    "heave": {"classical": 51.19, "adaptive": 52.44, "optimal": 0.0},
}

#: [P] Table 6, "Maximum value of measured and estimated VOR" (°/s): (max, min).
PAPER_TABLE6 = {
    "estimated": (46.85, -66.81),
    "classical": (25.03, -32.08),
    "adaptive": (51.32, -53.55),
    "optimal": (34.89, -34.81),
    "cnsBased": (43.09, -53.70),
}

#: [P] §7: "the errors between measured VOR of classical, adaptive, optimal, CNS-based motion
#: and estimated VOR are 46.57%, 9.54%, 23.71% and 8.03%".
PAPER_VOR_ERROR = {"classical": 46.57, "adaptive": 9.54, "optimal": 23.71, "cnsBased": 8.03}

# --------------------------------------------------------------------------------------------
# Why our numbers differ, from docs/algorithms.md §9.

REASONS = {
    "classical": (
        "docs/algorithms.md §9.1: with [P] Table 3 (ζ = 0.75, ω_n = 1 rad/s), unity scale, the "
        "Reid–Nahon attitude feedback and the small-angle tilt give the numbers above. "
        "[P]'s +24.4/−1.00° and +0.20/−0.81 m are matched better by ζ = 0.7 (+24.4/−1.1°, "
        "+0.21/−0.81 m on this FMU, the variants of docs/algorithms.md §9.0), so [P] probably "
        "ran with a damping other than its Table 3 prints; we keep Table 3."
    ),
    "adaptive": (
        "docs/algorithms.md §9.2: [P] gives no adaptive weights or initial values; our calibration "
        "(d = 1.5, e = 1, P_λ = 1, P_γ = 2, every W, G, ρ = 1, heave k = (0, 1, 1.5) with λ_z "
        "frozen) gives the numbers above."
    ),
    ("optimal", "pitch"): (
        "Pitch: the same weights reproduce the surge but give about 1° more pitch; the tilt is "
        "held long, set by the 80 s canal-adaptation pole (§9.3)."
    ),
    ("optimal", "heave"): (
        "Heave: the linear pitch/surge LQ produces none (§9.3). [P]'s +0.35/−0.39 m "
        "presumably comes from feeding the tilt-induced a_I,z through a heave channel, as in "
        "the classical design, whose form [P] does not give (open issue). Our heave channel "
        "(a one-axis LQ on the heave otolith, our design) is driven by the vehicle's vertical "
        "specific force only, which step4 leaves at zero."
    ),
    "optimal": (
        "docs/algorithms.md §9.3: [P] gives no LQ weights; ours are the calibration of §4.3 "
        "(Q = diag(5, 1), R = diag(1, 3), R_d = diag(0.1, 3, 1), γ = 0.3, K'_OTO = 1), chosen "
        "to reproduce [P]'s surge."
    ),
    "cnsBased": (
        "docs/algorithms.md §9.4 and §5.2: [P]'s Table 2 (its CNS parameters) is missing, so the "
        "observer gains it used are unknown. With the Merfeld-lab gains (Rader, Oman and "
        "Merfeld 2009; our default) and the §5.4 wiring give the numbers above; the MIT Observer "
        "gains give ±0.11 m surge and −0.64 m heave on this FMU (the variants of "
        "docs/algorithms.md §9.0). Neither set reaches [P]'s ±0.07 m and −0.39 m."
    ),
}

VOR_REASON = (
    "docs/algorithms.md §5.3 and §9.5 item 10: for a longitudinal input with the target straight "
    "ahead the translational VOR v̂ × p̂ is zero (v̂ is parallel to p̂), so the model's VOR "
    "comes from rotation alone: on the vehicle side the small false pitch rate of the "
    "somatogravic illusion, on the simulator side the platform's tilt rate. [P]'s ≈ 50 °/s "
    "cannot be explained by the model for these inputs; [P] does not say how its estimated VOR "
    "was computed, nor which eye axis it measured."
)

#: docs/algorithms.md §9.5, with how the FMU resolves each item (hand-written).
ERRATA = [
    ("Eq. 4 uses atan and gives no signs.",
     "`classical.tilt.law` offers small angle (default: it matches Table 5, §9.1), asin and "
     "[P]'s atan; signs follow the frames of docs/interface.md."),
    ("Eq. 8: read \"f_I^s\" as f_I^x.", "Implemented as f_I^x (src/washout/adaptive.rs)."),
    ("Eq. 16: read a_I^z, not a_I^x. Eq. 17: read λ_z, not δ_z.",
     "The heave mode uses a_I^z and λ_z (src/washout/adaptive.rs, `adaptive.z.*`)."),
    ("Eq. 28: the (2,2) block of A should be A_d.",
     "The augmented plant has A_d in its (2,2) block (src/washout/optimal.rs)."),
    ("Eq. 33: the gain row should be [K1 K2 K3].",
     "K = R̄⁻¹(BᵀP + Nᵀ) = [K1 K2 K3] (src/washout/optimal.rs)."),
    ("Table 4: τ_1 = 5.37 should be 5.73; τ_2 = 0.05 (yaw) should be 0.005; K'_OTO is "
     "unexplained.",
     "`optimal.*.canal.tau1` = 5.73 s, `optimal.yaw.canal.tau2` = 0.005 s; "
     "`optimal.*.otolith.kPrime` = 1, because the printed 0.0032 makes the design produce no "
     "motion (docs/algorithms.md §4.1)."),
    ("Table 3: the rows are misaligned (the adaptive and CNS rows list \"2nd LP ζ: –\").",
     "Read as ζ = 0.75, ω_n = 1 rad/s for the adaptive filters' second-order part: "
     "`adaptive.*.d` = 2ζω_n = 1.5, `adaptive.*.e` = ω_n² = 1."),
    ("The step duration is not given; a release is needed to get −2.10 m surge.",
     "Scenario step4 of docs/interface.md: 4 m/s² on [1 s, 21 s), 40 s."),
    ("The ramp durations of the 2 m/s² ramp-step-ramp (Fig. 15) are not given.",
     "Scenario rampStepRamp2 of docs/interface.md: 1 s ramps, held 2 m/s² from 2 s to 6 s."),
    ("The Table 6 VOR magnitudes (≈ 50 °/s) cannot be explained by the model for these inputs.",
     "Reported as a difference, below; not calibrated away."),
]

# --------------------------------------------------------------------------------------------

#: Every algorithm of the FMU, in the order of its enumeration (modelDescription/), and those of
#: them that [P] has numbers for (compared with its tables); the others (mpc, issue 13, and any
#: added later) get rows of our own, with no paper numbers.
ALL = list(ALGORITHMS)
ALGS = [a for a in ALL if a in PAPER_TABLE5]
#: matplotlib's tab10 palette, one colour per algorithm in the enumeration's order.
PALETTE = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
           "#bcbd22", "#17becf")
COLOURS = {a: PALETTE[i % len(PALETTE)] for i, a in enumerate(ALL)}
UNITS = {"surge": "m", "sway": "m", "heave": "m", "roll": "°", "pitch": "°", "yaw": "°"}
ANGLES = ("roll", "pitch", "yaw")
ERRORS = ("specificForce", "angularVelocity", "vor")
PERCEPTION = [f"perception.{s}.{q}.{c}" for s in ("vehicle", "simulator")
              for q in ("angularVelocity", "specificForce", "vor") for c in "xyz"]
PERCEPTION += [f"perception.{s}.tilt.{c}" for s in ("vehicle", "simulator") for c in ("roll", "pitch")]
OUTPUTS = ([f"platform.{a}" for a in AXES] + PERCEPTION + [f"perception.error.{e}" for e in ERRORS]
           + ["fd301.heave", "fd301.roll", "fd301.pitch"])
DIGITS = 2  # decimals of Table 5 (the paper prints 2 for metres, 1 or 2 for degrees)
README_BEGIN = "<!-- demo:table5 begin (cargo xtask demo writes this block) -->"
README_END = "<!-- demo:table5 end -->"


# ---------------------------------------------------------------------------- simulation


def full_input(md, scenario):
    """The scenario's input table with every input of the FMU as a column (the others 0), so
    fmpy has nothing to warn about."""
    table = scenarios.scenario_input(scenario)
    names = [v.name for v in md.modelVariables if v.causality == "input"]
    out = np.zeros(table.shape, dtype=[("time", np.float64)] + [(n, np.float64) for n in names])
    for name in table.dtype.names:
        out[name] = table[name]
    return out


def simulate(fmu, md, algorithm, scenario, settings):
    values = dict(settings)
    values["algorithm"] = ALGORITHMS[algorithm]
    return fmpy.simulate_fmu(
        fmu,
        fmi_type="CoSimulation",
        start_values=values,
        input=full_input(md, scenario),
        stop_time=scenarios.stop_time(scenario),
        step_size=scenarios.STEP,
        output_interval=scenarios.STEP,
        output=OUTPUTS,
    )


def fd301_moves(result):
    return max(float(np.max(np.abs(result[f"fd301.{a}"]))) for a in ("heave", "roll", "pitch")) > 1e-9


def run_all(fmu, md, log, simulate=simulate):
    """step4 with the reproduction settings; rampStepRamp2 with the experiment settings, on the
    FD301 when `fd301.enabled` takes effect, else on the 6-DOF platform. Every simulation is
    announced before it starts, numbered out of the total, with the time it took after it.

    The total is 2 x the algorithms: the FD301 probe (rampStepRamp2 cnsBased with fd301.enabled)
    is the cnsBased run of rampStepRamp2 when the FD301 moves. Only an FMU whose FD301 does not
    move needs one more, the cnsBased run on the 6-DOF platform: the log says so when the probe
    shows it, before that run, and counts on to the new total."""
    total = 2 * len(ALL)
    done = [0]

    def run(what, algorithm, scenario, settings):
        done[0] += 1
        log(f"simulation {done[0]}/{total}: {what}")
        t0 = clock.monotonic()
        r = simulate(fmu, md, algorithm, scenario, settings)
        log(f"  done in {clock.monotonic() - t0:.1f} s")
        return r

    step4 = {}
    for a in ALL:
        step4[a] = run(f"step4 {a}", a, "step4", scenarios.reproduction_settings())
    try:
        probe = run("rampStepRamp2 cnsBased with fd301.enabled = true (does the FMU drive the FD301?)",
                    "cnsBased", "rampStepRamp2", scenarios.experiment_settings(fd301=True))
        on_fd301 = fd301_moves(probe)
    except Exception as e:  # an FMU that refuses the parameter: no FD301
        log(f"  fd301.enabled refused: {e}")
        probe, on_fd301 = None, False
    if on_fd301:
        log("  FD301 drives: the probe is the rampStepRamp2 cnsBased run")
    else:
        total += 1
        log(f"  FD301 does not move: running on the 6-DOF platform, cnsBased once more: {total} simulations in all")
    ramp = {}
    for a in ALL:
        if on_fd301 and a == "cnsBased":
            ramp[a] = probe
            continue
        ramp[a] = run(f"rampStepRamp2 {a}", a, "rampStepRamp2", scenarios.experiment_settings(fd301=on_fd301))
    return step4, ramp, on_fd301


# ---------------------------------------------------------------------------- numbers


def signal(r, axis):
    x = np.asarray(r[f"platform.{axis}"], dtype=float)
    return np.degrees(x) if axis in ANGLES else x


def excursions(runs):
    """algorithm -> axis -> (max, min), metres and degrees."""
    return {a: {ax: (float(signal(r, ax).max()), float(signal(r, ax).min())) for ax in AXES}
            for a, r in runs.items()}


def peak(bounds):
    return max(abs(bounds[0]), abs(bounds[1]))


def reduction(other, cns):
    """[P] §7's measure: how much smaller the CNS-based excursion is, in % of the other's."""
    return None if other <= 0 else 100.0 * (other - cns) / other


def fmt(v, digits=DIGITS, sign=True):
    """A signed fixed-point number; values that round to zero print as 0.00 (no −0.00)."""
    s = f"{v:+.{digits}f}" if sign else f"{v:.{digits}f}"
    if float(s) == 0.0:
        return f"{0:.{digits}f}"
    return s


def pct(v):
    return "–" if v is None else f"{v:.2f} %"


def rms(x):
    x = np.asarray(x, dtype=float)
    return float(np.sqrt(np.mean(x * x)))


def vor_deg(r, side, c="y"):
    return np.degrees(np.asarray(r[f"perception.{side}.vor.{c}"], dtype=float))


# ---------------------------------------------------------------------------- figures


def style():
    matplotlib.rcdefaults()
    plt.rcParams.update({
        "font.family": "DejaVu Sans",
        "font.size": 10,
        "axes.titlesize": 11,
        "axes.grid": True,
        "grid.alpha": 0.3,
        "lines.linewidth": 1.4,
        "legend.fontsize": 9,
        "figure.dpi": 100,
        "savefig.dpi": 100,
        "svg.hashsalt": "MotionCueing",
        "path.simplify": True,
    })


def save(fig, path):
    fig.savefig(path, metadata={"Software": None})
    plt.close(fig)


def time(r):
    return np.asarray(r["time"], dtype=float)


def figure_platform(runs, axes, title, path, source=None):
    fig, panels = plt.subplots(len(axes), 1, figsize=(9, 2.3 * len(axes) + 0.6), sharex=True)
    for ax_name, p in zip(axes, panels):
        still = True
        for a, r in runs.items():
            y = source(r, ax_name) if source else signal(r, ax_name)
            p.plot(time(r), y, color=COLOURS[a], label=a)
            still = still and not np.any(y)
        p.set_ylabel(f"{ax_name} ({UNITS[ax_name]})")
        if still:
            p.set_ylim(-1, 1)
            p.text(0.5, 0.7, f"no {ax_name} for any algorithm (exactly 0)", transform=p.transAxes,
                   ha="center", color="0.35")
    panels[0].legend(loc="upper right", ncol=4)
    panels[-1].set_xlabel("time (s)")
    fig.suptitle(title)
    fig.tight_layout()
    save(fig, path)


def figure_fig20(ramp, on_fd301, path):
    """[P] Fig. 20: the estimated VOR (vehicle side) against the VOR on the simulator, per
    algorithm. Upper panel the whole range; lower panel the range of the vehicle side."""
    platform = "FD301" if on_fd301 else "6-DOF platform (FD301 not available in this FMU)"
    fig, (top, low) = plt.subplots(2, 1, figsize=(9, 6.6), sharex=True)
    any_run = next(iter(ramp.values()))
    veh = vor_deg(any_run, "vehicle")
    for p in (top, low):
        for a, r in ramp.items():
            p.plot(time(r), vor_deg(r, "simulator"), color=COLOURS[a], label=f"simulator side, {a}")
        p.plot(time(any_run), veh, color="black", linestyle="--", linewidth=1.8,
               label="vehicle side (the car)")
        p.set_ylabel("vertical VOR (°/s)")
    span = max(1.0, 2.5 * float(np.max(np.abs(veh))))
    low.set_ylim(-span, span)
    low.set_title("zoom on the vehicle-side range", fontsize=10)
    top.legend(loc="upper right", fontsize=8)
    low.set_xlabel("time (s)")
    fig.suptitle(f"After [P] Fig. 20: VOR, vehicle side against simulator side\n"
                 f"rampStepRamp2 (2 m/s² ramp-step-ramp), {platform}")
    fig.tight_layout()
    save(fig, path)


def figure_vor_per_algorithm(ramp, on_fd301, path):
    platform = "FD301" if on_fd301 else "6-DOF platform"
    fig, panels = plt.subplots(2, 2, figsize=(10, 6.6), sharex=True)
    names = {"x": "torsional (x)", "y": "vertical (y)", "z": "horizontal (z)"}
    for (a, r), p in zip(ramp.items(), panels.flat):
        for c, shade in (("y", 1.0), ("x", 0.55), ("z", 0.3)):
            veh, sim = vor_deg(r, "vehicle", c), vor_deg(r, "simulator", c)
            if max(np.max(np.abs(veh)), np.max(np.abs(sim))) < 1e-6 and c != "y":
                continue
            p.plot(time(r), sim, color=COLOURS[a], alpha=shade, label=f"simulator, {names[c]}")
            p.plot(time(r), veh, color="black", alpha=shade, linestyle="--", label=f"vehicle, {names[c]}")
        p.set_title(a)
        p.set_ylabel("VOR (°/s)")
        p.legend(loc="upper right", fontsize=8)
    for p in panels[-1]:
        p.set_xlabel("time (s)")
    fig.suptitle(f"VOR of each algorithm, vehicle side (dashed) against simulator side\n"
                 f"rampStepRamp2, {platform}; components that stay at 0 are not drawn")
    fig.tight_layout()
    save(fig, path)


def figure_perception_error(step4, path):
    fig, panels = plt.subplots(3, 1, figsize=(9, 7.5), sharex=True)
    labels = {"specificForce": ("specific force", "m/s²", 1.0),
              "angularVelocity": ("angular velocity", "°/s", 180 / math.pi),
              "vor": ("VOR", "°/s", 180 / math.pi)}
    for e, p in zip(ERRORS, panels):
        name, unit, k = labels[e]
        for a, r in step4.items():
            p.plot(time(r), k * np.asarray(r[f"perception.error.{e}"]), color=COLOURS[a], label=a)
        p.set_ylabel(f"{name} error ({unit})")
        p.set_yscale("symlog", linthresh=0.1 if e == "specificForce" else 1.0)
    panels[0].legend(loc="upper right", ncol=4)
    panels[-1].set_xlabel("time (s)")
    fig.suptitle("Perception error, |simulator side − vehicle side| of the CNS estimates\n"
                 "step4, reproduction settings (symmetric-log axes)")
    fig.tight_layout()
    save(fig, path)


def make_figures(step4, ramp, on_fd301, outdir):
    style()
    figdir = outdir / "figures"
    figdir.mkdir(parents=True, exist_ok=True)
    sub = "step4 (4 m/s² on [1 s, 21 s)), reproduction settings"
    figures = {
        "fig14_translations.png": lambda p: figure_platform(
            step4, ("surge", "sway", "heave"),
            f"After [P] Fig. 14(a): platform translations\n{sub}", p),
        "fig14_rotations.png": lambda p: figure_platform(
            step4, ANGLES, f"After [P] Fig. 14(b): platform rotations\n{sub}", p),
        "fig19_positions.png": lambda p: figure_platform(
            ramp, ("heave", "roll", "pitch") if on_fd301 else ("surge", "heave", "pitch"),
            "After [P] Fig. 19: platform motion of the VOR experiment\nrampStepRamp2, "
            + ("FD301 commands fd301.*" if on_fd301 else "6-DOF platform (FD301 not available)"),
            p, source=(lambda r, ax: np.degrees(r[f"fd301.{ax}"]) if ax in ANGLES else r[f"fd301.{ax}"])
            if on_fd301 else None),
        "fig20_vor.png": lambda p: figure_fig20(ramp, on_fd301, p),
        "vor_per_algorithm.png": lambda p: figure_vor_per_algorithm(ramp, on_fd301, p),
        "perception_error_step4.png": lambda p: figure_perception_error(step4, p),
    }
    for name, draw in figures.items():
        draw(figdir / name)
    return list(figures)


# ---------------------------------------------------------------------------- the report


class Report:
    """Blocks rendered both as Markdown and as self-contained HTML."""

    def __init__(self):
        self.blocks = []

    def h(self, level, text):
        self.blocks.append(("h", level, text))

    def p(self, text):
        self.blocks.append(("p", text))

    def ul(self, items):
        self.blocks.append(("ul", list(items)))

    def table(self, head, rows, marker=None):
        self.blocks.append(("table", head, rows, marker))

    def img(self, src, alt):
        self.blocks.append(("img", src, alt))

    def code(self, text):
        self.blocks.append(("code", text))

    @staticmethod
    def md_table(head, rows):
        lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
        lines += ["| " + " | ".join(r) + " |" for r in rows]
        return "\n".join(lines)

    def markdown(self):
        out = []
        for b in self.blocks:
            if b[0] == "h":
                out.append("#" * b[1] + " " + b[2])
            elif b[0] == "p":
                out.append(b[1])
            elif b[0] == "ul":
                out.append("\n".join(f"- {i}" for i in b[1]))
            elif b[0] == "table":
                t = self.md_table(b[1], b[2])
                out.append(f"<!-- {b[3]} -->\n{t}" if b[3] else t)
            elif b[0] == "img":
                out.append(f"![{b[2]}]({b[1]})")
            elif b[0] == "code":
                out.append(f"```text\n{b[1]}\n```")
        return "\n\n".join(out) + "\n"

    @staticmethod
    def inline(text):
        """Markdown's `code`, **bold**, *italic* and [links](url) as HTML (code spans first)."""
        parts = re.split(r"(`[^`]+`)", text)
        out = []
        for k, part in enumerate(parts):
            if k % 2:
                out.append(f"<code>{html.escape(part[1:-1], quote=False)}</code>")
                continue
            t = html.escape(part, quote=False)
            t = re.sub(r"\*\*([^*]+)\*\*", r"<strong>\1</strong>", t)
            t = re.sub(r"\*([^*\s][^*]*)\*", r"<em>\1</em>", t)
            t = re.sub(r"\[([^\]]+)\]\(([^)\s]+)\)", r'<a href="\2">\1</a>', t)
            out.append(t)
        return "".join(out)

    def html(self, title):
        out = [
            "<!DOCTYPE html>",
            '<html lang="en"><head><meta charset="utf-8">',
            f"<title>{html.escape(title)}</title>",
            "<style>body{font-family:sans-serif;max-width:72em;margin:2em auto;padding:0 1em;"
            "line-height:1.45}table{border-collapse:collapse;margin:1em 0}"
            "td,th{border:1px solid #bbb;padding:.25em .6em;text-align:right}"
            "td:first-child,th:first-child{text-align:left}th{background:#eee}"
            "img{max-width:100%;border:1px solid #ddd}code{background:#f4f4f4;padding:0 .2em}"
            "pre{background:#f4f4f4;padding:.6em;overflow-x:auto}</style>",
            "</head><body>",
        ]
        for b in self.blocks:
            if b[0] == "h":
                out.append(f"<h{b[1]}>{self.inline(b[2])}</h{b[1]}>")
            elif b[0] == "p":
                out.append(f"<p>{self.inline(b[1])}</p>")
            elif b[0] == "ul":
                out.append("<ul>" + "".join(f"<li>{self.inline(i)}</li>" for i in b[1]) + "</ul>")
            elif b[0] == "table":
                head = "".join(f"<th>{self.inline(c)}</th>" for c in b[1])
                rows = "".join("<tr>" + "".join(f"<td>{self.inline(c)}</td>" for c in r) + "</tr>"
                               for r in b[2])
                out.append(f"<table><thead><tr>{head}</tr></thead><tbody>{rows}</tbody></table>")
            elif b[0] == "img":
                out.append(f'<p><img src="{html.escape(b[1])}" alt="{html.escape(b[2])}"></p>')
            elif b[0] == "code":
                out.append(f"<pre>{html.escape(b[1])}</pre>")
        out.append("</body></html>")
        return "\n".join(out) + "\n"


TABLE5_HEAD = ["Algorithm", "", "Surge (m)", "Sway (m)", "Heave (m)", "Roll (°)", "Pitch (°)", "Yaw (°)"]


def table5_rows(cells, algs=None):
    """cells(algorithm, axis, i) -> text, i = 0 (max) or 1 (min); the paper's layout."""
    rows = []
    for a in algs or ALGS:
        for i, bound in enumerate(("max", "min")):
            rows.append([a if i == 0 else "", bound] + [cells(a, ax, i) for ax in AXES])
    return rows


def relative(path):
    """A path relative to the workspace root when inside it (symbolic links kept)."""
    p = pathlib.Path(os.path.abspath(path))
    try:
        return str(p.relative_to(ROOT))
    except ValueError:
        return str(p)


def command_line(argv):
    exe = relative(sys.executable)
    exe = exe if not exe.startswith("/") else "python"
    args = []
    it = iter(argv)
    for a in it:
        if a in ("--fmu", "--out", "--docs"):
            args += [a, relative(next(it))]
        else:
            args.append(a)
    return " ".join(shlex.quote(x) for x in [exe, "tools/demo.py"] + args)


def source_of(v):
    d = v.description or ""
    i = d.find(" [source: ")
    if i < 0 or not d.endswith("]"):
        return None
    return d[i + len(" [source: "):-1]


def display_value(v, md):
    """A parameter's start value in its display unit (degrees for angles)."""
    if v.type == "Boolean":
        return str(v.start).lower()
    if v.type in ("Enumeration", "Integer"):
        return str(v.start)
    if v.type == "String":
        return repr(v.start or "")
    value, unit = float(v.start), v.unit or ""
    text = f"{value:.6g} {unit}" if unit and unit != "1" else f"{value:.6g}"
    if v.displayUnit and (unit == "rad" or unit.startswith("rad/")):
        for u in md.unitDefinitions:
            if u.name == v.unit:
                for d in u.displayUnits:
                    if d.name == v.displayUnit:
                        text += f" ({value * d.factor + d.offset:.6g} {d.name})"
    return text


CALIBRATION = re.compile(r"calibrat|inference|our choice|our default|our design", re.IGNORECASE)
ERRATUM = re.compile(r"typo|prints", re.IGNORECASE)


def parameter_sections(md):
    """Parameters grouped by kind of source, then by source text."""
    kinds = {"erratum": {}, "calibration": {}, "other": {}}
    from_paper = []
    for v in md.modelVariables:
        if v.causality != "parameter":
            continue
        src = source_of(v)
        if src is None:
            continue
        if ERRATUM.search(src):
            kind = "erratum"
        elif CALIBRATION.search(src):
            kind = "calibration"
        elif not src.startswith("[P]"):
            kind = "other"
        else:
            from_paper.append(v.name)
            continue
        kinds[kind].setdefault(src, []).append(f"`{v.name}` = {display_value(v, md)}")
    return kinds, from_paper


def build_report(md, fmu, argv, step4, ramp, on_fd301, figures):
    ours = excursions(step4)
    r = Report()
    title = "The paper reproduced: Table 5, Figs 14 and 20 and the VOR comparison, from the packed FMU"
    r.h(1, title)
    r.p(f"FMU `{pathlib.Path(fmu).name}`: GUID `{md.guid}`, version {md.version}, FMI {md.fmiVersion}. "
        f"Driven through fmpy {fmpy.__version__} (`fmpy.simulate_fmu`, co-simulation, communication "
        f"step and output interval {scenarios.STEP * 1000:g} ms). Produced by `cargo xtask demo`, which "
        f"builds the FMU and runs:")
    r.code(command_line(argv))
    r.p("[P] is the paper *Central Nervous System (CNS) Based Motion Control*; its numbers below "
        "are quoted from its text. Every other number is measured by that command on that FMU; "
        "`tests/python/test_report.py` reruns step4 and checks the committed Table 5 against the "
        "FMU. The reasons given for differences are those of [algorithms.md](algorithms.md) §9 "
        "(the reproduction notes); the bibliography is [references.md](references.md).")

    # ---- runs
    r.h(2, "Runs")
    rep = scenarios.reproduction_settings()
    r.ul([
        "**step4**: `vehicle.acceleration.x` = 4 m/s² on [1 s, 21 s), 0 elsewhere, 40 s (the paper's "
        "Fig. 13 with the release of §9.5 item 8). Reproduction settings of docs/interface.md: "
        f"`frame` = aerospace, every `platform.limit.*` (positions, velocities, accelerations) = "
        f"{rep['platform.limit.surge']:g}, `tilt.rateLimit` = {rep['tilt.rateLimit']:g} rad/s: the "
        "runs measure the workspace each algorithm needs. Every other algorithm parameter is the "
        "paper's, from the preset `presets/paper.ssv` (an SSP parameter-value file, also in the "
        "FMU's `resources/`).",
        "**rampStepRamp2**: `vehicle.acceleration.x` 0 until 1 s, linear to 2 m/s² at 2 s, held to "
        "6 s, linear to 0 at 7 s, 20 s (the paper's Fig. 15, the VOR experiment). Settings: "
        "`frame` = aerospace, `tilt.rateLimit` = 100 rad/s (the paper's filters have no rate "
        "limit), the algorithm parameters of `presets/paper.ssv`, and the platform's own envelope: "
        + ("**on the FD301** (`fd301.enabled` = true, `fd301.limit.*` defaults), as in the paper."
           if on_fd301 else
           "**on the 6-DOF platform** with the default `platform.limit.*`. The paper ran this "
           "experiment on the Force Dynamics 301 (heave, roll and pitch only), but this FMU does "
           "not drive the FD301 yet: with `fd301.enabled` = true its `fd301.*` outputs stay at 0. "
           "The demo detects the FD301 (it checks that `fd301.*` move) and uses it as soon as "
           "the FMU supports it."),
        "Algorithms: " + ", ".join(f"`{a}` ({n})" for a, n in ALGORITHMS.items()) + ".",
    ])

    # ---- Table 5
    r.h(2, "Table 5: the workspace of the 4 m/s² step")
    r.p("Largest (max) and smallest (min) platform excursion over the whole run, step4, "
        "aerospace axes (a forward acceleration tilts the driver back: positive pitch).")
    r.h(3, "Ours")
    r.table(TABLE5_HEAD, table5_rows(lambda a, ax, i: fmt(ours[a][ax][i]), ALL), marker="table5:ours")
    r.h(3, "[P] Table 5, as printed")
    def paper_cell(a, ax, i):
        b = PAPER_TABLE5_PRINTED[a].get(ax)
        return "–" if b is None else b[i]

    r.table(TABLE5_HEAD, table5_rows(paper_cell))
    r.h(3, "Difference, ours − [P]")

    def diff_cell(a, ax, i):
        b = PAPER_TABLE5[a].get(ax)
        return "–" if b is None else fmt(ours[a][ax][i] - b[i])

    r.table(TABLE5_HEAD, table5_rows(diff_cell))
    r.p("\"–\": [P] prints no motion. In our runs sway, roll and yaw stay at "
        + ("exactly 0 for every algorithm." if all(peak(ours[a][ax]) == 0.0 for a in ALGS for ax in ("sway", "roll", "yaw"))
           else "at most " + fmt(max(peak(ours[a][ax]) for a in ALGS for ax in ("sway", "roll", "yaw")), 4, False) + "."))

    # ---- reductions and ordering
    r.h(3, "The reductions of [P] §7, recomputed")
    r.p("Reduction = (peak of the other algorithm − peak of cnsBased) / peak of the other, with "
        "peak = max(|max|, |min|): the measure that reproduces [P]'s 61.11 %, 94.17 % and 52.44 % "
        "from its own Table 5.")
    rows = []
    for q in ("surge", "heave"):
        printed = PAPER_REDUCTION[q]
        from_table = {o: reduction(peak(PAPER_TABLE5[o][q]), peak(PAPER_TABLE5["cnsBased"][q]))
                      for o in ("classical", "adaptive", "optimal")}
        from_ours = {o: reduction(peak(ours[o][q]), peak(ours["cnsBased"][q])) for o in ("classical", "adaptive", "optimal")}
        rows.append([f"{q}, [P] §7 as printed"] + [pct(printed[o]) for o in from_table])
        rows.append([f"{q}, from [P] Table 5"] + [pct(from_table[o]) for o in from_table])
        rows.append([f"**{q}, ours**"] + [f"**{pct(from_ours[o])}**" for o in from_ours])
    r.table(["cnsBased smaller than", "classical", "adaptive", "optimal"], rows, marker="reductions")
    notes = [
        "[P] prints 97.67 % against classical; its own Table 5 (0.07 against 2.10 m) gives 96.67 %: "
        "a slip in the paper's arithmetic.",
        "[P]'s heave 51.19 % against classical corresponds to a classical heave of 0.80 m, not the "
        "0.81 m of its Table 5 (51.85 %); \"equal to optimal\" is its 0 %.",
    ]
    if peak(ours["optimal"]["heave"]) == 0.0:
        notes.append("Our optimal run has no heave (see below), so there is no heave reduction to "
                     "compute against it (–).")
    r.ul(notes)
    s = {a: peak(ours[a]["surge"]) for a in ALGS}
    holds = s["cnsBased"] < s["adaptive"] < s["optimal"] < s["classical"]
    r.p(f"**Surge workspace ordering of [P]**, cnsBased < adaptive < optimal < classical: "
        f"{'**holds**' if holds else '**does not hold**'} in our runs "
        f"({s['cnsBased']:.3f} < {s['adaptive']:.3f} < {s['optimal']:.3f} < {s['classical']:.3f} m).")

    # ---- Fig 14
    r.h(2, "Figure 14: platform motion on step4")
    r.img("figures/fig14_translations.png", "Platform translations of the algorithms, step4")
    r.img("figures/fig14_rotations.png", "Platform rotations of the algorithms, step4")

    # ---- perception error
    r.h(2, "Perception error")
    r.p("The CNS observer runs on the vehicle's motion (what the driver would feel in the car) and "
        "on the motion the platform produces at the driver's head (what the driver feels in the "
        "simulator), whatever the algorithm; `perception.error.*` are the norms of the differences "
        "of the estimates: the objective measure [P] argues for. RMS and peak over the whole run.")
    for name, runs, what in (("step4", step4, "reproduction settings"),
                             ("rampStepRamp2", ramp, "FD301" if on_fd301 else "6-DOF platform")):
        r.h(3, f"{name} ({what})")
        rows = []
        for a in ALL:
            row = [a]
            for e in ERRORS:
                x = np.asarray(runs[a][f"perception.error.{e}"], dtype=float)
                k = 1.0 if e == "specificForce" else 180 / math.pi
                row += [f"{k * rms(x):.3f}", f"{k * float(np.max(np.abs(x))):.3f}"]
            rows.append(row)
        r.table(["algorithm", "specific force RMS (m/s²)", "peak (m/s²)", "angular velocity RMS (°/s)",
                 "peak (°/s)", "VOR RMS (°/s)", "peak (°/s)"], rows, marker=f"perception:{name}")
    r.img("figures/perception_error_step4.png", "Perception errors against time, step4")
    best = {e: min(ALL, key=lambda a: rms(step4[a][f"perception.error.{e}"])) for e in ERRORS}
    omega_peak = {a: math.degrees(float(np.max(step4[a]["perception.error.angularVelocity"]))) for a in ALL}
    tilt_rate = {a: math.degrees(float(np.max(np.abs(np.diff(step4[a]["platform.pitch"]))))) / scenarios.STEP
                 for a in ALL}
    r.p("Lowest RMS error on step4: specific force " + f"`{best['specificForce']}`, angular velocity "
        f"`{best['angularVelocity']}`, VOR `{best['vor']}`. Peak platform pitch rate on step4: "
        + ", ".join(f"{a} {tilt_rate[a]:.0f} °/s" for a in ALL) + "; the largest angular-velocity "
        f"error is {max(omega_peak.values()):.0f} °/s ({max(ALL, key=omega_peak.get)}). A tilt "
        "faster than the canals' threshold is felt as rotation: the \"too hard\" motion [P] §6 "
        "reports for the adaptive filter.")

    # ---- VOR
    r.h(2, "Figure 20 and Table 6: the VOR")
    r.p("Vertical (pitch-axis, y) component of `perception.*.vor`, the only one a longitudinal "
        "input excites" + (" on a 6-DOF platform" if not on_fd301 else "") + "; °/s. The vehicle side is "
        "the same for every algorithm (it sees only the vehicle input). [P] compares the VOR "
        "measured on subjects in the simulator with the VOR its CNS model estimates for the car; "
        "here both are model estimates, the simulator side from the platform motion.")
    r.img("figures/fig20_vor.png", "VOR, vehicle side against simulator side, rampStepRamp2")
    veh = vor_deg(ramp["cnsBased"], "vehicle")
    rows = [["estimated (vehicle side)", fmt(PAPER_TABLE6["estimated"][0]), fmt(PAPER_TABLE6["estimated"][1]),
             fmt(float(veh.max())), fmt(float(veh.min())), "", ""]]
    for a in ALL:
        sim = vor_deg(ramp[a], "simulator")
        err = 100.0 * abs(float(sim.max()) - float(veh.max())) / float(veh.max()) if veh.max() > 0 else None
        paper = PAPER_TABLE6.get(a)
        rows.append([f"{a} (simulator side)", fmt(paper[0]) if paper else "–", fmt(paper[1]) if paper else "–",
                     fmt(float(sim.max())), fmt(float(sim.min())),
                     pct(PAPER_VOR_ERROR[a]) if a in PAPER_VOR_ERROR else "–", pct(err)])
    r.table(["VOR", "[P] max (°/s)", "[P] min (°/s)", "ours max (°/s)", "ours min (°/s)",
             "[P] §7 error", "ours, same measure"], rows, marker="table6")
    p_opt = 100.0 * abs(PAPER_TABLE6["optimal"][0] - PAPER_TABLE6["estimated"][0]) / PAPER_TABLE6["estimated"][0]
    r.p("[P] §7's error is |max measured − max estimated| / max estimated: it reproduces its "
        f"46.57 %, 9.54 % and 8.03 %; for optimal its table gives {p_opt:.2f} %, not the printed "
        "23.71 %. " + VOR_REASON)
    r.img("figures/vor_per_algorithm.png", "VOR of each algorithm, vehicle side against simulator side")
    r.img("figures/fig19_positions.png", "Platform motion of the VOR experiment, rampStepRamp2")

    # ---- differences
    r.h(2, "Where our numbers differ from the paper, and why")
    r.p("Every Table 5 entry whose value, rounded as printed here, differs from [P]:")
    items = []
    for a in ALGS:
        cells, reasons = [], [REASONS.get(a, "No explanation recorded.")]
        for ax in AXES:
            b = PAPER_TABLE5[a].get(ax) or (0.0, 0.0)
            printed = PAPER_TABLE5_PRINTED[a].get(ax) or ("–", "–")
            o = ours[a][ax]
            if any(fmt(o[i]) != fmt(b[i]) for i in (0, 1)):
                cells.append(f"{ax} {fmt(o[0])}/{fmt(o[1])} {UNITS[ax]} against {printed[0]}/{printed[1]}")
                if (a, ax) in REASONS:
                    reasons.append(REASONS[(a, ax)])
        if cells:
            items.append(f"**{a}**, ours against [P]: " + "; ".join(cells) + ". " + " ".join(reasons))
    r.ul(items or ["none"])
    r.p("**Table 6** (VOR): ours peaks at " + fmt(float(veh.max())) + "/" + fmt(float(veh.min()))
        + " °/s on the vehicle side against [P]'s +46.85/−66.81 °/s. " + VOR_REASON)

    # ---- errata
    r.h(2, "Errata of [P] we resolved (docs/algorithms.md §9.5)")
    r.table(["#", "[P] says", "the FMU"], [[str(i + 1), e, how] for i, (e, how) in enumerate(ERRATA)])
    r.p("Found while writing this report: [P] §7's 97.67 % surge reduction against classical is "
        "96.67 % by its own Table 5, its 23.71 % optimal VOR error is "
        f"{p_opt:.2f} % by its own Table 6, and its 51.19 % heave reduction implies a classical "
        "heave of 0.80 m where Table 5 prints 0.81 m.")

    # ---- parameters
    kinds, from_paper = parameter_sections(md)
    r.h(2, "Parameters that differ from the paper or fill a gap in it")
    r.p("Generated from the FMU's `modelDescription.xml`: every parameter whose description's "
        "`[source: …]` does not give [P] alone, grouped by source; values are the defaults (in "
        f"display units). {len(from_paper)} further parameters take their value from [P] directly "
        "and are not listed; the reproduction settings above override the platform limits and the "
        "tilt-rate limit.")
    titles = {
        "erratum": "Where the FMU departs from the printed paper (errata)",
        "calibration": "Our calibration, inference or choice",
        "other": "From other sources, where [P] gives nothing (e.g. its missing Table 2)",
    }
    for kind in ("erratum", "calibration", "other"):
        r.h(3, titles[kind])
        rows = [[", ".join(names), src] for src, names in kinds[kind].items()]
        r.table(["parameters (default)", "source"], rows)
    return title, r


def update_readme(readme, report):
    """Replaces the README block between the demo markers with our Table 5 (if present)."""
    text = readme.read_text(encoding="utf-8")
    if README_BEGIN not in text or README_END not in text:
        return False
    ours = next(b for b in report.blocks if b[0] == "table" and b[3] == "table5:ours")
    before, rest = text.split(README_BEGIN, 1)
    _, after = rest.split(README_END, 1)
    block = f"{README_BEGIN}\n{Report.md_table(ours[1], ours[2])}\n{README_END}"
    readme.write_text(before + block + after, encoding="utf-8")
    return True


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--fmu", required=True, help="the packed MotionCueing.fmu")
    ap.add_argument("--out", required=True, help="directory for report.md, report.html, figures/")
    ap.add_argument("--docs", help="also write DIR/reproduction.md and DIR/figures/ (and README's Table 5)")
    args = ap.parse_args(argv)
    fmu = str(pathlib.Path(args.fmu).resolve())
    out = pathlib.Path(args.out)

    t0 = clock.monotonic()

    def log(msg):
        print(f"demo: [{clock.monotonic() - t0:6.1f} s] {msg}", file=sys.stderr, flush=True)

    md = read_model_description(fmu)
    step4, ramp, on_fd301 = run_all(fmu, md, log)
    log("figures")
    figures = make_figures(step4, ramp, on_fd301, out)
    title, report = build_report(md, fmu, argv, step4, ramp, on_fd301, figures)
    text = report.markdown()
    (out / "report.md").write_text(text, encoding="utf-8")
    (out / "report.html").write_text(report.html(title), encoding="utf-8")
    log(f"wrote {out / 'report.md'}, {out / 'report.html'}, {out / 'figures'}/")
    if args.docs:
        docs = pathlib.Path(args.docs)
        (docs / "figures").mkdir(parents=True, exist_ok=True)
        for f in figures:
            shutil.copyfile(out / "figures" / f, docs / "figures" / f)
        (docs / "reproduction.md").write_text(text, encoding="utf-8")
        log(f"wrote {docs / 'reproduction.md'}, {docs / 'figures'}/")
        readme = ROOT / "README.md"
        if docs.resolve() == (ROOT / "docs").resolve() and update_readme(readme, report):
            log(f"updated the Table 5 block of {readme}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
