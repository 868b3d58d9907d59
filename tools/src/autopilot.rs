//! The autopilot: plays a level with the game's own core along a written route and records
//! the run as a demo.
//!
//! Demos are what the title screen plays and what the play-through test replays, so they
//! must be exact and easy to remake when a level changes. Rather than recording a person at
//! the keyboard, the autopilot drives [`World::update`] one tic at a time, exactly as the DOS
//! play loop does, choosing each tic's [`Controls`] from where the player is and where the
//! route goes next. The result depends only on the level and the route, so a route file and
//! the autopilot reproduce a demo byte for byte.
//!
//! # Routes
//! A route is a list of steps separated by white space; `#` starts a comment that runs to
//! the end of the line:
//!
//! | step | does |
//! |------|------|
//! | `X,Y` | walk to the point (X, Y), in tiles (decimals allowed, `5.5,3.5` is a cell's centre) |
//! | `use:X,Y` | turn to face the neighbouring cell (X, Y) and press Space once; then wait until the door there is fully open or the push-wall has stopped; using the exit ends the route |
//! | `face:DEG` | turn on the spot to face DEG degrees (0 east, 90 south) |
//! | `wait:N` | stand still for N tics (70 a second) |
//! | `run`, `walk` | move at running or walking pace from here on (walking at first) |
//!
//! # Fighting
//! Before every tic of every step the autopilot looks for an enemy to fight: the nearest
//! living one within [`FIGHT_RANGE`] tiles with a clear line to the player that has noticed
//! him or stands within [`WALK_CONE_DEGREES`] of his facing. While there is one it turns
//! to it and fires once it is aimed within half the game's aiming columns (holding fire
//! with the machine gun and the chain gun, pressing it every other tic with the pistol,
//! walking up to it with the knife), with the best gun that has rounds; then the step goes
//! on. A fight that lasts longer than [`STEP_TIC_LIMIT`], or the player's death, is an
//! error naming the step.
//!
//! # Steering
//! Each tic the autopilot compares the headings the player can have after the tic (turned
//! left, right, or not at all, by the turn step of the current pace) and takes the one that
//! points most nearly at the target; it walks forward when that heading is within
//! [`WALK_CONE_DEGREES`] of the target, and a waypoint counts as reached within
//! [`ARRIVAL_RADIUS`]. Everything is integer arithmetic over the core's sine table, so the
//! same route gives the same bytes on any machine. A step that does not finish in time (the
//! route walks into a wall) or a use that does nothing is an error naming the step, so a
//! route is debugged by running it.
//!
//! `tools demo LEVEL (--route "STEPS" | --route-file FILE) -o FILE` plays level LEVEL
//! (1-based) of the default levels and writes the demo.

use std::path::PathBuf;

use magic_rays::controls::Controls;
use magic_rays::demo;
use magic_rays::fixed::Fixed;
use magic_rays::game::{Game, RUN_TURN_STEP, WALK_TURN_STEP};
use magic_rays::map::Map;
use magic_rays::pack::Pack;
use magic_rays::render::sprites;
use magic_rays::things::Difficulty;
use magic_rays::trig;
use magic_rays::world::fighting::AIM_COLUMNS;
use magic_rays::world::{Art, DoorMotion, Weapon, World};

use crate::packer::{build_pack, default_spec, write_atomically};

/// How far off the target the heading may be while the player walks, in degrees: beyond it
/// the player turns on the spot.
pub const WALK_CONE_DEGREES: i64 = 30;
/// How near a waypoint counts as reached: 0.125 tile.
pub const ARRIVAL_RADIUS: Fixed = Fixed(Fixed::ONE.0 / 8);
/// The most tics any step may take before the route counts as stuck: 30 seconds.
pub const STEP_TIC_LIMIT: u32 = 30 * 70;
/// How far the autopilot looks for enemies to fight, in tiles.
pub const FIGHT_RANGE: i32 = 10;

/// One step of a route; see the module documentation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Step {
    /// Walk to the point (x, y), in tiles.
    WalkTo(Fixed, Fixed),
    /// Face the neighbouring cell (x, y) and use what is there.
    Use(i32, i32),
    /// Turn to face a fine angle.
    Face(u16),
    /// Stand still for this many tics.
    Wait(u32),
    /// Run (`true`) or walk from here on.
    Run(bool),
}

/// Parses a coordinate in tiles, such as `5` or `5.5`, into fixed point (rounded to the
/// nearest 1/65536).
fn parse_tiles(text: &str) -> Option<Fixed> {
    let value: f64 = text.parse().ok()?;
    if !(0.0..=64.0).contains(&value) {
        return None;
    }
    Some(Fixed((value * f64::from(Fixed::ONE.0)).round() as i32))
}

