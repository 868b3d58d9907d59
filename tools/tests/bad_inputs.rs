//! Bad inputs: each gets a clear message naming the file (and, for a text map, the line and
//! column, then the line itself with a caret under the column), a failed build, and no output
//! file or temporary file left behind.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use magic_rays::pack::MAX_SPRITES;
use magic_rays_tools::packer::{PackSpec, pack_to_file, write_atomically};
use magic_rays_tools::textmap;

use common::{fixture, leftovers, scratch, spec_with_art, write_png};

/// Packs `spec` into `dir/out.pak`, expects failure, and returns the message after checking
/// that nothing was written.
fn pack_fails(dir: &Path, spec: &PackSpec) -> String {
    let out = dir.join("out.pak");
    let message = pack_to_file(spec, &out).expect_err("the pack should have been refused");
    assert!(!out.exists(), "a refused pack left {}", out.display());
    assert_eq!(leftovers(dir, "out"), Vec::<String>::new());
    assert_eq!(leftovers(dir, ".out"), Vec::<String>::new());
    message
}

fn level_fails(test: &str, level: &str) -> String {
    let dir = scratch(test);
    let spec = spec_with_art(&dir, vec![fixture(level)]);
    pack_fails(&dir, &spec)
}

fn name(level: &str) -> String {
    fixture(level).display().to_string()
}

#[test]
fn an_unknown_map_character_is_named_with_its_line_and_column() {
    let message = level_fails("bad_unknown_char", "unknown_char.map");
    assert_eq!(
        message,
        format!(
            "{}:2:3: unknown map character `?`\n  |\n2 | 1^?1\n  |   ^",
            name("unknown_char.map")
        )
    );
}

#[test]
fn a_map_without_a_start_is_refused() {
    let message = level_fails("bad_no_start", "no_start.map");
    assert!(message.starts_with(&format!("{}: the map has no start", name("no_start.map"))));
}

#[test]
fn a_map_with_two_starts_is_refused_at_the_second() {
    let message = level_fails("bad_two_starts", "two_starts.map");
    assert_eq!(
        message,
        format!(
            "{}:2:3: a second start (the first is at line 2, column 2)\n  |\n2 | 1^>1\n  |   ^",
            name("two_starts.map")
        )
    );
}

#[test]
fn a_map_over_64_cells_either_way_is_refused() {
    let wide = level_fails("bad_too_wide", "too_wide.map");
    assert!(
        wide.starts_with(&format!(
            "{}:2:65: the map is 65 cells wide",
            name("too_wide.map")
        )),
        "{wide}"
    );
    let tall = level_fails("bad_too_tall", "too_tall.map");
    // Line 1 is a comment, so the 65th row is on line 66.
    assert!(
        tall.starts_with(&format!(
            "{}:66:1: the map has 65 rows",
            name("too_tall.map")
        )),
        "{tall}"
    );
}

#[test]
fn rows_of_different_lengths_are_refused_where_they_differ() {
    let message = level_fails("bad_rows", "rows_differ.map");
    assert_eq!(
        message,
        format!(
            "{}:3:5: this row has 4 cells but the first row (line 1) has 5\n  |\n3 | 1..1\n  |     ^",
            name("rows_differ.map")
        )
    );
}

#[test]
fn a_wall_texture_the_pack_lacks_is_refused() {
    let message = level_fails("bad_wall_nine", "wall_nine.map");
    assert_eq!(
        message,
        format!(
            "{}: cell (3, 1) uses wall texture 9, but the pack has only 8 wall textures",
            name("wall_nine.map")
        )
    );
}

#[test]
fn a_texture_of_the_wrong_size_is_refused() {
    let dir = scratch("bad_texture_size");
    let mut spec = spec_with_art(&dir, vec![fixture("round.map")]);
    let small = dir.join("small_wall.png");
    write_png(&small, 0, 32, 64, false);
    spec.walls[3] = small.clone();
    let message = pack_fails(&dir, &spec);
    assert_eq!(
        message,
        format!(
            "{}: a wall texture must be 64x64 pixels, this one is 32x64",
            small.display()
        )
    );
    let sprite = dir.join("big_sprite.png");
    write_png(&sprite, 0, 64, 128, true);
    spec.walls[3] = dir.join("wall4.png");
    spec.sprites[0].frames[0] = sprite.clone();
    let message = pack_fails(&dir, &spec);
    assert!(message.starts_with(&format!("{}: a sprite must be 64x64", sprite.display())));
}

