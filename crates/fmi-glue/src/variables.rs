//! The version-neutral vocabulary of a variable table: types, causality, variability,
//! initial, enumeration types, unit definitions, one [`Variable`] row and its value check,
//! and the value-reference dispatch ([`Family`], [`lookup`]) every get/set of either
//! version goes through. Each version names the types its own way
//! ([`VarType::fmi2_name`], [`VarType::fmi3_name`]).
//!
//! The checks fail with the glue's [`Error`] (variable name, value reference, value, bounds,
//! unit).
//!
//! A model owns one ordered table (`&'static [Variable<A>]`, `A` its own "where the value
//! lives" type); value references are the 0-based positions in it (one namespace for every
//! type) and the ModelStructure index of a variable is its position + 1.

use crate::error::Error;

/// An item of an enumeration type: (name, value, description).
pub type EnumItem = (&'static str, i32, &'static str);

/// An enumeration type of the model (a TypeDefinitions `SimpleType`).
#[derive(Debug, PartialEq, Eq)]
pub struct EnumType {
    /// Declared type name (`Model.Type`).
    pub name: &'static str,
    /// The items, in declaration order.
    pub items: &'static [EnumItem],
}

impl EnumType {
    /// Declared type name.
    pub fn type_name(&self) -> &'static str {
        self.name
    }

    /// Items: (name, value, description).
    pub fn items(&self) -> &'static [EnumItem] {
        self.items
    }

    /// Whether `v` is one of the item values.
    pub fn contains(&self, v: i32) -> bool {
        self.items.iter().any(|&(_, value, _)| value == v)
    }
}

/// Type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VarType {
    /// A 64-bit float: `fmi2Real`, `fmi3Float64`.
    Float64,
    /// A 32-bit integer: `fmi2Integer`, `fmi3Int32`.
    Int32,
    /// A Boolean: `fmi2Boolean`, `fmi3Boolean`.
    Boolean,
    /// A value of a declared enumeration type (`fmi2Integer`, `fmi3Int64`).
    Enumeration(&'static EnumType),
}

impl VarType {
    /// The FMI 2.0 XML element name.
    pub fn fmi2_name(self) -> &'static str {
        match self {
            VarType::Float64 => "Real",
            VarType::Int32 => "Integer",
            VarType::Boolean => "Boolean",
            VarType::Enumeration(_) => "Enumeration",
        }
    }

    /// The FMI 3.0 XML element name.
    pub fn fmi3_name(self) -> &'static str {
        match self {
            VarType::Float64 => "Float64",
            VarType::Int32 => "Int32",
            VarType::Boolean => "Boolean",
            VarType::Enumeration(_) => "Enumeration",
        }
    }

    /// The declared type name of an enumeration, else the FMI 3.0 element name.
    pub fn type_name(self) -> &'static str {
        match self {
            VarType::Enumeration(e) => e.type_name(),
            t => t.fmi3_name(),
        }
    }

    /// A value of this type as text (xs:double shortest round trip, integer, `true`/`false`).
    pub fn value_text(self, x: f64) -> String {
        match self {
            VarType::Float64 => real(x),
            VarType::Int32 | VarType::Enumeration(_) => format!("{}", x as i64),
            VarType::Boolean => if x != 0.0 { "true" } else { "false" }.into(),
        }
    }
}

/// A real number as xs:double text that reads back to the same f64 (shortest round trip).
pub fn real(x: f64) -> String {
    format!("{x:?}")
}

/// FMI causality.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    /// The independent variable (time).
    Independent,
    /// A parameter.
    Parameter,
    /// An input.
    Input,
    /// An output.
    Output,
    /// A local variable (a state derivative or an event indicator, for Model Exchange).
    Local,
}

impl Causality {
    /// XML attribute value.
    pub fn xml_name(self) -> &'static str {
        match self {
            Causality::Independent => "independent",
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
        }
    }
}

/// FMI variability.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    /// Set before initialization only.
    Fixed,
    /// May also be changed between communication points.
    Tunable,
    /// Changes at events only.
    Discrete,
    /// Changes continuously.
    Continuous,
}

