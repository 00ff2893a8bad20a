//! Every platform: `cargo xtask setup-cross` installs the cross toolchains, `cargo xtask fmu
//! --all-platforms` builds the library for each target, checks every binary in its own format
//! (ELF, PE, Mach-O, read with the `object` crate) and packs them into the FMU.
//!
//! | target                    | FMI 2.0 folder | linker                                   |
//! |---------------------------|----------------|------------------------------------------|
//! | x86_64-unknown-linux-gnu  | linux64        | `zig cc -target x86_64-linux-gnu.2.17`   |
//! | aarch64-unknown-linux-gnu | (none)         | `zig cc -target aarch64-linux-gnu.2.17`  |
//! | x86_64-pc-windows-gnu     | win64          | `x86_64-w64-mingw32-gcc` (mingw-w64)     |
//! | x86_64-apple-darwin       | darwin64 (fat) | `ld64.lld`, minimum macOS 10.12          |
//! | aarch64-apple-darwin      | darwin64 (fat) | `ld64.lld`, minimum macOS 11.0           |
//!
//! The Rust standard library of each target comes from `rustup target add`; zig (the `ziglang`
//! wheel of PyPI, pinned in `tests/python/requirements-cross.txt`) links against glibc 2.17
//! symbol stubs; its macOS SDK stub (`libSystem.tbd`), flattened into one document, is what
//! `ld64.lld` links the macOS slices against; `llvm-lipo` joins the two
//! macOS slices into the one universal `darwin64` dylib. Builds are reproducible: fixed zip
//! dates, `SOURCE_DATE_EPOCH`, and `--remap-path-prefix` for the checkout, `CARGO_HOME` and the
//! toolchain, checked by searching every binary for those paths.

use crate::{cargo, root, run};
use motion_cueing::variables as vars;
use object::read::elf::{Dyn as _, ElfFile64};
use object::read::macho::{FatArch as _, MachOFatFile32, MachOFile64};
use object::{Endianness, Object, ObjectSymbol as _};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The pinned Python packages of the cross toolchain (zig), installed into `target/venv`.
pub const CROSS_REQUIREMENTS: &str = "tests/python/requirements-cross.txt";

/// The Debian packages of the cross toolchains and of the emulators the tests run binaries in.
pub const APT_PACKAGES: &[&str] = &[
    "gcc-mingw-w64-x86-64-posix",
    "gcc-aarch64-linux-gnu",
    "libc6-dev-arm64-cross",
    "qemu-user",
    "wine64",
    "llvm",
    "lld",
];

