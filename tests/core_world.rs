//! The world: doors and push-walls in the ray caster and in play, pickups, enemies, the
//! guard's rotations, and the default first level as the demo of all of it.

mod core_support;

use core_support::map_from_rows;
use magic_rays::camera::Vector;
use magic_rays::controls::Controls;
use magic_rays::fixed::Fixed;
use magic_rays::game::{Game, Player};
use magic_rays::map::{Map, Start};
use magic_rays::pack::Pack;
use magic_rays::raycast::{Face, MAX_DISTANCE, cast_ray_among};
use magic_rays::things::{
    DoorOrientation, EnemyKind, Key, ObjectKind, PickupKind, SpriteKind, ThingKind,
};
use magic_rays::trig;
use magic_rays::world::enemies::{State, octant, rotation};
use magic_rays::world::{
    Art, DOOR_MOVE_TICS, DOOR_OPEN_TICS, DoorMotion, Enemy, PUSH_TICS_PER_TILE, PropKind, World,
};
use magic_rays_tools::textmap;

const ART: Art = Art {
    door: 5,
    locked: 6,
    jamb: Some(7),
    sprites: [(0, 1); SpriteKind::COUNT],
};

/// A corridor along y = 2 with a door (north-south slab) at cell (4, 2) and a wall at x = 8.
const CORRIDOR: &[&[u8]] = &[
    b"111111111",
    b"111111111",
    b"1.......1",
    b"111111111",
    b"111111111",
];

fn tenths(value: i32) -> Fixed {
    Fixed::from_ratio(value, 10)
}

fn at(x: Fixed, y: Fixed) -> Vector {
    Vector { x, y }
}

fn corridor_with_door(open: Fixed, lock: Option<Key>) -> (Map, World) {
    let map = map_from_rows(CORRIDOR);
    let mut world = World::new(ART);
    assert!(world.add_door(4, 2, DoorOrientation::NorthSouth, lock, open));
    (map, world)
}

const EAST: Vector = Vector {
    x: Fixed::ONE,
    y: Fixed::ZERO,
};

#[test]
fn a_closed_door_is_hit_at_its_cells_middle_with_the_door_texture() {
    let (map, world) = corridor_with_door(Fixed::ZERO, None);
    let hit = cast_ray_among(&map, &world, at(tenths(15), tenths(25)), EAST, MAX_DISTANCE).unwrap();
    assert_eq!((hit.cell, hit.cell_x, hit.cell_y), (ART.door, 4, 2));
    assert_eq!(hit.face, Face::West);
    assert_eq!(hit.distance, Fixed::from_int(3)); // from x = 1.5 to the slab at x = 4.5
    let locked = corridor_with_door(Fixed::ZERO, Some(Key::Gold));
    let hit = cast_ray_among(
        &locked.0,
        &locked.1,
        at(tenths(15), tenths(25)),
        EAST,
        MAX_DISTANCE,
    );
    assert_eq!(hit.unwrap().cell, ART.locked);
}

#[test]
fn a_half_open_door_lets_rays_through_its_open_part_only() {
    let (map, world) = corridor_with_door(Fixed::HALF, None);
    // The slab covers y in 2.5..3 of the cell; a ray at y = 2.25 goes through to the wall.
    let through = cast_ray_among(
        &map,
        &world,
        at(tenths(15), Fixed::from_ratio(9, 4)),
        EAST,
        MAX_DISTANCE,
    )
    .unwrap();
    assert_eq!((through.cell, through.cell_x), (1, 8));
    // A ray at y = 2.75 hits the slab a quarter tile from its leading edge.
    let blocked = cast_ray_among(
        &map,
        &world,
        at(tenths(15), Fixed::from_ratio(11, 4)),
        EAST,
        MAX_DISTANCE,
    )
    .unwrap();
    assert_eq!((blocked.cell, blocked.cell_x), (ART.door, 4));
    assert_eq!(blocked.wall_x, Fixed::from_ratio(1, 4));
    // Fully open, nothing of it is seen.
    let (map, open) = corridor_with_door(Fixed::ONE, None);
    let hit = cast_ray_among(
        &map,
        &open,
        at(tenths(15), Fixed::from_ratio(11, 4)),
        EAST,
        MAX_DISTANCE,
    );
    assert_eq!(hit.unwrap().cell_x, 8);
}

