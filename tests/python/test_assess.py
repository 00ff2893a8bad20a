"""The command-line side of `cargo xtask assess` and `tune`: the user envelope is parsed into
FMU parameters (a scale halves every platform limit; a bad value names the parameter), and a
short tuning run writes a preset that reads back with its parameters inside their bounds; the
flight scenarios' runs in aerospace axes are measured as the same motion in ISO 8855."""

import sys

import numpy as np
import pytest
from conftest import ROOT

sys.path.insert(0, str(ROOT / "tools" / "assess"))
sys.path.insert(0, str(ROOT / "tools"))

import assess  # noqa: E402
import metrics  # noqa: E402
import ssp  # noqa: E402
import tune  # noqa: E402
from motion_cueing_interface import ENUMERATIONS  # noqa: E402
from runner import Fmu  # noqa: E402


@pytest.fixture(scope="module")
def fmu(fmu_path, tmp_path_factory):
    return Fmu(fmu_path, tmp_path_factory.mktemp("work"))


def test_scale_halves_every_platform_limit_and_names_are_checked(fmu):
    env = assess.parse_envelope(fmu, "scale=0.5, platform.limit.yaw=0.1")
    limits = [v.name for v in fmu.md.modelVariables if v.name.startswith("platform.limit.")]
    assert len(limits) == 18
    for name in limits:
        want = 0.1 if name == "platform.limit.yaw" else fmu.start(name) / 2
        assert env[name] == pytest.approx(want), name
    assert assess.parse_envelope(fmu, "fd301.enabled=true") == {"fd301.enabled": True}
    for bad, msg in [("platform.limit.surge=abc", "platform.limit.surge needs a number"),
                     ("nothing.here=1", "no parameter 'nothing.here'"),
                     ("scale=-1", "scale must be positive"),
                     ("platform.limit.surge", "not name=value"),
                     ("platform.limit.heave=nan", "must be finite"),
                     ("platform.limit.surge=-1", r"platform.limit.surge = -1 is outside its range \[0, 1000\] m")]:
        with pytest.raises(SystemExit, match=msg):
            assess.parse_envelope(fmu, bad)
    # the algorithms come from the FMU's enumeration, not from a list in the tools: every item of
    # the generated interface module, in its order, with its value
    assert list(fmu.enumeration("algorithm").items()) == list(ENUMERATIONS["Algorithm"].items())


def test_objective_is_the_perceived_error_when_every_target_holds():
    ok = {"perceivedForceRms": 1.2, "pass": True, **{k: t * 0.9 for k, t in metrics.TARGETS.items()}}
    bad = {**ok, "pass": False, "wrongWay": 1.0}
    J, err, pen, passing = tune.objective_terms({"a": ok, "b": dict(ok, perceivedForceRms=1.4)})
    assert (J, pen, passing) == (pytest.approx(1.3), 0.0, 2)
    J, err, pen, _ = tune.objective_terms({"a": ok, "b": bad})
    assert pen == pytest.approx(1.0 / 0.5 - 1.0) and J == pytest.approx(err + tune.PENALTY * pen)


def test_a_short_tuning_run_writes_a_preset_in_bounds(fmu_path, tmp_path):
    out = tmp_path / "quick.ssv"
    rc = tune.main(["--fmu", fmu_path, "--algorithm", "classical", "--scenarios", "hardBrake",
                    "--param", "classical.translation.omega:0.5:3", "--param", "classical.scaling.specificForce.x.gain:0.2:1",
                    "--budget", "3", "--out", str(out), "--envelope", "scale=0.5"])
    assert rc == 0
    values = ssp.read(out)
    assert values["algorithm"] == "classical"
    assert 0.5 <= values["classical.translation.omega"] <= 3.0
    assert 0.2 <= values["classical.scaling.specificForce.x.gain"] <= 1.0
    text = out.read_text(encoding="utf-8")
    assert "--envelope scale=0.5" in text and "evaluations" in text


