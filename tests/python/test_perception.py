"""The CNS perception outputs through the packed FMU: docs/algorithms.md §9.0 (CNS targets) and
the sign conventions of docs/interface.md."""

import numpy as np
import pytest
import scenarios
from conftest import simulate

import fmpy

TILT = ["perception.vehicle.tilt.pitch", "perception.simulator.tilt.pitch"]


def test_somatogravic_tilt_after_10_s_of_4_m_s2(fmu_path):
    """A 4 m/s2 forward acceleration held 10 s is perceived as a 22.5° ± 0.5° pitch-up."""
    r = simulate(fmu_path, "classical", "step4", outputs=TILT)
    at = np.searchsorted(r["time"], 11.0)
    assert scenarios.deg(r["perception.vehicle.tilt.pitch"][at]) == pytest.approx(22.5, abs=0.5)


def test_simulator_feels_the_sustained_pitch_of_the_vehicle_with_tilt_coordination(fmu_path):
    """With the classical tilt coordination the driver in the simulator feels the same
    sustained pitch as in the vehicle, within 3°."""
    r = simulate(fmu_path, "classical", "step4", outputs=TILT)
    held = (r["time"] > 15) & (r["time"] < 21)
    v = scenarios.deg(r["perception.vehicle.tilt.pitch"][held])
    s = scenarios.deg(r["perception.simulator.tilt.pitch"][held])
    assert np.max(np.abs(v - s)) < 3.0


def run_inputs(fmu_path, times, inputs, stop, algorithm="classical", frame="iso8855", outputs=None):
    """Drives the FMU with breakpoint inputs: `times` (a repeated time is a step) and, per
    input name, the values at those times."""
    table = np.zeros(len(times), dtype=[("time", float)] + [(n, float) for n in inputs])
    table["time"] = times
    for n, v in inputs.items():
        table[n] = v
    return fmpy.simulate_fmu(
        fmu_path,
        start_values={"algorithm": scenarios.ALGORITHMS[algorithm], "frame": scenarios.FRAMES[frame]},
        input=table,
        stop_time=stop,
        step_size=0.001,
        output_interval=0.001,
        output=outputs,
    )


STEP_AT_1 = [0, 1, 1]


def test_yaw_step_gain_and_decay(fmu_path):
    """60 °/s earth-vertical yaw step: initial gain K_w/(1+K_w) = 0.75 ± 0.03, below 1/e
    of the input at 12 s ± 2 s (Merfeld gains)."""
    w = np.radians(60)
    r = run_inputs(fmu_path, STEP_AT_1, {"vehicle.angularVelocity.z": [0, 0, w]}, 40,
                   outputs=["perception.vehicle.angularVelocity.z"])
    t, est = r["time"], r["perception.vehicle.angularVelocity.z"]
    just_after = est[np.searchsorted(t, 1.0005)]
    assert just_after / w == pytest.approx(0.75, abs=0.03)
    below = t[(t > 1) & (est < w / np.e)][0] - 1.0
    assert below == pytest.approx(12.0, abs=2.0)


def test_vor_signs_in_both_frames(fmu_path):
    """A leftward yaw of the head gives a rightward eye rotation: in iso8855 (z up) leftward
    yaw is +z and the VOR z is negative; in aerospace (z down) leftward is −z, VOR z > 0."""
    w = 0.5
    iso = run_inputs(fmu_path, STEP_AT_1, {"vehicle.angularVelocity.z": [0, 0, w]}, 3,
                     outputs=["perception.vehicle.vor.z"])
    aero = run_inputs(fmu_path, STEP_AT_1, {"vehicle.angularVelocity.z": [0, 0, -w]}, 3,
                      frame="aerospace", outputs=["perception.vehicle.vor.z"])
    assert iso["perception.vehicle.vor.z"][-1] < -0.1
    np.testing.assert_allclose(aero["perception.vehicle.vor.z"], -iso["perception.vehicle.vor.z"], atol=1e-12)


