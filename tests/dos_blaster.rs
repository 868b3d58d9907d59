//! The Sound Blaster's digitised effects in DOSBox-X, heard: the title's attract demo
//! (with `/nomusic`), its sound captured, is silent but where the host's run of the same
//! session says an effect plays, and loud within a couple of tics of each effect's tic (the
//! first of them a shot); with neither card (`sbtype=none`, `oplmode=none`) the effects go
//! to the PC speaker (which DOSBox-X's capture holds too) at the same tics and the game
//! still runs; with `/nosb` they go to the AdLib's effects channel, at the same tics; and the IRQ's vector and the PICs' masks are as they were after the game.
//!
//! The attract demo, not a recording: a recording's 64 KiB block, the pack and the scalers
//! leave no room in DOSBox-X's conventional memory for the sounds' DMA buffer (the set-up
//! then leaves the effects to the next device), and `/play` shows its frames as fast as it
//! can, not at the timer's tics. The attract demo plays at them, with no memory of its own.

mod common;

use std::path::Path;
use std::sync::Mutex;
use std::time::Duration;

use common::{Report, built};
use magic_rays::map::Map;
use magic_rays::pack::Pack;
use magic_rays::session::{Input, Session, TITLE_WAIT_TICS};
use magic_rays::sound::Effect;
use magic_rays_tools::dosbox::{Cycles, scratch_dir};
use magic_rays_tools::dosbox_x::{self, Clock, ClockZero, KeyAction, KeyEvent, Request, glfw};

/// A sample louder than this is sound, not silence (the mixer's silence is exactly 0).
const SOUND_LEVEL: f32 = 0.01;
/// How many tics after an effect's tic its sound may start: the frame that plays the tic
/// starts the effect when it ends, and a frame of the fight takes two or three tics at this
/// speed; up to 4 were seen on a quiet host, and 6.2 on one running two test suites (the
/// mixer's samples then run ahead of the emulated time between the sounds that place tic 0
/// again).
const LATE_TICS: f64 = 8.0;
/// How many tics before it: the sound that placed tic 0 in the capture may have been that
/// late itself.
const EARLY_TICS: f64 = 3.0;
/// The emulated PC: a Sound Blaster 16 (`BLASTER=A220 I7 D1 H5 T6`) with its OPL.
const WITH_BLASTER: [(&str, &str); 2] = [("sblaster.sbtype", "sb16"), ("sblaster.oplmode", "opl2")];
/// A PC with neither card.
const WITHOUT_CARDS: [(&str, &str); 2] =
    [("sblaster.sbtype", "none"), ("sblaster.oplmode", "none")];
/// Emulated speed: fast enough that a frame of the demo takes about a tic. The capture's
/// samples count emulated time whether or not the host keeps up.
const CYCLES: u32 = 8000;
/// Tics of the demo heard: it starts [`TITLE_WAIT_TICS`] after the title.
const DEMO_TICS: u32 = 20 * 70;
/// Between the keys that quit through the menu (Esc, Up, Enter, Y).
const QUIT_STEP_MS: u32 = 400;

/// Held through each run: one emulator at a time, so that the host keeps up with the
/// emulated time the capture counts.
static ONE_RUN_AT_A_TIME: Mutex<()> = Mutex::new(());

/// One run's result.
struct Heard {
    /// The captured samples (mono) and their rate.
    samples: Vec<f32>,
    rate: u32,
    /// `/probe` before and after the game.
    before: Report,
    after: Report,
}

