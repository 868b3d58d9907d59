//! Golden frames: every named scene rendered with the game's default pack (its textures,
//! palette and bench map), checked by hash against the values below.
//!
//! The frames themselves are kept as PNGs in `tests/golden/` for review, and the test checks
//! that each PNG shows exactly the frame that has the hash, so a hash is never accepted
//! without a picture behind it. After a deliberate change to the renderer or the art, run
//! `MAGIC_RAYS_BLESS=1 cargo test --test core_golden -- --nocapture`, look at the new PNGs
//! and paste the printed hashes here. On a mismatch, the frame that came out is written
//! next to the test's temporary files and its path printed.

mod golden_check;

use magic_rays::map::Map;
use magic_rays::mock_vga::MockVga;
use magic_rays::pack::{Pack, PackTextures};
use magic_rays::scenes::{self, Layout, SCENES};
use magic_rays_tools::{packer, preview};

/// FNV-1a of each scene's 64000 pixels.
const GOLDEN: &[(&str, u32)] = &[
    ("flat_wall", 0x30d3a429),
    ("room_mirror", 0xd04508d4),
    ("corner_seam", 0xa9ee5f2e),
    ("bench_open", 0x741ffe89),
    ("bench_corridor", 0x6ac9764f),
    ("bench_nose", 0xe03b3c5c),
    ("bench_pillars", 0xe06e8d83),
    ("sprite_behind_wall", 0xe04fc3aa),
    ("sprite_before_wall", 0x2fc6cd26),
    ("sprite_screen_edge", 0xed535ac9),
    ("door_closed", 0x0519d984),
    ("door_half", 0xd0e220dd),
    ("door_open", 0x9d6283dd),
    ("pushwall_slide", 0x18d8d827),
    ("guard_r0", 0xf157fb36),
    ("guard_r1", 0x50e88925),
    ("guard_r2", 0x22fcdb1d),
    ("guard_r3", 0x080f7c9c),
    ("guard_r4", 0x6a93f564),
    ("guard_r5", 0x08eccd98),
    ("guard_r6", 0xa7ecf9cd),
    ("guard_r7", 0x137aee40),
    ("guard_firing", 0xb88382b6),
    ("guard_dying", 0xdd8979c8),
    ("guard_dead", 0x778e12c3),
    ("elite_standing", 0x70b1fb28),
    ("pistol_firing", 0x8bdab133),
    ("tally", 0x50331fd2),
];

#[test]
fn scenes_render_their_golden_frames() {
    let bytes = packer::default_pack_bytes().expect("the default pack builds");
    let pack = Pack::open(bytes.as_slice()).expect("the default pack opens");
    let mut bench = Map::empty(1, 1).unwrap();
    pack.load_bench_map(&mut bench)
        .expect("the pack has the bench map");
    let textures = PackTextures::new(&pack).expect("the pack has textures");
    let palette = preview::pack_palette(&pack).expect("the pack has a palette");
    let mut art = magic_rays::hud::HudArt::new();
    pack.load_hud(&mut art).expect("the pack has the HUD's art");
    let mut map = Map::empty(1, 1).unwrap();
    let mut failures = Vec::new();
    for scene in SCENES {
        if let Layout::Bench { frame } = scene.layout {
            let (x, y, angle) = pack.bench_camera(frame).expect("the bench frame exists");
            let camera = (scene.camera.x.0, scene.camera.y.0, scene.camera.angle);
            assert_eq!(
                camera,
                (x, y, angle),
                "{}: not bench.path frame {frame}",
                scene.name
            );
        }
        // Drawn over two different backgrounds: the scene must set every pixel.
        let frames = [0x5a, 0xa5].map(|background| {
            let mut vga = Box::new(MockVga::new());
            vga.palette = palette;
            vga.fill(background);
            scenes::render_scene(scene, &bench, &mut map, &mut *vga, &pack, &textures, &art);
            vga
        });
        assert!(
            frames[0].pixels == frames[1].pixels,
            "{}: pixels left unset",
            scene.name
        );
        if let Err(failure) = golden_check::check(scene.name, &frames[0], GOLDEN) {
            failures.push(failure);
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert!(
        golden_check::blessing() || GOLDEN.len() == SCENES.len(),
        "every scene has a golden hash"
    );
}
