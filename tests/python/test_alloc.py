"""The step allocates nothing: fmi2SetReal, fmi2DoStep and fmi2GetReal after initialisation make
no heap allocation, for every algorithm, with and without the FD301 port.

The C host tools/bench/host.c (compiled here with the system C compiler) loads the packed
MotionCueing.so with dlopen and defines malloc, calloc, realloc, free and the aligned allocators
itself, forwarding to glibc's __libc_* functions; the Rust allocator inside the library resolves
to them, so every allocation the library makes is counted. The controls below show that the
counter does see the library's allocations (fmi2Instantiate allocates the instance; with all log
categories on every call formats a message), so a broken counter cannot pass.
"""

import pathlib
import shutil
import subprocess

import pytest
from conftest import PLATFORM, ROOT, vr
from motion_cueing_interface import ENUMERATIONS

#: name -> value of every algorithm, from the interface module generated from modelDescription/
ALGORITHMS = ENUMERATIONS["Algorithm"]

HOST_C = ROOT / "tools" / "bench" / "host.c"
INPUTS = [
    "vehicle.acceleration.x", "vehicle.acceleration.y", "vehicle.acceleration.z",
    "vehicle.angularVelocity.x", "vehicle.angularVelocity.y", "vehicle.angularVelocity.z",
    "vehicle.attitude.roll", "vehicle.attitude.pitch",
]
OUTPUTS = PLATFORM + [f"platform.velocity.{a}" for a in ["surge", "sway", "heave", "roll", "pitch", "yaw"]]
STEPS = 3000


@pytest.fixture(scope="session")
def host(tmp_path_factory):
    cc = shutil.which("cc") or shutil.which("gcc")
    assert cc, "a C compiler (cc) is needed to build the allocation-counting host"
    exe = tmp_path_factory.mktemp("host") / "host"
    subprocess.run([cc, "-O2", "-std=gnu11", "-Wall", "-Wextra", "-Werror", "-rdynamic", "-o", str(exe),
                    str(HOST_C), "-ldl", "-lm"], check=True)
    return exe


@pytest.fixture(scope="session")
def run_host(host, unzipdir, model_description):
    md = model_description
    so = pathlib.Path(unzipdir, "binaries", "linux64", md.coSimulation.modelIdentifier + ".so")
    real = lambda names: ",".join(str(vr(md, n)) for n in names)  # noqa: E731
    common = [
        f"so={so}", f"guid={md.guid}", f"uri={pathlib.Path(unzipdir, 'resources').as_uri()}",
        f"in={real(INPUTS)}", f"out={real(OUTPUTS)}",
    ]

    def run(algorithm, fd301=False, logging=False, steps=STEPS):
        out = subprocess.run(
            [str(host), "mode=alloc", *common, f"alg={vr(md, 'algorithm')}:{algorithm}",
             f"fd={vr(md, 'fd301.enabled')}:{int(fd301)}", f"logging={int(logging)}", f"steps={steps}"],
            capture_output=True, text=True, timeout=120,
        )
        assert out.returncode == 0, out.stdout + out.stderr
        line = out.stdout.strip().splitlines()[-1]
        fields, _, msg = line.partition(" msg=")
        result = dict(f.split("=", 1) for f in fields.split())
        result["msg"] = msg
        return result

    return run


def algorithms(md):
    [algorithm] = [t for t in md.typeDefinitions if t.name == "Algorithm"]
    return [(int(item.value), item.name) for item in algorithm.items]


def test_every_declared_algorithm_is_covered(model_description):
    # the parametrisation below follows the generated enumeration: it must be the packed FMU's
    assert algorithms(model_description) == [(v, name) for name, v in ALGORITHMS.items()]


def test_the_counter_sees_the_librarys_allocations(run_host):
    quiet = run_host(1)
    assert quiet["available"] == "1", quiet
    # fmi2Instantiate boxes the instance and copies its name: Rust allocations inside the .so
    assert int(quiet["instantiate"]) > 0, quiet
    assert int(quiet["init"]) > 0, quiet
    # with every log category on, each call formats and sends a message: counted per call
    loud = run_host(1, logging=True, steps=100)
    for call in ["setreal", "dostep", "getreal"]:
        assert int(loud[call]) >= 100, (call, loud)
    assert int(loud["frees_step"]) > 0, loud


@pytest.mark.parametrize("fd301", [False, True], ids=["fd301-off", "fd301-on"])
@pytest.mark.parametrize("algorithm", list(ALGORITHMS.values()), ids=list(ALGORITHMS))
def test_the_step_allocates_nothing(run_host, algorithm, fd301):
    r = run_host(algorithm, fd301=fd301)
    if r["available"] != "1":
        # only a documented refusal of a not-yet-available algorithm may skip
        assert "not available in this version" in r["msg"], r
        pytest.skip(r["msg"])
    assert r["status"] == "0", r
    assert int(r["steps"]) == STEPS
    assert (r["setreal"], r["dostep"], r["getreal"], r["frees_step"]) == ("0", "0", "0", "0"), r
