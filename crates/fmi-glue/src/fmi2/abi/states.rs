//! FMU states: get, set, free, serialize, deserialize.

use super::*;

// -------------------------------------------------------------------------------------------
// FMU state.

/// `fmi2GetFMUstate`: a new state in `*FMUstate`, or the state already there (one of this
/// instance's) overwritten.
///
/// # Safety
/// `c` comes from `fmi2Instantiate`; `FMUstate` is null or points to a writable
/// `fmi2FMUstate`.
pub unsafe fn fmi2GetFMUstate<M: FmuModel>(
    c: Fmi2Component,
    FMUstate: *mut Fmi2FmuState,
) -> Fmi2Status {
    with_instance::<M>(
        c,
        Func::GetFmuState,
        || format!("FMUstate={FMUstate:p}"),
        |inst| {
            if FMUstate.is_null() {
                return Err(Error::NullArgument {
                    argument: "FMUstate",
                });
            }
            let state = inst.capture_state();
            // SAFETY: non-null, and the host passes a writable slot.
            unsafe { put_state(inst, FMUstate, state) }?;
            Ok(Status::Ok)
        },
    )
}

/// `fmi2SetFMUstate`: continue from a state of this instance.
///
/// # Safety
/// `c` comes from `fmi2Instantiate`.
pub unsafe fn fmi2SetFMUstate<M: FmuModel>(c: Fmi2Component, FMUstate: Fmi2FmuState) -> Fmi2Status {
    with_instance::<M>(
        c,
        Func::SetFmuState,
        || format!("FMUstate={FMUstate:p}"),
        |inst| {
            let state = own_state(inst, FMUstate)?.state.clone();
            inst.restore_state(&state)
        },
    )
}

/// `fmi2FreeFMUstate`: frees `*FMUstate` and sets it to null; null is ignored.
///
/// # Safety
/// `c` comes from `fmi2Instantiate`; `FMUstate` is null or points to an `fmi2FMUstate`.
pub unsafe fn fmi2FreeFMUstate<M: FmuModel>(
    c: Fmi2Component,
    FMUstate: *mut Fmi2FmuState,
) -> Fmi2Status {
    with_instance::<M>(
        c,
        Func::FreeFmuState,
        || format!("FMUstate={FMUstate:p}"),
        |inst| {
            if FMUstate.is_null() {
                return Ok(Status::Ok);
            }
            // SAFETY: non-null, and the host passes a valid slot.
            let s = unsafe { *FMUstate };
            if s.is_null() {
                return Ok(Status::Ok);
            }
            own_state(inst, s)?;
            inst.states.remove(&(s as usize));
            // SAFETY: `s` was registered, so it is a live box of ours; it is unregistered now and
            // the slot is cleared, so it cannot be freed twice through this instance.
            drop(unsafe { Box::from_raw(s as *mut StateBox<M::Snapshot>) });
            // SAFETY: as above.
            unsafe { *FMUstate = std::ptr::null_mut() };
            Ok(Status::Ok)
        },
    )
}

/// `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// `c` comes from `fmi2Instantiate`; `size` is null or writable.
pub unsafe fn fmi2SerializedFMUstateSize<M: FmuModel>(
    c: Fmi2Component,
    FMUstate: Fmi2FmuState,
    size: *mut usize,
) -> Fmi2Status {
    with_instance::<M>(
        c,
        Func::SerializedFmuStateSize,
        || format!("FMUstate={FMUstate:p}"),
        |inst| {
            let b = own_state(inst, FMUstate)?;
            if size.is_null() {
                return Err(Error::NullArgument { argument: "size" });
            }
            let n = serialize_state::<M>(&b.state).len();
            // SAFETY: non-null, and the host passes a writable size_t.
            unsafe { *size = n };
            Ok(Status::Ok)
        },
    )
}

/// `fmi2SerializeFMUstate`: `size` must be what `fmi2SerializedFMUstateSize` returned.
///
/// # Safety
/// `c` comes from `fmi2Instantiate`; `serializedState` holds `size` writable bytes.
pub unsafe fn fmi2SerializeFMUstate<M: FmuModel>(
    c: Fmi2Component,
    FMUstate: Fmi2FmuState,
    serializedState: *mut Fmi2Byte,
    size: usize,
) -> Fmi2Status {
    with_instance::<M>(
        c,
        Func::SerializeFmuState,
        || format!("FMUstate={FMUstate:p}, size={size}"),
        |inst| {
            let b = own_state(inst, FMUstate)?;
            let bytes = serialize_state::<M>(&b.state);
            if size != bytes.len() {
                return Err(Error::StateSizeMismatch {
                    given: size,
                    actual: bytes.len(),
                });
            }
            // SAFETY: the host passes `size` writable bytes.
            let out = unsafe { slice_mut(serializedState.cast::<u8>(), size, "serializedState") }?;
            out.copy_from_slice(&bytes);
            Ok(Status::Ok)
        },
    )
}

/// `fmi2DeSerializeFMUstate`: a state of this instance from bytes written by any instance of
/// this FMU (header and checksum are checked).
///
/// # Safety
/// `c` comes from `fmi2Instantiate`; `serializedState` holds `size` bytes; `FMUstate` points
/// to a writable `fmi2FMUstate`.
pub unsafe fn fmi2DeSerializeFMUstate<M: FmuModel>(
    c: Fmi2Component,
    serializedState: *const Fmi2Byte,
    size: usize,
    FMUstate: *mut Fmi2FmuState,
) -> Fmi2Status {
    with_instance::<M>(
        c,
        Func::DeSerializeFmuState,
        || format!("size={size}, FMUstate={FMUstate:p}"),
        |inst| {
            if FMUstate.is_null() {
                return Err(Error::NullArgument {
                    argument: "FMUstate",
                });
            }
            // SAFETY: the host passes `size` readable bytes.
            let bytes = unsafe { slice(serializedState.cast::<u8>(), size, "serializedState") }?;
            let state = deserialize_state::<M>(bytes)?;
            // SAFETY: non-null, and the host passes a writable slot.
            unsafe { put_state(inst, FMUstate, state) }?;
            Ok(Status::Ok)
        },
    )
}
