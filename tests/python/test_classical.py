"""The classical washout through the packed FMU: its conventions (frames, signs, envelope).
Its Table 5 row is in test_reproduction.py."""

import numpy as np
import pytest
import scenarios
from conftest import PLATFORM, peak, simulate


@pytest.fixture(scope="module")
def step4(fmu_path):
    return simulate(fmu_path, "classical", "step4")


def test_surge_washes_out_and_tilt_holds_while_the_input_is_held(step4):
    t = step4["time"]
    held = (t > 15) & (t < 21)
    # tilt coordination holds 4/g (small-angle law) while the position has washed out
    assert scenarios.deg(step4["platform.pitch"][held]).mean() == pytest.approx(np.degrees(4 / 9.81), abs=0.3)
    end = t > 39
    assert peak(step4["platform.pitch"][end]) < np.radians(0.5)


def test_frames_iso8855_mirrors_aerospace(fmu_path, step4):
    """docs/interface.md: a forward acceleration tilts the driver back: pitch > 0 in aerospace,
    < 0 in iso8855; heave (z down vs z up) changes sign, surge does not."""
    iso = simulate(fmu_path, "classical", "step4", start_values={"frame": scenarios.FRAMES["iso8855"]})
    assert step4["platform.pitch"].max() > 0.3 and iso["platform.pitch"].min() < -0.3
    np.testing.assert_allclose(iso["platform.pitch"], -step4["platform.pitch"], atol=1e-12)
    np.testing.assert_allclose(iso["platform.heave"], -step4["platform.heave"], atol=1e-12)
    np.testing.assert_allclose(iso["platform.surge"], step4["platform.surge"], atol=1e-12)


def test_default_envelope_is_kept_and_reported(fmu_path):
    # the paper's classical parameters on the default envelope (the tuned defaults stay inside it)
    paper = {k: v for k, v in scenarios.PAPER.items() if k.startswith("classical.")}
    r = simulate(fmu_path, "classical", "step4", reproduction=False, start_values=paper,
                 outputs=PLATFORM + [f"platform.velocity.{a}" for a in scenarios.AXES] + ["status.limited"])
    limits = {"surge": 1.0, "sway": 1.0, "heave": 0.5, "roll": np.radians(30), "pitch": np.radians(30), "yaw": np.radians(30)}
    for axis, lim in limits.items():
        assert peak(r[f"platform.{axis}"]) <= lim, axis
    assert r["status.limited"].any()
    # ISO 8855 by default: tilting back is negative pitch; the 3 °/s tilt-rate limit acts
    assert r["platform.pitch"].min() < np.radians(-10)
    assert peak(r["platform.velocity.pitch"]) <= np.radians(3.0) * 1.001


def test_kinematic_input_on_a_slope_adds_gravity_consistently(fmu_path):
    """A vehicle standing on a 10 % grade (pitch nose-up, aerospace) feels g·sinθ forward:
    with accelerationKind = kinematic that must cue like a sustained forward acceleration."""
    theta = np.arctan(0.1)
    grade = simulate(fmu_path, "classical", "step4", start_values={"vehicle.attitude.pitch": theta},
                     outputs=["platform.pitch"])
    # specific force x = g sin θ = 0.976 m/s2 held: the tilt settles near asin/θ small-angle of that
    late = grade["time"] > 30
    assert scenarios.deg(grade["platform.pitch"][late]).mean() == pytest.approx(np.degrees(9.81 * np.sin(theta) / 9.81), abs=0.3)