#[test]
fn a_file_that_is_not_a_png_is_refused() {
    let dir = scratch("bad_not_png");
    let mut spec = spec_with_art(&dir, vec![fixture("round.map")]);
    spec.door = Some(fixture("not_a_png.png"));
    let message = pack_fails(&dir, &spec);
    assert!(
        message.starts_with(&format!("{}: not a PNG file", name("not_a_png.png"))),
        "{message}"
    );
}

#[test]
fn too_many_textures_are_refused() {
    let dir = scratch("bad_too_many");
    let mut spec = spec_with_art(&dir, vec![fixture("round.map")]);
    let extra: Vec<PathBuf> = spec.walls.iter().cycle().take(36).cloned().collect();
    spec.walls = extra;
    let message = pack_fails(&dir, &spec);
    assert!(message.starts_with("too many wall textures: 36 (maps can name at most 35"));
    let mut spec = spec_with_art(&dir, vec![fixture("round.map")]);
    spec.sprites[1].frames = vec![dir.join("guard_a.png"); usize::from(MAX_SPRITES)];
    let message = pack_fails(&dir, &spec);
    assert_eq!(
        message,
        format!(
            "too many sprites: {} (a pack holds at most {MAX_SPRITES})",
            MAX_SPRITES + 1
        )
    );
}

#[test]
fn a_missing_file_is_named() {
    let dir = scratch("bad_missing");
    let missing_map = dir.join("nowhere.map");
    let mut spec = spec_with_art(&dir, vec![missing_map.clone()]);
    let message = pack_fails(&dir, &spec);
    assert!(
        message.starts_with(&format!("{}: cannot read", missing_map.display())),
        "{message}"
    );
    let missing_art = dir.join("wall99.png");
    spec.levels = vec![fixture("round.map")];
    spec.walls[0] = missing_art.clone();
    let message = pack_fails(&dir, &spec);
    assert!(message.starts_with(&format!("{}: cannot read", missing_art.display())));
}

#[test]
fn a_tiled_map_without_its_layers_is_refused() {
    let message = level_fails("bad_tiled_layers", "no_layers.tmj");
    let file = name("no_layers.tmj");
    assert_eq!(
        message,
        format!("{file}: no tile layer named `walls`\n{file}: no object layer named `things`")
    );
}

#[test]
fn a_tmx_map_without_its_layers_is_refused() {
    let message = level_fails("bad_tmx_layers", "level.tmx");
    let file = name("level.tmx");
    assert_eq!(
        message,
        format!("{file}: no tile layer named `walls`\n{file}: no object layer named `things`")
    );
}

#[test]
fn a_failed_write_leaves_nothing_behind_and_keeps_the_old_file() {
    let dir = scratch("bad_write");
    let out = dir.join("keep.pak");
    std::fs::write(&out, b"old").unwrap();
    write_atomically(&out, b"new").unwrap();
    assert_eq!(std::fs::read(&out).unwrap(), b"new");
    // A directory in the way: the rename fails, the temporary file must go.
    let blocked = dir.join("blocked");
    std::fs::create_dir(&blocked).unwrap();
    std::fs::write(blocked.join("inside"), b"x").unwrap();
    let message = write_atomically(&blocked, b"data").unwrap_err();
    assert!(message.starts_with(&format!("{}: cannot write", blocked.display())));
    assert_eq!(leftovers(&dir, ".blocked"), Vec::<String>::new());
    assert!(write_atomically(&dir.join("no_such_dir").join("x.pak"), b"data").is_err());
}

#[test]
fn check_prints_every_problem_and_exits_non_zero() {
    let output = Command::new(env!("CARGO_BIN_EXE_tools"))
        .args(["check", &name("unknown_char.map"), &name("rows_differ.map")])
        .output()
        .unwrap();
    assert!(!output.status.success());
    let errors = String::from_utf8_lossy(&output.stderr);
    assert!(errors.contains(&format!(
        "{}:2:3: unknown map character",
        name("unknown_char.map")
    )));
    assert!(errors.contains(&format!(
        "{}:3:5: this row has 4 cells",
        name("rows_differ.map")
    )));
    assert!(errors.contains("2 problem(s) found"));
    let output = Command::new(env!("CARGO_BIN_EXE_tools"))
        .args(["check", &name("round.map"), &name("small.tmj")])
        .output()
        .unwrap();
    assert!(output.status.success(), "{output:?}");
}

