//! `fmi2Get*` and `fmi2Set*`.

use super::*;

// -------------------------------------------------------------------------------------------
// Getting and setting variable values.

macro_rules! getter {
    ($(#[$doc:meta])* $name:ident, $func:expr, $family:expr, $t:ty, $conv:expr) => {
        $(#[$doc])*
        ///
        /// # Safety
        /// `c` comes from `fmi2Instantiate`; `vr` and `value` hold `nvr` elements (or are null
        /// when `nvr` is 0).
        pub unsafe fn $name<M: FmuModel>(
            c: Fmi2Component,
            vr: *const Fmi2ValueReference,
            nvr: usize,
            value: *mut $t,
        ) -> Fmi2Status {
            with_instance::<M>(c, $func, || vrs_text(vr, nvr), |inst| {
                // SAFETY: the caller passes nvr value references and nvr writable values.
                let vrs = unsafe { slice(vr, nvr, "vr[]") }?;
                // SAFETY: as above.
                let out = unsafe { slice_mut(value, nvr, "value[]") }?;
                let conv = $conv;
                inst.get_values($family, vrs, |i, x| out[i] = conv(x))
            })
        }
    };
}

getter!(
    /// `fmi2GetReal`.
    fmi2GetReal, Func::GetReal, Family::Real, Fmi2Real, |x: f64| x
);
getter!(
    /// `fmi2GetInteger` (Integer and Enumeration variables).
    fmi2GetInteger, Func::GetInteger, Family::Integer, Fmi2Integer, |x: f64| x as Fmi2Integer
);
getter!(
    /// `fmi2GetBoolean`.
    fmi2GetBoolean, Func::GetBoolean, Family::Boolean, Fmi2Boolean,
    |x: f64| Fmi2Boolean::from(x != 0.0)
);

macro_rules! setter {
    ($(#[$doc:meta])* $name:ident, $func:expr, $family:expr, $t:ty) => {
        $(#[$doc])*
        ///
        /// # Safety
        /// `c` comes from `fmi2Instantiate`; `vr` and `value` hold `nvr` elements (or are null
        /// when `nvr` is 0).
        pub unsafe fn $name<M: FmuModel>(
            c: Fmi2Component,
            vr: *const Fmi2ValueReference,
            nvr: usize,
            value: *const $t,
        ) -> Fmi2Status {
            with_instance::<M>(c, $func, || vrs_text(vr, nvr), |inst| {
                // SAFETY: the caller passes nvr value references and nvr values.
                let vrs = unsafe { slice(vr, nvr, "vr[]") }?;
                // SAFETY: as above.
                let vals = unsafe { slice(value, nvr, "value[]") }?;
                inst.set_values($family, vrs, vals)
            })
        }
    };
}

setter!(
    /// `fmi2SetReal` (parameters, inputs). Atomic: on error nothing changes.
    fmi2SetReal, Func::SetReal, Family::Real, Fmi2Real
);
setter!(
    /// `fmi2SetInteger` (Integer and Enumeration parameters).
    fmi2SetInteger, Func::SetInteger, Family::Integer, Fmi2Integer
);
setter!(
    /// `fmi2SetBoolean`.
    fmi2SetBoolean, Func::SetBoolean, Family::Boolean, Fmi2Boolean
);

/// `fmi2GetString`: the FMU has no String variables, so any value reference is an error.
///
/// # Safety
/// `c` comes from `fmi2Instantiate`; `vr` and `value` hold `nvr` elements.
pub unsafe fn fmi2GetString<M: FmuModel>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2String,
) -> Fmi2Status {
    with_instance::<M>(
        c,
        Func::GetString,
        || vrs_text(vr, nvr),
        |_| {
            // SAFETY: the caller passes nvr value references.
            let vrs = unsafe { slice(vr, nvr, "vr[]") }?;
            // SAFETY: as above.
            unsafe { slice_mut(value, nvr, "value[]") }?;
            no_variables(vrs, "String")
        },
    )
}

/// `fmi2SetString`: the FMU has no String variables, so any value reference is an error.
///
/// # Safety
/// `c` comes from `fmi2Instantiate`; `vr` and `value` hold `nvr` elements.
pub unsafe fn fmi2SetString<M: FmuModel>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2String,
) -> Fmi2Status {
    with_instance::<M>(
        c,
        Func::SetString,
        || vrs_text(vr, nvr),
        |_| {
            // SAFETY: the caller passes nvr value references.
            let vrs = unsafe { slice(vr, nvr, "vr[]") }?;
            // SAFETY: as above.
            unsafe { slice(value, nvr, "value[]") }?;
            no_variables(vrs, "String")
        },
    )
}
