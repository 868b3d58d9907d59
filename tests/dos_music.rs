//! The AdLib music in DOSBox-X, heard and timed: the title's song sounds its first notes at
//! their pitches and their times (the sound the emulator made, saved and looked at note by
//! note); without an AdLib, or with `/nomusic`, the title is silent and the game still runs
//! and exits cleanly; with `music = off` in MAGICRAY.CFG it is silent too, and with a low
//! `music_volume` it is much quieter than at full volume; and the timer at 700 Hz still counts its 70 tics a second while the
//! music plays, over a minute of emulated time.

mod common;

use std::path::Path;
use std::sync::Mutex;
use std::time::Duration;

use common::{WAIT_FOR_KEY_COM, built};
use magic_rays::controls::Controls;
use magic_rays::demo::Demo;
use magic_rays::hardware::{MUSIC_PIT_DIVISOR, PIT_CLOCK_HZ, tics_in_pit_counts};
use magic_rays::music::level_song;
use magic_rays::pack::Pack;
use magic_rays_tools::dosbox::{Cycles, scratch_dir};
use magic_rays_tools::dosbox_x::{self, Clock, KeyAction, KeyEvent, Request, glfw};
use magic_rays_tools::music::{SoundedNote, opening_notes};

/// The notes of the title's song checked: the lead's first bars, which it plays alone.
const NOTES_CHECKED: usize = 8;
/// The emulated PC's sound: a Sound Blaster 16 with an OPL2 at 0x388.
const WITH_ADLIB: [(&str, &str); 2] = [("sblaster.sbtype", "sb16"), ("sblaster.oplmode", "opl2")];
/// A PC with neither card.
const WITHOUT_CARDS: [(&str, &str); 2] =
    [("sblaster.sbtype", "none"), ("sblaster.oplmode", "none")];
/// The emulated speed of the minute's run: 4000 cycles a millisecond, which the host keeps
/// up with.
const MINUTE_CYCLES: u32 = 4000;
/// How far a minute of the PIT's time, by the line through the taps, may be from 4200 tics.
/// The game's count is exact by the PIT (`TimerClock`, and `tests/core_music.rs` to the tic);
/// what this run measures it by is not. The mixer's clock is timed against the PIT by the
/// song's loop (to 0.0004%), but the taps land by that clock as the runner hands them over,
/// and their line came out 1.0 and 1.9 tics over 4200 in two runs here (the ten-interrupt
/// tic of before, 4198.9 by the PIT, would read about the same): so this bounds what the
/// emulator can show, two tics. A timer that lost one interrupt in 1000 (4195.8) or counted
/// nine interrupts a tic (4665) is outside.
const MINUTE_SLACK_TICS: f64 = 2.0;
/// The minute's taps of Right: the first this long after the start, then one every
/// [`TAP_EVERY_MS`], [`TAPS`] more, the last a minute after the first.
const FIRST_TAP_MS: u32 = 4_000;
const TAP_EVERY_MS: u32 = 2_000;
const TAPS: u32 = 30;
/// A sample louder than this is sound, not silence (the mixer's silence is exactly 0).
const SOUND_LEVEL: f32 = 0.002;

/// Held through each run: one emulator at a time, so that the host keeps up with the
/// minute's run (whose clock runs fast on a host that falls behind).
static ONE_RUN_AT_A_TIME: Mutex<()> = Mutex::new(());

/// How long a program that waits for a key runs after the game: the game's end and that
/// program's key this far apart.
const AFTER_MS: u32 = 3000;
/// Between the keys that quit through the menu (Esc, Up, Enter, Y).
const QUIT_STEP_MS: u32 = 400;
/// From Esc to the game's end through the menu: three more keys.
const QUIT_MS: u32 = 3 * QUIT_STEP_MS;

/// Runs `MAGICRAY args` on DOSBox-X with `settings`, quit through the menu from Esc at
/// `esc_ms` emulated milliseconds after the start, and gives back the sound it made. The game's exit code must
/// be 0, unless `then_wait`: then a program that waits [`AFTER_MS`] for a key runs after it
/// (and its exit code is the run's: DOSBox-X's `IF ERRORLEVEL` in a batch file called from
/// another was seen true after a program that exited with 0).
fn run_with_sound(
    name: &str,
    args: &str,
    settings: &[(&str, &str)],
    esc_ms: u32,
    then_wait: bool,
) -> (Vec<f32>, u32) {
    run_with_options(name, args, settings, None, esc_ms, then_wait)
}

