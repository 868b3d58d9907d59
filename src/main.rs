//! MAGICRAY.EXE: the DOS program. Placeholder until the platform lands.
fn main() {}
