//! `/selftest` and `/probe`: checks run inside DOS, written to a file the host tests read.
//!
//! `SELFTEST.TXT` has one `key=value` line per fact or check (and `scene NAME hash=HEX`
//! lines for rendered scenes), then `result=pass` or `result=fail`. `PROBE.TXT` records the
//! video mode and the interrupt vectors this program hooks, so a test can run the probe after
//! another run and see that everything was put back.

use magic_rays::hash::Fnv1a;
use magic_rays::hud::HudArt;
use magic_rays::map::Map;
use magic_rays::pack::{ByteSource, Pack, PackError, TAG_DEMO, TAG_LEVELS};
use magic_rays::scenes::{self, SCENES};
use magic_rays::session::LevelSource;
use magic_rays::sound::EffectsAllowed;
use magic_rays::sound_cards::{PIC_1, PIC_2};
use magic_rays::world::World;

use super::exit::{self, ExitCode};
use super::far::FarBlock;
use super::int21::{self, MIN_DOS_MAJOR};
use super::port::Port;
use super::scalers::Scalers;
use super::segments::{self, NearLayout, Startup};
use super::sound_cards::{self, SoundCards};
use super::text::TextBuffer;
use super::textures::WallColumns;
use super::vga::{self, BackBuffer};
use super::{bios, stack};

/// The report's capacity: far more than the lines it has.
const REPORT_BYTES: usize = 4096;
/// The interrupt vectors the program hooks: the timer (IRQ 0), the keyboard (IRQ 1), a
/// Sound Blaster's IRQ 5 or 7 (`src/dos/blaster.rs`, in the main image), Ctrl-Break,
/// Ctrl-C and critical errors (see [`super::breaks`]).
pub const HOOKED_VECTORS: [u8; 7] = [0x08, 0x09, 0x0D, 0x0F, 0x1B, 0x23, 0x24];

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

/// Runs every check, writes `SELFTEST.TXT` and exits (0 when all passed). Built for size:
/// the code segment is the scarce resource, and the frames it draws are built for speed.
#[optimize(size)]
pub fn run(startup: &Startup) -> ! {
    let mut report = TextBuffer::<REPORT_BYTES>::new();
    let mut pass = true;

    let (major, minor) = int21::version();
    pass &= major >= MIN_DOS_MAJOR;
    let mut version = *b"0.00";
    version[0] += major % 10;
    version[2] += minor / 10 % 10;
    version[3] += minor % 10;
    report.field(b"dos_version", &version);

    let vga = bios::has_vga();
    pass &= vga;
    report.field(b"vga", if vga { b"present" } else { b"missing" });

    let near = NearLayout::current();
    let near_fits = near.code <= 0x10000 && near.total < 0x10000;
    pass &= near_fits;
    report.decimal(b"near_code", near.code);
    report.decimal(b"near_data", near.data);
    report.decimal(b"near_bss", near.bss);
    report.decimal(b"near_stack", near.stack);
    report.decimal(b"near_data_total", near.total);
    report.field(b"near_fits", if near_fits { b"yes" } else { b"no" });
    report.hex(b"psp_segment", u32::from(startup.psp), 4);
    report.hex(b"code_segment", u32::from(startup.code), 4);
    report.hex(b"data_segment", u32::from(startup.data), 4);
    // This check runs in the cold image: its own code segment and size.
    report.hex(b"cold_segment", u32::from(segments::code_segment()), 4);
    report.decimal(b"cold_code", segments::image_code_bytes());

    let far_len = startup.far_data.len();
    report.decimal(b"far_block", far_len);
    match Pack::open(startup.far_data) {
        Ok(pack) => {
            report.field(b"pack", b"ok");
            report.decimal(b"far_bytes", pack.total_len());
            let far = far_hash(&startup.far_data, pack.total_len());
            report.hex(b"far_checksum", far, 8);
            report.hex(b"pack_checksum", pack.checksum(), 8);
            report.decimal(b"pack_sections", pack.sections().len() as u32);
            for section in pack.sections() {
                let tag = section.tag.trim_ascii_end();
                report.push_bytes(b"pack_section_");
                report.decimal(tag, section.len);
            }
            // Every section the game reads, read as the game reads it.
            match read_as_the_game_does(&pack) {
                Ok(()) => report.field(b"game_sections", b"ok"),
                Err(error) => {
                    pass = false;
                    report.field(b"game_sections", b"bad");
                    report.field(b"game_sections_error", error.message().as_bytes());
                }
            }
            let scenes = if vga {
                render_scenes(&pack, &mut report)
            } else {
                Ok(())
            };
            if let Err(error) = scenes {
                pass = false;
                report.field(b"scenes", error.as_bytes());
            }
        }
        Err(error) => {
            pass = false;
            report.field(b"pack", b"bad");
            report.field(b"pack_error", error.message().as_bytes());
        }
    }

    let canary = stack::canary_intact();
    pass &= canary;
    let used = stack::deepest_use();
    report.field(b"stack_canary", if canary { b"intact" } else { b"broken" });
    report.decimal(b"stack_deepest", used);
    report.decimal(b"stack_margin", near.stack.saturating_sub(used));
    report.push_bytes(SoundCards::find(startup.psp).report().as_bytes());

    pass &= !report.overflowed();
    report.field(b"result", if pass { b"pass" } else { b"fail" });
    if int21::write_file(b"SELFTEST.TXT\0", report.as_bytes()).is_err() {
        exit::fail(ExitCode::WriteFailed, "cannot write SELFTEST.TXT");
    }
    exit::exit(if pass {
        ExitCode::Ok
    } else {
        ExitCode::SelfTestFailed
    })
}

