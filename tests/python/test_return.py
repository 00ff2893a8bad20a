"""After any input inside the declared ranges, the platform returns to the vehicle's steady state
(issue 23), through the packed FMU, both FMI versions.

Every algorithm is hit by an impulse (one 10 ms communication step) or a step (held 1 s, then
back) at the edge of the declared input range — ±200 m/s² on each axis of
`vehicle.acceleration`, ±50 rad/s on each axis of `vehicle.angularVelocity` — on the default
6-DOF envelope and on the FD301 (`fd301.enabled`), the vehicle level or parked at 5° nose down
and 3° right wing down (aerospace axes, held from the start: a sustained specific force that
the algorithm cues by a tilt). Once the input is steady again, within RETURN = 200 s every
platform axis must be at the steady state that input gives — the same algorithm run with the
steady input from the start: the sustained tilt the attitude asks for, else neutral — within
1° and 5 cm, and stay there to the end of the run; the steady state itself is away from every
stop, so the platform never rests at one.

The stated time is set by the slowest dynamics the algorithms have of their own, measured on
this sweep (none is a stop): the CNS observer that `cnsBased` follows, whose perceived tilt
after a 1 s roll at 50 rad/s is still 1.2° at 100 s and 0.7° at 150 s; `mpc`'s yaw after a 1 s
yaw at 50 rad/s (−22° at 20 s, −4.4° at 100 s, −1.3° at 150 s, −0.4° at 200 s); the optimal
washout's canal adaptation (τ_a = 80 s). Before issue 23 the optimal washout never came back: its vehicle tilt was the
integral of the body rate, so an impulse of 50 rad/s in roll or pitch rate (0.5 rad) parked
the platform 29° away for good (`tools/output_hashes.py`-style runs, 10 ms communication
steps at the FMU's 1 ms internal step).

The fast run (`cargo xtask test`) holds a few representative cases of every algorithm on the
FMI 2.0 FMU (FAST); the whole sweep is marked `heavy`.
"""

import functools
import itertools
import sys

import numpy as np
import pytest
from conftest import FMUS, ROOT

sys.path.insert(0, str(ROOT / "tools"))

import output_hashes  # noqa: E402
import scenarios  # noqa: E402

STEP = output_hashes.STEP  # 10 ms communication steps
T0 = 1.0  # the input starts here
HOLD = 1.0  # a step is held this long
RETURN = 200.0  # the stated time: back at the steady state this long after the input is steady
STAY = 10.0  # ... and still there this long after
END = T0 + HOLD + RETURN + STAY
AXES = scenarios.AXES
TOL = np.array([0.05, 0.05, 0.05] + [np.radians(1.0)] * 3)  # m, rad
PARK = {"vehicle.attitude.pitch": np.radians(-5.0), "vehicle.attitude.roll": np.radians(3.0)}
CHANNELS = [f"vehicle.acceleration.{c}" for c in "xyz"] + [f"vehicle.angularVelocity.{c}" for c in "xyz"]
RANGE = {"acceleration": 200.0, "angularVelocity": 50.0}  # the declared min/max (modelDescription)
OUTPUTS = [f"platform.{a}" for a in AXES]

#: (algorithm, channel, kind, sign, fd301, parked): the fast run's cases for every algorithm.
FAST = [("vehicle.angularVelocity.y", "impulse", 1, False, False),
        ("vehicle.angularVelocity.x", "step", -1, True, True),
        ("vehicle.acceleration.x", "step", 1, False, True),
        ("vehicle.angularVelocity.z", "step", 1, False, False)]

#: Cases found failing and not fixed yet, with what was measured (strict: they fail the run
#: once they pass, so the mark goes when the cause is fixed).
KNOWN = {}


def cases():
    for algorithm in scenarios.ALGORITHMS:
        for channel, kind, sign, fd301, parked in itertools.product(CHANNELS, ("impulse", "step"), (1, -1),
                                                                    (False, True), (False, True)):
            case = (channel, kind, sign, fd301, parked)
            marks = () if case in FAST else (pytest.mark.heavy,)
            if (algorithm, *case) in KNOWN:
                marks += (pytest.mark.xfail(reason=KNOWN[(algorithm, *case)], strict=True),)
            label = f"{algorithm}-{channel.split('.', 1)[1]}-{kind}{'+' if sign > 0 else '-'}" \
                    f"-{'fd301' if fd301 else '6dof'}-{'parked' if parked else 'level'}"
            yield pytest.param(algorithm, channel, kind, sign, fd301, parked, marks=marks, id=label)


def inputs(parked, channel=None, kind=None, sign=0):
    n = int(round(END / STEP))
    u = {name: np.zeros(n + 1) for name in CHANNELS}
    for name, value in PARK.items():
        u[name] = np.full(n + 1, value if parked else 0.0)
    if channel:
        k0 = int(round(T0 / STEP))
        k1 = k0 + (1 if kind == "impulse" else int(round(HOLD / STEP)))
        u[channel][k0:k1] = sign * RANGE[channel.split(".")[1]]
    return u


@functools.cache
def fmu(fmi):
    import tempfile

    return output_hashes.Fmu(fmi, FMUS[fmi], tempfile.mkdtemp(prefix=f"mc-return-{fmi}-"))


@functools.cache
def steady(fmi, algorithm, fd301, parked):
    """The steady state: the algorithm with the steady input from the start."""
    return fmu(fmi).run(algorithm, inputs(parked), {"fd301.enabled": fd301}, OUTPUTS)


def limits(fmi, fd301):
    """The position limit of every axis (FD301: its heave, roll and pitch; the others locked)."""
    f = fmu(fmi)
    start = {v.name: v.start for v in f.md.modelVariables}
    prefix = "fd301" if fd301 else "platform"
    return np.array([float(start.get(f"{prefix}.limit.{a}") or 0.0) for a in AXES])


@pytest.mark.parametrize("algorithm, channel, kind, sign, fd301, parked", cases())
def test_the_platform_returns_to_the_steady_state_after_any_input(fmi, algorithm, channel, kind, sign, fd301, parked):
    if not FMUS[fmi].exists():
        pytest.fail(f"{FMUS[fmi]} does not exist: run `cargo xtask fmu` (cargo xtask test does)")
    ref = steady(fmi, algorithm, fd301, parked)
    r = fmu(fmi).run(algorithm, inputs(parked, channel, kind, sign), {"fd301.enabled": fd301}, OUTPUTS)
    t = np.arange(len(r)) * STEP
    settled = T0 + (STEP if kind == "impulse" else HOLD)
    lim = limits(fmi, fd301)
    # the steady state is away from every stop (a locked axis, limit 0, stays at 0)
    assert np.all((np.abs(ref[-1]) < 0.9 * lim) | (lim == 0.0)), f"steady state {ref[-1]} at a stop {lim}"
    off = np.abs(r - ref) > TOL
    late = t >= settled + RETURN
    assert not off[late].any(), "; ".join(
        f"{a}: {np.degrees(r[-1, i]) if i >= 3 else r[-1, i]:+.3f} {'deg' if i >= 3 else 'm'} against "
        f"{np.degrees(ref[-1, i]) if i >= 3 else ref[-1, i]:+.3f} at the end, off since "
        f"{t[off[:, i]].min() if off[:, i].any() else 0:.2f} s, "
        f"back at {max(t[off[:, i]].max() - settled, 0.0):.1f} s after the input settled at {settled:.2f} s"
        for i, a in enumerate(AXES) if off[late, i].any())
