//! The `tools` command line as a Rust user expects it: `--help` and `help COMMAND` for every
//! command, `--version`, usage errors for what it cannot read, the invocations the README,
//! the cargo aliases and the tests use, and map problems shown as rustc shows its own (the
//! `file:line:column: message` line, then the line and a caret under the column).

mod common;

use std::process::{Command, Output};

use common::{fixture, scratch};

/// Runs the real `tools` binary with `args`; stdout and stderr are pipes, not a terminal.
fn tools(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_tools"))
        .args(args)
        .output()
        .expect("the tools binary starts")
}

fn stdout(output: &Output) -> String {
    String::from_utf8_lossy(&output.stdout).into_owned()
}

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

/// Every command a user can see, with what its help must name.
const COMMANDS: [(&str, &[&str]); 11] = [
    ("exe", &["Usage: tools exe"]),
    ("play", &["[GAME_ARGS]...", "--port <PORT>", "--no-browser"]),
    ("web", &["--serve [<PORT>]"]),
    ("pack", &["--out <FILE>", "-o", "[LEVEL]..."]),
    ("check", &["<MAP>...", "--scene"]),
    ("song", &["<SCORE>..."]),
    (
        "render",
        &[
            "<MAP>",
            "--at <X,Y,ANGLE>",
            "--out <FILE>",
            "-o",
            "--scale <N>",
        ],
    ),
    (
        "art",
        &[
            "--out <DIR>",
            "--sheet <FILE>",
            "--match <TEXT>",
            "--scale <N>",
        ],
    ),
    (
        "demo",
        &[
            "<LEVEL>",
            "--route <STEPS>",
            "--route-file <FILE>",
            "--out <FILE>",
        ],
    ),
    ("bench", &["--cycles <N|max>", "--no-host"]),
    ("soak", &["Usage: tools soak"]),
];

#[test]
fn help_exits_zero_and_lists_every_command() {
    for flag in ["--help", "-h", "help"] {
        let output = tools(&[flag]);
        assert!(output.status.success(), "tools {flag}: {output:?}");
        let help = stdout(&output);
        assert!(help.contains("Usage: tools <COMMAND>"), "{help}");
        for (command, _) in COMMANDS {
            assert!(
                help.lines()
                    .any(|line| line.trim_start().starts_with(command)),
                "`tools {flag}` does not list `{command}`:\n{help}"
            );
        }
        assert!(!help.contains("bench-workload"), "the hidden command shows");
    }
}

#[test]
fn each_command_has_help_naming_its_arguments() {
    for (command, names) in COMMANDS {
        let flag = tools(&[command, "--help"]);
        let asked = tools(&["help", command]);
        for output in [&flag, &asked] {
            assert!(
                output.status.success(),
                "tools {command} --help: {output:?}"
            );
            assert_eq!(stderr(output), "", "tools {command} --help");
        }
        let help = stdout(&flag);
        assert_eq!(
            help,
            stdout(&asked),
            "`help {command}` differs from `{command} --help`"
        );
        assert!(help.contains(&format!("Usage: tools {command}")), "{help}");
        for name in names {
            assert!(
                help.contains(name),
                "`tools {command} --help` lacks `{name}`:\n{help}"
            );
        }
    }
}

#[test]
fn version_prints_the_crate_version() {
    for flag in ["--version", "-V"] {
        let output = tools(&[flag]);
        assert!(output.status.success(), "{output:?}");
        assert_eq!(
            stdout(&output),
            format!("tools {}\n", env!("CARGO_PKG_VERSION"))
        );
    }
}

#[test]
fn an_unknown_command_or_option_fails_with_a_usage_message() {
    let output = tools(&["frobnicate"]);
    assert_eq!(output.status.code(), Some(2), "{output:?}");
    let errors = stderr(&output);
    assert!(
        errors.contains("unrecognized subcommand 'frobnicate'"),
        "{errors}"
    );
    assert!(errors.contains("Usage: tools <COMMAND>"), "{errors}");
    assert_eq!(stdout(&output), "");

    let nothing = tools(&[]);
    assert_eq!(nothing.status.code(), Some(2), "{nothing:?}");
    assert!(stderr(&nothing).contains("Usage: tools <COMMAND>"));

    for args in [
        &["check"][..],
        &["check", "--fly", "a.map"],
        &["render", "a.map", "-o", "v.png"],
        &["render", "a.map", "--at", "1,2", "-o", "v.png"],
        &["art", "--match", "wall"],
        &["demo", "0", "--route", "wait:1", "-o", "x.dem"],
        &[
            "demo",
            "1",
            "--route",
            "wait:1",
            "--route-file",
            "r",
            "-o",
            "x.dem",
        ],
        &["bench", "--cycles", "fast"],
        &["exe", "extra"],
    ] {
        let output = tools(args);
        assert_eq!(output.status.code(), Some(2), "tools {args:?}: {output:?}");
        let errors = stderr(&output);
        assert!(errors.starts_with("error: "), "tools {args:?}: {errors}");
        assert!(errors.contains("try '--help'"), "tools {args:?}: {errors}");
    }
}

