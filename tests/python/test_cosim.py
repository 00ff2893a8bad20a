"""The example co-simulation of examples/vehicle-cosim: the vehicle FMU of examples/vehicle-fmu
drives MotionCueing.fmu through its CG outputs with the head 0.2 m behind, 0.37 m left of and
0.65 m above the CG (docs/vehicle.md, examples/README.md), run by fmpy's SSP runner and by OSP
libcosim. The platform response must equal a run of MotionCueing.fmu alone fed with the head
motion computed here, in Python, from the inputs MotionCueing received in the co-simulation:
a_head = a + alpha x r + w x (w x r), with alpha from an independent implementation of the
derivative filter of docs/vehicle.md."""

import math
import os
import pathlib

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import read_ssd

from conftest import ROOT

EXAMPLES = pathlib.Path(os.environ.get("MOTION_CUEING_EXAMPLES", ROOT / "target" / "examples"))
SSP = EXAMPLES / "vehicle-cosim" / "VehicleCueing.ssp"
OSP = EXAMPLES / "vehicle-cosim" / "osp"
H = 0.01  # the communication step of both system descriptions
HEAD = np.array([-0.2, 0.37, 0.65])  # cueing.vehicle.headPosition.* of both descriptions
MANOEUVRE = {"hardBrake": 1, "launch": 2, "doubleLaneChange": 3, "slalom": 4, "stepSteer": 5}
AXES = ["surge", "sway", "heave", "roll", "pitch", "yaw"]
PLATFORM = [f"platform.{a}" for a in AXES]
CG_INPUTS = [f"vehicle.acceleration.{a}" for a in "xyz"] + [f"vehicle.angularVelocity.{a}" for a in "xyz"] + [
    "vehicle.attitude.roll",
    "vehicle.attitude.pitch",
]
CAR_OUTPUTS = [f"acceleration.{a}" for a in "xyz"] + [f"angularVelocity.{a}" for a in "xyz"] + [
    "attitude.roll",
    "attitude.pitch",
]


def need(path):
    if not path.exists():
        pytest.fail(f"{path} does not exist: run `cargo xtask examples` (cargo xtask test does)")
    return str(path)


def derivative(samples, start, h, cutoff=10.0, max_rate=20.0):
    """docs/vehicle.md, the derivative filter, written again from its equations: the increment
    of each sample clamped to +-max_rate*h (the rest is a discontinuity), then the exact ZOH step
    of x_f'' = w^2 (x - x_f) - 2 w x_f'; returns x_f' after each sample."""
    w = 2 * math.pi * cutoff
    e = math.exp(-w * h)
    value, rate, last, offset = start.copy(), np.zeros(3), start.copy(), np.zeros(3)
    out = []
    for u in samples:
        du = u - last
        last = u.copy()
        offset = offset + du - np.clip(du, -max_rate * h, max_rate * h)
        x = u - offset
        d0, d1 = value - x, rate
        value = x + e * ((1 + w * h) * d0 + h * d1)
        rate = e * (-w * w * h * d0 + (1 - w * h) * d1)
        out.append(rate)
    return np.array(out)


def head_motion(cg, start):
    """The CG inputs of each step (rows of CG_INPUTS) moved to the head: a + alpha x r + w x (w x r)."""
    a, w = cg[:, 0:3], cg[:, 3:6]
    alpha = derivative(w, start[3:6], H)
    head = cg.copy()
    head[:, 0:3] = a + np.cross(alpha, HEAD) + np.cross(w, np.cross(w, HEAD))
    return head


def alone(inputs, initial):
    """MotionCueing.fmu alone (default parameters: inputs at the head), `initial` set before
    initialisation, inputs[k] held over step k; the platform after each step."""
    fmu = str(EXAMPLES / "vehicle-cosim" / "osp" / "MotionCueing.fmu")
    md = read_model_description(fmu)
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    s = FMU2Slave(
        guid=md.guid,
        unzipDirectory=extract(fmu),
        modelIdentifier=md.coSimulation.modelIdentifier,
        instanceName="alone",
    )
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.setReal([vrs[n] for n in CG_INPUTS], list(initial))
    s.enterInitializationMode()
    s.exitInitializationMode()
    out, t = [], 0.0
    for u in inputs:
        s.setReal([vrs[n] for n in CG_INPUTS], list(u))
        s.doStep(currentCommunicationPoint=t, communicationStepSize=H)
        t += H
        out.append(s.getReal([vrs[n] for n in PLATFORM]))
    s.terminate()
    s.freeInstance()
    return np.array(out)


def run_ssp(manoeuvre, stop_time):
    ssp = need(SSP)
    params = read_ssd(ssp).system.parameterBindings[0].parameterValues[0]
    for p in params.parameters:
        if p.name == "car.manoeuvre":
            p.value = str(MANOEUVRE[manoeuvre])
    return simulate_ssp(ssp, stop_time=stop_time, step_size=H, parameter_set=params)


