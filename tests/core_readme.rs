//! The README's facts that the code decides, read from the README and compared with the
//! code: the pack's version and the world's limits. A change of either fails here until the
//! README says so too.

use magic_rays::world::{MAX_DOORS, MAX_ENEMIES, MAX_PROPS};

fn readme() -> String {
    std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap()
}

#[test]
fn the_readme_gives_the_packs_version() {
    let line = format!("version    u16 = {}", magic_rays::pack::VERSION);
    assert!(readme().contains(&line), "README.md lacks `{line}`");
}

#[test]
fn the_readme_gives_the_worlds_limits() {
    let text = readme().split_whitespace().collect::<Vec<_>>().join(" ");
    let line = format!(
        "A level holds at most {MAX_DOORS} doors, {MAX_PROPS} objects and pickups (keys \
         included) and {MAX_ENEMIES} guards"
    );
    assert!(text.contains(&line), "README.md lacks `{line}`");
}