impl Variability {
    /// XML attribute value.
    pub fn xml_name(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// FMI `initial` attribute.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    /// The start value is the value.
    Exact,
    /// Computed by the FMU during initialization.
    Calculated,
}

impl Initial {
    /// XML attribute value.
    pub fn xml_name(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Calculated => "calculated",
        }
    }
}

/// One row of a variable table; `A` says where the model keeps the value.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable<A> {
    /// Structured name (`a.b[1].c`).
    pub name: String,
    /// Value reference (= position in the table).
    pub value_reference: u32,
    /// Base type.
    pub ty: VarType,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// `initial` attribute, when written.
    pub initial: Option<Initial>,
    /// What it is.
    pub description: String,
    /// SI unit (a UnitDefinitions name).
    pub unit: Option<&'static str>,
    /// Display unit.
    pub display_unit: Option<&'static str>,
    /// Start value (parameters and inputs).
    pub start: Option<f64>,
    /// Minimum (checked by `fmi2Set*`).
    pub min: Option<f64>,
    /// Maximum (checked by `fmi2Set*`).
    pub max: Option<f64>,
    /// Nominal value (scale).
    pub nominal: Option<f64>,
    /// Where the value lives (the model's own dispatch key).
    pub access: A,
}

impl<A> Variable<A> {
    /// 1-based index in ModelVariables (what ModelStructure refers to).
    pub fn index(&self) -> usize {
        self.value_reference as usize + 1
    }

    /// Check `v` against the variable's type and bounds; the error names the variable.
    pub fn check_value(&self, v: f64) -> Result<(), Error> {
        let (name, vr) = (|| self.name.clone(), self.value_reference);
        if !v.is_finite() {
            return Err(Error::NotFinite {
                name: name(),
                vr,
                value: v,
            });
        }
        if let VarType::Enumeration(e) = self.ty {
            if !e.contains(v as i32) {
                return Err(Error::NotAnEnumItem {
                    name: name(),
                    vr,
                    value: v,
                    enum_type: e,
                });
            }
        }
        if let Some(min) = self.min {
            if v < min {
                return Err(Error::BelowMinimum {
                    name: name(),
                    vr,
                    value: v,
                    min,
                    unit: self.unit,
                });
            }
        }
        if let Some(max) = self.max {
            if v > max {
                return Err(Error::AboveMaximum {
                    name: name(),
                    vr,
                    value: v,
                    max,
                    unit: self.unit,
                });
            }
        }
        Ok(())
    }
}

/// A unit definition: name, SI base-unit exponents (in the order written), display units
/// (name, factor).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UnitDef {
    /// Unit name (what `unit` attributes refer to).
    pub name: &'static str,
    /// Base-unit exponents, e.g. `[("kg", 1), ("m", 1), ("s", -2)]`; zeros are not written.
    pub base: &'static [(&'static str, i32)],
    /// Display units: (name, factor).
    pub display: &'static [(&'static str, f64)],
}

/// The units of `all` that some variable of `vars` uses, in the order of `all`.
pub fn used_units<A>(all: &[UnitDef], vars: &[Variable<A>]) -> Vec<UnitDef> {
    all.iter()
        .filter(|u| vars.iter().any(|v| v.unit == Some(u.name)))
        .copied()
        .collect()
}

/// Which get/set family a call belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Family {
    /// `fmi2GetReal` / `fmi2SetReal`, `fmi3GetFloat64` / `fmi3SetFloat64`.
    Real,
    /// `fmi2GetInteger` / `fmi2SetInteger` (Int32 and Enumeration variables).
    Integer,
    /// `fmi2GetBoolean` / `fmi2SetBoolean`, `fmi3GetBoolean` / `fmi3SetBoolean`.
    Boolean,
    /// `fmi3GetInt32` / `fmi3SetInt32` (Int32 variables only).
    Int32,
    /// `fmi3GetInt64` / `fmi3SetInt64` (FMI 3.0 accesses enumerations as Int64).
    Int64,
}