#[test]
fn pack_with_a_bad_level_exits_non_zero_without_output() {
    let dir = scratch("bad_cli_pack");
    let out = dir.join("cli.pak");
    let output = Command::new(env!("CARGO_BIN_EXE_tools"))
        .args(["pack", "--out"])
        .arg(&out)
        .arg(fixture("two_starts.map"))
        .output()
        .unwrap();
    assert!(!output.status.success());
    assert!(String::from_utf8_lossy(&output.stderr).contains("a second start"));
    assert!(!out.exists());
    assert_eq!(leftovers(&dir, ""), Vec::<String>::new());
}

/// One more thing than each of the world's capacities holds: the capacity, the map mark of
/// such a thing, and the words `check` must use.
fn past_each_capacity() -> Vec<(magic_rays::pack::Capacity, char, String)> {
    use magic_rays::pack::Capacity;
    use magic_rays::world::{MAX_DOORS, MAX_ENEMIES, MAX_PROPS};
    vec![
        (
            Capacity::Doors,
            '-',
            format!(
                "{} doors, the game holds at most {MAX_DOORS}",
                MAX_DOORS + 1
            ),
        ),
        (
            Capacity::Props,
            'x',
            format!(
                "{} objects and pickups, the game holds at most {MAX_PROPS}",
                MAX_PROPS + 1
            ),
        ),
        (
            Capacity::Enemies,
            'n',
            format!(
                "{0} enemies at the hardest difficulty (easy {0}, medium {0}, hard {0}), the game \
                 holds at most {MAX_ENEMIES}",
                MAX_ENEMIES + 1
            ),
        ),
    ]
}

#[test]
fn check_and_pack_refuse_a_map_past_each_of_the_games_capacities() {
    let dir = scratch("bad_capacities");
    for (capacity, mark, words) in past_each_capacity() {
        let map = dir.join(format!(
            "too_many_{}.map",
            capacity.name().replace(' ', "_")
        ));
        std::fs::write(&map, textmap::room_with(&vec![mark; capacity.limit() + 1])).unwrap();
        let output = Command::new(env!("CARGO_BIN_EXE_tools"))
            .arg("check")
            .arg(&map)
            .output()
            .unwrap();
        assert!(!output.status.success(), "{map:?} passed the check");
        let errors = String::from_utf8_lossy(&output.stderr);
        assert!(
            errors.contains(&format!("{}: {words}", map.display())),
            "{errors}"
        );
        let message = pack_fails(&dir, &spec_with_art(&dir, vec![map.clone()]));
        assert!(message.contains(&words), "{message}");
        // At the limit, the map is fine.
        std::fs::write(&map, textmap::room_with(&vec![mark; capacity.limit()])).unwrap();
        let output = Command::new(env!("CARGO_BIN_EXE_tools"))
            .arg("check")
            .arg(&map)
            .output()
            .unwrap();
        assert!(output.status.success(), "{output:?}");
    }
}

#[test]
fn enemies_past_the_limit_are_counted_at_each_difficulty() {
    use magic_rays::world::MAX_ENEMIES;
    let dir = scratch("bad_enemies_by_difficulty");
    let map = dir.join("hardest.map");
    // 100 guards at every difficulty, and 51 that only the hardest meets: too many there.
    let mut marks = vec!['n'; 100];
    marks.extend(['$'; 51]);
    let text = format!(
        "mark: $ = elite patrol south from hardest\n{}",
        textmap::room_with(&marks)
    );
    std::fs::write(&map, text).unwrap();
    let message = pack_fails(&dir, &spec_with_art(&dir, vec![map.clone()]));
    assert_eq!(
        message,
        format!(
            "{}: 151 enemies at the hardest difficulty (easy 100, medium 100, hard 100), the \
             game holds at most {MAX_ENEMIES} (the first past that is at cell (28, 3))",
            map.display()
        )
    );
}

#[test]
fn a_malformed_mark_directive_is_shown_with_a_caret_under_the_wrong_word() {
    let message = level_fails("bad_mark", "bad_mark.map");
    assert_eq!(
        message,
        format!(
            "{}:1:17: `mark` wants `standing` or `patrol` here, not `sitting`\n  |\n1 | mark: \
             E = elite sitting south\n  |                 ^",
            name("bad_mark.map")
        )
    );
}

