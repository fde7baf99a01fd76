//! FMU states (fmi2GetFMUstate & co.) and their serialized form.
//!
//! An FMU state is a [`Snapshot`]: a clone of the model plus the layer's own state
//! ([`LayerState`]: state-machine state, time, ...). Restoring it is exact by construction.
//!
//! # Serialized format (version 2)
//! ```text
//! offset  size  content
//! 0       8     magic "FMI2FMUS"
//! 8       2     format version, u16 little endian (= 2)
//! 10      2     GUID length n, u16 little endian
//! 12      n     GUID of the model (UTF-8)
//! 12+n    8     payload length p, u64 little endian
//! 20+n    p     postcard encoding of (LayerState, model)
//! ```
//! Deserialization checks the magic, the version, that the GUID is this model's, that the
//! buffer holds the whole payload and that the payload decodes exactly; each failure has its
//! own message ("another model's state", "truncated", ...). Bytes after the payload are
//! ignored (a master may hand a larger buffer).

use std::any::TypeId;

use serde::{de::DeserializeOwned, Deserialize, Serialize};

use crate::state::State;

/// Magic bytes at the start of a serialized FMU state.
pub const MAGIC: [u8; 8] = *b"FMI2FMUS";
/// Current format version of serialized FMU states.
pub const FORMAT_VERSION: u16 = 2;

/// The layer's part of an instance's state, saved with the model.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LayerState {
    /// State-machine state.
    pub state: State,
    /// Current time (CS: communication point, ME: fmi2SetTime).
    pub time: f64,
    /// startTime from fmi2SetupExperiment.
    pub start_time: f64,
    /// stopTime from fmi2SetupExperiment, when defined.
    pub stop_time: Option<f64>,
    /// CS: fmi2LastSuccessfulTime.
    pub last_successful_time: f64,
    /// True for a Co-Simulation instance (a state cannot move between interfaces).
    pub co_simulation: bool,
}

impl LayerState {
    /// The state right after instantiation / reset.
    pub fn initial(co_simulation: bool) -> Self {
        LayerState {
            state: State::Instantiated,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            last_successful_time: 0.0,
            co_simulation,
        }
    }
}

impl LayerState {
    /// What is wrong with a restored layer state, if anything: every time must be finite.
    pub fn problem(&self) -> Option<String> {
        let times = [
            self.time,
            self.start_time,
            self.last_successful_time,
            self.stop_time.unwrap_or(0.0),
        ];
        if times.iter().any(|t| !t.is_finite()) {
            Some(format!(
                "its times are not all finite (time {}, start {}, stop {:?}, last successful {})",
                self.time, self.start_time, self.stop_time, self.last_successful_time
            ))
        } else {
            None
        }
    }
}

const SNAPSHOT_MAGIC: u64 = 0x464d_4932_534e_4150; // "FMI2SNAP"

/// What an `fmi2FMUstate` points to.
#[repr(C)]
pub struct Snapshot<M> {
    magic: u64,
    type_id: TypeId,
    /// The GUID of the declaration of the instance that saved it (a model may be declared
    /// for several configurations, [`crate::Model::configuration`]).
    pub guid: String,
    /// The layer's state.
    pub layer: LayerState,
    /// The model.
    pub model: M,
}

impl<M: 'static> Snapshot<M> {
    /// A snapshot of `layer` and `model`, saved by an instance declared with `guid`.
    pub fn new(guid: String, layer: LayerState, model: M) -> Self {
        Snapshot {
            magic: SNAPSHOT_MAGIC,
            type_id: TypeId::of::<M>(),
            guid,
            layer,
            model,
        }
    }

    /// Does `ptr` look like a live `Snapshot<M>` (magic and model type)? A defence against a
    /// master passing another FMU's state; it cannot detect every invalid pointer.
    ///
    /// # Safety
    /// `ptr` must be null or point to at least `size_of::<u64>() + size_of::<TypeId>()`
    /// readable bytes.
    pub unsafe fn is_valid_ptr(ptr: *const Self) -> bool {
        // SAFETY: the caller's contract; `Snapshot` is repr(C) and leads with the header.
        unsafe { crate::instance::has_header(ptr, SNAPSHOT_MAGIC, TypeId::of::<M>()) }
    }
}

