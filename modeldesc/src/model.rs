//! The typed model description: every attribute the FMU's interface has, as Rust types.

use std::fmt;

/// An error naming the file and the variable (or section) it is about.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Error(pub String);

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "modelDescription/: {}", self.0)
    }
}

impl std::error::Error for Error {}

pub type Result<T> = std::result::Result<T, Error>;

pub(crate) fn err<T>(msg: impl Into<String>) -> Result<T> {
    Err(Error(msg.into()))
}

/// Declares a string-valued enum with its spelling in the XML.
macro_rules! spelled {
    ($(#[$m:meta])* $name:ident { $($variant:ident = $text:literal),+ $(,)? }) => {
        $(#[$m])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum $name { $($variant),+ }
        impl $name {
            pub const ALL: &'static [$name] = &[$($name::$variant),+];
            /// The spelling in the model description.
            pub fn as_str(self) -> &'static str {
                match self { $($name::$variant => $text),+ }
            }
            /// The variant of a spelling, or an error naming the attribute's allowed values.
            pub fn parse(s: &str) -> Result<Self> {
                match s {
                    $($text => Ok($name::$variant),)+
                    _ => err(format!(
                        "{:?} is not a {} (one of {:?})",
                        s,
                        stringify!($name),
                        [$($text),+]
                    )),
                }
            }
        }
    };
}

spelled!(
    /// The causality of a variable (those this FMU uses).
    Causality { Parameter = "parameter", Input = "input", Output = "output" }
);
spelled!(
    /// The variability of a variable (those this FMU uses).
    Variability { Fixed = "fixed", Tunable = "tunable", Discrete = "discrete", Continuous = "continuous" }
);
spelled!(
    /// The `initial` attribute (those this FMU uses: parameters are exact, outputs calculated).
    Initial { Exact = "exact", Calculated = "calculated" }
);
spelled!(
    /// The base type of a variable, by its FMI 2.0 element name.
    Kind { Real = "Real", Integer = "Integer", Boolean = "Boolean", Enumeration = "Enumeration", String = "String" }
);
spelled!(
    /// The SI base units of a `<BaseUnit>` (FMI 2.0 §2.2.2, FMI 3.0 §2.4.3).
    SiBase { Kg = "kg", M = "m", S = "s", A = "A", K = "K", Mol = "mol", Cd = "cd", Rad = "rad" }
);

impl Kind {
    /// The element name in an FMI 3.0 description.
    pub fn fmi3_element(self) -> &'static str {
        match self {
            Kind::Real => "Float64",
            Kind::Integer => "Int32",
            Kind::Boolean => "Boolean",
            Kind::Enumeration => "Enumeration",
            Kind::String => "String",
        }
    }
}

/// A start, min or max value, typed by the variable's base type.
#[derive(Clone, Debug, PartialEq)]
pub enum Scalar {
    Real(f64),
    Integer(i64),
    Boolean(bool),
    /// The start of a String variable: any UTF-8 text, taken as written (not trimmed).
    String(String),
}

impl Scalar {
    /// Parses `text` as a value of `kind`.
    pub fn parse(kind: Kind, text: &str) -> Result<Self> {
        let bad = || err(format!("{text:?} is not a {} value", kind.as_str()));
        match kind {
            Kind::Real => match text.trim().parse::<f64>() {
                Ok(x) => Ok(Scalar::Real(x)),
                Err(_) => bad(),
            },
            Kind::Integer | Kind::Enumeration => match text.trim().parse::<i64>() {
                Ok(x) => Ok(Scalar::Integer(x)),
                Err(_) => bad(),
            },
            Kind::Boolean => match text.trim() {
                "true" | "1" => Ok(Scalar::Boolean(true)),
                "false" | "0" => Ok(Scalar::Boolean(false)),
                _ => bad(),
            },
            Kind::String => Ok(Scalar::String(text.to_string())),
        }
    }
    /// The value as f64 (a Boolean is 0 or 1; a String, which has no number, NaN).
    pub fn as_f64(&self) -> f64 {
        match self {
            Scalar::Real(x) => *x,
            Scalar::Integer(i) => *i as f64,
            Scalar::Boolean(b) => f64::from(u8::from(*b)),
            Scalar::String(_) => f64::NAN,
        }
    }
    /// The text of a String value, `None` for the other types.
    pub fn as_str(&self) -> Option<&str> {
        match self {
            Scalar::String(s) => Some(s),
            _ => None,
        }
    }
}

impl fmt::Display for Scalar {
    /// The shortest text that parses back to the same value.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Scalar::Real(x) => write!(f, "{x}"),
            Scalar::Integer(i) => write!(f, "{i}"),
            Scalar::Boolean(b) => write!(f, "{b}"),
            Scalar::String(s) => f.write_str(s),
        }
    }
}

