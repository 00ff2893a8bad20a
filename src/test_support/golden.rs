//! Golden files of named matrices, written in full precision so that a second solver (e.g. a
//! Python reference in `tools/`) can read them: a block is a line `name rows cols` followed
//! by its rows, values as `{:.17e}` (0 as `0`); lines starting with `#` are comments.

use std::collections::HashMap;

/// The text of `blocks` (name, rows, cols, row-major data) after the comment lines `header`
/// (each prefixed with `# `).
pub fn write(header: &[&str], blocks: &[(&str, usize, usize, &[f64])]) -> String {
    let mut s = String::new();
    for h in header {
        s += &format!("# {h}\n");
    }
    for (name, r, c, data) in blocks {
        s += &format!("{name} {r} {c}\n");
        for i in 0..*r {
            let row: Vec<String> = (0..*c)
                .map(|j| match data[i * c + j] {
                    0.0 => "0".to_string(),
                    v => format!("{v:.17e}"),
                })
                .collect();
            s += &row.join(" ");
            s.push('\n');
        }
    }
    s
}

/// The blocks of a golden file by name: (rows, cols, row-major data).
pub fn read(text: &str) -> HashMap<String, (usize, usize, Vec<f64>)> {
    let mut out = HashMap::new();
    let mut lines = text
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'));
    while let Some(head) = lines.next() {
        let h: Vec<&str> = head.split_whitespace().collect();
        let (r, c): (usize, usize) = (h[1].parse().unwrap(), h[2].parse().unwrap());
        let mut v = Vec::with_capacity(r * c);
        for _ in 0..r {
            v.extend(
                lines
                    .next()
                    .unwrap()
                    .split_whitespace()
                    .map(|x| x.parse::<f64>().unwrap()),
            );
        }
        assert_eq!(v.len(), r * c, "block {}", h[0]);
        out.insert(h[0].to_string(), (r, c, v));
    }
    out
}

#[test]
fn a_golden_file_reads_back_bit_for_bit() {
    let data = [1.0 / 3.0, 0.0, -2.5e-300, f64::MAX];
    let text = write(&["a comment"], &[("m", 2, 2, &data)]);
    assert!(text.starts_with("# a comment\n"));
    assert_eq!(read(&text)["m"], (2, 2, data.to_vec()));
}
