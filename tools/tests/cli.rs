//! The `tools` command line as its users see it: map problems shown as rustc shows its own
//! (the `file:line:column: message` line, then the line and a caret under the column), and
//! no progress bar where stderr is not a terminal.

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
fn art_draws_no_progress_bar_when_stderr_is_not_a_terminal() {
    let dir = scratch("cli_art");
    let out = dir.display().to_string();
    let output = tools(&["art", "--out", &out]);
    assert!(output.status.success(), "{output:?}");
    assert_eq!(stderr(&output), "", "progress leaked into a pipe");
    assert!(stdout(&output).starts_with("wrote 65 images under "));
    assert!(dir.join("textures").join("wall1.png").exists());
}
