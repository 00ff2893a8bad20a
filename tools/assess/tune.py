"""`cargo xtask tune`: searches an algorithm's parameters for a platform envelope over the
scenario library, through the packed FMU, and writes an SSP parameter-value preset.

    python tools/assess/tune.py --fmu target/fmu/MotionCueing.fmu --algorithm classical \
        [--envelope key=value,... ...] [--preset FILE.ssv] [--param NAME:LO:HI ...] \
        [--scenarios a,b,...] [--flight] [--budget SECONDS] [--out presets/x.ssv]

The objective (docs/metrics.md for the metrics), over the scenarios of the library (with
--flight: over the flight scenarios of scenarios/flight/ instead, run in aerospace axes as
`cargo xtask assess` runs them):

    J = mean over runs of RMS(perception.error.specificForce)
        + 10 m/s² · Σ_runs Σ_targets max(0, value/target − 1)

a run being one scenario on one envelope (--envelope, repeatable: the search then fits every
envelope given at once; `default` is the FMU's 6-DOF envelope, the default),

with the four targets of issue 12 (wrong-way 0.5 m/s², spurious 1.5 m/s², angular false cue
3 °/s, 10 % of steps limited): a penalty that is zero when every target holds, so inside the
feasible set the search minimises perceived error alone. The optimiser is scipy's bounded
Nelder–Mead (scipy.optimize.minimize) from the current values (its first simplex spans a
fifth of each range), in coordinates scaled to the bounds (logarithmic for positive
parameters whose range spans more than a decade), stopped
when --budget seconds have passed; the best point found is written. Parameters and bounds:
--param, or the defaults of TUNED for the algorithm.
"""

import argparse
import math
import os
import pathlib
import sys
import time

import numpy as np
from scipy import optimize

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(ROOT / "scenarios"))
sys.path.insert(0, str(ROOT / "tools"))

import assess  # noqa: E402
import generate  # noqa: E402
import metrics  # noqa: E402
import ssp  # noqa: E402
from runner import Fmu, RunError  # noqa: E402

PENALTY = 10.0  # m/s² per unit of relative violation

DEG = math.pi / 180.0

#: Default search space per algorithm: name -> (low, high), SI units. `tilt.rateLimit` is
#: shared by every algorithm (00-interface.xml, 3 °/s from the canal threshold) and stays out
#: of the adaptive, optimal and cnsBased spaces so that each algorithm's defaults are its own
#: parameters. cnsBased is the adaptive washout fed with the CNS estimates ([P] 2.4): it has
#: no parameters of its own, so its space is the adaptive one and its tuning is a preset.
TUNED = {
    "classical": {
        "classical.translation.omega": (0.3, 5.0),
        "classical.translation.zeta": (0.5, 2.0),
        "classical.tilt.omega": (0.3, 5.0),
        "classical.rotation.omega": (0.1, 3.0),
        "classical.scaling.specificForce.x.gain": (0.1, 1.0),
        "classical.scaling.specificForce.y.gain": (0.1, 1.0),
        "classical.scaling.specificForce.z.gain": (0.1, 1.0),
        "tilt.rateLimit": (0.5 * DEG, 6.0 * DEG),
    },
    "adaptive": {
        "adaptive.x.initial.lambda": (0.02, 2.0),
        "adaptive.y.initial.lambda": (0.02, 2.0),
        "adaptive.x.initial.gamma": (0.02, 5.0),
        "adaptive.y.initial.gamma": (0.02, 5.0),
        "adaptive.z.initial.lambda": (0.02, 2.0),
        "adaptive.yaw.initial.delta": (0.02, 2.0),
        "adaptive.x.e": (0.2, 5.0),
        "adaptive.y.e": (0.2, 5.0),
        "adaptive.x.rho": (0.1, 100.0),
        "adaptive.y.rho": (0.1, 100.0),
    },
    "optimal": {
        "optimal.pitch.Q.otolith": (1e-3, 10.0),
        "optimal.roll.Q.otolith": (1e-3, 10.0),
        "optimal.pitch.R.tiltRate": (1e-2, 1e3),
        "optimal.roll.R.tiltRate": (1e-2, 1e3),
        "optimal.pitch.Rd.position": (1e-2, 1e3),
        "optimal.roll.Rd.position": (1e-2, 1e3),
        "optimal.pitch.R.acceleration": (1e-2, 1e3),
        "optimal.roll.R.acceleration": (1e-2, 1e3),
        "optimal.yaw.Q.canal": (1e-2, 1e2),
        "optimal.yaw.Rd.angle": (1e-2, 1e3),
        "optimal.heave.Rd.position": (1e-2, 1e3),
    },
}
TUNED["cnsBased"] = dict(TUNED["adaptive"])
#: cnsMpc's own parameters (75-cnsmpc.xml; its mpc.* are shared with mpc and stay out). The
#: perceived angular weight stops at 7 000: above, the return test (tests/envelope.rs) leaves the
#: platform more than 2 % of a limit off neutral (docs/algorithms.md §12.9), which no library
#: run measures.
TUNED["cnsMpc"] = {
    "cnsMpc.weight.perceivedSpecificForce": (4.0, 400.0),
    "cnsMpc.weight.perceivedAngularVelocity": (700.0, 7000.0),
    "cnsMpc.tilt.masking": (0.3, 1.2),
    "cnsMpc.reference.timeConstant": (0.3, 1.5),
}


