"""The vehicle inputs of docs/vehicle.md through the packed FMU: what a vehicle model gives
(velocities, an attitude quaternion, Euler-angle rates, the motion of its CG) converted to the
head motion the pipeline takes, checked against the same conversion computed here in Python,
and a one-sample velocity jump that must not jolt the platform."""

import math

import numpy as np
import pytest

from fmpy.fmi1 import FMICallException

from conftest import Logged, slave, vr
from test_cosim import derivative

AXES = ["surge", "sway", "heave", "roll", "pitch", "yaw"]
PLATFORM = [f"platform.{a}" for a in AXES] + [f"platform.velocity.{a}" for a in AXES]
HEAD_INPUTS = [f"vehicle.acceleration.{a}" for a in "xyz"] + [f"vehicle.angularVelocity.{a}" for a in "xyz"] + [
    "vehicle.attitude.roll",
    "vehicle.attitude.pitch",
]
OTHER_INPUTS = (
    [f"vehicle.velocity.{a}" for a in "xyz"]
    + [f"vehicle.attitude.quaternion.{c}" for c in "wxyz"]
    + [f"vehicle.eulerRate.{a}" for a in ["roll", "pitch", "yaw"]]
)


def run(unzipdir, md, parameters, names, inputs, h, initial=None, integers=None):
    """The platform (positions, velocities) after each step of inputs[k] held over step k."""
    s = slave(unzipdir, md, name="vehicle")
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    if parameters:
        s.setReal([vr(md, n) for n in parameters], list(parameters.values()))
    if integers:
        s.setInteger([vr(md, n) for n in integers], list(integers.values()))
    vrs = [vr(md, n) for n in names]
    s.setReal(vrs, list(inputs[0] if initial is None else initial))
    s.enterInitializationMode()
    s.exitInitializationMode()
    out, t = [], 0.0
    for u in inputs:
        s.setReal(vrs, list(u))
        s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
        out.append(s.getReal([vr(md, n) for n in PLATFORM]))
    s.terminate()
    s.freeInstance()
    return np.array(out)


def euler_of_quaternion(q):
    w, x, y, z = q / np.linalg.norm(q)
    return np.array(
        [
            math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y)),
            math.asin(max(-1.0, min(1.0, 2 * (w * y - z * x)))),
            math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z)),
        ]
    )


def quaternion_of_euler(e):
    (sr, cr), (sp, cp), (sy, cy) = [(math.sin(a / 2), math.cos(a / 2)) for a in e]
    return np.array(
        [
            cr * cp * cy + sr * sp * sy,
            sr * cp * cy - cr * sp * sy,
            cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy,
        ]
    )


def rotation(e):
    """L_IS of the 3-2-1 angles: body to inertial."""
    (sf, cf), (st, ct), (sp, cp) = [(math.sin(a), math.cos(a)) for a in e]
    return np.array(
        [
            [ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp],
            [ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp],
            [-st, sf * ct, cf * ct],
        ]
    )


def evtol_like(n, h):
    """An eVTOL-like trajectory as such a model outputs it: inertial velocity, a (slightly
    unnormalised) quaternion and Euler-angle rates; its velocity jumps by 5 m/s at t = 2 s (a
    mode switch)."""
    t = np.arange(n) * h
    euler = np.column_stack([0.15 * np.sin(0.8 * t), 0.08 * np.sin(0.5 * t + 0.3), 0.2 * t])
    rates = np.column_stack([0.12 * np.cos(0.8 * t), 0.04 * np.cos(0.5 * t + 0.3), 0.2 + 0 * t])
    vel = np.column_stack([20 + 2 * np.sin(0.4 * t), 3 * np.sin(0.3 * t), -1.5 * np.cos(0.6 * t)])
    vel[t >= 2.0, 0] += 5.0
    quat = np.array([1.001 * quaternion_of_euler(e) for e in euler])
    return np.column_stack([vel, quat, rates])


def to_head(other, h, head):
    """docs/vehicle.md for vehicle.motionKind = inertialVelocity, attitudeKind = quaternion,
    angularRateKind = eulerRates, angular acceleration derived, written again in Python."""
    rows = []
    euler = np.array([euler_of_quaternion(q) for q in other[:, 3:7]])
    omega = []
    for e, rate in zip(euler, other[:, 7:10]):
        sf, cf, st, ct = math.sin(e[0]), math.cos(e[0]), math.sin(e[1]), math.cos(e[1])
        t_inv = np.array([[1, 0, -st], [0, cf, sf * ct], [0, -sf, cf * ct]])
        omega.append(t_inv @ rate)
    omega = np.array(omega)
    v_dot = derivative(other[:, 0:3], other[0, 0:3], h)
    alpha = derivative(omega, omega[0], h)
    for e, w, a_i, al in zip(euler, omega, v_dot, alpha):
        a = rotation(e).T @ a_i + np.cross(al, head) + np.cross(w, np.cross(w, head))
        rows.append(np.concatenate([a, w, e[:2]]))
    # At initialisation the derivatives are 0 (at rest at the first sample): only w x (w x r).
    w0 = omega[0]
    initial = np.concatenate([np.cross(w0, np.cross(w0, head)), w0, euler[0, :2]])
    return np.array(rows), initial


