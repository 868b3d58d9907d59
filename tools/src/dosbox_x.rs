//! Placeholder module, to be written.