#[test]
fn check_refuses_a_mark_that_takes_a_character_already_taken() {
    let dir = scratch("bad_mark_taken");
    let cases = [
        (
            "mark: s = elite standing south\n",
            "1:7: `s` cannot be a mark: it is one of the map format's own marks",
        ),
        (
            "mark: : = elite standing south\n",
            "1:7: `:` cannot be a mark: it makes a line a directive",
        ),
        (
            "pushwall: 3\nmark: 3 = elite standing south\n",
            "2:1: `3` cannot be a mark: it is the push-walls' wall mark (the `pushwall` on line 1)",
        ),
        (
            "mark: @ = elite standing south\nmark: @ = guard patrol east\n",
            "2:7: `@` is already marked, by the `mark` on line 1",
        ),
    ];
    for (index, (directives, words)) in cases.into_iter().enumerate() {
        let map = dir.join(format!("taken{index}.map"));
        std::fs::write(&map, format!("{directives}11111\n1>..1\n11111\n")).unwrap();
        let output = Command::new(env!("CARGO_BIN_EXE_tools"))
            .arg("check")
            .arg(&map)
            .output()
            .unwrap();
        assert!(!output.status.success(), "{directives}");
        let errors = String::from_utf8_lossy(&output.stderr);
        assert!(
            errors.starts_with(&format!("{}:{words}\n", map.display())),
            "{errors}"
        );
        assert!(errors.contains("1 problem(s) found"), "{errors}");
    }
}

#[test]
fn check_and_pack_refuse_a_par_the_level_record_cannot_hold() {
    let message = level_fails("bad_par", "bad_par.map");
    assert_eq!(
        message,
        format!(
            "{}:2:6: the par 22:00 is past 21:15, the longest a level holds\n  |\n2 | par: \
             22:00\n  |      ^",
            name("bad_par.map")
        )
    );
    let output = Command::new(env!("CARGO_BIN_EXE_tools"))
        .args(["check", &name("bad_par.map")])
        .output()
        .unwrap();
    assert!(!output.status.success());
    assert!(String::from_utf8_lossy(&output.stderr).contains("the par 22:00 is past 21:15"));
}

/// Runs the tools binary on `args`, timing it.
fn timed_tools(args: &[&std::ffi::OsStr]) -> (std::process::Output, std::time::Duration) {
    let started = std::time::Instant::now();
    let output = Command::new(env!("CARGO_BIN_EXE_tools"))
        .args(args)
        .output()
        .unwrap();
    (output, started.elapsed())
}

#[test]
fn a_map_over_a_mebibyte_is_refused_at_once_by_check_render_and_pack() {
    let dir = scratch("bad_huge_map");
    let map = dir.join("huge.map");
    let row = format!("{}\n", "?".repeat(1023));
    std::fs::write(&map, row.repeat(10 * 1024)).unwrap();
    let out = dir.join("out");
    let commands: [Vec<&std::ffi::OsStr>; 3] = [
        vec!["check".as_ref(), map.as_ref()],
        vec![
            "render".as_ref(),
            map.as_ref(),
            "--at=2,2,0".as_ref(),
            "-o".as_ref(),
            out.as_ref(),
        ],
        vec![
            "pack".as_ref(),
            "--out".as_ref(),
            out.as_ref(),
            map.as_ref(),
        ],
    ];
    let refusal = format!(
        "{}: cannot read: the file is larger than 1048576 bytes, the most a map may be",
        map.display()
    );
    for args in commands {
        let (output, took) = timed_tools(&args);
        assert!(!output.status.success(), "{args:?}");
        let errors = String::from_utf8_lossy(&output.stderr);
        assert!(errors.contains(&refusal), "{args:?}: {errors}");
        assert!(
            errors.len() < 1000,
            "{args:?}: {} bytes of errors",
            errors.len()
        );
        assert!(took.as_secs() < 20, "{args:?} took {took:?}");
        assert!(!out.exists());
    }
}

#[test]
fn check_shows_a_hundred_problems_of_a_map_and_counts_the_rest() {
    let dir = scratch("bad_many_problems");
    let map = dir.join("unknown.map");
    // Just under a mebibyte: 1000 rows of 1000 unknown characters. Only the largest grid's
    // cells are read: the size, 64x64 unknown characters and no start are 4099 problems.
    let row = format!("{}\n", "?".repeat(1000));
    std::fs::write(&map, row.repeat(1000)).unwrap();
    let (output, took) = timed_tools(&["check".as_ref(), map.as_ref()]);
    assert!(!output.status.success());
    let errors = String::from_utf8_lossy(&output.stderr);
    let headers = errors
        .lines()
        .filter(|line| line.starts_with(&map.display().to_string()))
        .count();
    assert_eq!(
        headers,
        magic_rays_tools::textmap::MAX_SHOWN_PROBLEMS,
        "{errors}"
    );
    assert!(errors.contains("\nand 3999 more problems\n"), "{errors}");
    assert!(errors.contains("4099 problem(s) found"), "{errors}");
    assert!(errors.len() < 64 * 1024, "{} bytes of errors", errors.len());
    assert!(took.as_secs() < 20, "took {took:?}");
}
