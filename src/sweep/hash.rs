//! A job's name on disk: the SHA-256 of its canonical JSON, so that equal jobs share one result
//! file whatever the spelling of the spec, and a job that differs in any field gets another.

use serde_json::Value;
use sha2::{Digest, Sha256};
use std::fmt::Write as _;

/// `v` as canonical JSON text: no whitespace, object keys sorted by their bytes at every level,
/// numbers as serde_json writes them (shortest round-trip form). Independent of serde_json's
/// map ordering features.
pub fn canonical_json(v: &Value) -> String {
    let mut s = String::new();
    write_canonical(v, &mut s);
    s
}

fn write_canonical(v: &Value, s: &mut String) {
    match v {
        Value::Object(map) => {
            let mut keys: Vec<&String> = map.keys().collect();
            keys.sort();
            s.push('{');
            for (i, k) in keys.into_iter().enumerate() {
                if i > 0 {
                    s.push(',');
                }
                s.push_str(&Value::String(k.clone()).to_string());
                s.push(':');
                write_canonical(&map[k], s);
            }
            s.push('}');
        }
        Value::Array(items) => {
            s.push('[');
            for (i, x) in items.iter().enumerate() {
                if i > 0 {
                    s.push(',');
                }
                write_canonical(x, s);
            }
            s.push(']');
        }
        scalar => s.push_str(&scalar.to_string()),
    }
}

/// The SHA-256 of `bytes` as 64 lowercase hex digits (what `sha256sum` prints).
pub fn sha256_hex(bytes: &[u8]) -> String {
    let digest = Sha256::digest(bytes);
    let mut s = String::with_capacity(64);
    for b in digest.iter() {
        let _ = write!(s, "{b:02x}");
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sha256_matches_the_published_test_vectors() {
        // FIPS 180-2, appendix B.1 and the empty message.
        assert_eq!(
            sha256_hex(b"abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
        );
        assert_eq!(
            sha256_hex(b""),
            "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855"
        );
    }

    #[test]
    fn canonical_json_sorts_keys_at_every_level_and_drops_whitespace() {
        let a: Value = serde_json::from_str(r#"{"b": [1, {"z": 1, "a": 2}], "a": 0.1}"#).unwrap();
        let b: Value = serde_json::from_str(r#"{"a":0.1,"b":[1,{"a":2,"z":1}]}"#).unwrap();
        assert_eq!(canonical_json(&a), r#"{"a":0.1,"b":[1,{"a":2,"z":1}]}"#);
        assert_eq!(canonical_json(&a), canonical_json(&b));
        let c: Value = serde_json::from_str(r#"{"k\"ey": "v\n"}"#).unwrap();
        assert_eq!(canonical_json(&c), r#"{"k\"ey":"v\n"}"#);
    }
}
