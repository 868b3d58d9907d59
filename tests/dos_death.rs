//! A fight lost, in DOSBox: a demo at the hardest difficulty walks to the guard room's door,
//! opens it and stands there without firing; the guards notice the player, shoot him dead
//! and the view turns red. `/play` must give the host's frame hashes (the enemies' shots, the
//! player's wounds and death, drawn with the status bar) and end in the same state: health 0,
//! the session in its `Died` phase.

mod common;

use common::{Report, built, file};
use magic_rays::controls::Controls;
use magic_rays::demo::{self, Demo};
use magic_rays::pack::Pack;
use magic_rays::session::Phase;
use magic_rays::things::Difficulty;
use magic_rays_tools::autopilot::{self, Step};
use magic_rays_tools::dosbox::{self, Run};
use magic_rays_tools::soak::play_on_host;

/// The demo: the autopilot's way to the guard room's door up to its press of Space, then
/// standing still long enough to be killed.
fn standing_in_the_door() -> Vec<u8> {
    let pack_bytes = autopilot::pack_for_flying().unwrap();
    let pack = Pack::open(pack_bytes.as_slice()).unwrap();
    let route = [Step::WalkTo(tiles(21, 2), tiles(7, 2)), Step::Use(11, 3)];
    let flight = autopilot::fly(&pack, 1, Difficulty::Hardest, &route).unwrap();
    let pressed = flight
        .controls
        .iter()
        .position(|controls| controls.use_action)
        .expect("the door is used");
    let mut controls: Vec<Controls> = flight.controls[..=pressed].to_vec();
    controls.extend(std::iter::repeat_n(Controls::default(), 20 * 70));
    let mut bytes = demo::header(1, Difficulty::Hardest, controls.len() as u32).to_vec();
    bytes.extend(controls.iter().flat_map(Controls::to_bytes));
    bytes
}

fn tiles(halves: i32, per: i32) -> magic_rays::fixed::Fixed {
    magic_rays::fixed::Fixed::from_ratio(halves, per)
}

#[test]
fn guards_kill_a_player_who_does_not_fight_back_the_same_in_dos_as_on_the_host() {
    let demo_bytes = standing_in_the_door();
    let (host_lines, session) = play_on_host(&built().pack, &demo_bytes).unwrap();
    assert_eq!(
        session.phase(),
        Phase::Died,
        "the guards killed him on the host"
    );
    assert_eq!(session.world.health, 0);
    let demo = Demo::open(&demo_bytes[..]).unwrap();
    assert!(
        session.game.tics < demo.tics(),
        "the demo ended with his death"
    );

    let mut run = Run::new("MAGICRAY.EXE", built().bytes.clone(), "/play DEATH.DEM");
    run.files.push(("DEATH.DEM".into(), demo_bytes.clone()));
    run.timeout = std::time::Duration::from_secs(120);
    let outcome = dosbox::run(&run).unwrap_or_else(|e| panic!("the demo's run failed {e}"));
    assert_eq!(outcome.exit_code, 0, "{}", outcome.stdout);
    let text = String::from_utf8_lossy(file(&outcome, "PLAY.TXT")).into_owned();
    let dos_lines: Vec<&str> = text
        .lines()
        .filter(|line| line.starts_with("frame "))
        .collect();
    assert!(dos_lines.len() > 5, "{text}");
    assert_eq!(dos_lines, host_lines, "frame hashes, DOS vs host");
    let report = Report::parse(text.as_bytes());
    assert_eq!(report.get("health"), "0", "{text}");
    assert_eq!(
        report.get("phase"),
        (Phase::Died as u8).to_string(),
        "{text}"
    );
    assert_eq!(report.get("game_tics"), session.game.tics.to_string());
}