def test_the_runner_sets_a_string_parameter_such_as_the_preview_file(fmu, tmp_path):
    """runner.c's `string VR TEXT` reaches fmi2SetString: a scenario CSV given as
    mpc.preview.file runs; a missing one stops the run with the FMU's error naming it."""
    from runner import Case, RunError

    n = 50
    inputs = {"vehicle.acceleration.x": [0.0] * (n + 1)}
    scenario = ROOT / "scenarios" / "hardBrake.csv"
    params = {"algorithm": "mpc", "mpc.preview.file": str(scenario)}
    out = fmu.run(Case(inputs=inputs, dt=0.01, params=params, outputs=("platform.surge",)))
    assert len(out["platform.surge"]) == n + 1
    missing = tmp_path / "no such file.csv"
    with pytest.raises(RunError, match="fmi2ExitInitializationMode") as e:
        fmu.run(Case(inputs=inputs, dt=0.01, params={"algorithm": "mpc", "mpc.preview.file": str(missing)},
                     outputs=("platform.surge",)))
    assert "mpc.preview.file" in str(e.value) and str(missing) in str(e.value)
    with pytest.raises(ValueError, match="one line"):
        fmu._param_line("mpc.preview.file", "a\nb")


@pytest.mark.parametrize("algorithm", ["classical", "optimal"])
def test_a_flight_run_in_aerospace_axes_measures_as_the_same_run_in_iso8855(fmu, algorithm):
    """The flight scenarios run with frame = aerospace (assess.FLIGHT_PARAMS) and are measured
    through metrics.aerospace_to_iso: their outputs so converted are those of the same motion
    given in ISO 8855 axes, and so are their metrics."""
    from runner import Case, resample

    table = assess.generate_flight.read_csv(assess.FLIGHT_DIR / "uncoordinatedTurn.csv")
    inputs = {k: v[:20001] for k, v in resample(table, 0.001).items()}  # the first 20 s
    aero = fmu.run(Case(inputs=inputs, dt=0.001, params={"algorithm": algorithm, **assess.FLIGHT_PARAMS},
                        outputs=assess.LIBRARY_OUTPUTS))
    iso = fmu.run(Case(inputs=metrics.aerospace_to_iso(inputs), dt=0.001,
                       params={"algorithm": algorithm, "frame": "iso8855", "vehicle.accelerationKind": "kinematic"},
                       outputs=assess.LIBRARY_OUTPUTS))
    converted = metrics.aerospace_to_iso(aero)
    assert max(abs(x) for x in iso["platform.pitch"]) > 1e-3 and max(abs(x) for x in iso["platform.sway"]) > 1e-3
    for name in assess.LIBRARY_OUTPUTS:
        assert converted[name] == pytest.approx(iso[name], abs=1e-9), name
    limits = metrics.envelope({}, fmu.start)
    a = metrics.assess_run(metrics.aerospace_to_iso(inputs), converted, 0.001, limits)
    b = metrics.assess_run(metrics.aerospace_to_iso(inputs), iso, 0.001, limits)
    assert a["wrongWay"] == pytest.approx(b["wrongWay"]) and a["spurious"] == pytest.approx(b["spurious"])


def test_the_flight_section_is_spliced_in_place_of_the_old_one(tmp_path):
    md = tmp_path / "assessment.md"
    md.write_text("# Cue assessment\n\nintro\n\n## OMCT\n\nbode\n", encoding="utf-8")
    first = assess.FLIGHT_BEGIN + "\nfirst\n" + assess.FLIGHT_END
    md.write_text(assess.splice_flight(md, first), encoding="utf-8")
    text = md.read_text(encoding="utf-8")
    assert text.index("intro") < text.index("first") < text.index("## OMCT")
    second = assess.FLIGHT_BEGIN + "\nsecond\n" + assess.FLIGHT_END
    text = assess.splice_flight(md, second)
    assert "first" not in text and text.count(assess.FLIGHT_BEGIN) == 1 and "bode" in text and "intro" in text


def test_every_default_search_space_names_real_parameters_around_their_start(fmu):
    # TUNED's names are the FMU's tunable-at-initialisation parameters (a typo would only show
    # when someone tunes), each range positive and ordered; cnsMpc's contains its defaults, so
    # that its search starts from the shipped values.
    variables = {v.name: v for v in fmu.md.modelVariables}
    for algorithm, space in tune.TUNED.items():
        assert algorithm in fmu.enumeration("algorithm"), algorithm
        for name, (lo, hi) in space.items():
            assert name in variables and variables[name].causality == "parameter", (algorithm, name)
            assert 0 < lo < hi, (algorithm, name)
    for name, (lo, hi) in tune.TUNED["cnsMpc"].items():
        assert lo <= fmu.start(name) <= hi, name


