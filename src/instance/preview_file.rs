//! The preview file of `mpc.preview.file` (docs/interface.md#preview): reading and
//! checking it into a [`Table`], and the table into the `preview::Rows` the pipeline takes.
//!
//! The format is the one of the scenario files (`scenarios/*.csv`): comma-separated values,
//! a header line naming the columns, then one line per sample. One column is `time`
//! (simulation time, s, strictly increasing); every other names a Real input of the FMU
//! (`vehicle.acceleration.x`, ...), each at most once, in any order; an input without a
//! column takes its start value. Values are decimal numbers, finite and within the input's
//! [min, max]. Blank lines are ignored, a UTF-8 byte-order mark and CRLF line ends are
//! accepted; quoting is not (no name or number needs it). Every error names the line (and
//! column) and is never a panic.

use super::Values;
use crate::preview::Rows;
use crate::variables::{self as vars, Causality, Slot};
use std::path::{Path, PathBuf};

/// The largest preview file read (bytes): 64 MiB, a day at 100 Hz of all the vehicle inputs
/// — anything larger is a mistake (the wrong file), not a preview.
pub const MAX_FILE_BYTES: u64 = 64 << 20;

/// A checked preview: the Real inputs it gives, the times, and the values row by row.
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    /// FMI 2.0 value references of the Real inputs of the columns after `time`, in order.
    pub columns: Vec<u32>,
    pub time: Vec<f64>,
    /// Row-major: `columns.len()` values per time.
    pub data: Vec<f64>,
}

/// Where `file` is: an absolute path as it is, a relative one in `resources` (the FMU's
/// resources folder; `None` when the importer gave none usable).
pub fn resolve(file: &str, resources: Option<&Path>) -> Result<PathBuf, String> {
    let p = Path::new(file);
    if p.is_absolute() {
        return Ok(p.to_path_buf());
    }
    match resources {
        Some(r) => Ok(r.join(p)),
        None => Err(format!(
            "the relative path {file:?} needs the FMU's resources folder, but the importer gave no usable resource location (use an absolute path)"
        )),
    }
}

/// Reads and checks the file at `path`.
pub fn read(path: &Path) -> Result<Table, String> {
    let shown = path.display();
    let meta = std::fs::metadata(path).map_err(|e| format!("cannot read {shown}: {e}"))?;
    if meta.is_dir() {
        return Err(format!("{shown} is a folder, not a CSV file"));
    }
    if meta.len() > MAX_FILE_BYTES {
        return Err(format!(
            "{shown} has {} bytes, more than the {MAX_FILE_BYTES} a preview may have",
            meta.len()
        ));
    }
    let bytes = std::fs::read(path).map_err(|e| format!("cannot read {shown}: {e}"))?;
    let text = String::from_utf8(bytes).map_err(|e| {
        format!(
            "{shown} is not UTF-8 text (byte {})",
            e.utf8_error().valid_up_to()
        )
    })?;
    parse(&text).map_err(|e| format!("{shown}: {e}"))
}

