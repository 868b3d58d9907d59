//! The wall stage's shortcut, checked against the walk: a ray between two rays that saw the
//! same face clearly is settled by a `FaceRun`, and that must give exactly the hit its own
//! walk gives, on the bench map (pillars, long walls, corners) from many places and in the
//! scenes with doors and a sliding push-wall.

use magic_rays::camera::Camera;
use magic_rays::fixed::Fixed;
use magic_rays::map::Map;
use magic_rays::pack::Pack;
use magic_rays::raycast::{MAX_DISTANCE, NoObstacles, Obstacles, RayCaster, SeenFace, Sighting};
use magic_rays::render::walls::column_ray;
use magic_rays::scenes::SCENES;
use magic_rays::trig::ANGLES;
use magic_rays::world::{Art, World};
use magic_rays_tools::packer;

/// Column gaps between the two outer rays: the wall stage's lookahead and more.
const GAPS: [usize; 4] = [2, 3, 8, 16];

/// For every pair of columns `GAPS` apart that saw the same face clearly, checks that each
/// column between gets from the face run the hit its walk gets; returns how many it checked.
fn check_camera<O: Obstacles + ?Sized>(map: &Map, obstacles: &O, camera: &Camera) -> usize {
    let caster = RayCaster::new(map, obstacles, camera.position(), MAX_DISTANCE);
    let (dir, plane) = (camera.dir(), camera.plane());
    let rays: Vec<_> = (0..=320u16 + 16)
        .map(|x| column_ray(dir, plane, x))
        .collect();
    let sightings: Vec<Sighting> = rays.iter().map(|&ray| caster.sight(ray)).collect();
    let mut checked = 0;
    for gap in GAPS {
        for left in 0..sightings.len() - gap {
            let right = left + gap;
            let face = sightings[left].face;
            if face == SeenFace::NONE || face != sightings[right].face {
                continue;
            }
            let run = caster.face_run(&sightings[right]);
            assert_eq!(run.face(), face);
            for between in left + 1..right {
                let walked = sightings[between];
                if let Some(hit) = run.hit(rays[between]) {
                    assert_eq!(
                        Some(hit),
                        walked.hit,
                        "camera {camera:?}, columns {left}..{right}, column {between}"
                    );
                    assert_eq!(walked.face, face, "column {between} saw it clearly");
                    checked += 1;
                }
            }
        }
    }
    checked
}

/// The default pack's bench map and its path's cameras.
fn bench() -> (Map, Vec<Camera>) {
    let bytes = packer::default_pack_bytes().expect("the default pack builds");
    let pack = Pack::open(bytes.as_slice()).expect("the default pack opens");
    let mut map = Map::empty(1, 1).unwrap();
    pack.load_bench_map(&mut map)
        .expect("the pack has the bench map");
    let cameras = (0..pack.bench_camera_count().unwrap())
        .map(|frame| {
            let (x, y, angle) = pack.bench_camera(frame).unwrap();
            Camera::new(Fixed(x), Fixed(y), angle)
        })
        .collect();
    (map, cameras)
}

#[test]
fn face_runs_settle_the_bench_map_as_the_walk_does_from_everywhere() {
    let (map, cameras) = bench();
    let mut checked = 0;
    for camera in &cameras {
        checked += check_camera(&map, &NoObstacles, camera);
    }
    // A grid of places over the whole map, at odd fractions, in many directions: rays past
    // the pillars' corners and along the long walls.
    let tiles = |sixteenths: i32| Fixed(sixteenths << 12);
    for y in (19..map.height() as i32 * 16 - 16).step_by(21) {
        for x in (17..map.width() as i32 * 16 - 16).step_by(23) {
            if map.cell(x >> 4, y >> 4) != Some(0) {
                continue;
            }
            for angle in (0..ANGLES).step_by(331) {
                checked +=
                    check_camera(&map, &NoObstacles, &Camera::new(tiles(x), tiles(y), angle));
            }
        }
    }
    assert!(
        checked > 1_000_000,
        "only {checked} rays were settled by a face"
    );
}

#[test]
fn face_runs_settle_the_scenes_with_doors_and_a_push_wall_as_the_walk_does() {
    let (bench_map, _) = bench();
    let mut map = Map::empty(1, 1).unwrap();
    let mut world = Box::new(World::new(Art::NONE));
    let mut checked = 0;
    for scene in SCENES {
        let camera = scene.setup(&bench_map, &mut map);
        scene.setup_world(&mut map, &mut world);
        // The scene's own view, then the whole turn from the same place.
        checked += check_camera(&map, &*world, &camera);
        for angle in (0..ANGLES).step_by(97) {
            let turned = Camera::new(camera.x, camera.y, angle);
            checked += check_camera(&map, &*world, &turned);
        }
    }
    assert!(
        checked > 100_000,
        "only {checked} rays were settled by a face"
    );
}

#[test]
fn a_ray_through_a_door_cell_sees_its_wall_but_not_clearly() {
    let scene = magic_rays::scenes::find("door_open").expect("the scene exists");
    let mut map = Map::empty(1, 1).unwrap();
    let camera = scene.setup(&Map::empty(1, 1).unwrap(), &mut map);
    let mut world = Box::new(World::new(Art::NONE));
    scene.setup_world(&mut map, &mut world);
    let caster = RayCaster::new(&map, &*world, camera.position(), MAX_DISTANCE);
    let sightings: Vec<Sighting> = (0..320)
        .map(|x| caster.sight(column_ray(camera.dir(), camera.plane(), x)))
        .collect();
    let through_the_door = sightings
        .iter()
        .filter(|s| s.hit.is_some() && s.face == SeenFace::NONE)
        .count();
    let clear = sightings
        .iter()
        .filter(|s| s.face != SeenFace::NONE)
        .count();
    // The open doorway is in the middle of the view, walls either side of it.
    assert!(
        through_the_door > 10,
        "{through_the_door} columns saw past the door"
    );
    assert!(clear > 100, "{clear} columns saw a wall clearly");
    assert_eq!(through_the_door + clear, 320, "every column sees a wall");
}
