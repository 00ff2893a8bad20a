//! Reading `modelDescription/` (model.xml + variables/*.xml) into a checked [`Description`],
//! and the FMI 2.0 sections that model.xml shares with the packed description.

use crate::model::*;
use crate::xml::{self, Element};
use std::path::Path;

fn flag(el: &Element, key: &str, default: bool) -> Result<bool> {
    match el.attr(key) {
        None => Ok(default),
        Some("true") => Ok(true),
        Some("false") => Ok(false),
        Some(v) => err(format!("<{}> {key}={v:?} is not true or false", el.name)),
    }
}

fn number(el: &Element, key: &str, ctx: &str) -> Result<f64> {
    let s = el.req(key, ctx)?;
    s.trim()
        .parse()
        .map_err(|_| Error(format!("{ctx}: {key}={s:?} is not a number")))
}

/// The model attributes and sections (FMI 2.0 syntax, as in model.xml and the packed
/// description); `model_identifier` comes from the root (model.xml) or `<CoSimulation>`.
pub(crate) fn model_from(root: &Element, ctx: &str) -> Result<Model> {
    let a = |k: &str| -> Result<String> { root.req(k, ctx).map(String::from) };
    let cs = root
        .child("CoSimulation")
        .ok_or_else(|| Error(format!("{ctx}: no <CoSimulation>")))?;
    let model_identifier = match root.attr("modelIdentifier") {
        Some(m) => m.to_string(),
        None => cs.req("modelIdentifier", ctx)?.to_string(),
    };
    let co_simulation = CoSimulation {
        needs_execution_tool: flag(cs, "needsExecutionTool", false)?,
        can_handle_variable_communication_step_size: flag(
            cs,
            "canHandleVariableCommunicationStepSize",
            false,
        )?,
        can_interpolate_inputs: flag(cs, "canInterpolateInputs", false)?,
        max_output_derivative_order: cs
            .attr("maxOutputDerivativeOrder")
            .unwrap_or("0")
            .parse()
            .map_err(|_| Error(format!("{ctx}: maxOutputDerivativeOrder is not a count")))?,
        can_run_asynchronuously: flag(cs, "canRunAsynchronuously", false)?,
        can_be_instantiated_only_once_per_process: flag(
            cs,
            "canBeInstantiatedOnlyOncePerProcess",
            false,
        )?,
        can_not_use_memory_management_functions: flag(
            cs,
            "canNotUseMemoryManagementFunctions",
            false,
        )?,
        can_get_and_set_fmu_state: flag(cs, "canGetAndSetFMUstate", false)?,
        can_serialize_fmu_state: flag(cs, "canSerializeFMUstate", false)?,
        provides_directional_derivative: flag(cs, "providesDirectionalDerivative", false)?,
    };
    let mut units = Vec::new();
    for u in root
        .child("UnitDefinitions")
        .map_or(&[][..], |u| &u.children)
    {
        let name = u.req("name", ctx)?.to_string();
        let uctx = format!("{ctx}: unit {name}");
        let mut base = Vec::new();
        if let Some(b) = u.child("BaseUnit") {
            for (k, v) in &b.attrs {
                let exp = v
                    .parse()
                    .map_err(|_| Error(format!("{uctx}: exponent {k}={v:?}")))?;
                base.push((
                    SiBase::parse(k).map_err(|e| Error(format!("{uctx}: {}", e.0)))?,
                    exp,
                ));
            }
        }
        let mut display = Vec::new();
        for d in u.children.iter().filter(|c| c.name == "DisplayUnit") {
            display.push(DisplayUnit {
                name: d.req("name", &uctx)?.to_string(),
                factor: number(d, "factor", &uctx)?,
            });
        }
        units.push(Unit {
            name,
            base,
            display,
        });
    }
    let mut types = Vec::new();
    for t in root
        .child("TypeDefinitions")
        .map_or(&[][..], |t| &t.children)
    {
        let name = t.req("name", ctx)?.to_string();
        let tctx = format!("{ctx}: type {name}");
        let e = t
            .child("Enumeration")
            .ok_or_else(|| Error(format!("{tctx}: only Enumeration types are supported")))?;
        let mut items = Vec::new();
        for i in &e.children {
            let value = i.req("value", &tctx)?;
            let item = i.req("name", &tctx)?;
            // The module `enums::<type>` holds one constant per item and `ALL`.
            if crate::ident::const_name(item) == "ALL" {
                return Err(Error(format!(
                    "{tctx}: item {item:?} would be the generated list `ALL`; rename it"
                )));
            }
            items.push(Item {
                name: item.to_string(),
                value: value
                    .parse()
                    .map_err(|_| Error(format!("{tctx}: item value {value:?}")))?,
                description: i.attr("description").unwrap_or("").to_string(),
            });
        }
        types.push(EnumType {
            name,
            description: t.attr("description").unwrap_or("").to_string(),
            items,
        });
    }
    let mut log_categories = Vec::new();
    for c in root.child("LogCategories").map_or(&[][..], |c| &c.children) {
        log_categories.push(LogCategory {
            name: c.req("name", ctx)?.to_string(),
            description: c.attr("description").unwrap_or("").to_string(),
        });
    }
    let default_experiment = match root.child("DefaultExperiment") {
        Some(d) => Some(DefaultExperiment {
            start_time: number(d, "startTime", ctx)?,
            stop_time: number(d, "stopTime", ctx)?,
            step_size: number(d, "stepSize", ctx)?,
        }),
        None => None,
    };
    Ok(Model {
        model_name: a("modelName")?,
        model_identifier,
        description: a("description")?,
        author: a("author")?,
        copyright: a("copyright")?,
        license: a("license")?,
        co_simulation,
        units,
        types,
        log_categories,
        default_experiment,
    })
}

