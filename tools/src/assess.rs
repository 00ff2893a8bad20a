//! `cargo xtask assess` and `cargo xtask tune`: the cue quality of every algorithm on the
//! user's platform (issue 12), through the packed FMU. Both build the FMU, create the Python
//! environment and hand their arguments to the Python tools, which drive the FMU's library
//! with the fast C runner `tools/assess/runner.c`:
//!
//! - `assess [--envelope key=value,...] [--preset FILE] [--workers N] [--no-omct] [--flight-only]` runs
//!   `tools/assess/assess.py`: the scenario library and the OMCT for every algorithm × {default
//!   6-DOF, FD301, the user envelope}, and apart the flight scenarios of `scenarios/flight/`
//!   (with the defaults and with `presets/flight.ssv`; `--flight-only`: those alone, rewriting
//!   only their section); writes `target/assess/report.md` and the committed
//!   `docs/assessment.md` (docs/metrics.md, docs/omct.md define what is measured); `--tradeoff`
//!   runs cnsMpc's trade-off study alone into `docs/tradeoff.md`;
//! - `tune --algorithm A [--envelope ...] [--flight] [--out presets/x.ssv] [--budget SECONDS]`
//!   runs `tools/assess/tune.py`: searches the algorithm's parameters for the envelope (over the
//!   car library, or with `--flight` the flight scenarios) and writes an SSP parameter-value
//!   preset.

use crate::{Args, fmu, run, venv};
use std::process::Command;

pub fn assess(args: &Args) -> Result<(), String> {
    let fmu = fmu::build()?;
    let python = venv()?;
    run(Command::new(python)
        .arg("tools/assess/assess.py")
        .arg("--fmu")
        .arg(&fmu)
        .args(["--out", "target/assess", "--docs", "docs"])
        .args(args.forward()))
}

pub fn tune(args: &Args) -> Result<(), String> {
    let fmu = fmu::build()?;
    let python = venv()?;
    run(Command::new(python)
        .arg("tools/assess/tune.py")
        .arg("--fmu")
        .arg(&fmu)
        .args(args.forward()))
}