/// Parses and checks the text of a preview file.
pub fn parse(text: &str) -> Result<Table, String> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim_end_matches('\r')))
        .filter(|(_, l)| !l.trim().is_empty());
    let Some((hline, header)) = lines.next() else {
        return Err("the file is empty (it needs a header line: time and input names)".into());
    };
    if header.contains('"') {
        return Err(format!("line {hline}: quoted fields are not supported"));
    }
    let names: Vec<&str> = header.split(',').map(str::trim).collect();
    let mut time_col = None;
    let mut columns = Vec::with_capacity(names.len());
    let mut targets: Vec<(usize, &'static vars::Variable)> = Vec::with_capacity(names.len());
    for (c, name) in names.iter().enumerate() {
        if *name == "time" {
            if time_col.replace(c).is_some() {
                return Err(format!("line {hline}: the column time is given twice"));
            }
            continue;
        }
        let var = match vars::lookup(name) {
            Some(v) if v.causality == Causality::Input && v.slot() == Slot::Real => v,
            Some(v) if v.causality == Causality::Input => {
                return Err(format!(
                    "line {hline}, column {}: {name} is an input but not a scalar Real one",
                    c + 1
                ));
            }
            _ => {
                return Err(format!(
                    "line {hline}, column {}: {name:?} is not an input of the FMU (the columns are time and Real inputs such as vehicle.acceleration.x)",
                    c + 1
                ));
            }
        };
        if targets.iter().any(|(_, v)| v.vr == var.vr) {
            return Err(format!("line {hline}: the column {name} is given twice"));
        }
        targets.push((c, var));
        columns.push(var.vr);
    }
    let Some(time_col) = time_col else {
        return Err(format!("line {hline}: there is no column time"));
    };
    let mut time: Vec<f64> = Vec::new();
    let mut data = Vec::new();
    for (n, line) in lines {
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        if fields.len() != names.len() {
            return Err(format!(
                "line {n}: {} fields, but the header names {}",
                fields.len(),
                names.len()
            ));
        }
        let number = |c: usize, what: &str| -> Result<f64, String> {
            match fields[c].parse::<f64>() {
                Ok(x) if x.is_finite() => Ok(x),
                _ => Err(format!(
                    "line {n}, column {} ({what}): {:?} is not a finite number",
                    c + 1,
                    fields[c]
                )),
            }
        };
        let t = number(time_col, "time")?;
        if let Some(&last) = time.last()
            && t <= last
        {
            return Err(format!(
                "line {n}: time {t} does not follow {last}: the times must be strictly increasing"
            ));
        }
        time.push(t);
        for &(c, var) in &targets {
            let x = number(c, var.name)?;
            if !(x >= var.min && x <= var.max) {
                return Err(format!(
                    "line {n}, column {} ({}): {x} is outside [{}, {}] {}",
                    c + 1,
                    var.name,
                    var.min,
                    var.max,
                    var.unit
                ));
            }
            data.push(x);
        }
    }
    if time.is_empty() {
        return Err(format!("no data after the header (line {hline})"));
    }
    Ok(Table {
        columns,
        time,
        data,
    })
}

impl Table {
    /// The checks of [`parse`] again, for a table from a serialised FMU state.
    pub fn check(&self) -> Result<(), String> {
        let n = self.columns.len();
        if self.time.is_empty() || self.data.len() != self.time.len() * n {
            return Err(format!(
                "the preview has {} times and {} values for {n} columns",
                self.time.len(),
                self.data.len()
            ));
        }
        let mut vars = Vec::with_capacity(n);
        for (i, &vr) in self.columns.iter().enumerate() {
            match vars::by_vr(Slot::Real, vr) {
                Some(v) if v.causality == Causality::Input && !self.columns[..i].contains(&vr) => {
                    vars.push(v)
                }
                _ => return Err(format!("the preview's column {vr} is not a Real input")),
            }
        }
        if self.time.iter().any(|t| !t.is_finite()) || self.time.windows(2).any(|w| w[1] <= w[0]) {
            return Err("the preview's times are not finite and strictly increasing".into());
        }
        for row in self.data.chunks(n.max(1)) {
            for (x, v) in row.iter().zip(&vars) {
                if !(x.is_finite() && *x >= v.min && *x <= v.max) {
                    return Err(format!("the preview's {} = {x} is out of range", v.name));
                }
            }
        }
        Ok(())
    }

