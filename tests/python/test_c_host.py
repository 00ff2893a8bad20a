"""examples/c-host: the real-time C host builds with the system cc and runs a 1 kHz loop
against the packed FMU for 2 s without an FMI error, with a sane platform command
(docs/realtime.md). Timing is printed, not asserted: speed targets are benchmarks."""

import pathlib
import shutil
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
SOURCE = ROOT / "examples" / "c-host" / "realtime_host.c"


@pytest.fixture(scope="module")
def host(tmp_path_factory):
    cc = shutil.which("cc") or shutil.which("gcc")
    if cc is None:
        pytest.fail("no C compiler (cc) on this machine: the README names it as a prerequisite")
    exe = tmp_path_factory.mktemp("c-host") / "realtime_host"
    subprocess.run([cc, "-std=c11", "-O2", "-Wall", "-Wextra", "-Werror", "-o", str(exe), str(SOURCE), "-ldl", "-lm"],
                   check=True, capture_output=True, text=True)
    return exe


def test_the_c_host_runs_a_1khz_loop_for_two_seconds(host, unzipdir):
    r = subprocess.run([str(host), unzipdir, "2", "1000"], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stdout + r.stderr
    out = dict(line.split(" ", 1) for line in r.stdout.strip().splitlines())
    print(r.stdout)
    assert int(out["steps"]) == 2000
    assert int(out["errors"]) == 0
    for key in ["step_us_p50", "step_us_p99", "step_us_max", "wakeup_late_us_p50", "wakeup_late_us_p99",
                "wakeup_late_us_max", "missed_deadlines"]:
        assert float(out[key]) >= 0, key
    # the command is inside the default envelope (1 m surge, 30° pitch) and moved
    assert 0.01 < float(out["peak_surge_m"]) <= 1.0
    assert 0.1 < float(out["peak_pitch_deg"]) <= 30.0


def test_the_c_host_refuses_bad_arguments(host, unzipdir):
    r = subprocess.run([str(host), unzipdir, "-1"], capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and "positive" in r.stderr
    r = subprocess.run([str(host), "/nonexistent"], capture_output=True, text=True, timeout=60)
    assert r.returncode == 2
