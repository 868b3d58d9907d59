//! The game from the title screen to the last level: phases, levels in order, the screens
//! between them, the attract demo, and what each frame shows.
//!
//! The platform feeds [`Session::frame`] with the frame's [`Input`] (the controls held, whether
//! a key went down, the tics that passed) and draws with [`Session::draw`]; everything else —
//! which level is loaded, when the title gives way to the demo, what the screens say, which
//! sound a frame starts — is decided here, so the host tests play the very game DOS plays.
//!
//! Play is tic by tic: a frame of `n` tics is `n` calls of the world's one-tic update, so a
//! demo (one controls byte per tic) replays a run exactly whatever the frame rate was.
//!
//! A game in play can be saved and loaded again ([`Session::save_game`],
//! [`Session::load_game`], in `session/save.rs`; the format is [`crate::save`]'s).

mod save;

use crate::camera::Camera;
use crate::controls::Controls;
use crate::demo::Demo;
use crate::game::{Game, TICS_PER_SECOND};
use crate::hud::{self, HudArt, Status};
use crate::map::{Map, Start};
use crate::pack::{ByteSource, Pack, PackError};
use crate::render;
use crate::render::automap::{self, Seen};
use crate::screen::{Screen, WIDTH};
use crate::sound::Effect;
use crate::texture::{SpriteSource, TextureSource};
use crate::things::{Difficulty, SpriteKind, weapon_frame};
use crate::view::VIEW_HEIGHT;
use crate::world::{Arsenal, Art, DoorMotion, FULL_HEALTH, Keys, Tally, Weapon, World};

/// How long the title waits for a key before the attract demo starts.
pub const TITLE_WAIT_TICS: u32 = 8 * TICS_PER_SECOND;
/// How long a level's name is shown when it starts.
pub const LEVEL_NAME_TICS: u32 = 2 * TICS_PER_SECOND;
/// How long a screen between levels ignores keys, so a held key does not skip it.
pub const SCREEN_HOLD_TICS: u32 = TICS_PER_SECOND / 2;
/// Tics between two updates of the automap's seen cells.
pub const SEEN_EVERY_TICS: u32 = TICS_PER_SECOND / 8;
/// Tics from the player's death to the level's new start (or the end of the game).
pub const DEATH_TICS: u32 = 2 * TICS_PER_SECOND;
/// Lives a game starts with.
pub const START_LIVES: u8 = 3;
/// The most lives the player can have.
pub const MAX_LIVES: u8 = 9;
/// Points between two extra lives.
pub const EXTRA_LIFE_POINTS: u32 = 40_000;
/// Bonus points for each of the tally's ratios at 100%.
pub const PERFECT_RATIO_BONUS: u32 = 10_000;
/// Bonus points for each second under the level's par (Wolfenstein 3D's 500).
pub const PAR_SECOND_BONUS: u32 = 500;

/// Where a session's levels come from: the pack itself, or (in the DOS program) a loader in
/// another code segment that reads the pack, so that the code which decodes a level need not
/// sit beside the code that plays it.
pub trait LevelSource {
    /// How many levels there are.
    fn level_count(&self) -> u16;
    /// The art every level shares (door and jamb textures, the sprites' frames).
    fn art(&self) -> Result<Art, PackError>;
    /// Loads level `index` (0-based): its grid into `map`, its doors, push-walls and things
    /// into `world`.
    fn load(&self, index: u16, map: &mut Map, world: &mut World) -> Result<(), PackError>;
}

impl<S: ByteSource + ?Sized> LevelSource for Pack<S> {
    fn level_count(&self) -> u16 {
        Pack::level_count(self)
    }

    fn art(&self) -> Result<Art, PackError> {
        Art::from_pack(self)
    }

    fn load(&self, index: u16, map: &mut Map, world: &mut World) -> Result<(), PackError> {
        let info = self.load_level(index, map)?;
        world.load(self, index, info.thing_count)?;
        world.tally.par_seconds = info.par_seconds;
        Ok(())
    }
}

impl<L: LevelSource + ?Sized> LevelSource for &L {
    fn level_count(&self) -> u16 {
        L::level_count(self)
    }

