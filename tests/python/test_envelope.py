"""The platform envelope through the packed FMU (issue 6), for every algorithm, with and without
the FD301 port: adversarial input histories (steps of ±50 m/s² and ±5 rad/s, a chirp, white
noise, the extremes held) with random changes of the limits between steps never make the FMU
command motion outside the envelope in force, and no output is ever non-finite. Bad input
values are refused with fmi2Warning and never reach the platform.

The communication step is solver.maxStep (1 ms), so the change of platform.velocity.* over one
step is the acceleration of the one internal step: acceleration is checked too. After a
reduction of the limits below the state, the envelope in force is that of src/limits.rs
("Limits changed during a run"): the acceleration limit always holds, the state is brought
back within a bounded time, never further out than its stopping distance.

The long version of this property (more histories, every tunable parameter changed, internal
and communication steps varied) is the Rust test tests/envelope.rs; this one shows it holds
through the FMI boundary.
"""

import ctypes
import math

import numpy as np
import pytest
import scenarios
from conftest import Logged, slave, vr

H = 1e-3
AXES = scenarios.AXES
FD301_AXES = ("heave", "roll", "pitch")


def limit_names(fd301, axis):
    prefix = "fd301" if fd301 else "platform"
    return [f"{prefix}.limit.{axis}", f"{prefix}.limit.velocity.{axis}", f"{prefix}.limit.acceleration.{axis}"]


def start(model_description, unzipdir, algorithm, fd301, log=None, params=None):
    s = slave(unzipdir, model_description)
    s.instantiate(callbacks=log.callbacks if log else None)
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.setInteger([vr(model_description, "algorithm")], [scenarios.ALGORITHMS[algorithm]])
    s.setBoolean([vr(model_description, "fd301.enabled")], [fd301])
    for name, value in (params or {}).items():
        if isinstance(value, bool):
            s.setBoolean([vr(model_description, name)], [value])
        else:
            s.setReal([vr(model_description, name)], [value])
    s.exitInitializationMode()
    return s


def feasible(p, v, lim):
    l, vm, am = lim
    towards = l - abs(p) if v * p >= 0 else l + abs(p)
    return abs(p) <= l and abs(v) <= vm and v * v <= 2 * am * max(towards, 0.0) + 1e-9


def inputs_at(kind, k, t, rng, u):
    """The vehicle inputs [ax, ay, az, wx, wy, wz] of history `kind` at step k."""
    if kind == "steps":
        if rng.random() < 0.01:
            i = rng.integers(6)
            u[i] = rng.choice([-1.0, 1.0]) * (50.0 if i < 3 else 5.0) * rng.random()
    elif kind == "chirp":
        phase = 2 * math.pi * 0.1 * (200 ** (t / 4.0) - 1) / math.log(200) * 4.0  # 0.1 Hz to 20 Hz
        s, c = math.sin(phase), math.cos(1.3 * phase)
        u[:] = [50 * s, -50 * c, 20 * s * c, 5 * c, 5 * s, -5 * s]
    elif kind == "noise":
        u[:3] = rng.uniform(-50, 50, 3)
        u[3:] = rng.uniform(-5, 5, 3)
    elif kind == "sustained":
        if k == 0:
            u[:3] = rng.choice([-50.0, 50.0], 3)
            u[3:] = rng.choice([-5.0, 5.0], 3)
    return u


@pytest.mark.parametrize("fd301", [False, True], ids=["6dof", "fd301"])
@pytest.mark.parametrize("algorithm", list(scenarios.ALGORITHMS))
def test_adversarial_histories_never_leave_the_envelope(unzipdir, model_description, algorithm, fd301):
    rng = np.random.default_rng(7 + 31 * scenarios.ALGORITHMS[algorithm] + fd301)
    ins = [vr(model_description, f"vehicle.acceleration.{a}") for a in "xyz"] + [
        vr(model_description, f"vehicle.angularVelocity.{a}") for a in "xyz"
    ]
    outs = [v.valueReference for v in model_description.modelVariables if v.causality == "output" and v.type == "Real"]
    pos = [vr(model_description, f"platform.{a}") for a in AXES]
    vel = [vr(model_description, f"platform.velocity.{a}") for a in AXES]
    axes = FD301_AXES if fd301 else AXES
    lim_vrs = {a: [vr(model_description, n) for n in limit_names(fd301, a)] for a in axes}
    recoveries = 0
    for kind in ("steps", "chirp", "noise", "sustained"):
        s = start(model_description, unzipdir, algorithm, fd301)
        lim = {a: tuple(s.getReal(lim_vrs[a])) for a in axes}
        window = {a: None for a in axes}
        u = np.zeros(6)
        t, v_prev = 0.0, np.zeros(6)
        for k in range(4000):
            u = inputs_at(kind, k, t, rng, u)
            s.setReal(ins, list(u))
            if rng.random() < 2.0 * H:  # about two changes of the limits a second
                p_now = dict(zip(AXES, s.getReal(pos)))
                v_now = dict(zip(AXES, s.getReal(vel)))
                for a in axes:
                    if rng.random() < 0.5:
                        new = (rng.uniform(0.02, 2.0), rng.uniform(0.02, 2.0), rng.uniform(0.2, 20.0))
                        s.setReal(lim_vrs[a], list(new))
                        lim[a] = new
                    if feasible(p_now[a], v_now[a], lim[a]):
                        window[a] = None
                    else:
                        recoveries += 1
                        l, vm, am = lim[a]
                        p0, v0 = abs(p_now[a]), abs(v_now[a])
                        stop = v0 * v0 / (2 * am)
                        speed = min(vm, math.sqrt(4 * am * l) - am * H)
                        end = t + (v0 + vm) / am + (p0 + stop + l) / speed + 10 * H
                        window[a] = (end, p0 + stop + 1e-9, max(v0, vm) + 1e-12)
            s.doStep(currentCommunicationPoint=t, communicationStepSize=H)
            t += H
            o = np.array(s.getReal(outs))
            assert np.all(np.isfinite(o)), f"{kind} t={t}"
            p = dict(zip(AXES, s.getReal(pos)))
            v = np.array(s.getReal(vel))
            acc = dict(zip(AXES, (v - v_prev) / H))
            v_prev = v
            vd = dict(zip(AXES, v))
            for a in AXES:
                if a not in axes:
                    assert p[a] == 0.0 and vd[a] == 0.0, f"{kind} t={t}: {a} must be locked at 0"
                    continue
                l, vm, am = lim[a]
                assert abs(acc[a]) <= am * (1 + 1e-6) + 1e-9, f"{kind} t={t} {a}: a={acc[a]} > {am}"
                w = window[a]
                if w is not None and t < w[0]:
                    assert abs(p[a]) <= max(w[1], l) and abs(vd[a]) <= w[2], f"{kind} t={t} {a}: recovering {p[a]}, {vd[a]}, {w}"
                else:
                    assert abs(p[a]) <= l and abs(vd[a]) <= vm * (1 + 1e-12), f"{kind} t={t} {a}: {p[a]}, {vd[a]} vs {lim[a]}"
        s.terminate()
        s.freeInstance()
    assert recoveries > 0, "the histories must reduce a limit below the state at least once"


