//! The variable names as Rust constants, one module per dotted prefix, so that the code spells
//! no name by hand and a renamed variable fails to compile (`names` in the generated table).
//!
//! The rules, in the order the generator applies them:
//!
//! - **Modules and constants.** Every dotted prefix is a module, named the snake_case of its
//!   segment (`specificForce` → `specific_force`, `Q` → `q`); every name is a `&str` constant
//!   in the module of its prefix, named the SCREAMING_SNAKE of its last segment:
//!   `names::platform::limit::velocity::SURGE = "platform.limit.velocity.surge"`,
//!   `names::FRAME = "frame"`.
//! - **A segment that is both a leaf and a prefix** (`a.x` and `a.x.gain`) is both: the constant
//!   `a::X` and the module `a::x` (Rust keeps constants and modules apart, and the cases differ).
//!   A segment whose snake_case is a Rust keyword gets a trailing `_` (`type` → `type_`); one
//!   that starts with a digit (joint numbers) a leading `_` (`1` → `_1`).
//! - **Per-axis arrays.** Where the leaves of a module include one whole axis set — in this
//!   order of preference w x y z (a quaternion), surge…yaw, x y z, roll pitch yaw, heave roll pitch, roll pitch, or the
//!   numbers 1…n — the module has `AXES: [&str; n]`, those names in axis order
//!   (`names::platform::limit::velocity::AXES`). Where its child modules are an axis set with
//!   the same names below each (`classical.scaling.specificForce.{x,y,z}.{gain,limit}`), the
//!   module has one array per name below the axis, named by that path
//!   (`names::classical::scaling::specific_force::GAIN: [&str; 3]`; `a.{x,y,z}.gain.k` gives
//!   `a::GAIN_K`).
//! - **Numbered families.** Child modules `stem1`…`stemN` (N ≥ 2, one stem, none missing, no
//!   axis set beside them) count as axis modules too; the arrays are named with the stem first
//!   (`hexapod.base.joint{1..6}.x` gives `names::hexapod::base::JOINT_X: [&str; 6]`,
//!   `actuator{1..6}.length` gives `names::ACTUATOR_LENGTH`).
//! - **Repeated sub-trees** (`optimal.{pitch,roll,yaw}.canal.*`, `adaptive.{x,y}.*`): modules
//!   with the same names below them (same relative paths in the same order, at least two
//!   names; not the axis modules of an array, not a plain axis set) share a generated struct
//!   with one `&'static str` field per relative path (snake_case, `.` → `_`), defined in their
//!   nearest common ancestor and named by their distinct segments in CamelCase (`Canal`,
//!   `XY`, `PitchRoll`); each of those modules has `NAMES`, its instance
//!   (`names::optimal::pitch::canal::NAMES.tau_adaptation`). Code that reads one sub-tree for
//!   several axes takes the struct.
//!
//! Two identifiers that come out the same in one module (say `a.fOmega` and `a.f_omega`, or a
//! leaf `axes` beside an axis set) are an error of the description, reported by [`check`].

use crate::ident::{const_name, module_name};
use crate::model::Description;
use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;

/// The axis sets of the per-axis arrays, in order of preference.
const AXIS_SETS: &[&[&str]] = &[
    &["w", "x", "y", "z"],
    &["surge", "sway", "heave", "roll", "pitch", "yaw"],
    &["x", "y", "z"],
    &["roll", "pitch", "yaw"],
    &["heave", "roll", "pitch"],
    &["roll", "pitch"],
];

const KEYWORDS: &[&str] = &[
    "as", "async", "await", "break", "const", "continue", "crate", "dyn", "else", "enum", "extern",
    "false", "fn", "for", "gen", "if", "impl", "in", "let", "loop", "match", "mod", "move", "mut",
    "pub", "ref", "return", "self", "static", "struct", "super", "trait", "true", "try", "type",
    "unsafe", "use", "where", "while", "abstract", "become", "box", "do", "final", "macro",
    "override", "priv", "typeof", "unsized", "virtual", "yield",
];

/// One dotted prefix: its leaves (segment, full name) and its sub-prefixes, in declaration order.
#[derive(Default)]
struct Node {
    prefix: String,
    leaves: Vec<(String, String)>,
    children: Vec<(String, Node)>,
}