    fn art(&self) -> Result<Art, PackError> {
        L::art(self)
    }

    fn load(&self, index: u16, map: &mut Map, world: &mut World) -> Result<(), PackError> {
        L::load(self, index, map, world)
    }
}

/// Where the game is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    /// The title screen over a view of level 1.
    Title,
    /// The attract demo (or a `/play` demo): the demo's controls drive the game.
    Demo,
    /// The player plays.
    Playing,
    /// The exit switch was thrown: the tally; a key goes on to the next level.
    LevelComplete,
    /// The last level is done: its tally; a key goes back to the title.
    Victory,
    /// The player was killed: the view turns red, then the level starts again (or the game
    /// ends).
    Died,
    /// The last life is lost; a key goes back to the title.
    GameOver,
}

/// What the platform saw during one frame.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Input {
    /// The controls held.
    pub controls: Controls,
    /// Whether any key went down since the last frame.
    pub key_pressed: bool,
    /// Timer tics since the last frame.
    pub tics: u32,
    /// Whether the automap key is held.
    pub automap: bool,
}

/// What a frame asks of the platform.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Outcome {
    /// A sound effect to start.
    pub sound: Option<Effect>,
    /// The player asked to leave the game (Esc).
    pub quit: bool,
    /// A demo ran to its end.
    pub demo_finished: bool,
}

/// What the world looked like at the end of the last tic, to tell what changed (and sound it).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
struct Observed {
    treasures: u16,
    health: u8,
    ammo: u8,
    weapons: [bool; 4],
    keys: Keys,
    doors_moving: usize,
    block_moving: bool,
}

impl Observed {
    fn of(world: &World) -> Self {
        Self {
            treasures: world.tally.treasures,
            health: world.health,
            ammo: world.arsenal.ammo(),
            weapons: Weapon::ALL.map(|weapon| world.arsenal.has(weapon)),
            keys: world.keys,
            doors_moving: world
                .doors()
                .iter()
                .filter(|door| matches!(door.motion, DoorMotion::Opening | DoorMotion::Closing))
                .count(),
            block_moving: world.sliding_corner().is_some(),
        }
    }

    /// The sound for the tic that changed `self` to `now` with `events`, the most important
    /// first.
    fn sound_for(&self, now: &Self, events: &crate::world::Events) -> Option<Effect> {
        if now.health == 0 && self.health > 0 {
            Some(Effect::PlayerDeath)
        } else if events.player_hurt {
            Some(Effect::Hurt)
        } else if events.enemy_killed {
            Some(Effect::EnemyDeath)
        } else if let Some(weapon) = events.attack {
            Some(if weapon.is_gun() {
                Effect::Shot
            } else {
                Effect::Knife
            })
        } else if events.enemy_fired {
            Some(Effect::EnemyShot)
        } else if events.alert {
            Some(Effect::Alert)
        } else if now.keys != self.keys {
            Some(Effect::Key)
        } else if now.treasures > self.treasures
            || now.health > self.health
            || now.ammo > self.ammo
            || now.weapons != self.weapons
        {
            Some(Effect::Pickup)
        } else if now.block_moving && !self.block_moving {
            Some(Effect::PushWall)
        } else if now.doors_moving > self.doors_moving {
            Some(Effect::Door)
        } else {
            None
        }
    }
}

/// The game in progress.
#[derive(Debug)]
pub struct Session {
    phase: Phase,
    phase_tics: u32,
    level: u8,
    level_count: u8,
    /// Whether the session leaves when its demo ends (`/play`) rather than going back to the
    /// title (the attract demo).
    demo_only: bool,
    demo_tic: u32,
    /// The score, health and weapons the player had on entering the level: what a new
    /// start of it after a death gives back.
    carried_score: u32,
    carried_health: u8,
    carried_arsenal: Arsenal,
    /// Lives left besides the one being played.
    lives: u8,
    /// The score at which the next extra life comes.
    next_life_at: u32,
    /// How hard the game is.
    difficulty: Difficulty,
    /// The last level's tally and its bonus, for the screen after it.
    last_tally: Tally,
    last_bonus: u32,
    /// The player.
    pub game: Game,
    /// Doors, push-walls, things.
    pub world: World,
    /// The cells the player has seen, for the automap.
    pub seen: Seen,
    observed: Observed,
    show_automap: bool,
}

