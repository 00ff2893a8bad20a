"""The fast runner: runs cases through the packed FMU's library with the C host runner.c.

fmpy's simulate_fmu steps the FMU from a Python loop (about 10 µs of Python per step); the
assessment needs hours of simulated time at 1 kHz, so each case runs in a small C program
(tools/assess/runner.c, compiled here with the system C compiler) that reads its inputs from
a binary file and writes every recorded output to another. Cases run in parallel processes
(`workers`, default: the number of CPUs).

    fmu = Fmu("target/fmu/MotionCueing.fmu")          # unpacks it, compiles the runner
    out = fmu.run(Case(inputs={...}, dt=0.001, params={"algorithm": "classical"}))

Parameters are given by name with their value in SI units; an Enumeration takes its item
name or its integer value, a Boolean a bool, a String a str (one line; for `mpc.preview.file`
an absolute path, e.g. a scenario's CSV: `params={"algorithm": "mpc", "mpc.preview.file":
str(path)}`). Inputs are arrays sampled at t_k = k dt,
k = 0..N; outputs are arrays of the same length (row 0 after initialisation).
"""

import concurrent.futures
import dataclasses
import hashlib
import os
import pathlib
import shutil
import subprocess
import tempfile
import zipfile

import numpy as np
from fmpy import read_model_description

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parents[1]
RUNNER_SOURCE = HERE / "runner.c"
FMI2_HEADER = ROOT / "include" / "fmi2.h"  # included by runner.c: part of what the build stamp covers

#: The eight vehicle inputs of the FMU (docs/interface.md), in the runner's column order.
INPUTS = (
    "vehicle.acceleration.x",
    "vehicle.acceleration.y",
    "vehicle.acceleration.z",
    "vehicle.angularVelocity.x",
    "vehicle.angularVelocity.y",
    "vehicle.angularVelocity.z",
    "vehicle.attitude.roll",
    "vehicle.attitude.pitch",
)


class RunError(RuntimeError):
    """A case the FMU refused (fmi2Error/fmi2Fatal) or the runner could not run."""


@dataclasses.dataclass
class Case:
    """One run: inputs (name -> array of N+1 samples at k·dt), parameters, outputs wanted
    (None: every output of the FMU)."""

    inputs: dict
    dt: float = 0.001
    params: dict = dataclasses.field(default_factory=dict)
    outputs: tuple = None
    label: str = ""

    @property
    def steps(self):
        return len(next(iter(self.inputs.values()))) - 1


