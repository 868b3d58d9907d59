//! The documents' facts that the code decides, read from them and compared with the code:
//! the pack's version (docs/build.md, "The pack") and the world's limits (README.md). A
//! change of either fails here until the document says so too.

use magic_rays::world::{MAX_DOORS, MAX_ENEMIES, MAX_PROPS};

fn document(path: &str) -> String {
    std::fs::read_to_string(format!("{}/{path}", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

fn readme() -> String {
    document("README.md")
}

#[test]
fn the_build_notes_give_the_packs_version() {
    let line = format!("version    u16 = {}", magic_rays::pack::VERSION);
    assert!(
        document("docs/build.md").contains(&line),
        "docs/build.md lacks `{line}`"
    );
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