def test_translational_vor_of_a_sideways_motion(fmu_path):
    """Target 1 m ahead, sideways acceleration: VOR = v̂ × p̂ with p̂ = (1/d, 0, 0). Moving
    left (+y in iso8855, head axes) gives v̂ = (0, v, 0) and v̂ × p̂ = (0, 0, −v/d): the eyes
    turn right, towards the target the head moved away from."""
    r = run_inputs(fmu_path, [0, 1, 1, 1.5, 1.5], {"vehicle.acceleration.y": [0, 0, 2.0, 2.0, 0]}, 3,
                   outputs=["perception.vehicle.vor.z", "perception.vehicle.vor.y"])
    vor_z = r["perception.vehicle.vor.z"]
    assert vor_z.min() < -0.05 and vor_z.max() < 0.05


def test_no_motion_gives_no_perception_error(fmu_path):
    for algorithm in scenarios.ALGORITHMS:
        r = run_inputs(fmu_path, [0], {"vehicle.acceleration.x": [0]}, 5, algorithm=algorithm,
                       outputs=["perception.error.specificForce", "perception.error.angularVelocity", "perception.error.vor",
                                "perception.vehicle.tilt.pitch", "perception.simulator.specificForce.z"])
        for n in ["perception.error.specificForce", "perception.error.angularVelocity", "perception.error.vor"]:
            assert np.max(np.abs(r[n])) < 1e-9, (algorithm, n)
        # at rest the head feels 1 g upwards (iso8855: +z)
        assert r["perception.simulator.specificForce.z"][-1] == pytest.approx(9.81, abs=1e-9)


def test_gravity_from_the_attitude_matches_a_specific_force_input(fmu_path):
    """accelerationKind = kinematic adds gravity from vehicle.attitude; the same motion given
    as specificForce (what an accelerometer reads) must give the same platform motion and the
    same perception, vehicle and simulator side. Aerospace axes, a vehicle parked on a 10 %
    grade, nose up, and banked 5° right-side down, then accelerating forward."""
    theta, phi, g = np.arctan(0.1), np.radians(5.0), 9.81
    sf = np.array([g * np.sin(theta), -g * np.sin(phi) * np.cos(theta), -g * np.cos(phi) * np.cos(theta)])
    times = [0, 1, 1]
    outputs = ["platform.pitch", "platform.roll", "platform.surge", "perception.vehicle.tilt.pitch",
               "perception.vehicle.tilt.roll", "perception.vehicle.specificForce.x", "perception.simulator.tilt.pitch"]

    def run(kind, inputs):
        table = np.zeros(3, dtype=[("time", float)] + [(n, float) for n in inputs])
        table["time"] = times
        for n, v in inputs.items():
            table[n] = v
        return fmpy.simulate_fmu(
            fmu_path,
            start_values={"algorithm": 4, "frame": scenarios.FRAMES["aerospace"], "vehicle.accelerationKind": kind,
                          "vehicle.attitude.pitch": theta, "vehicle.attitude.roll": phi},
            input=table, stop_time=8.0, step_size=0.001, output_interval=0.01, output=outputs)

    kinematic = run(1, {"vehicle.acceleration.x": [0, 0, 2.0]})
    specific = run(2, {"vehicle.acceleration.x": [sf[0], sf[0], sf[0] + 2.0],
                       "vehicle.acceleration.y": [sf[1]] * 3, "vehicle.acceleration.z": [sf[2]] * 3})
    for n in outputs:
        np.testing.assert_allclose(kinematic[n], specific[n], atol=1e-9, err_msg=n)
    # and the grade is felt: perceived pitch-up from the start (no start-up transient)
    assert scenarios.deg(kinematic["perception.vehicle.tilt.pitch"][0]) == pytest.approx(np.degrees(theta), abs=0.05)