impl Session {
    /// A session at the title screen, with level 1 loaded behind it.
    pub fn new<L: LevelSource + ?Sized>(levels: &L, map: &mut Map) -> Result<Self, PackError> {
        let mut session = Self::unloaded(levels.art()?);
        session.open(levels, map)?;
        Ok(session)
    }

    /// A session of a pack drawn with `art`, no level loaded yet: [`Session::open`] comes
    /// next. With [`Session::new`] this is a session in two steps, for a caller that keeps
    /// it where it is made: a session is about 14 KiB (the world's arrays), and the DOS
    /// program's stack holds it once rather than once for each `Result` it passes through.
    pub fn unloaded(art: Art) -> Self {
        Self {
            phase: Phase::Title,
            phase_tics: 0,
            level: 1,
            level_count: 0,
            demo_only: false,
            demo_tic: 0,
            carried_score: 0,
            carried_health: FULL_HEALTH,
            carried_arsenal: Arsenal::new(),
            lives: START_LIVES,
            next_life_at: EXTRA_LIFE_POINTS,
            difficulty: Difficulty::Medium,
            last_tally: Tally::NONE,
            last_bonus: 0,
            game: Game::new(Start {
                x: 0,
                y: 0,
                angle: 0,
            }),
            world: World::new(art),
            seen: Seen::new(),
            observed: Observed::default(),
            show_automap: false,
        }
    }

    /// Goes to the title screen of `levels`, with level 1 loaded behind it, in place.
    pub fn open<L: LevelSource + ?Sized>(
        &mut self,
        levels: &L,
        map: &mut Map,
    ) -> Result<(), PackError> {
        self.level_count = levels.level_count().min(255) as u8;
        self.start_game(levels, map, 1)?;
        self.enter(Phase::Title);
        Ok(())
    }

    /// Where the game is.
    pub const fn phase(&self) -> Phase {
        self.phase
    }

    /// The level being played (1-based).
    pub const fn level(&self) -> u8 {
        self.level
    }

    /// Lives left besides the one being played.
    pub const fn lives(&self) -> u8 {
        self.lives
    }

    /// How hard the game is.
    pub const fn difficulty(&self) -> Difficulty {
        self.difficulty
    }

    /// Chooses how hard the games started from now on are (the level loaded keeps its
    /// enemies until the next start).
    pub const fn set_difficulty(&mut self, difficulty: Difficulty) {
        self.difficulty = difficulty;
    }

    /// The last finished level's tally and the bonus it gave.
    pub const fn last_tally(&self) -> (Tally, u32) {
        (self.last_tally, self.last_bonus)
    }

    /// The camera of the current frame.
    pub const fn camera(&self) -> Camera {
        self.game.player.camera()
    }

    /// The status bar's contents.
    pub const fn status(&self) -> Status {
        Status {
            level: self.level,
            score: self.world.score,
            lives: self.lives,
            health: self.world.health,
            ammo: self.world.arsenal.ammo(),
            weapon: self.world.arsenal.current() as u8,
            gold_key: self.world.keys.has(crate::things::Key::Gold),
            silver_key: self.world.keys.has(crate::things::Key::Silver),
            fps: None,
        }
    }

    fn load_level<L: LevelSource + ?Sized>(
        &mut self,
        levels: &L,
        map: &mut Map,
        level: u8,
    ) -> Result<(), PackError> {
        levels.load(u16::from(level) - 1, map, &mut self.world)?;
        self.world.score = self.carried_score;
        self.world.health = self.carried_health;
        self.world.arsenal = self.carried_arsenal;
        self.game = Game::new(map.start);
        self.seen.clear();
        self.level = level;
        self.observed = Observed::of(&self.world);
        Ok(())
    }

    fn enter(&mut self, phase: Phase) {
        self.phase = phase;
        self.phase_tics = 0;
    }

    /// Starts a new game at `level` (1-based), as the player, at the chosen difficulty.
    pub fn start_game<L: LevelSource + ?Sized>(
        &mut self,
        levels: &L,
        map: &mut Map,
        level: u8,
    ) -> Result<(), PackError> {
        self.start_game_at(levels, map, level, self.difficulty)
    }