/// Parses `X,Y` with `parse` for each half.
fn parse_pair<T>(text: &str, parse: impl Fn(&str) -> Option<T>) -> Option<(T, T)> {
    let (x, y) = text.split_once(',')?;
    Some((parse(x.trim())?, parse(y.trim())?))
}

/// Reads a route; an error names the first step it cannot read.
pub fn parse_route(text: &str) -> Result<Vec<Step>, String> {
    let mut steps = Vec::new();
    for (number, line) in text.lines().enumerate() {
        let line = line.split('#').next().unwrap_or("");
        for word in line.split_whitespace() {
            let step = if let Some(cell) = word.strip_prefix("use:") {
                parse_pair(cell, |part| part.parse::<i32>().ok()).map(|(x, y)| Step::Use(x, y))
            } else if let Some(degrees) = word.strip_prefix("face:") {
                degrees
                    .parse::<i64>()
                    .ok()
                    .map(|degrees| Step::Face(trig::angle_from_degrees_x10000(degrees * 10_000)))
            } else if let Some(tics) = word.strip_prefix("wait:") {
                tics.parse().ok().map(Step::Wait)
            } else if word == "run" {
                Some(Step::Run(true))
            } else if word == "walk" {
                Some(Step::Run(false))
            } else {
                parse_pair(word, parse_tiles).map(|(x, y)| Step::WalkTo(x, y))
            };
            steps.push(step.ok_or_else(|| {
                format!(
                    "route line {}: cannot read the step `{word}` (X,Y, use:X,Y, face:DEG, \
                     wait:N, run or walk)",
                    number + 1
                )
            })?);
        }
    }
    Ok(steps)
}

/// A level being played from its start: the map, the world and the player, as the DOS play
/// loop holds them.
pub struct Run {
    /// The level's walls (push-walls change it).
    pub map: Map,
    /// Doors, things and enemies.
    pub world: World,
    /// The player and the tic count.
    pub game: Game,
}

impl Run {
    /// Level `level` (1-based) of `pack` played at `difficulty`, at its start.
    pub fn start(pack: &Pack<&[u8]>, level: u8, difficulty: Difficulty) -> Result<Self, String> {
        let index = u16::from(level)
            .checked_sub(1)
            .filter(|&index| index < pack.level_count())
            .ok_or_else(|| {
                format!(
                    "there is no level {level}: the pack has {}",
                    pack.level_count()
                )
            })?;
        let describe = |error: magic_rays::pack::PackError| error.message().to_owned();
        let mut map = Map::empty(1, 1).map_err(|_| "cannot make a map".to_owned())?;
        let info = pack.load_level(index, &mut map).map_err(describe)?;
        let mut world = World::new(Art::from_pack(pack).map_err(describe)?);
        world.set_difficulty(difficulty);
        world
            .load(pack, index, info.thing_count)
            .map_err(describe)?;
        let game = Game::new(map.start);
        Ok(Self { map, world, game })
    }

    /// Plays one tic of `controls`, as the play loop does.
    pub fn tic(&mut self, controls: &Controls) {
        self.world
            .update(&mut self.game, &mut self.map, controls, 1);
    }
}

/// The autopilot's state while it flies a route.
struct Pilot {
    run: Run,
    running: bool,
    recorded: Vec<Controls>,
}

/// The dot product of the unit vector of fine angle `angle` with (dx, dy), in raw units.
fn alignment(angle: u16, dx: Fixed, dy: Fixed) -> i64 {
    i64::from(trig::cos(angle).0) * i64::from(dx.0)
        + i64::from(trig::sin(angle).0) * i64::from(dy.0)
}

/// Whether the heading `angle` is within `cone` fine steps of the direction (dx, dy).
fn within_cone(angle: u16, dx: Fixed, dy: Fixed, cone: u16) -> bool {
    let dot = i128::from(alignment(angle, dx, dy));
    let length_squared = i128::from(dx.0).pow(2) + i128::from(dy.0).pow(2);
    let cos_cone = i128::from(trig::cos(cone).0);
    dot >= 0 && dot * dot >= length_squared * cos_cone * cos_cone
}

impl Pilot {
    /// The fine steps one tic turns at the current pace.
    fn turn_step(&self) -> u16 {
        if self.running {
            RUN_TURN_STEP
        } else {
            WALK_TURN_STEP
        }
    }

