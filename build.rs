//! Turns `modelDescription/` — the one description people edit — into everything else:
//!
//! - `$OUT_DIR/modelDescription.xml`, the packed FMI 2.0 description, with the GUID, value
//!   references, display units, descriptions with sources, and a ModelStructure computed by
//!   the rules of FMI 2.0 §2.2.8 (docs/fmi-conformance.md §1.11);
//! - `$OUT_DIR/variables.rs`, the value-reference table the Rust code uses (`src/variables.rs`
//!   includes it).
//!
//! It checks the description first (names, causality/variability pairs, start values and
//! ranges, units, enumerations) and fails the build with the variable's name on any error.
//! The GUID is a content hash of the generated description, so it changes exactly when the
//! interface changes. Value references are assigned per base type in declaration order.

use quick_xml::Reader;
use quick_xml::escape::escape;
use quick_xml::events::Event;
use std::fmt::Write as _;
use std::path::Path;

/// A parsed XML element (text and comments are not needed).
#[derive(Clone, Debug)]
struct Element {
    name: String,
    attrs: Vec<(String, String)>,
    children: Vec<Element>,
}

impl Element {
    fn attr(&self, key: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }
    fn child(&self, name: &str) -> Option<&Element> {
        self.children.iter().find(|c| c.name == name)
    }
    /// Re-serialises the element in FMI syntax, indented.
    fn write(&self, out: &mut String, indent: usize) {
        let pad = " ".repeat(indent);
        let _ = write!(out, "{pad}<{}", self.name);
        for (k, v) in &self.attrs {
            let _ = write!(out, " {k}=\"{}\"", escape(v.as_str()));
        }
        if self.children.is_empty() {
            out.push_str("/>\n");
        } else {
            out.push_str(">\n");
            for c in &self.children {
                c.write(out, indent + 2);
            }
            let _ = writeln!(out, "{pad}</{}>", self.name);
        }
    }
}

fn parse(path: &Path) -> Element {
    let text =
        std::fs::read_to_string(path).unwrap_or_else(|e| fail(&format!("{}: {e}", path.display())));
    let mut reader = Reader::from_str(&text);
    let mut stack: Vec<Element> = vec![Element {
        name: String::new(),
        attrs: vec![],
        children: vec![],
    }];
    loop {
        let ev = reader
            .read_event()
            .unwrap_or_else(|e| fail(&format!("{}: {e}", path.display())));
        let open = |e: &quick_xml::events::BytesStart| Element {
            name: e.name().as_ref().to_string(),
            attrs: e
                .attributes()
                .map(|a| {
                    let a = a.unwrap_or_else(|e| fail(&format!("{}: {e}", path.display())));
                    let v = a
                        .normalized_value(quick_xml::XmlVersion::Implicit1_0)
                        .unwrap_or_else(|e| fail(&format!("{}: {e}", path.display())));
                    (a.key.as_ref().to_string(), v.into_owned())
                })
                .collect(),
            children: vec![],
        };
        match ev {
            Event::Start(e) => stack.push(open(&e)),
            Event::Empty(e) => {
                let el = open(&e);
                stack.last_mut().unwrap().children.push(el);
            }
            Event::End(_) => {
                let el = stack.pop().unwrap();
                stack.last_mut().unwrap().children.push(el);
            }
            Event::Eof => break,
            _ => {}
        }
    }
    let mut root = stack.pop().unwrap();
    root.children
        .pop()
        .unwrap_or_else(|| fail(&format!("{}: empty document", path.display())))
}

fn fail(msg: &str) -> ! {
    panic!("modelDescription/: {msg}");
}

/// One declared variable.
#[derive(Clone, Debug)]
struct Var {
    kind: &'static str, // Real, Integer, Boolean, Enumeration
    name: String,
    causality: String,
    variability: String,
    initial: Option<&'static str>,
    start: Option<String>,
    min: Option<String>,
    max: Option<String>,
    unit: Option<String>,
    declared_type: Option<String>,
    description: String,
    vr: u32,
    file: String,
    /// The items (name, value) of an Enumeration, and of its Integer alias.
    items: Vec<(String, i64)>,
    /// For a generated Integer alias: the name of the Enumeration it stands for.
    alias_of: Option<String>,
}

