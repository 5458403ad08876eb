//! SI units of FMI variables: one catalogue that every model's variable table picks from
//! (`modelDescription.xml` lists the ones its variables use, in this order), and the display
//! unit people read for each (degrees for angles).

use crate::variables::UnitDef;

const DEG: f64 = 180.0 / std::f64::consts::PI;

/// The units, with their SI decomposition (exponents of kg, m, s, rad) and display units.
pub static SI: [UnitDef; 13] = [
    UnitDef {
        name: "s",
        base: &[("s", 1)],
        display: &[],
    },
    UnitDef {
        name: "m",
        base: &[("m", 1)],
        display: &[],
    },
    UnitDef {
        name: "kg",
        base: &[("kg", 1)],
        display: &[],
    },
    UnitDef {
        name: "m/s",
        base: &[("m", 1), ("s", -1)],
        display: &[],
    },
    UnitDef {
        name: "N",
        base: &[("kg", 1), ("m", 1), ("s", -2)],
        display: &[],
    },
    UnitDef {
        name: "N/m",
        base: &[("kg", 1), ("s", -2)],
        display: &[],
    },
    UnitDef {
        name: "N.s/m",
        base: &[("kg", 1), ("s", -1)],
        display: &[],
    },
    UnitDef {
        name: "N.m",
        base: &[("kg", 1), ("m", 2), ("s", -2)],
        display: &[],
    },
    UnitDef {
        name: "rad",
        base: &[("rad", 1)],
        display: &[("deg", DEG)],
    },
    UnitDef {
        name: "rad/s",
        base: &[("s", -1), ("rad", 1)],
        display: &[("deg/s", DEG)],
    },
    UnitDef {
        name: "rad/s2",
        base: &[("s", -2), ("rad", 1)],
        display: &[("deg/s2", DEG)],
    },
    UnitDef {
        name: "N.m/rad",
        base: &[("kg", 1), ("m", 2), ("s", -2), ("rad", -1)],
        display: &[],
    },
    UnitDef {
        name: "N.m.s/rad",
        base: &[("kg", 1), ("m", 2), ("s", -1), ("rad", -1)],
        display: &[],
    },
];

/// The display unit of `unit` (`deg` for `rad`, `deg/s` for `rad/s`, …), if it has one.
pub fn display_unit(unit: &str) -> Option<&'static str> {
    SI.iter()
        .find(|u| u.name == unit)
        .and_then(|u| u.display.first())
        .map(|d| d.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_and_angles_display_in_degrees() {
        let names: std::collections::HashSet<_> = SI.iter().map(|u| u.name).collect();
        assert_eq!(names.len(), SI.len());
        assert_eq!(display_unit("rad"), Some("deg"));
        assert_eq!(display_unit("rad/s2"), Some("deg/s2"));
        assert_eq!(display_unit("N.m"), None);
        assert_eq!(display_unit("furlong"), None);
    }
}
