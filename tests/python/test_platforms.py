"""Every platform's binary, run where it can run here: linux64 natively, aarch64-linux under
qemu-user, win64 under Wine; the universal macOS dylib is checked but cannot run here.

Run by `cargo xtask test-platforms` (after `cargo xtask setup-cross`) against the FMU of
`cargo xtask fmu --all-platforms`. The part of the suite that runs on the foreign platforms is
the C host of tests/c/host.c, built with each platform's cross gcc: fmpy on those platforms
would need a foreign Python with numpy and lxml under the emulator (for Windows, a Windows
Python under Wine), minutes of set-up for the same calls the host makes directly. The host
drives every FMI function (`tour`), hashes every output of a 20 s run of each algorithm
(`hash`), and saves and restores the serialised FMU state (`save`, `resume`).
"""

import os
import pathlib
import re
import shutil
import struct
import subprocess
import zipfile

import pytest
from fmpy import extract, read_model_description
from motion_cueing_interface import ENUMERATIONS

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU = pathlib.Path(os.environ.get("MOTION_CUEING_FMU", ROOT / "target" / "fmu" / "MotionCueing.fmu"))
CROSS = ROOT / "target" / "cross"
HOST_C = ROOT / "tests" / "c" / "host.c"
BCRYPT_C = ROOT / "tests" / "c" / "bcryptprimitives.c"
ALGORITHMS = ENUMERATIONS["Algorithm"]  # name -> value, generated from modelDescription/
FMU3 = FMU.parent / "fmi3" / FMU.name
STEPS = 20_000  # 20 s at 1 ms
GLIBC_BASELINE = (2, 17)

if not FMU.exists() or "binaries/win64/MotionCueing.dll" not in zipfile.ZipFile(FMU).namelist():
    pytest.skip(f"{FMU} is not the every-platform FMU: run `cargo xtask test-platforms`", allow_module_level=True)

C_FLAGS = ["-std=c11", "-O2", "-Wall", "-Wextra", "-Werror", "-pedantic", "-ffp-contract=off"]


@pytest.fixture(scope="session")
def unzipped(tmp_path_factory):
    return pathlib.Path(extract(str(FMU), unzipdir=str(tmp_path_factory.mktemp("fmu-all"))))


