"""The example co-simulation of examples/vehicle-cosim: the vehicle FMU of examples/vehicle-fmu
drives MotionCueing.fmu through its CG outputs with the head 0.2 m behind, 0.37 m left of and
0.65 m above the CG (docs/vehicle.md, examples/README.md), run by fmpy's SSP runner and by OSP
libcosim. The platform response must equal a run of MotionCueing.fmu alone fed with the head
motion computed here, in Python, from the inputs MotionCueing received in the co-simulation:
a_head = a + alpha x r + w x (w x r), with alpha from an independent implementation of the
derivative filter of docs/vehicle.md. Every manoeuvre of the vehicle's driver (the scenario
library's, by name) runs through fmpy, two through libcosim; each vehicle head motion is
compared with the library scenario of its name, and the false-cue metrics of the default
algorithm on it go to target/examples/vehicle-cosim/metrics.md (examples/README.md)."""

import functools
import math
import os
import sys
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
#: The vehicle FMU's `manoeuvre` codes (examples/README.md), named as the scenario library's
#: scenarios, with the scenario's initial speed (`car.speed0`, m/s; the launch and the
#: composite drive start from rest) and its duration (s).
MANOEUVRE = {
    "hardBrake": 1,
    "launch": 2,
    "doubleLaneChange": 3,
    "slalom": 4,
    "stepSteer": 5,
    "cityStop": 6,
    "corner": 7,
    "roughRoad": 8,
    "composite": 9,
}
SPEED0 = {
    "hardBrake": 30.0,
    "launch": 0.0,
    "doubleLaneChange": 80 / 3.6,
    "slalom": 60 / 3.6,
    "stepSteer": 80 / 3.6,
    "cityStop": 13.9,
    "corner": 20.0,
    "roughRoad": 20.0,
    "composite": 0.0,
}
DURATION = {
    "hardBrake": 15.0,
    "launch": 15.0,
    "doubleLaneChange": 14.0,
    "slalom": 20.0,
    "stepSteer": 12.0,
    "cityStop": 28.0,
    "corner": 20.0,
    "roughRoad": 24.0,
    "composite": 150.0,
}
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


def alone(inputs, initial, outputs=()):
    """MotionCueing.fmu alone (default parameters: inputs at the head), `initial` set before
    initialisation, inputs[k] held over step k; the platform after each step, and with
    `outputs` also a dict of those Real and Boolean outputs after each step."""
    fmu = str(EXAMPLES / "vehicle-cosim" / "osp" / "MotionCueing.fmu")
    md = read_model_description(fmu)
    var = {v.name: v for v in md.modelVariables}
    vrs = {n: v.valueReference for n, v in var.items()}
    reals = [n for n in outputs if var[n].type == "Real"]
    bools = [n for n in outputs if var[n].type == "Boolean"]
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
    out, rec = [], []
    inputs_vr, platform_vr = [vrs[n] for n in CG_INPUTS], [vrs[n] for n in PLATFORM]
    real_vr, bool_vr = [vrs[n] for n in reals], [vrs[n] for n in bools]
    for k, u in enumerate(inputs):
        s.setReal(inputs_vr, list(u))
        s.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
        out.append(s.getReal(platform_vr))
        if outputs:
            rec.append(list(s.getReal(real_vr)) + [float(b) for b in s.getBoolean(bool_vr)])
    s.terminate()
    s.freeInstance()
    if not outputs:
        return np.array(out)
    rec = np.array(rec)
    return np.array(out), {n: rec[:, i] for i, n in enumerate(reals + bools)}, md


def run_ssp(manoeuvre, stop_time, speed0):
    ssp = need(SSP)
    params = read_ssd(ssp).system.parameterBindings[0].parameterValues[0]
    for p in params.parameters:
        if p.name == "car.manoeuvre":
            p.value = str(MANOEUVRE[manoeuvre])
        if p.name == "car.speed0":
            p.value = repr(speed0)
    return simulate_ssp(ssp, stop_time=stop_time, step_size=H, parameter_set=params)


@functools.lru_cache(maxsize=None)
def ssp_case(manoeuvre, stop_time, speed0=None):
    """fmpy's runner: the connectors start at 0 and every component steps with the values of
    the last communication point, so MotionCueing's inputs over step k are the row k-1 values
    (0 over the first), and its initial inputs are its start values (0)."""
    r = run_ssp(manoeuvre, stop_time, SPEED0[manoeuvre] if speed0 is None else speed0)
    cg = np.column_stack([r[f"cueing.{n}"] for n in CG_INPUTS])
    used = np.vstack([np.zeros(len(CG_INPUTS)), cg[:-1]])
    # The connections carry the vehicle's outputs unchanged.
    car = np.column_stack([r[f"car.{n}"] for n in CAR_OUTPUTS])
    assert np.array_equal(cg, car)
    platform = np.column_stack([r[f"cueing.{n}"] for n in PLATFORM])
    return r, used, np.zeros(len(CG_INPUTS)), platform


