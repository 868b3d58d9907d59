//! The session's part of a saved game ([`crate::save`]), and the two calls the platform
//! makes: [`Session::save_game`] and [`Session::load_game`].
//!
//! After the header the body is the session's own state, then the map, then the world
//! (`world/save.rs`):
//!
//! ```text
//! phase tics   u32, tics since the level started (the level's name shows for two seconds)
//! lives        u8
//! next life    u32, the score at which the next extra life comes
//! difficulty   u8, the session's choice, 0 (easy) to 3 (hardest)
//! carried      the score (u32), health (u8) and arsenal (7 bytes, `Arsenal::to_bytes`)
//!              the player entered the level with
//! player       x, y (i32, 16.16), angle (u16), the tics played (u32)
//! seen         the automap's seen cells (a set of cells)
//! map          width, height, floor, ceiling, start x, y, angle (u16), width x height cells
//! world        see world/save.rs
//! ```
//!
//! Not stored, since nothing played from here on depends on it: what the last tic's sounds
//! were judged against ([`Observed`], worked out again from the world), whether the
//! automap is shown (each frame's input says), the demo's place (saving is for play, not
//! demos) and the last level's tally (made anew when this level ends).

use super::{Observed, Phase, Session};
use crate::fixed::Fixed;
use crate::game::{Game, Player};
use crate::map::Map;
use crate::render::automap::Seen;
use crate::save::{LevelsId, Reader, SaveError, SlotName, Writer, read_header};
use crate::things::Difficulty;
use crate::world::{ARSENAL_LEN, Arsenal, FULL_HEALTH, Tally};

/// The session's own part, as read: applied only once the whole file checked out.
struct Saved {
    phase_tics: u32,
    lives: u8,
    next_life_at: u32,
    difficulty: Difficulty,
    carried_score: u32,
    carried_health: u8,
    carried_arsenal: Arsenal,
    game: Game,
    seen: Seen,
}

fn read_session(input: &mut Reader) -> Result<Saved, SaveError> {
    let (phase_tics, lives, next_life_at) = (input.u32()?, input.u8()?, input.u32()?);
    let difficulty = Difficulty::from_code(input.u8()?).ok_or(SaveError::Damaged)?;
    let (carried_score, carried_health) = (input.u32()?, input.u8()?);
    let mut arsenal = [0u8; ARSENAL_LEN];
    arsenal.copy_from_slice(input.bytes(ARSENAL_LEN)?);
    let carried_arsenal = Arsenal::from_bytes(arsenal).ok_or(SaveError::Damaged)?;
    let player = Player {
        x: Fixed(input.i32()?),
        y: Fixed(input.i32()?),
        angle: input.u16()?,
    };
    let tics = input.u32()?;
    let seen = Seen::from_rows(input.cells()?);
    if lives > super::MAX_LIVES
        || carried_health > FULL_HEALTH
        || carried_health == 0
        || player.angle >= crate::trig::ANGLES
    {
        return Err(SaveError::Damaged);
    }
    Ok(Saved {
        phase_tics,
        lives,
        next_life_at,
        difficulty,
        carried_score,
        carried_health,
        carried_arsenal,
        game: Game { player, tics },
        seen,
    })
}

impl Session {
    /// Saves the game into `out` as slot `name`, for the levels `levels` (the pack's, from
    /// [`LevelsId::of_pack`]): the file's length, at most [`crate::save::MAX_SAVE_BYTES`].
    /// Only while a level is being played ([`Phase::Playing`]); in any other phase (the
    /// title, a demo, a screen between levels, a death) it is [`SaveError::NotPlaying`] and
    /// nothing is written. [`SaveError::NoRoom`] if `out` is too small for the file (what
    /// it holds then is no file: the checksum is missing).
    pub fn save_game(
        &self,
        map: &Map,
        levels: &LevelsId,
        name: &SlotName,
        out: &mut [u8],
    ) -> Result<usize, SaveError> {
        if self.phase != Phase::Playing {
            return Err(SaveError::NotPlaying);
        }
        let mut writer = Writer::new(out, levels, self.level, name);
        writer.u32(self.phase_tics);
        writer.u8(self.lives);
        writer.u32(self.next_life_at);
        writer.u8(self.difficulty as u8);
        writer.u32(self.carried_score);
        writer.u8(self.carried_health);
        writer.bytes(&self.carried_arsenal.to_bytes());
        let player = &self.game.player;
        writer.i32(player.x.0);
        writer.i32(player.y.0);
        writer.u16(player.angle);
        writer.u32(self.game.tics);
        writer.cells(self.seen.rows());
        writer.map(map);
        self.world.write_save(&mut writer);
        writer.finish()
    }

    /// Loads the saved game `file` into this session and `map`, which were set up from the
    /// pack whose levels are `levels`: the game goes on playing where it was saved, and the
    /// slot's name comes back. The whole file is checked first (header, checksum, levels,
    /// then every value of the body); a refused file changes nothing.
    pub fn load_game(
        &mut self,
        map: &mut Map,
        levels: &LevelsId,
        file: &[u8],
    ) -> Result<SlotName, SaveError> {
        let header = read_header(file, levels)?;
        let mut input = Reader::body(file);
        read_session(&mut input)?;
        input.map(map, false)?;
        self.world.read_save(&mut input, false)?;
        if !input.at_end() {
            return Err(SaveError::Damaged);
        }
        // Checked: the same reads again, applied.
        let mut input = Reader::body(file);
        let saved = read_session(&mut input)?;
        input.map(map, true)?;
        self.world.read_save(&mut input, true)?;
        self.phase = Phase::Playing;
        self.phase_tics = saved.phase_tics;
        self.level = header.level;
        self.level_count = levels.count.min(255) as u8;
        self.demo_only = false;
        self.demo_tic = 0;
        self.carried_score = saved.carried_score;
        self.carried_health = saved.carried_health;
        self.carried_arsenal = saved.carried_arsenal;
        self.lives = saved.lives;
        self.next_life_at = saved.next_life_at;
        self.difficulty = saved.difficulty;
        self.last_tally = Tally::NONE;
        self.last_bonus = 0;
        self.game = saved.game;
        self.seen = saved.seen;
        self.observed = Observed::of(&self.world);
        self.show_automap = false;
        Ok(header.name)
    }
}