@pytest.fixture(scope="session")
def host_args(unzipped):
    md = read_model_description(str(unzipped))
    ins = [v.valueReference for v in md.modelVariables if v.causality == "input"]
    outs = [v.valueReference for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    alg = next(v.valueReference for v in md.modelVariables if v.name == "algorithm")
    return [md.guid, ",".join(map(str, ins)), ",".join(map(str, outs)), str(alg)]


def wine_env():
    prefix = CROSS / "wine-prefix"
    prefix.mkdir(parents=True, exist_ok=True)
    return {**os.environ, "WINEPREFIX": str(prefix), "WINEDEBUG": "-all", "WINEDLLOVERRIDES": "mscoree,mshtml="}


def wine():
    for w in ("wine64", "/usr/lib/wine/wine64", "wine"):
        if shutil.which(w):
            return shutil.which(w)
    pytest.fail("wine64 not found: run `cargo xtask setup-cross`")


def windows_path(p):
    return "Z:" + str(p).replace("/", "\\")


class Platform:
    """One platform's host executable and library, and how to run them here."""

    def __init__(self, name, exe, lib, wrapper=(), env=None, path=str):
        self.name, self.exe, self.lib, self.wrapper, self.env, self.path = name, exe, lib, wrapper, env, path

    def run(self, host_args, *command, timeout=900):
        args = [*self.wrapper, str(self.exe), self.path(self.lib), *host_args,
                *[self.path(c) if isinstance(c, pathlib.Path) else str(c) for c in command]]
        p = subprocess.run(args, capture_output=True, text=True, timeout=timeout, env=self.env)
        assert p.returncode == 0, f"{self.name} host {command}: exit {p.returncode}\n{p.stdout[-2000:]}\n{p.stderr[-4000:]}"
        return dict(line.split(" ", 1) for line in p.stdout.splitlines() if " " in line)


def compile_host(cc, out, libs):
    if shutil.which(cc) is None:
        pytest.fail(f"{cc} not found: run `cargo xtask setup-cross`")
    subprocess.run([cc, *C_FLAGS, "-o", str(out), str(HOST_C), *libs], check=True)


@pytest.fixture(scope="session")
def platforms(unzipped, tmp_path_factory):
    d = tmp_path_factory.mktemp("hosts")
    out = {}
    compile_host("cc", d / "host-linux64", ["-ldl", "-lpthread", "-lm"])
    out["linux64"] = Platform("linux64", d / "host-linux64", unzipped / "binaries" / "linux64" / "MotionCueing.so")
    compile_host("aarch64-linux-gnu-gcc", d / "host-aarch64", ["-ldl", "-lpthread", "-lm"])
    aarch64_lib = CROSS / "binaries" / "aarch64-linux" / "MotionCueing.so"
    assert aarch64_lib.exists(), f"{aarch64_lib}: written by `cargo xtask fmu --all-platforms`"
    if shutil.which("qemu-aarch64") is None:
        pytest.fail("qemu-aarch64 not found: run `cargo xtask setup-cross`")
    out["aarch64-linux"] = Platform("aarch64-linux", d / "host-aarch64", aarch64_lib,
                                    wrapper=("qemu-aarch64", "-L", "/usr/aarch64-linux-gnu"))
    win = d / "win64"
    win.mkdir()
    compile_host("x86_64-w64-mingw32-gcc", win / "host.exe", [])
    # the stand-in beside the executable, found first by the loader (never in the FMU)
    subprocess.run(["x86_64-w64-mingw32-gcc", "-O2", "-Wall", "-Wextra", "-Werror", "-shared", "-o",
                    str(win / "bcryptprimitives.dll"), str(BCRYPT_C), "-ladvapi32"], check=True)
    out["win64"] = Platform("win64", win / "host.exe", unzipped / "binaries" / "win64" / "MotionCueing.dll",
                            wrapper=(wine(),), env=wine_env(), path=windows_path)
    return out


def test_the_fmu_carries_linux64_win64_and_a_universal_darwin64(unzipped):
    names = sorted(str(p.relative_to(unzipped)) for p in (unzipped / "binaries").rglob("*") if p.is_file())
    assert names == ["binaries/darwin64/MotionCueing.dylib", "binaries/linux64/MotionCueing.so",
                     "binaries/win64/MotionCueing.dll"], names
    data = (unzipped / "binaries" / "darwin64" / "MotionCueing.dylib").read_bytes()
    magic, n = struct.unpack(">II", data[:8])
    assert magic == 0xCAFEBABE and n == 2, "a universal (fat) Mach-O with two slices"
    cputypes = sorted(struct.unpack(">I", data[8 + 20 * i:12 + 20 * i])[0] for i in range(n))
    assert cputypes == [0x01000007, 0x0100000C], "x86_64 and arm64"
    assert (unzipped / "binaries" / "win64" / "MotionCueing.dll").read_bytes()[:2] == b"MZ"


def test_the_fmi3_fmu_carries_the_five_platforms_of_the_standard(tmp_path):
    """FMI 3.0 §2.5: one folder per <architecture>-<operating system>; the same libraries as
    the FMI 2.0 FMU (the macOS slices thin, each in its own folder)."""
    with zipfile.ZipFile(FMU3) as z:
        names = sorted(n for n in z.namelist() if n.startswith("binaries/") and not n.endswith("/"))
        assert names == ["binaries/aarch64-darwin/MotionCueing.dylib", "binaries/aarch64-linux/MotionCueing.so",
                         "binaries/x86_64-darwin/MotionCueing.dylib", "binaries/x86_64-linux/MotionCueing.so",
                         "binaries/x86_64-windows/MotionCueing.dll"], names
        assert z.read("binaries/x86_64-windows/MotionCueing.dll") == (
            zipfile.ZipFile(FMU).read("binaries/win64/MotionCueing.dll"))
        assert z.read("binaries/x86_64-linux/MotionCueing.so") == zipfile.ZipFile(FMU).read("binaries/linux64/MotionCueing.so")
        assert z.read("binaries/aarch64-linux/MotionCueing.so")[:4] == b"\x7fELF"


def test_no_binary_holds_an_absolute_build_path(unzipped):
    home = pathlib.Path(os.environ.get("HOME", "/root"))
    paths = {str(ROOT), os.environ.get("CARGO_HOME", str(home / ".cargo")), os.environ.get("RUSTUP_HOME", str(home / ".rustup"))}
    binaries = [p for p in (unzipped / "binaries").rglob("*") if p.is_file()]
    binaries += [p for p in (CROSS / "binaries").rglob("*") if p.is_file()]
    for b in binaries:
        data = b.read_bytes()
        for p in paths:
            assert p.encode() not in data, f"{b.name} contains {p}"


def test_the_archive_is_reproducible_in_its_dates():
    with zipfile.ZipFile(FMU) as z:
        dates = {i.date_time for i in z.infolist()}
    assert dates == {(1980, 1, 1, 0, 0, 0)}, dates


def test_the_fmu_names_the_licenses_of_the_rust_std_and_the_win64_runtime(unzipped):
    lic = unzipped / "documentation" / "licenses"
    assert "Apache" in (lic / "rust-std" / "COPYRIGHT-library.html").read_text()
    assert "mingw-w64" in (lic / "win64-runtime" / "mingw-w64.copyright").read_text().lower()
    assert "exception" in (lic / "win64-runtime" / "libgcc-winpthreads.copyright").read_text().lower()


def test_linux64_needs_only_glibc_2_17_symbols(unzipped):
    out = subprocess.run(["objdump", "-T", str(unzipped / "binaries" / "linux64" / "MotionCueing.so")],
                         capture_output=True, text=True, check=True).stdout
    versions = sorted({tuple(map(int, m)) for m in re.findall(r"GLIBC_(\d+)\.(\d+)", out)})
    assert versions and versions[-1] <= GLIBC_BASELINE, versions


@pytest.mark.parametrize("name", ["linux64", "aarch64-linux", "win64"])
def test_every_function_runs_on(platforms, host_args, name):
    v = platforms[name].run(host_args, "tour")
    assert v["tour_ok"] == "1"


@pytest.mark.parametrize("algorithm", ALGORITHMS)
def test_outputs_are_bit_identical_on_every_platform(platforms, host_args, algorithm):
    results = {name: p.run(host_args, "hash", STEPS, ALGORITHMS[algorithm]) for name, p in platforms.items()}
    last = [float(x) for x in results["linux64"]["last"].split()]
    assert any(x != 0.0 for x in last), "the run moves the platform"
    hashes = {name: r["hash"] for name, r in results.items()}
    assert len(set(hashes.values())) == 1, hashes
    lasts = {name: r["last"] for name, r in results.items()}
    assert len(set(lasts.values())) == 1, lasts


@pytest.mark.parametrize("saver", ["linux64", "win64", "aarch64-linux"])
def test_a_state_serialised_on_one_platform_restores_on_the_others(platforms, host_args, saver, tmp_path):
    state = tmp_path / "state.bin"
    n = STEPS // 4
    saved = platforms[saver].run(host_args, "save", n, ALGORITHMS["cnsBased"], state)
    assert int(saved["state_bytes"]) == state.stat().st_size > 1000
    for name, p in platforms.items():
        resumed = p.run(host_args, "resume", n, ALGORITHMS["cnsBased"], state)
        assert resumed["hash"] == saved["hash"], f"saved on {saver}, restored on {name}"