@pytest.mark.parametrize("frame", [1, 2])
def test_velocities_quaternion_and_euler_rates_give_the_head_motion_of_docs_vehicle(unzipdir, model_description, frame):
    h, n = 0.005, 1200
    head = np.array([0.5, -0.3, 0.4])
    other = evtol_like(n, h)
    kinds = {
        "frame": frame,
        "vehicle.motionKind": 3,
        "vehicle.attitudeKind": 2,
        "vehicle.angularRateKind": 2,
    }
    position = {f"vehicle.headPosition.{a}": float(x) for a, x in zip("xyz", head)}
    got = run(unzipdir, model_description, position, OTHER_INPUTS, other, h, integers=kinds)
    inputs, initial = to_head(other, h, head)
    want = run(unzipdir, model_description, {}, HEAD_INPUTS, inputs, h, initial, integers={"frame": frame})
    err = np.max(np.abs(got - want), axis=0)
    assert np.all(err < 1e-9), err
    assert np.max(np.abs(want[:, :6])) > 0.05  # the case moves the platform


def test_a_five_metre_per_second_velocity_jump_in_one_sample_does_not_jolt_the_platform(unzipdir, model_description):
    """A body velocity of 10 m/s that jumps to 15 m/s in one 1 ms sample: the derived
    acceleration is at most vehicle.velocity.maxAcceleration * h * omega_c / e = 0.46 m/s2
    (docs/vehicle.md), so the platform's surge acceleration stays below that and its velocity
    changes smoothly; with the jump guard opened up (maxAcceleration = 1000 m/s2) the same jump
    is a jolt."""
    h, n = 0.001, 4000
    inputs = np.zeros((n, 3))
    inputs[:, 0] = 10.0
    inputs[2000:, 0] = 15.0
    kinds = {"vehicle.motionKind": 2, "algorithm": 1}

    def surge_acceleration(params):
        p = run(unzipdir, model_description, params, OTHER_INPUTS[:3], inputs, h, integers=kinds)
        return np.diff(p[:, 6]) / h, np.max(np.abs(p[:, 0]))

    guarded, excursion = surge_acceleration({})
    bound = 20.0 * h * 2 * math.pi * 10.0 / math.e
    assert np.max(np.abs(guarded)) < bound
    jerk = np.max(np.abs(np.diff(guarded))) / h
    open_guard, open_excursion = surge_acceleration({"vehicle.velocity.maxAcceleration": 1000.0})
    # docs/vehicle.md quotes these (pytest -s prints them).
    for name, a, x in [("guarded", guarded, excursion), ("open guard", open_guard, open_excursion)]:
        print(
            f"{name}: peak surge acceleration {np.max(np.abs(a)):.3f} m/s2, "
            f"peak jerk {np.max(np.abs(np.diff(a))) / h:.0f} m/s3, peak surge {x:.4f} m"
        )
    assert np.max(np.abs(open_guard)) > 5 * np.max(np.abs(guarded))
    assert jerk < 0.1 * np.max(np.abs(np.diff(open_guard))) / h


def test_a_derived_acceleration_with_a_specific_force_input_is_refused_by_name(unzipdir, model_description):
    log = Logged()
    s = slave(unzipdir, model_description, name="refused")
    s.instantiate(callbacks=log.callbacks)
    s.setupExperiment(startTime=0.0)
    s.setInteger(
        [vr(model_description, "vehicle.motionKind"), vr(model_description, "vehicle.accelerationKind")],
        [2, 2],
    )
    s.enterInitializationMode()
    with pytest.raises(FMICallException):
        s.exitInitializationMode()
    assert "vehicle.motionKind, vehicle.accelerationKind" in log.text()
    s.freeInstance()


def test_the_derivative_filters_are_part_of_the_fmu_state(unzipdir, model_description):
    """A serialised state taken mid-run, with both derivative filters moving and a jump recorded,
    continues exactly as the run did."""
    md = model_description
    h = 0.002
    other = evtol_like(2000, h)
    s = slave(unzipdir, md, name="state")
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.setInteger(
        [vr(md, n) for n in ["vehicle.motionKind", "vehicle.attitudeKind", "vehicle.angularRateKind"]], [3, 2, 2]
    )
    s.setReal([vr(md, f"vehicle.headPosition.{a}") for a in "xyz"], [0.5, -0.3, 0.4])
    vrs = [vr(md, n) for n in OTHER_INPUTS]
    out = [vr(md, n) for n in PLATFORM]
    s.enterInitializationMode()
    s.exitInitializationMode()
    t = 0.0

    def steps(k0, n):
        nonlocal t
        rows = []
        for k in range(k0, k0 + n):
            s.setReal(vrs, list(other[k]))
            s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            t += h
            rows.append(s.getReal(out))
        return np.array(rows)

    steps(0, 1010)  # past the jump at t = 2 s
    blob = s.serializeFMUstate(s.getFMUstate())
    t_saved = t
    first = steps(1010, 300)
    s.setFMUstate(s.deSerializeFMUstate(blob))
    t = t_saved
    again = steps(1010, 300)
    assert np.array_equal(first, again)
    s.terminate()
    s.freeInstance()
