//! No variable name is spelled by hand in the production code of `src/` and `tools/src/`: the
//! code takes them from the generated `variables::names` (modeldesc/src/names.rs), so that a
//! renamed variable fails to compile instead of failing at run time.
//!
//! The test reads every name of `modelDescription/variables/*.xml` (and the generated Integer
//! aliases), then scans every string literal outside `#[cfg(test)]` items (and the files of
//! `#[cfg(test)] mod x;`) and fails, listing file:line, on a literal that is a variable name, a
//! dotted prefix of one with two segments or more (`"optimal.pitch"`), starts with a dotted prefix followed by `.` or `{`
//! (`"platform.limit.{axis}"`), or is a format template whose fixed segments match a name
//! (`"{prefix}.canal.{s}"`).

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Every `name="…"` of the variables files, and the generated aliases.
fn variable_names() -> BTreeSet<String> {
    let mut names = BTreeSet::new();
    let dir = repo().join("modelDescription/variables");
    for e in std::fs::read_dir(&dir).unwrap() {
        let path = e.unwrap().path();
        if path.extension().is_none_or(|x| x != "xml") {
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap();
        for piece in text.split(" name=\"").skip(1) {
            names.insert(piece[..piece.find('"').unwrap()].to_string());
        }
    }
    assert!(
        names.len() > 100,
        "read {} names from {}",
        names.len(),
        dir.display()
    );
    names.extend(
        motion_cueing::variables::VARIABLES
            .iter()
            .map(|v| v.name.to_string()),
    );
    names
}

/// The string literals of Rust source outside `#[cfg(test)]` items: (line, content).
fn literals(src: &str) -> Vec<(usize, String)> {
    let b: Vec<char> = src.chars().collect();
    let mut out = Vec::new();
    let (mut i, mut line) = (0, 1);
    // Brace depth, and the depth at which a `#[cfg(test)]` item began (skipping until it ends).
    let mut depth = 0usize;
    let mut skip: Option<usize> = None;
    let mut pending_test = false;
    while i < b.len() {
        let c = b[i];
        let rest: String = b[i..(i + 12).min(b.len())].iter().collect();
        if c == '\n' {
            line += 1;
            i += 1;
        } else if rest.starts_with("//") {
            while i < b.len() && b[i] != '\n' {
                i += 1;
            }
        } else if rest.starts_with("/*") {
            i += 2;
            while i + 1 < b.len() && !(b[i] == '*' && b[i + 1] == '/') {
                line += usize::from(b[i] == '\n');
                i += 1;
            }
            i += 2;
        } else if rest.starts_with("#[cfg(test)]") {
            pending_test = skip.is_none();
            i += 12;
        } else if c == '"' || ((c == 'r' || c == 'b') && is_raw_start(&b[i..])) {
            let start_line = line;
            let (text, end) = string_at(&b, i);
            line += text.matches('\n').count();
            if skip.is_none() && !pending_test {
                out.push((start_line, text));
            }
            i = end;
        } else if c == '\'' {
            // A char literal ('x', '\n', '"') or a lifetime ('a).
            if b.get(i + 1) == Some(&'\\') {
                i += 2;
                while i < b.len() && b[i] != '\'' {
                    i += 1;
                }
                i += 1;
            } else if b.get(i + 2) == Some(&'\'') {
                i += 3;
            } else {
                i += 1;
            }
        } else if c.is_alphanumeric() || c == '_' {
            while i < b.len() && (b[i].is_alphanumeric() || b[i] == '_') {
                i += 1;
            }
        } else {
            match c {
                '{' => {
                    if pending_test {
                        skip = Some(depth);
                        pending_test = false;
                    }
                    depth += 1;
                }
                '}' => {
                    depth -= 1;
                    if skip == Some(depth) {
                        skip = None;
                    }
                }
                // `#[cfg(test)] use …;` or `mod tests;`: the item ends here.
                ';' if pending_test && skip.is_none() => pending_test = false,
                _ => {}
            }
            i += 1;
        }
    }
    out
}

/// `r"…"`, `r#"…"#`, `b"…"`, `br"…"`.
fn is_raw_start(b: &[char]) -> bool {
    let s: String = b.iter().take(4).collect();
    s.starts_with("r\"") || s.starts_with("r#") || s.starts_with("b\"") || s.starts_with("br")
}

/// The content of the string literal at `i` and the index after it.
fn string_at(b: &[char], mut i: usize) -> (String, usize) {
    let mut raw = false;
    while b[i] == 'b' || b[i] == 'r' {
        raw |= b[i] == 'r';
        i += 1;
    }
    let mut hashes = 0;
    while b[i] == '#' {
        hashes += 1;
        i += 1;
    }
    i += 1; // the opening quote
    let mut text = String::new();
    while i < b.len() {
        if !raw && b[i] == '\\' {
            text.push(b[i]);
            text.push(b[i + 1]);
            i += 2;
            continue;
        }
        if b[i] == '"' && (0..hashes).all(|k| b.get(i + 1 + k) == Some(&'#')) {
            return (text, i + 1 + hashes);
        }
        text.push(b[i]);
        i += 1;
    }
    (text, i)
}

/// Why a literal is a hand-written name, if it is one.
fn hand_written(lit: &str, names: &BTreeSet<String>, prefixes: &BTreeSet<String>) -> bool {
    let is_prefix = |p: &str| prefixes.contains(p);
    if names.contains(lit) || (lit.contains('.') && is_prefix(lit)) {
        return true;
    }
    // A dotted prefix followed by `.` or `{`: "platform.limit.{axis}", "vehicle.headPosition.".
    for (k, ch) in lit.char_indices() {
        if (ch == '.' || ch == '{')
            && k > 0
            && is_prefix(&lit[..k])
            && (ch == '{' || names.iter().any(|n| n.starts_with(&lit[..=k])))
        {
            return true;
        }
    }
    // A template whose fixed segments match a name: "{prefix}.canal.{s}".
    if lit.contains('{') {
        let pieces: Vec<Option<&str>> = lit
            .split('.')
            .map(|p| {
                if p.starts_with('{') && p.ends_with('}') {
                    None
                } else {
                    Some(p)
                }
            })
            .collect();
        let fixed = pieces.iter().flatten().count();
        let plain = pieces
            .iter()
            .flatten()
            .all(|p| !p.is_empty() && p.chars().all(|c| c.is_ascii_alphanumeric()));
        if fixed >= 1 && plain && pieces.iter().any(Option::is_none) {
            return names
                .iter()
                .any(|n| matches(&pieces, &n.split('.').collect::<Vec<_>>()));
        }
    }
    false
}

/// Whether the pieces (None: a placeholder, one segment or more) match the start of `segs`.
fn matches(pieces: &[Option<&str>], segs: &[&str]) -> bool {
    match pieces.split_first() {
        None => true,
        Some((Some(p), rest)) => segs.first() == Some(p) && matches(rest, &segs[1..]),
        Some((None, rest)) => (1..=segs.len()).any(|k| matches(rest, &segs[k..])),
    }
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            if p.file_name().is_some_and(|n| n != "tests") {
                rust_files(&p, out);
            }
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The files of modules declared `#[cfg(test)] mod name;` (`src/washout/mpc/tests.rs`): test
/// code as a whole, like a `#[cfg(test)]` item.
fn test_files(files: &[PathBuf]) -> BTreeSet<PathBuf> {
    let mut out = BTreeSet::new();
    for f in files {
        let text = std::fs::read_to_string(f).unwrap();
        let lines: Vec<&str> = text.lines().map(str::trim).collect();
        for w in lines.windows(2) {
            let Some(name) = w[1]
                .strip_prefix("mod ")
                .or_else(|| w[1].strip_prefix("pub mod "))
                .or_else(|| w[1].strip_prefix("pub(crate) mod "))
                .and_then(|m| m.strip_suffix(';'))
            else {
                continue;
            };
            if w[0] != "#[cfg(test)]" {
                continue;
            }
            let stem = f.file_stem().unwrap();
            let dir = if ["mod", "lib", "main"].iter().any(|s| stem == *s) {
                f.parent().unwrap().to_path_buf()
            } else {
                f.with_extension("")
            };
            out.insert(dir.join(format!("{name}.rs")));
            out.insert(dir.join(name).join("mod.rs"));
        }
    }
    out
}

fn findings() -> Vec<String> {
    let names = variable_names();
    let mut prefixes = BTreeSet::new();
    for n in &names {
        for (k, ch) in n.char_indices() {
            if ch == '.' {
                prefixes.insert(n[..k].to_string());
            }
        }
    }
    let mut files = Vec::new();
    rust_files(&repo().join("src"), &mut files);
    rust_files(&repo().join("tools/src"), &mut files);
    files.sort();
    let tests = test_files(&files);
    let mut found = Vec::new();
    for f in files.into_iter().filter(|f| !tests.contains(f)) {
        let rel = f
            .strip_prefix(repo())
            .unwrap()
            .to_string_lossy()
            .replace('\\', "/");
        let text = std::fs::read_to_string(&f).unwrap();
        for (line, lit) in literals(&text) {
            if hand_written(&lit, &names, &prefixes) {
                found.push(format!("{rel}:{line}: \"{lit}\""));
            }
        }
    }
    found
}

#[test]
fn no_variable_name_is_written_by_hand_in_production_code() {
    let found = findings();
    assert!(
        found.is_empty(),
        "hand-written variable names (use crate::variables::names):\n{}",
        found.join("\n")
    );
}

#[test]
fn the_scan_finds_every_kind_of_hand_written_name() {
    let names = variable_names();
    let mut prefixes = BTreeSet::new();
    for n in &names {
        for (k, ch) in n.char_indices() {
            if ch == '.' {
                prefixes.insert(n[..k].to_string());
            }
        }
    }
    let src = r##"
        fn f() {
            a("classical.tilt.omega");
            b(&format!("platform.limit.velocity.{axis}"));
            c(format!("{prefix}.canal.{s}"));
            d("optimal.pitch");
            e(r#"frame"#);
            let ok = ["paper.ssv", "{}.{ext}", "binaries/{}.so", "must be > 0", "{x:.1}"];
            let ch = '"'; let lifetime: &'static str = "x";
        }
        #[cfg(test)]
        mod tests {
            fn g() { h("classical.tilt.omega"); }
        }
        fn after() { i("tilt.rateLimit"); }
    "##;
    let hits: Vec<(usize, String)> = literals(src)
        .into_iter()
        .filter(|(_, l)| hand_written(l, &names, &prefixes))
        .collect();
    let lines: Vec<usize> = hits.iter().map(|(l, _)| *l).collect();
    assert_eq!(lines, [3, 4, 5, 6, 7, 15], "{hits:?}");
}

#[test]
fn test_modules_in_their_own_files_are_test_code() {
    let mut files = Vec::new();
    rust_files(&repo().join("src"), &mut files);
    let tests = test_files(&files);
    let mpc = repo().join("src/washout/mpc");
    assert!(tests.contains(&mpc.join("tests.rs")), "{tests:?}");
    assert!(tests.contains(&mpc.join("explore.rs")), "{tests:?}");
    assert!(!tests.contains(&mpc.join("rows.rs")), "{tests:?}");
}