/// [`run_with_sound`], with `config` as MAGICRAY.CFG when given.
fn run_with_options(
    name: &str,
    args: &str,
    settings: &[(&str, &str)],
    config: Option<&str>,
    esc_ms: u32,
    then_wait: bool,
) -> (Vec<f32>, u32) {
    let dir = scratch_dir(name).unwrap();
    std::fs::write(dir.join("MAGICRAY.EXE"), &built().bytes).unwrap();
    if let Some(config) = config {
        std::fs::write(dir.join("MAGICRAY.CFG"), config).unwrap();
    }
    std::fs::write(dir.join("WAIT.COM"), WAIT_FOR_KEY_COM).unwrap();
    std::fs::write(
        dir.join("GO.BAT"),
        format!("MAGICRAY.EXE {args}\r\nWAIT.COM\r\n"),
    )
    .unwrap();
    let sound_path = dir.with_extension("f32");
    let command = if then_wait {
        "CALL GO.BAT".to_owned()
    } else {
        format!("MAGICRAY.EXE {args}")
    };
    let mut request = Request::new(&dir, command);
    request.settings = settings
        .iter()
        .map(|&(key, value)| (key.to_owned(), value.to_owned()))
        .collect();
    request.clock = Clock::Emulated;
    request.sound_out = Some(sound_path.clone());
    request.timeout = Duration::from_secs(240);
    // Esc opens the menu (at the title as in play): Up to Quit, Enter, Y end the game
    // QUIT_MS after it.
    let mut keys: Vec<(u32, u16)> = [glfw::ESCAPE, glfw::UP, glfw::ENTER, glfw::letter(b'y')]
        .into_iter()
        .enumerate()
        .map(|(step, key)| (esc_ms + step as u32 * QUIT_STEP_MS, key))
        .collect();
    if then_wait {
        keys.push((esc_ms + QUIT_MS + AFTER_MS, glfw::ESCAPE));
    }
    request.keys = keys
        .into_iter()
        .map(|(at_ms, key)| KeyEvent {
            at_ms,
            key,
            action: KeyAction::Press,
        })
        .collect();
    let outcome = {
        let _one = ONE_RUN_AT_A_TIME
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner());
        dosbox_x::run(&request).unwrap_or_else(|e| panic!("MAGICRAY {args}: {e}"))
    };
    if !then_wait {
        assert_eq!(outcome.exit_code, 0, "MAGICRAY {args}: {}", outcome.stdout);
    }
    let samples = read_samples(&sound_path);
    let hz = outcome.sound_hz.expect("the runner gives the sound's rate");
    let _ = std::fs::remove_dir_all(&dir);
    let _ = std::fs::remove_file(&sound_path);
    (samples, hz)
}

/// Raw little-endian f32 samples.
fn read_samples(path: &Path) -> Vec<f32> {
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    bytes
        .chunks_exact(4)
        .map(|chunk| f32::from_le_bytes([chunk[0], chunk[1], chunk[2], chunk[3]]))
        .collect()
}

/// The strength of `hz` in `samples` (taken at `rate`), by Goertzel's recurrence, per sample.
fn goertzel(samples: &[f32], rate: u32, hz: f64) -> f64 {
    let coefficient = 2.0 * (2.0 * std::f64::consts::PI * hz / f64::from(rate)).cos();
    let (mut previous, mut before) = (0.0f64, 0.0f64);
    for &sample in samples {
        let next = f64::from(sample) + coefficient * previous - before;
        before = previous;
        previous = next;
    }
    let power = previous * previous + before * before - coefficient * previous * before;
    power.sqrt() / samples.len() as f64
}

