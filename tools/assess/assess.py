"""`cargo xtask assess`: every algorithm of the FMU × {default 6-DOF, FD301, a user envelope}
over the scenario library (scenarios/) and the OMCT, through the packed FMU.

    python tools/assess/assess.py --fmu target/fmu/MotionCueing.fmu --out target/assess \
        [--docs docs] [--envelope key=value,...] [--workers N] [--no-omct] [--flight-only] [--tradeoff]

Writes OUT/report.md with OUT/figures/*.png (tables of the cue metrics of docs/metrics.md per
scenario, the worst false cues as traces, the OMCT of docs/omct.md as tables and Bode plots,
a ranking); with --docs DIR also DIR/assessment.md with DIR/figures/assess_*.png. The flight
scenarios (scenarios/flight/) are run beside the library and reported apart (their own section,
with the defaults and with presets/flight.ssv); --flight-only runs them alone and rewrites only
that section.

--envelope: the user's platform, comma-separated `name=value` pairs of FMU parameters
(`platform.limit.surge=0.5`, `fd301.enabled=true`, ...) and `scale=F`, which multiplies every
`platform.limit.*` (positions, velocities, accelerations) by F, and `preset=FILE.ssv`, which
takes every parameter of a preset as the envelope (a hexapod: `preset=presets/hexapod-midsize.ssv`;
a geometry of your own is `platform.kinematics=2,hexapod.base.joint1.x=...` or a preset file of
it, docs/kinematics.md). Default: scale=0.5 (every limit halved). --preset FILE.ssv: parameter values applied to every run (an SSP file of
presets/); --set NAME=VALUE (repeatable): one parameter value applied to every run, after the preset.

Beyond the library (generate.PROBES, its own section): S-bends, a held corner reversed quickly,
run for every algorithm and envelope, not counted in the ranking. --tradeoff runs cnsMpc's
trade-off study alone (tradeoff.py: the library's error against the S-bends' wrong-way cue for
the parameters that buy a lower error) into OUT/tradeoff.md and, with --docs, DIR/tradeoff.md.
"""

import argparse
import math
import os
import pathlib
import resource
import shlex
import shutil
import sys
import time

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(ROOT / "scenarios"))
sys.path.insert(0, str(ROOT / "tools"))

import generate  # noqa: E402
import generate_flight  # noqa: E402
import hexapods  # noqa: E402
import metrics  # noqa: E402
import omct  # noqa: E402
import ssp  # noqa: E402
import tradeoff  # noqa: E402
from runner import Case, Fmu, RunError, resample  # noqa: E402

DT = 0.001
DEFAULT_USER_ENVELOPE = "scale=0.5"

#: The columns of the planners given the vehicle's future motion (issue 13): `algorithm = mpc`
#: (or cnsMpc) with `mpc.preview.file` naming the run's own input table (the scenario's CSV; for
#: the OMCT, its sine written to a CSV) — the future is known exactly, as for a scripted
#: scenario.
#: The planners that read `mpc.preview.file`: each has a column `<algorithm>+preview` as mpc
#: has `mpc+preview` (cnsMpc plans with the same preview, docs/algorithms.md §12.9).
PLANNERS = ("mpc", "cnsMpc")


def previewed(column):
    """The algorithm of a preview column (`mpc+preview` → `mpc`), None for any other column."""
    return column[: -len("+preview")] if column.endswith("+preview") else None


def configurations(fmu):
    """The assessed columns: every item of the `algorithm` enumeration, then `mpc+preview`
    (and `cnsMpc+preview`) when the FMU has `mpc.preview.file`."""
    columns = list(fmu.enumeration("algorithm"))
    if "mpc.preview.file" in fmu.variables:
        columns += [f"{p}+preview" for p in PLANNERS if p in columns]
    return columns


def column_params(column, preview_csv):
    """The parameters that select a column; `preview_csv` is the absolute path of the run's
    input table, used by the preview columns."""
    base = previewed(column)
    if base:
        return {"algorithm": base, "mpc.preview.file": str(pathlib.Path(preview_csv).resolve())}
    return {"algorithm": column}


def write_preview_csv(path, inputs, dt):
    """An input table on the grid t_k = k·dt as a CSV in the scenario format (a `time` column
    and one column per FMU input), for `mpc.preview.file`."""
    names = list(inputs)
    n = len(inputs[names[0]])
    data = np.column_stack([np.arange(n) * dt] + [np.asarray(inputs[k], dtype=float) for k in names])
    np.savetxt(path, data, delimiter=",", header=",".join(["time"] + names), comments="", fmt="%.17g")
    return path

#: The outputs a library run records.
LIBRARY_OUTPUTS = (
    [f"platform.{a}" for a in metrics.PLATFORM_AXES]
    + [f"platform.velocity.{a}" for a in metrics.PLATFORM_AXES]
    + [f"perception.{s}.{q}.{c}" for s in ("simulator", "vehicle") for q in ("specificForce", "angularVelocity") for c in "xyz"]
    + ["perception.error.specificForce", "perception.error.angularVelocity", "status.limited"]
)
OMCT_OUTPUTS = [f"platform.{a}" for a in metrics.PLATFORM_AXES] + [f"platform.velocity.{a}" for a in metrics.PLATFORM_AXES] + ["status.limited"]


def parse_value(fmu, name, text, option="--envelope"):
    """The value of parameter `name` from `text`, checked against its type and range; an error
    names `option`."""
    v = fmu.variables.get(name)
    if v is None:
        raise SystemExit(f"{option}: the FMU has no parameter {name!r}")
    if v.type == "Boolean":
        if text.lower() not in ("true", "false", "1", "0"):
            raise SystemExit(f"{option}: {name} is Boolean, not {text!r}")
        return text.lower() in ("true", "1")
    if v.type in ("Integer", "Enumeration"):
        try:
            return int(text)
        except ValueError:
            if v.type == "Enumeration" and text in fmu.enumeration(name):
                return text
            raise SystemExit(f"{option}: {name} needs an integer, not {text!r}")
    try:
        x = float(text)
    except ValueError:
        raise SystemExit(f"{option}: {name} needs a number in SI units, not {text!r}")
    if not math.isfinite(x):
        raise SystemExit(f"{option}: {name} must be finite, not {text!r}")
    lo = float(v.min) if v.min is not None else -math.inf
    hi = float(v.max) if v.max is not None else math.inf
    if not lo <= x <= hi:
        raise SystemExit(f"{option}: {name} = {x:g} is outside its range [{lo:g}, {hi:g}] {v.unit or ''}".rstrip())
    return x