fn valid_structured_name(name: &str) -> bool {
    !name.is_empty()
        && name.split('.').all(|seg| {
            let mut ch = seg.chars();
            matches!(ch.next(), Some(c) if c.is_ascii_alphabetic() || c == '_')
                && ch.all(|c| c.is_ascii_alphanumeric() || c == '_')
        })
}

/// One variable from its element in variables/*.xml (before the checks of [`check`]).
fn variable_from(el: &Element, file: &str) -> Result<Variable> {
    let kind = Kind::parse(&el.name)
        .map_err(|_| Error(format!("{file}: unknown element <{}>", el.name)))?;
    let name = el
        .attr("name")
        .ok_or_else(|| Error(format!("{file}: a <{}> has no name", el.name)))?
        .to_string();
    let ctx = |m: &str| Error(format!("{file}: {name}: {m}"));
    let causality = Causality::parse(el.attr("causality").ok_or_else(|| ctx("no causality"))?)
        .map_err(|e| ctx(&e.0))?;
    let variability = match (causality, el.attr("variability")) {
        (Causality::Parameter, Some(v @ ("fixed" | "tunable"))) => Variability::parse(v)?,
        (Causality::Parameter, v) => {
            return Err(ctx(&format!(
                "a parameter needs variability fixed or tunable, got {v:?}"
            )));
        }
        (_, None) if kind == Kind::Real => Variability::Continuous,
        (_, None) => Variability::Discrete,
        (_, Some(v @ ("continuous" | "discrete"))) if kind == Kind::Real || v == "discrete" => {
            Variability::parse(v)?
        }
        (c, v) => {
            return Err(ctx(&format!(
                "causality {} with variability {v:?} is not supported",
                c.as_str()
            )));
        }
    };
    let scalar = |key: &str| -> Result<Option<Scalar>> {
        el.attr(key)
            .map(|s| Scalar::parse(kind, s).map_err(|e| ctx(&format!("{key}: {}", e.0))))
            .transpose()
    };
    let mut dimensions = Vec::new();
    for c in &el.children {
        if c.name != "Dimension" {
            return Err(ctx(&format!("unknown child element <{}>", c.name)));
        }
        let n = c
            .attr("start")
            .ok_or_else(|| ctx("a <Dimension> needs start"))?;
        match n.trim().parse::<u64>() {
            Ok(n) if n >= 1 => dimensions.push(n),
            _ => {
                return Err(ctx(&format!(
                    "<Dimension start={n:?}> is not a whole number >= 1"
                )));
            }
        }
    }
    let fmi3_only = match el.attr("fmi3Only") {
        None | Some("false") => false,
        Some("true") => true,
        Some(v) => return Err(ctx(&format!("fmi3Only={v:?} is not true or false"))),
    };
    Ok(Variable {
        kind,
        causality,
        variability,
        initial: (causality == Causality::Parameter).then_some(Initial::Exact),
        start: scalar("start")?,
        min: scalar("min")?,
        max: scalar("max")?,
        unit: el.attr("unit").map(String::from),
        declared_type: el.attr("declaredType").map(String::from),
        description: el
            .attr("description")
            .ok_or_else(|| ctx("needs a description"))?
            .to_string(),
        source: el.attr("source").map(String::from),
        file: file.to_string(),
        vr: 0,
        alias_of: None,
        dimensions,
        fmi3_only,
        name,
    })
}

