//! `tools check` warnings: what may keep a level from being finished (no exit switch, one
//! the start cannot reach, keys out of order, scenery in the way) and a door on the map's
//! edge, printed as `file: warning: ...` without failing the check; and none for the
//! default levels.

mod common;

use std::path::Path;
use std::process::Command;

use common::scratch;

/// Checks the map `text`, written to `dir/name`; returns the warnings (stderr), after
/// asserting that the check passed and that its ok line counts them.
fn check(dir: &Path, name: &str, text: &str) -> Vec<String> {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    let output = Command::new(env!("CARGO_BIN_EXE_tools"))
        .arg("check")
        .arg(&path)
        .output()
        .unwrap();
    assert!(
        output.status.success(),
        "warnings fail the check: {output:?}"
    );
    let file = path.display().to_string();
    let warnings: Vec<String> = String::from_utf8_lossy(&output.stderr)
        .lines()
        .map(|line| {
            line.strip_prefix(&format!("{file}: warning: "))
                .unwrap_or_else(|| panic!("not a warning of {file}: {line}"))
                .to_owned()
        })
        .collect();
    let count = match warnings.len() {
        0 => "no warnings".to_owned(),
        1 => "1 warning".to_owned(),
        n => format!("{n} warnings"),
    };
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(stdout.trim_end().ends_with(&count), "{stdout}");
    warnings
}

const UNREACHABLE: &str = "the start cannot reach the exit switch";
const KEY_MISSING: &str = "the start cannot reach the exit switch: a locked door on the way \
                           needs a key that is not to be found before it";

#[test]
fn a_level_without_an_exit_switch_is_warned_about() {
    let dir = scratch("warn_no_exit");
    let warnings = check(&dir, "no_exit.map", "11111\n1>..1\n11111\n");
    assert_eq!(
        warnings,
        ["the level has no exit switch, so it cannot be finished"]
    );
}

#[test]
fn an_exit_the_start_cannot_reach_is_warned_about() {
    let dir = scratch("warn_unreachable");
    assert_eq!(
        check(&dir, "walled.map", "1111111\n1>.1..*\n1111111\n"),
        [UNREACHABLE]
    );
    // Diagonally beside the switch is not beside it.
    assert_eq!(
        check(&dir, "diagonal.map", "11111\n1>.11\n111*1\n11111\n"),
        [UNREACHABLE]
    );
    // Scenery that blocks its cell is in the way; the overhead lamp is not.
    assert_eq!(
        check(&dir, "barrel.map", "1111111\n1>.b..*\n1111111\n"),
        [UNREACHABLE]
    );
    assert_eq!(
        check(&dir, "lamp.map", "1111111\n1>.o..*\n1111111\n"),
        Vec::<String>::new()
    );
    // Doors and push-walls open the way.
    assert_eq!(
        check(&dir, "door.map", "1111111\n1>.|%.*\n1111111\n"),
        Vec::<String>::new()
    );
}

#[test]
fn a_locked_door_passes_only_with_its_key_found_before_it() {
    let dir = scratch("warn_keys");
    // The gold key lies behind the gold door itself.
    assert_eq!(
        check(&dir, "key_behind.map", "11111111\n1>.!.g.*\n11111111\n"),
        [KEY_MISSING]
    );
    // A silver key, found first, opens the way to the gold key, which opens the exit's door.
    let chain = "111111111\n1>a;g..!*\n111111111\n";
    assert_eq!(check(&dir, "chain.map", chain), Vec::<String>::new());
    // The same keys the other way round: each one is behind the door it opens.
    let crossed = "111111111\n1>g;a..!*\n111111111\n";
    assert_eq!(check(&dir, "crossed.map", crossed), [KEY_MISSING]);
}

#[test]
fn a_door_on_the_maps_edge_is_warned_about() {
    let dir = scratch("warn_edge_door");
    let warnings = check(&dir, "edge.map", "1-111\n1>..*\n11111\n");
    assert_eq!(
        warnings,
        ["the door at cell (1, 0) is on the map's edge: one side of it is outside the map"]
    );
}

#[test]
fn the_default_levels_get_no_warning() {
    let levels = magic_rays_tools::packer::default_spec().unwrap().levels;
    assert!(levels.len() >= 3);
    let output = Command::new(env!("CARGO_BIN_EXE_tools"))
        .arg("check")
        .args(&levels)
        .output()
        .unwrap();
    assert!(output.status.success(), "{output:?}");
    assert_eq!(String::from_utf8_lossy(&output.stderr), "");
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert_eq!(
        stdout
            .lines()
            .filter(|line| line.ends_with(", no warnings"))
            .count(),
        levels.len(),
        "{stdout}"
    );
}
