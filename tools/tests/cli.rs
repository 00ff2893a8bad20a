//! `cargo xtask` refuses what it does not know, for every task, before doing any work.

use std::process::Command;

fn xtask(args: &[&str]) -> (i32, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_xtask"))
        .args(args)
        .output()
        .expect("run xtask");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn an_unknown_flag_fails_with_its_name_and_the_usage_for_every_task() {
    for task in ["fmu", "test", "demo", "bench"] {
        let (code, err) = xtask(&[task, "--some-unknown-flag"]);
        assert_eq!(code, 2, "{task}: {err}");
        assert!(
            err.contains(&format!("{task}: unknown option \"--some-unknown-flag\"")),
            "{task}: {err}"
        );
        assert!(err.contains("usage: cargo xtask"), "{task}: {err}");
    }
}

#[test]
fn bad_values_stray_words_and_unknown_tasks_fail_too() {
    let (code, err) = xtask(&["bench", "--steps", "ten"]);
    assert_eq!(code, 1, "{err}");
    assert!(
        err.contains("--steps needs a whole number >= 1000"),
        "{err}"
    );
    let (code, err) = xtask(&["bench", "--steps"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--steps needs a value N"), "{err}");
    let (code, err) = xtask(&["fmu", "release"]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("fmu: unexpected argument \"release\""),
        "{err}"
    );
    let (code, err) = xtask(&["fmu", "--", "-x"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("fmu: takes no arguments after --"), "{err}");
    let (code, err) = xtask(&["test", "-k", "alias"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("arguments for pytest go after --"), "{err}");
    let (code, err) = xtask(&["frobnicate"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("unknown task \"frobnicate\""), "{err}");
    let (code, _) = xtask(&[]);
    assert_eq!(code, 2);
}

#[test]
fn help_lists_every_task_and_option() {
    let out = Command::new(env!("CARGO_BIN_EXE_xtask"))
        .arg("--help")
        .output()
        .unwrap();
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    for w in [
        "fmu",
        "test",
        "demo",
        "bench",
        "--steps N",
        "--rounds R",
        "-- ARGS",
    ] {
        assert!(text.contains(w), "{w} missing from:\n{text}");
    }
}