    /// The controls that turn the player towards (dx, dy) this tic, if a turn brings the
    /// heading nearer to it; none held if the heading is already the nearest it can be.
    fn steer(&self, dx: Fixed, dy: Fixed) -> Controls {
        let angle = self.run.game.player.angle;
        let step = self.turn_step();
        let stay = alignment(angle, dx, dy);
        let right = alignment(angle.wrapping_add(step) % trig::ANGLES, dx, dy);
        let left = alignment(
            angle.wrapping_add(trig::ANGLES - step) % trig::ANGLES,
            dx,
            dy,
        );
        Controls {
            turn_right: right > stay && right >= left,
            turn_left: left > stay && left > right,
            run: self.running,
            ..Controls::default()
        }
    }

    /// Fights whatever there is to fight (see the module documentation), then plays and
    /// records one tic of `controls`. Nothing is played once the player is dead.
    fn play(&mut self, controls: Controls) {
        let mut fought = 0;
        while let Some(enemy) = self.enemy_to_fight() {
            if self.run.world.player_dead() || fought == STEP_TIC_LIMIT {
                return;
            }
            let fight = self.fight(enemy);
            self.play_tic(fight);
            fought += 1;
        }
        if !self.run.world.player_dead() {
            self.play_tic(controls);
        }
    }

    /// Plays and records one tic.
    fn play_tic(&mut self, controls: Controls) {
        self.run.tic(&controls);
        self.recorded.push(controls);
    }

    /// The index of the enemy to fight now, if there is one.
    fn enemy_to_fight(&self) -> Option<usize> {
        let player = self.run.game.player;
        let cone = trig::angle_from_degrees_x10000(WALK_CONE_DEGREES * 10_000);
        let world = &self.run.world;
        world
            .enemies()
            .iter()
            .enumerate()
            .filter(|(_, enemy)| enemy.is_alive() && enemy.cells_to(&player) <= FIGHT_RANGE)
            .filter(|(_, enemy)| {
                enemy.noticed
                    || within_cone(player.angle, enemy.x - player.x, enemy.y - player.y, cone)
            })
            .filter(|(_, enemy)| enemy.has_clear_line(&self.run.map, world, &player))
            .min_by_key(|(_, enemy)| {
                let (dx, dy) = (enemy.x - player.x, enemy.y - player.y);
                i64::from(dx.0).pow(2) + i64::from(dy.0).pow(2)
            })
            .map(|(index, _)| index)
    }

    /// One tic's controls against enemy `index`: choose the best weapon with rounds, turn
    /// to it, fire when aimed.
    fn fight(&self, index: usize) -> Controls {
        let player = self.run.game.player;
        let enemy = self.run.world.enemies()[index];
        let arsenal = &self.run.world.arsenal;
        let best = Weapon::ALL
            .into_iter()
            .rev()
            .find(|&weapon| arsenal.has(weapon) && (!weapon.is_gun() || arsenal.ammo() > 0))
            .unwrap_or(Weapon::Knife);
        let mut controls = self.steer(enemy.x - player.x, enemy.y - player.y);
        if best != arsenal.current() {
            controls.weapon = best as u8 + 1;
            return controls;
        }
        let aimed = sprites::project(&player.camera(), enemy.x, enemy.y).is_some_and(|seen| {
            let centre = (seen.x_start + seen.x_end) / 2;
            (centre - 160).abs() <= AIM_COLUMNS / 2
        });
        let held_before = self.recorded.last().is_some_and(|last| last.fire);
        controls.fire = aimed
            && match best {
                Weapon::MachineGun | Weapon::ChainGun => true,
                Weapon::Pistol | Weapon::Knife => !held_before,
            };
        if best == Weapon::Knife && aimed && enemy.cells_to(&player) > 1 {
            controls.forward = true;
        }
        controls
    }

    /// An error once the player is dead: no step can go on.
    fn alive(&self) -> Result<(), String> {
        if self.run.world.player_dead() {
            Err("the player was killed".into())
        } else {
            Ok(())
        }
    }

    /// Turns on the spot until the heading is the nearest it can be to (dx, dy).
    fn turn_towards(&mut self, dx: Fixed, dy: Fixed) -> Result<(), String> {
        for _ in 0..STEP_TIC_LIMIT {
            self.alive()?;
            let controls = self.steer(dx, dy);
            if !controls.turn_left && !controls.turn_right {
                return Ok(());
            }
            self.play(controls);
        }
        Err("the turn never settles".into())
    }