/// The suffix of the Integer alias generated for every Enumeration parameter and input:
/// `algorithm` → `algorithmCode` (see model.xml, "Integer aliases").
const ALIAS_SUFFIX: &str = "Code";

/// The Integer alias of an Enumeration variable, for importers that cannot set Enumerations
/// (OSP libcosim ignores them, libcosim issue 246). Its value 0 (the start) leaves the choice
/// to the Enumeration; an item's value chooses that item and overrides the Enumeration.
fn alias(e: &Var, vr: u32) -> Var {
    let listed: Vec<String> = e.items.iter().map(|(n, v)| format!("{v} {n}")).collect();
    let max = e.items.iter().map(|(_, v)| *v).max().unwrap_or(0);
    Var {
        kind: "Integer",
        name: format!("{}{ALIAS_SUFFIX}", e.name),
        causality: e.causality.clone(),
        variability: e.variability.clone(),
        initial: e.initial,
        start: Some("0".into()),
        min: Some("0".into()),
        max: Some(max.to_string()),
        unit: None,
        declared_type: None,
        description: format!(
            "Integer alias of the Enumeration {} for importers without Enumeration support: 0 (default) leaves the choice to {}; {} choose and override it",
            e.name,
            e.name,
            listed.join(", ")
        ),
        vr,
        file: e.file.clone(),
        items: e.items.clone(),
        alias_of: Some(e.name.clone()),
    }
}

fn valid_structured_name(name: &str) -> bool {
    !name.is_empty()
        && name.split('.').all(|seg| {
            let mut ch = seg.chars();
            matches!(ch.next(), Some(c) if c.is_ascii_alphabetic() || c == '_')
                && ch.all(|c| c.is_ascii_alphanumeric() || c == '_')
        })
}

/// `vehicle.angularVelocity.x` → `VEHICLE_ANGULAR_VELOCITY_X`.
fn const_name(name: &str) -> String {
    let mut out = String::new();
    let mut prev_lower = false;
    for c in name.chars() {
        if c == '.' {
            out.push('_');
            prev_lower = false;
        } else if c.is_ascii_uppercase() {
            if prev_lower {
                out.push('_');
            }
            out.push(c);
            prev_lower = false;
        } else {
            out.push(c.to_ascii_uppercase());
            prev_lower = c.is_ascii_lowercase() || c.is_ascii_digit();
        }
    }
    out
}

