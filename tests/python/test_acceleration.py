"""`platform.acceleration.*` (issue 15, item 6): the commanded platform accelerations, in the
user's frame like every output, consistent with `platform.velocity.*` and inside the envelope."""

import fmpy
import numpy as np
import pytest
from conftest import PLATFORM, simulate

import scenarios

AXES = scenarios.AXES
VEL = [f"platform.velocity.{a}" for a in AXES]
ACC = [f"platform.acceleration.{a}" for a in AXES]
#: aerospace = FLIP * iso8855, per axis (x kept, y and z reversed; roll like x, pitch like y, yaw like z)
FLIP = np.array([1, -1, -1, 1, -1, -1])


def run(fmu_path, frame, algorithm="classical", step=0.001, scenario="rampStepRamp2"):
    """A scenario with lateral, vertical and rotational motion added, so that every axis moves,
    with the default 6-DOF envelope and the paper's parameters (presets/paper.ssv: larger cues
    than the tuned defaults, so that the limits shape the motion)."""
    table = scenarios.scenario_input(scenario)
    t = table["time"]
    dense = np.linspace(0.0, t[-1], int(t[-1] / 0.01) + 1)
    ax = np.interp(dense, t, table["vehicle.acceleration.x"])
    sign = 1.0 if frame == "iso8855" else -1.0  # the same vehicle motion in both frames
    inputs = np.zeros(dense.shape, dtype=[("time", np.float64)] + [(n, np.float64) for n in (
        "vehicle.acceleration.x", "vehicle.acceleration.y", "vehicle.acceleration.z",
        "vehicle.angularVelocity.x", "vehicle.angularVelocity.y", "vehicle.angularVelocity.z",
        "vehicle.attitude.roll", "vehicle.attitude.pitch")])
    inputs["time"] = dense
    inputs["vehicle.acceleration.x"] = ax
    inputs["vehicle.acceleration.y"] = sign * 1.5 * np.sin(1.3 * dense)
    inputs["vehicle.acceleration.z"] = sign * 0.8 * np.sin(2.1 * dense)
    inputs["vehicle.angularVelocity.x"] = 0.2 * np.sin(1.7 * dense)
    inputs["vehicle.angularVelocity.z"] = sign * 0.3 * np.sin(0.9 * dense)
    values = {**scenarios.PAPER, "frame": scenarios.FRAMES[frame], "algorithm": scenarios.ALGORITHMS[algorithm]}
    return fmpy.simulate_fmu(fmu_path, fmi_type="CoSimulation", start_values=values, input=inputs,
                             stop_time=float(t[-1]), step_size=step, output_interval=step,
                             output=PLATFORM + VEL + ACC + ["status.limited"])


@pytest.fixture(scope="module")
def iso(fmu_path):
    return run(fmu_path, "iso8855")


@pytest.fixture(scope="module")
def aero(fmu_path):
    return run(fmu_path, "aerospace")


def test_acceleration_is_the_rate_of_velocity_at_one_internal_step(iso, aero):
    h = 0.001
    for r in (iso, aero):
        for v, a in zip(VEL, ACC):
            fd = np.diff(r[v]) / h
            np.testing.assert_allclose(fd, r[a][1:], rtol=0, atol=1e-9 * (1 + np.max(np.abs(r[a]))) / h, err_msg=a)
            assert np.max(np.abs(r[a])) > 1e-3, f"{a} never moved"


def test_with_longer_steps_it_is_the_rate_over_the_last_internal_step(fmu_path, iso):
    """With 10 ms steps (10 internal steps of 1 ms) the output is the rate over the last
    internal step: the finite difference over the 10 ms agrees to the change of acceleration
    within one step (a smooth input, held over each step)."""
    r = run(fmu_path, "iso8855", step=0.01)
    fine = iso
    for v, a in zip(VEL, ACC):
        fd = np.diff(r[v]) / 0.01
        jerk = np.max(np.abs(np.diff(fine[a]))) * 10  # the largest change over 10 internal steps
        assert np.max(np.abs(fd - r[a][1:])) <= jerk + 1e-9, a


def test_the_same_motion_in_both_frames_differs_only_by_the_axis_signs(iso, aero):
    for k, a in enumerate(ACC):
        np.testing.assert_allclose(aero[a], FLIP[k] * iso[a], rtol=0, atol=1e-9, err_msg=a)


@pytest.mark.parametrize("frame,pitch_sign", [("iso8855", -1), ("aerospace", 1)])
def test_sign_a_forward_step_accelerates_forward_and_tilts_back(fmu_path, frame, pitch_sign):
    """step4, 4 m/s² forward from 1 s: the platform's first acceleration is forward (x is
    forward in both frames) and its tilt coordination pitches it back — negative pitch in
    iso8855, positive in aerospace (README, Conventions)."""
    r = simulate(fmu_path, "classical", "step4", reproduction=False, start_values={"frame": scenarios.FRAMES[frame]},
                 outputs=ACC + VEL)
    t = r["time"]
    assert np.max(np.abs(r["platform.acceleration.surge"][t <= 1.0])) == 0.0
    onset = (t > 1.0) & (t < 1.2)
    assert np.min(r["platform.acceleration.surge"][onset]) > 0.1
    pitch = r["platform.acceleration.pitch"][t > 1.0]
    first = pitch[np.argmax(np.abs(pitch) > 1e-6)]
    assert np.sign(first) == pitch_sign, first
    assert np.sign(r["platform.velocity.pitch"][np.argmin(np.abs(t - 3.0))]) == pitch_sign


def test_inside_the_acceleration_limits(iso, model_description):
    limits = {v.name: float(v.start) for v in model_description.modelVariables
              if v.name.startswith("platform.limit.acceleration.")}
    assert any(iso["status.limited"]), "the default envelope shaped the motion"
    for ax, a in zip(AXES, ACC):
        lim = limits[f"platform.limit.acceleration.{ax}"]
        assert np.max(np.abs(iso[a])) <= lim * (1 + 1e-12), (a, np.max(np.abs(iso[a])), lim)