impl Node {
    fn child(&mut self, seg: &str) -> &mut Node {
        if let Some(i) = self.children.iter().position(|(s, _)| s == seg) {
            return &mut self.children[i].1;
        }
        let prefix = if self.prefix.is_empty() {
            seg.to_string()
        } else {
            format!("{}.{seg}", self.prefix)
        };
        self.children.push((
            seg.to_string(),
            Node {
                prefix,
                ..Node::default()
            },
        ));
        &mut self.children.last_mut().expect("just pushed").1
    }
    fn module(&self, seg: &str) -> Option<&Node> {
        self.children.iter().find(|(s, _)| s == seg).map(|(_, n)| n)
    }
    /// Every name below, as (path relative to this node, full name), in declaration order.
    fn relative(&self) -> Vec<(String, String)> {
        let mut out: Vec<(String, String)> = self.leaves.clone();
        for (seg, n) in &self.children {
            out.extend(
                n.relative()
                    .into_iter()
                    .map(|(r, f)| (format!("{seg}.{r}"), f)),
            );
        }
        out
    }
    /// The axis set the leaves hold in full, in axis order.
    fn leaf_axes(&self) -> Option<Vec<String>> {
        let has = |s: &str| self.leaves.iter().any(|(l, _)| l == s);
        axis_set(has, self.leaves.iter().map(|(l, _)| l.as_str()))
    }
    /// The axis set the child modules hold in full, in axis order; else a numbered family
    /// of them (`joint1`…`joint6`).
    fn module_axes(&self) -> Option<Vec<String>> {
        let has = |s: &str| self.module(s).is_some();
        axis_set(has, self.children.iter().map(|(c, _)| c.as_str()))
            .or_else(|| self.family().map(|(_, members)| members))
    }
    /// The child modules `stem1`…`stemN` (N ≥ 2, none missing) if they are the only such
    /// family and no axis set is held: (stem, their names in order). A lone numbered child
    /// (`fd301`) is no family.
    fn family(&self) -> Option<(String, Vec<String>)> {
        let has = |s: &str| self.module(s).is_some();
        if axis_set(has, self.children.iter().map(|(c, _)| c.as_str())).is_some() {
            return None;
        }
        let mut stems: BTreeMap<&str, BTreeSet<u32>> = BTreeMap::new();
        for (c, _) in &self.children {
            let stem = c.trim_end_matches(|ch: char| ch.is_ascii_digit());
            if let (false, Ok(k)) = (stem.is_empty(), c[stem.len()..].parse::<u32>()) {
                stems.entry(stem).or_default().insert(k);
            }
        }
        let mut families = stems.into_iter().filter(|(_, numbers)| {
            let n = numbers.len() as u32;
            n >= 2 && numbers.iter().copied().eq(1..=n)
        });
        let (stem, numbers) = families.next()?;
        if families.next().is_some() {
            return None;
        }
        Some((
            stem.to_string(),
            (1..=numbers.len()).map(|i| format!("{stem}{i}")).collect(),
        ))
    }
    /// The name of the array across the axis modules of `rel`: `GAIN` for
    /// `a.{x,y,z}.gain`, `JOINT_X` for `a.joint{1..6}.x` (the family's stem first).
    fn module_array_name(&self, rel: &str) -> String {
        match self.family() {
            Some((stem, _)) => const_ident(&format!("{stem}.{rel}")),
            None => const_ident(rel),
        }
    }
    /// The arrays across the axis modules: (relative path, full name of each axis).
    fn module_arrays(&self) -> Vec<(String, Vec<String>)> {
        let Some(axes) = self.module_axes() else {
            return Vec::new();
        };
        let per_axis: Vec<BTreeMap<String, String>> = axes
            .iter()
            .map(|a| {
                self.module(a)
                    .map_or_else(BTreeMap::new, |n| n.relative().into_iter().collect())
            })
            .collect();
        let first = self
            .module(&axes[0])
            .map(Node::relative)
            .unwrap_or_default();
        let shape = |m: &BTreeMap<String, String>| m.keys().cloned().collect::<Vec<_>>();
        if per_axis.iter().any(|m| shape(m) != shape(&per_axis[0])) {
            return Vec::new();
        }
        first
            .into_iter()
            .filter_map(|(rel, _)| {
                let names: Option<Vec<String>> =
                    per_axis.iter().map(|m| m.get(&rel).cloned()).collect();
                names.map(|n| (rel, n))
            })
            .collect()
    }
}

