//! `cargo xtask fmu`: the release build, its checks, and the `.fmu` archive.

use crate::{cargo, root};
use motion_cueing::fmi3::FMI3_FUNCTIONS;
use motion_cueing::variables::{self as vars, Causality, Kind, VARIABLES};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

/// The 34 common and co-simulation functions of FMI 2.0: exactly what the library exports.
pub const FMI2_CS_FUNCTIONS: [&str; 34] = [
    "fmi2CancelStep",
    "fmi2DeSerializeFMUstate",
    "fmi2DoStep",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2FreeFMUstate",
    "fmi2FreeInstance",
    "fmi2GetBoolean",
    "fmi2GetBooleanStatus",
    "fmi2GetDirectionalDerivative",
    "fmi2GetFMUstate",
    "fmi2GetInteger",
    "fmi2GetIntegerStatus",
    "fmi2GetReal",
    "fmi2GetRealOutputDerivatives",
    "fmi2GetRealStatus",
    "fmi2GetStatus",
    "fmi2GetString",
    "fmi2GetStringStatus",
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2Instantiate",
    "fmi2Reset",
    "fmi2SerializeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SetBoolean",
    "fmi2SetDebugLogging",
    "fmi2SetFMUstate",
    "fmi2SetInteger",
    "fmi2SetReal",
    "fmi2SetRealInputDerivatives",
    "fmi2SetString",
    "fmi2SetupExperiment",
    "fmi2Terminate",
];

/// Builds the release library and returns (library path, build-script OUT_DIR).
fn release_build() -> Result<(PathBuf, PathBuf), String> {
    let mut cmd = cargo();
    cmd.args([
        "build",
        "--release",
        "--package",
        "motion_cueing",
        "--lib",
        "--message-format=json",
    ])
    .current_dir(root());
    if let Some(epoch) = crate::cross::source_date_epoch() {
        cmd.env("SOURCE_DATE_EPOCH", epoch);
    }
    eprintln!("xtask: running cargo build --release --package motion_cueing --lib");
    let out = cmd
        .stderr(std::process::Stdio::inherit())
        .output()
        .map_err(|e| e.to_string())?;
    if !out.status.success() {
        return Err("cargo build --release failed".into());
    }
    let text = String::from_utf8_lossy(&out.stdout);
    let field = |line: &str, key: &str| -> Option<String> {
        let start = line.find(&format!("\"{key}\":\""))? + key.len() + 4;
        Some(line[start..start + line[start..].find('"')?].to_string())
    };
    let out_dir = text
        .lines()
        .filter(|l| {
            l.contains("\"reason\":\"build-script-executed\"") && l.contains("motion_cueing")
        })
        .find_map(|l| field(l, "out_dir"))
        .ok_or("no build-script output directory in cargo's messages")?;
    let lib = root().join("target/release/libmotion_cueing.so");
    Ok((lib, PathBuf::from(out_dir)))
}

/// The symbols a library exports, read in its own format with the `object` crate.
pub fn exported_symbols(lib: &Path) -> Result<Vec<String>, String> {
    let data = std::fs::read(lib).map_err(|e| format!("{}: {e}", lib.display()))?;
    crate::cross::inspect(&data)
        .map(|i| i.exports)
        .map_err(|e| format!("{}: {e}", lib.display()))
}

/// Everything the library must export: the FMI 2.0 and the FMI 3.0 functions (one binary
/// serves both FMUs), sorted.
pub fn exported_functions() -> Vec<&'static str> {
    let mut v: Vec<&str> = FMI2_CS_FUNCTIONS
        .iter()
        .chain(FMI3_FUNCTIONS.iter())
        .copied()
        .collect();
    v.sort_unstable();
    v
}

/// The FMI standards packed, each with its archive path, description, binary folder and
/// icon location (FMI 2.0 §2.3: `model.png`; FMI 3.0 §2.5: `terminalsAndIcons/icon.png`).
struct Standard {
    name: &'static str,
    fmu_dir: &'static str,
    description: &'static str,
    binaries: &'static str,
    icon: &'static str,
    /// The attribute of the description that carries the GUID.
    token_attribute: &'static str,
}

