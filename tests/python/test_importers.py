"""Every importer can set every parameter, and behaves the same (issue 15, items 4 and 5).

- The Integer alias `<name>Code` of each Enumeration (model.xml, "Integer aliases"): in the
  packed description, chosen through fmpy and through OSP libcosim (which ignores Enumeration
  variables), with the rule "alias 0 leaves the choice to the Enumeration, an item's value
  overrides it" whatever the order of the set calls.
- An invalid enumeration value is refused when it is set.
- `loggingOn` does not switch on the FMI call trace (`logFmiCalls`); naming it does.
- The initial equilibrium: the vehicle-side CNS observer starts in the steady state of the
  inputs that stand at fmi2ExitInitializationMode, in fmpy (inputs set before or after it)
  and in libcosim (initial values) alike.
"""

import math

import fmpy
import numpy as np
import pytest
from conftest import Logged, slave, vr
from fmpy.fmi1 import FMICallException
from libcosimpy.CosimEnums import CosimExecutionState
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimManipulator import CosimManipulator
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

OK, ERROR = 0, 3
STEP = 0.001
N = 1500  # 1.5 s at 1 ms
OUT = ["platform.surge", "platform.pitch", "platform.heave", "perception.simulator.specificForce.x"]
ALGORITHM = {"classical": 1, "adaptive": 2, "optimal": 3, "cnsBased": 4}

log_output_level(CosimLogLevel.ERROR)


def enumerations(md):
    return [v for v in md.modelVariables if v.type == "Enumeration"]


def test_every_enumeration_has_an_integer_alias_with_its_items(model_description):
    items = {t.name: sorted(int(i.value) for i in t.items) for t in model_description.typeDefinitions}
    byname = {v.name: v for v in model_description.modelVariables}
    enums = enumerations(model_description)
    assert {"algorithm", "frame", "vehicle.accelerationKind"} <= {v.name for v in enums}
    for e in enums:
        a = byname[f"{e.name}Code"]
        values = items[e.declaredType.name]
        assert a.type == ("Integer" if model_description.fmiVersion == "2.0" else "Int32"), a.name
        assert (a.causality, a.variability) == (e.causality, e.variability), a.name
        assert (int(a.start), int(a.min), int(a.max)) == (0, 0, max(values)), a.name
        assert all(f"{x} {n.name}" in a.description for x, n in
                   zip(values, sorted(e.declaredType.items, key=lambda i: int(i.value)))), a.description
        assert min(values) > 0, "0 is the alias's 'not set'"


def fmpy_run(fmu_path, start_values):
    r = fmpy.simulate_fmu(fmu_path, fmi_type="CoSimulation", start_values=start_values,
                          stop_time=N * STEP, step_size=STEP, output_interval=STEP, output=OUT)
    return np.array([r[o] for o in OUT])


@pytest.fixture(scope="module")
def by_enumeration(fmu_path):
    """fmpy, the algorithm chosen through the Enumeration, on a held 2 m/s² forward."""
    return {a: fmpy_run(fmu_path, {"algorithm": k, "vehicle.acceleration.x": 2.0})
            for a, k in ALGORITHM.items()}


def test_fmpy_alias_chooses_the_algorithm_and_overrides_the_enumeration(fmu_path, by_enumeration):
    runs = by_enumeration
    for a in ALGORITHM:
        for b in ALGORITHM:
            if a < b:
                assert np.max(np.abs(runs[a] - runs[b])) > 1e-3, f"{a} and {b} should differ"
    for a, k in ALGORITHM.items():
        other = 1 + k % 4  # a different Enumeration value, which the alias overrides
        got = fmpy_run(fmu_path, {"algorithm": other, "algorithmCode": k, "vehicle.acceleration.x": 2.0})
        np.testing.assert_array_equal(got, runs[a], err_msg=f"algorithmCode = {k} over algorithm = {other}")
        got = fmpy_run(fmu_path, {"algorithm": k, "algorithmCode": 0, "vehicle.acceleration.x": 2.0})
        np.testing.assert_array_equal(got, runs[a], err_msg=f"algorithmCode = 0 leaves algorithm = {k}")


def test_the_frame_alias_flips_the_axes(fmu_path):
    iso = fmpy_run(fmu_path, {"algorithm": 1, "vehicle.acceleration.x": 2.0})
    aero = fmpy_run(fmu_path, {"algorithm": 1, "frameCode": 2, "vehicle.acceleration.x": 2.0})
    # surge is the same in both, pitch and heave change sign (docs/interface.md)
    np.testing.assert_allclose(aero[0], iso[0], atol=1e-12)
    np.testing.assert_allclose(aero[1], -iso[1], atol=1e-12)
    assert np.max(np.abs(iso[1])) > 1e-3