class Fmu:
    """The packed FMU, unpacked into a work directory, and the compiled runner."""

    def __init__(self, fmu_path, workdir=None):
        self.fmu_path = pathlib.Path(fmu_path).resolve()
        if not self.fmu_path.is_file():
            raise FileNotFoundError(f"no FMU at {self.fmu_path}: run `cargo xtask fmu` first")
        self.workdir = pathlib.Path(workdir or tempfile.mkdtemp(prefix="mc-assess-")).resolve()
        self.workdir.mkdir(parents=True, exist_ok=True)
        self.unpacked = self.workdir / "fmu"
        if self.unpacked.exists():
            shutil.rmtree(self.unpacked)
        with zipfile.ZipFile(self.fmu_path) as z:
            z.extractall(self.unpacked)
        self.md = read_model_description(str(self.fmu_path))
        self.variables = {v.name: v for v in self.md.modelVariables}
        self.so = self.unpacked / "binaries" / "linux64" / f"{self.md.coSimulation.modelIdentifier}.so"
        self.runner = self.workdir / "runner"
        self._compile()

    # ---- the interface, from modelDescription.xml -------------------------------------------

    def enumeration(self, variable):
        """Item name -> value of an Enumeration variable (e.g. `algorithm`), in the order of
        the modelDescription."""
        v = self.variables[variable]
        return {item.name: int(item.value) for item in v.declaredType.items}

    def start(self, name):
        """The start value of a variable, typed (float, int, bool)."""
        v = self.variables[name]
        if v.type == "Real":
            return float(v.start)
        if v.type == "Boolean":
            return v.start in (True, "true", "1", 1)
        if v.type == "String":
            return v.start or ""
        return int(v.start)

    def outputs(self):
        return [v.name for v in self.md.modelVariables if v.causality == "output"]

    def _compile(self):
        src = RUNNER_SOURCE.read_bytes() + FMI2_HEADER.read_bytes()
        stamp = self.workdir / "runner.sha256"
        digest = hashlib.sha256(src).hexdigest()
        if self.runner.exists() and stamp.exists() and stamp.read_text() == digest:
            return
        cc = os.environ.get("CC", "cc")
        cmd = [cc, "-O2", "-std=gnu11", "-o", str(self.runner), str(RUNNER_SOURCE), "-ldl"]
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            raise RunError(f"compiling the runner failed: {' '.join(cmd)}\n{r.stderr}")
        stamp.write_text(digest)

    def _param_line(self, name, value):
        if name not in self.variables:
            raise KeyError(f"the FMU has no variable {name!r}")
        v = self.variables[name]
        if v.causality != "parameter":
            raise KeyError(f"{name!r} is not a parameter (causality {v.causality})")
        if v.type == "Real":
            return f"real {v.valueReference} {float(value):.17g}"
        if v.type == "Boolean":
            return f"bool {v.valueReference} {1 if value else 0}"
        if v.type == "String":
            text = str(value)
            if "\n" in text or "\r" in text or len(text.encode()) > 4096:
                raise ValueError(f"{name!r}: a String parameter is one line of at most 4096 bytes")
            return f"string {v.valueReference} {text}"
        if v.type == "Enumeration" and isinstance(value, str):
            items = self.enumeration(name)
            if value not in items:
                raise KeyError(f"{name!r} has no item {value!r} (items: {', '.join(items)})")
            value = items[value]
        return f"int {v.valueReference} {int(value)}"

    # ---- running ------------------------------------------------------------------------------

    def run(self, case):
        """Runs one case; returns name -> array (N+1 samples), plus "time"."""
        names = list(case.outputs) if case.outputs is not None else self.outputs()
        real_out = [n for n in names if self.variables[n].type == "Real"]
        bool_out = [n for n in names if self.variables[n].type == "Boolean"]
        n = case.steps
        inputs = np.empty((n + 1, len(INPUTS)))
        for j, name in enumerate(INPUTS):
            col = case.inputs.get(name)
            inputs[:, j] = 0.0 if col is None else np.asarray(col, dtype=float)
        extra = set(case.inputs) - set(INPUTS)
        if extra:
            raise KeyError(f"unknown inputs {sorted(extra)}")
        with tempfile.TemporaryDirectory(dir=self.workdir) as tmp:
            tmp = pathlib.Path(tmp)
            inputs.astype("<f8").tofile(tmp / "in.bin")
            lines = [
                f"so {self.so}",
                f"guid {self.md.guid}",
                f"uri {(self.unpacked / 'resources').as_uri()}",
                f"dt {case.dt:.17g}",
                f"steps {n}",
                "inputs " + " ".join(str(self.variables[x].valueReference) for x in INPUTS),
                "outreal " + " ".join(str(self.variables[x].valueReference) for x in real_out),
                "outbool " + " ".join(str(self.variables[x].valueReference) for x in bool_out),
                f"input {tmp / 'in.bin'}",
                f"output {tmp / 'out.bin'}",
            ]
            lines += [self._param_line(k, v) for k, v in case.params.items()]
            (tmp / "case.txt").write_text("\n".join(lines) + "\n")
            r = subprocess.run([str(self.runner), str(tmp / "case.txt")], capture_output=True, text=True)
            if r.returncode != 0:
                raise RunError(f"case {case.label or '?'}: runner exit {r.returncode}: {r.stderr.strip()}")
            data = np.fromfile(tmp / "out.bin", dtype="<f8").reshape(n + 1, len(real_out) + len(bool_out))
        out = {name: data[:, j] for j, name in enumerate(real_out + bool_out)}
        out["time"] = np.arange(n + 1) * case.dt
        out["_stderr"] = r.stderr
        return out

    def run_many(self, cases, workers=None, progress=None):
        """Runs cases in parallel processes; returns the results in the order of `cases`.
        `progress(done, total, case)` is called as each one finishes."""
        workers = workers or os.cpu_count() or 1
        results = [None] * len(cases)
        with concurrent.futures.ThreadPoolExecutor(max_workers=workers) as pool:
            futures = {pool.submit(self.run, c): i for i, c in enumerate(cases)}
            for done, f in enumerate(concurrent.futures.as_completed(futures), 1):
                i = futures[f]
                results[i] = f.result()
                if progress:
                    progress(done, len(cases), cases[i])
        return results


def resample(table, dt, duration=None):
    """A scenario table (dict with "time" and input columns, any sample rate) linearly
    interpolated onto t_k = k·dt, k = 0..N (N = duration/dt, default the table's end)."""
    t = np.asarray(table["time"], dtype=float)
    end = t[-1] if duration is None else duration
    n = int(round(end / dt))
    grid = np.arange(n + 1) * dt
    return {name: np.interp(grid, t, np.asarray(col, dtype=float)) for name, col in table.items()
            if name != "time"}