def objective_terms(results):
    """(J, mean perceived error, penalty, scenarios passing) of {scenario: metrics}."""
    err = float(np.mean([m["perceivedForceRms"] for m in results.values()]))
    pen = sum(max(0.0, m[k] / t - 1.0) for m in results.values() for k, t in metrics.TARGETS.items())
    return err + PENALTY * pen, err, pen, sum(m["pass"] for m in results.values())


class Space:
    """Bounded parameters in coordinates u ∈ [0, 1] (log scale where the range is wide)."""

    def __init__(self, bounds):
        self.names = list(bounds)
        self.lo = np.array([bounds[n][0] for n in self.names], float)
        self.hi = np.array([bounds[n][1] for n in self.names], float)
        self.log = (self.lo > 0) & (self.hi / np.where(self.lo > 0, self.lo, 1) > 10)

    def to_values(self, u):
        u = np.clip(np.asarray(u, float), 0.0, 1.0)
        lin = self.lo + u * (self.hi - self.lo)
        lg = np.exp(np.log(np.where(self.log, self.lo, 1)) + u * (np.log(np.where(self.log, self.hi, 1)) - np.log(np.where(self.log, self.lo, 1))))
        return dict(zip(self.names, np.where(self.log, lg, lin).tolist()))

    def to_unit(self, values):
        x = np.array([values[n] for n in self.names], float)
        x = np.clip(x, self.lo, self.hi)
        lin = (x - self.lo) / (self.hi - self.lo)
        lg = np.log(np.where(self.log, x, 1) / np.where(self.log, self.lo, 1)) / np.log(np.where(self.log, self.hi / np.where(self.log, self.lo, 1), np.e))
        return np.where(self.log, lg, lin)


class Budget(Exception):
    pass