fn axis_set<'a>(
    has: impl Fn(&str) -> bool,
    segs: impl Iterator<Item = &'a str>,
) -> Option<Vec<String>> {
    for set in AXIS_SETS {
        if set.iter().all(|s| has(s)) {
            return Some(set.iter().map(|s| s.to_string()).collect());
        }
    }
    // Joint numbers: 1..=n, n >= 2.
    let numbers: BTreeSet<u32> = segs.filter_map(|s| s.parse().ok()).collect();
    let n = numbers.len() as u32;
    (n >= 2 && numbers.iter().copied().eq(1..=n)).then(|| (1..=n).map(|i| i.to_string()).collect())
}

fn tree(d: &Description) -> Node {
    let mut root = Node::default();
    for v in &d.variables {
        let segs: Vec<&str> = v.name.split('.').collect();
        let (last, prefix) = segs.split_last().expect("split gives one piece at least");
        let mut node = &mut root;
        for s in prefix {
            node = node.child(s);
        }
        node.leaves.push((last.to_string(), v.name.clone()));
    }
    root
}

fn fix(id: String, seg: &str) -> String {
    if seg.starts_with(|c: char| c.is_ascii_digit()) {
        format!("_{id}")
    } else if KEYWORDS.contains(&id.as_str()) {
        format!("{id}_")
    } else {
        id
    }
}

/// The module of a segment: `specificForce` → `specific_force`.
fn module_ident(seg: &str) -> String {
    fix(module_name(seg), seg)
}

/// The constant of a (relative) path: `tauAdaptation` → `TAU_ADAPTATION`, `gain.k` → `GAIN_K`.
fn const_ident(path: &str) -> String {
    fix(const_name(path), path)
}

/// The field of a relative path: `canal.tauAdaptation` → `canal_tau_adaptation`.
fn field_ident(path: &str) -> String {
    fix(module_name(path), path)
}

fn camel(seg: &str) -> String {
    let mut c = seg.chars();
    c.next()
        .map(|f| f.to_ascii_uppercase().to_string() + c.as_str())
        .unwrap_or_default()
}

/// A repeated sub-tree: its struct's name, where it is defined, its fields and its members.
struct Shared {
    name: String,
    home: String,
    paths: Vec<String>,
    members: Vec<String>,
}

fn shared(root: &Node) -> Vec<Shared> {
    // Shape (relative paths) -> the prefixes of the modules that have it.
    let mut shapes: Vec<(Vec<String>, Vec<String>)> = Vec::new();
    fn visit(n: &Node, shapes: &mut Vec<(Vec<String>, Vec<String>)>) {
        let axis_modules = if n.module_arrays().is_empty() {
            Vec::new()
        } else {
            n.module_axes().unwrap_or_default()
        };
        for (seg, c) in &n.children {
            let paths: Vec<String> = c.relative().into_iter().map(|(r, _)| r).collect();
            let plain_axes =
                c.children.is_empty() && c.leaf_axes().is_some_and(|a| a.len() == c.leaves.len());
            if paths.len() >= 2 && !plain_axes && !axis_modules.contains(seg) {
                match shapes.iter_mut().find(|(s, _)| *s == paths) {
                    Some((_, m)) => m.push(c.prefix.clone()),
                    None => shapes.push((paths, vec![c.prefix.clone()])),
                }
            }
            visit(c, shapes);
        }
    }
    visit(root, &mut shapes);
    shapes
        .into_iter()
        .filter(|(_, m)| m.len() >= 2)
        .map(|(paths, members)| {
            let split: Vec<Vec<&str>> = members.iter().map(|m| m.split('.').collect()).collect();
            let mut common = split[0][..split[0].len() - 1].to_vec();
            for s in &split[1..] {
                let k = common
                    .iter()
                    .zip(s.iter())
                    .take_while(|(a, b)| a == b)
                    .count();
                common.truncate(k.min(s.len() - 1));
            }
            let mut segs: Vec<&str> = Vec::new();
            for s in &split {
                let last = s[s.len() - 1];
                if !segs.contains(&last) {
                    segs.push(last);
                }
            }
            Shared {
                name: fix(segs.iter().map(|s| camel(s)).collect(), segs[0]),
                home: common.join("."),
                paths,
                members,
            }
        })
        .collect()
}

