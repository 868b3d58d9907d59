//! The same pixels in DOS: every named scene rendered by `/selftest` into VGA memory in
//! DOSBox hashes the same as the host core's rendering of it into the mock VGA.

mod common;

use common::{Report, built, file, run_game};
use magic_rays::map::Map;
use magic_rays::mock_vga::MockVga;
use magic_rays::pack::{Pack, PackTextures};
use magic_rays::scenes::{self, SCENES};

/// Each scene's hash on the host, rendered from the same pack the EXE carries.
fn host_hashes() -> Vec<(&'static str, u32)> {
    let pack = Pack::open(&built().pack[..]).expect("the built pack opens");
    let textures = PackTextures::new(&pack).expect("the pack has textures");
    let mut bench = Map::empty(1, 1).unwrap();
    pack.load_bench_map(&mut bench)
        .expect("the pack has the bench map");
    let mut map = bench.clone();
    SCENES
        .iter()
        .map(|scene| {
            let mut vga = Box::new(MockVga::new());
            scenes::render_scene(scene, &bench, &mut map, &mut *vga, &pack, &textures);
            (scene.name, vga.hash())
        })
        .collect()
}

#[test]
fn every_scene_hashes_the_same_in_dos_as_on_the_host() {
    let outcome = run_game("/selftest", &[]);
    let report = Report::parse(file(&outcome, "SELFTEST.TXT"));
    assert_eq!(report.get("result"), "pass", "{}", report.text);
    let host = host_hashes();
    assert_eq!(report.scenes.len(), host.len(), "{}", report.text);
    for (name, hash) in host {
        let dos = report
            .scenes
            .get(name)
            .unwrap_or_else(|| panic!("DOS did not render scene {name}:\n{}", report.text));
        assert_eq!(*dos, hash, "scene {name}: DOS {dos:08x}, host {hash:08x}");
    }
    // Different scenes give different frames, so equal hashes are not a coincidence.
    let mut distinct: Vec<u32> = report.scenes.values().copied().collect();
    distinct.sort_unstable();
    distinct.dedup();
    assert_eq!(distinct.len(), report.scenes.len());
}