    /// Walks to (x, y), turning on the way.
    fn walk_to(&mut self, x: Fixed, y: Fixed) -> Result<(), String> {
        let cone = trig::angle_from_degrees_x10000(WALK_CONE_DEGREES * 10_000);
        let radius_squared = i64::from(ARRIVAL_RADIUS.0).pow(2);
        for _ in 0..STEP_TIC_LIMIT {
            self.alive()?;
            let player = self.run.game.player;
            let (dx, dy) = (x - player.x, y - player.y);
            if i64::from(dx.0).pow(2) + i64::from(dy.0).pow(2) <= radius_squared {
                return Ok(());
            }
            let mut controls = self.steer(dx, dy);
            let turn = i32::from(controls.turn_right) - i32::from(controls.turn_left);
            let heading = (i32::from(player.angle) + turn * i32::from(self.turn_step()))
                .rem_euclid(i32::from(trig::ANGLES));
            controls.forward = within_cone(heading as u16, dx, dy, cone);
            self.play(controls);
        }
        let player = self.run.game.player;
        Err(format!(
            "stuck at ({:.2}, {:.2})",
            f64::from(player.x.0) / 65536.0,
            f64::from(player.y.0) / 65536.0
        ))
    }

    /// Stands still for `tics` tics.
    fn wait(&mut self, tics: u32) {
        for _ in 0..tics {
            self.play(Controls {
                run: self.running,
                ..Controls::default()
            });
        }
    }

    /// Stands still until door `index` is fully open.
    fn wait_for_door(&mut self, index: usize) -> Result<(), String> {
        for _ in 0..STEP_TIC_LIMIT {
            self.alive()?;
            if matches!(self.run.world.doors()[index].motion, DoorMotion::Open(_)) {
                return Ok(());
            }
            self.wait(1);
        }
        Err("the door never opens".into())
    }

    /// Faces the neighbouring cell (x, y) and presses Space, unless it is a door already
    /// open or opening; then waits for what it set off.
    fn use_cell(&mut self, x: i32, y: i32) -> Result<(), String> {
        let player = self.run.game.player;
        let (dx, dy) = (x - player.x.floor(), y - player.y.floor());
        if dx.abs() + dy.abs() != 1 {
            return Err(format!(
                "cell ({x}, {y}) is not next to the player's cell ({}, {})",
                player.x.floor(),
                player.y.floor()
            ));
        }
        let door = self.run.world.door_index(x, y);
        if let Some(index) = door {
            // A door open or opening already needs no Space (which would close an open one).
            match self.run.world.doors()[index].motion {
                DoorMotion::Open(_) => return Ok(()),
                DoorMotion::Opening => return self.wait_for_door(index),
                DoorMotion::Closed | DoorMotion::Closing => {}
            }
        }
        self.turn_towards(Fixed::from_int(dx), Fixed::from_int(dy))?;
        if self.recorded.last().is_some_and(|last| last.use_action) {
            self.wait(1);
        }
        let push_wall = self.run.world.push_walls().contains(x, y);
        self.play(Controls {
            use_action: true,
            run: self.running,
            ..Controls::default()
        });
        if self.run.world.level_complete() {
            return Ok(());
        }
        if let Some(index) = door {
            if self.run.world.doors()[index].motion == DoorMotion::Closed {
                return Err(format!("the door at ({x}, {y}) does not open (locked?)"));
            }
            return self.wait_for_door(index);
        }
        if push_wall {
            if self.run.world.sliding_corner().is_none() {
                return Err(format!("the push-wall at ({x}, {y}) does not move"));
            }
            while self.run.world.sliding_corner().is_some() {
                self.wait(1);
            }
            return Ok(());
        }
        Err(format!("nothing to use at ({x}, {y})"))
    }
}

/// What flying a route gave.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Flight {
    /// The controls of every tic, in order.
    pub controls: Vec<Controls>,
    /// Whether the route ended the level at its exit (on its last tic).
    pub completed: bool,
    /// The difficulty it was flown at.
    pub difficulty: Difficulty,
}

impl Flight {
    /// The demo file: [`demo::header`] and [`Controls::to_bytes`] a tic.
    pub fn demo_bytes(&self, level: u8) -> Vec<u8> {
        let mut bytes = demo::header(level, self.difficulty, self.controls.len() as u32).to_vec();
        bytes.extend(self.controls.iter().flat_map(Controls::to_bytes));
        bytes
    }
}

