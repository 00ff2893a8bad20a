//! Every transcendental of the model goes through `src/math.rs` (the `libm` crate), so that
//! every platform computes the same bits: no `f64` method that calls the platform's C library
//! (`x.sin()`, `x.exp()`, `y.atan2(x)`, …) may appear in `src/` outside `src/math.rs`.

use std::path::Path;

const PLATFORM_METHODS: &[&str] = &[
    "sin", "cos", "tan", "sin_cos", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh",
    "asinh", "acosh", "atanh", "exp", "exp2", "exp_m1", "ln", "log2", "log10", "ln_1p", "powf",
    "cbrt", "hypot",
];

fn rust_files(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The method calls `.name(` of `line` (code before any `//`) that are in the list.
fn offending(line: &str) -> Vec<&'static str> {
    let code = line.split("//").next().unwrap_or("");
    PLATFORM_METHODS
        .iter()
        .copied()
        .filter(|m| code.contains(&format!(".{m}(")))
        .collect()
}

#[test]
fn the_detector_finds_a_platform_call_and_ignores_comments_and_libm() {
    assert_eq!(offending("let y = (w * t).sin() + 1.0;"), ["sin"]);
    assert_eq!(offending("let a = y.atan2(x);"), ["atan2"]);
    assert!(offending("let y = math::sin(w * t); // not x.sin()").is_empty());
    assert!(offending("let n = v.norm().sqrt();").is_empty());
}

#[test]
fn no_transcendental_of_the_platform_in_src() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    rust_files(&root.join("src"), &mut files);
    let mut found = Vec::new();
    for f in files.iter().filter(|f| !f.ends_with("src/math.rs")) {
        for (i, line) in std::fs::read_to_string(f).unwrap().lines().enumerate() {
            let o = offending(line);
            if !o.is_empty() {
                found.push(format!("{}:{}: {o:?}: {}", f.display(), i + 1, line.trim()));
            }
        }
    }
    assert!(
        found.is_empty(),
        "use crate::math (libm) instead of f64's methods:\n{}",
        found.join("\n")
    );
}