#[test]
fn walls_seen_from_a_door_cell_show_the_jamb() {
    let (map, world) = corridor_with_door(Fixed::ONE, None);
    // From the corridor, a ray slanting north-east enters the door cell and meets the wall
    // north of it from inside the door cell: a jamb.
    let ray = Vector {
        x: Fixed::ONE,
        y: -Fixed::ONE,
    };
    let hit = cast_ray_among(&map, &world, at(tenths(35), tenths(29)), ray, MAX_DISTANCE).unwrap();
    assert_eq!((hit.cell_x, hit.cell_y), (4, 1));
    assert_eq!(hit.cell, ART.jamb.unwrap());
    // The same wall row seen from an ordinary cell keeps its own texture.
    let hit = cast_ray_among(&map, &world, at(tenths(15), tenths(29)), ray, MAX_DISTANCE).unwrap();
    assert_eq!((hit.cell_x, hit.cell), (2, 1));
}

fn player_at(x: Fixed, y: Fixed, angle: u16) -> Game {
    let mut game = Game::new(Start::default());
    game.player = Player { x, y, angle };
    game
}

fn press_use(world: &mut World, game: &mut Game, map: &mut Map) {
    let controls = Controls {
        use_action: true,
        ..Controls::default()
    };
    world.update(game, map, &controls, 1);
    world.update(game, map, &Controls::default(), 1);
}

#[test]
fn a_used_door_opens_lets_the_player_through_and_closes_only_when_clear() {
    let (mut map, mut world) = corridor_with_door(Fixed::ZERO, None);
    let mut game = player_at(tenths(35), tenths(25), 0);
    let forward = Controls {
        forward: true,
        ..Controls::default()
    };
    // Closed: walking east stops flush against the door cell.
    world.update(&mut game, &mut map, &forward, 20);
    assert_eq!(
        game.player.x,
        Fixed::from_int(4) - magic_rays::game::PLAYER_RADIUS
    );
    press_use(&mut world, &mut game, &mut map);
    assert_eq!(world.doors()[0].motion, DoorMotion::Opening);
    world.update(
        &mut game,
        &mut map,
        &Controls::default(),
        u32::from(DOOR_MOVE_TICS),
    );
    assert_eq!(world.doors()[0].open, Fixed::ONE);
    // Stand in the doorway past the open time: the door waits.
    world.update(&mut game, &mut map, &forward, 12);
    assert!(game.player.overlaps_cell(4, 2));
    world.update(
        &mut game,
        &mut map,
        &Controls::default(),
        u32::from(DOOR_OPEN_TICS) + 10,
    );
    assert_eq!(world.doors()[0].open, Fixed::ONE);
    // Walk on through; then it closes.
    world.update(&mut game, &mut map, &forward, 30);
    assert!(game.player.x > tenths(55));
    world.update(
        &mut game,
        &mut map,
        &Controls::default(),
        u32::from(DOOR_MOVE_TICS) + 2,
    );
    assert_eq!(world.doors()[0].motion, DoorMotion::Closed);
    assert_eq!(world.doors()[0].open, Fixed::ZERO);
}

#[test]
fn a_locked_door_opens_only_with_its_key() {
    let (mut map, mut world) = corridor_with_door(Fixed::ZERO, Some(Key::Gold));
    assert!(world.add_prop(
        tenths(15),
        tenths(25),
        PropKind::Pickup(PickupKind::KeyGold)
    ));
    let mut game = player_at(tenths(35), tenths(25), 0);
    press_use(&mut world, &mut game, &mut map);
    world.update(&mut game, &mut map, &Controls::default(), 10);
    assert_eq!(world.doors()[0].motion, DoorMotion::Closed);
    // Fetch the key from the cell at x = 1, then come back and use the door again.
    game.player.x = tenths(15);
    world.update(&mut game, &mut map, &Controls::default(), 1);
    assert!(world.keys.has(Key::Gold) && world.props()[0].taken);
    game.player.x = tenths(35);
    press_use(&mut world, &mut game, &mut map);
    assert_eq!(world.doors()[0].motion, DoorMotion::Opening);
}

