"""The OMCT evaluation (tools/assess/omct.py, docs/omct.md) on LTI systems whose frequency
response is known in closed form: the input signals of the test are run through the filter
(scipy.signal.lsim, transient included) and the gain and phase the evaluation finds must be
those of H(jω). Then one FMU test against a property that holds whatever the algorithm's
tuning: with the FD301, surge is locked, so the direct surge cue (test 4) can come only
from the tilt."""

import math
import sys

import numpy as np
import pytest
from conftest import ROOT
from scipy import signal

sys.path.insert(0, str(ROOT / "tools" / "assess"))

import metrics  # noqa: E402
import omct  # noqa: E402
import runner  # noqa: E402

DT = 0.001


def test_the_twelve_frequencies_and_ten_tests():
    np.testing.assert_allclose(omct.FREQUENCIES[[0, 5, 11]], [0.1, 1.0, 15.849], rtol=1e-4)
    assert len(omct.FREQUENCIES) == 12 and list(omct.TESTS) == list(range(1, 11))
    for w in omct.FREQUENCIES:
        settle, measure = omct.timing(w)
        period = 2 * math.pi / w
        assert settle >= max(10.0, period / 2) - 1e-9 and measure >= max(3.0, period) - 1e-9
        assert abs(measure / period - round(measure / period)) < 1e-9


@pytest.mark.parametrize("system", ["first order", "second-order high-pass", "delay"])
def test_response_matches_the_closed_form(system):
    tau, wn, zeta, delay = 0.5, 1.5, 0.7, 0.08
    if system == "first order":
        lti = signal.lti([1.0], [tau, 1.0])
        h = lambda w: 1 / (1j * w * tau + 1)  # noqa: E731
    elif system == "second-order high-pass":
        lti = signal.lti([1.0, 0.0, 0.0], [1.0, 2 * zeta * wn, wn**2])
        h = lambda w: (1j * w) ** 2 / ((1j * w) ** 2 + 2 * zeta * wn * 1j * w + wn**2)  # noqa: E731
    for w in omct.FREQUENCIES[1::2]:
        inputs, t, u, settle = omct.input_signal("surge", float(w), DT)
        if system == "delay":
            k = round(delay / DT)
            y = np.concatenate([np.zeros(k), u[:-k]])
            want = np.exp(-1j * w * k * DT)
        else:
            _, y, _ = signal.lsim(lti, u, t)
            want = h(w)
        got, linearity = omct.response(t, u, y, float(w), settle)
        assert abs(got) == pytest.approx(abs(want), rel=2e-3, abs=1e-5), (system, w)
        assert math.degrees(np.angle(got / want)) == pytest.approx(0.0, abs=0.3), (system, w)
        assert linearity > 0.999


def test_the_evaluation_of_a_synthetic_platform_gives_the_test_gains():
    """A made-up platform that pitches like a first-order lag of the pitch input and tilts by
    f_x/g: the evaluation must report H for test 1, g·H for test 7 and 1/g for test 9."""
    tau = 0.3
    lti = signal.lti([1.0], [tau, 1.0])
    runs = {}
    freqs = omct.FREQUENCIES[[1, 5, 9, 11]]
    for ch in omct.CHANNELS:
        for w in freqs:
            inputs, t, u, settle = omct.input_signal(ch, float(w), DT)
            n = len(t)
            out = {f"platform.{a}": np.zeros(n) for a in metrics.PLATFORM_AXES}
            out.update({f"platform.velocity.{a}": np.zeros(n) for a in metrics.PLATFORM_AXES})
            if ch == "pitch":
                _, rate, _ = signal.lsim(lti, u, t)
            elif ch == "surge":
                rate = np.gradient(u / metrics.GRAVITY, DT)  # θ = f_x/g, nose up (aerospace)
            else:
                rate = np.zeros(n)
            out["platform.velocity.pitch"] = rate
            out["platform.pitch"] = np.cumsum(rate) * DT
            runs[(ch, float(w))] = (t, u, settle, out)
    res = omct.evaluate(runs, DT, freqs)
    for (w, g1, p1, _), (_, g7, p7, _), (_, g9, p9, _) in zip(res[1], res[7], res[9]):
        h = 1 / (1j * w * tau + 1)
        assert g1 == pytest.approx(abs(h), rel=3e-3)
        assert p1 == pytest.approx(math.degrees(np.angle(h)), abs=0.5)
        # pitch by θ at rest reads f_x = g sin θ ≈ g θ (aerospace, nose up)
        assert g7 == pytest.approx(metrics.GRAVITY * abs(h), rel=0.02)
        assert g9 == pytest.approx(1 / metrics.GRAVITY, rel=3e-3) and abs(p9) < 1.0
    assert all(g == 0.0 for _, g, _, _ in res[3])


def test_fd301_surge_cue_is_tilt_only(fmu_path, tmp_path):
    """Test 4 (surge → surge) on the FD301 at 0.251 rad/s: surge is locked, so the platform's
    f_x is g sin θ of its pitch alone (checked sample by sample), for the default algorithm."""
    fmu = runner.Fmu(fmu_path, tmp_path / "work")
    w = float(omct.FREQUENCIES[2])
    inputs, t, u, settle = omct.input_signal("surge", w, DT)
    out = fmu.run(runner.Case(inputs=inputs, dt=DT, params={**omct.SETTINGS, "fd301.enabled": True},
                              outputs=[f"platform.{a}" for a in metrics.PLATFORM_AXES] + [f"platform.velocity.{a}" for a in metrics.PLATFORM_AXES]))
    assert np.all(out["platform.surge"] == 0.0)
    f, _ = metrics.platform_head_motion(out, DT, frame="aerospace")
    theta, phi = out["platform.pitch"], out["platform.roll"]
    np.testing.assert_allclose(f[:, 0], metrics.GRAVITY * np.sin(theta), atol=1e-6 + 1e-3 * np.max(np.abs(f[:, 0])))
    h, _ = omct.response(t, u, f[:, 0], w, settle)
    assert 0.3 < abs(h) < 1.2, "the tilt coordination cues a slow surge sine"
    assert np.max(np.abs(phi)) < 1e-9
