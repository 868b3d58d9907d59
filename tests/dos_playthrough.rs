//! A person's playthrough of level 1 on the hardest difficulty, in DOSBox-X: the keys of
//! `tools/assets/demos/level1-hardest.keys` (which keys are held, and how long) are sent to
//! the emulator as key events while the game records every tic (`/record`); the game must
//! reach the exit, and the host, replaying the recording through the core, must land on the
//! very state DOS reported.
//!
//! The keys are timed by the emulated clock (the mixer's samples) from the game's mode
//! switch, so they land in the game within about a tic of their plan; tools/tests/keyed_playthrough.rs checks on the host that
//! the plan reaches the exit however they land within that slack. When the exit is not
//! reached, the failure says how the keys landed against the plan, to tell a lost fight from
//! an emulator that did not keep time.

mod common;

use common::{Report, built};
use magic_rays::demo::Demo;
use magic_rays::session::Phase;
use magic_rays::things::Difficulty;
use magic_rays_tools::dosbox::scratch_dir;
use magic_rays_tools::dosbox_x::{
    self, Clock, ClockZero, Cycles, KeyAction, KeyEvent, Request, glfw,
};
use magic_rays_tools::keyplan::{self, Plan};
use magic_rays_tools::packer;

/// The emulated speed: slow enough for the host to keep up with the emulated clock (the
/// normal core is used at fixed cycles), fast enough that the game draws a frame a tic or
/// so, as the plan's keys are read once a frame.
const CYCLES: u32 = 12_000;

/// When the plan's first tic is sent, after the game sets its graphics mode: its level
/// starts about 30 ms later, and the first key must not go down before that; the host
/// check allows it up to 8 tics late.
const LEVEL_START_MS: u32 = 70;

fn plan() -> Plan {
    let path = packer::assets_dir()
        .join("demos")
        .join("level1-hardest.keys");
    Plan::parse(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// How the recorded key changes lie against the plan's: how late the first came, and how
/// far each planned change's nearest recorded one strays beyond that (two keys pressed
/// together can land a frame apart, so the recording may hold a change or two more).
fn landing(planned: &[u32], recorded: &[u32]) -> String {
    let (Some(&first_planned), Some(&first_recorded)) = (planned.first(), recorded.first()) else {
        return "no key change was recorded".into();
    };
    let delay = i64::from(first_recorded) - i64::from(first_planned);
    let strays: Vec<i64> = planned
        .iter()
        .map(|&plan| {
            let wanted = i64::from(plan) + delay;
            recorded
                .iter()
                .map(|&record| i64::from(record) - wanted)
                .min_by_key(|stray| stray.abs())
                .unwrap_or(0)
        })
        .collect();
    format!(
        "first key {delay} tics late; the others {} to {} tics off beyond that, the last {}; \
         {} changes recorded for the plan's {}",
        strays.iter().min().unwrap_or(&0),
        strays.iter().max().unwrap_or(&0),
        strays.last().unwrap_or(&0),
        recorded.len(),
        planned.len()
    )
}

#[test]
fn a_person_at_the_keyboard_reaches_the_exit_of_level_one_on_the_hardest_difficulty() {
    let plan = plan();
    let dir = scratch_dir("playthrough").unwrap();
    std::fs::write(dir.join("MAGICRAY.EXE"), &built().bytes).unwrap();
    let mut request = Request::new(&dir, "MAGICRAY.EXE /difficulty hardest /record DEMO.BIN");
    request.cycles = Cycles::Fixed(CYCLES);
    request.clock = Clock::Emulated;
    request.clock_zero = ClockZero::Video;
    request.timeout = std::time::Duration::from_secs(300);
    request.keys = plan.key_events(LEVEL_START_MS);
    // Should the plan go wrong, Esc ends the game soon after its last key.
    let end_ms = LEVEL_START_MS + plan.tics() * 1000 / 70 + 3000;
    request.keys.push(KeyEvent {
        at_ms: end_ms,
        key: glfw::ESCAPE,
        action: KeyAction::Press,
    });
    let outcome = dosbox_x::run(&request).unwrap_or_else(|e| panic!("the run failed: {e}"));
    let read = |name: &str| {
        std::fs::read(dir.join(name))
            .unwrap_or_else(|_| panic!("{name} missing; output: {}", outcome.stdout))
    };
    let demo_bytes = read("DEMO.BIN");
    let state = Report::parse(&read("STATE.TXT"));
    let demo = Demo::open(&demo_bytes[..]).expect("DEMO.BIN is a demo");
    assert_eq!((demo.level(), demo.difficulty()), (1, Difficulty::Hardest));

    // How the keys landed, for the messages below.
    let recorded: Vec<_> = (0..demo.tics()).map(|tic| demo.controls(tic)).collect();
    let landed = landing(
        &keyplan::control_changes(&plan.controls()),
        &keyplan::control_changes(&recorded),
    );

    // The game reached the exit: the recording ends there, in the tally.
    assert_eq!(
        state.get("phase"),
        (Phase::LevelComplete as u8).to_string(),
        "the exit was not reached ({landed}):\n{}",
        state.text
    );

    // The host, replaying what DOS recorded tic by tic, reaches the same exit in the same
    // state.
    let (_, session) = common::replay_from_level_one(Some(Difficulty::Hardest), &recorded);
    assert_eq!(
        session.phase(),
        Phase::LevelComplete,
        "the host's replay ({landed})"
    );
    for (key, host) in [
        ("game_tics", session.game.tics.to_string()),
        ("x", session.game.player.x.0.to_string()),
        ("y", session.game.player.y.0.to_string()),
        ("angle", session.game.player.angle.to_string()),
        ("health", session.world.health.to_string()),
        ("score", session.world.score.to_string()),
    ] {
        assert_eq!(
            state.get(key),
            host,
            "{key}, DOS against the host ({landed})"
        );
    }
    eprintln!("the keys landed so: {landed}");
    let _ = std::fs::remove_dir_all(&dir);
}