@pytest.mark.parametrize("fd301", [False, True], ids=["6dof", "fd301"])
@pytest.mark.parametrize("algorithm", list(scenarios.ALGORITHMS))
def test_nan_input_is_refused_and_outputs_stay_finite(unzipdir, model_description, algorithm, fd301):
    log = Logged()
    s = start(model_description, unzipdir, algorithm, fd301, log)
    ins = [v for v in model_description.modelVariables if v.causality == "input"]
    outs = [v.valueReference for v in model_description.modelVariables if v.causality == "output" and v.type == "Real"]
    ax = vr(model_description, "vehicle.acceleration.x")
    s.setReal([ax], [3.0])
    t = 0.0
    for k, v in enumerate(ins * 3):
        bad = [float("nan"), float("inf"), -1e300][k // len(ins)]
        log.messages.clear()
        # fmpy's setReal raises only for Error and Fatal; call the C function to see the status.
        status = s.fmi2SetReal(s.component, (ctypes.c_uint * 1)(v.valueReference), 1, (ctypes.c_double * 1)(bad))
        assert status == 1, f"{v.name} = {bad}: fmi2Warning, refused"
        assert v.name in log.text() and "kept" in log.text()
        for _ in range(20):
            s.doStep(currentCommunicationPoint=t, communicationStepSize=0.01)
            t += 0.01
            assert np.all(np.isfinite(s.getReal(outs))), f"after {v.name} = {bad}"
    assert s.getReal([ax])[0] == 3.0, "the last good value is kept"
    assert abs(s.getReal([vr(model_description, "platform.pitch")])[0]) > 1e-3, "the good input still drives the platform"
    s.terminate()
    s.freeInstance()


def test_a_reduced_limit_brings_the_platform_back_without_a_jump(unzipdir, model_description):
    """Mid-run, platform.limit.surge drops from 1.0 m to 0.3 m while the classical washout holds
    the platform beyond it: the surge comes back at the acceleration and velocity limits (no
    jump), then stays inside the new limit. The paper's classical parameters (the tuned defaults
    keep the surge well inside 1 m on this input)."""
    paper = {k: v for k, v in scenarios.PAPER.items() if k.startswith("classical.")}
    s = start(model_description, unzipdir, "classical", False, params=paper)
    ax = vr(model_description, "vehicle.acceleration.x")
    surge, vsurge = vr(model_description, "platform.surge"), vr(model_description, "platform.velocity.surge")
    lim = vr(model_description, "platform.limit.surge")
    s.setReal([ax], [4.0])
    t = 0.0
    while t < 1.5 - 1e-9:
        s.doStep(currentCommunicationPoint=t, communicationStepSize=H)
        t += H
    p0, v0 = s.getReal([surge, vsurge])
    assert p0 > 0.5, "the platform is beyond the coming limit"
    s.setReal([lim], [0.3])
    prev_p, prev_v, inside_at = p0, v0, None
    for k in range(3000):
        s.doStep(currentCommunicationPoint=t, communicationStepSize=H)
        t += H
        p, v = s.getReal([surge, vsurge])
        assert abs(v - prev_v) / H <= 6.0 * (1 + 1e-9), "platform.limit.acceleration.surge holds"
        # no jump: trapezoidal, up to what one step at the acceleration limit adds (the stage
        # passes a reachable demand through exactly, src/limits.rs)
        assert abs(p - prev_p) <= 0.5 * (abs(v) + abs(prev_v)) * H + 0.5 * 6.0 * H * H, "no jump"
        if inside_at is None and abs(p) <= 0.3:
            inside_at = k * H
        if inside_at is not None:
            assert abs(p) <= 0.3 and abs(v) <= 1.0
        prev_p, prev_v = p, v
    # at most: brake from v0, reach 1 m/s, cover the distance
    assert inside_at is not None and inside_at < (abs(v0) + 1.0) / 6.0 + (p0 + v0 * v0 / 12 - 0.3) / 1.0 + 0.01
    s.terminate()
    s.freeInstance()