/// How a target is linked.
#[derive(Clone, Copy, Debug)]
pub enum Linker {
    /// `zig cc -target <zig target>` (glibc 2.17 stubs, the macOS SDK stub).
    Zig(&'static str),
    /// A cross gcc from Debian.
    Gcc(&'static str),
    /// LLVM's `ld64.lld` (Debian's lld) called by rustc directly, against the flattened SDK
    /// stub of [`macos_sdk_stub`]. (zig's own Mach-O linker ignores `-exported_symbols_list`,
    /// so its dylibs export every Rust symbol.)
    Ld64Lld,
}

/// One target the FMU carries a binary for.
#[derive(Clone, Copy, Debug)]
pub struct Platform {
    pub triple: &'static str,
    /// Folder under `binaries/` in the FMI 2.0 FMU (darwin64 is the universal dylib of both
    /// macOS targets, so the macOS slices have none of their own).
    pub fmi2: Option<&'static str>,
    /// Folder under `binaries/` in the FMI 3.0 FMU.
    pub fmi3: &'static str,
    pub linker: Linker,
    /// The oldest macOS a slice supports (rustc's default for the target; checked in the
    /// binary's LC_BUILD_VERSION).
    pub macos_min: Option<&'static str>,
}

pub const PLATFORMS: &[Platform] = &[
    Platform {
        triple: "x86_64-unknown-linux-gnu",
        fmi2: Some("linux64"),
        fmi3: "x86_64-linux",
        linker: Linker::Zig("x86_64-linux-gnu.2.17"),
        macos_min: None,
    },
    Platform {
        triple: "aarch64-unknown-linux-gnu",
        fmi2: None,
        fmi3: "aarch64-linux",
        linker: Linker::Zig("aarch64-linux-gnu.2.17"),
        macos_min: None,
    },
    Platform {
        triple: "x86_64-pc-windows-gnu",
        fmi2: Some("win64"),
        fmi3: "x86_64-windows",
        linker: Linker::Gcc("x86_64-w64-mingw32-gcc"),
        macos_min: None,
    },
    Platform {
        triple: "x86_64-apple-darwin",
        fmi2: None,
        fmi3: "x86_64-darwin",
        linker: Linker::Ld64Lld,
        macos_min: Some("10.12"),
    },
    Platform {
        triple: "aarch64-apple-darwin",
        fmi2: None,
        fmi3: "aarch64-darwin",
        linker: Linker::Ld64Lld,
        macos_min: Some("11.0"),
    },
];

/// The highest glibc symbol version the Linux binaries may need.
pub const GLIBC_BASELINE: (u32, u32) = (2, 17);

impl Platform {
    pub fn is_windows(&self) -> bool {
        self.triple.contains("windows")
    }
    pub fn is_macos(&self) -> bool {
        self.triple.contains("apple")
    }
    /// The library's file name in the FMU (`MotionCueing.so|.dll|.dylib`).
    pub fn fmu_file_name(&self) -> String {
        let ext = if self.is_windows() {
            "dll"
        } else if self.is_macos() {
            "dylib"
        } else {
            "so"
        };
        format!("{}.{ext}", vars::MODEL_IDENTIFIER)
    }
    /// The library cargo writes for this target.
    pub fn cargo_output(&self) -> PathBuf {
        let name = if self.is_windows() {
            "motion_cueing.dll".to_string()
        } else if self.is_macos() {
            "libmotion_cueing.dylib".to_string()
        } else {
            "libmotion_cueing.so".to_string()
        };
        root()
            .join("target")
            .join(self.triple)
            .join("release")
            .join(name)
    }
    fn env_key(&self) -> String {
        self.triple.to_ascii_uppercase().replace('-', "_")
    }
}

fn cross_dir() -> PathBuf {
    root().join("target/cross")
}

/// The Python of `target/venv`, where `ziglang` lives.
fn venv_python() -> PathBuf {
    root().join("target/venv/bin/python")
}

fn have(program: &str) -> bool {
    Command::new("sh")
        .args(["-c", &format!("command -v {program} >/dev/null 2>&1")])
        .status()
        .is_ok_and(|s| s.success())
}

/// The first of `llvm-lipo`, `llvm-lipo-19` … `llvm-lipo-14` on the PATH.
fn lipo() -> Option<String> {
    std::iter::once("llvm-lipo".to_string())
        .chain((14..=19).rev().map(|v| format!("llvm-lipo-{v}")))
        .find(|p| have(p))
}

/// Debian's `ld64.lld` (`ld64.lld`, `ld64.lld-19` … `ld64.lld-14`).
fn ld64_lld() -> Option<String> {
    std::iter::once("ld64.lld".to_string())
        .chain((14..=19).rev().map(|v| format!("ld64.lld-{v}")))
        .find(|p| have(p))
}

/// Writes `target/cross/macos-sdk/libSystem.tbd`: the exports of every document of zig's
/// `libSystem.tbd` (libSystem re-exports libsystem_c, libsystem_m, libunwind, …, each a
/// document of its own, which lld 14 does not follow) as one document for x86_64 and arm64
/// macOS, install name `/usr/lib/libSystem.B.dylib`, also as `libc.tbd` and `libm.tbd`.
/// Returns its folder.
pub fn macos_sdk_stub() -> Result<PathBuf, String> {
    let zig_lib = Command::new(venv_python())
        .args([
            "-c",
            "import ziglang, os; print(os.path.dirname(ziglang.__file__))",
        ])
        .output()
        .map_err(|e| e.to_string())?;
    let source = PathBuf::from(text(&zig_lib.stdout).trim()).join("lib/libc/darwin/libSystem.tbd");
    let tbd = std::fs::read_to_string(&source).map_err(|e| {
        format!(
            "{}: {e} (cargo xtask setup-cross installs zig)",
            source.display()
        )
    })?;
    let mut lists: [(&str, std::collections::BTreeSet<String>); 3] = [
        ("symbols", Default::default()),
        ("weak-symbols", Default::default()),
        ("thread-local-symbols", Default::default()),
    ];
    let mut current: Option<usize> = None;
    for line in tbd.lines() {
        let mut rest = line.trim();
        if current.is_none() {
            let key = rest
                .split(':')
                .next()
                .unwrap_or("")
                .trim_start_matches("- ")
                .trim();
            match lists.iter().position(|(k, _)| *k == key) {
                Some(i) if rest.contains('[') => {
                    current = Some(i);
                    rest = &rest[rest.find('[').unwrap() + 1..];
                }
                _ => continue,
            }
        }
        let i = current.unwrap();
        let end = rest.find(']');
        for tok in rest[..end.unwrap_or(rest.len())].split(',') {
            let t = tok.trim().trim_matches('\'');
            if !t.is_empty() {
                lists[i].1.insert(t.to_string());
            }
        }
        if end.is_some() {
            current = None;
        }
    }
    if lists[0].1.len() < 1000 || !lists[0].1.contains("_memcpy") {
        return Err(format!(
            "{}: not the libSystem stub expected (no _memcpy)",
            source.display()
        ));
    }
    let quote = |s: &String| format!("'{s}'");
    let mut out = String::from(
        "--- !tapi-tbd\n# written by cargo xtask (tools/src/cross.rs) from zig's libSystem.tbd, flattened\ntbd-version: 4\ntargets: [ x86_64-macos, arm64-macos ]\ninstall-name: '/usr/lib/libSystem.B.dylib'\ncurrent-version: 1351\nexports:\n  - targets: [ x86_64-macos, arm64-macos ]\n",
    );
    for (key, set) in &lists {
        if !set.is_empty() {
            out.push_str(&format!(
                "    {key}: [ {} ]\n",
                set.iter().map(quote).collect::<Vec<_>>().join(", ")
            ));
        }
    }
    out.push_str("...\n");
    let dir = cross_dir().join("macos-sdk");
    std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    // libc and libm are libSystem on macOS (symlinks in the SDK): rustc links -lc -lm.
    for name in ["libSystem.tbd", "libc.tbd", "libm.tbd"] {
        let path = dir.join(name);
        if std::fs::read_to_string(&path).ok().as_deref() != Some(out.as_str()) {
            std::fs::write(&path, &out).map_err(|e| e.to_string())?;
        }
    }
    Ok(dir)
}

fn installed_targets() -> Vec<String> {
    Command::new("rustup")
        .args(["target", "list", "--installed"])
        .output()
        .map(|o| {
            String::from_utf8_lossy(&o.stdout)
                .lines()
                .map(|l| l.trim().to_string())
                .collect()
        })
        .unwrap_or_default()
}

fn zig_available() -> bool {
    Command::new(venv_python())
        .args(["-m", "ziglang", "version"])
        .output()
        .is_ok_and(|o| o.status.success())
}

/// What is missing to build every platform, each with what installs it; empty if nothing.
pub fn missing_prerequisites() -> Vec<String> {
    let mut missing = Vec::new();
    let targets = installed_targets();
    for p in PLATFORMS {
        if !targets.iter().any(|t| t == p.triple) {
            missing.push(format!(
                "the Rust standard library for {} (rustup target add {})",
                p.triple, p.triple
            ));
        }
        if let Linker::Gcc(gcc) = p.linker
            && !have(gcc)
        {
            missing.push(format!(
                "the linker {gcc} (apt-get install gcc-mingw-w64-x86-64-posix)"
            ));
        }
    }
    if !zig_available() {
        missing.push(format!(
            "zig in target/venv (target/venv/bin/python -m pip install -r {CROSS_REQUIREMENTS})"
        ));
    }
    if ld64_lld().is_none() {
        missing.push("ld64.lld, the macOS linker (apt-get install lld)".into());
    }
    if lipo().is_none() {
        missing.push("llvm-lipo, for the universal macOS dylib (apt-get install llvm)".into());
    }
    missing
}

/// `cargo xtask setup-cross`: everything `fmu --all-platforms` and `test --all-platforms`
/// need, in one command: the Debian packages (as root, with apt-get), the Rust standard
/// libraries of the targets (rustup) and zig (pip, into target/venv).
pub fn setup() -> Result<(), String> {
    let is_root = Command::new("id")
        .arg("-u")
        .output()
        .is_ok_and(|o| String::from_utf8_lossy(&o.stdout).trim() == "0");
    let apt = |args: &[&str]| {
        let mut c = Command::new("apt-get");
        c.args(args).env("DEBIAN_FRONTEND", "noninteractive");
        if !is_root {
            c = {
                let mut s = Command::new("sudo");
                s.arg("-E").arg("apt-get").args(args);
                s
            };
        }
        run(&mut c)
    };
    let needed: Vec<&str> = APT_PACKAGES
        .iter()
        .copied()
        .filter(|p| {
            !Command::new("dpkg-query")
                .args(["-W", "-f=${Status}", p])
                .output()
                .is_ok_and(|o| String::from_utf8_lossy(&o.stdout).contains("install ok installed"))
        })
        .collect();
    if !needed.is_empty() {
        apt(&["update", "-q"])?;
        let mut args = vec!["install", "-y", "-q", "--no-install-recommends"];
        args.extend(&needed);
        apt(&args)?;
    }
    let mut rustup = Command::new("rustup");
    rustup.args(["target", "add"]);
    rustup.args(PLATFORMS.iter().map(|p| p.triple));
    run(&mut rustup)?;
    crate::venv()?;
    run(Command::new(venv_python()).args([
        "-m",
        "pip",
        "install",
        "--progress-bar",
        "off",
        "--disable-pip-version-check",
        "-r",
        CROSS_REQUIREMENTS,
    ]))?;
    let missing = missing_prerequisites();
    if missing.is_empty() {
        eprintln!("xtask: setup-cross: every cross prerequisite is installed");
        Ok(())
    } else {
        Err(format!(
            "setup-cross: still missing: {}",
            missing.join("; ")
        ))
    }
}

/// The paths that must not appear in a binary, each with the name it is remapped to.
fn remapped_paths() -> Vec<(PathBuf, &'static str)> {
    let mut v = vec![(root(), "/motion_cueing")];
    let home = std::env::var("HOME").map(PathBuf::from).unwrap_or_default();
    let cargo_home = std::env::var("CARGO_HOME")
        .map(PathBuf::from)
        .unwrap_or_else(|_| home.join(".cargo"));
    v.push((cargo_home, "/cargo"));
    let rustup_home = std::env::var("RUSTUP_HOME")
        .map(PathBuf::from)
        .unwrap_or_else(|_| home.join(".rustup"));
    v.push((rustup_home, "/rustup"));
    v
}

/// `--remap-path-prefix` for the checkout, CARGO_HOME and the toolchain, as rustc flags.
pub fn remap_flags() -> Vec<String> {
    remapped_paths()
        .into_iter()
        .map(|(p, to)| format!("--remap-path-prefix={}={to}", p.display()))
        .collect()
}

/// The zig wrapper used as `linker` of a target (cargo wants one program).
fn zig_wrapper(zig_target: &str) -> Result<PathBuf, String> {
    let dir = cross_dir().join("bin");
    std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    let path = dir.join(format!("zig-cc-{zig_target}"));
    let script = format!(
        "#!/bin/sh\n# written by cargo xtask (tools/src/cross.rs): zig as the linker for {zig_target}\nexec '{}' -m ziglang cc -target {zig_target} \"$@\"\n",
        venv_python().display()
    );
    if std::fs::read_to_string(&path).ok().as_deref() != Some(script.as_str()) {
        std::fs::write(&path, script).map_err(|e| e.to_string())?;
        use std::os::unix::fs::PermissionsExt;
        std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o755))
            .map_err(|e| e.to_string())?;
    }
    Ok(path)
}

