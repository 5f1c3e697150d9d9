//! The message categories of FMU.md: what an importer may switch on and
//! off. The FMI logger filters by them and the descriptions list them.

/// Name and meaning of each category, in modelDescription order.
pub const LOG_CATEGORIES: [(&str, &str); 6] = [
    ("logEvents", "slack and supercritical episodes, end of run"),
    ("logStatusWarning", "calls returning fmi2Warning"),
    ("logStatusDiscard", "calls returning fmi2Discard"),
    ("logStatusError", "calls returning fmi2Error"),
    ("logStatusFatal", "calls returning fmi2Fatal"),
    ("logAll", "every message"),
];
