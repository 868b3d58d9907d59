//! Placeholder module, to be written.

/// Placeholder.
pub fn cli_exe(_args: &[String]) -> Result<(), String> {
    Err("not yet written".into())
}

/// Placeholder.
pub fn cli_play(_args: &[String]) -> Result<(), String> {
    Err("not yet written".into())
}
