//! Demos and screenshots in DOSBox, checked against the host core.
//!
//! `/play` plays the default level-1 demo one tic a frame and writes the hash of every 35th
//! frame and the final state; the host plays the same demo through the same session code
//! into the mock VGA and must get the same hashes and state, finish level 1 and reach level 2.
//! `/shot` saves the first frame as a BMP, which must open on the host and hold exactly the
//! host's frame and the game's palette.

mod common;

use common::{Report, built, file};
use magic_rays::demo::Demo;
use magic_rays::hud::{self, HudArt};
use magic_rays::map::Map;
use magic_rays::mock_vga::MockVga;
use magic_rays::pack::{Pack, PackTextures};
use magic_rays::session::{Input, Phase, Session};
use magic_rays_tools::dosbox::{self, Run};
use magic_rays_tools::soak::play_on_host;
use magic_rays_tools::{bench, packer};

#[test]
fn the_level_one_demo_plays_the_same_in_dos_and_reaches_level_two() {
    let demo = std::fs::read(packer::assets_dir().join("demos/level1.dem")).unwrap();
    let mut run = Run::new("MAGICRAY.EXE", built().bytes.clone(), "/play LEVEL1.DEM");
    run.files.push(("LEVEL1.DEM".into(), demo.clone()));
    run.after = vec!["MAGICRAY.EXE /probe".into()];
    run.timeout = std::time::Duration::from_secs(120);
    let outcome = dosbox::run(&run).unwrap_or_else(|e| panic!("the demo's run failed {e}"));
    assert_eq!(outcome.exit_code, 0, "{}", outcome.stdout);
    let text = String::from_utf8_lossy(file(&outcome, "PLAY.TXT")).into_owned();
    let report = Report::parse(text.as_bytes());

    let (host_lines, session) = play_on_host(&built().pack, &demo).unwrap();
    let dos_lines: Vec<&str> = text
        .lines()
        .filter(|line| line.starts_with("frame ") || line.starts_with("next_level_hash="))
        .collect();
    assert!(dos_lines.len() > 10, "{text}");
    assert_eq!(dos_lines, host_lines, "frame hashes, DOS vs host");

    // The run finished level 1 and went on to level 2, in both.
    assert_eq!(session.level(), 2);
    assert_eq!(session.phase(), Phase::Playing);
    assert_eq!(report.get("level"), "2");
    assert!(text.contains("next_level_hash="), "{text}");
    let player = session.game.player;
    assert_eq!(report.get("x"), player.x.0.to_string());
    assert_eq!(report.get("y"), player.y.0.to_string());
    assert_eq!(report.get("score"), session.world.score.to_string());
    assert!(
        session.world.score > 0,
        "the demo picks up treasure on the way"
    );
}

#[test]
fn the_timedemo_plays_the_title_demo_as_the_host_does_and_times_its_stages() {
    let demo = std::fs::read(packer::assets_dir().join("demos/level1.dem")).unwrap();
    let (report, text) = bench::run_timedemo(&built().bytes, &demo, dosbox::Cycles::Max)
        .unwrap_or_else(|e| panic!("{e}"));

    // The same frames as the host's replay (the hashes are taken with the clock stopped).
    let (host_lines, session) = play_on_host(&built().pack, &demo).unwrap();
    let dos_lines: Vec<&str> = text
        .lines()
        .filter(|line| line.starts_with("frame ") || line.starts_with("next_level_hash="))
        .collect();
    assert_eq!(dos_lines, host_lines, "frame hashes, DOS vs host");
    let state = Report::parse(text.as_bytes());
    assert_eq!(state.get("level"), session.level().to_string());
    assert_eq!(state.get("score"), session.world.score.to_string());

    // One frame a tic of the demo, every stage timed, the figures agreeing with each other.
    let parsed = Demo::open(&demo[..]).unwrap();
    assert_eq!(report.frames, parsed.tics(), "{text}");
    for (stage, &counts) in bench::STAGES.iter().zip(&report.pit_stages) {
        assert!(counts > 0, "stage {stage} was never timed: {text}");
    }
    let per_tic = u64::from(report.pit_hz) / 70;
    assert!(
        report.pit_total / per_tic.max(1) >= u64::from(report.tics).saturating_sub(1)
            && report.pit_total / per_tic <= u64::from(report.tics) + 1,
        "tics against PIT counts: {text}"
    );
    let fps = f64::from(report.frames) * f64::from(report.pit_hz) / report.pit_total as f64;
    assert!(
        (fps - report.fps_total).abs() < 0.05 * fps,
        "{fps} against {text}"
    );
    assert!(report.fps_worst_second <= report.fps_total + 0.01, "{text}");
}

/// A BMP's palette (as 8-bit RGB) and its pixels top row first, read as the format says.
fn read_bmp(bytes: &[u8]) -> ([u8; 768], Vec<u8>) {
    let u32_at = |at: usize| u32::from_le_bytes(bytes[at..at + 4].try_into().unwrap());
    assert_eq!(&bytes[..2], b"BM");
    assert_eq!(u32_at(2) as usize, bytes.len(), "file size field");
    assert_eq!(u32_at(18), 320);
    assert_eq!(u32_at(22), 200, "bottom-up rows");
    assert_eq!(
        u16::from_le_bytes([bytes[28], bytes[29]]),
        8,
        "8 bits a pixel"
    );
    let pixels_at = u32_at(10) as usize;
    let mut palette = [0u8; 768];
    for i in 0..256 {
        let entry = 54 + i * 4;
        palette[i * 3] = bytes[entry + 2];
        palette[i * 3 + 1] = bytes[entry + 1];
        palette[i * 3 + 2] = bytes[entry];
    }
    let mut pixels = Vec::with_capacity(64000);
    for row in (0..200).rev() {
        let start = pixels_at + row * 320;
        pixels.extend_from_slice(&bytes[start..start + 320]);
    }
    (palette, pixels)
}

#[test]
fn a_screenshot_taken_in_dos_holds_the_frame_and_palette() {
    let outcome = common::run_game("/shot /nosound", &[]);
    assert_eq!(outcome.exit_code, 0, "{}", outcome.stdout);
    let (palette, pixels) = read_bmp(file(&outcome, "SHOT0001.BMP"));

    let pack = Pack::open(&built().pack[..]).unwrap();
    let textures = PackTextures::new(&pack).unwrap();
    let mut art = HudArt::new();
    pack.load_hud(&mut art).unwrap();
    let mut map = Map::empty(1, 1).unwrap();
    let mut session = Session::new(&pack, &mut map).unwrap();
    session.start_game(&pack, &mut map, 1).unwrap();
    let no_demo: Option<&Demo<&[u8]>> = None;
    session
        .frame(&pack, &mut map, no_demo, &Input::default())
        .unwrap();
    let mut vga = Box::new(MockVga::new());
    session.draw(&mut *vga, &map, &textures, &art);
    hud::draw_status_bar(&mut *vga, &session.status(), &art);

    let mut game_palette = [0u8; 768];
    pack.palette(&mut game_palette).unwrap();
    assert_eq!(palette, game_palette);
    let differing = pixels
        .iter()
        .zip(vga.pixels.iter())
        .filter(|(a, b)| a != b)
        .count();
    assert_eq!(differing, 0, "pixels that differ from the host's frame");
}
