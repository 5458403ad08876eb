//! `modelDescription.xml`, generated from the variable table, and the instantiation token
//! (GUID) derived from a hash of that text.

use super::logging::Category;
use super::variables::{
    unit_definitions, variables, Access, Causality, EnumType, VarType, Variable, N_INPUTS,
};
use super::MODEL_IDENTIFIER;
use pelvic_core::model::gait::DEFAULT_STRIDE_TIME_S;
use std::fmt::Write as _;
use std::sync::OnceLock;

/// The GUID placeholder hashed in place of the real token.
const GUID_PLACEHOLDER: &str = "{00000000-0000-0000-0000-000000000000}";

/// Escape text for an XML attribute value.
pub fn escape(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&apos;"),
            c => o.push(c),
        }
    }
    o
}

/// A real number as xs:double text that reads back to the same f64 (shortest round trip).
pub fn real(x: f64) -> String {
    format!("{x:?}")
}

fn value_text(v: &Variable, x: f64) -> String {
    match v.ty {
        VarType::Real => real(x),
        VarType::Integer | VarType::Enumeration(_) => format!("{}", x as i64),
        VarType::Boolean => if x != 0.0 { "true" } else { "false" }.into(),
    }
}

/// FNV-1a, 128 bits.
fn fnv1a128(bytes: &[u8]) -> u128 {
    let mut h: u128 = 0x6c62_272e_07bb_0142_62b8_2175_6295_c58d;
    for b in bytes {
        h ^= u128::from(*b);
        h = h.wrapping_mul(0x0000_0000_0100_0000_0000_0000_0000_013b);
    }
    h
}

/// Format 128 bits as an RFC 9562 version-8 (custom) UUID in braces.
fn guid_from(h: u128) -> String {
    let h = (h & !(0xf << 76)) | (0x8 << 76); // version 8
    let h = (h & !(0x3 << 62)) | (0x2 << 62); // variant 10
    let hex = format!("{h:032x}");
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

/// The instantiation token: a GUID made from the FNV-1a 128-bit hash of the model
/// description (with a zero GUID in its place). Any change of the variable table changes it.
pub fn guid() -> &'static str {
    static GUID: OnceLock<String> = OnceLock::new();
    GUID.get_or_init(|| guid_from(fnv1a128(render(GUID_PLACEHOLDER).as_bytes())))
}

/// A 64-bit hash of the instantiation token, written into serialized FMU states.
pub fn token_hash() -> u64 {
    static HASH: OnceLock<u64> = OnceLock::new();
    *HASH.get_or_init(|| fnv1a128(guid().as_bytes()) as u64)
}

/// The complete `modelDescription.xml` text.
pub fn model_description_xml() -> String {
    render(guid())
}

