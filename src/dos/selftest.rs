//! `/selftest` and `/probe`: checks run inside DOS, written to a file the host tests read.
//!
//! `SELFTEST.TXT` has one `key=value` line per fact or check (and `scene NAME hash=HEX`
//! lines for rendered scenes), then `result=pass` or `result=fail`. `PROBE.TXT` records the
//! video mode and the interrupt vectors this program hooks, so a test can run the probe after
//! another run and see that everything was put back.

use core::fmt::Write;

use magic_rays::hash::Fnv1a;
use magic_rays::map::Map;
use magic_rays::pack::{ByteSource, Pack, PackTextures};
use magic_rays::scenes::{self, SCENES};
use magic_rays::screen::FRAME_BYTES;

use super::app::{self, MIN_DOS_MAJOR};
use super::exit::{self, ExitCode};
use super::far::FarBlock;
use super::start::{NearLayout, Startup};
use super::text::TextBuffer;
use super::vga::{self, BackBuffer};
use super::{bios, int21, stack};

/// The report's capacity: far more than the lines it has.
const REPORT_BYTES: usize = 4096;
/// The interrupt vectors the program hooks: the timer (IRQ 0) and the keyboard (IRQ 1).
pub const HOOKED_VECTORS: [u8; 2] = [0x08, 0x09];

/// Hashes `len` bytes of a far block from its start, in chunks.
fn far_hash(block: &FarBlock, len: u32) -> u32 {
    let mut hasher = Fnv1a::new();
    let mut chunk = [0u8; 512];
    let mut offset = 0;
    while offset < len {
        let n = (len - offset).min(chunk.len() as u32) as usize;
        block.read(offset, &mut chunk[..n]);
        hasher.update(&chunk[..n]);
        offset += n as u32;
    }
    hasher.finish()
}

/// Runs every check, writes `SELFTEST.TXT` and exits (0 when all passed).
pub fn run(startup: &Startup) -> ! {
    let mut report = TextBuffer::<REPORT_BYTES>::new();
    let mut pass = true;

    let (major, minor) = int21::version();
    pass &= major >= MIN_DOS_MAJOR;
    let _ = writeln!(report, "dos_version={major}.{minor:02}");

    let vga = bios::has_vga();
    pass &= vga;
    let _ = writeln!(report, "vga={}", if vga { "present" } else { "missing" });

    let near = NearLayout::current();
    let near_fits = near.code <= 0x10000 && near.total < 0x10000;
    pass &= near_fits;
    let _ = writeln!(report, "near_code={}", near.code);
    let _ = writeln!(report, "near_data={}", near.data);
    let _ = writeln!(report, "near_bss={}", near.bss);
    let _ = writeln!(report, "near_stack={}", near.stack);
    let _ = writeln!(report, "near_data_total={}", near.total);
    let _ = writeln!(report, "near_fits={}", if near_fits { "yes" } else { "no" });
    let _ = writeln!(report, "psp_segment={:04X}", startup.psp);
    let _ = writeln!(report, "code_segment={:04X}", startup.code);
    let _ = writeln!(report, "data_segment={:04X}", startup.data);

    let far_len = startup.far_data.len();
    let _ = writeln!(report, "far_block={far_len}");
    match Pack::open(startup.far_data) {
        Ok(pack) => {
            let _ = writeln!(report, "pack=ok");
            let _ = writeln!(report, "far_bytes={}", pack.total_len());
            let far = far_hash(&startup.far_data, pack.total_len());
            let _ = writeln!(report, "far_checksum={far:08x}");
            let _ = writeln!(report, "pack_checksum={:08x}", pack.checksum());
            let _ = writeln!(report, "pack_sections={}", pack.sections().len());
            for section in pack.sections() {
                let tag = core::str::from_utf8(&section.tag).unwrap_or("????");
                let _ = writeln!(report, "pack_section_{}={}", tag.trim_end(), section.len);
            }
            let scenes = if vga {
                render_scenes(&pack, &mut report)
            } else {
                Ok(())
            };
            if let Err(error) = scenes {
                pass = false;
                let _ = writeln!(report, "scenes=failed ({error})");
            }
        }
        Err(error) => {
            pass = false;
            let _ = writeln!(report, "pack=bad ({})", error.message());
        }
    }

    let canary = stack::canary_intact();
    pass &= canary;
    let used = stack::deepest_use();
    let _ = writeln!(
        report,
        "stack_canary={}",
        if canary { "intact" } else { "broken" }
    );
    let _ = writeln!(report, "stack_deepest={used}");
    let _ = writeln!(report, "stack_margin={}", near.stack.saturating_sub(used));

    pass &= !report.overflowed();
    let _ = writeln!(report, "result={}", if pass { "pass" } else { "fail" });
    if int21::write_file(b"SELFTEST.TXT\0", report.as_bytes()).is_err() {
        app::fail(ExitCode::WriteFailed, "cannot write SELFTEST.TXT");
    }
    exit::exit(if pass {
        ExitCode::Ok
    } else {
        ExitCode::SelfTestFailed
    })
}

/// Renders every named scene into the back buffer, shows it, reads it back from VGA memory
/// and reports its hash (the host test renders the same scenes and compares).
fn render_scenes<const N: usize>(
    pack: &Pack<FarBlock>,
    report: &mut TextBuffer<N>,
) -> Result<(), &'static str> {
    let textures = PackTextures::new(pack).map_err(|e| e.message())?;
    let mut palette = [0u8; 768];
    pack.palette(&mut palette).map_err(|e| e.message())?;
    let mut bench = Map::empty(1, 1).map_err(|_| "no map")?;
    pack.load_bench_map(&mut bench).map_err(|e| e.message())?;
    let mut map = bench.clone();
    let mut frame = BackBuffer::allocate().map_err(|_| "no memory for the back buffer")?;
    exit::enter_mode_13h();
    vga::set_palette(&palette);
    for scene in SCENES {
        scenes::render_scene(scene, &bench, &mut map, &mut frame, &textures);
        frame.copy_to_vga();
        let hash = far_hash(&vga::vga_memory(), FRAME_BYTES as u32);
        let _ = writeln!(report, "scene {} hash={hash:08x}", scene.name);
    }
    exit::restore();
    Ok(())
}

/// Writes `PROBE.TXT` (video mode, hooked vectors) and exits.
pub fn probe() -> ! {
    let mut report = TextBuffer::<256>::new();
    let _ = writeln!(report, "video_mode={:02X}", bios::mode());
    for number in HOOKED_VECTORS {
        let (segment, offset) = int21::vector(number);
        let _ = writeln!(report, "vector_{number:02X}={segment:04X}:{offset:04X}");
    }
    if int21::write_file(b"PROBE.TXT\0", report.as_bytes()).is_err() {
        app::fail(ExitCode::WriteFailed, "cannot write PROBE.TXT");
    }
    exit::exit(ExitCode::Ok)
}