#[test]
fn a_push_wall_slides_two_tiles_over_about_a_second_then_stays() {
    let rows: &[&[u8]] = &[
        b"11111111",
        b"1......1",
        b"1...3..1",
        b"1...1..1",
        b"1......1",
        b"11111111",
    ];
    // Column 4: the push-wall at row 2 has open floor north of it? No: row 1 only, so it
    // slides one tile north; pushed from the west it slides east over (5, 2) and (6, 2).
    let mut map = map_from_rows(rows);
    let mut world = World::new(ART);
    assert!(world.add_push_wall(4, 2));
    let mut game = player_at(tenths(35), tenths(25), 0);
    press_use(&mut world, &mut game, &mut map);
    assert_eq!(map.cell(4, 2), Some(0));
    assert!(world.push_walls().is_empty());
    // Mid-slide the block's west face is seen at its moved position.
    let moved = world.sliding_corner().unwrap().0;
    let hit = cast_ray_among(&map, &world, at(tenths(15), tenths(25)), EAST, MAX_DISTANCE).unwrap();
    assert_eq!((hit.cell, hit.face), (3, Face::West));
    assert_eq!(hit.distance, moved - tenths(15));
    assert!(world.blocks(&map, 4, 2));
    let tics = 2 * PUSH_TICS_PER_TILE as u32;
    world.update(&mut game, &mut map, &Controls::default(), tics - 2);
    assert!(world.sliding_corner().is_none());
    assert_eq!((map.cell(4, 2), map.cell(6, 2)), (Some(0), Some(3)));
    // Once stopped it is an ordinary wall, and using it again does nothing.
    press_use(&mut world, &mut game, &mut map);
    assert_eq!(map.cell(6, 2), Some(3));
}

#[test]
fn pickups_are_taken_by_walking_over_them() {
    let mut map = map_from_rows(CORRIDOR);
    let mut world = World::new(ART);
    for (x, kind) in [
        (25, PickupKind::Treasure),
        (35, PickupKind::Chest),
        (45, PickupKind::Health),
    ] {
        assert!(world.add_prop(tenths(x), tenths(25), PropKind::Pickup(kind)));
    }
    assert!(world.add_prop(tenths(55), tenths(25), PropKind::Object(ObjectKind::Lamp)));
    let mut game = player_at(tenths(15), tenths(25), 0);
    let forward = Controls {
        forward: true,
        ..Controls::default()
    };
    world.update(&mut game, &mut map, &forward, 130);
    assert_eq!(world.score, 1100);
    // At full health the first-aid kit stays; the lamp never blocks nor goes.
    assert_eq!(
        world.props().iter().map(|p| p.taken).collect::<Vec<_>>(),
        [true, true, false, false]
    );
    assert!(game.player.x > tenths(60));
}

#[test]
fn solid_scenery_blocks_and_the_lamp_does_not() {
    let map = map_from_rows(CORRIDOR);
    let mut world = World::new(ART);
    world.add_prop(tenths(35), tenths(25), PropKind::Object(ObjectKind::Barrel));
    world.add_prop(tenths(55), tenths(25), PropKind::Object(ObjectKind::Lamp));
    assert!(world.blocks(&map, 3, 2));
    assert!(!world.blocks(&map, 5, 2));
}

#[test]
fn rotations_follow_the_arts_convention() {
    let one = Fixed::ONE;
    // Facing the viewer: rotation 0 from any side.
    assert_eq!(rotation(0, one, Fixed::ZERO), 0);
    assert_eq!(rotation(trig::QUARTER_TURN, Fixed::ZERO, one), 0);
    // Facing away: 4.
    assert_eq!(rotation(0, -one, Fixed::ZERO), 4);
    // Facing east, viewer to the north (to_viewer 270 degrees): (360 - 270) / 45 = 2, the
    // guard faces the viewer's left (the viewer looks south; east is on his left).
    assert_eq!(rotation(0, Fixed::ZERO, -one), 2);
    // Viewer to the south (90 degrees): (0 - 90) / 45 = -2 = 6.
    assert_eq!(rotation(0, Fixed::ZERO, one), 6);
    // Every eighth of a turn of facing steps the rotation by one.
    for r in 0..8u16 {
        let facing = (trig::HALF_TURN + r * 512) % trig::ANGLES;
        assert_eq!(rotation(facing, -one, Fixed::ZERO), r as u8);
    }
    assert_eq!(octant(10, 3), 0);
    assert_eq!(octant(10, 5), 1);
    assert_eq!(octant(-1, 10), 2);
    assert_eq!(octant(-10, -10), 5);
}