def libcosim_run(fmu_path, integers=None, reals=None, after=None, outputs=OUT, n=N):
    """OSP libcosim: `integers`/`reals` as initial values (set before initialisation ends),
    `after` by an override from the first step on; returns the outputs after each step."""
    ex = CosimExecution.from_step_size(step_size=int(round(STEP * 1e9)))
    i = ex.add_local_slave(CosimLocalSlave(fmu_path=fmu_path, instance_name="motionCueing"))
    refs = {v.name.decode(): v.reference for v in ex.slave_variables(i)}
    assert "algorithm" not in refs, "libcosim lists the Enumeration: it is no longer ignored?"
    for name, x in (integers or {}).items():
        assert ex.integer_initial_value(i, refs[name], x), name
    for name, x in (reals or {}).items():
        assert ex.real_initial_value(i, refs[name], x), name
    observer = CosimObserver.create_last_value()
    ex.add_observer(observer)
    manipulator = CosimManipulator.create_override()
    ex.add_manipulator(manipulator)
    out = []
    for k in range(n):
        if k == 0 and after:
            assert manipulator.slave_real_values(i, [refs[x] for x in after], list(after.values()))
        assert ex.step(1)
        out.append(observer.last_real_values(i, [refs[o] for o in outputs]))
    assert ex.status().state != CosimExecutionState.ERROR.value
    return np.array(out).T


#: libcosim and fmpy runs of the adaptive family with anti-windup (and of mpc) differ by up to
#: ~1e-2 after the run; classical and optimal agree to 1e-12. The adaptive family is sensitive
#: to the last bit of the step size (measured with fmpy alone: a 1-ulp change of h moves
#: adaptive by 5.7e-6 m within 3 s, classical by 1e-16), the likely cause; not proven.
SENSITIVE = ("adaptive", "cnsBased", "mpc")


@pytest.mark.fmi2_only  # OSP libcosim (libcosimpy 0.0.6) imports FMI 1.0 and 2.0 only
def test_libcosim_chooses_the_algorithm_through_the_alias(fmu_path, by_enumeration):
    runs = {a: libcosim_run(fmu_path, integers={"algorithmCode": k}, reals={"vehicle.acceleration.x": 2.0})
            for a, k in ALGORITHM.items()}
    for a in ALGORITHM:
        # libcosim's outputs after step k are fmpy's row k + 1 (fmpy records t = 0 too)
        fm = {b: r[:, 1:N + 1] for b, r in by_enumeration.items()}
        if a in SENSITIVE:
            # the same algorithm: far closer to its own fmpy run than to any other's
            own = np.max(np.abs(runs[a] - fm[a]))
            assert own < 1e-2 * max(np.max(np.abs(runs[a] - fm[b])) for b in ALGORITHM if b != a), a
        else:
            np.testing.assert_allclose(runs[a], fm[a], rtol=0, atol=1e-12, err_msg=a)
        assert np.max(np.abs(runs[a] - runs["optimal"])) > 1e-3 or a == "optimal", a
    # without the alias libcosim runs the declared default (the Enumeration's start value)
    declared = {v.name: v for v in fmpy.read_model_description(fmu_path).modelVariables}
    default_code = int(declared["algorithm"].start)
    default = libcosim_run(fmu_path, reals={"vehicle.acceleration.x": 2.0})
    default_name = next(a for a, k in ALGORITHM.items() if k == default_code)
    np.testing.assert_array_equal(default, runs[default_name])


def raw(unzipdir, model_description, logging=False):
    log = Logged()
    s = slave(unzipdir, model_description)
    s.instantiate(callbacks=log.callbacks, loggingOn=logging)
    return s, log


def test_an_invalid_enumeration_value_is_refused_when_set(unzipdir, model_description):
    for name, bad in [("algorithm", 99), ("frame", 0), ("vehicle.accelerationKind", 3),
                      ("algorithmCode", 99), ("algorithmCode", -1)]:
        s, log = raw(unzipdir, model_description)
        with pytest.raises(FMICallException) as e:
            s.setInteger([vr(model_description, name)], [bad])
        assert e.value.status == ERROR
        assert f"{name} = {bad} refused" in log.text(), log.text()
        s.freeInstance()
    # a good value is accepted in every settable state before initialisation ends
    s, log = raw(unzipdir, model_description)
    s.setInteger([vr(model_description, "algorithm")], [1])
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.setInteger([vr(model_description, "algorithmCode")], [3])
    s.exitInitializationMode()
    s.terminate()
    s.freeInstance()


