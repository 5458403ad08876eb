//! Strict JSON input for designs, jobs and pin files: a file must be an object, a key given
//! twice anywhere is refused, and every error names the path of the offending key
//! (`cmaes.population_size`, `pins.rod1.k`, `rods[2].x_o_m`).

use serde::de::{self, DeserializeOwned, DeserializeSeed, MapAccess, SeqAccess, Visitor};
use std::collections::HashSet;
use std::fmt;

/// Why a JSON input was refused.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum JsonError {
    /// Not JSON at all.
    #[error("not JSON: {0}")]
    Syntax(String),
    /// The top level is not an object.
    #[error("expected a JSON object, found {found}")]
    NotAnObject {
        /// What was found (`an array`, `a number`, …).
        found: &'static str,
    },
    /// A key given twice in one object.
    #[error("key `{path}` given twice")]
    Duplicate {
        /// The key's path.
        path: String,
    },
    /// A value that does not fit (unknown key, wrong type, missing key).
    #[error("at `{path}`: {message}")]
    Invalid {
        /// The path of the offending key (`.` for the top level).
        path: String,
        /// What is wrong.
        message: String,
    },
}

/// Parse `text` as a `T`, strictly: an object at the top, no key twice, errors with paths.
pub fn from_str_strict<T: DeserializeOwned>(text: &str) -> Result<T, JsonError> {
    let top = check(text)?;
    if top != "an object" {
        return Err(JsonError::NotAnObject { found: top });
    }
    let mut d = serde_json::Deserializer::from_str(text);
    serde_path_to_error::deserialize(&mut d).map_err(|e| JsonError::Invalid {
        path: e.path().to_string(),
        message: e.inner().to_string(),
    })
}

/// Walk `text`, refusing a key given twice; the kind of its top-level value.
fn check(text: &str) -> Result<&'static str, JsonError> {
    let mut d = serde_json::Deserializer::from_str(text);
    let kind = Walk {
        path: String::new(),
    }
    .deserialize(&mut d)
    .map_err(|e| {
        let msg = e.to_string();
        match msg.strip_prefix(DUPLICATE) {
            Some(rest) => JsonError::Duplicate {
                path: rest.split(" at line").next().unwrap_or(rest).to_string(),
            },
            None => JsonError::Syntax(msg),
        }
    })?;
    d.end().map_err(|e| JsonError::Syntax(e.to_string()))?;
    Ok(kind)
}

/// The prefix of the walker's duplicate-key error (the path follows).
const DUPLICATE: &str = "duplicate key: ";

/// A walk over a JSON value that keeps the path of where it is.
struct Walk {
    path: String,
}

impl Walk {
    fn key(&self, k: &str) -> Walk {
        Walk {
            path: if self.path.is_empty() {
                k.to_string()
            } else {
                format!("{}.{k}", self.path)
            },
        }
    }
}

impl<'de> DeserializeSeed<'de> for Walk {
    type Value = &'static str;
    fn deserialize<D: de::Deserializer<'de>>(self, d: D) -> Result<Self::Value, D::Error> {
        d.deserialize_any(self)
    }
}

impl<'de> Visitor<'de> for Walk {
    type Value = &'static str;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("any JSON value")
    }

    fn visit_map<A: MapAccess<'de>>(self, mut m: A) -> Result<Self::Value, A::Error> {
        let mut seen = HashSet::new();
        while let Some(k) = m.next_key::<String>()? {
            let inner = self.key(&k);
            if !seen.insert(k) {
                return Err(de::Error::custom(format!("{DUPLICATE}{}", inner.path)));
            }
            m.next_value_seed(inner)?;
        }
        Ok("an object")
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut s: A) -> Result<Self::Value, A::Error> {
        let mut i = 0;
        while s
            .next_element_seed(Walk {
                path: format!("{}[{i}]", self.path),
            })?
            .is_some()
        {
            i += 1;
        }
        Ok("an array")
    }

    fn visit_bool<E>(self, _: bool) -> Result<Self::Value, E> {
        Ok("a boolean")
    }
    fn visit_i64<E>(self, _: i64) -> Result<Self::Value, E> {
        Ok("a number")
    }
    fn visit_u64<E>(self, _: u64) -> Result<Self::Value, E> {
        Ok("a number")
    }
    fn visit_f64<E>(self, _: f64) -> Result<Self::Value, E> {
        Ok("a number")
    }
    fn visit_str<E>(self, _: &str) -> Result<Self::Value, E> {
        Ok("a string")
    }
    fn visit_unit<E>(self) -> Result<Self::Value, E> {
        Ok("null")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::BTreeMap;

    #[test]
    fn duplicates_anywhere_are_refused_with_their_path() {
        let e = from_str_strict::<BTreeMap<String, f64>>(r#"{"rod1.k": 1, "rod1.k": 2}"#);
        assert_eq!(
            e.unwrap_err(),
            JsonError::Duplicate {
                path: "rod1.k".into()
            }
        );
        let e = from_str_strict::<serde_json::Value>(r#"{"a": [{"b": 1}, {"c": 2, "c": 3}]}"#);
        assert_eq!(
            e.unwrap_err(),
            JsonError::Duplicate {
                path: "a[1].c".into()
            }
        );
        assert!(from_str_strict::<serde_json::Value>(r#"{"a": {"c": 2}, "b": {"c": 3}}"#).is_ok());
    }

    #[test]
    fn only_objects_and_paths_in_errors() {
        assert_eq!(
            from_str_strict::<serde_json::Value>("[]").unwrap_err(),
            JsonError::NotAnObject { found: "an array" }
        );
        assert!(matches!(
            from_str_strict::<serde_json::Value>("{").unwrap_err(),
            JsonError::Syntax(_)
        ));
        #[derive(serde::Deserialize, Debug)]
        #[serde(deny_unknown_fields)]
        struct Inner {
            #[allow(dead_code)]
            x: f64,
        }
        #[derive(serde::Deserialize, Debug)]
        struct Outer {
            #[allow(dead_code)]
            inner: Inner,
        }
        let e = from_str_strict::<Outer>(r#"{"inner": {"x": 1, "y": 2}}"#).unwrap_err();
        assert!(
            matches!(&e, JsonError::Invalid { path, .. } if path == "inner.y"),
            "{e}"
        );
    }
}