def parse_envelope(fmu, spec):
    """The parameters of an --envelope specification (module docstring)."""
    values = {}
    for item in filter(None, (s.strip() for s in spec.split(","))):
        if "=" not in item:
            raise SystemExit(f"--envelope: {item!r} is not name=value")
        name, text = (s.strip() for s in item.split("=", 1))
        if name == "preset":
            path = pathlib.Path(text)
            if not path.is_absolute():
                path = ROOT / path
            if not path.exists():
                raise SystemExit(f"--envelope: preset {text!r}: no such file")
            for pname, pvalue in ssp.read(path).items():
                values[pname] = parse_value(fmu, pname, str(pvalue).lower() if isinstance(pvalue, bool) else str(pvalue))
            continue
        if name == "scale":
            try:
                f = float(text)
            except ValueError:
                raise SystemExit(f"--envelope: scale needs a number, not {text!r}")
            if not (f > 0 and math.isfinite(f)):
                raise SystemExit(f"--envelope: scale must be positive and finite, not {text!r}")
            for v in fmu.md.modelVariables:
                if v.name.startswith("platform.limit."):
                    values[v.name] = parse_value(fmu, v.name, repr(fmu.start(v.name) * f))
        else:
            values[name] = parse_value(fmu, name, text)
    return values


def envelopes(fmu, user_spec):
    return {
        "6-DOF": {},
        "FD301": {"fd301.enabled": True},
        "user": parse_envelope(fmu, user_spec),
    }


def library():
    """name -> inputs on the 1 ms grid, in the order of scenarios/generate.py."""
    return {name: resample(generate.read_csv(ROOT / "scenarios" / f"{name}.csv"), DT) for name in generate.SCENARIOS}


#: The flight scenarios (scenarios/flight/README.md): the generated ones, then the recorded
#: eVTOL flight of issue 23. Aerospace axes, run with FLIGHT_PARAMS.
FLIGHT_DIR = ROOT / "scenarios" / "flight"
FLIGHT_SCENARIOS = list(generate_flight.SCENARIOS) + ["evtol"]
FLIGHT_PARAMS = {"frame": "aerospace", "vehicle.accelerationKind": "kinematic"}
#: The flight preset, assessed beside the defaults on the flight scenarios.
FLIGHT_PRESET = ROOT / "presets" / "flight.ssv"
#: The eVTOL flight ends parked at −5° pitch (aerospace: nose down), level roll; issue 23 asks
#: every algorithm to end within 2° of that tilt.
EVTOL_PARKED_PITCH = math.radians(-5.0)


def flight_library():
    """name -> inputs on the 1 ms grid (aerospace axes), in the order of FLIGHT_SCENARIOS."""
    return {name: resample(generate_flight.read_csv(FLIGHT_DIR / f"{name}.csv"), DT) for name in FLIGHT_SCENARIOS}


class Progress:
    def __init__(self, total, label):
        self.total, self.label, self.t0, self.shown = total, label, time.time(), -1

    def __call__(self, done, total, case):
        pct = int(100 * done / total)
        if pct // 10 != self.shown // 10 or done == total:
            self.shown = pct
            print(f"  {self.label}: {done}/{total} runs ({pct} %), {time.time() - self.t0:.1f} s", flush=True)


def worst_trace(signals, limited, m, window=4.0):
    """The trace of a run's largest false cue relative to its target: (kind, axis, t, vehicle,
    platform) on ±window s around it (smoothed cues, docs/metrics.md)."""
    best = None
    for c in metrics.AXES3:
        for kind, target, at in (
            ("wrongWay", metrics.TARGETS["wrongWay"], "wrongWayAt"),
            ("spurious", metrics.TARGETS["spurious"], "spuriousAt"),
            ("angularWrongWay", metrics.TARGETS["angularFalse"], "angularWrongWayAt"),
            ("angularSpurious", metrics.TARGETS["angularFalse"], "angularSpuriousAt"),
        ):
            r = m[f"{kind}.{c}"] / target
            if best is None or r > best[0]:
                best = (r, kind, c, m[f"{at}.{c}"])
    _, kind, c, at = best
    i = metrics.AXES3.index(c)
    q = "rate" if kind.startswith("angular") else "force"
    v, p = signals[f"{q}.vehicle"][:, i], signals[f"{q}.platform"][:, i]
    k0, k1 = max(0, int((at - window) / DT)), min(len(v), int((at + window) / DT))
    step = 10
    t = np.arange(k0, k1, step) * DT
    return {"kind": kind, "axis": c, "at": at, "t": t, "vehicle": v[k0:k1:step], "platform": p[k0:k1:step],
            "limited": np.asarray(limited)[k0:k1:step]}