def test_set_values_are_checked_and_named_by_the_option(fmu):
    assert assess.parse_value(fmu, "cnsMpc.tilt.forceShare.roll", "0.3", "--set") == 0.3
    with pytest.raises(SystemExit, match="--set: cnsMpc.tilt.holdTime = -1 is outside its range"):
        assess.parse_value(fmu, "cnsMpc.tilt.holdTime", "-1", "--set")
    with pytest.raises(SystemExit, match="--set: the FMU has no parameter 'no.such'"):
        assess.parse_value(fmu, "no.such", "1", "--set")


def test_the_s_bends_reverse_a_held_corner_in_their_time(tmp_path):
    # generate.PROBES (the section "Beyond the library"): the car's lateral specific force at
    # the head holds ≈ 4 m/s² one way, then crosses from +3 to −3 m/s² within about the
    # reversal time (the steer's C¹ blend: the force follows it through the tyres' lag), and
    # holds the other way.
    import generate

    probes = assess.probe_library(tmp_path)
    assert list(probes) == list(generate.PROBES) and len(probes) == 3
    for name, inputs in probes.items():
        reversal = float(name.removeprefix("sBend").removesuffix("s"))
        t = np.arange(len(inputs["vehicle.acceleration.y"])) * assess.DT
        ay = np.asarray(inputs["vehicle.acceleration.y"])
        held = (t > 5.0) & (t < 7.5)
        after = (t > 10.0 + reversal) & (t < 13.5 + reversal)
        assert 3.7 < ay[held].mean() < 4.3 and -4.3 < ay[after].mean() < -3.7, name
        up, down = t[np.argmax((ay < 3.0) & (t > 7.5))], t[np.argmax((ay < -3.0) & (t > 7.5))]
        assert 0.4 * reversal < down - up < 1.5 * reversal + 0.3, (name, down - up)
        assert (tmp_path / f"{name}.csv").exists()


def test_the_tradeoff_summary_and_table_mark_what_misses(fmu):
    """tools/assess/tradeoff.py: a variant's row takes the mean of the library's errors, counts
    its passing runs and the S-bend runs within the wrong-way target, and names where the
    largest S-bend cue is; the table bolds what misses a target and names the variants meeting
    all three. Its variants name real parameters."""
    import tradeoff

    names = {v.name for v in fmu.md.modelVariables}
    for _, params in tradeoff.VARIANTS:
        assert set(params) <= names
    library = [{"perceivedForceRms": 1.2, "pass": True}, {"perceivedForceRms": 1.5, "pass": False}]
    probes = [(("6-DOF", "sBend1s"), {"wrongWay": 0.3}), (("FD301", "sBend0.5s"), {"wrongWay": 0.7})]
    row = tradeoff.summary(library, probes)
    assert row == {"error": pytest.approx(1.35), "passing": 1, "runs": 2, "sbend": 0.7,
                   "sbend_at": ("FD301", "sBend0.5s"), "sbend_within": 1, "sbend_runs": 2}
    good = tradeoff.summary([{"perceivedForceRms": 1.3, "pass": True}], [(("user", "sBend2s"), {"wrongWay": 0.4})])
    text = tradeoff.section({"a": row, "b": good}, "cmd", "figures/x.png")
    assert "| a | 1.350 | 1/2 | **0.70** | FD301 sBend0.5s | 1/2 |" in text
    assert "| b | 1.300 | 1/1 | 0.40 | user sBend2s | 1/1 |" in text
    assert "wrong-way target: b." in text
    slow = tradeoff.summary([{"perceivedForceRms": 1.45, "pass": True}], [(("user", "sBend2s"), {"wrongWay": 0.4})])
    assert "| c | **1.450** |" in tradeoff.section({"c": slow}, "cmd", "x.png")
    assert "wrong-way target: none." in tradeoff.section({"c": slow}, "cmd", "x.png")
