"""The scenario library (scenarios/): the committed CSV files are what scenarios/generate.py
computes today (drift check), they are physically consistent (a_y = u·r in the steady
corner, ISO 8855 signs of roll and pitch), and the fast runner of the assessment
(tools/assess/runner.c) gives what fmpy's simulate_fmu gives on one of them."""

import sys

import fmpy
import numpy as np
import pytest
from conftest import ROOT, assert_same_table

sys.path.insert(0, str(ROOT / "scenarios"))
sys.path.insert(0, str(ROOT / "tools" / "assess"))

import generate  # noqa: E402
import runner  # noqa: E402

NAMES = list(generate.SCENARIOS)


@pytest.fixture(scope="module")
def regenerated(tmp_path_factory):
    out = tmp_path_factory.mktemp("scenarios")
    rows = generate.generate(out)
    (out / "summary.md").write_text(generate.SUMMARY_HEAD + "\n" + "\n".join(rows), encoding="utf-8")
    return out


@pytest.mark.parametrize("name", NAMES)
def test_committed_csv_is_what_the_generator_gives(regenerated, name):
    committed = generate.read_csv(ROOT / "scenarios" / f"{name}.csv")
    fresh = generate.read_csv(regenerated / f"{name}.csv")
    assert_same_table(committed, fresh, generate.COLUMNS, name)


def test_every_scenario_is_described_in_the_readme(regenerated):
    text = (ROOT / "scenarios" / "README.md").read_text(encoding="utf-8")
    summary = (regenerated / "summary.md").read_text(encoding="utf-8")
    assert summary in text, "the summary table of scenarios/README.md is stale: run scenarios/generate.py --readme scenarios/README.md"
    for name in NAMES:
        assert f"| `{name}` |" in text, f"scenarios/README.md has no row for {name}"
    composite = generate.read_csv(ROOT / "scenarios" / "composite.csv")
    assert composite["time"][-1] >= 120.0


def test_steady_corner_is_consistent_and_signed_as_iso8855():
    d = generate.corner()
    table = d.build()
    cols = dict(zip(generate.COLUMNS, table.T))
    steady = (cols["time"] > 6.0) & (cols["time"] < 11.0)
    u = 20.0
    ay = cols["vehicle.acceleration.y"][steady]
    r = cols["vehicle.angularVelocity.z"][steady]
    roll = cols["vehicle.attitude.roll"][steady]
    # left turn: a_y > 0 (y left), yaw rate > 0 (z up), body rolls out: right side down, φ > 0
    assert np.all(ay > 3.5) and np.all(r > 0) and np.all(roll > 0)
    # a_y = u r at the body's reference point; the head is offset but still within 2 %
    np.testing.assert_allclose(ay, u * r * np.cos(roll), rtol=0.02)
    brake = generate.hard_brake().build()
    cols = dict(zip(generate.COLUMNS, brake.T))
    held = (cols["time"] > 3.0) & (cols["time"] < 5.0)
    assert np.all(np.abs(cols["vehicle.acceleration.x"][held] + 8.0 * np.cos(cols["vehicle.attitude.pitch"][held])) < 0.2)
    assert np.all(cols["vehicle.attitude.pitch"][held] > 0), "braking dives the nose: θ > 0 in ISO 8855"


def test_fast_runner_equals_fmpy(fmu_path, tmp_path):
    """stepSteer with classical, every output of the FMU, runner against simulate_fmu."""
    fmu = runner.Fmu(fmu_path, tmp_path / "work")
    table = generate.read_csv(ROOT / "scenarios" / "stepSteer.csv")
    dt = 0.001
    inputs = runner.resample(table, dt, duration=6.0)
    names = fmu.outputs()
    ours = fmu.run(runner.Case(inputs=inputs, dt=dt, params={"algorithm": "classical"}, outputs=names))
    n = len(ours["time"])
    signals = np.zeros(n, dtype=[("time", float)] + [(c, float) for c in runner.INPUTS])
    signals["time"] = ours["time"]
    for c in runner.INPUTS:
        signals[c] = inputs[c]
    ref = fmpy.simulate_fmu(
        fmu_path,
        fmi_type="CoSimulation",
        start_values={"algorithm": 1},
        input=signals,
        stop_time=ours["time"][-1],
        step_size=dt,
        output_interval=dt,
        output=names,
    )
    assert len(ref) == n
    np.testing.assert_allclose(ref["time"], ours["time"], atol=1e-9)
    for name in names:
        np.testing.assert_allclose(
            np.asarray(ref[name], dtype=float), ours[name], rtol=1e-9, atol=1e-9, err_msg=name
        )
    assert np.ptp(ours["platform.sway"]) > 0.01, "the case must move the platform"