def parse_param(fmu, text):
    parts = text.split(":")
    if len(parts) != 3:
        raise SystemExit(f"--param {text!r}: expected NAME:LOW:HIGH")
    name, lo, hi = parts[0], float(parts[1]), float(parts[2])
    v = fmu.variables.get(name)
    if v is None or v.causality != "parameter" or v.type != "Real":
        raise SystemExit(f"--param: {name!r} is not a Real parameter of the FMU")
    if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
        raise SystemExit(f"--param {name}: need finite LOW < HIGH")
    return name, (lo, hi)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmu", default=str(ROOT / "target" / "fmu" / "MotionCueing.fmu"))
    ap.add_argument("--algorithm", required=True)
    ap.add_argument("--envelope", action="append", default=[],
                    help="as for assess, repeatable (every envelope given is in the objective); "
                         "`default`: the FMU's 6-DOF envelope (the default)")
    ap.add_argument("--preset", help="start from the values of this SSV file")
    ap.add_argument("--param", action="append", default=[], help="NAME:LOW:HIGH, repeatable")
    ap.add_argument("--scenarios", help="comma-separated subset of the library")
    ap.add_argument("--flight", action="store_true", help="tune over the flight scenarios (scenarios/flight/)")
    ap.add_argument("--budget", type=float, default=300.0, help="seconds of search (default 300)")
    ap.add_argument("--out", help="the preset to write (default target/tune/<algorithm>.ssv)")
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    args = ap.parse_args(argv)
    if not (args.budget > 0 and math.isfinite(args.budget)):
        raise SystemExit("--budget must be a positive number of seconds")
    t0 = time.time()
    fmu = Fmu(args.fmu, ROOT / "target" / "tune" / f"work-{args.algorithm}-{os.getpid()}")
    algorithms = fmu.enumeration("algorithm")
    if args.algorithm not in algorithms:
        raise SystemExit(f"--algorithm {args.algorithm!r}: the FMU has {', '.join(algorithms)}")
    specs = args.envelope or ["default"]
    envs = {spec: ({} if spec == "default" else assess.parse_envelope(fmu, spec)) for spec in specs}
    base = ssp.read(args.preset) if args.preset else {}
    bounds = dict(parse_param(fmu, p) for p in args.param) if args.param else TUNED.get(args.algorithm)
    if not bounds:
        raise SystemExit(f"no default search space for {args.algorithm}: give --param NAME:LOW:HIGH")
    scen = assess.flight_library() if args.flight else assess.library()
    if args.scenarios:
        wanted = [s.strip() for s in args.scenarios.split(",") if s.strip()]
        unknown = [s for s in wanted if s not in scen]
        if unknown:
            raise SystemExit(f"--scenarios: unknown {unknown}; the library has {', '.join(scen)}")
        scen = {s: scen[s] for s in wanted}
    space = Space(bounds)
    start = {n: float(base.get(n, fmu.start(n))) for n in space.names}
    evaluations = []
    best = {"J": math.inf}

    def evaluate(values):
        runs = {e: {**base, **values, **p} for e, p in envs.items()}
        res, _ = assess.run_library(fmu, [args.algorithm], runs, scen, args.workers, traces=False, quiet=True, flight=args.flight)
        return {(e, s): res[(e, args.algorithm, s)] for e in envs for s in scen}

    def f(u):
        if time.time() - t0 > args.budget and evaluations:
            raise Budget()
        values = space.to_values(u)
        try:
            results = evaluate(values)
        except RunError as e:  # the FMU refused these values: the worst objective, go on
            print(f"  eval {len(evaluations) + 1:3d}: refused by the FMU ({e})", flush=True)
            evaluations.append(math.inf)
            return 1e6
        J, err, pen, passing = objective_terms(results)
        evaluations.append(J)
        if J < best["J"]:
            best.update(J=J, err=err, pen=pen, passing=passing, values=values, results=results)
        print(f"  eval {len(evaluations):3d}: J = {J:.3f} (perceived {err:.3f} m/s², penalty {pen:.3f}, "
              f"{passing}/{len(results)} pass) best {best['J']:.3f}, {time.time() - t0:.0f} s", flush=True)
        return J

    print(f"tune: {args.algorithm}, {len(space.names)} parameters, {len(scen)} scenarios × {len(envs)} envelopes, budget {args.budget:.0f} s", flush=True)
    u0 = space.to_unit(start)
    J0 = f(u0)
    if not math.isfinite(best["J"]):
        raise SystemExit("tune: the FMU refused the start values; see the message above")
    initial = dict(best)
    # the first simplex spans a fifth of each parameter's (scaled) range from the start point
    simplex = [u0] + [np.where(np.arange(len(u0)) == i, u0[i] + (0.2 if u0[i] <= 0.8 else -0.2), u0) for i in range(len(u0))]
    try:
        optimize.minimize(f, u0, method="Nelder-Mead", bounds=[(0.0, 1.0)] * len(u0),
                          options={"maxfev": 100000, "xatol": 1e-3, "fatol": 1e-4, "initial_simplex": np.array(simplex)})
    except Budget:
        pass
    elapsed = time.time() - t0
    out = pathlib.Path(args.out or ROOT / "target" / "tune" / f"{args.algorithm}.ssv")
    out.parent.mkdir(parents=True, exist_ok=True)
    params = ssp.model_parameters()
    entries = [("algorithm", "Enumeration", args.algorithm, None)]
    for n, v in best["values"].items():
        entries.append((n, "Real", ssp.format_real(v), params.get(n, {}).get("unit")))
    for n, v in base.items():
        if n not in best["values"] and n != "algorithm":
            p = params.get(n, {"type": "Real", "unit": None})
            text = ssp.format_real(v) if p["type"] == "Real" else (str(v).lower() if isinstance(v, bool) else str(v))
            entries.append((n, p["type"], text, p.get("unit")))
    env_text = " and ".join("the FMU's default 6-DOF envelope" if e == "default" else e for e in envs)
    description = (
        f"{args.algorithm} tuned by `cargo xtask tune --algorithm {args.algorithm}"
        + "".join(f" --envelope {e}" for e in args.envelope)
        + (f" --preset {pathlib.Path(args.preset).name}" if args.preset else "")
        + "".join(f" --param {p}" for p in args.param)
        + (" --flight" if args.flight else "")
        + f" --budget {args.budget:g}` for {env_text} over {', '.join(scen)}: "
        f"J {J0:.3f} -> {best['J']:.3f} (mean RMS perceived specific-force error "
        f"{initial['err']:.3f} -> {best['err']:.3f} m/s², penalty {initial['pen']:.3f} -> {best['pen']:.3f}, "
        f"{initial['passing']} -> {best['passing']} of {len(scen) * len(envs)} runs meeting every target) "
        f"in {len(evaluations)} evaluations, {elapsed:.0f} s. Sets no envelope."
    )
    out.write_text(ssp.write(out, out.stem, description, entries), encoding="utf-8")
    print(f"tune: {description}")
    print(f"tune: wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
