//! FMU states (`fmi2FMUstate`) and their serialized form (`fmi2SerializeFMUstate`).
//!
//! A state is the instance's mode and the model's snapshot. Serialized, it is a header
//! (the model's 8-byte magic, the glue's framing format [`STATE_FORMAT`], the model's
//! snapshot version [`FmuModel::STATE_VERSION`], hash of the instantiation token, payload
//! length, payload checksum; little endian) followed by the postcard payload. A state of
//! another framing format or snapshot version is refused with both versions named: postcard
//! is not self-describing, so an older layout would otherwise decode into wrong fields.

use crate::error::Error;
use crate::mode::Mode;
use crate::FmuModel;
use serde::{Deserialize, Serialize};

/// Everything that makes up an instance's state: the mode and the model's snapshot.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FmuState<S> {
    /// The mode the instance returns to when the state is set.
    pub mode: Mode,
    /// The model's part.
    pub model: S,
}

impl<S> FmuState<S> {
    /// The mode the instance returns to when the state is set.
    pub fn mode(&self) -> Mode {
        self.mode
    }
}

/// The framing format of a serialized state this glue writes and reads: 1 had no snapshot
/// version; 2 adds it after the format.
pub const STATE_FORMAT: u32 = 2;
/// Bytes of the header: magic, format, snapshot version, token hash, length, checksum.
pub const HEADER_LEN: usize = 8 + 4 + 4 + 8 + 8 + 8;

/// FNV-1a, 64 bits (the payload checksum).
fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in bytes {
        h ^= u64::from(*b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// Serialize a state of model `M`.
pub fn serialize_state<M: FmuModel>(s: &FmuState<M::Snapshot>) -> Vec<u8> {
    let payload = postcard::to_allocvec(s).expect("an FMU state always serializes");
    let mut out = Vec::with_capacity(HEADER_LEN + payload.len());
    out.extend_from_slice(&M::STATE_MAGIC);
    out.extend_from_slice(&STATE_FORMAT.to_le_bytes());
    out.extend_from_slice(&M::STATE_VERSION.to_le_bytes());
    out.extend_from_slice(&M::description().token_hash().to_le_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&fnv1a64(&payload).to_le_bytes());
    out.extend_from_slice(&payload);
    out
}

/// Read a state written by [`serialize_state`]; every header field is checked, and so is
/// the snapshot ([`FmuModel::check_snapshot`], its error wrapped in [`Error::Model`]).
pub fn deserialize_state<M: FmuModel>(bytes: &[u8]) -> Result<FmuState<M::Snapshot>, Error> {
    if bytes.len() < HEADER_LEN {
        return Err(Error::StateTooShort {
            len: bytes.len(),
            header: HEADER_LEN,
        });
    }
    let u32_at = |i: usize| u32::from_le_bytes(bytes[i..i + 4].try_into().expect("4 bytes"));
    let u64_at = |i: usize| u64::from_le_bytes(bytes[i..i + 8].try_into().expect("8 bytes"));
    if bytes[..8] != M::STATE_MAGIC {
        return Err(Error::StateBadMagic);
    }
    let format = u32_at(8);
    if format != STATE_FORMAT {
        return Err(Error::StateFormat {
            format,
            supported: STATE_FORMAT,
        });
    }
    let version = u32_at(12);
    if version != M::STATE_VERSION {
        return Err(Error::StateVersion {
            version,
            supported: M::STATE_VERSION,
        });
    }
    if u64_at(16) != M::description().token_hash() {
        return Err(Error::StateTokenMismatch);
    }
    let len = u64_at(24);
    if len != (bytes.len() - HEADER_LEN) as u64 {
        return Err(Error::StateLength {
            len: bytes.len(),
            header_says: len + HEADER_LEN as u64,
        });
    }
    let payload = &bytes[HEADER_LEN..];
    if fnv1a64(payload) != u64_at(32) {
        return Err(Error::StateChecksum);
    }
    let s: FmuState<M::Snapshot> = postcard::from_bytes(payload).map_err(Error::StateDecode)?;
    M::check_snapshot(&s.model).map_err(Error::model)?;
    Ok(s)
}
