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
        // SAFETY: the host passes null or a writable slot.
        |inst| unsafe { abi_common::get_state(inst, FMUstate) },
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
        |inst| abi_common::set_state(inst, FMUstate),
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
        // SAFETY: the host passes null or a valid slot.
        |inst| unsafe { abi_common::free_state(inst, FMUstate) },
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
        // SAFETY: the host passes null or a writable size_t.
        |inst| unsafe { abi_common::state_size(inst, FMUstate, size) },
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
        // SAFETY: the host passes `size` writable bytes.
        |inst| unsafe { abi_common::serialize(inst, FMUstate, serializedState.cast(), size) },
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
        // SAFETY: the host passes `size` readable bytes and null or a writable slot.
        |inst| unsafe { abi_common::deserialize(inst, serializedState.cast(), size, FMUstate) },
    )
}
