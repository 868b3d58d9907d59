//! `tools soak`: the long run. The game plays a demo of over 100,000 tics in DOSBox, one tic
//! a frame, and must end exactly where the host's replay of the same demo ends, frame hashes
//! included, with its stack canary intact and every interrupt vector as it found it.
//!
//! The demo is flown by the autopilot: `tools/assets/demos/soak.route` is one lap of level
//! 1, flown again and again (doors opening and closing, guards patrolling) until the demo is
//! long enough. The run takes minutes, so it is a command, not part of `cargo test`; its
//! figures are in the README.

use std::time::{Duration, Instant};

use magic_rays::demo::Demo;
use magic_rays::hud::{self, HudArt, Status};
use magic_rays::map::Map;
use magic_rays::mock_vga::MockVga;
use magic_rays::pack::{Pack, PackTextures};
use magic_rays::session::{Input, Session};
use magic_rays::things::Difficulty;

use crate::autopilot::{self, Step};
use crate::dosbox::{self, Cycles, Run};
use crate::emulator::Emulator;
use crate::{exe, progress};

/// The fewest frames the soak plays.
pub const SOAK_FRAMES: usize = 100_000;
/// Frames between two hashes in `PLAY.TXT` (the DOS loop's `PLAY_HASH_INTERVAL`).
const HASH_INTERVAL: u32 = 35;

/// The soak demo: laps of the soak route through level 1 until it holds [`SOAK_FRAMES`] tics.
pub fn soak_demo() -> Result<Vec<u8>, String> {
    let path = crate::packer::assets_dir().join("demos/soak.route");
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let lap = autopilot::parse_route(&text)?;
    let one_lap = autopilot::fly_default(1, Difficulty::Medium, &lap)?
        .controls
        .len()
        .max(1);
    let mut laps = SOAK_FRAMES.div_ceil(one_lap);
    loop {
        let route: Vec<Step> = lap.iter().copied().cycle().take(lap.len() * laps).collect();
        let flight = autopilot::fly_default(1, Difficulty::Medium, &route)?;
        if flight.controls.len() >= SOAK_FRAMES {
            return Ok(flight.demo_bytes(1));
        }
        laps += 1;
    }
}

/// What the host makes of a demo played as `/play` plays it: the `PLAY.TXT` hash lines
/// (`frame N hash=…` every `HASH_INTERVAL` frames, and `next_level_hash=…` when the demo
/// finished its level) and the session at the end. Only the hashed frames are drawn: the view
/// is drawn whole each time, and the status bar is a function of the status alone, so the
/// pixels are those of a run that draws every frame.
pub fn play_on_host(
    pack_bytes: &[u8],
    demo_bytes: &[u8],
) -> Result<(Vec<String>, Session), String> {
    let err = |e: magic_rays::pack::PackError| e.message().to_string();
    let pack = Pack::open(pack_bytes).map_err(err)?;
    let textures = PackTextures::new(&pack).map_err(err)?;
    let mut art = HudArt::new();
    pack.load_hud(&mut art).map_err(err)?;
    let demo = Demo::open(demo_bytes).map_err(|e| e.message().to_string())?;
    let mut map = Map::empty(1, 1).map_err(|_| "no map".to_string())?;
    let mut session = Session::new(&pack, &mut map).map_err(err)?;
    session
        .start_demo(&pack, &mut map, &demo, true)
        .map_err(err)?;
    let mut vga = Box::new(MockVga::new());
    let mut shown: Option<Status> = None;
    let mut draw = |session: &Session, map: &Map, vga: &mut MockVga| {
        session.draw(vga, map, &textures, &art);
        let status = session.status();
        if shown != Some(status) {
            hud::draw_status_bar(vga, &status, &art);
            shown = Some(status);
        }
        vga.hash()
    };
    let mut lines = Vec::new();
    let input = Input {
        tics: 1,
        ..Input::default()
    };
    for frame in 0.. {
        let outcome = session
            .frame(&pack, &mut map, Some(&demo), &input)
            .map_err(err)?;
        if frame % HASH_INTERVAL == 0 {
            let hash = draw(&session, &map, &mut vga);
            lines.push(format!("frame {frame} hash={hash:08x}"));
        }
        if outcome.demo_finished {
            break;
        }
    }
    if session.next_level(&pack, &mut map).map_err(err)? {
        let hash = draw(&session, &map, &mut vga);
        lines.push(format!("next_level_hash={hash:08x}"));
    }
    Ok((lines, session))
}