/// The Integer alias of an Enumeration variable, for importers that cannot set Enumerations
/// (OSP libcosim ignores them, libcosim issue 246). Its value 0 (the start) leaves the choice
/// to the Enumeration; an item's value chooses that item and overrides the Enumeration.
pub fn alias(e: &Variable, items: &[Item]) -> Variable {
    let listed: Vec<String> = items
        .iter()
        .map(|i| format!("{} {}", i.value, i.name))
        .collect();
    let max = items.iter().map(|i| i.value).max().unwrap_or(0);
    Variable {
        kind: Kind::Integer,
        name: format!("{}{ALIAS_SUFFIX}", e.name),
        causality: e.causality,
        variability: e.variability,
        initial: e.initial,
        start: Some(Scalar::Integer(0)),
        min: Some(Scalar::Integer(0)),
        max: Some(Scalar::Integer(i64::from(max))),
        unit: None,
        declared_type: None,
        description: format!(
            "Integer alias of the Enumeration {} for importers without Enumeration support: 0 (default) leaves the choice to {}; {} choose and override it",
            e.name,
            e.name,
            listed.join(", ")
        ),
        source: None,
        file: e.file.clone(),
        vr: 0,
        alias_of: Some(e.name.clone()),
        dimensions: Vec::new(),
        fmi3_only: false,
    }
}

