//! Key plans: a person's play of a level written down as which keys are held, and for how
//! many tics, so that the very same play can be sent to an emulator as key events and
//! checked on the host through the core.
//!
//! Why: the autopilot ([`crate::autopilot`]) steers by looking at the game's state every
//! tic, which a key schedule sent to DOSBox cannot do: the emulator lands each key event a
//! tic or so early or late, and the game's start-up takes a different time on each run. A
//! plan is what a person at the keyboard does instead, keys held for a while, and a good
//! plan is one that still works when each of its key changes lands a little off. So the
//! host checks a plan not once but under many such landings ([`Plan::controls_landing`]),
//! and the emulator test sends the unshifted plan ([`Plan::key_events`]).
//!
//! # Format
//! A step is the keys held, joined by `+`, then for how many tics (70 a second); `wait N`
//! holds nothing. A line holds one step or more, and `Nx` before them repeats the line's
//! steps N times (`6x ctrl 3 wait 27` fires six shots, one every 30 tics). `#` starts a
//! comment that runs to the end of the line.
//!
//! | key | GLFW key | the game |
//! |-----|----------|----------|
//! | `up`, `down` | Up, Down | walk forward, back |
//! | `left`, `right` | Left, Right | turn |
//! | `sleft`, `sright` | `,`, `.` | strafe |
//! | `shift` | Left Shift | run |
//! | `ctrl` | Left Control | fire |
//! | `space` | Space | use (a door, a push-wall, the exit switch) |
//! | `1` to `4` | 1 to 4 | choose the knife, the pistol, the machine gun, the chain gun |
//!
//! A key held in two steps in a row stays down between them; a key in one step and not the
//! next is released at the step's end.

use std::fmt::Write as _;

use magic_rays::controls::{Controls, KeyTable, scancode};
use magic_rays::pack::Pack;
use magic_rays::things::Difficulty;

use crate::autopilot::Run;
use crate::dosbox_x::{KeyAction, KeyEvent, glfw};

/// The keys a plan can hold: its name, the GLFW code the emulator takes, the scancode the
/// game's keyboard handler sees.
const KEYS: [(&str, u16, u8); 13] = [
    ("up", glfw::UP, scancode::UP),
    ("down", glfw::DOWN, scancode::DOWN),
    ("left", glfw::LEFT, scancode::LEFT),
    ("right", glfw::RIGHT, scancode::RIGHT),
    ("sleft", glfw::COMMA, scancode::COMMA),
    ("sright", glfw::PERIOD, scancode::PERIOD),
    ("shift", glfw::LEFT_SHIFT, scancode::LEFT_SHIFT),
    ("ctrl", glfw::LEFT_CONTROL, scancode::CTRL),
    ("space", glfw::SPACE, scancode::SPACE),
    ("1", glfw::letter(b'1'), scancode::ONE),
    ("2", glfw::letter(b'2'), scancode::ONE + 1),
    ("3", glfw::letter(b'3'), scancode::ONE + 2),
    ("4", glfw::letter(b'4'), scancode::ONE + 3),
];

/// Milliseconds of one tic (70 a second), for turning tics into a key schedule.
const TIC_MS_NUMERATOR: u32 = 1000;
/// The tics of one second.
const TICS_PER_SECOND: u32 = 70;

/// One step of a plan: these keys (bits by index in [`KEYS`]) held for `tics` tics.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Step {
    /// Bit `i` set: the key `KEYS[i]` is held.
    pub keys: u16,
    /// How long, in tics.
    pub tics: u32,
}

/// A person's play: steps in order from the level's first tic.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Plan {
    /// The steps, in order.
    pub steps: Vec<Step>,
}

impl Plan {
    /// Reads a plan in the format of the module's docs; an error names the line.
    pub fn parse(text: &str) -> Result<Self, String> {
        let mut steps = Vec::new();
        for (number, line) in text.lines().enumerate() {
            let at = |message: String| format!("line {}: {message}", number + 1);
            let mut words: Vec<&str> = line
                .split('#')
                .next()
                .unwrap_or("")
                .split_whitespace()
                .collect();
            let Some(&first) = words.first() else {
                continue;
            };
            let mut repeat = 1;
            if let Some(count) = first.strip_suffix('x').and_then(|count| count.parse().ok()) {
                repeat = count;
                words.remove(0);
            }
            if words.is_empty() || !words.len().is_multiple_of(2) || repeat == 0 {
                return Err(at(format!(
                    "want [Nx] KEYS TICS [KEYS TICS ...], not \"{}\"",
                    line.trim()
                )));
            }
            let mut line_steps = Vec::new();
            for pair in words.chunks(2) {
                line_steps.push(Self::step(pair[0], pair[1]).map_err(at)?);
            }
            for _ in 0..repeat {
                steps.extend_from_slice(&line_steps);
            }
        }
        Ok(Self { steps })
    }