/// `tools soak`: flies the demo, plays it in DOSBox at full speed, compares with the host.
pub fn cli() -> Result<(), String> {
    let built = exe::build_exe()?;
    let demo = progress::during("autopilot: flying the soak demo", soak_demo)?;
    let tics = Demo::open(&demo[..])
        .map_err(|e| e.message().to_string())?
        .tics();
    println!("soak demo: {tics} tics of level 1");
    let mut run = Run::new("MAGICRAY.EXE", built.bytes.clone(), "/probe");
    run.files.push(("SOAK.DEM".into(), demo.clone()));
    run.after = vec![
        "COPY PROBE.TXT BEFORE.TXT".into(),
        "MAGICRAY.EXE /play SOAK.DEM".into(),
        "MAGICRAY.EXE /probe".into(),
    ];
    run.cycles = Cycles::Max;
    run.timeout = Duration::from_secs(60 * 60);
    let started = Instant::now();
    let outcome = progress::during(
        &format!("DOSBox: playing the {tics}-tic demo at max cycles"),
        || dosbox::run(&run),
    )?;
    let seconds = started.elapsed().as_secs_f64();
    let read = |name: &str| {
        outcome
            .files
            .get(name)
            .map(|bytes| String::from_utf8_lossy(bytes).into_owned())
            .ok_or_else(|| format!("the run wrote no {name}; files: {:?}", outcome.files.keys()))
    };
    let play = read("PLAY.TXT")?;
    let (host_lines, session) = progress::during("host: playing the same demo", || {
        play_on_host(&built.pack, &demo)
    })?;
    let dos_lines: Vec<&str> = play
        .lines()
        .filter(|line| line.starts_with("frame ") || line.starts_with("next_level_hash="))
        .collect();
    let value = |key: &str| {
        play.lines()
            .find_map(|line| line.strip_prefix(key)?.strip_prefix('='))
            .unwrap_or("")
            .to_string()
    };
    let player = session.game.player;
    let mut problems = Vec::new();
    if dos_lines != host_lines {
        let first = dos_lines.iter().zip(&host_lines).position(|(a, b)| a != b);
        problems.push(format!(
            "frame hashes differ ({} in DOS, {} on the host; first difference at line {first:?})",
            dos_lines.len(),
            host_lines.len()
        ));
    }
    for (key, host) in [
        ("game_tics", session.game.tics.to_string()),
        ("x", player.x.0.to_string()),
        ("y", player.y.0.to_string()),
        ("angle", player.angle.to_string()),
        ("score", session.world.score.to_string()),
    ] {
        if value(key) != host {
            problems.push(format!("{key}: DOS {}, host {host}", value(key)));
        }
    }
    if value("stack_canary") != "intact" {
        problems.push("the stack canary was overwritten".into());
    }
    let (before, after) = (read("BEFORE.TXT")?, read("PROBE.TXT")?);
    if before != after {
        problems.push(format!("vectors or video mode changed:\n{before}\n{after}"));
    }
    println!(
        "{} (dynamic core, max cycles): {} frames in {seconds:.0} s ({:.0} frames/s)",
        Emulator::machine_dosbox().name(),
        value("game_tics"),
        f64::from(tics) / seconds
    );
    println!(
        "frame hashes compared: {}; final tic {}, position ({}, {}), angle {}, score {}",
        dos_lines.len(),
        value("game_tics"),
        value("x"),
        value("y"),
        value("angle"),
        value("score")
    );
    println!(
        "stack: canary {}, deepest use {} bytes; vectors before and after: {}",
        value("stack_canary"),
        value("stack_deepest"),
        before.split_whitespace().collect::<Vec<_>>().join(" ")
    );
    if problems.is_empty() {
        println!("soak: pass");
        Ok(())
    } else {
        Err(format!("soak failed:\n{}", problems.join("\n")))
    }
}
