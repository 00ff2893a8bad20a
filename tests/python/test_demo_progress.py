"""`cargo xtask demo` reports its progress (issue 15, item 5): tools/demo.py announces every
simulation, numbered out of the total, before it starts and says how long it took after."""

import numpy as np

import demo


def test_every_simulation_is_announced_before_it_runs_and_timed_after(model_description):
    events = []

    def simulate(fmu, md, algorithm, scenario, settings):
        events.append(("run", f"{scenario} {algorithm}"))
        moving = settings.get("fd301.enabled", False)
        return {f"fd301.{a}": np.full(3, 0.1 if moving else 0.0) for a in ("heave", "roll", "pitch")}

    demo.run_all("MotionCueing.fmu", model_description, lambda m: events.append(("log", m)), simulate=simulate)
    runs = [i for i, (kind, _) in enumerate(events) if kind == "run"]
    n = len(demo.ALL)
    # step4 for each algorithm, the FD301 probe (the cnsBased rampStepRamp2), the other rampStepRamp2
    assert len(runs) == 2 * n
    for k, i in enumerate(runs):
        kind, announced = events[i - 1]
        assert kind == "log" and announced.startswith(f"simulation {k + 1}/"), events[i - 1]
        assert events[i][1].split()[0] in announced and events[i][1].split()[1] in announced, (announced, events[i])
        assert events[i + 1][0] == "log" and events[i + 1][1].strip().startswith("done in"), events[i + 1]
    logs = [m for kind, m in events if kind == "log"]
    assert f"simulation {2 * n}/{2 * n}: rampStepRamp2 {demo.ALL[-1]}" in logs, logs
