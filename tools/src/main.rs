//! `cargo xtask <task>`: build, pack, test and demo MotionCueing.fmu (the xtask convention:
//! the project's automation is a Rust binary of the workspace that writes into `target/`).
//! The tasks and their options are one table, [`TASKS`]: an option not in it is an error
//! naming it, with the usage (`cargo xtask --help`), for every task.
//!
//! - `fmu`  — release build, exported-symbol and GUID checks, then `target/fmu/MotionCueing.fmu`;
//! - `examples` — the FMU, the example vehicle FMU and the co-simulations of `examples/`
//!   (SSP for fmpy, OspSystemStructure.xml for libcosim) into `target/examples/`;
//! - `test` — fmt, clippy, the Rust tests, the FMU and the examples, then the fmpy suite in
//!   `target/venv` (`--all`: with the tests marked `heavy`);
//! - `demo` — the FMU, then the paper's scenarios through fmpy into `target/demo/`, and the
//!   committed copy `docs/reproduction.md` (with `docs/figures/`);
//! - `bench` — the FMU through its C API: time per step of every algorithm, the Python peer,
//!   the Riccati design time and the allocation count, into `target/bench/report.md`;
//! - `assess`, `tune` — cue quality on the user's platform (`assess.rs`).

mod assess;
mod bench;
mod cross;
mod examples;
mod fmu;
mod png;

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

/// The Python packages of the test and demo environment, pinned.
pub const PYTHON_REQUIREMENTS: &str = "tests/python/requirements.txt";

/// A `--name` option of a task, with a value (`metavar` is its placeholder) or without.
pub struct Opt {
    pub name: &'static str,
    pub metavar: Option<&'static str>,
    pub help: &'static str,
}

/// A subcommand: its name, what it does, its options, what it passes on after `--` (if
/// anything), and the function that runs it. A new task is one more row of [`TASKS`].
pub struct Task {
    pub name: &'static str,
    pub about: &'static str,
    pub opts: &'static [Opt],
    /// What the arguments after `--` are handed to, or `None` if the task takes none.
    pub passthrough: Option<&'static str>,
    pub run: fn(&Args) -> Result<(), String>,
}

