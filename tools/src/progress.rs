//! Progress on stderr for the commands that take minutes: `tools soak`, `bench` and `art`;
//! and [`notice`], a line for the user that shows wherever the tools run.
//!
//! [`steps`] is a bar over a command's steps (the art files, the bench's stages);
//! [`during`] shows a spinner with a stage's name and the time it has taken, for one long
//! run with no steps to count (a whole DOSBox session). Both draw on stderr, and only when
//! stderr is a terminal: indicatif hides a bar whose terminal is not one, so piped output, CI
//! logs and test output stay as they were. A command that prints on stdout while its bar is
//! up does it inside [`ProgressBar::suspend`], so that the bar is not torn.

use std::io::Write as _;
use std::time::Duration;

use indicatif::{ProgressBar, ProgressStyle};

/// How often a bar or spinner is redrawn, so that the elapsed time moves during a long step.
const TICK: Duration = Duration::from_millis(125);

/// A bar over `count` steps; its message names the step under way.
pub fn steps(count: u64) -> ProgressBar {
    let bar = ProgressBar::new(count);
    bar.set_style(
        ProgressStyle::with_template("{elapsed:>4} [{bar:30}] {pos}/{len} {wide_msg}")
            .expect("the bar's template is valid")
            .progress_chars("=> "),
    );
    bar.enable_steady_tick(TICK);
    bar
}

/// Runs `work` under a spinner that shows `stage` and the time it has taken, then clears
/// the spinner and gives back what `work` returned.
pub fn during<T>(stage: &str, work: impl FnOnce() -> T) -> T {
    let spinner = ProgressBar::new_spinner();
    spinner.set_style(
        ProgressStyle::with_template("{spinner} {msg} ({elapsed})")
            .expect("the spinner's template is valid"),
    );
    spinner.set_message(stage.to_owned());
    spinner.enable_steady_tick(TICK);
    let result = work();
    spinner.finish_and_clear();
    result
}

/// Writes `line` to stderr straight through the file, not through `eprintln!`: the test
/// harness captures `eprintln!` and shows it only for a failed test, and this is for what a
/// plain `cargo test` must show too (which emulator runs the DOS tests, an npm install under
/// way). A tool run from a terminal sees it as any other line on stderr.
pub fn notice(line: &str) {
    let mut stderr = std::io::stderr().lock();
    // A closed stderr leaves nobody to tell.
    let _ = writeln!(stderr, "{line}");
}
