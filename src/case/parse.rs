//! The Case-file question flow (being written).