/// The strongest frequency of `samples` between `low` and `high` Hz, in steps of 0.5 Hz.
fn peak(samples: &[f32], rate: u32, low: f64, high: f64) -> (f64, f64) {
    let mut best = (low, 0.0);
    let mut hz = low;
    while hz <= high {
        let strength = goertzel(samples, rate, hz);
        if strength > best.1 {
            best = (hz, strength);
        }
        hz += 0.5;
    }
    best
}

/// The title song's opening notes, from the pack inside the EXE that ran.
fn title_notes() -> Vec<SoundedNote> {
    let pack = Pack::open(built().pack.as_slice()).expect("the built pack opens");
    let song = pack.song(0).expect("the pack has a title song");
    opening_notes(&song, NOTES_CHECKED + 1)
}

#[test]
fn the_title_music_plays_its_first_notes_at_their_pitches() {
    let notes = title_notes();
    assert!(
        notes.iter().all(|note| note.channel == notes[0].channel),
        "the opening notes are the lead's alone: {notes:?}"
    );
    let esc_ms = 6000;
    let (samples, rate) = run_with_sound("music-title", "", &WITH_ADLIB, esc_ms, true);
    let onset = samples
        .iter()
        .position(|sample| sample.abs() > SOUND_LEVEL)
        .expect("the title screen made a sound");
    let seconds_of =
        |ticks: u32| f64::from(ticks) * f64::from(MUSIC_PIT_DIVISOR) / f64::from(PIT_CLOCK_HZ);
    let mut heard = Vec::new();
    for pair in notes.windows(2).take(NOTES_CHECKED) {
        let (note, next) = (&pair[0], &pair[1]);
        let length = seconds_of(next.tick - note.tick);
        // The middle of the note: clear of its attack and of the next note's.
        let from = onset + ((seconds_of(note.tick) + 0.2 * length) * f64::from(rate)) as usize;
        let to = onset + ((seconds_of(note.tick) + 0.8 * length) * f64::from(rate)) as usize;
        assert!(to <= samples.len(), "the sound stops before note {note:?}");
        let window = &samples[from..to];
        let expected = f64::from(note.millihertz) / 1000.0;
        // Half an octave each way: the note's neighbours, not its overtones.
        let (found, strength) = peak(window, rate, expected / 1.414, expected * 1.414);
        let floor = goertzel(window, rate, expected * 1.2);
        heard.push((expected, found, strength, floor));
    }
    // Quitting silenced the AdLib: a second after the game's end its notes have died away,
    // while the program after the game waits.
    let at = |ms: u32| (u64::from(ms) * u64::from(rate) / 1000) as usize;
    let after = &samples[at(esc_ms + QUIT_MS + 1000).min(samples.len())
        ..at(esc_ms + QUIT_MS + AFTER_MS - 200).min(samples.len())];
    assert!(
        after.len() as u32 > rate,
        "the sound after the game lasted {} samples",
        after.len()
    );
    let loudest_after = after
        .iter()
        .fold(0.0f32, |most, sample| most.max(sample.abs()));
    assert!(
        loudest_after <= SOUND_LEVEL,
        "the music went on after the game's exit: a sample of {loudest_after}"
    );
    eprintln!("the title's notes (expected, heard, strength, off-note): {heard:.4?}");
    for &(expected, found, strength, floor) in &heard {
        // A quarter of a semitone is 1.5%.
        assert!(
            (found / expected - 1.0).abs() < 0.015,
            "a note of {expected:.1} Hz was heard at {found:.1} Hz; all (expected, heard, \
             strength, off-note): {heard:.4?}"
        );
        assert!(
            strength > 4.0 * floor,
            "the note of {expected:.1} Hz stands out: {heard:.4?}"
        );
    }
}

#[test]
fn without_an_adlib_or_with_nomusic_the_title_is_silent_and_the_game_runs() {
    for (name, args, settings) in [
        ("music-none", "", &WITHOUT_CARDS),
        ("music-off", "/nomusic", &WITH_ADLIB),
    ] {
        let (samples, rate) = run_with_sound(name, args, settings, 3000, false);
        assert!(
            samples.len() as u32 > 2 * rate,
            "{args} {settings:?}: the run lasted its three seconds"
        );
        let loudest = samples
            .iter()
            .fold(0.0f32, |most, sample| most.max(sample.abs()));
        assert!(
            loudest <= SOUND_LEVEL,
            "{args} {settings:?}: the title is silent, but a sample reached {loudest}"
        );
    }
}