#[test]
fn check_shows_the_line_and_a_caret_under_each_problem() {
    let unknown = fixture("unknown_char.map").display().to_string();
    let rows = fixture("rows_differ.map").display().to_string();
    let output = tools(&["check", &unknown, &rows]);
    assert_eq!(output.status.code(), Some(1), "{output:?}");
    let errors = stderr(&output);
    // Line 2 is `1^?1`: the caret stands under the third character, the `?`.
    let unknown_block =
        format!("{unknown}:2:3: unknown map character `?`\n  |\n2 | 1^?1\n  |   ^\n");
    // Line 3 is `1..1`, one cell short: the caret stands just after its end, column 5.
    let rows_block = format!(
        "{rows}:3:5: this row has 4 cells but the first row (line 1) has 5\n  |\n3 | 1..1\n  |     ^\n"
    );
    assert!(errors.contains(&unknown_block), "{errors}");
    assert!(errors.contains(&rows_block), "{errors}");
    assert!(
        errors.ends_with("tools check: 2 problem(s) found\n"),
        "{errors}"
    );
}

#[test]
fn song_reports_each_score_or_its_problems() {
    let title = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/music/title.song");
    let output = tools(&["song", title]);
    assert!(output.status.success(), "{output:?}");
    let report = stdout(&output);
    assert!(
        report.starts_with(&format!(
            "{title}: ok, `Magic Rays`, 6 voices, a loop of 32.0 s"
        )),
        "{report}"
    );
    assert!(
        report.contains("first notes 439.99 Hz, 523.44 Hz, 659.23 Hz"),
        "{report}"
    );

    let dir = scratch("cli_song");
    let bad = dir.join("bad.song");
    std::fs::write(&bad, "tempo: 120\nvoice: lead flute\na4 q4\n").unwrap();
    let bad = bad.display().to_string();
    let output = tools(&["song", title, &bad]);
    assert_eq!(output.status.code(), Some(1), "{output:?}");
    assert_eq!(
        stderr(&output),
        format!(
            "{bad}:3: `q4` is not a note (c, d, e, f, g, a, b or r)\n\
             tools song: 1 score(s) with problems\n"
        )
    );
}

#[test]
fn pack_shows_the_caret_too() {
    let dir = scratch("cli_pack_caret");
    let map = fixture("two_starts.map").display().to_string();
    let out = dir.join("x.pak").display().to_string();
    let output = tools(&["pack", "-o", &out, &map]);
    assert_eq!(output.status.code(), Some(1), "{output:?}");
    assert!(stderr(&output).contains(&format!(
        "{map}:2:3: a second start (the first is at line 2, column 2)\n  |\n2 | 1^>1\n  |   ^\n"
    )));
}

#[test]
fn check_takes_a_scene_without_a_start_only_when_told() {
    let bench = magic_rays_tools::packer::assets_dir()
        .join("bench")
        .join("bench.map");
    let bench = bench.display().to_string();
    let as_level = tools(&["check", &bench]);
    assert_eq!(as_level.status.code(), Some(1), "{as_level:?}");
    assert!(stderr(&as_level).contains(&format!("{bench}: the map has no start")));
    let as_scene = tools(&["check", "--scene", &bench]);
    assert!(as_scene.status.success(), "{as_scene:?}");
    assert_eq!(
        stdout(&as_scene),
        format!("{bench}: ok, `bench`, 24x24, 0 things, no warnings\n")
    );
    // A scene is still checked: a bad map stays bad.
    let unknown = fixture("unknown_char.map").display().to_string();
    let bad_scene = tools(&["check", &unknown, "--scene"]);
    assert_eq!(bad_scene.status.code(), Some(1), "{bad_scene:?}");
}

#[test]
fn render_and_demo_take_their_documented_arguments() {
    let dir = scratch("cli_render_demo");
    let view = dir.join("view.png").display().to_string();
    let map = fixture("round.map").display().to_string();
    let output = tools(&[
        "render",
        &map,
        "--at",
        "1.5,1.5,0",
        "-o",
        &view,
        "--scale",
        "2",
    ]);
    assert!(output.status.success(), "{output:?}");
    assert_eq!(
        stdout(&output),
        format!("{view}: 640x400 view of {map} written\n")
    );
    assert!(std::fs::metadata(&view).unwrap().len() > 0);

    let demo = dir.join("still.dem").display().to_string();
    let output = tools(&["demo", "1", "--route", "wait:7", "-o", &demo]);
    assert!(output.status.success(), "{output:?}");
    assert!(stdout(&output).starts_with(&format!("wrote {demo}: level 1, 7 tics")));
}

#[test]
fn art_draws_no_progress_bar_when_stderr_is_not_a_terminal() {
    let dir = scratch("cli_art");
    let out = dir.display().to_string();
    let output = tools(&["art", "--out", &out]);
    assert!(output.status.success(), "{output:?}");
    assert_eq!(stderr(&output), "", "progress leaked into a pipe");
    assert!(stdout(&output).starts_with("wrote 145 images under "));
    assert!(dir.join("textures").join("wall1.png").exists());
}