/// Checks that every identifier of the generated modules is unique in its module.
pub fn check(d: &Description) -> Result<(), String> {
    let root = tree(d);
    let shared = shared(&root);
    fn visit(n: &Node, shared: &[Shared]) -> Result<(), String> {
        let mut values: BTreeMap<String, String> = BTreeMap::new();
        let mut types: BTreeMap<String, String> = BTreeMap::new();
        let add = |map: &mut BTreeMap<String, String>, id: String, what: String| match map
            .insert(id.clone(), what.clone())
        {
            Some(other) => Err(format!(
                "the generated names module `{}` would hold two items `{id}`: {other} and {what}; rename one",
                if n.prefix.is_empty() {
                    "names"
                } else {
                    &n.prefix
                }
            )),
            None => Ok(()),
        };
        for (seg, full) in &n.leaves {
            add(&mut values, const_ident(seg), format!("`{full}`"))?;
        }
        if n.leaf_axes().is_some() {
            add(&mut values, "AXES".into(), "the array of its axes".into())?;
        }
        for (rel, _) in n.module_arrays() {
            add(
                &mut values,
                n.module_array_name(&rel),
                format!("the array of the axes' `{rel}`"),
            )?;
        }
        if shared.iter().any(|s| s.members.contains(&n.prefix)) {
            add(&mut values, "NAMES".into(), "its struct of names".into())?;
        }
        for (seg, c) in &n.children {
            add(
                &mut types,
                module_ident(seg),
                format!("the module of `{}`", c.prefix),
            )?;
        }
        for s in shared.iter().filter(|s| s.home == n.prefix) {
            add(
                &mut types,
                s.name.clone(),
                format!("the struct of {}", s.members.join(", ")),
            )?;
            let mut fields = BTreeMap::new();
            for p in &s.paths {
                add(&mut fields, field_ident(p), format!("`{p}`"))?;
            }
        }
        for (_, c) in &n.children {
            visit(c, shared)?;
        }
        Ok(())
    }
    visit(&root, &shared)
}

/// The `names` module of the generated table (see the module documentation).
pub fn rust(d: &Description) -> String {
    let root = tree(d);
    let shared = shared(&root);
    let mut r = String::new();
    let _ = writeln!(
        r,
        "/// The name of every variable, one module per dotted prefix (modeldesc/src/names.rs has the rules)."
    );
    let _ = writeln!(r, "pub mod names {{");
    emit(&mut r, &root, &shared, 1);
    let _ = writeln!(r, "}}");
    r
}