const STANDARDS: [Standard; 2] = [
    Standard {
        name: "FMI 2.0",
        fmu_dir: "target/fmu",
        description: "modelDescription.xml",
        binaries: "binaries/linux64",
        icon: "model.png",
        token_attribute: "guid",
    },
    Standard {
        name: "FMI 3.0",
        fmu_dir: "target/fmu/fmi3",
        description: "fmi3/modelDescription.xml",
        binaries: "binaries/x86_64-linux",
        icon: "terminalsAndIcons/icon.png",
        token_attribute: "instantiationToken",
    },
];

/// Builds the library once and packs it into `target/fmu/MotionCueing.fmu` (FMI 2.0) and
/// `target/fmu/fmi3/MotionCueing.fmu` (FMI 3.0); returns the path of the FMI 2.0 FMU.
pub fn build() -> Result<PathBuf, String> {
    let (lib, out_dir) = release_build()?;
    let syms = exported_symbols(&lib)?;
    let want = exported_functions();
    if syms != want {
        let extra: Vec<_> = syms
            .iter()
            .filter(|s| !want.contains(&s.as_str()))
            .collect();
        let missing: Vec<_> = want
            .iter()
            .filter(|s| !syms.contains(&s.to_string()))
            .collect();
        return Err(format!(
            "exported symbols differ from the {} FMI 2.0 and {} FMI 3.0 functions: extra {extra:?}, missing {missing:?}",
            FMI2_CS_FUNCTIONS.len(),
            FMI3_FUNCTIONS.len()
        ));
    }
    let binary = std::fs::read(&lib).map_err(|e| e.to_string())?;
    let licenses = crate::cross::toolchain_licenses(false)?;
    let mut paths = Vec::new();
    for std_ in &STANDARDS {
        let (xml, token) = description(std_, &out_dir)?;
        if !binary.windows(token.len()).any(|w| w == token.as_bytes()) {
            return Err(format!(
                "the library does not contain the {} {token} of its {} description",
                std_.token_attribute, std_.name
            ));
        }
        let name = format!("{}/{}.so", std_.binaries, vars::MODEL_IDENTIFIER);
        paths.push(pack(std_, &xml, &[(name, binary.clone())], &licenses)?);
    }
    Ok(paths.swap_remove(0))
}

/// The description of `std_` from the build script's output, checked: its GUID (FMI 3.0: its
/// instantiation token, the same value) is the one the xtask was built with.
fn description(std_: &Standard, out_dir: &Path) -> Result<(String, String), String> {
    let xml = std::fs::read_to_string(out_dir.join(std_.description))
        .map_err(|e| format!("{}: {e}", std_.description))?;
    let key = format!("{}=\"", std_.token_attribute);
    let token = xml
        .split(key.as_str())
        .nth(1)
        .and_then(|s| s.split('"').next())
        .ok_or_else(|| {
            format!(
                "no {} in the {} description",
                std_.token_attribute, std_.name
            )
        })?
        .to_string();
    if token != vars::GUID {
        return Err(format!(
            "xtask was built from another interface ({}) than the library ({token}); rebuild",
            vars::GUID
        ));
    }
    Ok((xml, token))
}

/// `cargo xtask fmu --all-platforms`: the library of every platform of [`crate::cross`],
/// each checked in its own format (both standards' functions exported, the GUID inside,
/// system libraries only), packed into the FMI 2.0 FMU (linux64, win64, and darwin64 as the
/// universal dylib of the two macOS slices) and the FMI 3.0 FMU (x86_64-linux,
/// aarch64-linux, x86_64-windows, x86_64-darwin, aarch64-darwin); returns the FMI 2.0 path.
pub fn build_all_platforms() -> Result<PathBuf, String> {
    use crate::cross;
    // The native build gives the descriptions of this source (and checks them).
    let (_, out_dir) = release_build()?;
    let (xml2, guid) = description(&STANDARDS[0], &out_dir)?;
    let (xml3, _) = description(&STANDARDS[1], &out_dir)?;
    let exports = exported_functions();
    let built = cross::build_all()?;
    cross::keep_binaries(&built)?;
    let (mut fmi2, mut fmi3) = (Vec::new(), Vec::new());
    for (p, data) in &built {
        eprintln!(
            "xtask: {} (FMI 3.0 folder {})",
            cross::check_binary(p.triple, data, &exports, &guid, p.macos_min)?,
            p.fmi3
        );
        if let Some(folder) = p.fmi2 {
            fmi2.push((
                format!("binaries/{folder}/{}", p.fmu_file_name()),
                data.clone(),
            ));
        }
        fmi3.push((
            format!("binaries/{}/{}", p.fmi3, p.fmu_file_name()),
            data.clone(),
        ));
    }
    let slices: Vec<PathBuf> = built
        .iter()
        .filter(|(p, _)| p.is_macos())
        .map(|(p, _)| p.cargo_output())
        .collect();
    let slice_refs: Vec<&Path> = slices.iter().map(|p| p.as_path()).collect();
    let fat = cross::universal_dylib(&slice_refs)?;
    let thin = cross::fat_slices(&fat).ok_or("llvm-lipo did not write a universal Mach-O")?;
    if thin.len() != slices.len() {
        return Err(format!(
            "the universal dylib has {} slices, expected {}",
            thin.len(),
            slices.len()
        ));
    }
    for (i, t) in thin.iter().enumerate() {
        cross::check_binary(&format!("darwin64 slice {i}"), t, &exports, &guid, None)?;
    }
    fmi2.push((
        format!("binaries/darwin64/{}.dylib", vars::MODEL_IDENTIFIER),
        fat,
    ));
    let extra = cross::toolchain_licenses(true)?;
    let path = pack(&STANDARDS[0], &xml2, &fmi2, &extra)?;
    pack(&STANDARDS[1], &xml3, &fmi3, &extra)?;
    Ok(path)
}

