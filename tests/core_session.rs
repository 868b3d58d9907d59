//! The session on the host: the title, the attract demo, quitting, finishing a level, the
//! screen between levels and the automap's seen cells.

use magic_rays::controls::Controls;
use magic_rays::demo::Demo;
use magic_rays::map::Map;
use magic_rays::pack::{Pack, PackError};
use magic_rays::session::{Input, Phase, SCREEN_HOLD_TICS, Session, TITLE_WAIT_TICS};
use magic_rays_tools::packer;

fn pack_bytes() -> Vec<u8> {
    packer::default_pack_bytes().expect("the default pack builds")
}

fn demo_bytes() -> Vec<u8> {
    std::fs::read(packer::assets_dir().join("demos/level1.dem")).expect("the level-1 demo")
}

/// A session at the title of `pack`, and its map.
fn title(pack: &Pack<&[u8]>) -> (Map, Session) {
    let mut map = Map::empty(1, 1).unwrap();
    let session = Session::new(pack, &mut map).unwrap();
    (map, session)
}

fn tics(n: u32) -> Input {
    Input {
        tics: n,
        ..Input::default()
    }
}

fn key() -> Input {
    Input {
        key_pressed: true,
        ..Input::default()
    }
}

#[test]
fn the_title_waits_for_a_key_then_plays_the_attract_demo() {
    let bytes = pack_bytes();
    let pack = Pack::open(&bytes[..]).unwrap();
    let demo_file = demo_bytes();
    let demo = Demo::open(&demo_file[..]).unwrap();
    let (mut map, mut session) = title(&pack);
    assert_eq!(session.phase(), Phase::Title);
    session
        .frame(&pack, &mut map, Some(&demo), &tics(TITLE_WAIT_TICS - 1))
        .unwrap();
    assert_eq!(session.phase(), Phase::Title, "not yet");
    session
        .frame(&pack, &mut map, Some(&demo), &tics(1))
        .unwrap();
    session
        .frame(&pack, &mut map, Some(&demo), &tics(1))
        .unwrap();
    assert_eq!(session.phase(), Phase::Demo);
    session.frame(&pack, &mut map, Some(&demo), &key()).unwrap();
    assert_eq!(session.phase(), Phase::Title, "a key ends the demo");
    session.frame(&pack, &mut map, Some(&demo), &key()).unwrap();
    assert_eq!(
        session.phase(),
        Phase::Playing,
        "a key on the title starts the game"
    );
    assert_eq!(session.level(), 1);
}

#[test]
fn a_level_the_pack_lacks_is_named_as_such() {
    let bytes = pack_bytes();
    let pack = Pack::open(&bytes[..]).unwrap();
    let (mut map, mut session) = title(&pack);
    let past_the_last = pack.level_count() as u8 + 1;
    for level in [0, past_the_last] {
        let refused = session.start_game(&pack, &mut map, level);
        assert_eq!(refused, Err(PackError::NoSuchLevel(level)));
    }
    assert_eq!(
        PackError::NoSuchLevel(past_the_last).message(),
        "there is no such level in the pack"
    );
    assert_eq!(
        session.phase(),
        Phase::Title,
        "a refused start changes nothing"
    );
}

#[test]
fn the_frame_that_quits_plays_no_tics() {
    let bytes = pack_bytes();
    let pack = Pack::open(&bytes[..]).unwrap();
    let (mut map, mut session) = title(&pack);
    session.start_game(&pack, &mut map, 1).unwrap();
    let no_demo: Option<&Demo<&[u8]>> = None;
    session.frame(&pack, &mut map, no_demo, &tics(5)).unwrap();
    assert_eq!(session.game.tics, 5);
    let quit = Input {
        controls: Controls {
            quit: true,
            forward: true,
            ..Controls::default()
        },
        tics: 9,
        ..Input::default()
    };
    let outcome = session.frame(&pack, &mut map, no_demo, &quit).unwrap();
    assert!(outcome.quit);
    assert_eq!(session.game.tics, 5, "no tic played in the quitting frame");
}

#[test]
fn finishing_level_one_leads_through_the_screen_to_level_two_with_the_score() {
    let bytes = pack_bytes();
    let pack = Pack::open(&bytes[..]).unwrap();
    let demo_file = demo_bytes();
    let demo = Demo::open(&demo_file[..]).unwrap();
    let (mut map, mut session) = title(&pack);
    session.start_game(&pack, &mut map, 1).unwrap();
    let no_demo: Option<&Demo<&[u8]>> = None;
    // The demo's controls played by hand, as a player would press them.
    for tic in 0..demo.tics() {
        let input = Input {
            controls: demo.controls(tic),
            tics: 1,
            ..Input::default()
        };
        session.frame(&pack, &mut map, no_demo, &input).unwrap();
        if session.phase() != Phase::Playing {
            break;
        }
    }
    assert_eq!(session.phase(), Phase::LevelComplete);
    let score = session.world.score;
    assert!(score > 0);
    assert!(
        session.seen.count() > 20,
        "play marked the cells seen on the way"
    );

    let no_demo: Option<&Demo<&[u8]>> = None;
    session.frame(&pack, &mut map, no_demo, &key()).unwrap();
    assert_eq!(
        session.phase(),
        Phase::LevelComplete,
        "a key too soon is ignored"
    );
    session
        .frame(&pack, &mut map, no_demo, &tics(SCREEN_HOLD_TICS))
        .unwrap();
    session.frame(&pack, &mut map, no_demo, &key()).unwrap();
    assert_eq!(session.phase(), Phase::Playing);
    assert_eq!(session.level(), 2);
    assert_eq!(session.world.score, score, "the score goes on into level 2");
    assert_eq!(session.seen.count(), 0, "a new level starts unseen");
}