    /// One step from its keys (`up+sleft`, `wait`) and its tics.
    fn step(keys_word: &str, tics_word: &str) -> Result<Step, String> {
        let tics: u32 = tics_word
            .parse()
            .ok()
            .filter(|&tics| tics > 0)
            .ok_or_else(|| format!("\"{tics_word}\" is not a number of tics"))?;
        let mut keys = 0u16;
        if keys_word != "wait" {
            for name in keys_word.split('+') {
                let index = KEYS
                    .iter()
                    .position(|&(known, _, _)| known == name)
                    .ok_or_else(|| format!("unknown key \"{name}\""))?;
                keys |= 1 << index;
            }
        }
        Ok(Step { keys, tics })
    }

    /// How many tics the plan lasts.
    pub fn tics(&self) -> u32 {
        self.steps.iter().map(|step| step.tics).sum()
    }

    /// The tics at which each step starts after the first, in order (the times of the key
    /// changes).
    fn boundaries(&self) -> Vec<u32> {
        self.steps
            .iter()
            .scan(0, |at, step| {
                *at += step.tics;
                Some(*at)
            })
            .take(self.steps.len().saturating_sub(1))
            .collect()
    }

    /// The controls of every tic as the game takes them from the keys held
    /// ([`Controls::from_keys`]), with the key changes landing as `landing` says.
    pub fn controls_landing(&self, landing: &Landing) -> Vec<Controls> {
        let delay = i64::from(landing.delay);
        let stretched =
            |tic: u32| i64::from(tic) * (1000 + i64::from(landing.stretch_per_mille)) / 1000;
        let mut starts = vec![delay];
        for (index, boundary) in self.boundaries().into_iter().enumerate() {
            let shift = landing.shifts.get(index).copied().unwrap_or(0);
            let previous = starts[starts.len() - 1];
            starts.push((delay + stretched(boundary) + i64::from(shift)).max(previous + 1));
        }
        let end = (delay + stretched(self.tics())).max(starts[starts.len() - 1] + 1);
        let mut controls = vec![Controls::default(); landing.delay as usize];
        for (index, step) in self.steps.iter().enumerate() {
            let until = starts.get(index + 1).copied().unwrap_or(end);
            let held = Self::controls_of(step.keys);
            controls.extend(std::iter::repeat_n(held, (until - starts[index]) as usize));
        }
        controls
    }

    /// The controls of every tic, each key change landing on its tic.
    pub fn controls(&self) -> Vec<Controls> {
        self.controls_landing(&Landing::default())
    }

    /// The controls a set of held keys gives, through the game's own key table.
    fn controls_of(keys: u16) -> Controls {
        let mut table = KeyTable::new();
        for (index, &(_, _, code)) in KEYS.iter().enumerate() {
            if keys & (1 << index) != 0 {
                table.set(code, true);
            }
        }
        Controls::from_keys(&table)
    }

    /// The plan as key events for the emulator's runner, the first step starting `start_ms`
    /// after the program does; every key still held at the end is released then.
    pub fn key_events(&self, start_ms: u32) -> Vec<KeyEvent> {
        let mut events = Vec::new();
        let mut held = 0u16;
        let mut at = 0;
        let steps = self.steps.iter().map(|step| step.keys).chain([0]);
        for (index, keys) in steps.enumerate() {
            let at_ms = start_ms + at * TIC_MS_NUMERATOR / TICS_PER_SECOND;
            // Releases first, so two steps' keys are never down together by accident.
            for (action, changed) in [
                (KeyAction::Up, held & !keys),
                (KeyAction::Down, keys & !held),
            ] {
                for (bit, &(_, key, _)) in KEYS.iter().enumerate() {
                    if changed & (1 << bit) != 0 {
                        events.push(KeyEvent { at_ms, key, action });
                    }
                }
            }
            held = keys;
            at += self.steps.get(index).map_or(0, |step| step.tics);
        }
        events
    }
}

/// The tics at which `controls` change (from none held before the first): the shape of a
/// recording, to lay one made in the emulator over the plan's.
pub fn control_changes(controls: &[Controls]) -> Vec<u32> {
    let mut previous = Controls::default();
    let mut changes = Vec::new();
    for (tic, &now) in (0u32..).zip(controls) {
        if now != previous {
            changes.push(tic);
            previous = now;
        }
    }
    changes
}

