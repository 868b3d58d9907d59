//! Placeholder module, to be written.

/// Placeholder.
pub fn cli_pack(_args: &[String]) -> Result<(), String> {
    Err("not yet written".into())
}

/// Placeholder.
pub fn cli_check(_args: &[String]) -> Result<(), String> {
    Err("not yet written".into())
}