/// Writes the FMU of `std_`: the description, icon, `binaries` (path in the archive, bytes),
/// documentation, presets and licenses (ours, the crates', then `extra_licenses`), with
/// fixed dates so the same inputs give the same archive.
fn pack(
    std_: &Standard,
    xml: &str,
    binaries: &[(String, Vec<u8>)],
    extra_licenses: &[(String, String)],
) -> Result<PathBuf, String> {
    let dir = root().join(std_.fmu_dir);
    std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    let path = dir.join(format!("{}.fmu", vars::MODEL_IDENTIFIER));
    let file = std::fs::File::create(&path).map_err(|e| e.to_string())?;
    let mut zip = ZipWriter::new(file);
    let opts = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .last_modified_time(DateTime::default())
        .unix_permissions(0o644);
    let mut add = |name: &str, data: &[u8], mode: u32| -> Result<(), String> {
        zip.start_file(name, opts.unix_permissions(mode))
            .map_err(|e| e.to_string())?;
        zip.write_all(data).map_err(|e| e.to_string())
    };
    add("modelDescription.xml", xml.as_bytes(), 0o644)?;
    add(std_.icon, &crate::png::icon(), 0o644)?;
    for (name, data) in binaries {
        add(name, data, 0o755)?;
    }
    add(
        "documentation/index.html",
        documentation(xml)?.as_bytes(),
        0o644,
    )?;
    for (name, data) in presets()? {
        add(&format!("resources/{name}"), &data, 0o644)?;
    }
    for (name, text) in licenses()?.iter().chain(extra_licenses) {
        add(
            &format!("documentation/licenses/{name}"),
            text.as_bytes(),
            0o644,
        )?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    Ok(path)
}

/// The parameter presets of `presets/` (SSP parameter-value files, `*.ssv`), sorted by name,
/// for the FMU's `resources/`: `paper.ssv` (the paper's values) and one per platform tuning.
fn presets() -> Result<Vec<(String, Vec<u8>)>, String> {
    let dir = root().join("presets");
    let mut out = Vec::new();
    for entry in std::fs::read_dir(&dir).map_err(|e| format!("{}: {e}", dir.display()))? {
        let path = entry.map_err(|e| e.to_string())?.path();
        if path.extension().and_then(|e| e.to_str()) == Some("ssv") {
            let name = path.file_name().unwrap().to_string_lossy().into_owned();
            let data = std::fs::read(&path).map_err(|e| format!("{}: {e}", path.display()))?;
            out.push((name, data));
        }
    }
    out.sort();
    if !out.iter().any(|(n, _)| n == "paper.ssv") {
        return Err(format!(
            "{} has no paper.ssv (python tools/ssp.py paper writes it)",
            dir.display()
        ));
    }
    Ok(out)
}

fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The attributes of the `<fmiModelDescription>` element of `xml`, XML-unescaped.
fn model_attributes(xml: &str) -> Vec<(String, String)> {
    let mut reader = quick_xml::Reader::from_str(xml);
    loop {
        match reader.read_event() {
            Ok(quick_xml::events::Event::Start(e)) | Ok(quick_xml::events::Event::Empty(e))
                if e.name().as_ref() == "fmiModelDescription" =>
            {
                return e
                    .attributes()
                    .filter_map(Result::ok)
                    .filter_map(|a| {
                        let value = a
                            .normalized_value(quick_xml::XmlVersion::Implicit1_0)
                            .ok()?
                            .into_owned();
                        Some((a.key.as_ref().to_string(), value))
                    })
                    .collect();
            }
            Ok(quick_xml::events::Event::Eof) | Err(_) => return Vec::new(),
            _ => {}
        }
    }
}

/// The "Conventions" section of docs/interface.md (between its `conventions begin` and
/// `conventions end` markers) as HTML, so that the FMU's page and the docs share one text.
fn conventions() -> Result<String, String> {
    let path = root().join("docs/interface.md");
    let page = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let section = page
        .split("<!-- conventions begin")
        .nth(1)
        .and_then(|s| s.split_once("-->"))
        .map(|(_, s)| s)
        .and_then(|s| s.split("<!-- conventions end -->").next())
        .ok_or_else(|| format!("{}: no conventions begin/end markers", path.display()))?;
    // Links between the docs pages do not exist inside the FMU: keep their text only.
    let parser = pulldown_cmark::Parser::new_ext(section, pulldown_cmark::Options::ENABLE_TABLES)
        .filter(|e| {
            !matches!(
                e,
                pulldown_cmark::Event::Start(pulldown_cmark::Tag::Link { .. })
                    | pulldown_cmark::Event::End(pulldown_cmark::TagEnd::Link)
            )
        });
    let mut html = String::new();
    pulldown_cmark::html::push_html(&mut html, parser);
    let figure = root().join("docs/figures/axes.svg");
    let svg = std::fs::read_to_string(&figure).map_err(|e| format!("{}: {e}", figure.display()))?;
    let svg = svg
        .find("<svg")
        .map(|i| &svg[i..])
        .ok_or_else(|| format!("{}: not an SVG", figure.display()))?;
    html.push_str("<figure>");
    html.push_str(svg);
    html.push_str("<figcaption>The ISO 8855 and aerospace axes (docs/figures/axes.svg)</figcaption></figure>\n");
    Ok(html)
}

/// `documentation/index.html`, generated from the same sources as docs/interface.md: the
/// variable table of this build (modelDescription/) and the conventions section of the page.
fn documentation(xml: &str) -> Result<String, String> {
    let attrs = model_attributes(xml);
    let attr = |k: &str| {
        attrs
            .iter()
            .find(|(key, _)| key == k)
            .map(|(_, v)| v.clone())
            .unwrap_or_default()
    };
    let mut h = String::new();
    h.push_str("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>MotionCueing FMU</title>\n");
    h.push_str("<style>body{font-family:sans-serif;max-width:70em;margin:2em auto}table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:2px 6px;font-size:90%;vertical-align:top}th{background:#eee}figure svg{max-width:100%;height:auto}</style></head><body>\n");
    h.push_str("<h1>MotionCueing</h1>\n");
    h.push_str(&format!("<p>{}</p>\n", html_escape(&attr("description"))));
    h.push_str(&format!(
        "<p>FMI {} Co-Simulation, version {}, GUID <code>{}</code>, generated {}.</p>\n",
        html_escape(&attr("fmiVersion")),
        html_escape(&attr("version")),
        html_escape(vars::GUID),
        html_escape(&attr("generationDateAndTime"))
    ));
    h.push_str(
        "<h2>What it does</h2>\n<p>Each communication step takes the vehicle's acceleration and angular velocity at the driver's head, \
         runs the selected motion-cueing algorithm (parameter <code>algorithm</code>) and returns platform positions and attitudes \
         that stay inside the platform envelope (<code>platform.limit.*</code>). A model of the driver's central nervous system \
         (vestibular organs and a Merfeld-type observer) runs on the vehicle's motion and on the motion the platform produces, so \
         every algorithm can be judged by what the driver would perceive (<code>perception.*</code>, including the \
         vestibulo-ocular reflex). Vectors are in the axes chosen by <code>frame</code>; angles are in radians on the wire and \
         displayed in degrees.</p>\n",
    );
    h.push_str(&conventions()?);
    h.push_str("<h2>Variables</h2>\n<table><tr><th>name</th><th>causality</th><th>variability</th><th>type</th><th>unit</th><th>start</th><th>min</th><th>max</th><th>description</th></tr>\n");
    for v in VARIABLES.iter() {
        let num = |x: f64| {
            if x.is_finite() {
                format!("{x}")
            } else {
                String::new()
            }
        };
        let start = match (v.kind, v.causality) {
            (_, Causality::Output) => String::new(),
            (Kind::Boolean, _) => (v.start != 0.0).to_string(),
            _ => num(v.start),
        };
        h.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{:?}</td><td>{:?}</td><td>{:?}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            html_escape(v.name),
            v.causality,
            v.variability,
            v.kind,
            html_escape(v.unit),
            start,
            num(v.min),
            num(v.max),
            html_escape(v.description)
        ));
    }
    h.push_str("</table>\n<h2>Licenses</h2><p>See <code>licenses/</code>: the FMU's own license and those of the Rust crates compiled into the binary.</p>\n</body></html>\n");
    Ok(h)
}

