//! Log categories and the debug-logging switches of an instance.
//!
//! Messages that explain a return status other than `fmi2OK` (warnings, discards, errors) are
//! always passed to the host's logger. Every other message (the call trace, events, warnings
//! of calls that still return `fmi2OK`) only when debug logging is on
//! (`fmi2Instantiate(…, loggingOn)` or `fmi2SetDebugLogging`) and its category is enabled.

use crate::mode::Status;

/// Where log messages go: (status, category, text). The C ABI forwards them to the host's
/// `fmi2CallbackLogger`.
pub type LogSink = Box<dyn Fn(Status, Category, &str)>;

/// The LogCategories every FMU of this glue declares in modelDescription.xml.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    /// Errors: illegal calls, bad arguments, failed initialization.
    StatusError,
    /// Warnings: ignored log categories, the model's own warnings.
    StatusWarning,
    /// Every FMI call with its arguments.
    FmiCall,
    /// Simulation events of the model (e.g. a `fmi2Discard` of `fmi2DoStep`).
    Events,
}

impl Category {
    /// Every category, in LogCategories order.
    pub const ALL: [Category; 4] = [
        Category::StatusError,
        Category::StatusWarning,
        Category::FmiCall,
        Category::Events,
    ];

    /// The category name.
    pub fn name(self) -> &'static str {
        match self {
            Category::StatusError => "logStatusError",
            Category::StatusWarning => "logStatusWarning",
            Category::FmiCall => "logFmiCall",
            Category::Events => "logEvents",
        }
    }

    /// A generic description for modelDescription.xml; a model gives its own through
    /// [`crate::ModelInfo::log_category_description`].
    pub fn generic_description(self) -> &'static str {
        match self {
            Category::StatusError => {
                "errors: illegal call sequences, invalid arguments or parameter values, failed \
                 initialization (always reported)"
            }
            Category::StatusWarning => "warnings (always reported when the status is not fmi2OK)",
            Category::FmiCall => "every FMI function call with its arguments",
            Category::Events => "simulation events",
        }
    }

    fn index(self) -> usize {
        self as usize
    }

    /// The category called `name`.
    pub fn from_name(name: &str) -> Option<Category> {
        Category::ALL.into_iter().find(|c| c.name() == name)
    }
}

/// Debug-logging switches of one instance.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LogSettings {
    on: bool,
    enabled: [bool; 4],
}

impl LogSettings {
    /// Settings as `fmi2Instantiate(…, loggingOn)` leaves them: every category when on.
    pub fn new(logging_on: bool) -> Self {
        LogSettings {
            on: logging_on,
            enabled: [true; 4],
        }
    }

    /// `fmi2SetDebugLogging(loggingOn, categories)`: with `on` and no categories every
    /// category is enabled; with categories only those; with `on` false debug logging stops.
    /// Returns the names that are not categories of this FMU (they are ignored).
    pub fn set(&mut self, on: bool, categories: &[String]) -> Vec<String> {
        let mut unknown = Vec::new();
        self.on = on;
        if !on {
            return unknown;
        }
        if categories.is_empty() {
            self.enabled = [true; 4];
            return unknown;
        }
        self.enabled = [false; 4];
        for name in categories {
            match Category::from_name(name) {
                Some(c) => self.enabled[c.index()] = true,
                None => unknown.push(name.clone()),
            }
        }
        unknown
    }

    /// Whether debug messages of `category` are passed on.
    pub fn debug(&self, category: Category) -> bool {
        self.on && self.enabled[category.index()]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn categories_switch() {
        let mut s = LogSettings::new(false);
        assert!(!s.debug(Category::Events));
        assert!(s.set(true, &[]).is_empty());
        assert!(s.debug(Category::FmiCall));
        let unknown = s.set(true, &["logEvents".into(), "logNothing".into()]);
        assert_eq!(unknown, vec!["logNothing".to_string()]);
        assert!(s.debug(Category::Events));
        assert!(!s.debug(Category::FmiCall));
        s.set(false, &[]);
        assert!(!s.debug(Category::Events));
    }
}
