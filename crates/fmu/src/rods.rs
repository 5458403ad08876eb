//! The rod count of the device an FMU describes: one shared library serves every count from
//! 1 to [`MAX_RODS`].
//!
//! The variable table, and so the model description and its token, is built for a rod count
//! at run time ([`crate::variables::variables`] keeps one table per count). An archive of n rods
//! (`fmu_build --rods n`) holds the same library as the paper's six-rod one and a
//! modelDescription.xml of n rods; at instantiation the token the host passes (the GUID, or
//! FMI 3.0's instantiationToken, derived from that description) tells the library which count
//! its archive was built for ([`select_for_token`], the glue's
//! [`fmi_glue::FmuModel::select_variant`]). Until then the library describes six rods.
//!
//! A loaded copy of the library serves one count: the first instantiation fixes it, and a
//! later token of another count is refused with both counts named. Hosts load each archive's
//! own copy of the library (each `.fmu` is unpacked into a folder of its own), so FMUs of
//! different counts run side by side in one process.

use crate::instance::PelvisFmu;
use fmi_glue::FmuModel;
use pelvic_core::model::device::{DEFAULT_RODS, MAX_RODS};
use std::cell::Cell;
use std::sync::OnceLock;

/// The count this copy of the library serves, fixed by [`select`].
static SELECTED: OnceLock<usize> = OnceLock::new();

thread_local! {
    /// A count this thread describes for a while ([`describing`]), whatever is selected.
    static DESCRIBING: Cell<Option<usize>> = const { Cell::new(None) };
}

/// Why a rod count cannot be served.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum RodsError {
    /// Outside 1 to [`MAX_RODS`].
    #[error("a device has 1 to {max} rods (the paper's has {DEFAULT_RODS}); {got} asked for")]
    OutOfRange {
        /// The count asked for.
        got: usize,
        /// [`MAX_RODS`].
        max: usize,
    },
    /// This copy of the library already serves another count.
    #[error(
        "this copy of the library already serves the FMU of {serving} rods; an FMU of {asked} \
         rods needs its own copy (load its own .fmu archive)"
    )]
    OtherCount {
        /// The count served.
        serving: usize,
        /// The count asked for.
        asked: usize,
    },
}

/// The rod count described now: the one [`describing`] sets on this thread, else the
/// selected one, else the paper's six.
pub fn count() -> usize {
    DESCRIBING
        .with(Cell::get)
        .or_else(|| SELECTED.get().copied())
        .unwrap_or(DEFAULT_RODS)
}

/// Check that `n` is a supported count (1 to [`MAX_RODS`]).
pub fn check(n: usize) -> Result<(), RodsError> {
    if (1..=MAX_RODS).contains(&n) {
        Ok(())
    } else {
        Err(RodsError::OutOfRange {
            got: n,
            max: MAX_RODS,
        })
    }
}

/// Serve `n` rods from now on (this process, or this copy of the library). Selecting the count
/// already served is no error; another is.
pub fn select(n: usize) -> Result<(), RodsError> {
    check(n)?;
    let serving = *SELECTED.get_or_init(|| n);
    if serving == n {
        Ok(())
    } else {
        Err(RodsError::OtherCount { serving, asked: n })
    }
}

/// `f` run with [`count`] = `n` on this thread (the tables and descriptions of `n` rods,
/// whatever is selected): how the token of each count is found.
pub fn describing<T>(n: usize, f: impl FnOnce() -> T) -> T {
    struct Restore(Option<usize>);
    impl Drop for Restore {
        fn drop(&mut self) {
            DESCRIBING.with(|d| d.set(self.0));
        }
    }
    let _restore = Restore(DESCRIBING.with(|d| d.replace(Some(n))));
    f()
}

