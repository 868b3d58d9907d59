//! What the game asks of a level beyond its map format, checked on the [`Level`] any map
//! source becomes: its things must fit the world's fixed capacities, or the game refuses the
//! level ([`capacity_problems`], errors for `check`, `pack` and `render`); and it should be
//! one a player can finish and fight through ([`warnings`], which `check` prints without
//! failing).
//!
//! Whether the start reaches the exit is a flood fill over the grid, four ways: through
//! empty cells, doors and push-walls (pushing one opens its cell), not through walls or
//! scenery that blocks its cell (everything but the lamp); through a locked door only when
//! its key lies in a cell reached before it. So the flood is repeated with the keys it
//! collected until it collects no new one. The exit switch is reached when a cell beside it
//! (not diagonally) is: that is where the player stands to throw it.
//!
//! The capacities are the core's own ([`Capacity::limit`], the sizes of the world's arrays in
//! `magic_rays::world`), so the tools and the game cannot disagree on them.

use std::collections::VecDeque;

use magic_rays::pack::Capacity;
use magic_rays::things::{Difficulty, Key, PickupKind, ThingKind};
use magic_rays::world::{Keys, PropKind};

use crate::textmap::{Cell, Level, Problem};

/// A problem for each of the world's capacities that `level`'s things exceed, naming the
/// count, the limit and the cell of the first thing past it. `file` is the name used in
/// messages. Enemies are counted at the hardest difficulty, where every one the level marks
/// appears; the message also gives the count at each easier difficulty.
pub fn capacity_problems(level: &Level, file: &str) -> Vec<Problem> {
    Capacity::ALL
        .into_iter()
        .filter_map(|capacity| {
            let limit = capacity.limit();
            let mut of_capacity = level
                .things
                .iter()
                .filter(|thing| Capacity::of(&thing.kind) == Some(capacity));
            let first_past = of_capacity.nth(limit)?;
            let count = limit + 1 + of_capacity.count();
            let counted = if capacity == Capacity::Enemies {
                let [easy, medium, hard, _] = enemies_by_difficulty(level);
                format!(
                    "{count} {} at the hardest difficulty (easy {easy}, medium {medium}, hard \
                     {hard})",
                    capacity.name()
                )
            } else {
                format!("{count} {}", capacity.name())
            };
            Some(Problem::in_file(
                file,
                format!(
                    "{counted}, the game holds at most {limit} (the first past that is at \
                     cell ({}, {}))",
                    first_past.x, first_past.y
                ),
            ))
        })
        .collect()
}

/// How many enemies a game of each difficulty meets in `level`, easiest first: those that
/// appear from that difficulty or an easier one.
pub fn enemies_by_difficulty(level: &Level) -> [usize; 4] {
    Difficulty::ALL.map(|difficulty| {
        level
            .things
            .iter()
            .filter(|thing| {
                matches!(thing.kind, ThingKind::Enemy { from_difficulty, .. }
                    if from_difficulty <= difficulty)
            })
            .count()
    })
}

/// Pickups that give the player ammunition.
fn is_ammo(kind: ThingKind) -> bool {
    matches!(
        kind,
        ThingKind::Pickup(PickupKind::Clip | PickupKind::MachineGun | PickupKind::ChainGun)
    )
}

/// The pickup's name in a warning, for those whose place `check` cares about.
fn weapon_or_ammo_name(kind: ThingKind) -> Option<&'static str> {
    match kind {
        ThingKind::Pickup(PickupKind::Clip) => Some("ammo clip"),
        ThingKind::Pickup(PickupKind::MachineGun) => Some("machine gun"),
        ThingKind::Pickup(PickupKind::ChainGun) => Some("chain gun"),
        _ => None,
    }
}

/// What a cell is to someone walking through the level.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Passage {
    /// Walked through: an empty cell, a door without a lock, a push-wall.
    Open,
    /// Never walked through: a wall, the exit switch, blocking scenery.
    Closed,
    /// A door that needs a key.
    Locked(Key),
}

/// Each cell's [`Passage`], row by row.
fn passages(level: &Level) -> Vec<Passage> {
    let mut passages: Vec<Passage> = level
        .cells
        .iter()
        .map(|&cell| match cell {
            Cell::Empty => Passage::Open,
            Cell::Wall(_) | Cell::Exit => Passage::Closed,
        })
        .collect();
    for thing in &level.things {
        let index = usize::from(thing.y) * level.width + usize::from(thing.x);
        match thing.kind {
            ThingKind::Door {
                lock: Some(key), ..
            } => passages[index] = Passage::Locked(key),
            ThingKind::Door { lock: None, .. } | ThingKind::PushWall => {
                passages[index] = Passage::Open;
            }
            ThingKind::Object(kind) if PropKind::Object(kind).blocks() => {
                passages[index] = Passage::Closed;
            }
            _ => {}
        }
    }
    passages
}