def run_library(fmu, algorithms, envs, scen, workers, base=None, traces=True, quiet=False, flight=False, folder=None,
                label="library"):
    """{(env, algorithm, scenario): metrics} and the traces {(env, algorithm, scenario): trace}.
    flight: `scen` are flight scenarios (FLIGHT_DIR, aerospace axes), run with FLIGHT_PARAMS
    and measured in ISO 8855 (metrics.aerospace_to_iso); their metrics add the platform's
    roll and pitch at the end (`end.roll`, `end.pitch`, aerospace signs)."""
    keys, cases = [], []
    folder = folder or (FLIGHT_DIR if flight else ROOT / "scenarios")
    for env, params in envs.items():
        for alg in algorithms:
            for name, inputs in scen.items():
                keys.append((env, alg, name))
                cases.append(Case(inputs=inputs, dt=DT,
                                  params={**(base or {}), **params, **(FLIGHT_PARAMS if flight else {}),
                                          **column_params(alg, folder / f"{name}.csv")},
                                  outputs=LIBRARY_OUTPUTS, label=f"{env}/{alg}/{name}"))
    results, trace = {}, {}
    progress = Progress(len(cases), "flight" if flight else label)

    def done(i, total, case):
        if not quiet:
            progress(i, total, case)

    # metrics are computed as runs finish, so that outputs are not all held in memory
    import concurrent.futures

    with concurrent.futures.ThreadPoolExecutor(max_workers=workers) as pool:
        futures = {pool.submit(fmu.run, c): k for k, c in zip(keys, cases)}
        for n, f in enumerate(concurrent.futures.as_completed(futures), 1):
            key = futures[f]
            out = f.result()
            env, alg, name = key
            params = {**(base or {}), **envs[env]}
            signals = {}
            head = [params.get(f"cns.headOffset.{c}", fmu.start(f"cns.headOffset.{c}")) for c in "xyz"]
            inputs = scen[name]
            if flight:
                end = {"end.roll": float(out["platform.roll"][-1]), "end.pitch": float(out["platform.pitch"][-1])}
                inputs, out, head = metrics.aerospace_to_iso(inputs), metrics.aerospace_to_iso(out), [head[0], -head[1], -head[2]]
            m = metrics.assess_run(inputs, out, DT, metrics.envelope(params, fmu.start), head_offset=head, signals=signals)
            if flight:
                m.update(end)
            results[key] = m
            if traces:
                trace[key] = worst_trace(signals, out["status.limited"], m)
            done(n, len(cases), None)
    return results, trace


def run_omct(fmu, algorithms, envs, workers, base=None, workdir=None):
    """{(env, algorithm): {test: [(ω, gain, phase, linearity)]}}, and the largest limited share.
    The preview column reads each sine from a CSV written into `workdir`."""
    specs = omct.cases(DT)
    previews = {}
    if any(previewed(a) for a in algorithms):
        d = pathlib.Path(workdir or fmu.workdir) / "omct-preview"
        d.mkdir(parents=True, exist_ok=True)
        previews = {(ch, float(w)): write_preview_csv(d / f"{ch}_{w:.4f}.csv", inputs, DT)
                    for ch, w, inputs, _, _, _ in specs}
    keys, cases = [], []
    for env, params in envs.items():
        for alg in algorithms:
            for ch, w, inputs, t, u, settle in specs:
                keys.append((env, alg, ch, float(w), t, u, settle))
                cases.append(Case(inputs=inputs, dt=DT,
                                  params={**(base or {}), **params, **omct.SETTINGS,
                                          **column_params(alg, previews.get((ch, float(w)), ""))},
                                  outputs=OMCT_OUTPUTS, label=f"omct {env}/{alg}/{ch}/{w:.3f}"))
    outs = {}
    limited = {}
    import concurrent.futures

    progress = Progress(len(cases), "OMCT")
    results = {}
    grouped = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=workers) as pool:
        futures = {pool.submit(fmu.run, c): k for k, c in zip(keys, cases)}
        for n, f in enumerate(concurrent.futures.as_completed(futures), 1):
            env, alg, ch, w, t, u, settle = futures[f]
            out = f.result()
            k0 = int(round(settle / DT))
            limited[(env, alg)] = max(limited.get((env, alg), 0.0), float(np.mean(out["status.limited"][k0:] > 0.5)))
            grouped.setdefault((env, alg), {})[(ch, w)] = (t, u, settle, {k: out[k] for k in OMCT_OUTPUTS})
            if len(grouped[(env, alg)]) == len(omct.CHANNELS) * len(omct.FREQUENCIES):
                results[(env, alg)] = omct.evaluate(grouped.pop((env, alg)), DT)
            progress(n, len(cases), None)
    del outs
    return results, limited


# ---- the report ---------------------------------------------------------------------------------


def cpu_seconds():
    """User + system CPU time of this process and its finished children, s."""
    me, kids = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return me.ru_utime + me.ru_stime + kids.ru_utime + kids.ru_stime


def fmt(x, digits=2):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "–"
    return f"{x:.{digits}f}"


def mark(value, target):
    return f"**{fmt(value)}**" if value > target else fmt(value)


def ranking(results, algorithms, env_names):
    """Per algorithm: scenarios failing a target (over all envelopes), mean perceived error."""
    rows = []
    for alg in algorithms:
        fails = sum(not results[(e, alg, s)]["pass"] for e in env_names for s in generate.SCENARIOS)
        err = np.mean([results[(e, alg, s)]["perceivedForceRms"] for e in env_names for s in generate.SCENARIOS])
        rows.append((fails, err, alg))
    return sorted(rows)


def bode_figure(path, omct_results, env, algorithms):
    fig, axes = plt.subplots(4, 5, figsize=(17, 10), sharex=True)
    for n, (name, _, _, _, unit) in omct.TESTS.items():
        col = (n - 1) % 5
        row = 2 * ((n - 1) // 5)
        for alg in algorithms:
            data = omct_results.get((env, alg))
            if not data:
                continue
            w = [r[0] for r in data[n]]
            axes[row, col].loglog(w, [max(r[1], 1e-6) for r in data[n]], marker=".", label=alg)
            axes[row + 1, col].semilogx(w, [r[2] for r in data[n]], marker=".", label=alg)
        axes[row, col].set_title(f"{n}: {name}", fontsize=9)
        axes[row, col].set_ylabel(f"gain ({unit})", fontsize=8)
        axes[row + 1, col].set_ylabel("phase (°)", fontsize=8)
        axes[row + 1, col].set_ylim(-200, 200)
        for a in (axes[row, col], axes[row + 1, col]):
            a.grid(True, which="both", alpha=0.3)
    for a in axes[-1]:
        a.set_xlabel("ω (rad/s)")
    axes[0, 0].legend(fontsize=8)
    fig.suptitle(f"OMCT, {env} envelope (aerospace axes, driver reference point)")
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)


