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

use crate::camera::Camera;
use crate::controls::Controls;
use crate::demo::Demo;
use crate::game::{Game, TICS_PER_SECOND};
use crate::hud::{self, HudArt, Status};
use crate::map::{Map, Start};
use crate::pack::{ByteSource, Pack, PackError};
use crate::render;
use crate::render::automap::{self, Seen};
use crate::screen::Screen;
use crate::sound::Effect;
use crate::texture::{SpriteSource, TextureSource};
use crate::view::VIEW_HEIGHT;
use crate::world::{Art, DoorMotion, FULL_HEALTH, Keys, World};

/// How long the title waits for a key before the attract demo starts.
pub const TITLE_WAIT_TICS: u32 = 8 * TICS_PER_SECOND;
/// How long a level's name is shown when it starts.
pub const LEVEL_NAME_TICS: u32 = 2 * TICS_PER_SECOND;
/// How long a screen between levels ignores keys, so a held key does not skip it.
pub const SCREEN_HOLD_TICS: u32 = TICS_PER_SECOND / 2;
/// Tics between two updates of the automap's seen cells.
pub const SEEN_EVERY_TICS: u32 = TICS_PER_SECOND / 8;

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
        world.load(self, index, info.thing_count)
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
    /// The exit switch was thrown; a key goes on to the next level.
    LevelComplete,
    /// The last level is done; a key goes back to the title.
    Victory,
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
    score: u32,
    health: u8,
    keys: Keys,
    doors_moving: usize,
    block_moving: bool,
}

impl Observed {
    fn of(world: &World) -> Self {
        Self {
            score: world.score,
            health: world.health,
            keys: world.keys,
            doors_moving: world
                .doors()
                .iter()
                .filter(|door| matches!(door.motion, DoorMotion::Opening | DoorMotion::Closing))
                .count(),
            block_moving: world.sliding_corner().is_some(),
        }
    }

    /// The sound for the change from `self` to `now`, the most important first.
    fn sound_for(&self, now: &Self) -> Option<Effect> {
        if now.keys != self.keys {
            Some(Effect::Key)
        } else if now.score > self.score || now.health > self.health {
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
pub struct Session {
    phase: Phase,
    phase_tics: u32,
    level: u8,
    level_count: u8,
    /// Whether the session leaves when its demo ends (`/play`) rather than going back to the
    /// title (the attract demo).
    demo_only: bool,
    demo_tic: u32,
    carried_score: u32,
    carried_health: u8,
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

    /// The camera of the current frame.
    pub const fn camera(&self) -> Camera {
        self.game.player.camera()
    }

    /// The status bar's contents.
    pub const fn status(&self) -> Status {
        Status {
            level: self.level,
            score: self.world.score,
            // A new game's lives, ammunition and pistol, until the rules keep them.
            lives: 3,
            health: self.world.health,
            ammo: 8,
            weapon: 1,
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

    /// Starts a new game at `level` (1-based), as the player.
    pub fn start_game<L: LevelSource + ?Sized>(
        &mut self,
        levels: &L,
        map: &mut Map,
        level: u8,
    ) -> Result<(), PackError> {
        if level == 0 || level > self.level_count {
            return Err(PackError::NoSuchLevel(level));
        }
        self.carried_score = 0;
        self.carried_health = FULL_HEALTH;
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
        self.start_game(levels, map, demo.level())?;
        self.demo_only = demo_only;
        self.demo_tic = 0;
        self.enter(Phase::Demo);
        Ok(())
    }

    /// One tic of play with `controls`; true when the level's exit was thrown.
    fn play_tic(&mut self, map: &mut Map, controls: &Controls) -> (bool, Option<Effect>) {
        self.world.update(&mut self.game, map, controls, 1);
        let now = Observed::of(&self.world);
        let mut sound = self.observed.sound_for(&now);
        self.observed = now;
        let complete = self.world.level_complete();
        if complete {
            sound = Some(Effect::Exit);
        }
        (complete, sound)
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
                    let (complete, sound) = self.play_tic(map, &controls);
                    outcome.sound = sound.or(outcome.sound);
                    if complete {
                        self.finish_level();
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
                    let (complete, sound) = self.play_tic(map, &input.controls);
                    outcome.sound = sound.or(outcome.sound);
                    if complete {
                        self.finish_level();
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
            Phase::Victory => {
                if held && input.key_pressed {
                    self.load_level(levels, map, 1)?;
                    self.enter(Phase::Title);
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

    /// The exit was thrown: the screen after the level, or the victory after the last.
    fn finish_level(&mut self) {
        self.carried_score = self.world.score;
        self.carried_health = self.world.health;
        if self.level >= self.level_count {
            self.enter(Phase::Victory);
        } else {
            self.enter(Phase::LevelComplete);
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
        let camera = self.camera();
        if self.show_automap {
            let world = &self.world;
            automap::draw_automap(screen, map, &self.seen, &camera, &art.colours, |x, y| {
                world.door_index(i32::from(x), i32::from(y)).is_some()
            });
            return;
        }
        render::draw_world(screen, map, &self.world, &camera, textures);
        let colour = art.colours.text;
        let mut digits = [0u8; 10];
        match self.phase {
            Phase::Title => {
                title_line(screen, art, 30, b"MAGIC RAYS", 4, colour);
                title_line(screen, art, 100, b"PRESS A KEY TO PLAY", 1, colour);
                title_line(screen, art, 116, b"ESC QUITS", 1, colour);
            }
            Phase::Demo => title_line(screen, art, 8, b"DEMO", 2, colour),
            Phase::Playing if self.phase_tics < LEVEL_NAME_TICS => {
                let mut line = [0u8; 16];
                line[..6].copy_from_slice(b"LEVEL ");
                let number = hud::decimal(u32::from(self.level), 1, &mut digits);
                line[6..6 + number.len()].copy_from_slice(number);
                title_line(screen, art, 40, &line[..6 + number.len()], 2, colour);
            }
            Phase::Playing => {}
            Phase::LevelComplete | Phase::Victory => {
                let heading: &[u8] = if self.phase == Phase::Victory {
                    b"YOU HAVE WON"
                } else {
                    b"LEVEL COMPLETE"
                };
                title_line(screen, art, 40, heading, 2, colour);
                let mut line = [0u8; 16];
                line[..6].copy_from_slice(b"SCORE ");
                let score = hud::decimal(self.world.score, 1, &mut digits);
                line[6..6 + score.len()].copy_from_slice(score);
                title_line(screen, art, 76, &line[..6 + score.len()], 2, colour);
                if self.phase_tics >= SCREEN_HOLD_TICS {
                    title_line(screen, art, 112, b"PRESS A KEY", 1, colour);
                }
            }
        }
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
    let width = i32::from(hud::text_width(text, scale));
    let x = (crate::screen::WIDTH as i32 - width) / 2;
    if y + i32::from(scale * hud::GLYPH_HEIGHT) <= i32::from(VIEW_HEIGHT) {
        let shadow = i32::from(scale);
        hud::draw_text(
            screen,
            art,
            x + shadow,
            y + shadow,
            text,
            art.colours.text_shadow,
            scale,
        );
        hud::draw_text(screen, art, x, y, text, colour, scale);
    }
}