#[test]
fn each_rotation_shows_its_own_frame_of_the_guard() {
    let art = Art {
        sprites: {
            let mut sprites = [(0, 1); SpriteKind::COUNT];
            sprites[SpriteKind::Guard as usize] = (50, 40);
            sprites
        },
        ..ART
    };
    let mut world = World::new(art);
    world.add_enemy(Enemy::new(
        EnemyKind::Guard,
        tenths(45),
        tenths(25),
        0,
        false,
    ));
    let camera = magic_rays::camera::Camera::new(tenths(85), tenths(25), trig::HALF_TURN);
    let views: Vec<_> = world.sprites(&camera).collect();
    assert_eq!(views.len(), 1);
    assert_eq!(views[0].index, 50); // rotation 0, standing frame
}

#[test]
fn a_patrolling_guard_walks_back_and_forth_and_notices_a_seen_player() {
    let rows: &[&[u8]] = &[
        b"1111111111",
        b"1........1",
        b"1111111111",
        b"1........1",
        b"1111111111",
    ];
    let mut map = map_from_rows(rows);
    let mut world = World::new(ART);
    world.add_enemy(Enemy::new(
        EnemyKind::Guard,
        tenths(25),
        tenths(15),
        0,
        true,
    ));
    // The player is in the other corridor, behind a wall: never seen.
    let player = Player {
        x: tenths(55),
        y: tenths(35),
        angle: 0,
    };
    let mut xs = Vec::new();
    let mut frames = std::collections::BTreeSet::new();
    // 0.55 tiles a second: 2400 tics take it east 6 tiles, west 7 and east again.
    for _ in 0..2400 {
        world.tic(&mut map, &player);
        let guard = world.enemies()[0];
        xs.push(guard.x);
        // Seen from the east, walking shows frames 1..=4 of rotation 0 or 4.
        frames.insert(guard.sprite_frame(guard.x + Fixed::ONE, guard.y) % 5);
        assert!(!guard.noticed && guard.state == State::Patrol);
    }
    // From cell centre to cell centre, end to end of the corridor.
    let (low, high) = (*xs.iter().min().unwrap(), *xs.iter().max().unwrap());
    assert_eq!((low, high), (tenths(15), tenths(85)));
    assert_eq!(frames.into_iter().collect::<Vec<_>>(), [1, 2, 3, 4]);
    // In the same corridor, ahead of it: seen, it reacts after its delay and chases.
    let mut world = World::new(ART);
    world.add_enemy(Enemy::new(
        EnemyKind::Guard,
        tenths(25),
        tenths(15),
        0,
        true,
    ));
    let player = Player {
        x: tenths(75),
        y: tenths(15),
        angle: trig::HALF_TURN,
    };
    world.tic(&mut map, &player);
    let guard = world.enemies()[0];
    assert!(guard.noticed && guard.reaction > 0 && guard.state == State::Patrol);
    for _ in 0..guard.reaction {
        world.tic(&mut map, &player);
    }
    assert_ne!(world.enemies()[0].state, State::Patrol);
    // Behind a standing guard, farther than 1.5 tiles: never noticed; nearer: noticed.
    let mut world = World::new(ART);
    world.add_enemy(Enemy::new(
        EnemyKind::Guard,
        tenths(55),
        tenths(15),
        trig::HALF_TURN,
        false,
    ));
    assert!(!world.enemies()[0].sees(&map, &world, &player));
    for _ in 0..200 {
        world.tic(&mut map, &player);
    }
    assert!(!world.enemies()[0].noticed);
    let near = Player {
        x: tenths(65),
        ..player
    };
    assert!(world.enemies()[0].sees(&map, &world, &near));
}