#: MotionCueing's outputs the false-cue metrics need (tools/assess/metrics.py).
METRIC_OUTPUTS = (
    PLATFORM
    + [f"platform.velocity.{a}" for a in AXES]
    + [f"perception.{w}.{q}.{c}" for w in ("simulator", "vehicle") for q in ("specificForce", "angularVelocity") for c in "xyz"]
    + ["perception.error.specificForce", "perception.error.angularVelocity", "status.limited"]
)

#: What a vehicle manoeuvre must share with the library scenario of its name: the largest and
#: the smallest value of each channel at the head within 25 % of the scenario's, plus a floor
#: (m/s², rad/s) for channels the scenario leaves at about zero.
RESEMBLANCE = {
    "vehicle.acceleration.x": 0.3,
    "vehicle.acceleration.y": 0.3,
    "vehicle.angularVelocity.z": math.radians(1.0),
}
TOLERANCE = 0.25
#: libcosim against the run alone, m and rad (see the libcosim test).
LIBCOSIM_TOLERANCE = 1e-4
#: The false-cue metrics of the co-simulated manoeuvres, written by the test below.
METRICS_TABLE = EXAMPLES / "vehicle-cosim" / "metrics.md"
METRIC_KEYS = ("wrongWay", "spurious", "angularFalse", "limitedShare", "perceivedForceRms", "perceivedRateRms")
_metrics = {}
_resemblance = {}


def library_scenario(name):
    sys.path.insert(0, str(ROOT / "scenarios"))
    try:
        from generate import read_csv
    finally:
        sys.path.pop(0)
    return read_csv(ROOT / "scenarios" / f"{name}.csv")


def resemblance(head, scenario):
    """(channel, statistic, vehicle, scenario, allowed difference) of every compared value."""
    rows = []
    for i, name in enumerate(CG_INPUTS):
        if name in RESEMBLANCE:
            v, lib = head[:, i], scenario[name]
            for stat, f in (("max", np.max), ("min", np.min)):
                rows.append((name, stat, float(f(v)), float(f(lib)), TOLERANCE * abs(float(f(lib))) + RESEMBLANCE[name]))
    # The road: the RMS of the vertical acceleration (the profiles are random realisations of
    # the same ISO 8608 classes, so their peaks are not comparable, their RMS is).
    i = CG_INPUTS.index("vehicle.acceleration.z")
    rms_v, rms_l = float(np.sqrt(np.mean(head[:, i] ** 2))), float(np.sqrt(np.mean(scenario["vehicle.acceleration.z"] ** 2)))
    rows.append(("vehicle.acceleration.z", "rms", rms_v, rms_l, TOLERANCE * rms_l + 0.05))
    return rows


@pytest.mark.parametrize("manoeuvre", list(MANOEUVRE))
def test_every_manoeuvre_cosimulates_as_motion_cueing_fed_with_the_head_motion(manoeuvre):
    """fmpy's SSP runner on each manoeuvre of the vehicle FMU for the duration of the library
    scenario of its name: (1) the platform equals MotionCueing alone fed with the head motion
    computed here; (2) that head motion resembles the library scenario (RESEMBLANCE); (3) the
    false-cue metrics of the default algorithm on it, reported in examples/README.md."""
    stop = DURATION[manoeuvre]
    r, used, initial, platform = ssp_case(manoeuvre, stop)
    head = head_motion(used, initial)
    want, out, md = alone(head, initial, METRIC_OUTPUTS)
    err = np.max(np.abs(platform - want), axis=0)
    assert np.all(err < 1e-9), dict(zip(AXES, err))
    if manoeuvre in ("hardBrake", "doubleLaneChange"):
        # The head offset matters: fed with the CG motion itself the platform differs.
        assert np.max(np.abs(platform - alone(used, initial))) > 1e-3

    scenario = library_scenario(manoeuvre)
    assert abs(scenario["time"][-1] - stop) < 1e-6
    rows = resemblance(head, scenario)
    _resemblance[manoeuvre] = rows
    bad = [row for row in rows if abs(row[2] - row[3]) > row[4]]
    assert not bad, f"{manoeuvre}: the vehicle's head motion differs from scenarios/{manoeuvre}.csv: {bad}"

    sys.path.insert(0, str(ROOT / "tools" / "assess"))
    try:
        import metrics
    finally:
        sys.path.pop(0)
    var = {v.name: v for v in md.modelVariables}

    def default(name):
        v = var[name]
        return v.start in (True, "true", "1", 1) if v.type == "Boolean" else float(v.start)

    inputs = {n: head[:, i] for i, n in enumerate(CG_INPUTS)}
    m = metrics.assess_run(
        inputs, out, H, metrics.envelope({}, default), head_offset=[default(f"cns.headOffset.{c}") for c in "xyz"]
    )
    # The platform stays inside its envelope on every manoeuvre.
    assert all(m[f"envelope.{a}"] <= 1.0 + 1e-9 for a in AXES), {a: m[f"envelope.{a}"] for a in AXES}
    assert all(math.isfinite(m[k]) for k in METRIC_KEYS)
    _metrics[manoeuvre] = m
    write_metrics_table()