/// Runs the game with `/nomusic` and `switches` on DOSBox-X with `settings` through the
/// title and
/// [`DEMO_TICS`] of the attract demo, then quits through the menu; its sound captured, with
/// `/probe` before and after it.
fn attract_with_sound(name: &str, settings: &[(&str, &str)], switches: &str) -> Heard {
    let dir = scratch_dir(name).unwrap();
    std::fs::write(dir.join("MAGICRAY.EXE"), &built().bytes).unwrap();
    std::fs::write(
        dir.join("GO.BAT"),
        format!(
            "MAGICRAY.EXE /probe {switches}\r\nCOPY PROBE.TXT BEFORE.TXT\r\n\
             MAGICRAY.EXE /nomusic {switches}\r\nMAGICRAY.EXE /probe\r\n"
        ),
    )
    .unwrap();
    let sound_path = dir.with_extension("f32");
    let mut request = Request::new(&dir, "CALL GO.BAT");
    request.settings = settings
        .iter()
        .map(|&(key, value)| (key.to_owned(), value.to_owned()))
        .collect();
    request.cycles = Cycles::Fixed(CYCLES);
    request.clock = Clock::Emulated;
    // The keys count from the game's mode switch: the probe before it switches no mode.
    request.clock_zero = ClockZero::Video;
    request.sound_out = Some(sound_path.clone());
    request.timeout = Duration::from_secs(300);
    let quit_ms = (TITLE_WAIT_TICS + DEMO_TICS) * 1000 / 70;
    request.keys = [glfw::ESCAPE, glfw::UP, glfw::ENTER, glfw::letter(b'y')]
        .into_iter()
        .enumerate()
        .map(|(step, key)| KeyEvent {
            at_ms: quit_ms + step as u32 * QUIT_STEP_MS,
            key,
            action: KeyAction::Press,
        })
        .collect();
    let outcome = {
        let _one = ONE_RUN_AT_A_TIME
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner());
        dosbox_x::run(&request).unwrap_or_else(|e| panic!("the run failed: {e}"))
    };
    let read = |name: &str| {
        std::fs::read(dir.join(name))
            .unwrap_or_else(|_| panic!("{name} missing; output: {}", outcome.stdout))
    };
    let heard = Heard {
        samples: read_samples(&sound_path),
        rate: outcome.sound_hz.expect("the runner gives the sound's rate"),
        before: Report::parse(&read("BEFORE.TXT")),
        after: Report::parse(&read("PROBE.TXT")),
    };
    assert_eq!(outcome.exit_code, 0, "{}", outcome.stdout);
    let _ = std::fs::remove_dir_all(&dir);
    let _ = std::fs::remove_file(&sound_path);
    heard
}

/// Raw little-endian f32 samples.
fn read_samples(path: &Path) -> Vec<f32> {
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    bytes
        .chunks_exact(4)
        .map(|chunk| f32::from_le_bytes([chunk[0], chunk[1], chunk[2], chunk[3]]))
        .collect()
}

/// The effects the host's run of the session plays, from the title through the first
/// [`DEMO_TICS`] of the attract demo, a tic a frame and no key pressed, each with the tic it
/// comes at (the tics before the frame that made it, plus that frame's one).
fn attract_effects() -> Vec<(u32, Effect)> {
    let pack = Pack::open(&built().pack[..]).unwrap();
    let demo = pack.demo().expect("the pack has the attract demo");
    let mut map = Map::empty(1, 1).unwrap();
    let mut session = Session::new(&pack, &mut map).unwrap();
    let mut effects = Vec::new();
    for tic in 0..TITLE_WAIT_TICS + DEMO_TICS {
        let input = Input {
            tics: 1,
            ..Input::default()
        };
        let outcome = session.frame(&pack, &mut map, Some(&demo), &input).unwrap();
        if let Some(effect) = outcome.sound {
            effects.push((tic + 1, effect));
        }
    }
    effects
}

/// The loudest sample's size in `samples[from..to]` (clamped to the capture).
fn loudest(samples: &[f32], from: usize, to: usize) -> f32 {
    let to = to.min(samples.len());
    samples[from.min(to)..to]
        .iter()
        .fold(0.0f32, |loudest, sample| loudest.max(sample.abs()))
}