#[test]
fn the_first_level_shows_everything_the_world_has() {
    let bytes = magic_rays_tools::packer::default_pack_bytes().expect("the default pack builds");
    let pack = Pack::open(bytes.as_slice()).unwrap();
    let mut map = Map::empty(1, 1).unwrap();
    let info = pack.load_level(0, &mut map).unwrap();
    let things: Vec<_> = (0..info.thing_count)
        .map(|i| pack.thing(0, i).unwrap().kind)
        .collect();
    let has = |wanted: &dyn Fn(&ThingKind) -> bool| things.iter().any(wanted);
    assert!(has(&|k| matches!(k, ThingKind::Door { lock: None, .. })));
    assert!(has(&|k| matches!(
        k,
        ThingKind::Door {
            lock: Some(Key::Gold),
            ..
        }
    )));
    assert!(has(&|k| matches!(k, ThingKind::PushWall)));
    for object in [
        ObjectKind::Pillar,
        ObjectKind::Lamp,
        ObjectKind::Plant,
        ObjectKind::Barrel,
        ObjectKind::Table,
    ] {
        assert!(has(&|k| *k == ThingKind::Object(object)), "{object:?}");
    }
    for pickup in [
        PickupKind::Treasure,
        PickupKind::Chest,
        PickupKind::Health,
        PickupKind::KeyGold,
    ] {
        assert!(has(&|k| *k == ThingKind::Pickup(pickup)), "{pickup:?}");
    }
    assert!(has(&|k| matches!(k, ThingKind::Enemy { patrol: true, .. })));
    assert!(has(&|k| matches!(
        k,
        ThingKind::Enemy { patrol: false, .. }
    )));
    let mut world = World::new(Art::from_pack(&pack).unwrap());
    world.load(&pack, 0, info.thing_count).unwrap();
    assert_eq!(
        world.doors().len()
            + world.push_walls().len()
            + world.props().len()
            + world.enemies().len(),
        things.len(),
        "every thing fits in the world"
    );
}

/// The default pack with one level: a room of `full` (a capacity's limit of such things, as
/// the tools accept) and one thing of another capacity, whose record is then rewritten into
/// `extra` and the pack resealed, so that the level holds one thing past the capacity.
fn pack_past_a_capacity(full: char, limit: usize, extra: ThingKind) -> Vec<u8> {
    use magic_rays::things::{Difficulty, EnemyKind, Facing, Thing};
    let (spare_mark, spare) = if full == 'p' {
        let guard = EnemyKind::Guard;
        let (kind, facing, patrol) = (guard, Facing::North, false);
        (
            'n',
            ThingKind::Enemy {
                kind,
                facing,
                patrol,
                from_difficulty: Difficulty::Easy,
            },
        )
    } else {
        ('p', ThingKind::Object(ObjectKind::Pillar))
    };
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("core_past_a_capacity");
    std::fs::create_dir_all(&dir).unwrap();
    let map = dir.join(format!("full_of_{}.map", full as u32));
    let mut marks = vec![full; limit];
    marks.push(spare_mark);
    std::fs::write(&map, textmap::room_with(&marks)).unwrap();
    let mut spec = magic_rays_tools::packer::default_spec().unwrap();
    spec.levels = vec![map];
    spec.demo = None;
    let mut bytes = magic_rays_tools::packer::build_pack(&spec).expect("the tools accept it");
    // The spare thing stands in the cell after the start and the `limit` things.
    let (x, y) = (1 + (limit + 1) % 62, 1 + (limit + 1) / 62);
    let spare = Thing {
        x: x as u8,
        y: y as u8,
        kind: spare,
    }
    .encode();
    let levels = Pack::open(bytes.as_slice())
        .unwrap()
        .section(magic_rays::pack::TAG_LEVELS)
        .unwrap();
    let start = levels.offset as usize;
    let found = bytes[start..start + levels.len as usize]
        .windows(spare.len())
        .position(|record| record == spare)
        .expect("the spare thing's record is in the level")
        + start;
    let replacement = Thing {
        x: x as u8,
        y: y as u8,
        kind: extra,
    }
    .encode();
    bytes[found..found + replacement.len()].copy_from_slice(&replacement);
    magic_rays_tools::input_checks::reseal(&mut bytes);
    bytes
}