/// The root mean square of `samples`.
fn rms(samples: &[f32]) -> f64 {
    let sum: f64 = samples.iter().map(|&s| f64::from(s) * f64::from(s)).sum();
    (sum / samples.len().max(1) as f64).sqrt()
}

#[test]
fn the_options_music_switch_silences_the_title_and_its_volume_makes_it_quieter() {
    // The same window of the title's song in each run: from 1 s to 3.5 s after the start.
    let window = |samples: &[f32], rate: u32| {
        let at = |ms: u32| ((u64::from(ms) * u64::from(rate) / 1000) as usize).min(samples.len());
        let (from, to) = (at(1000), at(3500));
        assert!(to - from > rate as usize, "the run lasted into the window");
        rms(&samples[from..to])
    };
    let mut heard = Vec::new();
    for (name, config) in [
        ("music-full", "music_volume = 15\r\n"),
        ("music-low", "music_volume = 5\r\n"),
        ("music-cfg-off", "music = off\r\n"),
    ] {
        let (samples, rate) = run_with_options(name, "", &WITH_ADLIB, Some(config), 4000, false);
        let loudest = samples
            .iter()
            .fold(0.0f32, |most, sample| most.max(sample.abs()));
        heard.push((name, window(&samples, rate), loudest));
    }
    eprintln!("(run, RMS from 1 s to 3.5 s, loudest sample): {heard:?}");
    let (full, low, off) = (heard[0], heard[1], heard[2]);
    assert!(
        full.2 > SOUND_LEVEL,
        "at full volume the title plays: {heard:?}"
    );
    assert!(low.2 > SOUND_LEVEL, "at volume 5 it still plays: {heard:?}");
    // Ten steps of 3 dB down: the levels a tenth or less (30 dB is a 31.6th).
    assert!(
        low.1 < full.1 / 10.0,
        "volume 5 is much quieter than 15: {heard:?}"
    );
    assert!(
        off.2 <= SOUND_LEVEL,
        "`music = off` leaves the title silent: {heard:?}"
    );
}

/// The first tic of each tap of Right in `demo`: where a run of tics turning right begins.
fn tap_starts(demo: &Demo<&[u8]>) -> Vec<u32> {
    let turning = |tic: u32| {
        let controls: Controls = demo.controls(tic);
        controls.turn_right
    };
    (0..demo.tics())
        .filter(|&tic| turning(tic) && (tic == 0 || !turning(tic - 1)))
        .collect()
}

/// The slope of the least-squares line through `points` (x, y).
fn slope(points: &[(f64, f64)]) -> f64 {
    let n = points.len() as f64;
    let (mean_x, mean_y) = points.iter().fold((0.0, 0.0), |(x, y), point| {
        (x + point.0 / n, y + point.1 / n)
    });
    let (covariance, variance) = points.iter().fold((0.0, 0.0), |(c, v), &(x, y)| {
        (
            c + (x - mean_x) * (y - mean_y),
            v + (x - mean_x) * (x - mean_x),
        )
    });
    covariance / variance
}

/// Bins of the sound's loudness a second, for timing the song's loop.
const LOUDNESS_BINS_HZ: u32 = 1000;
/// The stretches of the loop compared with their repeats: this long, one this far after
/// the other, as many as the capture holds.
const LOOP_WINDOW_S: f64 = 8.0;
const LOOP_WINDOW_EVERY_S: f64 = 4.0;
/// How far a repeat is looked for either side of where the PIT puts it: 0.4%.
const LOOP_SEARCH: f64 = 0.004;
/// A stretch's best match must be at least this correlated (the song's own repeats reach
/// 0.8 to 0.9; its neighbours' lags about half that).
const LOOP_MATCH: f64 = 0.6;