def ssp_case(manoeuvre, stop_time):
    """fmpy's runner: the connectors start at 0 and every component steps with the values of
    the last communication point, so MotionCueing's inputs over step k are the row k-1 values
    (0 over the first), and its initial inputs are its start values (0)."""
    r = run_ssp(manoeuvre, stop_time)
    cg = np.column_stack([r[f"cueing.{n}"] for n in CG_INPUTS])
    used = np.vstack([np.zeros(len(CG_INPUTS)), cg[:-1]])
    # The connections carry the vehicle's outputs unchanged.
    car = np.column_stack([r[f"car.{n}"] for n in CAR_OUTPUTS])
    assert np.array_equal(cg, car)
    platform = np.column_stack([r[f"cueing.{n}"] for n in PLATFORM])
    return r, used, np.zeros(len(CG_INPUTS)), platform


@pytest.mark.parametrize("manoeuvre", ["hardBrake", "doubleLaneChange"])
def test_the_ssp_cosimulation_equals_motion_cueing_fed_with_the_head_motion(manoeuvre):
    _, used, initial, platform = ssp_case(manoeuvre, 8.0)
    want = alone(head_motion(used, initial), initial)
    err = np.max(np.abs(platform - want), axis=0)
    assert np.all(err < 1e-9), dict(zip(AXES, err))
    # The head offset matters: fed with the CG motion itself the platform differs.
    cg_only = alone(used, initial)
    assert np.max(np.abs(platform - cg_only)) > 1e-3


def test_braking_tilts_the_platform_forward_and_moves_it_back():
    """Hard brake from 25 m/s at t = 1 s (-8 m/s2, ISO 8855 axes, the default frame): the platform
    surges backwards at the onset and pitches nose down (pitch > 0 in ISO 8855) to sustain the
    deceleration cue, as the driver is thrown forward."""
    r, _, _, platform = ssp_case("hardBrake", 8.0)
    t = r["time"]
    braking = (t > 1.3) & (t < 3.5)
    assert np.all(r["car.acceleration.x"][braking] < -7.0)
    assert np.min(platform[(t > 1.0) & (t < 2.0), 0]) < -0.1  # surge backwards
    assert np.all(platform[braking, 4] > 0.05)  # pitch nose down
    assert r["car.speed"][-1] == 0.0


def test_a_left_lane_change_cues_left_then_right():
    """The double lane change starts to the left (ISO 8855 y > 0): the first lateral
    acceleration is positive and the platform sways left (sway > 0) with it."""
    r, _, _, platform = ssp_case("doubleLaneChange", 8.0)
    ay = r["car.acceleration.y"]
    first = np.argmax(np.abs(ay) > 2.0)
    assert ay[first] > 0  # first to the left
    # Sway: the platform moves left with the first lateral acceleration.
    t = r["time"]
    window = (t > t[first]) & (t < t[first] + 0.5)
    assert np.max(platform[window, 1]) > 0.01


def osp_case(manoeuvre, steps):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    ex = CosimExecution.from_osp_config_file(need(OSP))
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    car = ex.slave_index_from_instance_name("car")
    cue = ex.slave_index_from_instance_name("cueing")
    cv = {v.name.decode(): v.reference for v in ex.slave_variables(car)}
    qv = {v.name.decode(): v.reference for v in ex.slave_variables(cue)}
    assert ex.integer_initial_value(car, cv["manoeuvre"], MANOEUVRE[manoeuvre])
    car_out, used, platform = [], [], []
    for _ in range(steps):
        assert ex.step(1)
        car_out.append(obs.last_real_values(car, [cv[n] for n in CAR_OUTPUTS]))
        used.append(obs.last_real_values(cue, [qv[n] for n in CG_INPUTS]))
        platform.append(obs.last_real_values(cue, [qv[n] for n in PLATFORM]))
    car_out, used, platform = map(np.array, (car_out, used, platform))
    # libcosim passes the vehicle's outputs of the last communication point.
    assert np.array_equal(used[1:], car_out[:-1])
    return car_out, used, platform


@pytest.mark.parametrize("manoeuvre", ["hardBrake", "doubleLaneChange"])
def test_the_libcosim_cosimulation_equals_motion_cueing_fed_with_the_head_motion(manoeuvre):
    car, used, platform = osp_case(manoeuvre, 800)
    # The manoeuvre set through libcosim is the one that ran.
    steering = np.max(np.abs(car[:, 1])) > 2.0
    assert steering == (manoeuvre == "doubleLaneChange")
    initial = np.zeros(len(CG_INPUTS))
    want = alone(head_motion(used, initial), initial)
    err = np.max(np.abs(platform - want), axis=0)
    assert np.all(err < 1e-9), dict(zip(AXES, err))
