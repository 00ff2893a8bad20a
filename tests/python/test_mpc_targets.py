"""The targets of issue 13 for algorithm = mpc on every scenario of the library, through the
packed FMU, without and with preview.

With its default parameters and only `algorithm = mpc` set (and `fd301.enabled = true` for the
FD301), the FMU must give on every scenario of scenarios/: no wrong-way cue above 0.5 m/s², no
spurious cue above 1.5 m/s² (1.0 with preview: `mpc.preview.file` = the scenario's own CSV), no
angular false cue above 3 °/s (the metrics of tools/assess/metrics.py, docs/metrics.md) and an
output stage that shapes at most 1 % of the steps (the MPC keeps to the limits itself) — on the
default 6-DOF envelope and on the FD301. With preview its mean perceived specific-force error
over the library is lower than without, and the lowest of the algorithms that meet the
false-cue targets (each with its defaults), on both envelopes.
"""

import math
import sys

import numpy as np
import pytest
from conftest import FMU, ROOT

sys.path.insert(0, str(ROOT / "tools" / "assess"))
sys.path.insert(0, str(ROOT / "scenarios"))

import generate  # noqa: E402
import metrics  # noqa: E402
import runner  # noqa: E402

DT = 1e-3
SCENARIOS = list(generate.SCENARIOS)
ENVELOPES = {"6dof": {}, "fd301": {"fd301.enabled": True}}
TARGETS = {"wrongWay": 0.5, "spurious": 1.5, "angularFalse": math.radians(3.0), "limitedShare": 0.01}
PREVIEW_TARGETS = {**TARGETS, "spurious": 1.0}
#: The assessed columns: the algorithms with their defaults, and mpc with preview.
COLUMNS = ["classical", "adaptive", "optimal", "cnsBased", "mpc", "mpc+preview"]


def column_params(fmu, column, name):
    """`algorithm` (and for mpc+preview, `mpc.preview.file` = the scenario's CSV, absolute)."""
    if column == "mpc+preview":
        return {"algorithm": fmu.enumeration("algorithm")["mpc"],
                "mpc.preview.file": str((ROOT / "scenarios" / f"{name}.csv").resolve())}
    return {"algorithm": fmu.enumeration("algorithm")[column]}


@pytest.fixture(scope="module")
def fmu(tmp_path_factory):
    if not FMU.exists():
        pytest.fail(f"{FMU} does not exist: run `cargo xtask fmu` (cargo xtask test does)")
    return runner.Fmu(FMU, workdir=tmp_path_factory.mktemp("mpc_targets"))


@pytest.fixture(scope="module")
def assessed(fmu):
    keys, cases = [], []
    for env, base in ENVELOPES.items():
        for column in COLUMNS:
            for name in SCENARIOS:
                table = generate.read_csv(ROOT / "scenarios" / f"{name}.csv")
                params = {**base, **column_params(fmu, column, name)}
                cases.append(runner.Case(inputs=runner.resample(table, DT), dt=DT, params=params,
                                         label=f"{column}/{name}/{env}"))
                keys.append((column, name, env, base))
    results = fmu.run_many(cases, workers=2)
    return {(column, name, env): metrics.assess_run(case.inputs, r, DT, metrics.envelope(base, fmu.start))
            for (column, name, env, base), case, r in zip(keys, cases, results)}


def summary(m):
    return (f"wrongWay {m['wrongWay']:.2f} m/s², spurious {m['spurious']:.2f} m/s², "
            f"angularFalse {np.degrees(m['angularFalse']):.2f} °/s, limited {100 * m['limitedShare']:.2f} %")


@pytest.mark.heavy  # the whole library x 6 columns x 2 envelopes: cargo xtask test --all
@pytest.mark.parametrize("column", ["mpc", "mpc+preview"])
@pytest.mark.parametrize("env", ENVELOPES)
@pytest.mark.parametrize("name", SCENARIOS)
def test_mpc_meets_the_false_cue_targets(assessed, column, name, env):
    m = assessed[(column, name, env)]
    targets = PREVIEW_TARGETS if column == "mpc+preview" else TARGETS
    failed = [k for k, limit in targets.items() if not m[k] <= limit]
    assert not failed, f"{column}, {name} on {env}: {', '.join(failed)} above target: {summary(m)}"