/// How long a second of the PIT's time is in the emulated clock's seconds (the mixer's
/// samples, at `rate`), from level 1's song in `samples`. The music player steps the song at
/// every timer interrupt, so its loop, `loop_ticks` interrupts of 1705 PIT counts, repeats
/// the same sound after exactly that long in the PIT's time: each stretch of the loop's
/// loudness (1 ms bins) is matched with the stretch a loop later by the best correlation,
/// and the loop's length in the clock's seconds, averaged over the stretches, against its
/// length in the PIT's gives the ratio.
fn clock_seconds_per_pit_second(samples: &[f32], rate: u32) -> f64 {
    let pack = Pack::open(built().pack.as_slice()).expect("the built pack opens");
    let index = level_song(1, pack.song_count()).expect("the pack has a song for level 1");
    let song = pack.song(index).expect("level 1's song opens");
    let pit_seconds =
        |ticks: u32| f64::from(ticks) * f64::from(MUSIC_PIT_DIVISOR) / f64::from(PIT_CLOCK_HZ);
    let header = song.header();
    let loop_pit_s = pit_seconds(header.loop_ticks);
    let before_loop_s = pit_seconds(
        (0..header.loop_from)
            .map(|event| u32::from(song.event(event).delay))
            .sum(),
    );
    let per_bin = (rate / LOUDNESS_BINS_HZ) as usize;
    let loudness: Vec<f64> = samples
        .chunks_exact(per_bin)
        .map(|bin| {
            bin.iter()
                .map(|&x| f64::from(x) * f64::from(x))
                .sum::<f64>()
                .sqrt()
        })
        .collect();
    let bins_hz = f64::from(LOUDNESS_BINS_HZ);
    let onset = loudness
        .iter()
        .position(|&level| level > f64::from(SOUND_LEVEL))
        .expect("the level's song was heard");
    let window = (LOOP_WINDOW_S * bins_hz) as usize;
    let nominal = loop_pit_s * bins_hz;
    let (low, high) = (
        (nominal * (1.0 - LOOP_SEARCH)) as usize,
        (nominal * (1.0 + LOOP_SEARCH)) as usize,
    );
    let correlation = |from: usize, lag: usize| {
        let (a, b) = (
            &loudness[from..from + window],
            &loudness[from + lag..from + lag + window],
        );
        let mean = |x: &[f64]| x.iter().sum::<f64>() / x.len() as f64;
        let (mean_a, mean_b) = (mean(a), mean(b));
        let (mut ab, mut aa, mut bb) = (0.0, 0.0, 0.0);
        for (&x, &y) in a.iter().zip(b) {
            ab += (x - mean_a) * (y - mean_b);
            aa += (x - mean_a) * (x - mean_a);
            bb += (y - mean_b) * (y - mean_b);
        }
        ab / (aa * bb).sqrt()
    };
    // Stretches inside the loop: past the part before it, and a second more.
    let first = onset + ((before_loop_s + 1.0) * bins_hz) as usize;
    let mut loops_clock_s = Vec::new();
    let mut from = first;
    while from + high + window < loudness.len() {
        let scores: Vec<f64> = (low..=high).map(|lag| correlation(from, lag)).collect();
        let best = (0..scores.len())
            .max_by(|&x, &y| scores[x].total_cmp(&scores[y]))
            .expect("lags were tried");
        assert!(
            scores[best] > LOOP_MATCH && best > 0 && best + 1 < scores.len(),
            "the song's loop repeats in the capture {} s in: best lag {} bins (the PIT's \
             {nominal:.1}), correlation {:.3}",
            (from - onset) / LOUDNESS_BINS_HZ as usize,
            low + best,
            scores[best]
        );
        // The peak between bins: the parabola through the best lag and its neighbours.
        let (before, at, after) = (scores[best - 1], scores[best], scores[best + 1]);
        let shift = 0.5 * (before - after) / (before - 2.0 * at + after);
        loops_clock_s.push(((low + best) as f64 + shift) / bins_hz);
        from += (LOOP_WINDOW_EVERY_S * bins_hz) as usize;
    }
    assert!(
        !loops_clock_s.is_empty(),
        "the capture ({} s) holds a loop of {loop_pit_s:.1} s and its repeat",
        loudness.len() / LOUDNESS_BINS_HZ as usize
    );
    eprintln!("the loop of {loop_pit_s:.4} s of the PIT lasts, by the clock: {loops_clock_s:.4?}");
    loops_clock_s.iter().sum::<f64>() / loops_clock_s.len() as f64 / loop_pit_s
}