    /// Starts a new game at `level` (1-based) played at `difficulty`.
    fn start_game_at<L: LevelSource + ?Sized>(
        &mut self,
        levels: &L,
        map: &mut Map,
        level: u8,
        difficulty: Difficulty,
    ) -> Result<(), PackError> {
        if level == 0 || level > self.level_count {
            return Err(PackError::NoSuchLevel(level));
        }
        self.world.set_difficulty(difficulty);
        self.carried_score = 0;
        self.carried_health = FULL_HEALTH;
        self.carried_arsenal = Arsenal::new();
        self.lives = START_LIVES;
        self.next_life_at = EXTRA_LIFE_POINTS;
        self.load_level(levels, map, level)?;
        self.enter(Phase::Playing);
        Ok(())
    }

    /// Starts playing `demo` from its level's start; with `demo_only` the session reports
    /// the end of the demo instead of going back to the title.
    pub fn start_demo<L: LevelSource + ?Sized, D: ByteSource>(
        &mut self,
        levels: &L,
        map: &mut Map,
        demo: &Demo<D>,
        demo_only: bool,
    ) -> Result<(), PackError> {
        self.start_game_at(levels, map, demo.level(), demo.difficulty())?;
        self.demo_only = demo_only;
        self.demo_tic = 0;
        self.enter(Phase::Demo);
        Ok(())
    }

    /// One tic of play with `controls`; true when the level ended (the exit thrown, or the
    /// player killed: [`Session::finish_level`] or [`Phase::Died`] follow). Built for size:
    /// it runs once a tic, and in DOS that made it 250 bytes smaller and no slower.
    #[optimize(size)]
    fn play_tic(&mut self, map: &mut Map, controls: &Controls) -> (bool, Option<Effect>) {
        self.world.update(&mut self.game, map, controls, 1);
        let now = Observed::of(&self.world);
        let mut sound = self.observed.sound_for(&now, &self.world.events());
        self.observed = now;
        self.award_lives();
        let complete = self.world.level_complete();
        if complete {
            sound = Some(Effect::Exit);
        }
        (complete || self.world.player_dead(), sound)
    }

    /// An extra life for each [`EXTRA_LIFE_POINTS`] the score has passed.
    fn award_lives(&mut self) {
        while self.world.score >= self.next_life_at {
            self.lives = (self.lives + 1).min(MAX_LIVES);
            self.next_life_at = self.next_life_at.saturating_add(EXTRA_LIFE_POINTS);
        }
    }

    /// After a tic that ended the level: the tally, or the player's death.
    fn end_level(&mut self) {
        if self.world.player_dead() {
            self.enter(Phase::Died);
        } else {
            self.finish_level();
        }
    }