/// A display unit: value in display unit = factor · value in the unit.
#[derive(Clone, Debug, PartialEq)]
pub struct DisplayUnit {
    pub name: String,
    pub factor: f64,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Unit {
    pub name: String,
    /// Exponents of the SI base units, in the order written.
    pub base: Vec<(SiBase, i32)>,
    pub display: Vec<DisplayUnit>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Item {
    pub name: String,
    pub value: i32,
    pub description: String,
}

/// An enumeration type (`SimpleType` with `Enumeration` in FMI 2.0, `EnumerationType` in 3.0).
#[derive(Clone, Debug, PartialEq)]
pub struct EnumType {
    pub name: String,
    pub description: String,
    pub items: Vec<Item>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct LogCategory {
    pub name: String,
    pub description: String,
}

/// The co-simulation capabilities (named as in FMI 2.0; the FMI 3.0 writer renames them).
#[derive(Clone, Debug, PartialEq)]
pub struct CoSimulation {
    pub needs_execution_tool: bool,
    pub can_handle_variable_communication_step_size: bool,
    pub can_interpolate_inputs: bool,
    pub max_output_derivative_order: u32,
    pub can_run_asynchronuously: bool,
    pub can_be_instantiated_only_once_per_process: bool,
    pub can_not_use_memory_management_functions: bool,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub provides_directional_derivative: bool,
}

#[derive(Clone, Debug, PartialEq)]
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub step_size: f64,
}

/// Everything but the variables: model.xml.
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    pub model_name: String,
    pub model_identifier: String,
    pub description: String,
    pub author: String,
    pub copyright: String,
    pub license: String,
    pub co_simulation: CoSimulation,
    pub units: Vec<Unit>,
    pub types: Vec<EnumType>,
    pub log_categories: Vec<LogCategory>,
    pub default_experiment: Option<DefaultExperiment>,
}

impl Model {
    pub fn enum_type(&self, name: &str) -> Option<&EnumType> {
        self.types.iter().find(|t| t.name == name)
    }
    pub fn unit(&self, name: &str) -> Option<&Unit> {
        self.units.iter().find(|u| u.name == name)
    }
}

/// One variable of the interface.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    pub name: String,
    pub kind: Kind,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub start: Option<Scalar>,
    pub min: Option<Scalar>,
    pub max: Option<Scalar>,
    pub unit: Option<String>,
    pub declared_type: Option<String>,
    pub description: String,
    /// Where a parameter's default comes from (written after the description in brackets).
    pub source: Option<String>,
    /// The file of `modelDescription/variables/` that declares it.
    pub file: String,
    /// The FMI 2.0 value reference: per base type (Real; Integer and Enumeration; Boolean),
    /// in declaration order.
    pub vr: u32,
    /// For the generated Integer alias `<name>Code` of an Enumeration: that Enumeration's name.
    pub alias_of: Option<String>,
    /// The sizes of an array variable's dimensions (FMI 3.0 `<Dimension start="..."/>`, in
    /// order, row-major); empty for a scalar.
    pub dimensions: Vec<u64>,
    /// Declared in the FMI 3.0 description only (`fmi3Only="true"`): every array variable,
    /// since FMI 2.0 has none. Such a variable has no FMI 2.0 value reference; `vr` numbers it
    /// among the FMI 3.0-only variables of its slot (for arrays: the offset of its first
    /// element in the flat store of array elements).
    pub fmi3_only: bool,
}

impl Variable {
    /// The description as written into the FMU: with its source in brackets.
    pub fn full_description(&self) -> String {
        match &self.source {
            Some(s) => format!("{} [source: {s}]", self.description),
            None => self.description.clone(),
        }
    }
    /// The index of the value-reference space: the FMI 2.0 ones (0 Real, 1
    /// Integer/Enumeration, 2 Boolean, 3 String), and 4 for the elements of the FMI 3.0-only
    /// Float64 arrays.
    pub fn slot(&self) -> usize {
        match self.kind {
            _ if !self.dimensions.is_empty() => ARRAY_SLOT,
            Kind::Real => 0,
            Kind::Integer | Kind::Enumeration => 1,
            Kind::Boolean => 2,
            Kind::String => 3,
        }
    }
    /// The number of values: the product of the dimensions (1 for a scalar).
    pub fn elements(&self) -> u64 {
        self.dimensions.iter().product()
    }
    /// The display unit of the unit, if it has one (the first).
    pub fn display_unit<'m>(&self, model: &'m Model) -> Option<&'m str> {
        let u = model.unit(self.unit.as_deref()?)?;
        u.display.first().map(|d| d.name.as_str())
    }
}

/// The value-reference space of the elements of the FMI 3.0-only Float64 arrays
/// ([`Variable::slot`]); the FMI 2.0 spaces are 0 to 3.
pub const ARRAY_SLOT: usize = 4;

/// The whole interface: model.xml and the variables, in declaration order.
#[derive(Clone, Debug, PartialEq)]
pub struct Description {
    pub model: Model,
    pub variables: Vec<Variable>,
}

impl Description {
    pub fn variable(&self, name: &str) -> Option<&Variable> {
        self.variables.iter().find(|v| v.name == name)
    }
    /// The variables of the FMI 2.0 description (all but the FMI 3.0-only ones), in order.
    pub fn fmi2_variables(&self) -> impl Iterator<Item = &Variable> {
        self.variables.iter().filter(|v| !v.fmi3_only)
    }
    /// The items of an Enumeration, or of the Enumeration an Integer alias stands for.
    pub fn items(&self, v: &Variable) -> &[Item] {
        let ty = match &v.alias_of {
            Some(e) => self.variable(e).and_then(|e| e.declared_type.as_deref()),
            None => v.declared_type.as_deref(),
        };
        ty.and_then(|t| self.model.enum_type(t))
            .map(|t| t.items.as_slice())
            .unwrap_or(&[])
    }
    /// The FMI 3.0 value reference: unique over all variables, the declaration index.
    pub fn fmi3_vr(&self, v: &Variable) -> u32 {
        self.variables
            .iter()
            .position(|x| x.name == v.name)
            .expect("a variable of this description") as u32
    }
}

/// The suffix of the Integer alias generated for every Enumeration parameter and input:
/// `algorithm` → `algorithmCode` (see model.xml, "Integer aliases").
pub const ALIAS_SUFFIX: &str = "Code";