/// The rod count whose FMI 2.0 GUID or FMI 3.0 instantiationToken is `token`, if any (the
/// count described now is tried first).
pub fn count_of_token(token: &str) -> Option<usize> {
    let now = count();
    std::iter::once(now)
        .chain((1..=MAX_RODS).filter(|&n| n != now))
        .find(|&n| {
            describing(n, || {
                let d = PelvisFmu::description();
                d.guid() == token || d.fmi3_token() == token
            })
        })
}

/// Select the count of the archive whose token is `token` (see the module documentation);
/// an unknown token selects nothing (the token check that follows refuses it).
pub fn select_for_token(token: &str) -> Result<(), RodsError> {
    match count_of_token(token) {
        Some(n) => select(n),
        None => Ok(()),
    }
}

/// `six` for the paper's count, else the number (for descriptions: the six-rod texts stay as
/// they were).
pub(crate) fn in_words(n: usize) -> String {
    if n == DEFAULT_RODS {
        "six".into()
    } else {
        n.to_string()
    }
}

/// One `T` per rod count (index = count), each built once.
pub(crate) struct PerCount<T>([OnceLock<T>; MAX_RODS + 1]);

impl<T> PerCount<T> {
    /// Empty.
    pub(crate) const fn new() -> Self {
        PerCount([const { OnceLock::new() }; MAX_RODS + 1])
    }

    /// The value of the count described now, built by `f` the first time.
    pub(crate) fn get(&self, f: impl FnOnce() -> T) -> &T {
        self.0[count()].get_or_init(f)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variables::{by_name, n_design, variables};

    #[test]
    fn each_count_has_its_own_table_description_and_token() {
        let six = PelvisFmu::description().guid().to_string();
        let mut tokens = std::collections::BTreeSet::new();
        for n in [1, 2, 6, 8, MAX_RODS] {
            describing(n, || {
                assert_eq!(count(), n);
                assert_eq!(n_design(), 10 * n + 1);
                assert!(by_name(&format!("device.rod[{n}].c")).is_some());
                assert!(by_name(&format!("device.rod[{}].k", n + 1)).is_none());
                let design_params = variables()
                    .iter()
                    .filter(|v| {
                        matches!(
                            v.access,
                            crate::variables::Access::Param(crate::params::ParamId::Design(_))
                        )
                    })
                    .count();
                assert_eq!(design_params, 10 * n + 1);
                let d = PelvisFmu::description();
                assert!(
                    tokens.insert(d.guid().to_string()),
                    "{n}: a GUID of its own"
                );
                assert_eq!(count_of_token(d.guid()), Some(n));
                assert_eq!(count_of_token(d.fmi3_token()), Some(n));
                let words = if n == 6 {
                    "six".to_string()
                } else {
                    n.to_string()
                };
                assert!(d.xml().contains(&format!("with {words} spring–mass rod")));
            });
        }
        // Back to six outside, the same description as before.
        assert_eq!(count(), DEFAULT_RODS);
        assert_eq!(PelvisFmu::description().guid(), six);
        assert_eq!(count_of_token("{not-a-token}"), None);
    }

    #[test]
    fn a_copy_serves_one_count() {
        assert_eq!(
            check(0),
            Err(RodsError::OutOfRange {
                got: 0,
                max: MAX_RODS
            })
        );
        assert!(check(MAX_RODS + 1).is_err());
        // Six is what this process describes anyway (the other tests assume it).
        select(DEFAULT_RODS).unwrap();
        select(DEFAULT_RODS).unwrap();
        let e = select(3).unwrap_err();
        assert_eq!(
            e,
            RodsError::OtherCount {
                serving: 6,
                asked: 3
            }
        );
        assert!(e.to_string().contains("its own copy"), "{e}");
        // An unknown token selects nothing; another count's is refused.
        select_for_token("{unknown}").unwrap();
        let three = describing(3, || PelvisFmu::description().guid().to_string());
        assert!(select_for_token(&three).is_err());
        assert_eq!(count(), DEFAULT_RODS);
    }
}