impl<M> Drop for Snapshot<M> {
    fn drop(&mut self) {
        self.magic = 0;
    }
}

/// Why an FMU state cannot be serialized or deserialized.
#[derive(Debug, thiserror::Error)]
pub enum StateError {
    /// The model cannot be serialized.
    #[error("the FMU state cannot be serialized: {0}")]
    Serialize(postcard::Error),
    /// A GUID longer than 65535 bytes.
    #[error("the GUID is too long")]
    GuidTooLong,
    /// The bytes end inside the header or the GUID.
    #[error("the serialized FMU state is truncated: {total} bytes end inside the {what}")]
    Truncated {
        /// The number of bytes.
        total: usize,
        /// `header` or `GUID`.
        what: &'static str,
    },
    /// Not this format.
    #[error("the bytes are not a serialized fmi2-export FMU state (wrong magic)")]
    WrongMagic,
    /// Another version of the format.
    #[error(
        "serialized FMU state format version {0} is not supported (expected {FORMAT_VERSION})"
    )]
    Version(u16),
    /// A state saved by a model with another GUID.
    #[error(
        "the serialized FMU state belongs to another model (GUID {saved}, this model's is {guid})"
    )]
    OtherModel {
        /// The GUID in the bytes.
        saved: String,
        /// This model's.
        guid: String,
    },
    /// Fewer payload bytes than the header says.
    #[error("the serialized FMU state is truncated: the payload has {have} of {need} bytes")]
    PayloadTruncated {
        /// The payload bytes there are.
        have: usize,
        /// The payload bytes the header says.
        need: usize,
    },
    /// A payload that is not a state of this model.
    #[error("the serialized FMU state cannot be decoded: {0}")]
    Decode(postcard::Error),
    /// Bytes after the model in the payload.
    #[error("the serialized FMU state cannot be decoded: {0} unexpected bytes after the model")]
    Trailing(usize),
}

/// Serialize `layer` and `model` with the header for the model with `guid`.
pub fn serialize<M: Serialize>(
    guid: &str,
    layer: &LayerState,
    model: &M,
) -> Result<Vec<u8>, StateError> {
    let payload = postcard::to_stdvec(&(layer, model)).map_err(StateError::Serialize)?;
    let guid_len = u16::try_from(guid.len()).map_err(|_| StateError::GuidTooLong)?;
    let mut out = Vec::with_capacity(20 + guid.len() + payload.len());
    out.extend_from_slice(&MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&guid_len.to_le_bytes());
    out.extend_from_slice(guid.as_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&payload);
    Ok(out)
}

fn take<'a>(
    bytes: &mut &'a [u8],
    n: usize,
    what: &'static str,
    total: usize,
) -> Result<&'a [u8], StateError> {
    if bytes.len() < n {
        return Err(StateError::Truncated { total, what });
    }
    let (head, rest) = bytes.split_at(n);
    *bytes = rest;
    Ok(head)
}

