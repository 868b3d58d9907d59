//! Placeholder: filled in by the ray-casting core work (issue 3).