    /// Advances the session by one frame of `input`, reading the attract demo from `demo`.
    pub fn frame<L: LevelSource + ?Sized, D: ByteSource>(
        &mut self,
        levels: &L,
        map: &mut Map,
        demo: Option<&Demo<D>>,
        input: &Input,
    ) -> Result<Outcome, PackError> {
        let mut outcome = Outcome {
            quit: input.controls.quit && !self.demo_only,
            ..Outcome::default()
        };
        if outcome.quit {
            // The frame that asks to leave plays no tics: what is played is what is recorded.
            return Ok(outcome);
        }
        self.show_automap = input.automap && self.phase == Phase::Playing;
        let held = self.phase_tics >= SCREEN_HOLD_TICS;
        match self.phase {
            Phase::Title => {
                if input.key_pressed {
                    self.start_game(levels, map, 1)?;
                } else if let (Some(demo), true) = (demo, self.phase_tics >= TITLE_WAIT_TICS) {
                    self.start_demo(levels, map, demo, false)?;
                }
            }
            Phase::Demo => {
                if input.key_pressed && !self.demo_only {
                    self.load_level(levels, map, 1)?;
                    self.enter(Phase::Title);
                    outcome.quit = false;
                    return Ok(outcome);
                }
                let Some(demo) = demo else {
                    self.enter(Phase::Title);
                    return Ok(outcome);
                };
                for _ in 0..input.tics {
                    if self.demo_tic >= demo.tics() {
                        break;
                    }
                    let controls = demo.controls(self.demo_tic);
                    self.demo_tic += 1;
                    let (ended, sound) = self.play_tic(map, &controls);
                    outcome.sound = sound.or(outcome.sound);
                    if ended {
                        self.end_level();
                        break;
                    }
                }
                if self.demo_tic >= demo.tics() || self.phase != Phase::Demo {
                    outcome.demo_finished = true;
                    if !self.demo_only {
                        self.load_level(levels, map, 1)?;
                        self.enter(Phase::Title);
                    }
                }
            }
            Phase::Playing => {
                for _ in 0..input.tics {
                    let (ended, sound) = self.play_tic(map, &input.controls);
                    outcome.sound = sound.or(outcome.sound);
                    if ended {
                        self.end_level();
                        break;
                    }
                }
                // Marking casts a ray every few columns: do it each eighth of a second of play
                // (tic-based, so the same run marks the same cells), not every frame.
                if input.tics > 0
                    && self.game.tics % SEEN_EVERY_TICS < input.tics.min(SEEN_EVERY_TICS)
                {
                    self.seen.mark_from_view(map, &self.world, &self.camera());
                }
            }
            Phase::LevelComplete => {
                if held && input.key_pressed {
                    self.next_level(levels, map)?;
                }
            }
            Phase::Victory | Phase::GameOver => {
                if held && input.key_pressed {
                    self.load_level(levels, map, 1)?;
                    self.enter(Phase::Title);
                }
            }
            Phase::Died => {
                if self.phase_tics.saturating_add(input.tics) >= DEATH_TICS {
                    if self.lives > 0 {
                        self.lives -= 1;
                        self.load_level(levels, map, self.level)?;
                        self.enter(Phase::Playing);
                    } else {
                        self.enter(Phase::GameOver);
                    }
                    return Ok(outcome);
                }
            }
        }
        self.phase_tics = self.phase_tics.saturating_add(input.tics);
        Ok(outcome)
    }

    /// Goes on from the level-complete screen to the next level, playing; false (and
    /// nothing changes) in any other phase.
    pub fn next_level<L: LevelSource + ?Sized>(
        &mut self,
        levels: &L,
        map: &mut Map,
    ) -> Result<bool, PackError> {
        if self.phase != Phase::LevelComplete {
            return Ok(false);
        }
        self.load_level(levels, map, self.level + 1)?;
        self.enter(Phase::Playing);
        Ok(true)
    }

    /// The exit was thrown: the tally and its bonus, then the screen after the level, or
    /// the victory after the last.
    fn finish_level(&mut self) {
        let tally = self.world.tally;
        let perfect = [
            (tally.kills, tally.kill_total),
            (tally.secrets, tally.secret_total),
            (tally.treasures, tally.treasure_total),
        ]
        .iter()
        .filter(|&&(done, total)| Tally::percent(done, total) == 100)
        .count() as u32;
        let seconds = self.game.tics / TICS_PER_SECOND;
        let under_par = u32::from(tally.par_seconds).saturating_sub(seconds);
        self.last_tally = tally;
        self.last_bonus = perfect * PERFECT_RATIO_BONUS + under_par * PAR_SECOND_BONUS;
        self.world.score = self.world.score.saturating_add(self.last_bonus);
        self.award_lives();
        self.carried_score = self.world.score;
        self.carried_health = self.world.health;
        self.carried_arsenal = self.world.arsenal;
        if self.level >= self.level_count {
            self.enter(Phase::Victory);
        } else {
            self.enter(Phase::LevelComplete);
        }
    }