/// Sets the linker, rustflags and environment of `p` on a cargo command.
pub fn configure(cmd: &mut Command, p: &Platform) -> Result<(), String> {
    let key = p.env_key();
    let mut flags = remap_flags();
    let linker = match p.linker {
        Linker::Zig(t) => zig_wrapper(t)?,
        Linker::Gcc(g) => PathBuf::from(g),
        Linker::Ld64Lld => {
            let sdk = macos_sdk_stub()?;
            flags.push("-Clinker-flavor=ld64.lld".into());
            flags.push(format!("-Clink-arg=-L{}", sdk.display()));
            flags.push("-Clink-arg=-install_name".into());
            flags.push(format!("-Clink-arg=@rpath/{}", p.fmu_file_name()));
            PathBuf::from(ld64_lld().ok_or("ld64.lld not found (apt-get install lld)")?)
        }
    };
    if flags.iter().any(|f| f.contains(' ')) {
        return Err(format!(
            "a path of the build contains a space, which CARGO_TARGET_{key}_RUSTFLAGS cannot carry: {flags:?}"
        ));
    }
    cmd.env(format!("CARGO_TARGET_{key}_LINKER"), linker)
        .env(format!("CARGO_TARGET_{key}_RUSTFLAGS"), flags.join(" "))
        .env("ZIG_GLOBAL_CACHE_DIR", cross_dir().join("zig-cache"));
    if p.is_macos() {
        // rustc's defaults are the minimum versions of PLATFORMS (10.12, 11.0); one cargo
        // invocation builds both slices, so no one value may be set for both.
        cmd.env_remove("MACOSX_DEPLOYMENT_TARGET");
    }
    Ok(())
}

