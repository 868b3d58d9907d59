//! What the game asks of a level beyond its map format, checked on the [`Level`] any map
//! source becomes: its things must fit the world's fixed capacities, or the game refuses the
//! level ([`capacity_problems`], errors for `check`, `pack` and `render`).
//!
//! The capacities are the core's own ([`Capacity::limit`], the sizes of the world's arrays in
//! `magic_rays::world`), so the tools and the game cannot disagree on them.

use magic_rays::pack::Capacity;

use crate::textmap::{Level, Problem};

/// A problem for each of the world's capacities that `level`'s things exceed, naming the
/// count, the limit and the cell of the first thing past it. `file` is the name used in
/// messages.
pub fn capacity_problems(level: &Level, file: &str) -> Vec<Problem> {
    Capacity::ALL
        .into_iter()
        .filter_map(|capacity| {
            let limit = capacity.limit();
            let mut of_capacity = level
                .things
                .iter()
                .filter(|thing| Capacity::of(&thing.kind) == capacity);
            let first_past = of_capacity.nth(limit)?;
            let count = limit + 1 + of_capacity.count();
            Some(Problem::in_file(
                file,
                format!(
                    "{count} {}, the game holds at most {limit} (the first past that is at \
                     cell ({}, {}))",
                    capacity.name(),
                    first_past.x,
                    first_past.y
                ),
            ))
        })
        .collect()
}