def trace_figure(path, results, traces, env, algorithms):
    fig, axes = plt.subplots(len(algorithms), 1, figsize=(10, 2.6 * len(algorithms)))
    axes = np.atleast_1d(axes)
    for ax, alg in zip(axes, algorithms):
        # the run of this algorithm with the largest false cue relative to its target
        worst = max(generate.SCENARIOS, key=lambda s: max(
            results[(env, alg, s)]["wrongWay"] / metrics.TARGETS["wrongWay"],
            results[(env, alg, s)]["spurious"] / metrics.TARGETS["spurious"],
            results[(env, alg, s)]["angularFalse"] / metrics.TARGETS["angularFalse"]))
        tr = traces[(env, alg, worst)]
        angular = tr["kind"].startswith("angular")
        scale = 180 / math.pi if angular else 1.0
        unit = "°/s" if angular else "m/s²"
        ax.plot(tr["t"], tr["vehicle"] * scale, label="vehicle (smoothed)")
        ax.plot(tr["t"], tr["platform"] * scale, label="platform at the head (smoothed)")
        lim = tr["limited"] > 0.5
        if lim.any():
            ax.fill_between(tr["t"], 0, 1, where=lim, transform=ax.get_xaxis_transform(), alpha=0.15, color="red", label="status.limited")
        ax.axvline(tr["at"], color="k", lw=0.5)
        ax.set_title(f"{alg}: worst false cue in {worst} — {tr['kind']} {tr['axis']}", fontsize=9)
        ax.set_ylabel(unit)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="best")
    axes[-1].set_xlabel("t (s)")
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)


#: The hand-written section of the committed page that a run keeps (how the defaults were
#: obtained: the tuner's commands and logs, which this script does not run).
KEPT_BEGIN, KEPT_END = "<!-- tuning: begin (kept by cargo xtask assess) -->", "<!-- tuning: end -->"


def kept_section(md):
    """The text between KEPT_BEGIN and KEPT_END of an existing page, markers included ('' if none)."""
    try:
        text = pathlib.Path(md).read_text(encoding="utf-8")
    except FileNotFoundError:
        return ""
    i, j = text.find(KEPT_BEGIN), text.find(KEPT_END)
    return text[i:j + len(KEPT_END)] if 0 <= i < j else ""


def traded_section(results, paper_results, algorithms):
    """Perceived specific-force error per scenario on the 6-DOF envelope, [P]'s values
    (presets/paper.ssv) against the defaults, with the false cues both give."""
    lines = ["## What was traded", "",
             "RMS of `perception.error.specificForce` (m/s²) per scenario on the default 6-DOF envelope: "
             "[P]'s parameter values (`presets/paper.ssv`) against the FMU's defaults, the same platform, "
             "and the runs meeting every target. Measured by this run.", "",
             "| scenario | " + " | ".join(f"{a} [P] | {a} default" for a in algorithms) + " |",
             "|---|" + "---|---|" * len(algorithms)]
    for s in generate.SCENARIOS:
        cells = []
        for a in algorithms:
            cells += [fmt(paper_results[("6-DOF", a, s)]["perceivedForceRms"]), fmt(results[("6-DOF", a, s)]["perceivedForceRms"])]
        lines.append(f"| {s} | " + " | ".join(cells) + " |")
    cells = []
    for a in algorithms:
        cells += [fmt(np.mean([paper_results[("6-DOF", a, s)]["perceivedForceRms"] for s in generate.SCENARIOS])),
                  fmt(np.mean([results[("6-DOF", a, s)]["perceivedForceRms"] for s in generate.SCENARIOS]))]
    lines.append("| **mean** | " + " | ".join(cells) + " |")
    cells = []
    for a in algorithms:
        cells += [f"{sum(paper_results[('6-DOF', a, s)]['pass'] for s in generate.SCENARIOS)}/{len(generate.SCENARIOS)}",
                  f"{sum(results[('6-DOF', a, s)]['pass'] for s in generate.SCENARIOS)}/{len(generate.SCENARIOS)}"]
    lines.append("| runs meeting every target | " + " | ".join(cells) + " |")
    return lines + [""]


FLIGHT_BEGIN = "<!-- flight: begin (cargo xtask assess writes this section; --flight-only rewrites it alone) -->"
FLIGHT_END = "<!-- flight: end -->"


def default_algorithm(fmu):
    """The item name of the start value of `algorithm`."""
    start = int(fmu.start("algorithm"))
    return next(name for name, value in fmu.enumeration("algorithm").items() if value == start)