/// The cells beside cell (x, y), not diagonally, inside the level.
fn beside(level: &Level, x: usize, y: usize) -> impl Iterator<Item = (usize, usize)> {
    let (width, height) = (level.width, level.height);
    [
        (x.wrapping_sub(1), y),
        (x + 1, y),
        (x, y.wrapping_sub(1)),
        (x, y + 1),
    ]
    .into_iter()
    .filter(move |&(x, y)| x < width && y < height)
}

/// The cells (row by row) a player starting at `start` reaches holding `keys`.
fn flood(level: &Level, passages: &[Passage], start: (usize, usize), keys: Keys) -> Vec<bool> {
    let mut reached = vec![false; passages.len()];
    let mut waiting = VecDeque::from([start]);
    reached[start.1 * level.width + start.0] = true;
    while let Some((x, y)) = waiting.pop_front() {
        for (x, y) in beside(level, x, y) {
            let index = y * level.width + x;
            let passable = match passages[index] {
                Passage::Open => true,
                Passage::Closed => false,
                Passage::Locked(key) => keys.has(key),
            };
            if passable && !reached[index] {
                reached[index] = true;
                waiting.push_back((x, y));
            }
        }
    }
    reached
}

/// The cells the start reaches with every key it can collect on the way.
fn reach_collecting_keys(level: &Level, passages: &[Passage], start: (usize, usize)) -> Vec<bool> {
    let mut keys = Keys::default();
    loop {
        let reached = flood(level, passages, start, keys);
        let mut collected = keys;
        for thing in &level.things {
            let key = match thing.kind {
                ThingKind::Pickup(PickupKind::KeyGold) => Key::Gold,
                ThingKind::Pickup(PickupKind::KeySilver) => Key::Silver,
                _ => continue,
            };
            if reached[usize::from(thing.y) * level.width + usize::from(thing.x)] {
                collected.add(key);
            }
        }
        if collected == keys {
            return reached;
        }
        keys = collected;
    }
}

/// Whether a cell beside an exit switch (not diagonally) is among `reached`.
fn reaches_an_exit(level: &Level, reached: &[bool]) -> bool {
    (0..level.height)
        .flat_map(|y| (0..level.width).map(move |x| (x, y)))
        .filter(|&(x, y)| level.cell(x, y) == Cell::Exit)
        .any(|(x, y)| beside(level, x, y).any(|(x, y)| reached[y * level.width + x]))
}

/// What may keep `level` from being played to its end, in words, for `tools check` to warn
/// about: a door on the map's edge (one of its sides is outside the map); enemies but no
/// ammunition to pick up anywhere; and for a level with a start, a weapon or ammo clip the
/// start cannot reach, no exit switch, or one the start cannot reach.
pub fn warnings(level: &Level) -> Vec<String> {
    let mut warnings = Vec::new();
    for thing in &level.things {
        let (x, y) = (usize::from(thing.x), usize::from(thing.y));
        let on_edge = x == 0 || y == 0 || x + 1 == level.width || y + 1 == level.height;
        if matches!(thing.kind, ThingKind::Door { .. }) && on_edge {
            warnings.push(format!(
                "the door at cell ({x}, {y}) is on the map's edge: one side of it is outside \
                 the map"
            ));
        }
    }
    let enemies = enemies_by_difficulty(level)[Difficulty::Hardest as usize];
    if enemies > 0 && !level.things.iter().any(|thing| is_ammo(thing.kind)) {
        let enemies = match enemies {
            1 => "an enemy".to_owned(),
            count => format!("{count} enemies"),
        };
        warnings.push(format!(
            "the level has {enemies} but no ammunition to pick up (no ammo clip, machine gun \
             or chain gun)"
        ));
    }
    let Some((x, y, _)) = level.start else {
        return warnings;
    };
    let passages = passages(level);
    let start = (usize::from(x), usize::from(y));
    let reached = reach_collecting_keys(level, &passages, start);
    for thing in &level.things {
        let Some(name) = weapon_or_ammo_name(thing.kind) else {
            continue;
        };
        if !reached[usize::from(thing.y) * level.width + usize::from(thing.x)] {
            warnings.push(format!(
                "the {name} at cell ({}, {}) cannot be reached from the start",
                thing.x, thing.y
            ));
        }
    }
    if !level.cells.contains(&Cell::Exit) {
        warnings.push("the level has no exit switch, so it cannot be finished".into());
        return warnings;
    }
    if !reaches_an_exit(level, &reached) {
        let every_key = {
            let mut keys = Keys::default();
            keys.add(Key::Gold);
            keys.add(Key::Silver);
            keys
        };
        let with_every_key = flood(level, &passages, start, every_key);
        warnings.push(if reaches_an_exit(level, &with_every_key) {
            "the start cannot reach the exit switch: a locked door on the way needs a key \
             that is not to be found before it"
                .into()
        } else {
            "the start cannot reach the exit switch".into()
        });
    }
    warnings
}