/// The tasks of `cargo xtask`, in the order of the usage text.
pub const TASKS: &[Task] = &[
    Task {
        name: "fmu",
        about: "release build, exported-symbol and GUID checks, target/fmu/MotionCueing.fmu",
        opts: &[Opt {
            name: "--all-platforms",
            metavar: None,
            help: "binaries for linux64 (glibc 2.17), win64 and darwin64 (universal) instead of the native one (needs `cargo xtask setup-cross`)",
        }],
        passthrough: None,
        run: |a| {
            if a.flag("--all-platforms") {
                fmu::build_all_platforms()
            } else {
                fmu::build()
            }
            .map(|p| println!("wrote {}", p.display()))
        },
    },
    Task {
        name: "setup-cross",
        about: "installs what --all-platforms needs: Debian cross gcc, qemu-user, wine64, llvm (apt-get), the Rust targets (rustup), zig (pip)",
        opts: &[],
        passthrough: None,
        run: |_| cross::setup(),
    },
    Task {
        name: "test-platforms",
        about: "the every-platform FMU, the panic boundary in the glibc-2.17 build, then tests/python/test_platforms.py (wine, qemu)",
        opts: &[],
        passthrough: Some("pytest"),
        run: test_platforms,
    },
    Task {
        name: "examples",
        about: "the FMU, the example vehicle FMU and the co-simulations of examples/ into target/examples/",
        opts: &[],
        passthrough: None,
        run: |_| examples::build().map(|p| println!("wrote {}", p.display())),
    },
    Task {
        name: "test",
        about: "fmt, clippy, the Rust tests, the FMU, then the fmpy suite in target/venv (one pytest worker per CPU, the heavy studies left out)",
        opts: &[Opt {
            name: "--all",
            metavar: None,
            help: "the heavy studies too (tests marked `heavy`: what .ci/run runs)",
        }],
        passthrough: Some("pytest (e.g. `cargo xtask test -- -k alias -x`)"),
        run: test,
    },
    Task {
        name: "demo",
        about: "the FMU, then the paper's scenarios through fmpy into target/demo/ and docs/",
        opts: &[],
        passthrough: None,
        run: |_| demo(),
    },
    Task {
        name: "bench",
        about: "the FMU through its C API, timed, into target/bench/report.md",
        opts: &[
            Opt {
                name: "--steps",
                metavar: Some("N"),
                help: "timed steps per configuration (>= 1000; default 200000)",
            },
            Opt {
                name: "--rounds",
                metavar: Some("R"),
                help: "rounds (>= 1; default 3)",
            },
        ],
        passthrough: None,
        run: bench::bench,
    },
    Task {
        name: "assess",
        about: "every algorithm x {6-DOF, FD301, a user envelope} over scenarios/ and the OMCT, \
                into target/assess/report.md and docs/assessment.md",
        opts: &[
            Opt {
                name: "--envelope",
                metavar: Some("K=V,..."),
                help: "the user envelope: parameter=value pairs, scale=F or preset=FILE.ssv (default scale=0.5); \
                       a hexapod is assessed in three envelopes and written to its block of the Hexapods section",
            },
            Opt {
                name: "--preset",
                metavar: Some("FILE"),
                help: "an SSP parameter-value file (.ssv) applied to every run",
            },
            Opt {
                name: "--set",
                metavar: Some("NAME=VALUE"),
                help: "a parameter value applied to every run, after --preset (repeatable)",
            },
            Opt {
                name: "--workers",
                metavar: Some("N"),
                help: "parallel runs (default: the number of CPUs)",
            },
            Opt {
                name: "--no-omct",
                metavar: None,
                help: "skip the Objective Motion Cueing Test",
            },
            Opt {
                name: "--flight-only",
                metavar: None,
                help: "run the flight scenarios alone and rewrite only their section of docs/assessment.md",
            },
            Opt {
                name: "--algorithms",
                metavar: Some("A,..."),
                help: "only these columns (default: every algorithm, mpc+preview and cnsMpc+preview)",
            },
            Opt {
                name: "--tradeoff",
                metavar: None,
                help: "run cnsMpc's trade-off study alone (library error against the S-bends' wrong-way cue) \
                       into docs/tradeoff.md",
            },
        ],
        passthrough: None,
        run: assess::assess,
    },
    Task {
        name: "tune",
        about: "search an algorithm's parameters for an envelope over scenarios/, write a preset",
        opts: &[
            Opt {
                name: "--algorithm",
                metavar: Some("A"),
                help: "the algorithm to tune (required)",
            },
            Opt {
                name: "--envelope",
                metavar: Some("K=V,..."),
                help: "as for assess (default: the FMU's 6-DOF envelope)",
            },
            Opt {
                name: "--preset",
                metavar: Some("FILE"),
                help: "start from the values of this .ssv file",
            },
            Opt {
                name: "--param",
                metavar: Some("NAME:LOW:HIGH"),
                help: "a parameter to search and its range (repeatable)",
            },
            Opt {
                name: "--scenarios",
                metavar: Some("A,B,..."),
                help: "a subset of the library",
            },
            Opt {
                name: "--flight",
                metavar: None,
                help: "tune over the flight scenarios (scenarios/flight/) instead of the car library",
            },
            Opt {
                name: "--budget",
                metavar: Some("SECONDS"),
                help: "seconds of search (default 300)",
            },
            Opt {
                name: "--out",
                metavar: Some("FILE"),
                help: "the preset to write (default target/tune/<algorithm>.ssv)",
            },
            Opt {
                name: "--workers",
                metavar: Some("N"),
                help: "parallel runs (default: the number of CPUs)",
            },
        ],
        passthrough: None,
        run: assess::tune,
    },
];