def flight_section(sets, algorithms, envs, command, default):
    """The flight part of the page: `sets` is [(title, algorithms, {(env, algorithm, scenario):
    metrics})], the FMU's parameters and the flight preset; per set a summary per envelope (with the
    eVTOL flight's end pitch and shaped share) and the 6-DOF runs per scenario. `default`: the
    default algorithm (its eVTOL target is 10 % of steps shaped, the others' 25 %)."""
    env_names = list(envs)
    n = len(FLIGHT_SCENARIOS)
    lines = [FLIGHT_BEGIN, "", "## Flight scenarios", "",
             f"Written by `{command}`. The flight scenarios of [scenarios/flight/](../scenarios/flight/README.md) "
             f"({', '.join(f'`{s}`' for s in FLIGHT_SCENARIOS)}: the aircraft model's manoeuvres and the recorded "
             "eVTOL flight of issue 23), every algorithm × the three envelopes above, run with `frame = aerospace` and "
             "`vehicle.accelerationKind = kinematic` and measured in ISO 8855 axes with the metrics and targets of the "
             "car library (docs/metrics.md). They are reported apart and do not enter the ranking above.", "",
             "eVTOL columns: the platform's pitch at the end of the flight (aerospace signs; the parked vehicle "
             "asks for −5.00°, issue 23 wants it within 2°) and the share of its steps the output stage shaped "
             f"(issue 23: ≤ 25 % for every algorithm, ≤ 10 % for the default, {default}, or the flight preset).", ""]
    for title, algorithms, results in sets:
        lines += [f"### {title}", ""]
        for env in env_names:
            lines += [f"**{env}**", "",
                      f"| algorithm | wrong-way (m/s²) | spurious (m/s²) | angular false (°/s) | limited (%) | runs passing (of {n}) "
                      "| eVTOL end pitch (°) | eVTOL limited (%) |",
                      "|---|---|---|---|---|---|---|---|"]
            for alg in algorithms:
                rs = {s: results[(env, alg, s)] for s in FLIGHT_SCENARIOS}

                def worst(key, target, scale=1.0):
                    s = max(rs, key=lambda k: rs[k][key])
                    return f"{mark(rs[s][key] * scale, target)} ({s})"

                ev = rs["evtol"]
                pitch = math.degrees(ev["end.pitch"])
                far = abs(ev["end.pitch"] - EVTOL_PARKED_PITCH) > math.radians(2.0)
                lines.append(
                    f"| {alg} | {worst('wrongWay', metrics.TARGETS['wrongWay'])} | {worst('spurious', metrics.TARGETS['spurious'])} | "
                    f"{worst('angularFalse', 3.0, 180 / math.pi)} | {worst('limitedShare', 10.0, 100)} | "
                    f"{sum(r['pass'] for r in rs.values())}/{n} | " + (f"**{pitch:+.2f}**" if far else f"{pitch:+.2f}")
                    + f" | {mark(100 * ev['limitedShare'], 10.0 if alg == default else 25.0)} |")
            lines.append("")
        lines += ["Per scenario, 6-DOF envelope:", "",
                  "| algorithm | scenario | wrong-way | spurious | angular (°/s) | limited (%) | perceived f x/y/z (m/s²) | envelope |",
                  "|---|---|---|---|---|---|---|---|"]
        for alg in algorithms:
            for s in FLIGHT_SCENARIOS:
                m = results[("6-DOF", alg, s)]
                env_axis = max(metrics.PLATFORM_AXES, key=lambda a: m[f"envelope.{a}"])
                lines.append(
                    f"| {alg} | {s} | {mark(m['wrongWay'], 0.5)} | {mark(m['spurious'], 1.5)} | "
                    f"{mark(math.degrees(m['angularFalse']), 3.0)} | {mark(100 * m['limitedShare'], 10.0)} | "
                    + "/".join(fmt(m[f"perceivedForceRms.{c}"]) for c in "xyz") + " | "
                    + f"{fmt(m[f'envelope.{env_axis}'])} ({env_axis}) |")
        lines.append("")
    return "\n".join(lines + [FLIGHT_END])


def probe_library(folder):
    """name -> inputs on the 1 ms grid of generate.PROBES, built with the library's vehicle
    model; their tables are written to `folder` (the preview columns read them there)."""
    folder.mkdir(parents=True, exist_ok=True)
    out = {}
    for name, (factory, _) in generate.PROBES.items():
        table = factory().build()
        generate.write_csv(folder / f"{name}.csv", table)
        out[name] = resample({c: table[:, i] for i, c in enumerate(generate.COLUMNS)}, DT)
    return out


def run_probes(fmu, algorithms, envs, workers, base, work):
    """{(env, algorithm, probe): metrics} of generate.PROBES."""
    folder = work / "probes"
    results, _ = run_library(fmu, algorithms, envs, probe_library(folder), workers, base, traces=False, folder=folder,
                             label="beyond the library")
    return results


def probe_section(results, algorithms, envs):
    """The Markdown section of the probes: the wrong-way cue per algorithm, envelope and probe."""
    names = list(generate.PROBES)
    label = {n: n.removeprefix("sBend").removesuffix("s") + " s" for n in names}
    lines = ["## Beyond the library: S-bends", "",
             "Not among the scenarios the targets, the ranking and the tuning are measured on: a "
             "4 m/s² left corner at 20 m/s held about 6 s and reversed into the mirror corner in "
             + ", ".join(label[n] for n in names)
             + " (scenarios/generate.py, `PROBES`: the library's vehicle model, body roll and yaw "
             "included) — the quick reversal after a held cue that no library scenario has. The "
             "largest wrong-way cue (m/s², target 0.5: **bold** missed) per envelope and reversal "
             "time; a tilt that a held corner built must come back before the car's force turns.", "",
             "| algorithm | " + " | ".join(f"{env} {label[n]}" for env in envs for n in names) + " |",
             "|---|" + "---|" * (len(envs) * len(names))]
    for alg in algorithms:
        cells = [mark(results[(env, alg, n)]["wrongWay"], metrics.TARGETS["wrongWay"]) for env in envs for n in names]
        lines.append(f"| {alg} | " + " | ".join(cells) + " |")
    passing = {alg: sum(results[(env, alg, n)]["wrongWay"] <= metrics.TARGETS["wrongWay"] for env in envs for n in names)
               for alg in algorithms}
    lines += ["", "Runs within the wrong-way target, of " + str(len(envs) * len(names)) + ": "
              + ", ".join(f"{alg} {n}" for alg, n in passing.items()) + "."]
    return "\n".join(lines)


def run_flight(fmu, algorithms, envs, workers, base=None):
    """The parameter sets of the flight section: [(title, results)], the FMU's parameters (with
    --preset) and, when presets/flight.ssv exists, with the flight preset on top."""
    scen = flight_library()
    sets = [("The FMU's parameters" + (" and the preset" if base else ""), algorithms,
             run_library(fmu, algorithms, envs, scen, workers, base, traces=False, flight=True)[0])]
    if FLIGHT_PRESET.exists():
        preset = {**(base or {}), **ssp.read(FLIGHT_PRESET)}
        # the preset is tuned for its own algorithm (and sets shared parameters such as
        # tilt.rateLimit): it is assessed with that algorithm alone
        own = [preset.pop("algorithm")] if "algorithm" in preset else algorithms
        sets.append((f"With the flight preset `presets/flight.ssv` ({', '.join(own)})", own,
                     run_library(fmu, own, envs, scen, workers, preset, traces=False, flight=True)[0]))
    return sets