/// The rules every variable obeys; `seen` are the variables declared before it.
fn check(model: &Model, v: &Variable, seen: &[Variable]) -> Result<()> {
    let ctx = |m: &str| Error(format!("{}: {}: {m}", v.file, v.name));
    if !valid_structured_name(&v.name) {
        return Err(ctx("not a legal structured name"));
    }
    if seen.iter().any(|s| s.name == v.name) {
        return Err(ctx(if v.alias_of.is_some() {
            "the name of this generated Integer alias is already declared"
        } else {
            "declared twice"
        }));
    }
    match (v.causality, &v.start) {
        (Causality::Parameter | Causality::Input, None) => return Err(ctx("needs a start value")),
        (Causality::Output, Some(_)) => {
            return Err(ctx("a calculated output must not have a start value"));
        }
        _ => {}
    }
    if !v.dimensions.is_empty() && !v.fmi3_only {
        return Err(ctx(
            "an array variable exists in FMI 3.0 only: declare it with fmi3Only=\"true\"",
        ));
    }
    if v.fmi3_only && v.dimensions.is_empty() {
        return Err(ctx("fmi3Only is supported for array variables only"));
    }
    if !v.dimensions.is_empty() && v.kind != Kind::Real {
        return Err(ctx("only Real (Float64) arrays are supported"));
    }
    if v.kind == Kind::String {
        if v.min.is_some() || v.max.is_some() || v.unit.is_some() {
            return Err(ctx("a String has no min, max or unit"));
        }
        if v.causality != Causality::Parameter {
            return Err(ctx("only String parameters are supported"));
        }
    }
    if let Some(s) = v
        .start
        .as_ref()
        .filter(|_| !matches!(v.kind, Kind::Boolean | Kind::String))
    {
        let s = s.as_f64();
        if v.min.as_ref().is_some_and(|m| s < m.as_f64())
            || v.max.as_ref().is_some_and(|m| s > m.as_f64())
        {
            return Err(ctx("start outside [min, max]"));
        }
        if !s.is_finite() {
            return Err(ctx("start must be finite"));
        }
    }
    if let Some(u) = &v.unit
        && model.unit(u).is_none()
    {
        return Err(ctx(&format!(
            "unit {u} is not in model.xml UnitDefinitions"
        )));
    }
    if v.kind == Kind::Real && v.unit.is_none() && v.dimensions.is_empty() {
        return Err(ctx("a Real needs a unit (use \"1\" for dimensionless)"));
    }
    if v.kind == Kind::Enumeration {
        let ty = v
            .declared_type
            .as_deref()
            .ok_or_else(|| ctx("an Enumeration needs declaredType"))?;
        let t = model
            .enum_type(ty)
            .ok_or_else(|| ctx(&format!("type {ty} is not defined")))?;
        let s = match v.start {
            Some(Scalar::Integer(s)) => s,
            _ => i64::MIN,
        };
        if !t.items.iter().any(|i| i64::from(i.value) == s) {
            return Err(ctx("start is not an item of its enumeration"));
        }
        if t.items.iter().any(|i| i.value <= 0) {
            return Err(ctx(&format!(
                "the items of {ty} must be positive (0 is its Integer alias's \"not set\")"
            )));
        }
        if v.causality == Causality::Output {
            return Err(ctx(
                "an Enumeration output is not supported (it would need an Integer alias)",
            ));
        }
    }
    Ok(())
}

/// Assigns the FMI 2.0 value references: per base type, in declaration order; the
/// elements of the FMI 3.0-only arrays are numbered in one more space (the `vr` of an array
/// is the offset of its first element).
pub(crate) fn assign_value_references(vars: &mut [Variable]) {
    let mut next = [0u32; ARRAY_SLOT + 1];
    for v in vars {
        v.vr = next[v.slot()];
        next[v.slot()] += v.elements() as u32;
    }
}

/// Reads and checks `dir` (model.xml and variables/*.xml in file-name order); the Integer
/// alias of each Enumeration follows it. Also returns the files read (for cargo).
pub fn load(dir: &Path) -> Result<(Description, Vec<std::path::PathBuf>)> {
    let read = |p: &Path| -> Result<Element> {
        let text =
            std::fs::read_to_string(p).map_err(|e| Error(format!("{}: {e}", p.display())))?;
        let name = p
            .file_name()
            .map_or(String::new(), |n| n.to_string_lossy().into_owned());
        xml::parse(&text, &name)
    };
    let model_path = dir.join("model.xml");
    let model = model_from(&read(&model_path)?, "model.xml")?;
    let mut files: Vec<_> = std::fs::read_dir(dir.join("variables"))
        .map_err(|e| Error(format!("variables/: {e}")))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "xml"))
        .collect();
    files.sort();
    let mut variables: Vec<Variable> = Vec::new();
    for f in &files {
        let file = f
            .file_name()
            .map_or(String::new(), |n| n.to_string_lossy().into_owned());
        for el in &read(f)?.children {
            let v = variable_from(el, &file)?;
            check(&model, &v, &variables)?;
            let generated = (v.kind == Kind::Enumeration).then(|| {
                let items = v
                    .declared_type
                    .as_deref()
                    .and_then(|t| model.enum_type(t))
                    .map_or(&[][..], |t| &t.items);
                alias(&v, items)
            });
            variables.push(v);
            if let Some(a) = generated {
                check(&model, &a, &variables)?;
                variables.push(a);
            }
        }
    }
    assign_value_references(&mut variables);
    let mut read_files = vec![model_path];
    read_files.extend(files);
    let d = Description { model, variables };
    crate::names::check(&d).map_err(Error)?;
    Ok((d, read_files))
}
