//! The keyed playthrough of level 1 on the hardest difficulty, on the host: the key plan
//! `tools/assets/demos/level1-hardest.keys` (a person's keys and how long each is held)
//! reaches the exit, and still does when its key changes land as DOSBox-X lands them: a
//! tic early or late each, a late start, a clock a little fast or slow. The emulator test
//! (tests/dos_playthrough.rs) sends the same plan as key events; this test is why one run
//! there can be trusted to reach the exit.

use magic_rays::controls::Controls;
use magic_rays::pack::Pack;
use magic_rays::things::Difficulty;
use magic_rays_tools::dosbox_x::KeyAction;
use magic_rays_tools::keyplan::{self, Landing, PLAYTHROUGH_SLACK, Plan};
use magic_rays_tools::{autopilot, packer};

fn plan() -> Plan {
    let path = packer::assets_dir()
        .join("demos")
        .join("level1-hardest.keys");
    Plan::parse(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn the_plan_reaches_the_exit_on_the_hardest_difficulty() {
    let bytes = autopilot::pack_for_flying().unwrap();
    let pack = Pack::open(bytes.as_slice()).unwrap();
    let plan = plan();
    let outcome = keyplan::play(
        &pack,
        1,
        Difficulty::Hardest,
        &plan.controls(),
        0,
        &mut String::new(),
    )
    .unwrap();
    let exit = outcome.completed_at.expect("the plan uses the exit");
    assert!(
        exit + 10 >= plan.tics(),
        "the exit comes at the plan's end ({exit} of {} tics)",
        plan.tics()
    );
    assert_eq!(outcome.died_at, None);
    assert!(
        outcome.kills >= 2,
        "the guards in its way are fought: {outcome:?}"
    );
}

#[test]
fn the_plan_still_reaches_the_exit_when_its_keys_land_off_as_in_the_emulator() {
    let bytes = autopilot::pack_for_flying().unwrap();
    let pack = Pack::open(bytes.as_slice()).unwrap();
    let plays =
        keyplan::shifted_plays(&pack, 1, Difficulty::Hardest, &plan(), PLAYTHROUGH_SLACK).unwrap();
    assert_eq!(plays.len() as u32, PLAYTHROUGH_SLACK.trials + 1);
    let lost: Vec<_> = plays
        .iter()
        .filter(|(_, outcome)| outcome.completed_at.is_none())
        .collect();
    assert!(
        lost.is_empty(),
        "plays that did not reach the exit: {lost:#?}"
    );
}

#[test]
fn a_landing_moves_the_key_changes_as_it_says() {
    let plan = Plan::parse("up 10\nwait 20 left 30\n").unwrap();
    let exact = keyplan::control_changes(&plan.controls());
    assert_eq!(exact, [0, 10, 30]);
    let late = Landing {
        delay: 5,
        stretch_per_mille: 100,
        shifts: vec![-1, 2],
    };
    // Starts at 5; changes at 5 + 11 - 1 and 5 + 33 + 2; ends at 5 + 66.
    let controls = plan.controls_landing(&late);
    assert_eq!(keyplan::control_changes(&controls), [5, 15, 40]);
    assert_eq!(controls.len(), 71);
    // A step shifted away to nothing still lasts a tic: the key table latches a tap.
    let squeezed = Landing {
        shifts: vec![25, -25],
        ..Landing::default()
    };
    let controls = plan.controls_landing(&squeezed);
    assert_eq!(keyplan::control_changes(&controls), [0, 35, 36]);
}

#[test]
fn the_key_events_hold_each_key_for_its_steps() {
    let plan = plan();
    let events = plan.key_events(0);
    // Replay the events tic by tic into the set of keys held, as the game's table sees them.
    let mut held: Vec<u16> = Vec::new();
    let mut down = std::collections::BTreeSet::new();
    let mut next = events.iter().peekable();
    for tic in 0..plan.tics() {
        while let Some(event) = next.next_if(|event| event.at_ms <= tic * 1000 / 70) {
            match event.action {
                KeyAction::Down => assert!(down.insert(event.key), "{event:?} twice"),
                KeyAction::Up => assert!(down.remove(&event.key), "{event:?} not down"),
                KeyAction::Press => panic!("plans hold keys: {event:?}"),
            }
        }
        held.push(down.len() as u16);
    }
    assert!(
        next.all(|event| event.action == KeyAction::Up),
        "all let go at the end"
    );
    // Where the plan holds keys, keys are down; where it waits, none are.
    for (tic, (count, controls)) in held.iter().zip(plan.controls()).enumerate() {
        assert_eq!(
            *count > 0,
            controls != Controls::default(),
            "tic {tic}: {count} keys down for {controls:?}"
        );
    }
}

#[test]
fn a_bad_plan_names_its_line() {
    for (text, wanted) in [
        ("up 10\nfly 3\n", "line 2: unknown key \"fly\""),
        ("up ten\n", "line 1: \"ten\" is not a number of tics"),
        ("wait 0\n", "line 1: \"0\" is not a number of tics"),
        ("# a comment\n\nup 5 left\n", "line 3: want [Nx] KEYS TICS"),
        ("0x up 5\n", "line 1: want [Nx] KEYS TICS"),
    ] {
        let error = Plan::parse(text).unwrap_err();
        assert!(error.starts_with(wanted), "{text:?}: {error}");
    }
    let repeated = Plan::parse("3x ctrl 2 wait 5 # three shots\n").unwrap();
    assert_eq!(repeated.steps.len(), 6);
    assert_eq!(repeated.tics(), 21);
}