/// The parsed arguments of one task: its options in the order given, and what followed `--`.
#[derive(Debug, Default, PartialEq)]
pub struct Args {
    pub opts: Vec<(&'static str, Option<String>)>,
    pub rest: Vec<String>,
}

impl Args {
    /// Whether the flag `name` was given.
    pub fn flag(&self, name: &str) -> bool {
        self.opts.iter().any(|(n, _)| *n == name)
    }

    /// The value of the last `name VALUE` given, if any.
    pub fn value(&self, name: &str) -> Option<&str> {
        self.opts
            .iter()
            .rev()
            .find(|(n, _)| *n == name)
            .and_then(|(_, v)| v.as_deref())
    }

    /// The options again as command-line words (`--name value`), in the order given: for a
    /// task that hands them on to a Python tool.
    pub fn forward(&self) -> Vec<String> {
        let mut out = Vec::new();
        for (name, value) in &self.opts {
            out.push(name.to_string());
            out.extend(value.clone());
        }
        out
    }

    /// The value of `name` as an integer of at least `min`, or `default` if it is absent.
    pub fn number(&self, name: &str, min: u64, default: u64) -> Result<u64, String> {
        match self.value(name) {
            None => Ok(default),
            Some(s) => s
                .parse()
                .ok()
                .filter(|&n| n >= min)
                .ok_or(format!("{name} needs a whole number >= {min}, got {s:?}")),
        }
    }
}

/// Parses the arguments of `task` (those after its name). `--name=value` and `--name value`
/// are both accepted; anything not in the task's table is an error naming it.
pub fn parse(task: &Task, args: &[String]) -> Result<Args, String> {
    let mut out = Args::default();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        if a == "--" {
            if task.passthrough.is_none() {
                return Err(format!("{}: takes no arguments after --", task.name));
            }
            out.rest = it.cloned().collect();
            break;
        }
        let (name, inline) = match a.split_once('=') {
            Some((n, v)) if n.starts_with("--") => (n, Some(v.to_string())),
            _ => (a.as_str(), None),
        };
        let Some(opt) = task.opts.iter().find(|o| o.name == name) else {
            let what = if a.starts_with('-') {
                "unknown option"
            } else {
                "unexpected argument"
            };
            let hint = if task.passthrough.is_some() {
                " (arguments for pytest go after --)"
            } else {
                ""
            };
            return Err(format!("{}: {what} {a:?}{hint}", task.name));
        };
        let value = match (opt.metavar, inline) {
            (None, None) => None,
            (None, Some(_)) => return Err(format!("{}: {name} takes no value", task.name)),
            (Some(_), Some(v)) => Some(v),
            (Some(m), None) => match it.next() {
                Some(v) => Some(v.clone()),
                None => return Err(format!("{}: {name} needs a value {m}", task.name)),
            },
        };
        out.opts.push((opt.name, value));
    }
    Ok(out)
}

