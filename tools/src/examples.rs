//! `cargo xtask examples`: the example vehicle FMU and the co-simulations of `examples/`.
//!
//! - `target/examples/Vehicle.fmu`: the single-track vehicle of `examples/vehicle-fmu`
//!   (release build, the 34 FMI 2.0 CS functions checked like MotionCueing's);
//! - `target/examples/vehicle-cosim/VehicleCueing.ssp`: `examples/vehicle-cosim/SystemStructure.ssd`
//!   with both FMUs in `resources/` (SSP 1.0), which fmpy's `simulate_ssp` runs;
//! - `target/examples/vehicle-cosim/osp/`: `OspSystemStructure.xml` beside both FMUs, the
//!   same system for OSP libcosim.
//!
//! The FMUs are build products; only the system descriptions are committed. The `.ssp` file
//! is a zip of the committed `SystemStructure.ssd` and the two built FMUs, so it is a build
//! product too: this command writes it and prints where.

use crate::fmu::{FMI2_CS_FUNCTIONS, exported_symbols};
use crate::{cargo, root, run};
use std::io::Write;
use std::path::{Path, PathBuf};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

/// A zip archive of (name, bytes, unix mode) entries, with fixed dates.
fn zip(path: &Path, entries: &[(&str, &[u8], u32)]) -> Result<(), String> {
    let file = std::fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = ZipWriter::new(file);
    let opts = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .last_modified_time(DateTime::default());
    for (name, data, mode) in entries {
        zip.start_file(*name, opts.unix_permissions(*mode))
            .map_err(|e| e.to_string())?;
        zip.write_all(data).map_err(|e| e.to_string())?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    Ok(())
}

fn read_text(p: &Path) -> Result<String, String> {
    std::fs::read_to_string(p).map_err(|e| format!("{}: {e}", p.display()))
}

/// Builds and packs `target/examples/Vehicle.fmu`.
fn vehicle_fmu() -> Result<PathBuf, String> {
    run(cargo().args(["build", "--release", "--package", "vehicle_fmu", "--lib"]))?;
    let lib = root().join("target/release/libvehicle_fmu.so");
    let syms = exported_symbols(&lib)?;
    if syms != FMI2_CS_FUNCTIONS {
        return Err(format!(
            "{}: exported symbols differ from the 34 FMI 2.0 CS functions: {syms:?}",
            lib.display()
        ));
    }
    let binary = std::fs::read(&lib).map_err(|e| e.to_string())?;
    // Committed, and checked against the crate's variable table by its own test.
    let xml = read_text(&root().join("examples/vehicle-fmu/modelDescription.xml"))?;
    let guid = xml
        .split("guid=\"")
        .nth(1)
        .and_then(|s| s.split('"').next())
        .ok_or("examples/vehicle-fmu/modelDescription.xml has no guid")?;
    if !binary.windows(guid.len()).any(|w| w == guid.as_bytes()) {
        return Err(format!(
            "{}: the GUID {guid} is not in the library",
            lib.display()
        ));
    }
    let dir = root().join("target/examples");
    std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    let path = dir.join("Vehicle.fmu");
    let so = "binaries/linux64/Vehicle.so";
    zip(
        &path,
        &[
            ("modelDescription.xml", xml.as_bytes(), 0o644),
            (so, &binary, 0o755),
        ],
    )?;
    Ok(path)
}

/// Builds both FMUs and the two co-simulation packages; returns `target/examples`.
pub fn build() -> Result<PathBuf, String> {
    let cueing = crate::fmu::build()?;
    let vehicle = vehicle_fmu()?;
    let read = |p: &Path| std::fs::read(p).map_err(|e| format!("{}: {e}", p.display()));
    let (cueing_bytes, vehicle_bytes) = (read(&cueing)?, read(&vehicle)?);
    let src = root().join("examples/vehicle-cosim");
    let out = root().join("target/examples/vehicle-cosim");
    std::fs::create_dir_all(out.join("osp")).map_err(|e| e.to_string())?;
    let ssd = read(&src.join("SystemStructure.ssd"))?;
    zip(
        &out.join("VehicleCueing.ssp"),
        &[
            ("SystemStructure.ssd", &ssd, 0o644),
            ("resources/Vehicle.fmu", &vehicle_bytes, 0o644),
            ("resources/MotionCueing.fmu", &cueing_bytes, 0o644),
        ],
    )?;
    let osp = out.join("osp");
    std::fs::copy(
        src.join("OspSystemStructure.xml"),
        osp.join("OspSystemStructure.xml"),
    )
    .map_err(|e| e.to_string())?;
    std::fs::write(osp.join("Vehicle.fmu"), &vehicle_bytes).map_err(|e| e.to_string())?;
    std::fs::write(osp.join("MotionCueing.fmu"), &cueing_bytes).map_err(|e| e.to_string())?;
    println!("wrote {}", vehicle.display());
    println!(
        "wrote {} (SSP: SystemStructure.ssd with both FMUs)",
        out.join("VehicleCueing.ssp").display()
    );
    println!(
        "wrote {} (OspSystemStructure.xml beside both FMUs, for libcosim)",
        osp.display()
    );
    Ok(root().join("target/examples"))
}