/// FNV-1a, 64 bit, with a chosen offset basis: two of them make the 128-bit GUID.
fn fnv1a(data: &[u8], basis: u64) -> u64 {
    let mut h = basis;
    for &b in data {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// Days since 1970-01-01 to a civil date (H. Hinnant's algorithm).
fn civil(days: i64) -> (i64, u32, u32) {
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = (doy - (153 * mp + 2) / 5 + 1) as u32;
    let m = if mp < 10 { mp + 3 } else { mp - 9 } as u32;
    (yoe + era * 400 + i64::from(m <= 2), m, d)
}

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
    let (y, m, d) = civil(secs.div_euclid(86_400));
    let s = secs.rem_euclid(86_400);
    format!(
        "{y:04}-{m:02}-{d:02}T{:02}:{:02}:{:02}Z",
        s / 3600,
        s / 60 % 60,
        s % 60
    )
}

fn main() {
    let dir = Path::new("modelDescription");
    println!("cargo:rerun-if-changed=modelDescription");
    println!("cargo:rerun-if-env-changed=SOURCE_DATE_EPOCH");
    let model = parse(&dir.join("model.xml"));
    let mut files: Vec<_> = std::fs::read_dir(dir.join("variables"))
        .unwrap_or_else(|e| fail(&format!("variables/: {e}")))
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "xml"))
        .collect();
    files.sort();

    // Units, enumerations and log categories that the variables may refer to.
    let units: Vec<&Element> = model
        .child("UnitDefinitions")
        .map(|u| u.children.iter().collect())
        .unwrap_or_default();
    let unit_names: Vec<&str> = units.iter().filter_map(|u| u.attr("name")).collect();
    let types = model.child("TypeDefinitions");
    let enum_items = |ty: &str| -> Option<Vec<(String, i64)>> {
        let st = types?
            .children
            .iter()
            .find(|t| t.attr("name") == Some(ty))?;
        Some(
            st.child("Enumeration")?
                .children
                .iter()
                .map(|i| {
                    (
                        i.attr("name").unwrap_or("").to_string(),
                        i.attr("value").unwrap_or("0").parse().unwrap_or(0),
                    )
                })
                .collect(),
        )
    };
    let categories: Vec<String> = model
        .child("LogCategories")
        .map(|c| {
            c.children
                .iter()
                .filter_map(|e| e.attr("name").map(String::from))
                .collect()
        })
        .unwrap_or_default();

    // Variables, checked.
    let mut vars: Vec<Var> = Vec::new();
    let mut next_vr = [0u32; 3]; // Real, Integer (and Enumeration), Boolean
    for f in &files {
        let file = f.file_name().unwrap().to_string_lossy().into_owned();
        println!("cargo:rerun-if-changed={}", f.display());
        let root = parse(f);
        for el in &root.children {
            let kind: &'static str = match el.name.as_str() {
                "Real" => "Real",
                "Integer" => "Integer",
                "Boolean" => "Boolean",
                "Enumeration" => "Enumeration",
                other => fail(&format!("{file}: unknown element <{other}>")),
            };
            let name = el
                .attr("name")
                .unwrap_or_else(|| fail(&format!("{file}: a <{kind}> has no name")))
                .to_string();
            let ctx = |m: &str| -> String { format!("{file}: {name}: {m}") };
            if !valid_structured_name(&name) {
                fail(&ctx("not a legal structured name"));
            }
            if vars.iter().any(|v| v.name == name) {
                fail(&ctx("declared twice"));
            }
            let causality = el
                .attr("causality")
                .unwrap_or_else(|| fail(&ctx("no causality")))
                .to_string();
            let variability = match (causality.as_str(), el.attr("variability")) {
                ("parameter", Some(v @ ("fixed" | "tunable"))) => v.to_string(),
                ("parameter", v) => fail(&ctx(&format!(
                    "a parameter needs variability fixed or tunable, got {v:?}"
                ))),
                ("input" | "output", None) => if kind == "Real" {
                    "continuous"
                } else {
                    "discrete"
                }
                .to_string(),
                ("input" | "output", Some(v @ ("continuous" | "discrete")))
                    if kind == "Real" || v == "discrete" =>
                {
                    v.to_string()
                }
                (c, v) => fail(&ctx(&format!(
                    "causality {c} with variability {v:?} is not supported"
                ))),
            };
            let initial = match causality.as_str() {
                "parameter" => Some("exact"),
                _ => None,
            };
            let start = el.attr("start").map(String::from);
            match (causality.as_str(), &start) {
                ("parameter" | "input", None) => fail(&ctx("needs a start value")),
                ("output", Some(_)) => {
                    fail(&ctx("a calculated output must not have a start value"))
                }
                _ => {}
            }
            let num = |key: &str| -> Option<f64> {
                el.attr(key).map(|s| {
                    s.parse::<f64>()
                        .unwrap_or_else(|_| fail(&ctx(&format!("{key}={s} is not a number"))))
                })
            };
            if kind == "Boolean" {
                if let Some(s) = &start
                    && s != "true"
                    && s != "false"
                {
                    fail(&ctx("Boolean start must be true or false"));
                }
            } else if let Some(s) = num("start") {
                if num("min").is_some_and(|m| s < m) || num("max").is_some_and(|m| s > m) {
                    fail(&ctx("start outside [min, max]"));
                }
                if !s.is_finite() {
                    fail(&ctx("start must be finite"));
                }
            }
            let unit = el.attr("unit").map(String::from);
            if let Some(u) = &unit
                && !unit_names.contains(&u.as_str())
            {
                fail(&ctx(&format!(
                    "unit {u} is not in model.xml UnitDefinitions"
                )));
            }
            if kind == "Real" && unit.is_none() {
                fail(&ctx("a Real needs a unit (use \"1\" for dimensionless)"));
            }
            let declared_type = el.attr("declaredType").map(String::from);
            let mut items = Vec::new();
            if kind == "Enumeration" {
                let ty = declared_type
                    .as_deref()
                    .unwrap_or_else(|| fail(&ctx("an Enumeration needs declaredType")));
                items = enum_items(ty)
                    .unwrap_or_else(|| fail(&ctx(&format!("type {ty} is not defined"))));
                let s: i64 = start.as_deref().unwrap_or("").parse().unwrap_or(i64::MIN);
                if !items.iter().any(|(_, v)| *v == s) {
                    fail(&ctx("start is not an item of its enumeration"));
                }
                if items
                    .iter()
                    .any(|(_, v)| *v == 0 || *v > i64::from(i32::MAX))
                {
                    fail(&ctx(&format!(
                        "the items of {ty} must be positive (0 is its Integer alias's \"not set\")"
                    )));
                }
                if causality == "output" {
                    fail(&ctx(
                        "an Enumeration output is not supported (it would need an Integer alias)",
                    ));
                }
            }
            let description = el
                .attr("description")
                .unwrap_or_else(|| fail(&ctx("needs a description")))
                .to_string();
            let description = match el.attr("source") {
                Some(src) => format!("{description} [source: {src}]"),
                None => description,
            };
            let slot = match kind {
                "Real" => 0,
                "Boolean" => 2,
                _ => 1,
            };
            let vr = next_vr[slot];
            next_vr[slot] += 1;
            vars.push(Var {
                kind,
                name,
                causality,
                variability,
                initial,
                start,
                min: el.attr("min").map(String::from),
                max: el.attr("max").map(String::from),
                unit,
                declared_type,
                description,
                vr,
                file: file.clone(),
                items,
                alias_of: None,
            });
            if kind == "Enumeration" {
                let a = alias(vars.last().unwrap(), next_vr[1]);
                next_vr[1] += 1;
                if vars.iter().any(|v| v.name == a.name) {
                    fail(&format!(
                        "{file}: {}: the name of the Integer alias of {} is already declared",
                        a.name,
                        vars.last().unwrap().name
                    ));
                }
                vars.push(a);
            }
        }
    }

    let xml_with =
        |guid: &str, date: &str| -> String { model_description(&model, &vars, guid, date) };
    // The GUID hashes the description with neither GUID nor date in it.
    let body = xml_with("", "");
    let h1 = fnv1a(body.as_bytes(), 0xcbf2_9ce4_8422_2325);
    let h2 = fnv1a(body.as_bytes(), 0x6c62_272e_07bb_0142);
    let guid = format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        h1 >> 32,
        (h1 >> 16) & 0xffff,
        h1 & 0xffff,
        h2 >> 48,
        h2 & 0xffff_ffff_ffff
    );
    let xml = xml_with(&guid, &generation_time());
    let out = std::path::PathBuf::from(std::env::var("OUT_DIR").unwrap());
    std::fs::write(out.join("modelDescription.xml"), &xml).unwrap();
    std::fs::write(
        out.join("variables.rs"),
        rust_table(&vars, &guid, &categories, &model),
    )
    .unwrap();
}