    /// Draws the 3D view (rows 0..160) as the frame shows it: the world from the player's
    /// eye and, while he plays (or the demo does), the weapon in his hand over it. Out of
    /// line: inlined into the DOS play loop's drawing, its walls' stage compiled 1.1 kc a
    /// frame slower (docs/speed.md).
    #[inline(never)]
    pub fn draw_view<S, T>(&self, screen: &mut S, map: &Map, textures: &T)
    where
        S: Screen + ?Sized,
        T: TextureSource<Place = S::Place> + SpriteSource + ?Sized,
    {
        render::draw_world(screen, map, &self.world, &self.camera(), textures);
        if matches!(self.phase, Phase::Playing | Phase::Demo) {
            let arsenal = &self.world.arsenal;
            let frame = weapon_frame(arsenal.current() as u16, u16::from(arsenal.frame()));
            if let Some(sprite) = self.world.art().sprite(SpriteKind::Weapon, frame) {
                render::weapon::draw_weapon(screen, textures, sprite);
            }
        }
    }

    /// Draws the frame's view (rows 0..160) and its messages. The status bar (rows
    /// 160..200) is drawn by [`hud::draw_status_bar`] from [`Session::status`], by the
    /// caller, when it changes.
    pub fn draw<S, T>(&self, screen: &mut S, map: &Map, textures: &T, art: &HudArt)
    where
        S: Screen + ?Sized,
        T: TextureSource<Place = S::Place> + SpriteSource + ?Sized,
    {
        if !self.show_automap {
            self.draw_view(screen, map, textures);
        }
        if self.has_overlay() {
            self.draw_overlay(screen, map, art);
        }
    }

    /// Whether the automap is shown this frame, instead of the view.
    pub const fn show_automap(&self) -> bool {
        self.show_automap
    }

    /// Whether [`Session::draw_overlay`] draws anything this frame: the automap instead of
    /// the view, or a screen's lines over it (all but the plain play of a level once its
    /// name is gone). A platform can keep the overlay's code out of its hot path by it.
    pub const fn has_overlay(&self) -> bool {
        self.show_automap
            || !matches!(self.phase, Phase::Playing)
            || self.phase_tics < LEVEL_NAME_TICS
    }

    /// The part of [`Session::draw`] that is not the 3D view: the automap (which stands in
    /// for the view: [`Session::draw`] leaves the view out then), or the lines of the
    /// title, the demo, the level's name, the red of a death, game over or the tally.
    pub fn draw_overlay<S: Screen + ?Sized>(&self, screen: &mut S, map: &Map, art: &HudArt) {
        if self.show_automap {
            let world = &self.world;
            automap::draw_automap(
                screen,
                map,
                &self.seen,
                &self.camera(),
                &art.colours,
                |x, y| world.door_index(i32::from(x), i32::from(y)).is_some(),
            );
            return;
        }
        let colour = art.colours.text;
        match self.phase {
            Phase::Title => {
                title_line(screen, art, 30, b"MAGIC RAYS", 4, colour);
                title_line(screen, art, 100, b"PRESS A KEY TO PLAY", 1, colour);
                title_line(screen, art, 116, b"ESC QUITS", 1, colour);
            }
            Phase::Demo => title_line(screen, art, 8, b"DEMO", 2, colour),
            Phase::Playing if self.phase_tics < LEVEL_NAME_TICS => {
                let mut line = Line::new();
                line.text(b"LEVEL ").number(u32::from(self.level), 1);
                title_line(screen, art, 40, line.bytes(), 2, colour);
            }
            Phase::Playing => {}
            Phase::Died => {
                // The view fills with red from the top, over the first half of the wait.
                let fill = (self.phase_tics * 2).min(DEATH_TICS);
                let rows = u32::from(VIEW_HEIGHT) * fill / DEATH_TICS;
                hud::fill_rect(screen, 0, 0, WIDTH as u16, rows as u16, art.colours.damage);
            }
            Phase::GameOver => {
                title_line(screen, art, 50, b"GAME OVER", 3, colour);
                let mut line = Line::new();
                line.text(b"SCORE ").number(self.world.score, 1);
                title_line(screen, art, 90, line.bytes(), 2, colour);
                if self.phase_tics >= SCREEN_HOLD_TICS {
                    title_line(screen, art, 124, b"PRESS A KEY", 1, colour);
                }
            }
            Phase::LevelComplete | Phase::Victory => {
                let screen_of_tally = TallyScreen {
                    tally: self.last_tally,
                    bonus: self.last_bonus,
                    score: self.world.score,
                    seconds: self.game.tics / TICS_PER_SECOND,
                    victory: self.phase == Phase::Victory,
                };
                screen_of_tally.draw(screen, art, self.phase_tics >= SCREEN_HOLD_TICS);
            }
        }
    }
}