impl Family {
    /// Whether a variable of type `ty` belongs to this family.
    pub fn accepts(self, ty: VarType) -> bool {
        matches!(
            (self, ty),
            (Family::Real, VarType::Float64)
                | (Family::Integer, VarType::Int32)
                | (Family::Integer, VarType::Enumeration(_))
                | (Family::Int32, VarType::Int32)
                | (Family::Int64, VarType::Enumeration(_))
                | (Family::Boolean, VarType::Boolean)
        )
    }

    /// The family's name in messages.
    pub fn name(self) -> &'static str {
        match self {
            Family::Real => "Real (Float64)",
            Family::Integer => "Integer or Enumeration",
            Family::Boolean => "Boolean",
            Family::Int32 => "Int32",
            Family::Int64 => "Int64 (Enumeration)",
        }
    }

    /// The FMI 2.0 family of a variable of type `ty`.
    pub fn of(ty: VarType) -> Family {
        match ty {
            VarType::Float64 => Family::Real,
            VarType::Boolean => Family::Boolean,
            VarType::Int32 | VarType::Enumeration(_) => Family::Integer,
        }
    }
}

/// Read `vals[i]` of an `fmi2Set*` call as f64.
pub trait SetValue: Copy {
    /// The value as the table stores it.
    fn as_f64(self) -> f64;
}
impl SetValue for f64 {
    fn as_f64(self) -> f64 {
        self
    }
}
impl SetValue for i32 {
    fn as_f64(self) -> f64 {
        f64::from(self)
    }
}
impl SetValue for i64 {
    fn as_f64(self) -> f64 {
        self as f64
    }
}
impl SetValue for bool {
    fn as_f64(self) -> f64 {
        f64::from(u8::from(self))
    }
}

/// The variable of `vars` with value reference `vr`, if it belongs to `family`.
pub fn lookup<A>(vars: &[Variable<A>], vr: u32, family: Family) -> Result<&Variable<A>, Error> {
    let v = vars
        .get(vr as usize)
        .ok_or_else(|| Error::UnknownValueReference {
            vr,
            count: vars.len(),
        })?;
    if !family.accepts(v.ty) {
        return Err(Error::WrongType {
            vr,
            name: v.name.clone(),
            given: v.ty.type_name(),
            expected: family,
        });
    }
    Ok(v)
}

#[cfg(test)]
mod tests {
    use super::*;

    static SIDE: EnumType = EnumType {
        name: "M.Side",
        items: &[("a", 1, "first"), ("b", 2, "second")],
    };

    fn var(ty: VarType) -> Variable<()> {
        Variable {
            name: "x".into(),
            value_reference: 0,
            ty,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            description: String::new(),
            unit: Some("m"),
            display_unit: None,
            start: Some(1.0),
            min: Some(0.0),
            max: Some(2.0),
            nominal: None,
            access: (),
        }
    }

    #[test]
    fn values_are_checked_and_dispatched() {
        let v = var(VarType::Float64);
        assert!(v.check_value(1.5).is_ok());
        assert!(v
            .check_value(2.5)
            .unwrap_err()
            .to_string()
            .contains("above its maximum 2 m"));
        assert!(v
            .check_value(f64::NAN)
            .unwrap_err()
            .to_string()
            .contains("not a finite"));
        let e = var(VarType::Enumeration(&SIDE));
        assert!(e.check_value(2.0).is_ok());
        assert!(e
            .check_value(0.0)
            .unwrap_err()
            .to_string()
            .contains("1 = a, 2 = b"));
        let table = [v, e];
        assert!(lookup(&table, 1, Family::Integer).is_ok());
        assert!(lookup(&table, 1, Family::Real)
            .unwrap_err()
            .to_string()
            .contains("`x`, a M.Side variable, not Real"));
        assert!(lookup(&table, 7, Family::Real)
            .unwrap_err()
            .to_string()
            .contains("unknown value reference 7 (this FMU has 0..1)"));
    }

    #[test]
    fn numbers_round_trip() {
        for x in [0.35, -1.22, 1e-6, 675.6, std::f64::consts::PI, 2943.0] {
            assert_eq!(real(x).parse::<f64>().unwrap(), x);
        }
    }
}