fn model_description(model: &Element, vars: &[Var], guid: &str, date: &str) -> String {
    let a = |k: &str| {
        model
            .attr(k)
            .unwrap_or_else(|| fail(&format!("model.xml: missing attribute {k}")))
    };
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    x.push_str("<fmiModelDescription\n  fmiVersion=\"2.0\"\n");
    for key in ["modelName", "description", "author", "copyright", "license"] {
        let _ = writeln!(x, "  {key}=\"{}\"", escape(a(key)));
    }
    let _ = writeln!(
        x,
        "  guid=\"{guid}\"\n  version=\"{}\"",
        env!("CARGO_PKG_VERSION")
    );
    let _ = writeln!(x, "  generationTool=\"MotionCueing build.rs (quick-xml)\"");
    if !date.is_empty() {
        let _ = writeln!(x, "  generationDateAndTime=\"{date}\"");
    }
    x.push_str("  variableNamingConvention=\"structured\">\n");
    let mut cs = model
        .child("CoSimulation")
        .unwrap_or_else(|| fail("model.xml: no <CoSimulation>"))
        .clone();
    cs.attrs
        .insert(0, ("modelIdentifier".into(), a("modelIdentifier").into()));
    cs.write(&mut x, 2);
    for section in [
        "UnitDefinitions",
        "TypeDefinitions",
        "LogCategories",
        "DefaultExperiment",
    ] {
        if let Some(s) = model.child(section) {
            s.write(&mut x, 2);
        }
    }
    x.push_str("  <ModelVariables>\n");
    for (i, v) in vars.iter().enumerate() {
        let _ = writeln!(x, "    <!-- {} ({}) -->", i + 1, v.file);
        let _ = write!(
            x,
            "    <ScalarVariable name=\"{}\" valueReference=\"{}\" description=\"{}\" causality=\"{}\" variability=\"{}\"",
            escape(v.name.as_str()),
            v.vr,
            escape(v.description.as_str()),
            v.causality,
            v.variability
        );
        if let Some(i) = v.initial {
            let _ = write!(x, " initial=\"{i}\"");
        }
        x.push_str(">\n");
        let _ = write!(
            x,
            "      <{}",
            if v.kind == "Enumeration" {
                "Enumeration"
            } else {
                v.kind
            }
        );
        if let Some(t) = &v.declared_type {
            let _ = write!(x, " declaredType=\"{t}\"");
        }
        if let Some(u) = &v.unit {
            let _ = write!(x, " unit=\"{}\"", escape(u.as_str()));
            let display = match u.as_str() {
                "rad" => Some("deg"),
                "rad/s" => Some("deg/s"),
                "rad/s2" => Some("deg/s2"),
                _ => None,
            };
            if let Some(d) = display {
                let _ = write!(x, " displayUnit=\"{d}\"");
            }
        }
        for (k, val) in [("start", &v.start), ("min", &v.min), ("max", &v.max)] {
            if let Some(val) = val {
                let _ = write!(x, " {k}=\"{}\"", escape(val.as_str()));
            }
        }
        x.push_str("/>\n    </ScalarVariable>\n");
    }
    x.push_str("  </ModelVariables>\n  <ModelStructure>\n");
    // Outputs are computed in fmi2DoStep only, from the inputs held over the step: no output
    // depends on an input at the same communication point (no direct feedthrough), hence
    // dependencies="" (FMI 2.0 §2.2.8; docs/fmi-conformance.md §1.11).
    let outputs: Vec<usize> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == "output")
        .map(|(i, _)| i + 1)
        .collect();
    if !outputs.is_empty() {
        x.push_str("    <Outputs>\n");
        for i in &outputs {
            let _ = writeln!(x, "      <Unknown index=\"{i}\" dependencies=\"\"/>");
        }
        x.push_str("    </Outputs>\n");
        // InitialUnknowns: exactly the outputs with initial approx or calculated (all of
        // ours), plus calculatedParameters (none). Their initial values follow from the
        // parameters and inputs, so no dependencies attribute (= all knowns).
        x.push_str("    <InitialUnknowns>\n");
        for i in &outputs {
            let _ = writeln!(x, "      <Unknown index=\"{i}\"/>");
        }
        x.push_str("    </InitialUnknowns>\n");
    }
    x.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    x
}

