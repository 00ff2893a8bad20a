"""Call-sequence fuzzing of the packed FMU (docs/fmi-conformance.md §6b C3).

A seeded random walk over all 34 functions through ctypes, with wild arguments: NULL wherever
the C signature has a pointer, NaN, infinite, huge and negative steps, wrong communication
points, unknown value references, out-of-range values, unknown categories and status kinds,
stale and invented FMU states, and serialised states that are truncated, extended, flipped
or flipped and then resealed with a valid checksum (so the payload checks are reached too).
Several instances live at once and are created and freed along the way.

Invariants: the host process never dies (each walk runs in a child process, whose exit code
is checked), every status is in 0..5, and a walk replays exactly from its seed (the digest
of every status, every value read and every logged message is the same in two runs).

CI runs a short budget. A long run is one command:

    MOTION_CUEING_FUZZ_CALLS=100000 MOTION_CUEING_FMU=$PWD/target/fmu/MotionCueing.fmu \\
        target/venv/bin/python -m pytest -q tests/python/test_fuzz.py

(`MOTION_CUEING_FUZZ_SEEDS=1,2,3` chooses the seeds.) The walk alone, for one seed:
`python tests/python/test_fuzz.py --so <unzipped>/binaries/linux64/MotionCueing.so
--md <unzipped>/modelDescription.xml --seed 7 --calls 100000`.
"""

import argparse
import ctypes
import hashlib
import json
import math
import os
import pathlib
import random
import struct
import subprocess
import sys
import zlib
from ctypes import byref, c_char_p, c_double, c_int, c_size_t, c_void_p

import pytest

HERE = pathlib.Path(__file__).resolve().parent

CALLS = int(os.environ.get("MOTION_CUEING_FUZZ_CALLS", "4000"))
SEEDS = [int(s) for s in os.environ.get("MOTION_CUEING_FUZZ_SEEDS", "1,2,3").split(",")]

NASTY_REALS = [math.nan, math.inf, -math.inf, 1e308, -1e308, 5e-324, -0.0, 0.0, 1e-300, 201.0, -1e6]
NASTY_INTS = [0, 1, 2, 3, 4, 5, -1, 7, 2**31 - 1, -(2**31)]