/// The commit time of HEAD (for reproducible dates), or None outside git: the
/// `SOURCE_DATE_EPOCH` of every release build, these and the native one of `fmu`.
pub(crate) fn source_date_epoch() -> Option<String> {
    if let Ok(s) = std::env::var("SOURCE_DATE_EPOCH") {
        return Some(s);
    }
    let out = Command::new("git")
        .args(["log", "-1", "--format=%ct"])
        .current_dir(root())
        .output()
        .ok()?;
    let s = String::from_utf8(out.stdout).ok()?.trim().to_string();
    (!s.is_empty()).then_some(s)
}

/// Builds the release library of every platform (one cargo invocation, so cargo schedules
/// the targets on the cores) and returns each platform's library bytes.
pub fn build_all() -> Result<Vec<(Platform, Vec<u8>)>, String> {
    let missing = missing_prerequisites();
    if !missing.is_empty() {
        return Err(format!(
            "--all-platforms needs what `cargo xtask setup-cross` installs; missing:\n  - {}",
            missing.join("\n  - ")
        ));
    }
    let mut cmd = cargo();
    cmd.args(["build", "--release", "--package", "motion_cueing", "--lib"]);
    for p in PLATFORMS {
        cmd.args(["--target", p.triple]);
        configure(&mut cmd, p)?;
    }
    if let Some(epoch) = source_date_epoch() {
        cmd.env("SOURCE_DATE_EPOCH", epoch);
    }
    run(&mut cmd)?;
    PLATFORMS
        .iter()
        .map(|p| {
            let path = p.cargo_output();
            std::fs::read(&path)
                .map(|b| (*p, b))
                .map_err(|e| format!("{}: {e}", path.display()))
        })
        .collect()
}

