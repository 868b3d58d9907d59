//! The self-test scenes' hashes as the host core renders them: what `/selftest` in DOS (or
//! in the browser) must report for the same pack, scene by scene.

use magic_rays::map::Map;
use magic_rays::mock_vga::MockVga;
use magic_rays::pack::{Pack, PackTextures};
use magic_rays::scenes::{self, SCENES};

/// Each scene's name and the FNV-1a hash of its frame, rendered from `pack` (the bytes of a
/// whole pack, as the EXE carries it), in [`SCENES`] order.
pub fn host_scene_hashes(pack: &[u8]) -> Result<Vec<(&'static str, u32)>, String> {
    let pack = Pack::open(pack).map_err(|e| e.message().to_string())?;
    let textures = PackTextures::new(&pack).map_err(|e| e.message().to_string())?;
    let mut bench = Map::empty(1, 1).map_err(|_| "no map".to_string())?;
    pack.load_bench_map(&mut bench)
        .map_err(|e| e.message().to_string())?;
    let mut map = bench.clone();
    let mut art = magic_rays::hud::HudArt::new();
    pack.load_hud(&mut art)
        .map_err(|e| e.message().to_string())?;
    Ok(SCENES
        .iter()
        .map(|scene| {
            let mut vga = Box::new(MockVga::new());
            scenes::render_scene(scene, &bench, &mut map, &mut *vga, &pack, &textures, &art);
            (scene.name, vga.hash())
        })
        .collect())
}