/// The usage text, from [`TASKS`].
pub fn usage() -> String {
    let mut u = String::from("usage: cargo xtask <task> [options]\n\ntasks:\n");
    for t in TASKS {
        let mut line = format!("  {}", t.name);
        for o in t.opts {
            match o.metavar {
                Some(m) => line.push_str(&format!(" [{} {m}]", o.name)),
                None => line.push_str(&format!(" [{}]", o.name)),
            }
        }
        if t.passthrough.is_some() {
            line.push_str(" [-- ARGS]");
        }
        u.push_str(&format!("{line}\n      {}\n", t.about));
        for o in t.opts {
            u.push_str(&format!("      {}: {}\n", o.name, o.help));
        }
        if let Some(p) = t.passthrough {
            u.push_str(&format!("      -- ARGS: passed to {p}\n"));
        }
    }
    u
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(first) = args.first() else {
        eprint!("{}", usage());
        return ExitCode::from(2);
    };
    if matches!(first.as_str(), "help" | "-h" | "--help") {
        print!("{}", usage());
        return ExitCode::SUCCESS;
    }
    let Some(task) = TASKS.iter().find(|t| t.name == first) else {
        eprintln!("xtask: unknown task {first:?}\n");
        eprint!("{}", usage());
        return ExitCode::from(2);
    };
    if args[1..].iter().any(|a| a == "-h" || a == "--help") && !args[1..].contains(&"--".into()) {
        print!("{}", usage());
        return ExitCode::SUCCESS;
    }
    let parsed = match parse(task, &args[1..]) {
        Ok(p) => p,
        Err(e) => {
            eprintln!("xtask: {e}\n");
            eprint!("{}", usage());
            return ExitCode::from(2);
        }
    };
    match (task.run)(&parsed) {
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
pub(crate) fn venv() -> Result<PathBuf, String> {
    let dir = root().join("target/venv");
    let python = dir.join("bin/python");
    let stamp = dir.join("requirements.stamp");
    let wanted =
        std::fs::read_to_string(root().join(PYTHON_REQUIREMENTS)).map_err(|e| e.to_string())?;
    if std::fs::read_to_string(&stamp).ok().as_deref() == Some(wanted.as_str()) && python.exists() {
        return Ok(python);
    }
    let base = std::env::var("PYTHON").unwrap_or_else(|_| "python3".into());
    let packages = wanted
        .lines()
        .filter(|l| !l.trim().is_empty() && !l.trim_start().starts_with('#'))
        .count();
    eprintln!(
        "xtask: setting up target/venv with the {packages} pinned packages of {PYTHON_REQUIREMENTS} (once, and again when that file changes; pip reports each package)"
    );
    run(Command::new(base).args(["-m", "venv"]).arg(&dir))?;
    run(Command::new(&python).args([
        "-m",
        "pip",
        "install",
        "--progress-bar",
        "off",
        "--disable-pip-version-check",
        "-r",
        PYTHON_REQUIREMENTS,
    ]))?;
    eprintln!("xtask: target/venv is ready");
    std::fs::write(&stamp, wanted).map_err(|e| e.to_string())?;
    Ok(python)
}

/// The pytest options of `cargo xtask test`: one worker per CPU (pytest-xdist), each test
/// file on one worker (module fixtures computed once, module state as in one process), the
/// ten slowest tests listed at the end.
const PYTEST_OPTIONS: &[&str] = &["-n", "auto", "--dist", "loadfile", "--durations=10"];

/// The tests `cargo xtask test` leaves out unless `--all` is given (registered in
/// tests/python/conftest.py).
const PYTEST_FAST: &[&str] = &["-m", "not heavy"];

fn test(args: &Args) -> Result<(), String> {
    let pytest_args = &args.rest;
    // pip downloads and installs while cargo compiles (it prints its own lines meanwhile).
    let venv = std::thread::spawn(venv);
    let built = (|| {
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
        if args.flag("--all") {
            // The heavy Rust studies (`#[ignore]`d in the fast run), in release: the
            // hexapods' million wild steps per algorithm per preset.
            run(cargo().args([
                "test",
                "--release",
                "--lib",
                "--",
                "--ignored",
                "platform::hexapod",
            ]))?;
        }
        let fmu = fmu::build()?;
        let examples = examples::build()?;
        Ok::<_, String>((fmu, examples))
    })();
    let venv = venv
        .join()
        .map_err(|_| "the venv set-up panicked".to_string())?;
    let (fmu, examples) = built?;
    let python = venv?;
    let mut pytest = Command::new(python);
    pytest
        .args(["-m", "pytest", "-q", "tests/python"])
        .args(PYTEST_OPTIONS)
        .env("MOTION_CUEING_FMU", &fmu)
        .env("MOTION_CUEING_EXAMPLES", &examples);
    if !args.flag("--all") {
        pytest.args(PYTEST_FAST);
    }
    run(pytest.args(pytest_args))
}

/// `cargo xtask test-platforms` (after `cargo xtask setup-cross`): the FMU with every
/// platform's binary, the FFI unit tests (the panic boundary among them) linked like the
/// glibc-2.17 linux64 binary, then the cross-platform suite against the FMU.
fn test_platforms(args: &Args) -> Result<(), String> {
    let fmu = fmu::build_all_platforms()?;
    let linux = &cross::PLATFORMS[0];
    let mut unit = cargo();
    unit.args([
        "test",
        "--package",
        "motion_cueing",
        "--lib",
        "--target",
        linux.triple,
        "--",
        "fmi2::",
    ]);
    cross::configure(&mut unit, linux)?;
    run(&mut unit)?;
    let python = venv()?;
    run(Command::new(python)
        .args([
            "-m",
            "pytest",
            "-q",
            "tests/python/test_platforms.py",
            // the binary hygiene of test_robustness.py, on the glibc-2.17 linux64 binary
            "tests/python/test_robustness.py::test_a7_links_only_the_c_runtime",
            "tests/python/test_robustness.py::test_a7_glibc_symbol_versions_stay_within_the_readme_baseline",
            "tests/python/test_robustness.py::test_a6_exports_exactly_the_34_names",
        ])
        .env("MOTION_CUEING_FMU", &fmu)
        .args(&args.rest))
}

fn demo() -> Result<(), String> {
    eprintln!("xtask: demo: 1/3 building and packing the FMU");
    let fmu = fmu::build()?;
    eprintln!("xtask: demo: 2/3 the Python environment");
    let python = venv()?;
    eprintln!(
        "xtask: demo: 3/3 the paper's scenarios through fmpy (tools/demo.py reports each simulation)"
    );
    run(Command::new(python)
        .args(["tools/demo.py", "--fmu"])
        .arg(&fmu)
        .args(["--out", "target/demo", "--docs", "docs"]))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn task(name: &str) -> &'static Task {
        TASKS.iter().find(|t| t.name == name).unwrap()
    }

    fn args(a: &[&str]) -> Vec<String> {
        a.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn options_are_read_in_both_spellings_and_the_rest_after_the_separator() {
        let p = parse(task("bench"), &args(&["--steps", "5000", "--rounds=2"])).unwrap();
        assert_eq!(p.number("--steps", 1000, 1).unwrap(), 5000);
        assert_eq!(p.number("--rounds", 1, 3).unwrap(), 2);
        assert!(p.flag("--steps") && p.rest.is_empty());
        let p = parse(task("bench"), &[]).unwrap();
        assert_eq!(p.number("--steps", 1000, 200_000).unwrap(), 200_000);
        let p = parse(task("test"), &args(&["--", "-k", "alias", "--x"])).unwrap();
        assert_eq!(p.rest, args(&["-k", "alias", "--x"]));
        assert!(p.opts.is_empty());
    }

    #[test]
    fn anything_not_in_the_table_is_refused_by_name() {
        for t in TASKS {
            let e = parse(t, &args(&["--some-unknown-flag"])).unwrap_err();
            assert!(e.contains("--some-unknown-flag"), "{e}");
        }
        let e = parse(task("bench"), &args(&["--steps=1e3"]))
            .unwrap()
            .number("--steps", 1000, 1)
            .unwrap_err();
        assert!(e.contains("--steps"), "{e}");
        assert!(parse(task("bench"), &args(&["--rounds"])).is_err());
        assert!(parse(task("demo"), &args(&["--", "x"])).is_err());
    }

    #[test]
    fn task_names_are_unique_and_the_usage_names_them_all() {
        let u = usage();
        for (i, t) in TASKS.iter().enumerate() {
            assert!(TASKS[..i].iter().all(|o| o.name != t.name), "{}", t.name);
            assert!(u.contains(&format!("  {}", t.name)), "{}", t.name);
        }
    }
}