/// Our license and the license files of every crate linked into the library.
fn licenses() -> Result<Vec<(String, String)>, String> {
    let mut out = vec![(
        "license.txt".to_string(),
        std::fs::read_to_string(root().join("LICENSE")).map_err(|e| e.to_string())?,
    )];
    let tree = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()))
        .args([
            "tree",
            "--package",
            "motion_cueing",
            "--edges",
            "normal",
            "--prefix",
            "none",
            "--format",
            "{p}|{l}",
            "--offline",
        ])
        .current_dir(root())
        .output()
        .map_err(|e| e.to_string())?;
    let text = String::from_utf8_lossy(&tree.stdout);
    let registry = dirs_registry();
    let mut seen = std::collections::BTreeSet::new();
    let mut summary = String::from(
        "Rust crates compiled into the binaries (binaries/*/MotionCueing.*), with their licenses (the Rust standard library: rust-std/):\n\n",
    );
    for line in text.lines() {
        let (pkg, license) = line.split_once('|').unwrap_or((line, ""));
        let mut parts = pkg.split_whitespace();
        let (Some(name), Some(ver)) = (parts.next(), parts.next()) else {
            continue;
        };
        if name == "motion_cueing"
            || !seen.insert(format!("{name}-{}", ver.trim_start_matches('v')))
        {
            continue;
        }
        let crate_dir = format!("{name}-{}", ver.trim_start_matches('v'));
        summary.push_str(&format!("{crate_dir}: {license}\n"));
        for reg in &registry {
            let d = reg.join(&crate_dir);
            if let Ok(entries) = std::fs::read_dir(&d) {
                let mut files: Vec<_> = entries.filter_map(|e| e.ok()).map(|e| e.path()).collect();
                files.sort();
                for f in files {
                    let fname = f.file_name().unwrap().to_string_lossy().to_string();
                    let upper = fname.to_ascii_uppercase();
                    if (upper.starts_with("LICENSE") || upper.starts_with("COPYING"))
                        && let Ok(t) = std::fs::read_to_string(&f)
                    {
                        out.push((format!("{crate_dir}/{fname}"), t));
                    }
                }
                break;
            }
        }
    }
    out.push(("dependencies.txt".into(), summary));
    Ok(out)
}

/// The folders of the local crates.io source cache.
fn dirs_registry() -> Vec<PathBuf> {
    let home = std::env::var("CARGO_HOME")
        .map(PathBuf::from)
        .unwrap_or_else(|_| {
            PathBuf::from(std::env::var("HOME").unwrap_or_default()).join(".cargo")
        });
    std::fs::read_dir(home.join("registry/src"))
        .map(|r| r.filter_map(|e| e.ok()).map(|e| e.path()).collect())
        .unwrap_or_default()
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_function_list_has_34_unique_sorted_names() {
        let mut v = super::FMI2_CS_FUNCTIONS.to_vec();
        v.sort();
        v.dedup();
        assert_eq!(v.len(), 34);
        assert_eq!(v, super::FMI2_CS_FUNCTIONS.to_vec());
    }

    #[test]
    fn the_fmi3_function_list_has_75_unique_sorted_names() {
        let mut v = super::FMI3_FUNCTIONS.to_vec();
        v.sort();
        v.dedup();
        assert_eq!(v.len(), 75);
        assert_eq!(v, super::FMI3_FUNCTIONS.to_vec());
        assert!(v.iter().all(|f| f.starts_with("fmi3")));
    }
}