/// The screen after a level, drawn over its last view: the tally's ratios, the time against
/// the par, the bonus and the score.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TallyScreen {
    /// The level's tally.
    pub tally: Tally,
    /// The bonus it gave.
    pub bonus: u32,
    /// The score with the bonus.
    pub score: u32,
    /// The time the level took, in seconds.
    pub seconds: u32,
    /// Whether it was the last level (the heading says the game is won).
    pub victory: bool,
}

impl TallyScreen {
    /// Draws it over the view, with "PRESS A KEY" when `prompt`.
    pub fn draw<S: Screen + ?Sized>(&self, screen: &mut S, art: &HudArt, prompt: bool) {
        let colour = art.colours.text;
        let heading: &[u8] = if self.victory {
            b"YOU HAVE WON"
        } else {
            b"LEVEL COMPLETE"
        };
        title_line(screen, art, 12, heading, 2, colour);
        let tally = &self.tally;
        let ratios: [(&[u8], u16, u16); 3] = [
            (b"KILLS    ", tally.kills, tally.kill_total),
            (b"SECRETS  ", tally.secrets, tally.secret_total),
            (b"TREASURE ", tally.treasures, tally.treasure_total),
        ];
        for (row, (label, done, total)) in ratios.into_iter().enumerate() {
            let mut line = Line::new();
            let percent = Tally::percent(done, total);
            let pad: &[u8] = match percent {
                100.. => b"",
                10..=99 => b" ",
                _ => b"  ",
            };
            line.text(label)
                .text(pad)
                .number(u32::from(percent), 1)
                .text(b"%");
            title_line(screen, art, 40 + 16 * row as i32, line.bytes(), 1, colour);
        }
        let par = u32::from(tally.par_seconds);
        let mut line = Line::new();
        line.text(b"TIME ").minutes(self.seconds);
        if par > 0 {
            line.text(b"  PAR ").minutes(par);
        }
        title_line(screen, art, 88, line.bytes(), 1, colour);
        let mut line = Line::new();
        line.text(b"BONUS ").number(self.bonus, 1);
        title_line(screen, art, 104, line.bytes(), 1, colour);
        let mut line = Line::new();
        line.text(b"SCORE ").number(self.score, 1);
        title_line(screen, art, 120, line.bytes(), 1, colour);
        if prompt {
            title_line(screen, art, 144, b"PRESS A KEY", 1, colour);
        }
    }
}

/// A line of text built from pieces and numbers, up to 32 characters (more are dropped).
struct Line {
    bytes: [u8; 32],
    len: usize,
}

impl Line {
    const fn new() -> Self {
        Self {
            bytes: [0; 32],
            len: 0,
        }
    }

    fn text(&mut self, text: &[u8]) -> &mut Self {
        let room = (self.bytes.len() - self.len).min(text.len());
        self.bytes[self.len..self.len + room].copy_from_slice(&text[..room]);
        self.len += room;
        self
    }

    fn number(&mut self, value: u32, min_digits: usize) -> &mut Self {
        let mut digits = [0u8; 10];
        let digits = hud::decimal(value, min_digits, &mut digits);
        self.text(digits)
    }

    fn minutes(&mut self, seconds: u32) -> &mut Self {
        self.number(seconds / 60, 1)
            .text(b":")
            .number(seconds % 60, 2)
    }

    fn bytes(&self) -> &[u8] {
        &self.bytes[..self.len]
    }
}

/// Draws `text` centred across the view at row `y`, `scale` times the font's size, with a
/// shadow so it reads over any wall.
fn title_line<S: Screen + ?Sized>(
    screen: &mut S,
    art: &HudArt,
    y: i32,
    text: &[u8],
    scale: u16,
    colour: u8,
) {
    if y + i32::from(scale * hud::GLYPH_HEIGHT) <= i32::from(VIEW_HEIGHT) {
        hud::draw_centred_text(screen, art, y, text, scale, colour);
    }
}
