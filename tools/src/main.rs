//! `cargo xtask <task>`: build, pack, test and demo MotionCueing.fmu (the xtask convention:
//! the project's automation is a Rust binary of the workspace that writes into `target/`).
//!
//! - `fmu`  — release build, exported-symbol and GUID checks, then `target/fmu/MotionCueing.fmu`;
//! - `test` — fmt, clippy, the Rust tests, the FMU, then the fmpy suite in `target/venv`;
//! - `demo` — the FMU, then the paper's scenarios through fmpy into `target/demo/`, and the
//!   committed copy `docs/reproduction.md` (with `docs/figures/`);
//! - `bench` — the FMU through its C API: time per step of every algorithm, the Python peer,
//!   the Riccati design time and the allocation count, into `target/bench/report.md`;
//! - `assess`, `tune` — cue quality on the user's platform (`assess.rs`).

mod assess;
mod bench;
mod fmu;
mod png;

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

/// The Python packages of the test and demo environment, pinned.
pub const PYTHON_REQUIREMENTS: &str = "tests/python/requirements.txt";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("fmu") => fmu::build().map(|p| println!("wrote {}", p.display())),
        Some("test") => test(&args[1..]),
        Some("demo") => demo(),
        Some("bench") => bench::bench(&args[1..]),
        Some("assess") => assess::assess(&args[1..]),
        Some("tune") => assess::tune(&args[1..]),
        _ => {
            eprintln!(
                "usage: cargo xtask <fmu | test [pytest args] | demo | bench [--steps N] | assess [--envelope k=v,...] | tune --algorithm A [--envelope k=v,...] [--out F.ssv] [--budget S]>"
            );
            return ExitCode::from(2);
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: {e}");
            ExitCode::FAILURE
        }
    }
}

/// The workspace root.
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf()
}

/// Runs a command in the workspace root, failing with its name if it fails.
pub fn run(cmd: &mut Command) -> Result<(), String> {
    let shown = format!("{cmd:?}");
    eprintln!("xtask: running {shown}");
    let status = cmd
        .current_dir(root())
        .status()
        .map_err(|e| format!("{shown}: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{shown} failed ({status})"))
    }
}

fn cargo() -> Command {
    Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()))
}

/// Creates (once) `target/venv` with the pinned requirements and returns its python.
fn venv() -> Result<PathBuf, String> {
    let dir = root().join("target/venv");
    let python = dir.join("bin/python");
    let stamp = dir.join("requirements.stamp");
    let wanted =
        std::fs::read_to_string(root().join(PYTHON_REQUIREMENTS)).map_err(|e| e.to_string())?;
    if std::fs::read_to_string(&stamp).ok().as_deref() == Some(wanted.as_str()) && python.exists() {
        return Ok(python);
    }
    let base = std::env::var("PYTHON").unwrap_or_else(|_| "python3".into());
    run(Command::new(base).args(["-m", "venv"]).arg(&dir))?;
    run(Command::new(&python).args([
        "-m",
        "pip",
        "install",
        "--quiet",
        "--disable-pip-version-check",
        "-r",
        PYTHON_REQUIREMENTS,
    ]))?;
    std::fs::write(&stamp, wanted).map_err(|e| e.to_string())?;
    Ok(python)
}

fn test(pytest_args: &[String]) -> Result<(), String> {
    run(cargo().args(["fmt", "--all", "--check"]))?;
    run(cargo().args([
        "clippy",
        "--workspace",
        "--all-targets",
        "--",
        "-D",
        "warnings",
    ]))?;
    run(cargo().args(["test", "--workspace"]))?;
    let fmu = fmu::build()?;
    let python = venv()?;
    run(Command::new(python)
        .args(["-m", "pytest", "-q", "tests/python"])
        .env("MOTION_CUEING_FMU", &fmu)
        .args(pytest_args))
}

fn demo() -> Result<(), String> {
    let fmu = fmu::build()?;
    let python = venv()?;
    run(Command::new(python)
        .args(["tools/demo.py", "--fmu"])
        .arg(&fmu)
        .args(["--out", "target/demo", "--docs", "docs"]))
}
