"""The behaviour table: a SHA-256 of every output of every algorithm on every case, both FMUs.

Issue 19 restructures the code and must not change a single bit of what the FMU computes. This
tool runs the packed FMUs (FMI 2.0 and FMI 3.0) through a fixed set of runs and hashes what they
output; tests/python/test_bit_identical.py runs them again and compares with the table
tests/data/output_hashes.json.

The runs: every item of the `Algorithm` enumeration (from the generated
tools/motion_cueing_interface.py) on every case of `cases()`:

- every scenario of the library (scenarios/*.csv) and the named scenario `step4`
  (docs/interface.md, tools/scenarios.py), all with the FMU's default parameters;
- `step4+paper`: step4 with the paper's parameters (presets/paper.ssv);
- `step4+fd301`: step4 with `fd301.enabled = true`;
- `composite+fd301`: scenario composite (heave, roll and pitch all move) on the FD301;
- for `mpc` only, `cityStop+preview`: scenario cityStop with its own CSV as `mpc.preview.file`.

Each run: the FMU instantiated, the case's parameters set, initialised at t = 0, then stepped
with a communication step of 10 ms (the FMU's internal step stays `solver.maxStep`) with the
inputs at t_k = k·10 ms set before each step (the scenario CSVs are sampled at 100 Hz: row k;
step4 is its breakpoint table, a repeated time being a step). The hash is SHA-256 over the
float64 bytes (little-endian, Booleans as 0.0/1.0) of the table's outputs, after initialisation
and after every communication step, row by row. The table's outputs are every output of the
model description at the commit the table was made at (Real, then Integer, then Boolean, each in
value-reference order, which is the order of the FMI 3.0 value references); they are looked up
by name, so an output added later does not change the hash of the others.

The table was made at commit 0d3024f (it records the commit) and must NOT be regenerated unless
a change of behaviour is intended and reviewed: regenerating it to make the test pass defeats
the test. To regenerate, from a clean checkout of the sources, after `cargo xtask fmu`:

    target/venv/bin/python tools/output_hashes.py --write

Without --write the tool runs everything and prints the runs that differ from the table.
The FMUs are those of tests/python/conftest.py: $MOTION_CUEING_FMU and $MOTION_CUEING_FMU3,
by default target/fmu/MotionCueing.fmu and target/fmu/fmi3/MotionCueing.fmu.
"""

import argparse
import ctypes
import functools
import hashlib
import json
import os
import pathlib
import subprocess
import sys
import tempfile

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(HERE))

import scenarios  # noqa: E402
from motion_cueing_interface import ENUMERATIONS  # noqa: E402

TABLE = ROOT / "tests" / "data" / "output_hashes.json"
FMUS = {
    "fmi2": pathlib.Path(os.environ.get("MOTION_CUEING_FMU", ROOT / "target" / "fmu" / "MotionCueing.fmu")),
    "fmi3": pathlib.Path(os.environ.get("MOTION_CUEING_FMU3", ROOT / "target" / "fmu" / "fmi3" / "MotionCueing.fmu")),
}
#: The communication step of every run (s); the library's CSVs are sampled at this period.
STEP = 0.01
STEPS_PER_SECOND = 100
#: Every algorithm, from the generated enumeration.
ALGORITHMS = list(ENUMERATIONS["Algorithm"])
LIBRARY = sorted(p.stem for p in (ROOT / "scenarios").glob("*.csv"))
#: The library scenario whose own CSV is mpc's preview file in the preview case.
PREVIEW_SCENARIO = "cityStop"
#: The sources of the FMU: --write refuses to record a commit they differ from.
SOURCES = ["src", "modeldesc", "modelDescription", "build.rs", "Cargo.toml", "Cargo.lock", "presets"]

#: The order of the output types in a row, and the type names of both standards.
TYPE_RANK = {"Real": 0, "Float64": 0, "Integer": 1, "Int32": 1, "Int64": 1, "Enumeration": 1, "Boolean": 2}


def cases(algorithm):
    """name -> (input table name -> array on the 10 ms grid, parameters by name) of one algorithm."""
    out = {name: (library_inputs(name), {}) for name in LIBRARY}
    step4 = step4_inputs()
    out["step4"] = (step4, {})
    out["step4+paper"] = (step4, dict(scenarios.PAPER))
    out["step4+fd301"] = (step4, {"fd301.enabled": True})
    out["composite+fd301"] = (library_inputs("composite"), {"fd301.enabled": True})
    if algorithm == "mpc":
        csv = ROOT / "scenarios" / f"{PREVIEW_SCENARIO}.csv"
        out[f"{PREVIEW_SCENARIO}+preview"] = (library_inputs(PREVIEW_SCENARIO), {"mpc.preview.file": str(csv)})
    return out


@functools.cache
def library_inputs(name):
    """A scenario CSV of the library: its columns, row k being the inputs at k·10 ms."""
    path = ROOT / "scenarios" / f"{name}.csv"
    header = path.read_text().split("\n", 1)[0].strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    time = data[:, header.index("time")]
    if not np.allclose(time, np.arange(len(time)) * STEP, rtol=0.0, atol=1e-9):
        raise ValueError(f"{path}: not sampled at {STEP} s from 0")
    return {column: data[:, j] for j, column in enumerate(header) if column != "time"}


