//! House rules of the code that a reviewer would otherwise count by hand (issue 19, "Split by
//! idea"): no production file of `src/` holds more than 900 lines of code outside its
//! `#[cfg(test)]` items, so every file stays one idea a reader can hold.

use std::path::{Path, PathBuf};

const MAX_PRODUCTION_LINES: usize = 900;

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            out.push(p);
        }
    }
}

/// The lines of `text` outside `#[cfg(test)]` items (a module or function with its braces, or
/// a `mod x;` line), counting braces as a reader does (none of our production code has braces
/// inside string literals spanning lines).
fn production_lines(text: &str) -> usize {
    let lines: Vec<&str> = text.lines().collect();
    let (mut count, mut i) = (0, 0);
    while i < lines.len() {
        if lines[i].trim_start().starts_with("#[cfg(test)]") {
            let mut j = i + 1;
            while j < lines.len() && lines[j].trim_start().starts_with("#[") {
                j += 1;
            }
            if j < lines.len() && lines[j].trim_end().ends_with(';') {
                i = j + 1;
                continue;
            }
            let mut depth = 0i64;
            let mut opened = false;
            while j < lines.len() {
                depth +=
                    lines[j].matches('{').count() as i64 - lines[j].matches('}').count() as i64;
                opened |= lines[j].contains('{');
                j += 1;
                if opened && depth <= 0 {
                    break;
                }
            }
            i = j;
            continue;
        }
        count += 1;
        i += 1;
    }
    count
}

/// A file that is only tests (`tests.rs`, the ignored measurements of `explore.rs`) is not
/// production code.
fn is_test_file(p: &Path) -> bool {
    let name = p.file_name().unwrap().to_string_lossy();
    name == "tests.rs"
        || name == "explore.rs"
        || p.components().any(|c| c.as_os_str() == "test_support")
}

#[test]
fn no_production_file_of_src_exceeds_900_lines() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    rust_files(&root.join("src"), &mut files);
    assert!(files.len() > 30, "{files:?}");
    let mut sizes: Vec<(usize, String)> = files
        .iter()
        .filter(|p| !is_test_file(p))
        .map(|p| {
            let n = production_lines(&std::fs::read_to_string(p).unwrap());
            (n, p.strip_prefix(root).unwrap().display().to_string())
        })
        .collect();
    sizes.sort();
    let largest = sizes.last().unwrap();
    println!(
        "largest production file: {} ({} lines)",
        largest.1, largest.0
    );
    let over: Vec<_> = sizes
        .iter()
        .filter(|(n, _)| *n >= MAX_PRODUCTION_LINES)
        .collect();
    assert!(
        over.is_empty(),
        "production files of {MAX_PRODUCTION_LINES} lines or more (split them by idea): {over:?}"
    );
}

#[test]
fn the_count_leaves_out_test_items_only() {
    let text = "fn a() {\n}\n#[cfg(test)]\nmod tests {\n    fn b() {\n    }\n}\n#[cfg(test)]\nmod more;\nfn c() {}\n";
    assert_eq!(production_lines(text), 3);
}