def splice_flight(md, section):
    """`md`'s text with its flight section replaced by `section` (inserted before the OMCT,
    else at the end, when it has none)."""
    text = pathlib.Path(md).read_text(encoding="utf-8") if pathlib.Path(md).exists() else "# Cue assessment\n"
    i, j = text.find(FLIGHT_BEGIN), text.find(FLIGHT_END)
    if 0 <= i < j:
        return text[:i] + section + text[j + len(FLIGHT_END):]
    k = text.find("\n## OMCT")
    return text[:k + 1] + section + "\n\n" + text[k + 1:] if k >= 0 else text.rstrip("\n") + "\n\n" + section + "\n"


def report(results, traces, omct_results, omct_limited, algorithms, envs, user_spec, elapsed, workers, fig_dir, fig_prefix, fig_rel, command, preset,
           paper_results=None, kept="", flight="", probes=None):
    env_names = list(envs)
    lines = ["# Cue assessment", ""]
    lines += [
        f"Written by `{command}` (tools/assess/assess.py): every algorithm of the FMU × three "
        "envelopes over the scenario library ([scenarios/](../scenarios/README.md)) and the OMCT "
        "([docs/omct.md](omct.md)), through the packed FMU with the fast runner "
        "(tools/assess/runner.c). Metrics and targets: [docs/metrics.md](metrics.md).",
        "",
        f"This run: {len(results)} library runs and {sum(len(omct.CHANNELS) * len(omct.FREQUENCIES) for _ in omct_results)} "
        f"OMCT runs and their metrics in {elapsed:.0f} s of wall time (the figures after that) with {workers} worker processes, {cpu_seconds():.0f} s of CPU time "
        f"(user + system of the script and its runner processes; load average {os.getloadavg()[0]:.1f} "
        f"on {os.cpu_count()} CPUs when the runs ended).",
        "",
        "Envelopes: **6-DOF** — the FMU's defaults (`platform.limit.*`); **FD301** — "
        "`fd301.enabled = true` only; **user** — `--envelope " + user_spec + "`"
        + (" (every `platform.limit.*` halved)" if user_spec == DEFAULT_USER_ENVELOPE else "") + ".",
        "",
        "Parameters: the FMU's start values" + (f", then the preset `{preset}`" if preset else "")
        + ", then the envelope, with `algorithm` set per column"
        + ("; a column `<algorithm>+preview` (`mpc+preview`, `cnsMpc+preview`) is that algorithm with `mpc.preview.file` set to the run's own "
           "input table (the scenario's CSV, or the OMCT's sine written to a CSV): the vehicle's future "
           "motion known exactly, as for a scripted scenario or a recorded lap." if any(previewed(a) for a in algorithms) else "."),
        "",
        "Targets (issue 12): wrong-way ≤ 0.5 m/s², spurious ≤ 1.5 m/s², angular false cue ≤ 3 °/s, "
        "limited ≤ 10 % of steps. **Bold**: the target is missed.",
        "",
        "## Ranking",
        "",
        "Sorted by the number of (scenario, envelope) runs that miss a target, then by the mean "
        "RMS of `perception.error.specificForce` over all runs.",
        "",
        "| rank | algorithm | runs missing a target (of " + str(len(env_names) * len(generate.SCENARIOS)) + ") | mean perceived specific-force error (m/s²) "
        "| mean sickness, SVC conflict (%) | mean motion dose, MSDV (m/s^1.5) |",
        "|---|---|---|---|---|---|",
    ]

    def mean_of(alg, key):
        return np.mean([results[(e, alg, s)][key] for e in env_names for s in generate.SCENARIOS])

    for i, (fails, err, alg) in enumerate(ranking(results, algorithms, env_names), 1):
        lines.append(f"| {i} | {alg} | {fails} | {err:.3f} | {mean_of(alg, 'svcIncidence'):.1f} | {mean_of(alg, 'msdv'):.3f} |")
    any_alg = algorithms[0]
    lines += ["", "Sickness (docs/metrics.md, [Motion sickness](metrics.md#motion-sickness)): the visual–vestibular "
              "conflict of the subjective-vertical model of Bos & Bles — the car's vertical (what the driver sees) "
              "against the platform's (what they feel), each the 5 s low pass of the specific force at the head — as "
              "the incidence (%) the model tends to if the run's conflict kept on; mean over the runs. A platform "
              f"that gave the car's force would score 0, no motion at all {mean_of(any_alg, 'staticSvcIncidence'):.1f} %. "
              "Motion dose: ISO 2631-1's motion sickness dose value of the platform's own motion (W_f-weighted "
              "specific force at the head, integrated over the run; x, y and z, root sum of squares); the car "
              f"itself gives {mean_of(any_alg, 'vehicleMsdv'):.3f} m/s^1.5, no motion 0. The first rates the simulator's "
              "sickness (seen against felt), the second the comfort of the motion it gives (felt alone)."]
    lines.append("")
    if kept:
        lines += [kept, ""]
    if paper_results:
        lines += traded_section(results, paper_results, algorithms)
    lines += ["## Summary per envelope", "",
              "Worst value over the library (its scenario in brackets), the largest limited share, "
              "the mean perceived specific-force and angular-velocity errors.", ""]
    for env in env_names:
        lines += [f"### {env}", "", "| algorithm | wrong-way (m/s²) | spurious (m/s²) | angular false (°/s) | limited (%) | perceived f error (m/s²) | perceived ω error (°/s) | sickness, SVC (%) | motion dose (m/s^1.5) | runs passing |",
                  "|---|---|---|---|---|---|---|---|---|---|"]
        for alg in algorithms:
            rs = {s: results[(env, alg, s)] for s in generate.SCENARIOS}

            def worst(key, scale=1.0, target=None):
                s = max(rs, key=lambda k: rs[k][key])
                v = rs[s][key] * scale
                return (mark(v, target) if target is not None else fmt(v)) + f" ({s})"

            lines.append(
                f"| {alg} | {worst('wrongWay', target=metrics.TARGETS['wrongWay'])} | "
                f"{worst('spurious', target=metrics.TARGETS['spurious'])} | "
                f"{worst('angularFalse', 180 / math.pi, target=3.0)} | "
                f"{worst('limitedShare', 100, target=10.0)} | "
                f"{np.mean([r['perceivedForceRms'] for r in rs.values()]):.3f} | "
                f"{np.degrees(np.mean([r['perceivedRateRms'] for r in rs.values()])):.2f} | "
                f"{np.mean([r['svcIncidence'] for r in rs.values()]):.1f} | "
                f"{np.mean([r['msdv'] for r in rs.values()]):.3f} | "
                f"{sum(r['pass'] for r in rs.values())}/{len(rs)} |"
            )
        lines += ["", "Peak envelope use per axis over the library (largest |position| / position limit; "
                  "on the FD301 surge, sway and yaw are locked):", "",
                  "| algorithm | " + " | ".join(metrics.PLATFORM_AXES) + " |", "|---|" + "---|" * len(metrics.PLATFORM_AXES)]
        for alg in algorithms:
            cells = []
            for a in metrics.PLATFORM_AXES:
                v = max(results[(env, alg, s)][f"envelope.{a}"] for s in generate.SCENARIOS)
                cells.append("locked" if math.isinf(v) or (v == 0.0 and envs[env].get("fd301.enabled") and a in ("surge", "sway", "yaw")) else fmt(v))
            lines.append(f"| {alg} | " + " | ".join(cells) + " |")
        lines += ["", f"![Worst false cue of each algorithm, {env}]({fig_rel}/{fig_prefix}traces_{env.replace('-', '').lower()}.png)", ""]
    if probes:
        lines += [probes, ""]
    lines += ["## Per scenario", "",
              "Per run: false cues (m/s², °/s), limited share, perceived errors per axis (RMS, x/y/z), "
              "delay of the specific-force cue (cross-correlation lag on x/y, s), peak envelope use "
              "(largest |position| / limit over the six axes, the axis in brackets).", ""]
    for env in env_names:
        lines += [f"### {env}", "",
                  "| algorithm | scenario | wrong-way | spurious | angular (°/s) | limited (%) | perceived f x/y/z (m/s²) | perceived ω x/y/z (°/s) | delay x/y (s) | envelope |",
                  "|---|---|---|---|---|---|---|---|---|---|"]
        for alg in algorithms:
            for s in generate.SCENARIOS:
                m = results[(env, alg, s)]
                env_axis = max(metrics.PLATFORM_AXES, key=lambda a: m[f"envelope.{a}"])
                lines.append(
                    f"| {alg} | {s} | {mark(m['wrongWay'], 0.5)} | {mark(m['spurious'], 1.5)} | "
                    f"{mark(math.degrees(m['angularFalse']), 3.0)} | {mark(100 * m['limitedShare'], 10.0)} | "
                    + "/".join(fmt(m[f"perceivedForceRms.{c}"]) for c in "xyz") + " | "
                    + "/".join(fmt(math.degrees(m[f"perceivedRateRms.{c}"]), 1) for c in "xyz") + " | "
                    + "/".join(fmt(m[f"forceDelay.{c}"], 3) for c in "xy") + " | "
                    + f"{fmt(m[f'envelope.{env_axis}'])} ({env_axis}) |"
                )
        lines.append("")
    if flight:
        lines += [flight, ""]
    if omct_results:
        lines += ["## OMCT", "",
                  "Gain and phase (°) of the ten tests at the twelve frequencies (docs/omct.md: inputs, "
                  "outputs, units and what we chose). Phase in (−180°, 180°]. `status.limited` during the "
                  "measurement windows: the largest share over the 72 runs of an algorithm is given; "
                  "above 0 the response is not that of the linear filter alone.", ""]
        for env in env_names:
            lines += [f"### {env}", "", f"![OMCT Bode plots, {env}]({fig_rel}/{fig_prefix}omct_{env.replace('-', '').lower()}.png)", ""]
            for alg in algorithms:
                data = omct_results.get((env, alg))
                if not data:
                    continue
                lines += [f"**{alg}** (largest limited share in a measurement window: {100 * omct_limited[(env, alg)]:.0f} %)", "",
                          "| test | unit | " + " | ".join(f"{w:.3g}" for w in omct.FREQUENCIES) + " |",
                          "|---|---|" + "---|" * len(omct.FREQUENCIES)]
                for n, (name, _, _, _, unit) in omct.TESTS.items():
                    cells = []
                    for w, g, p, lin in data[n]:
                        cells.append(f"{g:.3g} ∠{p:.0f}" + ("" if lin > 0.95 else "*"))
                    lines.append(f"| {n} {name} | {unit} | " + " | ".join(cells) + " |")
                lines += ["", "`*`: less than 95 % of the response's variance is at the input frequency (the response is not linear there).", ""]
    return "\n".join(lines) + "\n"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmu", default=str(ROOT / "target" / "fmu" / "MotionCueing.fmu"))
    ap.add_argument("--out", default=str(ROOT / "target" / "assess"))
    ap.add_argument("--docs", help="also write DOCS/assessment.md and DOCS/figures/assess_*.png")
    ap.add_argument("--envelope", default=DEFAULT_USER_ENVELOPE, help="the user envelope (see the module docstring)")
    ap.add_argument("--preset", help="an SSV parameter file applied to every run")
    ap.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                    help="a parameter value applied to every run, after --preset (repeatable)")
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--no-omct", action="store_true", help="skip the OMCT")
    ap.add_argument("--algorithms", help="only these columns, comma-separated (default: every algorithm and mpc+preview)")
    ap.add_argument("--flight-only", action="store_true",
                    help="run the flight scenarios alone: write OUT/flight.md and, with --docs, rewrite only the "
                         "flight section of DOCS/assessment.md")
    ap.add_argument("--tradeoff", action="store_true",
                    help="run cnsMpc's trade-off study alone (tools/assess/tradeoff.py): write OUT/tradeoff.md "
                         "and, with --docs, DOCS/tradeoff.md")
    args = ap.parse_args(argv)
    t0 = time.time()
    out = pathlib.Path(args.out)
    fig_dir = out / "figures"
    fig_dir.mkdir(parents=True, exist_ok=True)
    fmu = Fmu(args.fmu, out / "work")
    algorithms = configurations(fmu)
    if args.algorithms:
        wanted = [a.strip() for a in args.algorithms.split(",") if a.strip()]
        unknown = [a for a in wanted if a not in algorithms]
        if unknown:
            raise SystemExit(f"--algorithms: no column {', '.join(unknown)} (the columns: {', '.join(algorithms)})")
        algorithms = wanted
    base = ssp.read(args.preset) if args.preset else {}
    for item in args.set:
        name, sep, text = item.partition("=")
        if not sep:
            raise SystemExit(f"--set {item}: expected NAME=VALUE")
        base[name.strip()] = parse_value(fmu, name.strip(), text.strip(), "--set")
    user = parse_envelope(fmu, args.envelope)
    command = "cargo xtask assess" + ("" if args.envelope == DEFAULT_USER_ENVELOPE else f" --envelope {shlex.quote(args.envelope)}")
    if hexapods.is_hexapod(fmu, user) and not (args.flight_only or args.tradeoff):
        try:
            return hexapods.run(fmu, algorithms, user, args.envelope, library(), args.workers, base, out, args.docs,
                                command, run_library)
        except RunError as e:
            raise SystemExit(f"assess: the FMU refused a run: {e}")
    envs = envelopes(fmu, args.envelope)
    if not args.tradeoff:
        print(f"assess: {len(algorithms)} algorithms ({', '.join(algorithms)}) × {len(envs)} envelopes, "
              f"{len(generate.SCENARIOS)} scenarios{'' if args.no_omct else ' and the OMCT'}, {args.workers} workers", flush=True)
    if args.tradeoff:
        try:
            rows = tradeoff.run(fmu, envs, args.workers, base, out / "work", run_library, library, probe_library)
        except RunError as e:
            raise SystemExit(f"assess: the FMU refused a run: {e}")
        targets = [(out, fig_dir)]
        if args.docs:
            targets.append((pathlib.Path(args.docs), pathlib.Path(args.docs) / "figures"))
        for folder, figures in targets:
            figures.mkdir(parents=True, exist_ok=True)
            tradeoff.figure(figures / "tradeoff.png", rows)
            (folder / "tradeoff.md").write_text(tradeoff.section(rows, command + " --tradeoff", "figures/tradeoff.png"),
                                                encoding="utf-8")
            print(f"assess: wrote {folder / 'tradeoff.md'}")
        print(f"assess: {time.time() - t0:.1f} s of wall time, {cpu_seconds():.1f} s of CPU")
        return 0
    if args.flight_only:
        try:
            sets = run_flight(fmu, algorithms, envs, args.workers, base)
        except RunError as e:
            raise SystemExit(f"assess: the FMU refused a run: {e}")
        section = flight_section(sets, algorithms, envs, command + " --flight-only", default_algorithm(fmu))
        (out / "flight.md").write_text("# Flight assessment\n\n" + section + "\n", encoding="utf-8")
        print(f"assess: wrote {out / 'flight.md'}")
        if args.docs:
            md = pathlib.Path(args.docs) / "assessment.md"
            md.write_text(splice_flight(md, section), encoding="utf-8")
            print(f"assess: rewrote the flight section of {md}")
        print(f"assess: {time.time() - t0:.1f} s of wall time, {cpu_seconds():.1f} s of CPU")
        return 0
    scen = library()
    try:
        results, traces = run_library(fmu, algorithms, envs, scen, args.workers, base)
        flight_sets = run_flight(fmu, algorithms, envs, args.workers, base)
        probe_results = run_probes(fmu, algorithms, envs, args.workers, base, out / "work")
        paper_results = None
        if not args.preset:  # what was traded: [P]'s values on the 6-DOF envelope
            paper = ssp.read(ROOT / "presets" / "paper.ssv")
            paper_results, _ = run_library(fmu, algorithms, {"6-DOF": {}}, scen, args.workers, paper, traces=False)
        omct_results, omct_limited = ({}, {}) if args.no_omct else run_omct(fmu, algorithms, envs, args.workers, base, out / "work")
    except RunError as e:
        raise SystemExit(f"assess: the FMU refused a run: {e}")
    elapsed = time.time() - t0
    flight = flight_section(flight_sets, algorithms, envs, command, default_algorithm(fmu))
    targets = [(fig_dir, "", "figures", out / "report.md")]
    if args.docs:
        d = pathlib.Path(args.docs)
        (d / "figures").mkdir(parents=True, exist_ok=True)
        targets.append((d / "figures", "assess_", "figures", d / "assessment.md"))
    figures = []
    for env in envs:
        key = env.replace("-", "").lower()
        trace_figure(fig_dir / f"traces_{key}.png", results, traces, env, algorithms)
        figures.append(f"traces_{key}.png")
        if omct_results:
            bode_figure(fig_dir / f"omct_{key}.png", omct_results, env, algorithms)
            figures.append(f"omct_{key}.png")
    for fdir, prefix, rel, md in targets:
        if prefix:
            for name in figures:
                shutil.copyfile(fig_dir / name, fdir / f"{prefix}{name}")
        text = report(results, traces, omct_results, omct_limited, algorithms, envs, args.envelope, elapsed,
                      args.workers, fdir, prefix, rel, command, args.preset, paper_results, kept_section(md), flight,
                      probe_section(probe_results, algorithms, envs))
        md.write_text(text, encoding="utf-8")
        print(f"assess: wrote {md}")
    print(f"assess: {elapsed:.1f} s of wall time before the report, {cpu_seconds():.1f} s of CPU in all")
    return 0


if __name__ == "__main__":
    sys.exit(main())
