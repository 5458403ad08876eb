//! FMU states: get, set, free, serialize, deserialize (the bodies are FMI 2.0's: a state
//! serialized by either version's FMU of the same model reads back in the other).

use super::*;

/// `fmi3GetFMUState`: a new state in `*FMUState`, or the state already there (one of this
/// instance's) overwritten.
///
/// # Safety
/// `c` comes from `fmi3Instantiate*`; `FMUState` is null or points to a writable
/// `fmi3FMUState`.
pub unsafe fn fmi3GetFMUState<M: FmuModel>(
    c: Fmi3Instance,
    FMUState: *mut Fmi3FmuState,
) -> Fmi3Status {
    with_instance::<M>(
        c,
        Func::GetFmuState,
        || format!("FMUState={FMUState:p}"),
        // SAFETY: the host passes null or a writable slot.
        |inst| unsafe { abi_common::get_state(inst, FMUState) },
    )
}

/// `fmi3SetFMUState`: continue from a state of this instance.
///
/// # Safety
/// `c` comes from `fmi3Instantiate*`.
pub unsafe fn fmi3SetFMUState<M: FmuModel>(c: Fmi3Instance, FMUState: Fmi3FmuState) -> Fmi3Status {
    with_instance::<M>(
        c,
        Func::SetFmuState,
        || format!("FMUState={FMUState:p}"),
        |inst| abi_common::set_state(inst, FMUState),
    )
}

/// `fmi3FreeFMUState`: frees `*FMUState` and sets it to null; null is ignored.
///
/// # Safety
/// `c` comes from `fmi3Instantiate*`; `FMUState` is null or points to an `fmi3FMUState`.
pub unsafe fn fmi3FreeFMUState<M: FmuModel>(
    c: Fmi3Instance,
    FMUState: *mut Fmi3FmuState,
) -> Fmi3Status {
    with_instance::<M>(
        c,
        Func::FreeFmuState,
        || format!("FMUState={FMUState:p}"),
        // SAFETY: the host passes null or a valid slot.
        |inst| unsafe { abi_common::free_state(inst, FMUState) },
    )
}

/// `fmi3SerializedFMUStateSize` (bytes).
///
/// # Safety
/// `c` comes from `fmi3Instantiate*`; `size` is null or writable.
pub unsafe fn fmi3SerializedFMUStateSize<M: FmuModel>(
    c: Fmi3Instance,
    FMUState: Fmi3FmuState,
    size: *mut usize,
) -> Fmi3Status {
    with_instance::<M>(
        c,
        Func::SerializedFmuStateSize,
        || format!("FMUState={FMUState:p}"),
        // SAFETY: the host passes null or a writable size_t.
        |inst| unsafe { abi_common::state_size(inst, FMUState, size) },
    )
}

/// `fmi3SerializeFMUState`: `size` must be what `fmi3SerializedFMUStateSize` returned.
///
/// # Safety
/// `c` comes from `fmi3Instantiate*`; `serializedState` holds `size` writable bytes.
pub unsafe fn fmi3SerializeFMUState<M: FmuModel>(
    c: Fmi3Instance,
    FMUState: Fmi3FmuState,
    serializedState: *mut Fmi3Byte,
    size: usize,
) -> Fmi3Status {
    with_instance::<M>(
        c,
        Func::SerializeFmuState,
        || format!("FMUState={FMUState:p}, size={size}"),
        // SAFETY: the host passes `size` writable bytes.
        |inst| unsafe { abi_common::serialize(inst, FMUState, serializedState, size) },
    )
}

/// `fmi3DeserializeFMUState`: a state of this instance from bytes written by any instance of
/// this FMU (header and checksum are checked).
///
/// # Safety
/// `c` comes from `fmi3Instantiate*`; `serializedState` holds `size` bytes; `FMUState` is null
/// or points to a writable `fmi3FMUState`.
pub unsafe fn fmi3DeserializeFMUState<M: FmuModel>(
    c: Fmi3Instance,
    serializedState: *const Fmi3Byte,
    size: usize,
    FMUState: *mut Fmi3FmuState,
) -> Fmi3Status {
    with_instance::<M>(
        c,
        Func::DeserializeFmuState,
        || format!("size={size}, FMUState={FMUState:p}"),
        // SAFETY: the host passes `size` readable bytes and null or a writable slot.
        |inst| unsafe { abi_common::deserialize(inst, serializedState, size, FMUState) },
    )
}