def mean_error(assessed, column, env):
    return float(np.mean([assessed[(column, n, env)]["perceivedForceRms"] for n in SCENARIOS]))


@pytest.mark.heavy  # the whole library x 6 columns x 2 envelopes: cargo xtask test --all
@pytest.mark.parametrize("env", ENVELOPES)
def test_with_preview_the_perception_error_falls(assessed, env):
    """The preview is used, and pays: the mean perceived specific-force error over the
    library is lower with the vehicle's future known than without."""
    assert mean_error(assessed, "mpc+preview", env) < mean_error(assessed, "mpc", env)


@pytest.mark.heavy  # the whole library x 6 columns x 2 envelopes: cargo xtask test --all
@pytest.mark.parametrize("env", ENVELOPES)
def test_mpc_has_the_lowest_perception_error_of_the_algorithms_meeting_the_targets(assessed, env):
    """Among the columns whose every run on this envelope meets the false-cue targets, mpc has
    the lowest mean perceived specific-force error without preview, and mpc with preview the
    lowest of all of them."""
    passing = [c for c in COLUMNS
               if all(all(assessed[(c, n, env)][k] <= v
                          for k, v in (PREVIEW_TARGETS if c == "mpc+preview" else TARGETS).items())
                      for n in SCENARIOS)]
    assert {"mpc", "mpc+preview"} <= set(passing), passing
    mean = {c: mean_error(assessed, c, env) for c in passing}
    assert min(mean, key=mean.get) == "mpc+preview", mean
    assert min((c for c in mean if c != "mpc+preview"), key=mean.get) == "mpc", mean


@pytest.mark.heavy  # the whole library x 6 columns x 2 envelopes: cargo xtask test --all
@pytest.mark.parametrize("env", ENVELOPES)
def test_mpc_cues_something(assessed, env):
    """The targets are not met by doing nothing: the cue follows the vehicle (the physical
    specific-force difference is smaller than the vehicle's own force) on the sustained manoeuvres."""
    for name in ("launch", "corner", "stepSteer"):
        m = assessed[("mpc", name, env)]
        axis = "x" if name == "launch" else "y"
        assert m[f"forceCorrelation.{axis}"] > 0.5, (name, env, m[f"forceCorrelation.{axis}"])


def main():
    """`target/venv/bin/python tests/python/test_mpc_targets.py [COLUMN]`: the table of the
    metrics above per scenario and envelope (the numbers of docs/algorithms.md §12); COLUMN is
    an algorithm or `mpc+preview` (default mpc)."""
    import tempfile

    alg = sys.argv[1] if len(sys.argv) > 1 else "mpc"
    f = runner.Fmu(FMU, workdir=tempfile.mkdtemp(prefix="mpc-targets-"))
    for env, base in ENVELOPES.items():
        cases = [runner.Case(inputs=runner.resample(generate.read_csv(ROOT / "scenarios" / f"{n}.csv"), DT), dt=DT,
                             params={**base, **column_params(f, alg, n)}, label=n) for n in SCENARIOS]
        ms = [metrics.assess_run(c.inputs, r, DT, metrics.envelope(base, f.start))
              for c, r in zip(cases, f.run_many(cases, workers=2))]
        print(f"{alg} on {env}")
        for n, m in zip(SCENARIOS, ms):
            print(f"  {n:17s} {summary(m)}, perceived force RMS {m['perceivedForceRms']:.3f} m/s²")
        worst = {k: max(m[k] for m in ms) for k in TARGETS}
        print(f"  worst: {summary(worst)}; mean perceived force RMS {np.mean([m['perceivedForceRms'] for m in ms]):.3f} m/s²")


if __name__ == "__main__":
    main()
