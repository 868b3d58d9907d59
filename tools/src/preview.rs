//! Placeholder module, to be written.

/// Placeholder.
pub fn cli(_args: &[String]) -> Result<(), String> {
    Err("not yet written".into())
}
