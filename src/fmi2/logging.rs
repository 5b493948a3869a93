//! Logging through the master's callback, filtered by the declared log categories.

use std::ffi::CString;

use super::ffi::{
    fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Discard, fmi2Error, fmi2Fatal, fmi2OK,
    fmi2Status, fmi2Warning,
};

/// Declared log categories (name, description), in bit order.
pub const CATEGORIES: [(&str, &str); 6] = [
    (
        "logEvents",
        "Lifecycle calls: instantiation, initialisation, reset, termination",
    ),
    ("logStatusWarning", "Calls that returned fmi2Warning"),
    (
        "logStatusDiscard",
        "Calls whose values were rejected (fmi2Discard)",
    ),
    (
        "logStatusError",
        "Calls that failed (fmi2Error): illegal call sequences, bad arguments",
    ),
    ("logStatusFatal", "Internal faults (fmi2Fatal)"),
    ("logAll", "Everything"),
];

/// The category a status is logged under.
pub fn category_of(status: fmi2Status) -> usize {
    match status {
        fmi2Warning => 1,
        fmi2Discard => 2,
        fmi2Error => 3,
        fmi2Fatal => 4,
        _ => 0,
    }
}

/// The master's logger with the instance's name and category switches.
#[derive(Debug)]
pub struct Logger {
    callback: fmi2CallbackLogger,
    environment: fmi2ComponentEnvironment,
    name: CString,
    enabled: u32,
}

// Problems are reported even before the master switches debug logging on: a master that wants
// silence turns these categories off with fmi2SetDebugLogging.
const PROBLEMS: u32 = 0b1_1110;

impl Logger {
    /// A logger for an instance; `logging_on` enables every category.
    pub fn new(
        callback: fmi2CallbackLogger,
        environment: fmi2ComponentEnvironment,
        name: &str,
        logging_on: bool,
    ) -> Self {
        Logger {
            callback,
            environment,
            name: c_string(name),
            enabled: if logging_on { u32::MAX } else { PROBLEMS },
        }
    }

    /// The instance name as given to fmi2Instantiate.
    pub fn instance_name(&self) -> &str {
        self.name.to_str().unwrap_or("?")
    }

    /// Switches categories; `None` means all of them.
    pub fn set_categories(&mut self, on: bool, names: Option<&[String]>) -> Result<(), String> {
        let mask = match names {
            None => u32::MAX,
            Some(names) => {
                let mut mask = 0;
                for n in names {
                    let bit = CATEGORIES
                        .iter()
                        .position(|(c, _)| c == n)
                        .ok_or_else(|| format!("unknown log category \"{n}\""))?;
                    mask |= if bit == 5 { u32::MAX } else { 1 << bit };
                }
                mask
            }
        };
        if on {
            self.enabled |= mask;
        } else {
            self.enabled &= !mask;
        }
        Ok(())
    }

    /// True if messages of this status would be passed to the master (so callers can skip
    /// formatting them).
    pub fn enabled(&self, status: fmi2Status) -> bool {
        self.callback.is_some() && self.enabled & (1 << category_of(status)) != 0
    }

    /// Passes a message to the master, with the format "%s" so no '%' in it is ever read as a
    /// conversion.
    pub fn log(&self, status: fmi2Status, message: &str) {
        let Some(callback) = self.callback else {
            return;
        };
        if !self.enabled(status) {
            return;
        }
        let category = c_string(CATEGORIES[category_of(status)].0);
        let message = c_string(message);
        // SAFETY: the master gave this callback for this instance; all strings are valid C
        // strings that outlive the call.
        unsafe {
            callback(
                self.environment,
                self.name.as_ptr(),
                if status == fmi2OK { fmi2OK } else { status },
                category.as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            )
        }
    }
}

/// A C string with interior NULs replaced, so a message is never cut or lost.
pub fn c_string(s: &str) -> CString {
    CString::new(s.replace('\0', "\u{FFFD}")).expect("no interior NUL remains")
}