fn rust_table(vars: &[Var], guid: &str, categories: &[String], model: &Element) -> String {
    let mut r = String::new();
    let _ = writeln!(
        r,
        "// Generated by build.rs from modelDescription/. Do not edit.\n"
    );
    let _ = writeln!(
        r,
        "/// The GUID of this build's modelDescription.xml (a hash of its content)."
    );
    let _ = writeln!(r, "pub const GUID: &str = \"{guid}\";");
    let _ = writeln!(
        r,
        "/// The modelIdentifier, also the shared library's name in the FMU."
    );
    let _ = writeln!(
        r,
        "pub const MODEL_IDENTIFIER: &str = \"{}\";",
        model.attr("modelIdentifier").unwrap()
    );
    let _ = writeln!(r, "/// The packed modelDescription.xml, byte for byte.");
    let _ = writeln!(
        r,
        "pub const MODEL_DESCRIPTION: &str = include_str!(concat!(env!(\"OUT_DIR\"), \"/modelDescription.xml\"));"
    );
    let count = |slot: &[&str]| vars.iter().filter(|v| slot.contains(&v.kind)).count();
    let _ = writeln!(
        r,
        "/// Number of Real variables (value references 0..N_REAL)."
    );
    let _ = writeln!(r, "pub const N_REAL: usize = {};", count(&["Real"]));
    let _ = writeln!(r, "/// Number of Integer and Enumeration variables.");
    let _ = writeln!(
        r,
        "pub const N_INTEGER: usize = {};",
        count(&["Integer", "Enumeration"])
    );
    let _ = writeln!(r, "/// Number of Boolean variables.");
    let _ = writeln!(r, "pub const N_BOOLEAN: usize = {};", count(&["Boolean"]));
    let _ = writeln!(r, "/// The LogCategories, in declaration order.");
    let _ = writeln!(r, "pub const LOG_CATEGORIES: &[&str] = &{categories:?};");
    for (modname, kinds) in [
        ("real", &["Real"][..]),
        ("integer", &["Integer", "Enumeration"][..]),
        ("boolean", &["Boolean"][..]),
    ] {
        let _ = writeln!(r, "/// Value references of the {modname} variables.");
        let _ = writeln!(r, "pub mod {modname} {{");
        for v in vars.iter().filter(|v| kinds.contains(&v.kind)) {
            let _ = writeln!(r, "    /// `{}`", v.name);
            let _ = writeln!(r, "    pub const {}: u32 = {};", const_name(&v.name), v.vr);
        }
        let _ = writeln!(r, "}}");
    }
    for (table, kinds) in [
        ("REAL_INDEX", &["Real"][..]),
        ("INTEGER_INDEX", &["Integer", "Enumeration"][..]),
        ("BOOLEAN_INDEX", &["Boolean"][..]),
    ] {
        let idx: Vec<usize> = vars
            .iter()
            .enumerate()
            .filter(|(_, v)| kinds.contains(&v.kind))
            .map(|(i, _)| i)
            .collect();
        let _ = writeln!(
            r,
            "/// `VARIABLES` index of each value reference of one base type."
        );
        let _ = writeln!(r, "pub static {table}: [u16; {}] = {idx:?};", idx.len());
    }
    let _ = writeln!(
        r,
        "/// Every variable, in declaration (ScalarVariable index) order."
    );
    let _ = writeln!(r, "pub static VARIABLES: [Variable; {}] = [", vars.len());
    for v in vars {
        let f = |s: &Option<String>, default: &str| -> String {
            match s.as_deref() {
                None => default.to_string(),
                Some("true") => "1.0".into(),
                Some("false") => "0.0".into(),
                Some(x) => format!("{:?}", x.parse::<f64>().unwrap()),
            }
        };
        let items: Vec<String> = v
            .items
            .iter()
            .map(|(n, x)| format!("({n:?}, {x})"))
            .collect();
        let alias_of = match &v.alias_of {
            Some(e) => format!("Some({})", vars.iter().find(|x| &x.name == e).unwrap().vr),
            None => "None".into(),
        };
        let _ = writeln!(
            r,
            "    Variable {{ name: {:?}, vr: {}, kind: Kind::{}, causality: Causality::{}, variability: Variability::{}, start: {}, min: {}, max: {}, unit: {:?}, description: {:?}, items: &[{}], alias_of: {alias_of} }},",
            v.name,
            v.vr,
            v.kind,
            capital(&v.causality),
            capital(&v.variability),
            f(&v.start, "f64::NAN"),
            f(&v.min, "f64::NEG_INFINITY"),
            f(&v.max, "f64::INFINITY"),
            v.unit.as_deref().unwrap_or(""),
            v.description,
            items.join(", ")
        );
    }
    let _ = writeln!(r, "];");
    r
}

fn capital(s: &str) -> String {
    let mut c = s.chars();
    c.next()
        .map(|f| f.to_ascii_uppercase().to_string() + c.as_str())
        .unwrap_or_default()
}