class Walk:
    """One seeded walk. Every choice comes from `self.rng`, never from an address."""

    def __init__(self, so, md, seed):
        from conftest import Logged  # noqa: F401 (imports fmpy's logger proxy)
        from test_robustness import Lib

        # fmpy's native logger proxy keeps the Python logger in one process-wide variable (the
        # last addLoggerProxy wins), so one logger serves every instance and lives as long as
        # the walk.
        self.log = Logged()
        self.lib = Lib(so)
        self.md = md
        self.rng = random.Random(seed)
        self.seed = seed
        self.digest = hashlib.sha256()
        self.histogram = {}
        self.last_status = None
        self.by_call = {}
        self.instances = []  # [component, time, [live state addresses], [freed addresses]]
        self.blobs = []
        self.calls = 0
        self.reals = [v for v in md.modelVariables if v.type == "Real"]
        self.inputs = [v for v in self.reals if v.causality == "input"]
        self.parameters = [v for v in self.reals if v.causality == "parameter" and v.min is not None
                           and v.max is not None]
        self.integers = [v for v in md.modelVariables if v.type in ("Integer", "Enumeration")]
        self.booleans = [v for v in md.modelVariables if v.type == "Boolean"]
        self.categories = [c.name for c in md.logCategories]

    # -- recording ------------------------------------------------------------------
    def record(self, name, status, *extra):
        self.calls += 1
        if status is not None and not (isinstance(status, int) and 0 <= status <= 5):
            raise SystemExit(f"seed {self.seed}, call {self.calls}: {name} returned status {status!r}")
        self.histogram[status] = self.histogram.get(status, 0) + 1
        self.last_status = status
        key = (name, status)
        self.by_call[key] = self.by_call.get(key, 0) + 1
        self.digest.update(repr((name, status, extra)).encode())

    def flush_logs(self):
        for m in self.log.messages:
            self.digest.update(repr(m).encode())
        self.log.messages.clear()

    # -- argument generators ----------------------------------------------------------
    def pick(self, seq):
        return seq[self.rng.randrange(len(seq))]

    def real_value(self, var):
        r = self.rng.random()
        if r < 0.15:
            return self.pick(NASTY_REALS)
        lo = float(var.min) if var.min is not None else -10.0
        hi = float(var.max) if var.max is not None else 10.0
        lo, hi = max(lo, -1e3), min(hi, 1e3)
        if var.name == "solver.maxStep":
            lo = max(lo, 2e-4)  # keeps a walk's steps cheap; 1e-5 is tried in tests
        return self.rng.uniform(lo, hi) if r < 0.9 else (float(var.start) if var.start else 0.0)

    def vrs(self, table, unknown_base):
        n = self.pick([0, 0, 1, 1, 1, 2, 3, 5])
        out = []
        for _ in range(n):
            if self.rng.random() < 0.1:
                out.append(self.pick([unknown_base, unknown_base + 1, 2**32 - 1, 2**31]))
            else:
                out.append(self.pick(table).valueReference if table else unknown_base)
        return out

    def array(self, ctype, values):
        """A C array of the values, or sometimes NULL (with its count left as it is)."""
        if self.rng.random() < 0.05:
            return None
        return (ctype * max(len(values), 1))(*values)

    def step_size(self):
        r = self.rng.random()
        if r < 0.9:
            return 10 ** self.rng.uniform(-6, -1.3)
        return self.pick([0.0, -1e-3, -1e300, math.nan, math.inf, -math.inf, 1e300, 1e9, 5e-324, 0.2])

    def instance(self):
        """A live instance, or None (the NULL component) now and then."""
        if not self.instances or self.rng.random() < 0.03:
            return None
        return self.pick(self.instances)

    # -- the walk -----------------------------------------------------------------------
    def run(self, calls):
        actions = [
            (8, self.restart), (6, self.instantiate), (2, self.free_instance), (1, self.inquiry), (3, self.set_debug_logging),
            (5, self.setup_experiment), (5, self.enter_init), (6, self.exit_init), (3, self.terminate),
            (3, self.reset), (8, self.get), (12, self.set), (4, self.get_state), (4, self.set_state),
            (3, self.free_state), (4, self.serialize), (5, self.deserialize), (2, self.not_offered),
            (30, self.do_step), (4, self.status),
        ]
        weights = [w for w, _ in actions]
        fns = [f for _, f in actions]
        while self.calls < calls:
            self.rng.choices(fns, weights)[0]()
            if self.last_status == 3 and self.rng.random() < 0.6:
                self.recover()
            if self.calls % 256 == 0:
                self.flush_logs()
        for inst in list(self.instances):
            self.lib.FreeInstance(inst[0])
        self.flush_logs()
        self.instances.clear()
        return self.digest.hexdigest()

    def recover(self):
        """What a careful master does after an error: back to a saved state, or start over."""
        inst = self.instance()
        if inst and inst[2] and self.rng.random() < 0.5:
            self.record("SetFMUstate", self.lib.SetFMUstate(inst[0], self.pick(inst[2])))
        else:
            self.restart(inst)

    def restart(self, inst=None):
        """Reset, SetupExperiment, EnterInitializationMode, a few Sets, ExitInitializationMode:
        the way back to stepComplete that a random walk would rarely find on its own."""
        inst = inst or self.instance()
        if inst is None:
            return self.instantiate()
        c = inst[0]
        self.record("Reset", self.lib.Reset(c))
        start = self.pick([0.0, 0.0, 2.5, -1.0])
        stop = self.pick([1, 1, 0])
        self.record("SetupExperiment", self.lib.SetupExperiment(c, 0, 0.0, start, stop, start + 50.0))
        inst[1] = start
        self.record("EnterInitializationMode", self.lib.EnterInitializationMode(c))
        for _ in range(self.rng.randrange(4)):
            self.set(inst, tame=True)
        self.record("ExitInitializationMode", self.lib.ExitInitializationMode(c))

    def instantiate(self):
        md, rng = self.md, self.rng
        good = rng.random() < 0.75
        name = b"fuzz" if good else self.pick([b"fuzz", b"", b"  ", None, b"%s%n", "ünïcode".encode()])
        guid = md.guid.encode() if good else self.pick([md.guid.encode(), None, b"{nope}", b""])
        kind = 1 if good else self.pick([1, 0, 7, -1])
        uri = self.pick([None, b"file:///tmp/x%20y/resources", b"http://h/r", b"file:/a b", b"%zz", b""])
        functions = byref(self.log.callbacks) if good or rng.random() < 0.8 else None
        c = self.lib.Instantiate(name, kind, guid, uri, functions, rng.randrange(2), rng.randrange(2))
        ok = bool(c)
        expect = name not in (None, b"", b"  ") and guid == md.guid.encode() and kind == 1 and functions
        if ok != bool(expect):
            raise SystemExit(f"seed {self.seed}, call {self.calls}: Instantiate gave {ok}, expected {bool(expect)}")
        self.record("Instantiate", None, ok)
        if ok:
            self.instances.append([c, 0.0, [], []])
            if len(self.instances) > 3:
                self.free_instance(self.instances[0])

    def free_instance(self, inst=None):
        inst = inst or self.instance()
        if inst is None:
            self.lib.FreeInstance(None)
        else:
            self.lib.FreeInstance(inst[0])
            self.instances.remove(inst)
        self.record("FreeInstance", None)

    def inquiry(self):
        ok = self.lib.GetTypesPlatform() == b"default" and self.lib.GetVersion() == b"2.0"
        if not ok:
            raise SystemExit("GetTypesPlatform/GetVersion")
        self.record("Inquiry", None)

    def c(self, inst):
        return inst[0] if inst else None

    def set_debug_logging(self):
        inst = self.instance()
        n = self.pick([0, 1, 2, 3])
        names = [self.pick(self.categories + ["nope", "", "logAll"]).encode() for _ in range(n)]
        arr = (c_char_p * max(n, 1))(*names) if self.rng.random() < 0.9 else None
        self.record("SetDebugLogging", self.lib.SetDebugLogging(self.c(inst), self.rng.randrange(3), n, arr))

    def setup_experiment(self):
        inst = self.instance()
        rng = self.rng
        start = self.pick([0.0, 0.0, 1.5, -2.0, math.nan, 1e300])
        stop = self.pick([start + 1.0, start + 100.0, start - 1.0, math.nan, math.inf])
        s = self.lib.SetupExperiment(self.c(inst), rng.randrange(2), self.pick([1e-6, -1.0, math.nan]), start,
                                     rng.randrange(2), stop)
        if s == 0 and inst:
            inst[1] = start
        self.record("SetupExperiment", s)

    def enter_init(self):
        inst = self.instance()
        self.record("EnterInitializationMode", self.lib.EnterInitializationMode(self.c(inst)))

    def exit_init(self):
        inst = self.instance()
        self.record("ExitInitializationMode", self.lib.ExitInitializationMode(self.c(inst)))

    def terminate(self):
        inst = self.instance()
        self.record("Terminate", self.lib.Terminate(self.c(inst)))

    def reset(self):
        inst = self.instance()
        s = self.lib.Reset(self.c(inst))
        if s == 0 and inst:
            inst[1] = 0.0
        self.record("Reset", s)

    def get(self):
        inst = self.instance()
        kind = self.pick(["Real", "Integer", "Boolean", "String"])
        table = {"Real": self.reals, "Integer": self.integers, "Boolean": self.booleans, "String": []}[kind]
        refs = self.vrs(table, len(table))
        ctype = {"Real": c_double, "String": c_char_p}.get(kind, c_int)
        out = (ctype * max(len(refs), 1))()
        vr_arr = self.array(ctypes.c_uint, refs)
        out_arr = out if self.rng.random() > 0.05 else None
        s = getattr(self.lib, "Get" + kind)(self.c(inst), vr_arr, len(refs), out_arr)
        values = []
        if s == 0 and kind == "Real":
            values = [struct.pack("<d", x) for x in out[: len(refs)]]
        elif s == 0 and kind != "String":
            values = list(out[: len(refs)])
        self.record("Get" + kind, s, values)

    def set(self, inst=None, tame=False):
        inst = inst or self.instance()
        if tame or self.rng.random() < 0.5:
            # known, settable variables with values in range: the walk goes on
            table = self.parameters if tame and self.rng.random() < 0.7 else self.inputs
            var = self.pick(table)
            lo, hi = float(var.min), float(var.max)
            x = self.rng.uniform(max(lo, -1e3), min(hi, 1e3))
            if var.name == "solver.maxStep":
                x = max(x, 2e-4)
            s = self.lib.SetReal(self.c(inst), (ctypes.c_uint * 1)(var.valueReference), 1, (c_double * 1)(x))
            return self.record("SetReal", s)
        kind = self.pick(["Real"] * 5 + ["Integer", "Boolean", "String"])
        if kind == "Real":
            refs = self.vrs(self.reals, len(self.reals))
            by_vr = {v.valueReference: v for v in self.reals}
            vals = [self.real_value(by_vr[r]) if r in by_vr else 0.0 for r in refs]
            arr = self.array(c_double, vals)
        elif kind == "Integer":
            refs = self.vrs(self.integers, len(self.integers))
            arr = self.array(c_int, [self.pick(NASTY_INTS) for _ in refs])
        elif kind == "Boolean":
            refs = self.vrs(self.booleans, len(self.booleans))
            arr = self.array(c_int, [self.pick([0, 1, 2, -1]) for _ in refs])
        else:
            refs = self.vrs([], 0)
            arr = self.array(c_char_p, [b"x" for _ in refs])
        s = getattr(self.lib, "Set" + kind)(self.c(inst), self.array(ctypes.c_uint, refs), len(refs), arr)
        self.record("Set" + kind, s)

    def state_arg(self, inst):
        """A live state of the instance, a freed one, an invented one, or NULL."""
        r = self.rng.random()
        if inst and inst[2] and r < 0.7:
            return self.pick(inst[2])
        if inst and inst[3] and r < 0.85:
            freed = self.pick(inst[3])
            return freed if freed not in inst[2] else freed + 1  # never live: always refused
        return self.pick([None, 1, 0xDEADBEEF0])

    def get_state(self):
        inst = self.instance()
        reuse = self.rng.random() < 0.3
        st = c_void_p(self.state_arg(inst) if reuse else None)
        prev = st.value
        ptr = byref(st) if self.rng.random() > 0.05 else None
        s = self.lib.GetFMUstate(self.c(inst), ptr)
        if s == 0 and inst and ptr is not None:
            if prev is None:
                inst[2].append(st.value)
            elif st.value != prev:
                raise SystemExit(f"seed {self.seed}: GetFMUstate did not reuse the state")
        self.record("GetFMUstate", s, reuse)

    def set_state(self):
        inst = self.instance()
        s = self.lib.SetFMUstate(self.c(inst), self.state_arg(inst))
        self.record("SetFMUstate", s)

    def free_state(self):
        inst = self.instance()
        value = self.state_arg(inst)
        st = c_void_p(value)
        ptr = byref(st) if self.rng.random() > 0.05 else None
        s = self.lib.FreeFMUstate(self.c(inst), ptr)
        if s == 0 and inst and value in inst[2]:
            inst[2].remove(value)
            inst[3].append(value)
            if st.value is not None:
                raise SystemExit(f"seed {self.seed}: FreeFMUstate did not write NULL")
        self.record("FreeFMUstate", s)

    def serialize(self):
        inst = self.instance()
        st = self.state_arg(inst)
        size = c_size_t(0)
        s = self.lib.SerializedFMUstateSize(self.c(inst), st, byref(size) if self.rng.random() > 0.05 else None)
        self.record("SerializedFMUstateSize", s, size.value)
        n = size.value + self.pick([0, 0, 0, -1, 7]) if s == 0 else self.pick([0, 16])
        n = max(n, 0)
        buf = ctypes.create_string_buffer(max(n, 1))
        s = self.lib.SerializeFMUstate(self.c(inst), st, buf if self.rng.random() > 0.05 else None, n)
        if s == 0 and size.value:
            self.blobs.append(buf.raw[: size.value])
            self.blobs = self.blobs[-8:]
        self.record("SerializeFMUstate", s)

    def corrupted(self):
        rng = self.rng
        if not self.blobs or rng.random() < 0.1:
            return bytes(rng.randrange(256) for _ in range(rng.randrange(0, 64)))
        b = bytearray(self.pick(self.blobs))
        how = rng.randrange(6)
        if how == 0:
            return bytes(b)  # intact
        if how == 1:
            return bytes(b[: rng.randrange(len(b))])
        if how == 2:
            return bytes(b) + bytes([rng.randrange(256)])
        b[rng.randrange(len(b))] ^= 1 << rng.randrange(8)
        if how >= 4:  # flipped, then resealed: the payload checks have to catch it
            if how == 5 and len(b) > 40:
                k = rng.randrange(28, len(b) - 4 - 8)
                b[k : k + 8] = struct.pack("<d", self.pick(NASTY_REALS))
            b[-4:] = zlib.crc32(bytes(b[:-4])).to_bytes(4, "little")
        return bytes(b)

    def deserialize(self):
        inst = self.instance()
        blob = self.corrupted()
        prev = self.state_arg(inst) if self.rng.random() < 0.3 else None  # reused if live
        st = c_void_p(prev)
        data = ctypes.create_string_buffer(blob, len(blob)) if blob and self.rng.random() > 0.03 else None
        ptr = byref(st) if self.rng.random() > 0.03 else None
        s = self.lib.DeSerializeFMUstate(self.c(inst), data, len(blob), ptr)
        if s == 0 and inst and ptr is not None:
            live = prev in inst[2]
            if live and st.value != prev:
                raise SystemExit(f"seed {self.seed}: DeSerializeFMUstate did not reuse the state")
            if not live:  # a new state (at a freed address, perhaps)
                if st.value in inst[2]:
                    raise SystemExit(f"seed {self.seed}: DeSerializeFMUstate returned a live state")
                inst[2].append(st.value)
        self.record("DeSerializeFMUstate", s)

    def not_offered(self):
        inst = self.instance()
        c = self.c(inst)
        refs = (ctypes.c_uint * 2)(11, 0)
        vals = (c_double * 2)()
        order = (c_int * 2)(1, 0)
        which = self.rng.randrange(4)
        if which == 0:
            s = self.lib.GetDirectionalDerivative(c, refs, 2, refs, 2, vals, vals)
        elif which == 1:
            s = self.lib.SetRealInputDerivatives(c, refs, 2, order, vals)
        elif which == 2:
            s = self.lib.GetRealOutputDerivatives(c, refs, 2, order, vals)
        else:
            s = self.lib.CancelStep(c)
        self.record("NotOffered", s, which)

    def do_step(self):
        inst = self.instance()
        r = self.rng.random()
        if inst and r < 0.85:  # ask the FMU where it is (it may have been set to a state)
            now = c_double()
            s = self.lib.GetRealStatus(inst[0], 2, byref(now))
            self.record("GetRealStatus", s)
            if s == 0:
                inst[1] = now.value
        t = inst[1] if inst else 0.0
        if r > 0.85:
            t = self.pick([t + 1e-3, t - 1.0, math.nan, math.inf, t + 1e-13])
        h = self.step_size()
        s = self.lib.DoStep(self.c(inst), t, h, self.rng.randrange(2))
        if s == 0 and inst:
            inst[1] = t + h
        self.record("DoStep", s)

    def status(self):
        inst = self.instance()
        c = self.c(inst)
        kind = self.pick([0, 1, 2, 3, 3, 2, -1, 4, 99])
        which = self.rng.randrange(5)
        null = self.rng.random() < 0.05
        val = [c_int(), c_double(), c_int(), c_int(), c_char_p()][which]
        f = [self.lib.GetStatus, self.lib.GetRealStatus, self.lib.GetIntegerStatus, self.lib.GetBooleanStatus,
             self.lib.GetStringStatus][which]
        s = f(c, kind, None if null else byref(val))
        seen = struct.pack("<d", val.value) if which == 1 and s == 0 else (val.value if which in (0, 2, 3) else None)
        self.record("Status", s, which, seen)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--so", required=True)
    ap.add_argument("--md", required=True)
    ap.add_argument("--seed", type=int, required=True)
    ap.add_argument("--calls", type=int, default=CALLS)
    a = ap.parse_args()
    sys.path.insert(0, str(HERE))
    from fmpy import read_model_description

    walk = Walk(a.so, read_model_description(a.md), a.seed)
    digest = walk.run(a.calls)
    if os.environ.get("MOTION_CUEING_FUZZ_VERBOSE"):
        for (name, status), n in sorted(walk.by_call.items(), key=str):
            print(f"{name:28} {status!s:5} {n}", file=sys.stderr)
    print(json.dumps({"seed": a.seed, "calls": walk.calls, "digest": digest,
                      "statuses": {str(k): v for k, v in sorted(walk.histogram.items(), key=str)}}))


