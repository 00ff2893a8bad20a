//! Turns `modelDescription/` — the one description people edit — into everything else, with
//! the typed model description of the `modeldesc` crate:
//!
//! - `$OUT_DIR/modelDescription.xml` and `$OUT_DIR/fmi3/modelDescription.xml`, the packed
//!   FMI 2.0 and FMI 3.0 descriptions (GUID / instantiationToken, value references, display
//!   units, descriptions with sources, the ModelStructure; docs/fmi-conformance.md §1.11);
//! - `$OUT_DIR/variables.rs`, the table the Rust code uses (`src/variables.rs` includes it):
//!   value references, variable names, enumeration values.
//!
//! A description that breaks a rule fails the build with the file and the variable's name.
//! The GUID is a content hash of the description, so it changes exactly when the interface
//! changes.

use std::path::{Path, PathBuf};

/// The UTC time of the build's source: SOURCE_DATE_EPOCH, else the last commit, else 1970.
fn generation_time() -> String {
    let secs = std::env::var("SOURCE_DATE_EPOCH")
        .ok()
        .and_then(|s| s.trim().parse::<i64>().ok())
        .or_else(|| {
            let out = std::process::Command::new("git")
                .args(["log", "-1", "--format=%ct"])
                .output()
                .ok()?;
            String::from_utf8(out.stdout).ok()?.trim().parse().ok()
        })
        .unwrap_or(0);
    modeldesc::date_time(secs)
}

fn main() {
    println!("cargo:rerun-if-changed=modelDescription/model.xml");
    println!("cargo:rerun-if-changed=modelDescription/variables");
    println!("cargo:rerun-if-env-changed=SOURCE_DATE_EPOCH");
    let (d, files) =
        modeldesc::load(Path::new("modelDescription")).unwrap_or_else(|e| panic!("{e}"));
    for f in files {
        println!("cargo:rerun-if-changed={}", f.display());
    }
    let version = env!("CARGO_PKG_VERSION");
    let guid = modeldesc::guid(&d, version);
    let date = generation_time();
    let out = PathBuf::from(std::env::var("OUT_DIR").expect("cargo sets OUT_DIR"));
    std::fs::create_dir_all(out.join("fmi3")).expect("OUT_DIR is writable");
    let write = |name: &str, text: String| {
        std::fs::write(out.join(name), text).unwrap_or_else(|e| panic!("{name}: {e}"))
    };
    write(
        "modelDescription.xml",
        modeldesc::fmi2::write(&d, &guid, &date, version),
    );
    write(
        "fmi3/modelDescription.xml",
        modeldesc::fmi3::write(&d, &guid, &date, version),
    );
    write(
        "variables.rs",
        modeldesc::generate::rust(
            &d,
            &guid,
            "modelDescription.xml",
            "fmi3/modelDescription.xml",
        ),
    );
}
