"""`cargo xtask demo` reports its progress (issue 15, item 5): tools/demo.py announces every
simulation, numbered out of the total, before it starts and says how long it took after. The
total is the same from the first announcement to the last (issue 19: it said 6/11, then 7/10)."""

import re

import numpy as np
import pytest

import demo


def progress(fd301_moves):
    """The events of run_all with a stand-in simulate: ("run", "scenario algorithm") or ("log", text)."""
    events = []

    def simulate(fmu, md, algorithm, scenario, settings):
        events.append(("run", f"{scenario} {algorithm}"))
        moving = fd301_moves and settings.get("fd301.enabled", False)
        return {f"fd301.{a}": np.full(3, 0.1 if moving else 0.0) for a in ("heave", "roll", "pitch")}

    demo.run_all("MotionCueing.fmu", None, lambda m: events.append(("log", m)), simulate=simulate)
    return events


def announcements(events):
    """(number, total) of every `simulation k/N: ...` line, in order."""
    found = [re.match(r"simulation (\d+)/(\d+): ", m) for kind, m in events if kind == "log"]
    return [(int(f.group(1)), int(f.group(2))) for f in found if f]


def check_every_run_announced_and_timed(events, total):
    runs = [i for i, (kind, _) in enumerate(events) if kind == "run"]
    assert len(runs) == total
    for k, i in enumerate(runs):
        kind, announced = events[i - 1]
        assert kind == "log" and announced.startswith(f"simulation {k + 1}/"), events[i - 1]
        assert events[i][1].split()[0] in announced and events[i][1].split()[1] in announced, (announced, events[i])
        assert events[i + 1][0] == "log" and events[i + 1][1].strip().startswith("done in"), events[i + 1]
    logs = [m for kind, m in events if kind == "log"]
    assert f"simulation {total}/{total}: rampStepRamp2 {demo.ALL[-1]}" in logs, logs


@pytest.mark.parametrize("fd301_moves", [True, False], ids=["fd301", "no-fd301"])
def test_every_simulation_is_announced_before_it_runs_and_timed_after_out_of_one_total(fd301_moves):
    # step4 for each algorithm, the FD301 probe (the cnsBased rampStepRamp2), the other rampStepRamp2;
    # without an FD301 that moves, the cnsBased rampStepRamp2 once more, on the 6-DOF platform
    n = len(demo.ALL)
    total = 2 * n if fd301_moves else 2 * n + 1
    events = progress(fd301_moves)
    check_every_run_announced_and_timed(events, total)
    logs = [m for kind, m in events if kind == "log"]
    said = [i for i, m in enumerate(logs) if f"{total} simulations in all" in m]
    if fd301_moves:
        assert announcements(events) == [(k, total) for k in range(1, total + 1)]
        assert said == []
    else:
        # the probe shows it as simulation n + 1 of 2n: the total grows once, said before the next run
        assert announcements(events) == [(k, 2 * n) for k in range(1, n + 2)] + [(k, total) for k in range(n + 2, total + 1)]
        assert len(said) == 1 and logs[said[0] + 1].startswith(f"simulation {n + 2}/{total}: "), logs