/// Where a plan's key changes land in the game, against the plan: what the emulator does
/// to a key schedule.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Landing {
    /// The plan starts this many tics after the level does.
    pub delay: u32,
    /// The plan's clock runs this many thousandths fast against the game's tics (negative:
    /// slow), so a change planned at tic `t` lands at `t * (1000 + stretch) / 1000`.
    pub stretch_per_mille: i32,
    /// Each change between steps lands this many tics off besides (negative: early); a step
    /// still lasts a tic at least, as the game's key table latches a tap shorter than a frame.
    pub shifts: Vec<i32>,
}

/// How a level went under a list of controls.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Outcome {
    /// The tic the exit was used on, if it was.
    pub completed_at: Option<u32>,
    /// The tic the player was killed on, if he was.
    pub died_at: Option<u32>,
    /// The player's health at the end.
    pub health: u8,
    /// The enemies killed.
    pub kills: u16,
    /// Where the player ended: east and south, in tiles (16.16 fixed point).
    pub at: (i32, i32),
}

/// Plays `controls` through level `level` (1-based) of `pack` at `difficulty` from its start
/// (as [`Run::tic`] does, one tic each), until they end, the exit is used or the player dies;
/// `trace` gets a line every `trace_every` tics (0: none) saying where the player is.
pub fn play(
    pack: &Pack<&[u8]>,
    level: u8,
    difficulty: Difficulty,
    controls: &[Controls],
    trace_every: u32,
    trace: &mut String,
) -> Result<Outcome, String> {
    let mut run = Run::start(pack, level, difficulty)?;
    let mut outcome = Outcome {
        completed_at: None,
        died_at: None,
        health: run.world.health,
        kills: 0,
        at: (0, 0),
    };
    for (tic, tic_controls) in (0u32..).zip(controls) {
        run.tic(tic_controls);
        if trace_every > 0 && tic % trace_every == 0 {
            let player = &run.game.player;
            // Writing to a String cannot fail.
            let _ = writeln!(
                trace,
                "tic {tic:5}: at ({:.2}, {:.2}) facing {:3} degrees, health {:3}, rounds {:2}, \
                 kills {};{}",
                f64::from(player.x.0) / 65536.0,
                f64::from(player.y.0) / 65536.0,
                u32::from(player.angle) * 360 / 4096,
                run.world.health,
                run.world.arsenal.ammo(),
                run.world.tally.kills,
                awake(&run),
            );
        }
        if run.world.player_dead() {
            outcome.died_at = Some(tic);
            break;
        }
        if run.world.level_complete() {
            outcome.completed_at = Some(tic);
            break;
        }
    }
    outcome.health = run.world.health;
    outcome.kills = run.world.tally.kills;
    outcome.at = (run.game.player.x.0, run.game.player.y.0);
    Ok(outcome)
}

/// The enemies that have noticed the player and live: where they are and what they do.
fn awake(run: &Run) -> String {
    let mut text = String::new();
    for door in run.world.doors() {
        if door.motion != magic_rays::world::DoorMotion::Closed {
            // Writing to a String cannot fail.
            let _ = write!(text, " door ({}, {}) {:?}", door.x, door.y, door.motion);
        }
    }
    for enemy in run.world.enemies() {
        if enemy.noticed && enemy.hit_points > 0 {
            // Writing to a String cannot fail.
            let _ = write!(
                text,
                " ({:.1}, {:.1}) {:?}",
                f64::from(enemy.x.0) / 65536.0,
                f64::from(enemy.y.0) / 65536.0,
                enemy.state
            );
        }
    }
    text
}

/// How far off a plan's key changes may land, and its start, in the emulator: what
/// [`check_robustness`] tries.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Slack {
    /// Each key change lands up to this many tics early or late.
    pub shift: u32,
    /// The plan starts up to this many tics after the level does.
    pub delay: u32,
    /// The plan's clock runs up to this many thousandths fast or slow.
    pub stretch_per_mille: u32,
    /// How many shifted plays to try (each with its own shifts, from a fixed seed).
    pub trials: u32,
}

/// The slack the emulator test's plans must stand: DOSBox-X under the emulated clock
/// lands a key change within a tic of its time, and the game's start-up takes a few tics
/// more or less from run to run; twice that, to be safe.
pub const PLAYTHROUGH_SLACK: Slack = Slack {
    shift: 1,
    delay: 8,
    stretch_per_mille: 10,
    trials: 100,
};

/// How play `trial` lands the plan's key changes: exactly for trial 0, else pseudo-random
/// within `slack`, from a fixed seed per trial (so the plays are the same on every run).
pub fn landing_of_trial(plan: &Plan, slack: Slack, trial: u32) -> Landing {
    if trial == 0 {
        return Landing::default();
    }
    let mut seed: u32 = 0x2545_f491 ^ trial.wrapping_mul(0x9e37_79b9);
    let mut next = move || {
        seed ^= seed << 13;
        seed ^= seed >> 17;
        seed ^= seed << 5;
        seed
    };
    let within = |roll: u32, limit: u32| (roll % (2 * limit + 1)) as i32 - limit as i32;
    Landing {
        delay: next() % (slack.delay + 1),
        stretch_per_mille: within(next(), slack.stretch_per_mille),
        shifts: (0..plan.steps.len().saturating_sub(1))
            .map(|_| within(next(), slack.shift))
            .collect(),
    }
}