fn render(guid: &str) -> String {
    let vars = variables();
    let mut x = String::new();
    let w = &mut x;
    // `write!` into a String cannot fail.
    macro_rules! out {
        ($($t:tt)*) => { let _ = writeln!(w, $($t)*); };
    }
    out!(r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    out!("<fmiModelDescription");
    out!(r#"  fmiVersion="2.0""#);
    out!(r#"  modelName="{MODEL_IDENTIFIER}""#);
    out!(r#"  guid="{guid}""#);
    out!(
        r#"  description="{}""#,
        escape(
            "Pelvis and passive pelvic assist device during treadmill walking: Newton–Euler \
             dynamics of the pelvis (ψ, θ, φ) with six spring–mass rods and body-weight support, \
             prescribed single-support gait (Fukuchi 2018, OpenSim gait2354), fixed-step RK4 \
             landing on every stance switch"
        )
    );
    out!(r#"  version="{}""#, env!("CARGO_PKG_VERSION"));
    out!(r#"  license="MIT""#);
    out!(
        r#"  generationTool="pelvic-assist {}""#,
        env!("CARGO_PKG_VERSION")
    );
    out!(r#"  variableNamingConvention="structured""#);
    out!(r#"  numberOfEventIndicators="0">"#);
    out!(
        r#"  <CoSimulation modelIdentifier="{MODEL_IDENTIFIER}" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>"#
    );

    out!("  <UnitDefinitions>");
    for (name, base, display) in unit_definitions() {
        out!(r#"    <Unit name="{}">"#, escape(name));
        let exps: String = base
            .iter()
            .filter(|(_, e)| *e != 0)
            .map(|(b, e)| format!(r#" {b}="{e}""#))
            .collect();
        out!("      <BaseUnit{exps}/>");
        for (d, factor) in display {
            out!(
                r#"      <DisplayUnit name="{}" factor="{}"/>"#,
                escape(d),
                real(*factor)
            );
        }
        out!("    </Unit>");
    }
    out!("  </UnitDefinitions>");

    out!("  <TypeDefinitions>");
    for e in EnumType::ALL {
        out!(r#"    <SimpleType name="{}">"#, e.type_name());
        out!("      <Enumeration>");
        for (name, value, description) in e.items() {
            out!(
                r#"        <Item name="{name}" value="{value}" description="{}"/>"#,
                escape(description)
            );
        }
        out!("      </Enumeration>");
        out!("    </SimpleType>");
    }
    out!("  </TypeDefinitions>");

    out!("  <LogCategories>");
    for c in Category::ALL {
        out!(
            r#"    <Category name="{}" description="{}"/>"#,
            c.name(),
            escape(c.description())
        );
    }
    out!("  </LogCategories>");

    out!(
        r#"  <DefaultExperiment startTime="0.0" stopTime="{}" stepSize="{}"/>"#,
        real(2.0 * DEFAULT_STRIDE_TIME_S),
        real(pelvic_core::sim::SimConfig::default().max_step_s)
    );

    out!("  <ModelVariables>");
    for v in vars {
        out!(r#"    <!-- index {} -->"#, v.index());
        let mut attrs = format!(
            r#"name="{}" valueReference="{}""#,
            escape(&v.name),
            v.value_reference
        );
        let _ = write!(attrs, r#" description="{}""#, escape(&v.description));
        let _ = write!(attrs, r#" causality="{}""#, v.causality.xml_name());
        let _ = write!(attrs, r#" variability="{}""#, v.variability.xml_name());
        if let Some(i) = v.initial {
            let _ = write!(attrs, r#" initial="{}""#, i.xml_name());
        }
        out!("    <ScalarVariable {attrs}>");
        let mut t = String::new();
        if let VarType::Enumeration(e) = v.ty {
            let _ = write!(t, r#" declaredType="{}""#, e.type_name());
        }
        if let Some(u) = v.unit {
            let _ = write!(t, r#" unit="{}""#, escape(u));
        }
        if let Some(d) = v.display_unit {
            let _ = write!(t, r#" displayUnit="{}""#, escape(d));
        }
        if let Some(m) = v.min {
            let _ = write!(t, r#" min="{}""#, value_text(v, m));
        }
        if let Some(m) = v.max {
            let _ = write!(t, r#" max="{}""#, value_text(v, m));
        }
        if let Some(n) = v.nominal {
            let _ = write!(t, r#" nominal="{}""#, real(n));
        }
        if let Some(s) = v.start {
            let _ = write!(t, r#" start="{}""#, value_text(v, s));
        }
        out!("      <{}{t}/>", v.ty.xml_name());
        out!("    </ScalarVariable>");
    }
    out!("  </ModelVariables>");

    // ModelStructure: 1-based positions in ModelVariables, never value references.
    let input_index: Vec<usize> = (0..N_INPUTS)
        .map(|k| {
            vars.iter()
                .find(|v| v.access == Access::Input(k))
                .expect("every input is in the table")
                .index()
        })
        .collect();
    out!("  <ModelStructure>");
    out!("    <Outputs>");
    for v in vars.iter().filter(|v| v.causality == Causality::Output) {
        let Access::Output(id) = v.access else {
            unreachable!("outputs are read from the simulator")
        };
        let deps: Vec<String> = id
            .input_dependencies()
            .iter()
            .map(|k| input_index[*k].to_string())
            .collect();
        out!(
            r#"      <Unknown index="{}" dependencies="{}"/>"#,
            v.index(),
            deps.join(" ")
        );
    }
    out!("    </Outputs>");
    out!("    <InitialUnknowns>");
    for v in vars.iter().filter(|v| v.causality == Causality::Output) {
        out!(r#"      <Unknown index="{}"/>"#, v.index());
    }
    out!("    </InitialUnknowns>");
    out!("  </ModelStructure>");
    out!("</fmiModelDescription>");
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn guid_is_stable_and_well_formed() {
        let g = guid();
        assert_eq!(g.len(), 38);
        assert!(g.starts_with('{') && g.ends_with('}'));
        assert_eq!(&g[15..16], "8", "version nibble");
        assert!(model_description_xml().contains(g));
        assert_eq!(guid_from(fnv1a128(render(GUID_PLACEHOLDER).as_bytes())), g);
    }

    #[test]
    fn numbers_round_trip() {
        for x in [0.35, -1.22, 1e-6, 675.6, std::f64::consts::PI, 2943.0] {
            assert_eq!(real(x).parse::<f64>().unwrap(), x);
        }
    }
}