/// Copies every platform's library to `target/cross/binaries/<FMI 3.0 folder>/` (the FMI 2.0
/// FMU has no folder for aarch64-linux; the platform tests run it from there under qemu).
pub fn keep_binaries(built: &[(Platform, Vec<u8>)]) -> Result<(), String> {
    for (p, data) in built {
        let dir = cross_dir().join("binaries").join(p.fmi3);
        std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
        std::fs::write(dir.join(p.fmu_file_name()), data).map_err(|e| e.to_string())?;
    }
    Ok(())
}

/// The universal macOS dylib of the two slices (`llvm-lipo -create`).
pub fn universal_dylib(slices: &[&Path]) -> Result<Vec<u8>, String> {
    let lipo = lipo().ok_or("llvm-lipo not found (apt-get install llvm)")?;
    let out = cross_dir().join(format!("{}.dylib", vars::MODEL_IDENTIFIER));
    std::fs::create_dir_all(cross_dir()).map_err(|e| e.to_string())?;
    let mut cmd = Command::new(lipo);
    cmd.arg("-create").args(slices).arg("-output").arg(&out);
    run(&mut cmd)?;
    std::fs::read(&out).map_err(|e| e.to_string())
}

/// What a binary says about itself, read in its own format.
#[derive(Debug, Default)]
pub struct BinaryInfo {
    pub format: String,
    pub arch: String,
    /// Defined exported symbols (Mach-O's leading underscore removed), sorted.
    pub exports: Vec<String>,
    /// Libraries it loads: ELF DT_NEEDED, PE import DLLs, Mach-O LC_LOAD_DYLIB.
    pub libraries: Vec<String>,
    /// ELF: the highest GLIBC_x.y symbol version needed.
    pub glibc: Option<(u32, u32)>,
    /// Mach-O: LC_ID_DYLIB.
    pub install_name: Option<String>,
    /// Mach-O: the minimum OS (LC_BUILD_VERSION or LC_VERSION_MIN_MACOSX), "x.y.z".
    pub min_os: Option<String>,
    /// Mach-O: LC_RPATH entries; ELF: RPATH/RUNPATH.
    pub rpaths: Vec<String>,
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

fn nibbles(v: u32) -> String {
    format!("{}.{}.{}", v >> 16, (v >> 8) & 0xff, v & 0xff)
}

/// Reads one thin binary (ELF, PE or Mach-O).
pub fn inspect(data: &[u8]) -> Result<BinaryInfo, String> {
    let file = object::File::parse(data).map_err(|e| format!("not a binary object: {e}"))?;
    let mut info = BinaryInfo {
        format: format!("{:?}", file.format()),
        arch: format!("{:?}", file.architecture()),
        ..Default::default()
    };
    let macho = matches!(file.format(), object::BinaryFormat::MachO);
    info.exports = file
        .exports()
        .map_err(|e| e.to_string())?
        .iter()
        .map(|e| {
            let n = text(e.name());
            match (macho, n.strip_prefix('_')) {
                (true, Some(s)) => s.to_string(),
                _ => n,
            }
        })
        .collect();
    info.exports.sort();
    info.exports.dedup();
    match file.format() {
        object::BinaryFormat::Elf => {
            let elf = ElfFile64::<Endianness>::parse(data).map_err(|e| e.to_string())?;
            let endian = elf.endian();
            let sections = elf.elf_section_table();
            if let Some((dyns, link)) = sections.dynamic(endian, data).map_err(|e| e.to_string())? {
                let strings = sections
                    .strings(endian, data, link)
                    .map_err(|e| e.to_string())?;
                for d in dyns {
                    let tag = d.tag32(endian);
                    if tag == Some(object::elf::DT_NEEDED) {
                        info.libraries
                            .push(text(d.string(endian, strings).map_err(|e| e.to_string())?));
                    } else if matches!(tag, Some(object::elf::DT_RPATH | object::elf::DT_RUNPATH)) {
                        info.rpaths
                            .push(text(d.string(endian, strings).map_err(|e| e.to_string())?));
                    }
                }
            }
            // The version names of the dynamic symbols, GLIBC_x.y among them.
            if let Some(versions) = sections.versions(endian, data).map_err(|e| e.to_string())? {
                for (i, _) in elf.elf_dynamic_symbol_table().enumerate() {
                    let vi = versions.version_index(endian, i);
                    if let Ok(Some(v)) = versions.version(vi)
                        && let Some(rest) = text(v.name()).strip_prefix("GLIBC_")
                    {
                        let mut it = rest.split('.').map(|x| x.parse::<u32>().unwrap_or(0));
                        let ver = (it.next().unwrap_or(0), it.next().unwrap_or(0));
                        info.glibc = info.glibc.max(Some(ver));
                    }
                }
            }
        }
        object::BinaryFormat::Pe => {
            let mut libs: Vec<String> = file
                .imports()
                .map_err(|e| e.to_string())?
                .iter()
                .map(|i| text(i.library()))
                .collect();
            libs.sort();
            libs.dedup();
            info.libraries = libs;
        }
        object::BinaryFormat::MachO => {
            let m = MachOFile64::<Endianness>::parse(data).map_err(|e| e.to_string())?;
            let endian = m.endian();
            let mut cmds = m.macho_load_commands().map_err(|e| e.to_string())?;
            use object::read::macho::LoadCommandVariant as V;
            while let Some(c) = cmds.next().map_err(|e| e.to_string())? {
                match c.variant().map_err(|e| e.to_string())? {
                    V::Dylib(d) => info.libraries.push(text(
                        c.string(endian, d.dylib.name).map_err(|e| e.to_string())?,
                    )),
                    V::IdDylib(d) => {
                        info.install_name = Some(text(
                            c.string(endian, d.dylib.name).map_err(|e| e.to_string())?,
                        ))
                    }
                    V::Rpath(r) => info
                        .rpaths
                        .push(text(c.string(endian, r.path).map_err(|e| e.to_string())?)),
                    V::BuildVersion(b) => info.min_os = Some(nibbles(b.minos.get(endian))),
                    V::VersionMin(v) => info.min_os = Some(nibbles(v.version.get(endian))),
                    _ => {}
                }
            }
        }
        other => return Err(format!("unexpected binary format {other:?}")),
    }
    // Keep the symbol trait import used on every format.
    let _ = file.symbols().next().map(|s| s.index());
    Ok(info)
}

/// The thin slices of a universal Mach-O (`None` if `data` is not one).
pub fn fat_slices(data: &[u8]) -> Option<Vec<&[u8]>> {
    let fat = MachOFatFile32::parse(data).ok()?;
    fat.arches()
        .iter()
        .map(|a| a.data(data).ok())
        .collect::<Option<Vec<_>>>()
}

/// Whether `lib` (as a binary names it) is part of the operating system.
fn is_system_library(format: &str, lib: &str) -> bool {
    let l = lib.to_ascii_lowercase();
    match format {
        "Elf" => matches!(
            l.as_str(),
            "libc.so.6"
                | "libm.so.6"
                | "libgcc_s.so.1"
                | "libpthread.so.0"
                | "libdl.so.2"
                | "librt.so.1"
                | "ld-linux-x86-64.so.2"
                | "ld-linux-aarch64.so.1"
        ),
        "Pe" => {
            l.starts_with("api-ms-win-")
                || matches!(
                    l.as_str(),
                    "kernel32.dll"
                        | "ntdll.dll"
                        | "advapi32.dll"
                        | "bcryptprimitives.dll"
                        | "userenv.dll"
                        | "ws2_32.dll"
                        | "msvcrt.dll"
                        | "ucrtbase.dll"
                )
        }
        "MachO" => l.starts_with("/usr/lib/") || l.starts_with("/system/library/"),
        _ => false,
    }
}

/// Checks one thin binary: exactly `exports`, the GUID inside, system libraries only, no
/// absolute build path, and per format the glibc baseline or the macOS install name.
/// Returns a one-line summary.
pub fn check_binary(
    what: &str,
    data: &[u8],
    exports: &[&str],
    guid: &str,
    expected_min_os: Option<&str>,
) -> Result<String, String> {
    let info = inspect(data).map_err(|e| format!("{what}: {e}"))?;
    let want: Vec<String> = exports.iter().map(|s| s.to_string()).collect();
    if info.exports != want {
        let extra: Vec<_> = info.exports.iter().filter(|s| !want.contains(s)).collect();
        let missing: Vec<_> = want.iter().filter(|s| !info.exports.contains(s)).collect();
        return Err(format!(
            "{what}: exported symbols differ from the {} expected: extra {extra:?}, missing {missing:?}",
            want.len()
        ));
    }
    if !contains(data, guid.as_bytes()) {
        return Err(format!(
            "{what}: does not contain the GUID {guid} of its modelDescription.xml"
        ));
    }
    let foreign: Vec<_> = info
        .libraries
        .iter()
        .filter(|l| !is_system_library(&info.format, l))
        .collect();
    if !foreign.is_empty() {
        return Err(format!(
            "{what}: loads libraries that are not part of the system: {foreign:?}"
        ));
    }
    for (path, _) in remapped_paths() {
        let p = path.to_string_lossy();
        if p.len() > 1 && contains(data, p.as_bytes()) {
            return Err(format!("{what}: contains the absolute build path {p}"));
        }
    }
    let mut summary = format!(
        "{what}: {} {}, {} exports, GUID inside, loads {}",
        info.format,
        info.arch,
        info.exports.len(),
        info.libraries.join(" ")
    );
    if info.format == "Elf" {
        let g = info
            .glibc
            .ok_or(format!("{what}: no GLIBC symbol versions"))?;
        if g > GLIBC_BASELINE {
            return Err(format!(
                "{what}: needs GLIBC_{}.{}, above the baseline GLIBC_{}.{}",
                g.0, g.1, GLIBC_BASELINE.0, GLIBC_BASELINE.1
            ));
        }
        if info.rpaths.iter().any(|r| r != "$ORIGIN") {
            return Err(format!("{what}: RPATH/RUNPATH {:?}", info.rpaths));
        }
        summary.push_str(&format!(", needs GLIBC_{}.{}", g.0, g.1));
    }
    if info.format == "MachO" {
        let want_name = format!("@rpath/{}.dylib", vars::MODEL_IDENTIFIER);
        if info.install_name.as_deref() != Some(want_name.as_str()) {
            return Err(format!(
                "{what}: install name {:?}, expected {want_name}",
                info.install_name
            ));
        }
        if !info.rpaths.is_empty() {
            return Err(format!("{what}: LC_RPATH {:?}", info.rpaths));
        }
        let min = info.min_os.clone().unwrap_or_default();
        if let Some(want_min) = expected_min_os
            && !min.starts_with(want_min)
        {
            return Err(format!("{what}: minimum macOS {min}, expected {want_min}"));
        }
        summary.push_str(&format!(", install name {want_name}, minimum macOS {min}"));
    }
    Ok(summary)
}

fn contains(hay: &[u8], needle: &[u8]) -> bool {
    !needle.is_empty() && hay.windows(needle.len()).any(|w| w == needle)
}

/// The license texts of what the toolchain links into the binaries: the Rust standard library
/// (its COPYRIGHT file names every crate std is built from) and, for win64, the mingw-w64
/// runtime and libgcc/winpthreads it links statically.
pub fn toolchain_licenses(windows: bool) -> Result<Vec<(String, String)>, String> {
    let sysroot = Command::new("rustc")
        .args(["--print", "sysroot"])
        .output()
        .map_err(|e| format!("rustc --print sysroot: {e}"))?;
    let doc = PathBuf::from(text(&sysroot.stdout).trim()).join("share/doc/rust");
    let mut out = Vec::new();
    let html = doc.join("COPYRIGHT-library.html");
    match std::fs::read_to_string(&html) {
        Ok(t) => out.push(("rust-std/COPYRIGHT-library.html".into(), t)),
        Err(_) => {
            return Err(format!(
                "{} not found: the license of the Rust standard library comes from the toolchain's docs",
                html.display()
            ));
        }
    }
    if let Ok(entries) = std::fs::read_dir(doc.join("licenses")) {
        let mut files: Vec<_> = entries.filter_map(|e| e.ok()).map(|e| e.path()).collect();
        files.sort();
        for f in files {
            if let Ok(t) = std::fs::read_to_string(&f) {
                let name = f.file_name().unwrap().to_string_lossy().to_string();
                out.push((format!("rust-std/licenses/{name}"), t));
            }
        }
    }
    if windows {
        for (pkg, name) in [
            ("mingw-w64-common", "mingw-w64"),
            ("gcc-mingw-w64-x86-64-posix-runtime", "libgcc-winpthreads"),
        ] {
            let p = PathBuf::from(format!("/usr/share/doc/{pkg}/copyright"));
            let t = std::fs::read_to_string(&p).map_err(|e| {
                format!(
                    "{}: {e} (the win64 runtime's license; cargo xtask setup-cross)",
                    p.display()
                )
            })?;
            out.push((format!("win64-runtime/{name}.copyright"), t));
        }
    }
    Ok(out)
}