fn emit(w: &mut String, n: &Node, shared: &[Shared], depth: usize) {
    let pad = "    ".repeat(depth);
    for (seg, full) in &n.leaves {
        let _ = writeln!(w, "{pad}/// `{full}`");
        let _ = writeln!(w, "{pad}pub const {}: &str = {full:?};", const_ident(seg));
    }
    if let Some(axes) = n.leaf_axes() {
        let items: Vec<String> = axes.iter().map(|a| const_ident(a)).collect();
        let _ = writeln!(w, "{pad}/// The axes {}, in that order.", axes.join(", "));
        let _ = writeln!(
            w,
            "{pad}pub const AXES: [&str; {}] = [{}];",
            items.len(),
            items.join(", ")
        );
    }
    if let Some(axes) = n.module_axes() {
        for (rel, _) in n.module_arrays() {
            let (last, mods) = match rel.rsplit_once('.') {
                Some((m, l)) => (
                    l,
                    m.split('.')
                        .map(module_ident)
                        .collect::<Vec<_>>()
                        .join("::")
                        + "::",
                ),
                None => (rel.as_str(), String::new()),
            };
            let items: Vec<String> = axes
                .iter()
                .map(|a| format!("{}::{mods}{}", module_ident(a), const_ident(last)))
                .collect();
            let _ = writeln!(
                w,
                "{pad}/// `{}.{{{}}}.{rel}`, in that order.",
                n.prefix,
                axes.join(",")
            );
            let _ = writeln!(
                w,
                "{pad}pub const {}: [&str; {}] = [{}];",
                n.module_array_name(&rel),
                items.len(),
                items.join(", ")
            );
        }
    }
    let up = |home: &str| {
        let below = if home.is_empty() {
            0
        } else {
            home.split('.').count()
        };
        let here = if n.prefix.is_empty() {
            0
        } else {
            n.prefix.split('.').count()
        };
        "super::".repeat(here - below)
    };
    if let Some(s) = shared.iter().find(|s| s.members.contains(&n.prefix)) {
        let ty = format!("{}{}", up(&s.home), s.name);
        let fields: Vec<String> = s
            .paths
            .iter()
            .map(|p| format!("{}: {:?}", field_ident(p), format!("{}.{p}", n.prefix)))
            .collect();
        let _ = writeln!(w, "{pad}/// The names below `{}`, as one value.", n.prefix);
        let _ = writeln!(
            w,
            "{pad}pub const NAMES: {ty} = {ty} {{ {} }};",
            fields.join(", ")
        );
    }
    for s in shared.iter().filter(|s| s.home == n.prefix) {
        let _ = writeln!(
            w,
            "{pad}/// The names below {}, one field per name.",
            s.members
                .iter()
                .map(|m| format!("`{m}`"))
                .collect::<Vec<_>>()
                .join(", ")
        );
        let _ = writeln!(w, "{pad}#[allow(clippy::upper_case_acronyms)]");
        let _ = writeln!(w, "{pad}#[derive(Clone, Copy, Debug, PartialEq, Eq)]");
        let _ = writeln!(w, "{pad}pub struct {} {{", s.name);
        for p in &s.paths {
            let _ = writeln!(w, "{pad}    /// `….{p}`");
            let _ = writeln!(w, "{pad}    pub {}: &'static str,", field_ident(p));
        }
        let _ = writeln!(w, "{pad}}}");
    }
    for (seg, c) in &n.children {
        let _ = writeln!(w, "{pad}/// `{}.*`", c.prefix);
        let _ = writeln!(w, "{pad}pub mod {} {{", module_ident(seg));
        emit(w, c, shared, depth + 1);
        let _ = writeln!(w, "{pad}}}");
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    fn description() -> Description {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../modelDescription");
        crate::load(&dir).unwrap().0
    }

    #[test]
    fn modules_arrays_and_structs() {
        let r = rust(&description());
        for line in [
            "pub const SURGE: &str = \"platform.limit.velocity.surge\";",
            "pub const AXES: [&str; 6] = [SURGE, SWAY, HEAVE, ROLL, PITCH, YAW];",
            "pub const GAIN: [&str; 3] = [x::GAIN, y::GAIN, z::GAIN];",
            "pub const AXES: [&str; 4] = [W, X, Y, Z];",
            "pub const FRAME: &str = \"frame\";",
            "pub struct PitchRoll {",
            "pub struct Canal {",
            "pub const NAMES: super::super::Canal = super::super::Canal { threshold: \"optimal.yaw.canal.threshold\",",
        ] {
            assert!(r.contains(line), "{line}");
        }
        // adaptive.{x,y,z} differ below the axis: no arrays across them.
        assert!(!r.contains("[x::W1, y::W1, z::W1]"));
    }

    #[test]
    fn numbered_families_are_axis_modules() {
        let r = rust(&description());
        for line in [
            "pub const JOINT_X: [&str; 6] = [joint1::X, joint2::X, joint3::X, joint4::X, joint5::X, joint6::X];",
            "pub const JOINT_AZIMUTH: [&str; 6] = [joint1::AZIMUTH, joint2::AZIMUTH,",
            "pub const ACTUATOR_CRANK_RATE: [&str; 6] = [actuator1::CRANK_RATE,",
        ] {
            assert!(r.contains(line), "{line}");
        }
        // The members of a family are axis modules, not a repeated sub-tree.
        assert!(!r.contains("struct Actuator1Actuator2"));
    }

    #[test]
    fn joint_numbers_are_an_axis_set() {
        let mut d = description();
        let v = d.variables[0].clone();
        for i in 1..=6 {
            let mut j = v.clone();
            j.name = format!("hexapod.joint.{i}");
            d.variables.push(j);
        }
        let r = rust(&d);
        assert!(r.contains("pub const _6: &str = \"hexapod.joint.6\";"));
        assert!(r.contains("pub const AXES: [&str; 6] = [_1, _2, _3, _4, _5, _6];"));
    }

    #[test]
    fn two_names_with_one_identifier_are_an_error() {
        let mut d = description();
        let mut v = d.variables[0].clone();
        v.name = "cns.gain.f_omega".into();
        d.variables.push(v);
        let e = check(&d).unwrap_err();
        assert!(e.contains("`cns.gain`") && e.contains("F_OMEGA"), "{e}");
        assert!(check(&description()).is_ok());
    }
}