@functools.cache
def step4_inputs():
    """The breakpoint table of scenario step4 (tools/scenarios.py) on the 10 ms grid: linear
    between breakpoints, a repeated time a step (the later value from that time on)."""
    points, stop = scenarios.SCENARIOS["step4"]
    n = round(stop * STEPS_PER_SECOND)
    x = np.empty(n + 1)
    for k in range(n + 1):
        t = k / STEPS_PER_SECOND
        i = max(j for j in range(len(points) - 1) if points[j][0] <= t)  # the last segment from before t
        (t0, x0), (t1, x1) = points[i], points[i + 1]
        x[k] = x1 if t1 == t0 else x0 + (x1 - x0) * (t - t0) / (t1 - t0)
    return {"vehicle.acceleration.x": x}


def default_outputs(model_description):
    """Every output of a model description: Real, Integer, Boolean, each in value-reference order."""
    outputs = [v for v in model_description.modelVariables if v.causality == "output"]
    return [v.name for v in sorted(outputs, key=lambda v: (TYPE_RANK[v.type], v.valueReference))]


class Fmu:
    """One packed FMU (fmi "fmi2" or "fmi3"), unpacked once into `workdir`."""

    def __init__(self, fmi, path, workdir):
        self.fmi = fmi
        self.md = read_model_description(str(path))
        self.unzipdir = extract(str(path), unzipdir=str(workdir))
        self.variables = {v.name: v for v in self.md.modelVariables}

    def slave(self, name):
        if self.fmi == "fmi2":
            s = FMU2Slave(guid=self.md.guid, unzipDirectory=self.unzipdir,
                          modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        else:
            s = FMU3Slave(guid=self.md.instantiationToken, unzipDirectory=self.unzipdir,
                          modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        s.instantiate()
        return s

    def set(self, s, name, value):
        v = self.variables[name]
        if v.type == "String":
            s.setString([v.valueReference], [str(value)])
        elif v.type == "Boolean":
            s.setBoolean([v.valueReference], [bool(value)])
        elif self.fmi == "fmi2":
            setter = s.setReal if v.type == "Real" else s.setInteger
            setter([v.valueReference], [value])
        elif v.type == "Enumeration":
            s.setInt64([v.valueReference], [int(value)])
        else:
            getattr(s, f"set{v.type}")([v.valueReference], [value])

    def _function(self, s, name, *argtypes):
        """The C function `name` of the FMU's binary with the given argument types (a fresh
        function object: fmpy's own, with its argument types, stay as they are)."""
        f = s.dll[name]
        f.argtypes = [ctypes.c_void_p, *argtypes]
        f.restype = ctypes.c_int
        return f

    def run(self, algorithm, inputs, params, outputs):
        """Every output of `outputs` after initialisation and after every 10 ms step: an array
        (steps + 1, len(outputs)) of float64, Booleans as 0.0 and 1.0.

        The step loop calls the FMU's C functions directly, each output type read straight into
        its own array, so that the Python around one step is a few microseconds."""
        fmi2 = self.fmi == "fmi2"
        names = list(inputs)
        columns = np.ascontiguousarray(np.column_stack([inputs[n] for n in names]), dtype=np.float64)
        steps = len(columns) - 1
        s = self.slave(algorithm)
        try:
            self.set(s, "algorithm", ENUMERATIONS["Algorithm"][algorithm])
            for name, value in params.items():
                self.set(s, name, value)
            if fmi2:
                s.setupExperiment(startTime=0.0)
                s.enterInitializationMode()
            else:
                s.enterInitializationMode(startTime=0.0)
            s.exitInitializationMode()
            # per output type: (C get function, value references, the array its values go to, columns)
            groups = {}
            for column, name in enumerate(outputs):
                v = self.variables.get(name)
                if v is None or v.causality != "output":
                    raise KeyError(f"{name!r} is not an output of the {self.fmi} FMU")
                groups.setdefault(v.type, []).append((column, v.valueReference))
            reads = []
            for kind, members in groups.items():
                function, dtype = GETTERS[self.fmi][kind]
                n = len(members)
                get = self._function(s, function, ctypes.c_void_p, ctypes.c_size_t, ctypes.c_void_p,
                                     *(() if fmi2 else (ctypes.c_size_t,)))
                vrs = (ctypes.c_uint32 * n)(*(r for _, r in members))
                values = np.zeros((steps + 1, n), dtype=dtype)
                reads.append((get, vrs, n, values, [c for c, _ in members]))
            set_real = self._function(s, "fmi2SetReal" if fmi2 else "fmi3SetFloat64", ctypes.c_void_p,
                                      ctypes.c_size_t, ctypes.c_void_p, *(() if fmi2 else (ctypes.c_size_t,)))
            input_vrs = (ctypes.c_uint32 * len(names))(*(self.variables[n].valueReference for n in names))
            c, m = s.component, len(names)
            if fmi2:
                do_step = self._function(s, "fmi2DoStep", ctypes.c_double, ctypes.c_double, ctypes.c_int)
                step_args = (1,)
            else:
                do_step = self._function(s, "fmi3DoStep", ctypes.c_double, ctypes.c_double, ctypes.c_bool,
                                         *[ctypes.c_void_p] * 4)
                flags = [ctypes.c_bool() for _ in range(3)]
                step_args = (True, *map(ctypes.byref, flags), ctypes.byref(ctypes.c_double()))
            # (function, its fixed arguments, address of row 0, bytes per row) of every call of a step
            calls = [(get, (vrs, n), values.ctypes.data, values.strides[0], () if fmi2 else (n,))
                     for get, vrs, n, values, _ in reads]

            def read(k):
                for get, head, base, stride, tail in calls:
                    if get(c, *head, base + k * stride, *tail) > 1:
                        raise RuntimeError(f"{get.__name__} failed at step {k}")

            read(0)
            base, stride = columns.ctypes.data, columns.strides[0]
            tail = () if fmi2 else (m,)
            for k in range(steps):
                if set_real(c, input_vrs, m, base + k * stride, *tail) > 1:
                    raise RuntimeError(f"setting the inputs failed at step {k}")
                if do_step(c, k * STEP, STEP, *step_args) > 1:
                    raise RuntimeError(f"doStep failed at t = {k * STEP:g} s")
                read(k + 1)
            s.terminate()
        finally:
            s.freeInstance()
        rows = np.empty((steps + 1, len(outputs)))
        for _, _, _, values, where in reads:
            rows[:, where] = values
        return rows


#: Per standard and output type: the FMI get function and the C value type as a numpy dtype.
GETTERS = {
    "fmi2": {"Real": ("fmi2GetReal", np.float64), "Integer": ("fmi2GetInteger", np.int32),
             "Enumeration": ("fmi2GetInteger", np.int32), "Boolean": ("fmi2GetBoolean", np.int32)},
    "fmi3": {"Float64": ("fmi3GetFloat64", np.float64), "Int32": ("fmi3GetInt32", np.int32),
             "Int64": ("fmi3GetInt64", np.int64), "Enumeration": ("fmi3GetInt64", np.int64),
             "Boolean": ("fmi3GetBoolean", np.bool_)},
}


def digest(rows):
    return hashlib.sha256(np.ascontiguousarray(rows, dtype="<f8").tobytes()).hexdigest()


def hashes(fmu, algorithm, outputs):
    """case -> SHA-256 of one algorithm's runs on every case."""
    return {case: digest(fmu.run(algorithm, inputs, params, outputs))
            for case, (inputs, params) in cases(algorithm).items()}


def read_table():
    return json.loads(TABLE.read_text())


def differences(expected, got):
    """The cases of one (version, algorithm) whose hash differs, is missing or is new."""
    return sorted(case for case in set(expected) | set(got) if expected.get(case) != got.get(case))


def git(*args):
    return subprocess.run(["git", *args], cwd=ROOT, capture_output=True, text=True, check=True).stdout.strip()


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--write", action="store_true",
                        help=f"regenerate {TABLE.relative_to(ROOT)} (only when a change of behaviour is intended)")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        fmus = {fmi: Fmu(fmi, path, pathlib.Path(tmp, fmi)) for fmi, path in FMUS.items()}
        if args.write:
            if subprocess.run(["git", "diff", "--quiet", "HEAD", "--", *SOURCES], cwd=ROOT).returncode != 0:
                sys.exit(f"uncommitted changes in {', '.join(SOURCES)}: the table must record the commit it was made at")
            outputs = default_outputs(fmus["fmi2"].md)
            if default_outputs(fmus["fmi3"].md) != outputs:
                sys.exit("the FMI 2.0 and FMI 3.0 descriptions have different outputs")
            table = {
                "commit": git("rev-parse", "HEAD"),
                "made by": "tools/output_hashes.py --write (see its docstring: do not regenerate to make a test pass)",
                "hash": "SHA-256 of the float64 (little-endian) rows of `outputs` after initialisation and "
                        "after every 10 ms communication step",
                "outputs": outputs,
                "hashes": {},
            }
        else:
            table = read_table()
            outputs = table["outputs"]
        failed = []
        for fmi, fmu in fmus.items():
            for algorithm in ALGORITHMS:
                got = hashes(fmu, algorithm, outputs)
                print(f"{fmi} {algorithm}: {len(got)} runs", flush=True)
                if args.write:
                    table["hashes"].setdefault(fmi, {})[algorithm] = got
                else:
                    failed += [(fmi, algorithm, c) for c in differences(table["hashes"][fmi].get(algorithm, {}), got)]
    if args.write:
        TABLE.parent.mkdir(parents=True, exist_ok=True)
        TABLE.write_text(json.dumps(table, indent=1) + "\n")
        print(f"wrote {TABLE.relative_to(ROOT)} at commit {table['commit']}")
    elif failed:
        sys.exit("differ from the table:\n" + "\n".join(f"  {f} {a} {c}" for f, a, c in failed))
    else:
        print("every run is bit-identical to the table")


if __name__ == "__main__":
    main()