/// The sounds in `samples`, as (the tic each starts at, how many tics it lasts), tic 0
/// being sample `tic_zero` and a tic `per_tic` samples: for the failures' messages.
fn sounds_heard(samples: &[f32], tic_zero: f64, per_tic: f64) -> Vec<(f64, f64)> {
    let step = per_tic as usize;
    let mut sounds = Vec::new();
    let mut from = 0;
    while let Some(start) = onset(samples, from) {
        let mut end = start;
        while end < samples.len() && loudest(samples, end, end + step) > SOUND_LEVEL {
            end += step;
        }
        sounds.push((
            (start as f64 - tic_zero) / per_tic,
            (end - start) as f64 / per_tic,
        ));
        from = end;
    }
    sounds
}

/// The first sample louder than [`SOUND_LEVEL`] from `from` on.
fn onset(samples: &[f32], from: usize) -> Option<usize> {
    samples[from..]
        .iter()
        .position(|sample| sample.abs() > SOUND_LEVEL)
        .map(|at| from + at)
}

/// Checks that each of `effects` is heard in `heard` within [`EARLY_TICS`] before its tic
/// and [`LATE_TICS`] after it and, when `silent_between`, that there is silence between
/// them, each lasting as long as `seconds` says; gives back where each was heard (its
/// first sample, and the end of its sound).
fn check_heard_at_their_tics(
    heard: &Heard,
    effects: &[(u32, Effect)],
    seconds: impl Fn(Effect) -> f64,
    silent_between: bool,
) -> Vec<(usize, usize)> {
    // Where tic 0 is in the capture: the first sound is the first effect's, within the
    // couple of tics an effect may come late.
    let samples = &heard.samples;
    let per_tic = f64::from(heard.rate) / 70.0;
    let first = onset(samples, 0).expect("the capture has a sound");
    let mut tic_zero = first as f64 - f64::from(effects[0].0) * per_tic;
    assert!(
        tic_zero > 0.0,
        "the first sound comes before its tic could: {first}"
    );
    let game_start = tic_zero as usize;
    let heard_at = sounds_heard(samples, tic_zero, per_tic);

    // Every effect is loud within a couple of tics of its own tic (the offset found above
    // may be up to that much late itself, so each is looked for from a couple of tics
    // early). Each sound that starts out of silence places tic 0 again for the ones after
    // it: on a loaded host DOSBox-X's mixer makes a percent or so more samples than the
    // emulated time, and the places drift by as much.
    let mut sounding = Vec::new();
    for &(tic, effect) in effects {
        let tic = f64::from(tic);
        let at = |tic: f64| (tic_zero + tic * per_tic).max(0.0) as usize;
        let start = onset(samples, at(tic - EARLY_TICS))
            .unwrap_or_else(|| panic!("{effect:?} at tic {tic} is never heard"));
        let late = (start as f64 - at(tic) as f64) / per_tic;
        assert!(
            (-EARLY_TICS..=LATE_TICS).contains(&late),
            "{effect:?} at tic {tic} starts {late:.1} tics from it\n\
             effects (tic, effect): {effects:?}\nheard (tic, tics long): {heard_at:.1?}"
        );
        if loudest(samples, start.saturating_sub(per_tic as usize), start) <= SOUND_LEVEL {
            tic_zero = start as f64 - tic * per_tic;
        }
        sounding.push((
            start,
            start + (seconds(effect) * f64::from(heard.rate)) as usize,
        ));
    }
    // Silence everywhere else: from the game's start to the first effect, and between the
    // end of each effect's sound (or the next one cutting it off) and the next. (Not for
    // the speaker, whose notes the play loop steps a frame at a time.)
    if !silent_between {
        return sounding;
    }
    let mut quiet_from = game_start;
    for &(start, end) in &sounding {
        let quiet_to = start.saturating_sub(per_tic as usize);
        assert!(
            loudest(samples, quiet_from, quiet_to) <= SOUND_LEVEL,
            "sound between samples {quiet_from} and {quiet_to}, where no effect plays\n\
             effects (tic, effect): {effects:?}\nheard (tic, tics long): {heard_at:.1?}"
        );
        // (The speaker's last note ends with the frame that passes its time, which may be
        // as late as an effect's start.)
        quiet_from = quiet_from.max(end + (LATE_TICS * per_tic) as usize);
    }
    sounding
}