    /// The rows the pipeline takes: each the start values of every input, with the columns
    /// of the table put in.
    pub fn rows(&self) -> Rows {
        let mut v = Values::defaults();
        let n = self.columns.len();
        let mut inputs = Vec::with_capacity(self.time.len());
        for k in 0..self.time.len() {
            for (j, &vr) in self.columns.iter().enumerate() {
                v.real[vr as usize] = self.data[k * n + j];
            }
            inputs.push(super::inputs_of(&v));
        }
        Rows {
            time: self.time.clone(),
            inputs,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variables::real as R;

    #[test]
    fn a_scenario_file_reads_into_rows_with_the_start_values_elsewhere() {
        let t = parse(
            "\u{feff}time,vehicle.acceleration.x,vehicle.attitude.pitch\r\n0,1.5,0\r\n0.01,2,0.1\r\n\r\n",
        )
        .unwrap();
        assert_eq!(
            t.columns,
            [R::VEHICLE_ACCELERATION_X, R::VEHICLE_ATTITUDE_PITCH]
        );
        assert_eq!(t.time, [0.0, 0.01]);
        let rows = t.rows();
        assert_eq!(rows.inputs.len(), 2);
        assert_eq!(rows.inputs[1].acceleration.x, 2.0);
        assert_eq!(rows.inputs[1].pitch, 0.1);
        // not in the file: the declared start (0 for a rate, the identity quaternion)
        assert_eq!(rows.inputs[1].angular_velocity.z, 0.0);
        assert_eq!(rows.inputs[1].vehicle.quaternion, [1.0, 0.0, 0.0, 0.0]);
        assert!(t.check().is_ok());
    }

    #[test]
    fn the_library_scenarios_are_previews() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
        let mut n = 0;
        for e in std::fs::read_dir(&dir).unwrap() {
            let p = e.unwrap().path();
            if p.extension().is_some_and(|x| x == "csv") {
                let t = read(&p).unwrap_or_else(|e| panic!("{e}"));
                assert_eq!(t.columns.len(), 8, "{}", p.display());
                n += 1;
            }
        }
        assert!(n >= 5);
    }

    #[test]
    fn every_bad_file_is_an_error_naming_its_line() {
        for (text, want) in [
            ("", "empty"),
            ("\n\n", "empty"),
            ("vehicle.acceleration.x\n1\n", "no column time"),
            (
                "time,vehicle.nope\n0,1\n",
                "line 1, column 2: \"vehicle.nope\" is not an input",
            ),
            (
                "time,platform.surge\n0,1\n",
                "\"platform.surge\" is not an input",
            ),
            ("time,mpc.horizon\n0,1\n", "\"mpc.horizon\" is not an input"),
            ("time,mpc.preview.vehicle\n0,1\n", "not a scalar Real"),
            ("time,time\n0,1\n", "time is given twice"),
            (
                "time,vehicle.acceleration.x,vehicle.acceleration.x\n0,1,1\n",
                "vehicle.acceleration.x is given twice",
            ),
            ("time\n", "no data after the header"),
            ("time,vehicle.acceleration.x\n0,1\n1\n", "line 3: 1 fields"),
            ("time,vehicle.acceleration.x\n0,1,2\n", "line 2: 3 fields"),
            (
                "time,vehicle.acceleration.x\n0,x\n",
                "line 2, column 2 (vehicle.acceleration.x)",
            ),
            (
                "time,vehicle.acceleration.x\n0,NaN\n",
                "not a finite number",
            ),
            (
                "time,vehicle.acceleration.x\n0,inf\n",
                "not a finite number",
            ),
            (
                "time,vehicle.acceleration.x\n0,1\n0,1\n",
                "line 3: time 0 does not follow 0",
            ),
            (
                "time,vehicle.acceleration.x\n1,1\n0.5,1\n",
                "strictly increasing",
            ),
            ("time,vehicle.acceleration.x\n0,1e9\n", "outside"),
            ("\"time\",x\n0,1\n", "quoted"),
        ] {
            let e = parse(text).unwrap_err();
            assert!(e.contains(want), "{text:?}: {e}");
        }
        // arbitrary bytes never panic
        let mut seed = 12345u64;
        for _ in 0..2000 {
            let mut s = String::from("time,vehicle.acceleration.x\n");
            for _ in 0..40 {
                seed = seed
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                const ALPHABET: &[u8] = b"0123456789.,-e\n\r ,nNaI+";
                s.push(ALPHABET[(seed >> 33) as usize % ALPHABET.len()] as char);
            }
            let _ = parse(&s);
        }
    }

    #[test]
    fn paths_resolve_in_the_resources_folder_unless_absolute() {
        let r = Path::new("/fmu/resources");
        assert_eq!(
            resolve("p.csv", Some(r)).unwrap(),
            PathBuf::from("/fmu/resources/p.csv")
        );
        assert_eq!(
            resolve("/data/p.csv", Some(r)).unwrap(),
            PathBuf::from("/data/p.csv")
        );
        assert!(
            resolve("p.csv", None)
                .unwrap_err()
                .contains("absolute path")
        );
        let e = read(Path::new("/nonexistent/preview.csv")).unwrap_err();
        assert!(e.contains("cannot read /nonexistent/preview.csv"), "{e}");
    }
}