#[test]
fn a_minute_of_play_with_music_is_4200_tics() {
    let dir = scratch_dir("music-minute").unwrap();
    std::fs::write(dir.join("MAGICRAY.EXE"), &built().bytes).unwrap();
    let mut request = Request::new(&dir, "MAGICRAY.EXE /record RUN.DEM");
    request.settings = WITH_ADLIB
        .iter()
        .map(|&(key, value)| (key.to_owned(), value.to_owned()))
        .collect();
    // Slow enough that the host keeps up: a host that falls behind has the mixer make more
    // samples than emulated time, and the clock that counts them runs fast (seen at 30000:
    // 2% and 4% too few tics).
    request.cycles = Cycles::Fixed(MINUTE_CYCLES);
    request.clock = Clock::Emulated;
    let sound_path = dir.with_extension("f32");
    request.sound_out = Some(sound_path.clone());
    request.timeout = Duration::from_secs(400);
    let taps: Vec<u32> = (0..=TAPS)
        .map(|tap| FIRST_TAP_MS + tap * TAP_EVERY_MS)
        .collect();
    request.keys = taps
        .iter()
        .map(|&at_ms| KeyEvent {
            at_ms,
            key: glfw::RIGHT,
            action: KeyAction::Press,
        })
        .collect();
    request.keys.push(KeyEvent {
        at_ms: taps[taps.len() - 1] + 1_000,
        key: glfw::ESCAPE,
        action: KeyAction::Press,
    });
    let outcome = {
        let _one = ONE_RUN_AT_A_TIME
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner());
        dosbox_x::run(&request).unwrap_or_else(|e| panic!("the minute's run: {e}"))
    };
    assert_eq!(outcome.exit_code, 0, "{}", outcome.stdout);
    let bytes = std::fs::read(dir.join("RUN.DEM")).expect("the run was recorded");
    let demo = Demo::open(bytes.as_slice()).expect("the recording opens");
    let starts = tap_starts(&demo);
    assert_eq!(
        starts.len(),
        taps.len(),
        "every tap was recorded: {starts:?}"
    );
    let points: Vec<(f64, f64)> = taps
        .iter()
        .zip(&starts)
        .map(|(&ms, &tic)| (f64::from(ms), f64::from(tic)))
        .collect();
    // Tics a minute of the emulated clock: the line through every tap, which averages out
    // the frame each tap waits for and the emulated clock's steps.
    let per_clock_minute = slope(&points) * 60_000.0;
    let first_to_last = starts[starts.len() - 1] - starts[0];
    // That clock counts the mixer's samples, which runs a little off the emulator's PIT
    // (0.06% to 0.09% fast in this test's runs: 2.5 to 4 tics a minute). The level's song
    // times it against the PIT: its loop lasts `loop_ticks` interrupts of the PIT, and the
    // sound repeats after that many of the mixer's samples.
    let samples = read_samples(&sound_path);
    let rate = outcome.sound_hz.expect("the runner gives the sound's rate");
    let clock_per_pit = clock_seconds_per_pit_second(&samples, rate);
    let per_minute = per_clock_minute * clock_per_pit;
    // The game counts its tics by the PIT's time (`TimerClock`): 60 s of it are 4200.
    let expected = tics_in_pit_counts(60 * u64::from(PIT_CLOCK_HZ)) as f64;
    eprintln!(
        "a minute of the emulated clock: {per_clock_minute:.2} tics by {} taps, \
         {first_to_last} from the first to the last; the PIT's second is {clock_per_pit:.6} \
         of the clock's, so a minute of the PIT is {per_minute:.2} tics (expected {expected})",
        taps.len()
    );
    assert!(
        (per_minute - expected).abs() <= MINUTE_SLACK_TICS,
        "a minute of the PIT's time made {per_minute:.2} tics, not {expected}"
    );
    let _ = std::fs::remove_file(&sound_path);
    let _ = std::fs::remove_dir_all(&dir);
}