/// The attract demo's effects, checked to include a shot.
fn attract_effects_with_a_shot() -> Vec<(u32, Effect)> {
    let effects = attract_effects();
    assert!(effects.len() >= 3, "the demo plays effects: {effects:?}");
    assert!(
        effects.iter().any(|(_, effect)| *effect == Effect::Shot),
        "the demo fires: {effects:?}"
    );
    effects
}

#[test]
fn each_effect_of_the_attract_demo_sounds_on_the_sound_blaster_at_its_tic() {
    let heard = attract_with_sound("blaster", &WITH_BLASTER, "");
    assert_eq!(
        heard.before.get("effects"),
        "blaster",
        "{}",
        heard.before.text
    );
    let effects = attract_effects_with_a_shot();
    let pack = Pack::open(&built().pack[..]).unwrap();
    pack.digitised().expect("the built pack has its sounds");
    let sounding = check_heard_at_their_tics(
        &heard,
        &effects,
        |effect| {
            let sound = pack.digitised_sound(effect).unwrap();
            f64::from(sound.len) / f64::from(sound.rate)
        },
        true,
    );
    let samples = &heard.samples;
    let per_tic = f64::from(heard.rate) / 70.0;
    // A shot is loud, not a click.
    let shot = effects
        .iter()
        .position(|(_, effect)| *effect == Effect::Shot)
        .unwrap();
    let (shot_start, _) = sounding[shot];
    let shot_peak = loudest(samples, shot_start, shot_start + 3 * per_tic as usize);
    assert!(shot_peak > 0.1, "the shot peaks at {shot_peak}");

    // Everything the game hooked was put back: the IRQ's vector (IRQ 7, vector 0x0F, as
    // DOSBox-X's BLASTER says) and the PICs' masks.
    for key in ["vector_08", "vector_09", "vector_0f", "pic_masks"] {
        assert_eq!(
            heard.before.get(key),
            heard.after.get(key),
            "{key} restored"
        );
    }
    assert_eq!(heard.after.get("blaster_irq"), "7");
}

#[test]
fn without_a_sound_blaster_the_effects_go_to_the_speaker_and_the_game_runs() {
    let heard = attract_with_sound("no-blaster", &WITHOUT_CARDS, "");
    assert_eq!(heard.before.get("blaster"), "none");
    assert_eq!(heard.before.get("adlib"), "no");
    assert_eq!(heard.before.get("effects"), "speaker");
    // DOSBox-X's capture is its mixer's, which holds the PC speaker's channel beside the
    // cards': with neither card the effects are still heard there, on the speaker, at their
    // tics (how long each lasts is the frames' business, not checked).
    let effects = attract_effects_with_a_shot();
    check_heard_at_their_tics(&heard, &effects, |_| 0.0, false);
    for key in ["vector_08", "vector_09", "pic_masks"] {
        assert_eq!(
            heard.before.get(key),
            heard.after.get(key),
            "{key} restored"
        );
    }
}

#[test]
fn with_the_sound_blaster_switched_off_the_effects_sound_on_the_adlib_at_their_tics() {
    let heard = attract_with_sound("adlib-effects", &WITH_BLASTER, "/nosb");
    assert_eq!(heard.before.get("blaster"), "found");
    assert_eq!(heard.before.get("adlib"), "yes");
    assert_eq!(heard.before.get("effects"), "adlib");
    // The effects' notes on the AdLib's ninth channel, at their tics (with `/nomusic` the
    // OPL plays nothing else; its notes ring on as they are released, not checked).
    let effects = attract_effects_with_a_shot();
    check_heard_at_their_tics(&heard, &effects, |_| 0.0, false);
    for key in ["vector_08", "vector_09", "vector_0f", "pic_masks"] {
        assert_eq!(
            heard.before.get(key),
            heard.after.get(key),
            "{key} restored"
        );
    }
}