#[test]
fn a_level_past_a_capacity_is_refused_by_the_loader_not_cut_short() {
    use magic_rays::pack::{Capacity, PackError};
    use magic_rays::things::{Difficulty, EnemyKind, Facing};
    let past_each = [
        (
            '-',
            Capacity::Doors,
            ThingKind::Door {
                orientation: DoorOrientation::WestEast,
                lock: Some(Key::Gold),
            },
        ),
        ('p', Capacity::Props, ThingKind::Pickup(PickupKind::KeyGold)),
        (
            'n',
            Capacity::Enemies,
            ThingKind::Enemy {
                kind: EnemyKind::Guard,
                facing: Facing::North,
                patrol: false,
                from_difficulty: Difficulty::Easy,
            },
        ),
    ];
    for (mark, capacity, extra) in past_each {
        let bytes = pack_past_a_capacity(mark, capacity.limit(), extra);
        let pack = Pack::open(bytes.as_slice()).unwrap();
        let mut map = Map::empty(1, 1).unwrap();
        let info = pack.load_level(0, &mut map).unwrap();
        assert_eq!(usize::from(info.thing_count), capacity.limit() + 1);
        let mut world = World::new(Art::from_pack(&pack).unwrap());
        let refused = world.load(&pack, 0, info.thing_count);
        assert_eq!(refused, Err(PackError::TooMany(capacity)), "{capacity:?}");
        let message = refused.unwrap_err().message();
        let limit = capacity.limit().to_string();
        assert!(message.contains(capacity.name()), "{message}");
        assert!(message.contains(&limit), "{message} names {limit}");
    }
}

#[test]
fn the_capacities_are_wolfenstein_3ds_at_least() {
    use magic_rays::pack::Capacity;
    assert!(Capacity::Doors.limit() >= 64);
    assert!(Capacity::Props.limit() >= 400);
    assert!(Capacity::Enemies.limit() >= 150);
}

#[test]
fn every_push_wall_a_level_marks_is_loaded_and_each_can_be_pushed() {
    // Every other cell of the room's top rows a push-wall: 1,000 of them.
    let mut marks = vec!['.'; 2000];
    for (index, mark) in marks.iter_mut().enumerate() {
        if index % 2 == 1 {
            *mark = '%';
        }
    }
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("core_push_walls");
    std::fs::create_dir_all(&dir).unwrap();
    let map_file = dir.join("push_walls.map");
    std::fs::write(&map_file, textmap::room_with(&marks)).unwrap();
    let mut spec = magic_rays_tools::packer::default_spec().unwrap();
    spec.levels = vec![map_file];
    spec.demo = None;
    let bytes = magic_rays_tools::packer::build_pack(&spec).expect("the tools accept it");
    let pack = Pack::open(bytes.as_slice()).unwrap();
    let mut map = Map::empty(1, 1).unwrap();
    let info = pack.load_level(0, &mut map).unwrap();
    let mut world = World::new(Art::from_pack(&pack).unwrap());
    world.load(&pack, 0, info.thing_count).unwrap();
    assert_eq!(world.push_walls().len(), 1000);
    // The last one (cell 2000 after the start: row 1 + 2000 / 62, column 1 + 2000 % 62)
    // slides east into the empty cell beside it.
    let (x, y) = (1 + 2000 % 62, 1 + 2000 / 62);
    assert!(world.push_walls().contains(x, y));
    assert!(
        world.push(&mut map, x, y, (1, 0)),
        "the last push-wall moves"
    );
    assert!(!world.push_walls().contains(x, y));
    assert_eq!(world.push_walls().len(), 999);
    // A second push-wall in one cell is a malformed level, like a second door.
    let mut twice = World::new(Art::NONE);
    assert!(twice.add_push_wall(3, 4));
    assert!(!twice.add_push_wall(3, 4));
    assert!(!twice.add_push_wall(64, 0), "off the largest grid");
}
