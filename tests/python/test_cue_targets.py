"""The cue targets of issue 12 (point 5) on every scenario of the library, through the packed FMU.

With its default parameters (the default algorithm, nothing else set but the platform) the FMU
must give on every scenario of scenarios/: no wrong-way cue above 0.5 m/s², no spurious cue
above 1.5 m/s², no angular false cue above 3 °/s (vehicle and platform smoothed alike over
0.1 s) and an output stage that shapes at most 10 % of the steps — on the default 6-DOF
envelope, with only fd301.enabled = true, and on a user envelope (every platform limit halved).
The metrics are those of tools/assess/metrics.py (docs/metrics.md), defined once.

Where the defaults do not yet meet a target, the case is listed in SHORT with what it measured
(the command in its comment): a strict expected failure, so a case that starts to pass fails
the suite until it is removed from the list, and a case not listed must pass.
"""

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
ENVELOPES = ("6dof", "fd301", "halved")
AXES = ("surge", "sway", "heave", "roll", "pitch", "yaw")

# (scenario, envelope): the targets the defaults miss there, as measured with
# `target/venv/bin/python -m pytest tests/python/test_cue_targets.py -q -rx` (the reason
# strings print the measured values).
SHORT = {}


def envelope_params(fmu, name):
    if name == "fd301":
        return {"fd301.enabled": True}
    if name == "halved":
        return {f"{p}{a}": 0.5 * fmu.start(f"{p}{a}") for a in AXES
                for p in ("platform.limit.", "platform.limit.velocity.", "platform.limit.acceleration.")}
    return {}


@pytest.fixture(scope="module")
def fmu(tmp_path_factory):
    if not FMU.exists():
        pytest.fail(f"{FMU} does not exist: run `cargo xtask fmu` (cargo xtask test does)")
    return runner.Fmu(FMU, workdir=tmp_path_factory.mktemp("targets"))


@pytest.fixture(scope="module")
def assessed(fmu):
    keys, cases = [], []
    for env in ENVELOPES:
        params = envelope_params(fmu, env)
        for name in SCENARIOS:
            table = generate.read_csv(ROOT / "scenarios" / f"{name}.csv")
            cases.append(runner.Case(inputs=runner.resample(table, DT), dt=DT, params=params, label=f"{name}/{env}"))
            keys.append((name, env, params))
    results = fmu.run_many(cases, workers=2)
    out = {}
    for (name, env, params), case, r in zip(keys, cases, results):
        out[(name, env)] = metrics.assess_run(case.inputs, r, DT, metrics.envelope(params, fmu.start))
    return out


def summary(m):
    return (f"wrongWay {m['wrongWay']:.2f} m/s², spurious {m['spurious']:.2f} m/s², "
            f"angularFalse {np.degrees(m['angularFalse']):.2f} °/s, limited {100 * m['limitedShare']:.1f} %")


@pytest.mark.parametrize("env", ENVELOPES)
@pytest.mark.parametrize("name", SCENARIOS)
def test_the_defaults_meet_the_cue_targets(assessed, name, env, request):
    m = assessed[(name, env)]
    if (name, env) in SHORT:
        request.applymarker(pytest.mark.xfail(strict=True, reason=f"{SHORT[(name, env)]}; now {summary(m)}"))
    failed = [k for k, limit in metrics.TARGETS.items() if not m[k] <= limit]
    assert not failed, f"{name} on {env}: {', '.join(failed)} above target: {summary(m)}"


def test_the_default_algorithm_is_what_the_targets_were_measured_for(fmu):
    """The targets above hold for the default algorithm; naming it here makes a change of
    the default a conscious one (retune, re-measure SHORT)."""
    assert fmu.start("algorithm") == fmu.enumeration("algorithm")["classical"]