/// Check the header written by [`serialize`] for the model with `guid` and decode the
/// payload.
pub fn deserialize<M: DeserializeOwned>(
    guid: &str,
    bytes: &[u8],
) -> Result<(LayerState, M), StateError> {
    let total = bytes.len();
    let mut rest = bytes;
    let magic = take(&mut rest, 8, "header", total)?;
    if magic != MAGIC {
        return Err(StateError::WrongMagic);
    }
    let ver = take(&mut rest, 2, "header", total)?;
    let version = u16::from_le_bytes([ver[0], ver[1]]);
    if version != FORMAT_VERSION {
        return Err(StateError::Version(version));
    }
    let len = take(&mut rest, 2, "header", total)?;
    let guid_len = usize::from(u16::from_le_bytes([len[0], len[1]]));
    let saved_guid = take(&mut rest, guid_len, "GUID", total)?;
    if saved_guid != guid.as_bytes() {
        return Err(StateError::OtherModel {
            saved: String::from_utf8_lossy(saved_guid).into_owned(),
            guid: guid.to_owned(),
        });
    }
    let plen = take(&mut rest, 8, "header", total)?;
    let mut b = [0u8; 8];
    b.copy_from_slice(plen);
    let payload_len = usize::try_from(u64::from_le_bytes(b)).unwrap_or(usize::MAX);
    if rest.len() < payload_len {
        return Err(StateError::PayloadTruncated {
            have: rest.len(),
            need: payload_len,
        });
    }
    let payload = &rest[..payload_len];
    let (value, trailing): ((LayerState, M), &[u8]) =
        postcard::take_from_bytes(payload).map_err(StateError::Decode)?;
    if !trailing.is_empty() {
        return Err(StateError::Trailing(trailing.len()));
    }
    Ok(value)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
    struct M {
        x: f64,
        v: Vec<f64>,
        s: String,
    }

    fn sample() -> (LayerState, M) {
        let mut l = LayerState::initial(true);
        l.state = State::StepComplete;
        l.time = 0.1 + 0.2;
        (
            l,
            M {
                x: -0.0,
                v: vec![f64::MIN_POSITIVE, 1e300, std::f64::consts::PI],
                s: "ä#%".into(),
            },
        )
    }

    #[test]
    fn round_trip_is_bit_identical() {
        let (l, m) = sample();
        let bytes = serialize("{guid}", &l, &m).unwrap();
        assert_eq!(&bytes[..8], b"FMI2FMUS");
        let (l2, m2): (LayerState, M) = deserialize("{guid}", &bytes).unwrap();
        assert_eq!(l2.time.to_bits(), l.time.to_bits());
        assert_eq!(m2.x.to_bits(), m.x.to_bits());
        assert_eq!(m2, m);
        assert_eq!(l2, l);
        // a larger buffer (trailing zeros) is accepted
        let mut bigger = bytes.clone();
        bigger.extend_from_slice(&[0; 16]);
        assert!(deserialize::<M>("{guid}", &bigger).is_ok());
    }

    #[test]
    fn wrong_model_truncation_and_garbage_are_reported() {
        let (l, m) = sample();
        let bytes = serialize("{guid}", &l, &m).unwrap();
        let e = deserialize::<M>("{other}", &bytes).unwrap_err().to_string();
        assert!(e.contains("another model") && e.contains("{guid}"), "{e}");
        for cut in [0, 5, 9, 11, 15, 25, bytes.len() - 1] {
            let e = deserialize::<M>("{guid}", &bytes[..cut])
                .unwrap_err()
                .to_string();
            assert!(e.contains("truncated"), "cut {cut}: {e}");
        }
        let mut bad = bytes.clone();
        bad[0] = b'X';
        assert!(deserialize::<M>("{guid}", &bad)
            .unwrap_err()
            .to_string()
            .contains("wrong magic"));
        let mut bad = bytes.clone();
        bad[8] = 9;
        assert!(deserialize::<M>("{guid}", &bad)
            .unwrap_err()
            .to_string()
            .contains("version 9"));
        // a payload of another type does not decode
        let other = serialize("{guid}", &l, &42u8).unwrap();
        assert!(deserialize::<M>("{guid}", &other)
            .unwrap_err()
            .to_string()
            .contains("cannot be decoded"));
    }

    #[test]
    fn snapshot_pointer_check() {
        let (l, m) = sample();
        let b = Box::new(Snapshot::new("{g}".into(), l, m));
        let p: *const Snapshot<M> = &*b;
        // SAFETY: p points to a live Snapshot
        assert!(unsafe { Snapshot::<M>::is_valid_ptr(p) });
        // a snapshot of another model type is rejected
        let other = Box::new(Snapshot::new("{g}".into(), l, 1u32));
        let q = (&*other as *const Snapshot<u32>).cast::<Snapshot<M>>();
        // SAFETY: q points to a live Snapshot<u32> whose header is readable
        assert!(!unsafe { Snapshot::<M>::is_valid_ptr(q) });
        // SAFETY: null is allowed
        assert!(!unsafe { Snapshot::<M>::is_valid_ptr(std::ptr::null()) });
    }
}