/// Renders every named scene into the back buffer, shows it, reads it back from VGA memory
/// and reports its hash (the host test renders the same scenes and compares), after
/// `scalers=`: `all`, or `whole` when DOS had no room for the clipped walls' compiled scalers
/// (see [`super::scalers`]), whose walls are then drawn by other code. Out of line, like
/// [`read_as_the_game_does`]: each holds a world and maps, and inlined into [`run`] their
/// frames would be on the stack at once.
#[inline(never)]
#[optimize(size)]
fn render_scenes<const N: usize>(
    pack: &Pack<FarBlock>,
    report: &mut TextBuffer<N>,
) -> Result<(), &'static str> {
    let textures = WallColumns::open(pack).map_err(|e| e.message())?;
    let mut palette = [0u8; 768];
    pack.palette(&mut palette).map_err(|e| e.message())?;
    let mut bench = Map::empty(1, 1).map_err(|_| "no map")?;
    pack.load_bench_map(&mut bench).map_err(|e| e.message())?;
    let mut map = bench.clone();
    let mut art = HudArt::new();
    pack.load_hud(&mut art).map_err(|e| e.message())?;
    // Without memory for even the whole walls' scalers the game cannot run: nor can the
    // test of its frames, which says so as the game would (exit code 6).
    let mut frame = Scalers::generate()
        .map(BackBuffer::new)
        .unwrap_or_else(|_| exit::fail(ExitCode::NoMemory, "not enough memory for the frame"));
    let scalers: &[u8] = if frame.clipped_scalers() {
        b"all"
    } else {
        b"whole"
    };
    report.field(b"scalers", scalers);
    frame.enter_mode();
    vga::set_palette(&palette);
    // Each scene's hash against the host's, which the tools put in the pack.
    let mut all_match = true;
    for (index, scene) in SCENES.iter().enumerate() {
        scenes::render_scene(scene, &bench, &mut map, &mut frame, pack, &textures, &art);
        frame.flip();
        let hash = frame.shown_hash();
        report.push_bytes(b"scene ");
        report.push_bytes(scene.name.as_bytes());
        report.hex(b" hash", hash, 8);
        all_match &= pack.scene_hash(index) == Ok(hash);
    }
    exit::restore();
    if all_match {
        Ok(())
    } else {
        Err("a scene's pixels differ from the host's (SCNH)")
    }
}

/// Reads every section the game reads, as the game reads it (the palette, the HUD, the art
/// every level shares, each level with its things, the attract demo), so that a pack the
/// game would refuse fails the self-test too.
#[inline(never)]
fn read_as_the_game_does(pack: &Pack<FarBlock>) -> Result<(), PackError> {
    let mut palette = [0u8; 768];
    pack.palette(&mut palette)?;
    pack.load_hud(&mut HudArt::new())?;
    WallColumns::open(pack)?;
    let mut world = World::new(LevelSource::art(pack)?);
    let mut map = Map::empty(1, 1).map_err(|_| PackError::BadSection(TAG_LEVELS))?;
    for index in 0..LevelSource::level_count(pack) {
        LevelSource::load(pack, index, &mut map, &mut world)?;
    }
    if pack.section(TAG_DEMO).is_ok() {
        pack.demo()?;
    }
    Ok(())
}

/// Writes `PROBE.TXT` (video mode, hooked vectors, the sound cards and the effects' device
/// that play would choose for the command line's `allowed`) and exits.
pub fn probe(startup: &Startup, allowed: EffectsAllowed) -> ! {
    let psp = startup.psp;
    let mut report = TextBuffer::<{ sound_cards::REPORT_BYTES }>::new();
    report.hex(b"video_mode", u32::from(bios::mode()), 2);
    // SAFETY: reading the PICs' mask registers has no effect.
    let masks = unsafe {
        u32::from(Port::<u8>::new(PIC_1 + 1).read())
            | u32::from(Port::<u8>::new(PIC_2 + 1).read()) << 8
    };
    report.hex(b"pic_masks", masks, 4);
    let speaker: &[u8] = if super::sound::is_sounding() {
        b"on"
    } else {
        b"off"
    };
    report.field(b"speaker", speaker);
    for number in HOOKED_VECTORS {
        let (segment, offset) = int21::vector(number);
        let mut name = *b"vector_00";
        name[7..].copy_from_slice(super::text::hex_digits(u32::from(number), 2, &mut [0; 8]));
        report.hex(&name, u32::from(segment) << 16 | u32::from(offset), 8);
    }
    let cards = SoundCards::find(psp);
    report.push_bytes(cards.report().as_bytes());
    sound_cards::report_effects(&mut report, &cards, allowed, startup.far_data);
    if int21::write_file(b"PROBE.TXT\0", report.as_bytes()).is_err() {
        exit::fail(ExitCode::WriteFailed, "cannot write PROBE.TXT");
    }
    exit::exit(ExitCode::Ok)
}