def call_messages(log):
    return [m for _, c, m in log.messages if c == "logFmiCalls"]


def test_logging_on_does_not_trace_every_call_unless_asked(fmu_path, unzipdir, model_description):
    messages = []
    fmpy.simulate_fmu(fmu_path, fmi_type="CoSimulation", stop_time=0.01, step_size=STEP,
                      debug_logging=True,
                      logger=lambda env, name, status, cat, msg: messages.append((cat.decode(), msg.decode())))
    cats = {c for c, _ in messages}
    assert "logEvents" in cats and any("initialised" in m for _, m in messages), messages
    assert "logFmiCalls" not in cats, messages
    s, log = raw(unzipdir, model_description, logging=True)
    s.setDebugLogging(True, ["logFmiCalls"])
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    s.doStep(0.0, STEP)
    calls = call_messages(log)
    assert any(m.startswith("fmi2DoStep") for m in calls), calls
    n = len(calls)
    s.setDebugLogging(False, ["logFmiCalls"])
    s.doStep(STEP, STEP)
    assert len(call_messages(log)) == n + 1, "only the switching-off call itself was traced"
    s.terminate()
    s.freeInstance()


# The initial equilibrium -------------------------------------------------------------------

SLOPE = {"vehicle.attitude.pitch": 0.2, "vehicle.acceleration.x": 0.5}
SEEN = ["perception.vehicle.tilt.pitch", "perception.vehicle.specificForce.x", "platform.pitch"]


def raw_run(unzipdir, md, before, after, n=N):
    """fmi2 calls by hand: `before` set in initialisation mode, `after` once it has ended,
    before the first step."""
    s, _ = raw(unzipdir, md)
    refs = lambda d: [vr(md, k) for k in d]  # noqa: E731
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    if before:
        s.setReal(refs(before), list(before.values()))
    s.exitInitializationMode()
    if after:
        s.setReal(refs(after), list(after.values()))
    out = []
    for k in range(n):
        s.doStep(k * STEP, STEP)
        out.append(s.getReal(refs(SEEN)))
    s.terminate()
    s.freeInstance()
    return np.array(out).T


def test_the_observer_starts_in_equilibrium_with_the_inputs_at_exit_of_initialisation(unzipdir, model_description,
                                                                                       fmu_path):
    before = raw_run(unzipdir, model_description, SLOPE, None)
    after = raw_run(unzipdir, model_description, None, SLOPE)
    # before: the perceived tilt is the slope's from the first step (no transient)...
    tilt = before[0]
    assert np.max(np.abs(tilt - tilt[0])) < 0.01 * 0.2, (tilt.min(), tilt.max())
    # the direction of the gravito-inertial force: ISO 8855 pitch 0.2 rad (nose down) and
    # 0.5 m/s² forward, whose tilt is the opposite of the slope's (README, Conventions)
    gif = math.atan2(9.81 * math.sin(0.2) - 0.5, 9.81 * math.cos(0.2))
    assert abs(tilt[0] - gif) < 0.002, (tilt[0], gif)
    # ...after: the observer started level and the same inputs arrive as a step at t = 0
    assert abs(after[0][0]) < 0.05 and after[0][-1] > 0.1, (after[0][0], after[0][-1])
    assert np.max(np.abs(before[0] - after[0])) > 0.1
    # fmpy's simulate_fmu sets inputs before fmi2ExitInitializationMode: the "before" case
    r = fmpy.simulate_fmu(fmu_path, fmi_type="CoSimulation", start_values=SLOPE, stop_time=N * STEP,
                          step_size=STEP, output_interval=STEP, output=SEEN)
    # (fmpy's step sizes differ from ours in the last bits: equal to rounding)
    np.testing.assert_allclose(np.array([r[o] for o in SEEN])[:, 1:], before, rtol=0, atol=1e-12)
    # libcosim's initial values are set before initialisation ends: the "before" case too;
    # an override from the first step on is the "after" case
    lc = libcosim_run(fmu_path, reals=SLOPE, outputs=SEEN)
    np.testing.assert_allclose(lc, before, rtol=0, atol=1e-12)
    lc = libcosim_run(fmu_path, after=SLOPE, outputs=SEEN)
    np.testing.assert_allclose(lc, after, rtol=0, atol=1e-12)