def walk_in_child(unzipdir, seed, calls):
    so = pathlib.Path(unzipdir, "binaries", "linux64", "MotionCueing.so")
    md = pathlib.Path(unzipdir, "modelDescription.xml")
    p = subprocess.run([sys.executable, __file__, "--so", str(so), "--md", str(md), "--seed", str(seed),
                        "--calls", str(calls)], capture_output=True, text=True, timeout=3600,
                       env=dict(os.environ, PYTHONHASHSEED="0"))
    assert p.returncode == 0, f"seed {seed}: the host died or an invariant broke (exit {p.returncode})\n" \
                              f"{p.stdout[-2000:]}\n{p.stderr[-4000:]}"
    return json.loads(p.stdout.strip().splitlines()[-1])


@pytest.mark.parametrize("seed", SEEDS)
def test_c3_random_call_sequences_never_kill_the_host_and_replay_exactly(unzipdir, seed):
    first = walk_in_child(unzipdir, seed, CALLS)
    assert first["calls"] >= CALLS
    statuses = {k: v for k, v in first["statuses"].items() if k != "None"}
    assert set(statuses) <= {"0", "1", "2", "3", "4", "5"}
    # the walk reaches both sides of the checks
    assert statuses.get("0", 0) > CALLS / 10 and statuses.get("3", 0) > CALLS / 10, first
    second = walk_in_child(unzipdir, seed, CALLS)
    assert second["digest"] == first["digest"], "the same seed gave another sequence of results"


if __name__ == "__main__":
    main()