/// Plays `plan` through the level unshifted and then `slack.trials` times with its key
/// changes and start shifted (pseudo-random, from a fixed seed, so the plays are the same on
/// every run), and says how each went, with the shifts it had.
pub fn shifted_plays(
    pack: &Pack<&[u8]>,
    level: u8,
    difficulty: Difficulty,
    plan: &Plan,
    slack: Slack,
) -> Result<Vec<(String, Outcome)>, String> {
    let mut plays = Vec::new();
    for trial in 0..=slack.trials {
        let landing = landing_of_trial(plan, slack, trial);
        let controls = plan.controls_landing(&landing);
        let outcome = play(pack, level, difficulty, &controls, 0, &mut String::new())?;
        plays.push((format!("play {trial}: {landing:?}"), outcome));
    }
    Ok(plays)
}

/// The arguments of `tools keys`.
#[derive(Debug, clap::Args)]
pub struct KeysArgs {
    /// The level to play, from 1
    #[arg(value_name = "LEVEL", value_parser = clap::value_parser!(u8).range(1..))]
    pub level: u8,
    /// The plan: a file in the format of tools/src/keyplan.rs
    #[arg(value_name = "FILE")]
    pub plan: std::path::PathBuf,
    /// The difficulty to play at: easy, medium, hard or hardest
    #[arg(long, value_name = "NAME", default_value = "medium",
          value_parser = crate::autopilot::parse_difficulty)]
    pub difficulty: Difficulty,
    /// Print where the player is every N tics
    #[arg(long, value_name = "N", default_value_t = 0)]
    pub trace: u32,
    /// Also try the plan this many times with its key changes a tic or two off
    #[arg(long, value_name = "N", default_value_t = 0)]
    pub trials: u32,
    /// How many tics a key change may land off in the shifted plays
    #[arg(long, value_name = "TICS", default_value_t = PLAYTHROUGH_SLACK.shift)]
    pub shift: u32,
    /// Trace shifted play N instead of the plan as written
    #[arg(long, value_name = "N", default_value_t = 0)]
    pub show: u32,
}

/// `tools keys LEVEL FILE`: plays a key plan on the host and says how it went (and, with
/// `--trials`, whether it still reaches the exit with its keys landing off).
pub fn cli(args: KeysArgs) -> Result<(), String> {
    let text = std::fs::read_to_string(&args.plan)
        .map_err(|error| format!("{}: cannot read: {error}", args.plan.display()))?;
    let plan = Plan::parse(&text).map_err(|error| format!("{}: {error}", args.plan.display()))?;
    let bytes = crate::autopilot::pack_for_flying()?;
    let pack = Pack::open(bytes.as_slice()).map_err(|error| error.message().to_owned())?;
    let mut trace = String::new();
    let slack = Slack {
        shift: args.shift,
        ..PLAYTHROUGH_SLACK
    };
    let landing = landing_of_trial(&plan, slack, args.show);
    let outcome = play(
        &pack,
        args.level,
        args.difficulty,
        &plan.controls_landing(&landing),
        args.trace,
        &mut trace,
    )?;
    print!("{trace}");
    println!("{} tics: {outcome:?}", plan.tics());
    if args.trials > 0 {
        let slack = Slack {
            trials: args.trials,
            shift: args.shift,
            ..PLAYTHROUGH_SLACK
        };
        let plays = shifted_plays(&pack, args.level, args.difficulty, &plan, slack)?;
        let tiles = |raw: i32| f64::from(raw) / 65536.0;
        for (how, outcome) in &plays {
            let (x, y) = outcome.at;
            println!(
                "{}: ended at ({:.2}, {:.2}), health {}, kills {}{}{}",
                how.split(':').next().unwrap_or(""),
                tiles(x),
                tiles(y),
                outcome.health,
                outcome.kills,
                outcome
                    .died_at
                    .map_or(String::new(), |tic| format!(", killed at tic {tic}")),
                outcome
                    .completed_at
                    .map_or(String::new(), |tic| format!(", exit at tic {tic}")),
            );
        }
        let finished = plays
            .iter()
            .filter(|(_, outcome)| outcome.completed_at.is_some());
        println!(
            "{} of {} plays reach the exit",
            finished.count(),
            plays.len()
        );
    }
    Ok(())
}
