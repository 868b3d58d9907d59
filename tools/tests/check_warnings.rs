//! `tools check` warnings: what may keep a level from being finished (no exit switch, one
//! the start cannot reach, keys out of order, scenery in the way) or fought through
//! (enemies but no ammunition, a gun or clip out of reach) and a door on the map's edge,
//! printed as `file: warning: ...` without failing the check; the `ok` line's counts; and
//! no warning for the default levels.

mod common;

use std::path::Path;
use std::process::Command;

use common::scratch;

/// Checks the map `text`, written to `dir/name`; returns the warnings (stderr), after
/// asserting that the check passed and that its ok line counts them.
fn check(dir: &Path, name: &str, text: &str) -> Vec<String> {
    check_with_ok_line(dir, name, text).0
}

/// As [`check`], also giving the `ok` line.
fn check_with_ok_line(dir: &Path, name: &str, text: &str) -> (Vec<String>, String) {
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
    (warnings, stdout.trim_end().to_owned())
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

const NO_AMMO: &str = "but no ammunition to pick up (no ammo clip, machine gun or chain gun)";

#[test]
fn enemies_without_ammunition_anywhere_are_warned_about() {
    let dir = scratch("warn_no_ammo");
    assert_eq!(
        check(&dir, "one.map", "111111\n1>.s.*\n111111\n"),
        [format!("the level has an enemy {NO_AMMO}")]
    );
    let hardest = "mark: E = elite standing west from hardest\n111111\n1>.sE*\n111111\n";
    assert_eq!(
        check(&dir, "two.map", hardest),
        [format!("the level has 2 enemies {NO_AMMO}")],
        "an enemy of the hardest difficulty counts"
    );
    // Any of the three gives ammunition; food does not; without enemies none is needed.
    for ammo in ['i', 'm', 'z'] {
        let text = format!("1111111\n1>{ammo}.s.*\n1111111\n");
        assert_eq!(
            check(&dir, "armed.map", &text),
            Vec::<String>::new(),
            "{ammo}"
        );
    }
    assert_eq!(
        check(&dir, "food.map", "1111111\n1>y.s.*\n1111111\n"),
        [format!("the level has an enemy {NO_AMMO}")]
    );
    assert_eq!(
        check(&dir, "quiet.map", "111111\n1>...*\n111111\n"),
        Vec::<String>::new()
    );
}

#[test]
fn a_gun_or_clip_the_start_cannot_reach_is_warned_about() {
    let dir = scratch("warn_unreachable_gun");
    let walled = "111111111\n1>.*1m.z1\n1111111i1\n111111111\n";
    assert_eq!(
        check(&dir, "walled.map", walled),
        [
            "the machine gun at cell (5, 1) cannot be reached from the start",
            "the chain gun at cell (7, 1) cannot be reached from the start",
            "the ammo clip at cell (7, 2) cannot be reached from the start",
        ]
    );
    // Behind a push-wall (a secret room) is within reach; behind a locked door whose key
    // lies behind it is not.
    let secret = "11111111\n1>...%m1\n1*111111\n11111111\n";
    assert_eq!(check(&dir, "secret.map", secret), Vec::<String>::new());
    let locked = "11111111\n1>..!m.1\n1*11111g\n11111111\n";
    assert_eq!(
        check(&dir, "locked.map", locked),
        ["the machine gun at cell (5, 1) cannot be reached from the start"]
    );
}

#[test]
fn the_ok_line_counts_enemies_at_each_difficulty_and_gives_the_par() {
    let dir = scratch("warn_ok_line");
    let text = "par: 1:30\n\
                mark: M = guard standing south from medium\n\
                mark: H = elite patrol north from hard\n\
                mark: X = elite standing east from hardest\n\
                111111111\n1>isMHHX*\n111111111\n";
    let (warnings, ok) = check_with_ok_line(&dir, "counted.map", text);
    assert_eq!(warnings, Vec::<String>::new());
    assert!(
        ok.ends_with(
            ": ok, `counted`, 9x3, 6 things, enemies 1/2/4/5 from easy to hardest, par 1:30, \
             no warnings"
        ),
        "{ok}"
    );
    let (_, ok) = check_with_ok_line(&dir, "plain.map", "11111\n1>.*1\n11111\n");
    assert!(
        ok.ends_with(": ok, `plain`, 5x3, 0 things, no warnings"),
        "{ok}"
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
