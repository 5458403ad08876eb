//! `fmi3Get*` and `fmi3Set*` of every type. The variables of this glue are `Float64`,
//! `Int32`, `Boolean` and enumerations (accessed as `Int64`, FMI 3.0 §2.4.7.6); the other
//! types have no variables: no value reference is fine, any value reference is an error that
//! names it. Every variable is a scalar, so `nValues` must equal `nValueReferences`.

use super::*;

/// The arguments of a get or set, for the call log.
fn values_text(vr: *const Fmi3ValueReference, nvr: usize, n_values: usize) -> String {
    format!("{}, nValues={n_values}", vrs_text(vr, nvr))
}

macro_rules! getter {
    ($(#[$doc:meta])* $name:ident, $func:expr, $family:expr, $t:ty, $raw:ty, $conv:expr) => {
        $(#[$doc])*
        ///
        /// # Safety
        /// `c` comes from `fmi3Instantiate*`; `valueReferences` holds `nValueReferences`
        /// elements and `values` `nValues` writable ones (each may be null when its length is
        /// 0).
        pub unsafe fn $name<M: FmuModel>(
            c: Fmi3Instance,
            valueReferences: *const Fmi3ValueReference,
            nValueReferences: usize,
            values: *mut $t,
            nValues: usize,
        ) -> Fmi3Status {
            with_instance::<M>(
                c,
                $func,
                || values_text(valueReferences, nValueReferences, nValues),
                |inst| {
                    check_counts(nValueReferences, nValues)?;
                    // SAFETY: the caller passes nValueReferences value references.
                    let vrs = unsafe { slice(valueReferences, nValueReferences, "valueReferences[]") }?;
                    // SAFETY: the caller passes nValues writable values; `$raw` has the size
                    // and alignment of `$t`.
                    let out = unsafe { slice_mut(values.cast::<$raw>(), nValues, "values[]") }?;
                    let conv = $conv;
                    inst.get_values($family, vrs, |i, x| out[i] = conv(x))
                },
            )
        }
    };
}

getter!(
    /// `fmi3GetFloat64`.
    fmi3GetFloat64, Func::GetFloat64, Family::Real, Fmi3Float64, f64, |x: f64| x
);
getter!(
    /// `fmi3GetInt32` (Int32 variables).
    fmi3GetInt32, Func::GetInt32, Family::Int32, Fmi3Int32, i32, |x: f64| x as Fmi3Int32
);
getter!(
    /// `fmi3GetInt64` (Enumeration variables).
    fmi3GetInt64, Func::GetInt64, Family::Int64, Fmi3Int64, i64, |x: f64| x as Fmi3Int64
);
getter!(
    /// `fmi3GetBoolean` (written as the bytes 0 and 1 of C99 `bool`).
    fmi3GetBoolean, Func::GetBoolean, Family::Boolean, Fmi3Boolean, u8,
    |x: f64| u8::from(x != 0.0)
);

macro_rules! setter {
    ($(#[$doc:meta])* $name:ident, $func:expr, $family:expr, $t:ty) => {
        $(#[$doc])*
        ///
        /// # Safety
        /// `c` comes from `fmi3Instantiate*`; `valueReferences` holds `nValueReferences`
        /// elements and `values` `nValues` (each may be null when its length is 0).
        pub unsafe fn $name<M: FmuModel>(
            c: Fmi3Instance,
            valueReferences: *const Fmi3ValueReference,
            nValueReferences: usize,
            values: *const $t,
            nValues: usize,
        ) -> Fmi3Status {
            with_instance::<M>(
                c,
                $func,
                || values_text(valueReferences, nValueReferences, nValues),
                |inst| {
                    check_counts(nValueReferences, nValues)?;
                    // SAFETY: the caller passes nValueReferences value references.
                    let vrs = unsafe { slice(valueReferences, nValueReferences, "valueReferences[]") }?;
                    // SAFETY: the caller passes nValues values.
                    let vals = unsafe { slice(values, nValues, "values[]") }?;
                    inst.set_values($family, vrs, vals)
                },
            )
        }
    };
}

setter!(
    /// `fmi3SetFloat64` (parameters, inputs). Atomic: on error nothing changes.
    fmi3SetFloat64, Func::SetFloat64, Family::Real, Fmi3Float64
);
setter!(
    /// `fmi3SetInt32` (Int32 parameters and inputs).
    fmi3SetInt32, Func::SetInt32, Family::Int32, Fmi3Int32
);
setter!(
    /// `fmi3SetInt64` (Enumeration parameters and inputs).
    fmi3SetInt64, Func::SetInt64, Family::Int64, Fmi3Int64
);

/// `fmi3SetBoolean`: the values are read as bytes, any non-zero byte is true.
///
/// # Safety
/// `c` comes from `fmi3Instantiate*`; `valueReferences` holds `nValueReferences` elements and
/// `values` `nValues` (each may be null when its length is 0).
pub unsafe fn fmi3SetBoolean<M: FmuModel>(
    c: Fmi3Instance,
    valueReferences: *const Fmi3ValueReference,
    nValueReferences: usize,
    values: *const Fmi3Boolean,
    nValues: usize,
) -> Fmi3Status {
    with_instance::<M>(
        c,
        Func::SetBoolean,
        || values_text(valueReferences, nValueReferences, nValues),
        |inst| {
            check_counts(nValueReferences, nValues)?;
            // SAFETY: the caller passes nValueReferences value references.
            let vrs = unsafe { slice(valueReferences, nValueReferences, "valueReferences[]") }?;
            // SAFETY: the caller passes nValues one-byte values (read as bytes: no invalid
            // `bool` is ever formed).
            let bytes = unsafe { slice(values.cast::<u8>(), nValues, "values[]") }?;
            let vals: Vec<bool> = bytes.iter().map(|b| *b != 0).collect();
            inst.set_values(Family::Boolean, vrs, &vals)
        },
    )
}

/// A get or set of a type without variables (see the module's description); `n_values` is
/// `None` for the clocks (their functions have no `nValues`).
///
/// # Safety
/// `c` comes from `fmi3Instantiate*`; `valueReferences` holds `nValueReferences` elements (or
/// is null when it is 0).
unsafe fn without_variables<M: FmuModel>(
    c: Fmi3Instance,
    func: Func,
    type_name: &'static str,
    valueReferences: *const Fmi3ValueReference,
    nValueReferences: usize,
    n_values: Option<usize>,
) -> Fmi3Status {
    with_instance::<M>(
        c,
        func,
        || match n_values {
            Some(n) => values_text(valueReferences, nValueReferences, n),
            None => vrs_text(valueReferences, nValueReferences),
        },
        |_| {
            if let Some(n) = n_values {
                check_counts(nValueReferences, n)?;
            }
            // SAFETY: the caller passes nValueReferences value references.
            let vrs = unsafe { slice(valueReferences, nValueReferences, "valueReferences[]") }?;
            no_variables(vrs, type_name)
        },
    )
}

macro_rules! no_variables_of {
    ($(#[$doc:meta])* $name:ident, $func:expr, $type_name:literal, $values:ty) => {
        $(#[$doc])*
        #[doc = concat!("The FMU has no ", $type_name, " variables: no value reference is \
            `fmi3OK`, any value reference an error naming the first.")]
        ///
        /// # Safety
        /// `c` comes from `fmi3Instantiate*`; `valueReferences` holds `nValueReferences`
        /// elements (or is null when it is 0). `values` is not used.
        pub unsafe fn $name<M: FmuModel>(
            c: Fmi3Instance,
            valueReferences: *const Fmi3ValueReference,
            nValueReferences: usize,
            values: $values,
            nValues: usize,
        ) -> Fmi3Status {
            let _ = values;
            // SAFETY: the caller's contract.
            unsafe {
                without_variables::<M>(
                    c, $func, $type_name, valueReferences, nValueReferences, Some(nValues),
                )
            }
        }
    };
}

no_variables_of!(
    /// `fmi3GetFloat32`.
    fmi3GetFloat32, Func::GetFloat32, "Float32", *mut Fmi3Float32
);
no_variables_of!(
    /// `fmi3GetInt8`.
    fmi3GetInt8, Func::GetInt8, "Int8", *mut Fmi3Int8
);
no_variables_of!(
    /// `fmi3GetUInt8`.
    fmi3GetUInt8, Func::GetUInt8, "UInt8", *mut Fmi3UInt8
);
no_variables_of!(
    /// `fmi3GetInt16`.
    fmi3GetInt16, Func::GetInt16, "Int16", *mut Fmi3Int16
);
no_variables_of!(
    /// `fmi3GetUInt16`.
    fmi3GetUInt16, Func::GetUInt16, "UInt16", *mut Fmi3UInt16
);
no_variables_of!(
    /// `fmi3GetUInt32`.
    fmi3GetUInt32, Func::GetUInt32, "UInt32", *mut Fmi3UInt32
);
no_variables_of!(
    /// `fmi3GetUInt64`.
    fmi3GetUInt64, Func::GetUInt64, "UInt64", *mut Fmi3UInt64
);
no_variables_of!(
    /// `fmi3GetString`.
    fmi3GetString, Func::GetString, "String", *mut Fmi3String
);
no_variables_of!(
    /// `fmi3SetFloat32`.
    fmi3SetFloat32, Func::SetFloat32, "Float32", *const Fmi3Float32
);
no_variables_of!(
    /// `fmi3SetInt8`.
    fmi3SetInt8, Func::SetInt8, "Int8", *const Fmi3Int8
);
no_variables_of!(
    /// `fmi3SetUInt8`.
    fmi3SetUInt8, Func::SetUInt8, "UInt8", *const Fmi3UInt8
);
no_variables_of!(
    /// `fmi3SetInt16`.
    fmi3SetInt16, Func::SetInt16, "Int16", *const Fmi3Int16
);
no_variables_of!(
    /// `fmi3SetUInt16`.
    fmi3SetUInt16, Func::SetUInt16, "UInt16", *const Fmi3UInt16
);
no_variables_of!(
    /// `fmi3SetUInt32`.
    fmi3SetUInt32, Func::SetUInt32, "UInt32", *const Fmi3UInt32
);
no_variables_of!(
    /// `fmi3SetUInt64`.
    fmi3SetUInt64, Func::SetUInt64, "UInt64", *const Fmi3UInt64
);
no_variables_of!(
    /// `fmi3SetString`.
    fmi3SetString, Func::SetString, "String", *const Fmi3String
);

/// `fmi3GetBinary`: the FMU has no Binary variables (see `fmi3GetFloat32`).
///
/// # Safety
/// `c` comes from `fmi3Instantiate*`; `valueReferences` holds `nValueReferences` elements (or
/// is null when it is 0). `valueSizes` and `values` are not used.
pub unsafe fn fmi3GetBinary<M: FmuModel>(
    c: Fmi3Instance,
    valueReferences: *const Fmi3ValueReference,
    nValueReferences: usize,
    valueSizes: *mut usize,
    values: *mut Fmi3Binary,
    nValues: usize,
) -> Fmi3Status {
    let _ = (valueSizes, values);
    let n = Some(nValues);
    // SAFETY: the caller's contract.
    unsafe {
        without_variables::<M>(
            c,
            Func::GetBinary,
            "Binary",
            valueReferences,
            nValueReferences,
            n,
        )
    }
}

/// `fmi3SetBinary`: the FMU has no Binary variables (see `fmi3GetFloat32`).
///
/// # Safety
/// `c` comes from `fmi3Instantiate*`; `valueReferences` holds `nValueReferences` elements (or
/// is null when it is 0). `valueSizes` and `values` are not used.
pub unsafe fn fmi3SetBinary<M: FmuModel>(
    c: Fmi3Instance,
    valueReferences: *const Fmi3ValueReference,
    nValueReferences: usize,
    valueSizes: *const usize,
    values: *const Fmi3Binary,
    nValues: usize,
) -> Fmi3Status {
    let _ = (valueSizes, values);
    let n = Some(nValues);
    // SAFETY: the caller's contract.
    unsafe {
        without_variables::<M>(
            c,
            Func::SetBinary,
            "Binary",
            valueReferences,
            nValueReferences,
            n,
        )
    }
}

/// `fmi3GetClock`: the FMU has no Clock variables (see `fmi3GetFloat32`; Event Mode only).
///
/// # Safety
/// `c` comes from `fmi3Instantiate*`; `valueReferences` holds `nValueReferences` elements (or
/// is null when it is 0). `values` is not used.
pub unsafe fn fmi3GetClock<M: FmuModel>(
    c: Fmi3Instance,
    valueReferences: *const Fmi3ValueReference,
    nValueReferences: usize,
    values: *mut Fmi3Clock,
) -> Fmi3Status {
    let _ = values;
    // SAFETY: the caller's contract.
    unsafe {
        without_variables::<M>(
            c,
            Func::GetClock,
            "Clock",
            valueReferences,
            nValueReferences,
            None,
        )
    }
}

/// `fmi3SetClock`: the FMU has no Clock variables (see `fmi3GetFloat32`; Event Mode only).
///
/// # Safety
/// `c` comes from `fmi3Instantiate*`; `valueReferences` holds `nValueReferences` elements (or
/// is null when it is 0). `values` is not used.
pub unsafe fn fmi3SetClock<M: FmuModel>(
    c: Fmi3Instance,
    valueReferences: *const Fmi3ValueReference,
    nValueReferences: usize,
    values: *const Fmi3Clock,
) -> Fmi3Status {
    let _ = values;
    // SAFETY: the caller's contract.
    unsafe {
        without_variables::<M>(
            c,
            Func::SetClock,
            "Clock",
            valueReferences,
            nValueReferences,
            None,
        )
    }
}
