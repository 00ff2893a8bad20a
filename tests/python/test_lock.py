"""A limit of 0 locks the axis (issue 15), through the packed FMU.

`platform.limit.*`, `platform.limit.velocity.*` and `platform.limit.acceleration.*` (and the
`fd301.limit.*`) are declared with min="0": a 0 is valid. As a start value it is accepted at
initialisation and the axis stays at neutral whatever the algorithm asks; set during the run it
is accepted at the next step (no error state), the axis returns to neutral at its last positive
rates without a jump (src/limits.rs, "A limit of 0 locks the axis") and stays there exactly.
"""

import numpy as np
import pytest
import scenarios
from conftest import Logged, slave, vr

H = 1e-3
FMI_OK = 0


def start(md, unzipdir, algorithm, reals, log):
    s = slave(unzipdir, md)
    s.instantiate(callbacks=log.callbacks)
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.setInteger([vr(md, "algorithm")], [scenarios.ALGORITHMS[algorithm]])
    for name, value in reals.items():
        s.setReal([vr(md, name)], [value])
    s.exitInitializationMode()
    return s


def drive(s, md, seconds, t0, ax=3.0, ay=2.0, wz=0.3):
    """Steps with a forward and leftward acceleration and a yaw rate held (iso8855); returns
    surge, sway, yaw and their velocities per step."""
    refs = [vr(md, n) for n in ("vehicle.acceleration.x", "vehicle.acceleration.y", "vehicle.angularVelocity.z")]
    outs = [vr(md, n) for n in ("platform.surge", "platform.sway", "platform.yaw",
                                "platform.velocity.surge", "platform.velocity.sway", "platform.velocity.yaw")]
    s.setReal(refs, [ax, ay, wz])
    rows = []
    n = int(round(seconds / H))
    for k in range(n):
        s.doStep(currentCommunicationPoint=t0 + k * H, communicationStepSize=H)
        rows.append(s.getReal(outs))
    return np.array(rows)


@pytest.mark.parametrize("algorithm", list(scenarios.ALGORITHMS))
@pytest.mark.parametrize("which", ["platform.limit.surge", "platform.limit.velocity.surge",
                                   "platform.limit.acceleration.surge"])
def test_a_zero_start_value_locks_the_axis(model_description, unzipdir, algorithm, which):
    log = Logged()
    s = start(model_description, unzipdir, algorithm, {which: 0.0}, log)
    r = drive(s, model_description, 3.0, 0.0)
    assert np.all(r[:, 0] == 0.0) and np.all(r[:, 3] == 0.0), "surge locked at neutral"
    assert np.abs(r[:, 1]).max() > 0.05, "the other axes still move (sway)"
    assert not [m for st, _, m in log.messages if st > FMI_OK], log.text()
    s.terminate()
    s.freeInstance()


@pytest.mark.parametrize("algorithm", ["classical", "cnsBased"])
def test_a_limit_set_to_zero_during_the_run_returns_the_axis_to_neutral(model_description, unzipdir, algorithm):
    md = model_description
    log = Logged()
    s = start(md, unzipdir, algorithm, {}, log)
    before = drive(s, md, 1.5, 0.0)
    assert abs(before[-1, 0]) > 0.05 and abs(before[-1, 2]) > 0.005, "surge and yaw moved"
    # lock surge by its position limit and yaw by its acceleration limit, mid-run
    assert s.setReal([vr(md, "platform.limit.surge"), vr(md, "platform.limit.acceleration.yaw")], [0.0, 0.0]) is None
    after = drive(s, md, 4.0, 1.5)
    assert not [m for st, _, m in log.messages if st > FMI_OK], log.text()
    for col, vcol, acc in ((0, 3, 6.0), (2, 5, np.radians(300.0))):
        p = np.concatenate([before[-1:, col], after[:, col]])
        v = np.concatenate([before[-1:, vcol], after[:, vcol]])
        # no jump: every step within the last positive rates; acceleration within the last limit
        assert np.abs(np.diff(v) / H).max() <= acc * (1 + 1e-9)
        assert np.abs(np.diff(p)).max() <= np.abs(v).max() * H + acc * H * H
        # back at neutral within 2 s, then held there exactly
        at = int(2.0 / H)
        assert np.all(after[at:, col] == 0.0) and np.all(after[at:, vcol] == 0.0), col
        assert np.all(np.sign(p[p != 0.0]) == np.sign(p[0])), "no overshoot through neutral"
    assert np.abs(after[:, 1]).max() > 0.05, "sway still moves"
    s.terminate()
    s.freeInstance()


def test_a_zero_fd301_limit_locks_that_fd301_axis(model_description, unzipdir):
    md = model_description
    log = Logged()
    s = slave(unzipdir, md)
    s.instantiate(callbacks=log.callbacks)
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.setBoolean([vr(md, "fd301.enabled")], [True])
    s.setReal([vr(md, "fd301.limit.velocity.roll")], [0.0])
    s.exitInitializationMode()
    s.setReal([vr(md, "vehicle.acceleration.x"), vr(md, "vehicle.acceleration.y")], [3.0, 3.0])
    outs = [vr(md, "fd301.roll"), vr(md, "fd301.pitch")]
    rows = []
    for k in range(3000):
        s.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
        rows.append(s.getReal(outs))
    r = np.array(rows)
    assert np.all(r[:, 0] == 0.0), "roll locked"
    assert np.abs(r[:, 1]).max() > 0.01, "pitch moves"
    assert not [m for st, _, m in log.messages if st > FMI_OK], log.text()
    s.terminate()
    s.freeInstance()