/// Flies `route` through level `level` (1-based) of `pack` from its start, at
/// `difficulty`. The flight ends when the route does, or at the tic the exit is used (a step
/// after that is an error); the player's death is an error.
pub fn fly(
    pack: &Pack<&[u8]>,
    level: u8,
    difficulty: Difficulty,
    route: &[Step],
) -> Result<Flight, String> {
    let mut pilot = Pilot {
        run: Run::start(pack, level, difficulty)?,
        running: false,
        recorded: Vec::new(),
    };
    for (number, &step) in route.iter().enumerate() {
        if pilot.run.world.level_complete() {
            return Err(format!(
                "route step {}: the level is already complete",
                number + 1
            ));
        }
        let outcome = match step {
            Step::WalkTo(x, y) => pilot.walk_to(x, y),
            Step::Use(x, y) => pilot.use_cell(x, y),
            Step::Face(angle) => pilot.turn_towards(trig::cos(angle), trig::sin(angle)),
            Step::Wait(tics) => {
                pilot.wait(tics);
                Ok(())
            }
            Step::Run(running) => {
                pilot.running = running;
                Ok(())
            }
        };
        let outcome = outcome.and_then(|()| pilot.alive());
        outcome.map_err(|message| {
            format!(
                "route step {} ({step:?}), tic {}: {message}",
                number + 1,
                pilot.recorded.len()
            )
        })?;
    }
    Ok(Flight {
        completed: pilot.run.world.level_complete(),
        controls: pilot.recorded,
        difficulty,
    })
}

/// The default pack without a demo, which is all the autopilot needs (and which it can
/// build before any demo exists).
pub fn pack_for_flying() -> Result<Vec<u8>, String> {
    let mut spec = default_spec()?;
    spec.demo = None;
    build_pack(&spec)
}

/// Flies `route` through level `level` of the default levels at `difficulty` and returns
/// the flight.
pub fn fly_default(level: u8, difficulty: Difficulty, route: &[Step]) -> Result<Flight, String> {
    let bytes = pack_for_flying()?;
    let pack = Pack::open(bytes.as_slice()).map_err(|error| error.message().to_owned())?;
    fly(&pack, level, difficulty, route)
}

/// A difficulty by its name: `easy`, `medium`, `hard` or `hardest`.
pub fn parse_difficulty(name: &str) -> Result<Difficulty, String> {
    match name {
        "easy" => Ok(Difficulty::Easy),
        "medium" => Ok(Difficulty::Medium),
        "hard" => Ok(Difficulty::Hard),
        "hardest" => Ok(Difficulty::Hardest),
        _ => Err(format!(
            "`{name}` is not a difficulty: easy, medium, hard or hardest"
        )),
    }
}

/// The route file of the default demo of level 1.
pub fn level1_route_path() -> PathBuf {
    crate::packer::assets_dir()
        .join("demos")
        .join("level1.route")
}

/// The arguments of `tools demo`.
#[derive(Debug, clap::Args)]
#[command(group(clap::ArgGroup::new("the_route").required(true).args(["route", "route_file"])))]
pub struct DemoArgs {
    /// The level to play, from 1 (the order of tools/assets/levels/LEVELS)
    #[arg(value_name = "LEVEL", value_parser = clap::value_parser!(u8).range(1..))]
    pub level: u8,
    /// The route: steps such as `5.5,3.5 use:6,3 face:90 wait:35 run`
    #[arg(long, value_name = "STEPS", allow_hyphen_values = true)]
    pub route: Option<String>,
    /// A file holding the route (`#` starts a comment)
    #[arg(long, value_name = "FILE")]
    pub route_file: Option<PathBuf>,
    /// The demo file to write
    #[arg(short, long, value_name = "FILE")]
    pub out: PathBuf,
    /// The difficulty to play at: easy, medium, hard or hardest
    #[arg(long, value_name = "NAME", default_value = "medium", value_parser = parse_difficulty)]
    pub difficulty: Difficulty,
}

/// `tools demo LEVEL (--route "STEPS" | --route-file FILE) -o FILE`: flies the route, writes
/// the demo.
pub fn cli(args: DemoArgs) -> Result<(), String> {
    let DemoArgs {
        level,
        route,
        route_file,
        out,
        difficulty,
    } = args;
    let route = match (route, route_file) {
        (Some(route), _) => route,
        (None, Some(path)) => std::fs::read_to_string(&path)
            .map_err(|error| format!("{}: cannot read: {error}", path.display()))?,
        (None, None) => return Err("no route given (--route or --route-file)".into()),
    };
    let flight = fly_default(level, difficulty, &parse_route(&route)?)?;
    write_atomically(&out, &flight.demo_bytes(level))?;
    let tics = flight.controls.len();
    println!(
        "wrote {}: level {level}, {tics} tics ({:.1} s), {}",
        out.display(),
        tics as f64 / 70.0,
        if flight.completed {
            "ends at the exit"
        } else {
            "does not reach the exit"
        }
    );
    Ok(())
}