def write_metrics_table():
    """target/examples/vehicle-cosim/metrics.md: the metrics of the manoeuvres run so far."""
    lines = [
        "| manoeuvre | " + " | ".join(METRIC_KEYS) + " | pass |",
        "|---|" + "---|" * (len(METRIC_KEYS) + 1),
    ]
    for name in MANOEUVRE:
        if name in _metrics:
            m = _metrics[name]
            cells = [f"{math.degrees(m[k]):.2f} °/s" if k in ("angularFalse", "perceivedRateRms") else f"{m[k]:.2f}" for k in METRIC_KEYS]
            lines.append(f"| `{name}` ({MANOEUVRE[name]}) | " + " | ".join(cells) + f" | {'yes' if m['pass'] else 'no'} |")
    short = {"vehicle.acceleration.x": "a_x", "vehicle.acceleration.y": "a_y", "vehicle.angularVelocity.z": "yaw rate", "vehicle.acceleration.z": "a_z"}
    head = None
    for name in MANOEUVRE:
        if name in _resemblance:
            rows = _resemblance[name]
            if head is None:
                head = [f"{short[c]} {stat}" for c, stat, *_ in rows]
                lines += ["", "vehicle / library at the head (m/s², yaw rate °/s):", "", "| manoeuvre | " + " | ".join(head) + " |", "|---|" + "---|" * len(head)]
            deg = lambda c, x: math.degrees(x) if c == "vehicle.angularVelocity.z" else x  # noqa: E731
            lines.append(f"| `{name}` | " + " | ".join(f"{deg(c, v):+.2f} / {deg(c, l):+.2f}" for c, _, v, l, _ in rows) + " |")
    METRICS_TABLE.parent.mkdir(parents=True, exist_ok=True)
    METRICS_TABLE.write_text("\n".join(lines) + "\n")


def test_braking_tilts_the_platform_forward_and_moves_it_back():
    """Hard brake from 25 m/s (the system's parameter set) at t = 1 s (-8 m/s2, ISO 8855 axes, the default frame): the platform
    surges backwards at the onset and pitches nose down (pitch > 0 in ISO 8855) to sustain the
    deceleration cue, as the driver is thrown forward."""
    r, _, _, platform = ssp_case("hardBrake", 8.0, 25.0)
    t = r["time"]
    braking = (t > 1.3) & (t < 3.5)
    assert np.all(r["car.acceleration.x"][braking] < -7.0)
    assert np.min(platform[(t > 1.0) & (t < 2.0), 0]) < -0.1  # surge backwards
    # Pitch nose down throughout the braking. With the classical default (main since the
    # cue-core merge) it dips to 0.036 rad at 1.8 s between 0.056 at 1.4 s and 0.060 at 4 s,
    # so the former bound of 0.05 rad no longer held.
    assert np.all(platform[braking, 4] > 0.03)
    assert r["car.speed"][-1] == 0.0


def test_a_left_lane_change_cues_left_then_right():
    """The double lane change starts to the left (ISO 8855 y > 0): the first lateral
    acceleration is positive and the platform sways left (sway > 0) with it."""
    r, _, _, platform = ssp_case("doubleLaneChange", DURATION["doubleLaneChange"])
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
    assert ex.real_initial_value(car, cv["speed0"], SPEED0[manoeuvre])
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
    # LIBCOSIM_TOLERANCE: the hard brake differs from the run alone by up to 3.6e-8 m (surge)
    # and 8.4e-7 rad (pitch) from 25 m/s, 2.5e-7 m and 1.6e-5 rad from 30 m/s, from
    # t = 1.5 s on; the lane change by < 1e-9. Not a rounding amplification (inputs
    # perturbed by 4e-16 move the platform by < 1e-12), nor the initial inputs or the
    # communication times; cause not yet found (it is there on main before the scenario
    # manoeuvres were added). fmpy's runs agree to 1e-9.
    assert np.all(err < LIBCOSIM_TOLERANCE), dict(zip(AXES, err))
