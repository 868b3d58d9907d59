//! Code past one 64 KiB segment: the program as three images, joined by far calls.
//!
//! Why: real mode reaches 64 KiB of code through CS, and LLVM's `code16` emits near calls
//! only, so code in one segment can never simply call code in another. The program is
//! therefore linked twice from this crate, and each link is a complete image:
//! - the **main image** (`linker.ld`): start-up, the play loop and everything a frame runs
//!   (casting, the wall and sprite stages, the scalers' calls), and the loop's instruments
//!   (`/play`, `/record`, `/shot`), in the first code segment;
//! - the **cold image** (the `cold` feature, `src/dos/cold.ld`): what a player's frame never
//!   runs, in the second code segment: the modes that do not play (`/selftest`, `/probe`,
//!   `/bench`, `/panic`, the usage and its errors) and the set-up work the main image hands
//!   it as services: checking the pack, loading a level, reading what a run draws with (the
//!   wall columns, the palette, the HUD's art) and generating the compiled scalers.
//!
//! Each image carries its own copy of whatever core code it uses, so no near call can cross:
//! the linker of one image cannot even name a function of the other. The images meet at
//! one place only, [`call_cold`]: a far call to the cold segment's entry (`src/dos/cold.rs`)
//! with a [`FarCall`] in the shared data segment. DS = ES = SS stay the same across the call
//! and the cold code runs on the caller's stack; the cold image's data (its rodata, data and
//! bss) lies at DS offsets below the main image's (the "cold window"), so the two images'
//! statics never overlap. What crosses the call is plain data passed by near pointer: the
//! `#[repr(C)]` structs here, and core values (a `Map`, a `World`) whose layout both images
//! take from the same compiled core; both images export [`SEGMENT_LAYOUT`], a fingerprint
//! of every type that crosses, and `tools exe` refuses to build an EXE whose images
//! disagree on it.
//!
//! Rules that keep it sound:
//! - a cold service touches no platform state of the main image (hooked vectors, the
//!   keyboard ring, the timer's count): its copies of those statics are its own. Whole modes
//!   (`/selftest`, ...) run before the main image hooks anything, and hook their own;
//! - a panic in the cold image restores what it hooked and comes back through the far call
//!   as [`STATUS_PANICKED`] with its message, and the main image ends the program as for a
//!   panic of its own;
//! - the main image finds the cold segment through [`SEGMENT_TABLE`], which `tools exe`
//!   writes when it lays out the EXE: the segments follow each other after the main code.
//!
//! The **menus image** (the `menus` feature, which takes in `cold`'s modules, its entry and
//! its panic path; its services are `src/dos/menus.rs`'s) is the third segment: the menu's
//! frames, the saved games, the options file and the high scores, called through
//! [`call_menus`] with the `MenuFrameCall` and `MenusStartCall` below. The data segment has
//! no room for a third window, so the menus image is linked by `cold.ld` too, its data at
//! the same DS offsets as the cold image's; `tools exe` puts its window's bytes (as long as
//! the cold window) in a block after the code segments, the third entry of
//! [`SEGMENT_TABLE`], and `call_menus` exchanges that block with the cold window before the
//! far call and again after it. That is sound because only one image's code runs at a time
//! and no interrupt handler reads either window (the main image's handlers use its own
//! data): each image finds its own statics whenever it runs. What the menus keep between
//! calls lives in the main image's `MenuState`; a `&'static str` the menus image stores
//! there (a message) points into its window and is read only by it.
//!
//! Adding another segment takes the same steps, in order: a feature and a linker script
//! (or the exchange above, when the data segment has no room for its window), its build in
//! `tools exe`, an entry in [`SEGMENT_TABLE`], which `link` fills from `mz::code_paragraphs`
//! as it does the others, an entry thunk like `cold_entry`, and a `call_*` like
//! [`call_cold`] that reads that entry. The disassembly test then checks the new segment's
//! branches too, once `code_ranges` lists it.

use core::mem::{align_of, size_of};

use magic_rays::cli::Options;
use magic_rays::hud::HudArt;
use magic_rays::map::Map;
use magic_rays::menu::Menu;
use magic_rays::music::Song;
use magic_rays::pack::{Pack, PackError};
use magic_rays::pointer::Pointer;
use magic_rays::save::LevelsId;
use magic_rays::scores::Scores;
use magic_rays::session::Session;
use magic_rays::sound::{EffectsAllowed, EffectsDevice};
use magic_rays::sound_cards::BlasterPlay;
use magic_rays::things::Difficulty;
use magic_rays::typing::NameEntry;
use magic_rays::world::{Art, World};

use super::far::{FarBlock, FarSpan};
use super::figures::TimedemoFigures;
use super::int21::DosError;
use super::scalers::Scalers;
use super::text::TextBuffer;
use super::textures::WallColumns;
use super::vga::BackBuffer;

/// Where the program is: what the main image's start-up learnt, handed to the cold image.
#[derive(Clone, Copy, Debug)]
#[repr(C)]
pub struct Startup {
    /// The PSP's segment.
    pub psp: u16,
    /// The main code segment (CS of the main image).
    pub code: u16,
    /// The data segment (DS = ES = SS).
    pub data: u16,
    /// The far data packed into the load module: from PSP + 0x10 up to the code segment.
    pub far_data: FarBlock,
}

/// Where DOS keeps the command tail in the PSP: a length byte, then the text.
const COMMAND_TAIL: u32 = 0x80;

impl Startup {
    /// The command tail DOS left in the PSP: up to 127 bytes, and how many.
    pub fn command_tail(&self) -> ([u8; 128], usize) {
        let mut tail = [0u8; 128];
        // SAFETY: the PSP is the 256-byte block DOS made for this program.
        let psp = unsafe { FarBlock::new(self.psp, 256) };
        let mut length = [0u8; 1];
        let _ = psp.copy_out(COMMAND_TAIL, &mut length);
        let length = usize::from(length[0]).min(127);
        let _ = psp.copy_out(COMMAND_TAIL + 1, &mut tail[..length]);
        (tail, length)
    }
}

/// The code segment this code runs in (CS).
pub fn code_segment() -> u16 {
    let cs: u16;
    // SAFETY: reading CS has no effect.
    unsafe {
        core::arch::asm!("mov {0:x}, cs", out(reg) cs, options(nomem, nostack, preserves_flags))
    };
    cs
}

/// Bytes of code in this image's segment (its linker script's `__text_end`).
#[cfg(feature = "cold")]
pub fn image_code_bytes() -> u32 {
    unsafe extern "C" {
        static __text_end: u8;
    }
    (&raw const __text_end) as u32
}

/// The sizes of the main image's parts, from its linker script's symbols.
#[derive(Clone, Copy, Debug)]
#[repr(C)]
pub struct NearLayout {
    /// Bytes of code: the main code segment.
    pub code: u32,
    /// Offset just past the read-only and initialised data (the cold window included).
    pub data: u32,
    /// Bytes of zeroed data.
    pub bss: u32,
    /// Bytes of stack.
    pub stack: u32,
    /// Offset of the stack's lowest byte.
    pub stack_bottom: u32,
    /// Offset just past the stack: the whole data segment's size.
    pub total: u32,
}

/// What a cold mode needs to know: where the program is and how its memory is laid out.
#[derive(Clone, Copy, Debug)]
#[repr(C)]
pub struct Boot {
    /// Segments and far data.
    pub startup: Startup,
    /// The main image's near layout (the stack's place, for the canary).
    pub near: NearLayout,
}

/// Bytes of a panic's message that come back from the cold segment.
pub const PANIC_TEXT_LEN: usize = 200;

/// One far call into the cold segment: which service, its argument, and room for a panic.
#[repr(C)]
pub struct FarCall {
    /// A `SERVICE_*` number.
    pub service: u32,
    /// The service's argument: a near pointer to the struct the service names.
    pub argument: u32,
    /// Bytes of [`FarCall::panic_text`] in use, when the call came back panicked.
    pub panic_len: u32,
    /// The panic's message, as the cold image's panic handler wrote it.
    pub panic_text: [u8; PANIC_TEXT_LEN],
}

/// Run the mode the command line asks for; the argument is a [`Boot`]. Never returns
/// (the mode exits the program), unless it panics.
pub const SERVICE_RUN_MODE: u32 = 1;

/// A level loader's work (the core's `LevelSource` for the pack, run in the cold segment);
/// the argument is a [`LevelCall`].
pub const SERVICE_LEVELS: u32 = 2;

/// Open and check the pack (the core's `Pack::open`); the argument is an [`OpenPackCall`].
pub const SERVICE_OPEN_PACK: u32 = 3;

/// The argument of [`SERVICE_OPEN_PACK`].
#[repr(C)]
pub struct OpenPackCall {
    /// Where the pack lies.
    pub far_data: FarBlock,
    /// The pack, or why it was refused.
    pub result: Result<Pack<FarBlock>, PackError>,
}

/// Allocate a DOS block and generate the compiled scalers into it (`Scalers::generate`);
/// the argument is a `Result<Scalers, DosError>` to write.
pub const SERVICE_SCALERS: u32 = 4;

/// Read what a run draws with from the pack: the walls' texture columns located, the
/// palette and the HUD's art; the argument is a [`DrawingCall`].
pub const SERVICE_DRAWING: u32 = 5;

/// The argument of [`SERVICE_DRAWING`]: where to put what it reads (the caller's own values,
/// so that nothing this large is copied on the stack).
#[repr(C)]
pub struct DrawingCall<'a, 'out> {
    /// The pack to read.
    pub pack: &'a Pack<FarBlock>,
    /// The palette, 256 x RGB.
    pub palette: &'out mut [u8; 768],
    /// The status bar's and the text's art.
    pub hud: &'out mut HudArt,
    /// The wall columns, or why the pack was refused.
    pub result: Result<WallColumns<'a>, PackError>,
}

/// Save the picture on screen as the next free `SHOTnnnn.BMP` (`shot::write_screenshot`);
/// the argument is a [`ScreenshotCall`].
pub const SERVICE_SCREENSHOT: u32 = 6;

/// The argument of [`SERVICE_SCREENSHOT`].
#[repr(C)]
pub struct ScreenshotCall<'a> {
    /// The frame whose shown page is saved.
    pub frame: &'a BackBuffer,
    /// The palette, 256 x RGB.
    pub palette: &'a [u8; 768],
    /// The screenshot's number, or why it could not be written.
    pub result: Result<u16, DosError>,
}

/// Format a report's closing lines (the timedemo's figures and the final state, by
/// `cold.rs`'s `write_timedemo` and `write_state`);
/// the argument is a [`ReportCall`].
pub const SERVICE_REPORT: u32 = 7;

/// Bytes of a report's closing lines: the timedemo's figures, the final state and the
/// stack's health, with room to spare.
pub const REPORT_TAIL: usize = 512;

/// The argument of [`SERVICE_REPORT`].
#[repr(C)]
pub struct ReportCall<'a> {
    /// The run's end.
    pub session: &'a Session,
    /// A timedemo's figures, written first, if the run was one.
    pub figures: Option<&'a TimedemoFigures>,
    /// The lines are appended here.
    pub text: &'a mut TextBuffer<REPORT_TAIL>,
}

/// Parse the command line (the core's `cli::parse`); the argument is a [`ParseCall`].
pub const SERVICE_PARSE: u32 = 8;

/// The argument of [`SERVICE_PARSE`].
#[repr(C)]
pub struct ParseCall<'a> {
    /// The command tail.
    pub tail: &'a [u8],
    /// What it asks for, or `None` when it is refused (the cold mode that prints the usage
    /// parses it again to say why).
    pub options: Option<Options<'a>>,
}

/// What a [`LevelCall`] asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u32)]
pub enum LevelWork {
    /// How many levels the pack has: into [`LevelCall::count`].
    Count = 1,
    /// The art every level shares: into `*art`.
    Art = 2,
    /// Level [`LevelCall::index`]: into `*map` and `*world`.
    Load = 3,
}

/// The argument of [`SERVICE_LEVELS`]: near pointers to the caller's values, and the result.
#[repr(C)]
pub struct LevelCall {
    /// What to do.
    pub work: LevelWork,
    /// The pack to read.
    pub pack: *const Pack<FarBlock>,
    /// The level to load (0-based), for [`LevelWork::Load`].
    pub index: u32,
    /// The level count, for [`LevelWork::Count`].
    pub count: u32,
    /// Where [`LevelWork::Art`] puts the art.
    pub art: *mut Art,
    /// Where [`LevelWork::Load`] puts the level's grid.
    pub map: *mut Map,
    /// Where [`LevelWork::Load`] puts the level's doors, push-walls and things.
    pub world: *mut World,
    /// How the work went.
    pub result: Result<(), PackError>,
}

/// Check the program file: its length against its header and its seal (the cold image's
/// `file_check`); the argument is a [`FileCheckCall`].
pub const SERVICE_CHECK_FILE: u32 = 9;

/// The argument of [`SERVICE_CHECK_FILE`].
#[repr(C)]
pub struct FileCheckCall {
    /// The PSP's segment: its environment names the program file.
    pub psp: u16,
    /// Whether the file is whole.
    pub intact: bool,
}

/// The AdLib music's work: whether an AdLib answers, or a song; the argument is a
/// [`MusicCall`].
pub const SERVICE_MUSIC: u32 = 10;

/// The argument of [`SERVICE_MUSIC`]: the song of a level.
#[repr(C)]
pub struct MusicCall<'a> {
    /// The pack whose songs are read.
    pub pack: &'a Pack<FarBlock>,
    /// The level (from 1) whose song is asked for, or 0 for the title's.
    pub level: u8,
    /// The song, read in place in the pack; `None` when the pack has none for the level or
    /// it fails its checks.
    pub song: Option<Song<FarSpan>>,
}

/// The menus segment (which has the room; the set-up runs once, at the start of play):
/// find the sound cards, choose the effects' device and set the Sound Blaster up for play
/// (its DMA buffer allocated, its speaker on, its interrupt handler installed and its IRQ
/// unmasked); the argument is an [`EffectsCall`].
pub const SERVICE_EFFECTS: u32 = 24;

/// The argument of [`SERVICE_EFFECTS`].
#[repr(C)]
pub struct EffectsCall<'a> {
    /// The pack, whose `DIGI` section the Sound Blaster plays.
    pub pack: &'a Pack<FarBlock>,
    /// The PSP's segment: its environment has the `BLASTER` variable.
    pub psp: u16,
    /// The main image's code segment and its Sound Blaster handler's offset there.
    pub handler: (u16, u16),
    /// What the command line allows.
    pub allowed: EffectsAllowed,
    /// Whether an AdLib answered its timer test (for the music too).
    pub adlib: bool,
    /// The device chosen.
    pub device: EffectsDevice,
    /// The Sound Blaster set up, when the device is [`EffectsDevice::Blaster`].
    pub blaster: Option<BlasterPlay>,
}

/// The menus segment: read the options file, the high scores and the slots' headers at the
/// start of play; the argument is a [`MenusStartCall`].
pub const SERVICE_MENUS_START: u32 = 20;

/// The menus segment: one frame of the menu or the high scores (the keys pressed handled,
/// a slot saved or loaded, the options file written, the page drawn over the view); the
/// argument is a [`MenuFrameCall`].
pub const SERVICE_MENU_FRAME: u32 = 21;

/// The menus segment: a game ended with these points on this level: the high scores are
/// shown, with the name to type if they rank; the argument is a [`MenuFrameCall`] (its
/// session is the ended game's).
pub const SERVICE_GAME_ENDED: u32 = 22;

/// The menus segment: the quick keys, F5 saves to the last slot used (or slot 0) and F9
/// loads it; the argument is a [`MenuFrameCall`] whose `quick` says which.
pub const SERVICE_QUICK: u32 = 23;

/// Bytes of the line the menus segment leaves for the status line ([`MenuState::notice`]).
pub const NOTICE_LEN: usize = 48;

/// What the menus show, if anything.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
#[allow(
    dead_code,
    reason = "the menus image makes the variants the main image reads"
)]
pub enum MenuScreen {
    /// Nothing: the game plays.
    Closed,
    /// The menu, over the paused view.
    Menu,
    /// The high scores, a new one's name typed at `typing` if it ranked.
    Scores,
}

/// The menus' state between frames: kept by the main image's play loop, worked by the
/// menus segment.
#[repr(C)]
pub struct MenuState {
    /// The menu, with the options as set and the slots as found.
    pub menu: Menu,
    /// What is shown.
    pub screen: MenuScreen,
    /// The high scores, as read from and written to `MAGICRAY.HI`.
    pub scores: Scores,
    /// Where a key on the high scores goes back to (when no name is being typed).
    pub scores_return: MenuScreen,
    /// The rank whose name is being typed on the high scores, if any.
    pub typing: Option<u8>,
    /// The name being typed there.
    pub entry: NameEntry,
    /// The pack's levels, which a saved game must be for.
    pub levels: LevelsId,
    /// The slot the quick keys use: the last one saved in or loaded from.
    pub last_slot: u8,
    /// A line for the status line (a bad line of the options file, a quick save's result),
    /// [`MenuState::notice_len`] bytes of it; the play loop shows it and clears it.
    pub notice: [u8; NOTICE_LEN],
    /// Bytes of [`MenuState::notice`] in use (0: none).
    pub notice_len: u8,
    /// The mouse's pointer over the menu (put in the middle each time it opens).
    pub pointer: Pointer,
}

/// The argument of [`SERVICE_MENUS_START`].
#[repr(C)]
pub struct MenusStartCall<'a> {
    /// Where the menus' state goes: the caller's place for it, not yet initialised; the
    /// service writes all of it.
    pub state: *mut MenuState,
    /// The pack, for the levels a saved game must be for.
    pub pack: &'a Pack<FarBlock>,
}

/// What the play loop must do after a frame of the menus.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
#[allow(
    dead_code,
    reason = "the menus image makes the variants the main image reads"
)]
pub enum MenuOutcome {
    /// Nothing: show the next frame of the menus (or play, when closed).
    Stay,
    /// Start a new game at this difficulty.
    NewGame(Difficulty),
    /// A saved game was loaded into the session and the map: draw everything anew.
    Loaded,
    /// End the program.
    Quit,
}

/// The argument of [`SERVICE_MENU_FRAME`], [`SERVICE_GAME_ENDED`] and [`SERVICE_QUICK`]:
/// the menus' state, the game they pause, and the frame's keys.
#[repr(C)]
pub struct MenuFrameCall<'a> {
    /// The menus' state.
    pub state: &'a mut MenuState,
    /// The game (saved from, loaded into).
    pub session: &'a mut Session,
    /// Its level's grid.
    pub map: &'a mut Map,
    /// The page being drawn into (the view already in it).
    pub frame: &'a mut BackBuffer,
    /// The font and colours.
    pub art: &'a HudArt,
    /// The keys that went down this frame, as key-table indices, [`MenuFrameCall::count`]
    /// of them.
    pub pressed: [u8; PRESSED_KEYS],
    /// How many of [`MenuFrameCall::pressed`] are in use.
    pub count: u8,
    /// Whether a Shift key is held (for the characters typed).
    pub shifted: bool,
    /// Whether the menu opens with this frame (on its main page).
    pub opening: bool,
    /// For [`SERVICE_QUICK`]: true saves, false loads.
    pub quick_save: bool,
    /// Whether the mouse works the menu: one was found and the options have it on.
    pub mouse: bool,
    /// What the play loop must do.
    pub outcome: MenuOutcome,
}

/// Draw the session's overlay (`Session::draw_overlay`: the automap instead of the view,
/// the lines of the title, the demo, a level's name, a death's red, game over, the tally)
/// into the page being drawn, so that its code stays out of the main segment; the argument
/// is an [`OverlayCall`]. The far call costs a few hundred cycles, on the frames that have
/// an overlay only.
pub const SERVICE_OVERLAY: u32 = 11;

/// The argument of [`SERVICE_OVERLAY`].
#[repr(C)]
pub struct OverlayCall<'a> {
    /// The frame drawn into.
    pub frame: &'a mut BackBuffer,
    /// The session whose overlay it is.
    pub session: &'a Session,
    /// The level's grid, for the automap.
    pub map: &'a Map,
    /// The text's art and the colours.
    pub art: &'a HudArt,
}

/// The most key presses one frame hands the menus.
pub const PRESSED_KEYS: usize = 8;

/// The call returned normally.
#[cfg(feature = "cold")]
pub const STATUS_DONE: u32 = 0;
/// The cold code panicked: [`FarCall::panic_text`] holds the message.
pub const STATUS_PANICKED: u32 = 0x5041_4E43;

/// A fingerprint of the layout of every type that crosses between the images.
const fn layout_fingerprint() -> u32 {
    let shapes = [
        (size_of::<Startup>(), align_of::<Startup>()),
        (size_of::<NearLayout>(), align_of::<NearLayout>()),
        (size_of::<Boot>(), align_of::<Boot>()),
        (size_of::<FarCall>(), align_of::<FarCall>()),
        (size_of::<FarBlock>(), align_of::<FarBlock>()),
        (size_of::<LevelCall>(), align_of::<LevelCall>()),
        (size_of::<Pack<FarBlock>>(), align_of::<Pack<FarBlock>>()),
        (size_of::<Map>(), align_of::<Map>()),
        (size_of::<World>(), align_of::<World>()),
        (size_of::<Art>(), align_of::<Art>()),
        (size_of::<OpenPackCall>(), align_of::<OpenPackCall>()),
        (
            size_of::<DrawingCall<'_, '_>>(),
            align_of::<DrawingCall<'_, '_>>(),
        ),
        (
            size_of::<ScreenshotCall<'_>>(),
            align_of::<ScreenshotCall<'_>>(),
        ),
        (size_of::<BackBuffer>(), align_of::<BackBuffer>()),
        (size_of::<ReportCall<'_>>(), align_of::<ReportCall<'_>>()),
        (size_of::<ParseCall<'_>>(), align_of::<ParseCall<'_>>()),
        (size_of::<Options<'_>>(), align_of::<Options<'_>>()),
        (size_of::<FileCheckCall>(), align_of::<FileCheckCall>()),
        (size_of::<MusicCall<'_>>(), align_of::<MusicCall<'_>>()),
        (size_of::<EffectsCall<'_>>(), align_of::<EffectsCall<'_>>()),
        (size_of::<BlasterPlay>(), align_of::<BlasterPlay>()),
        (size_of::<OverlayCall<'_>>(), align_of::<OverlayCall<'_>>()),
        (size_of::<HudArt>(), align_of::<HudArt>()),
        (size_of::<MenuState>(), align_of::<MenuState>()),
        (
            size_of::<MenusStartCall<'_>>(),
            align_of::<MenusStartCall<'_>>(),
        ),
        (
            size_of::<MenuFrameCall<'_>>(),
            align_of::<MenuFrameCall<'_>>(),
        ),
        (size_of::<MenuOutcome>(), align_of::<MenuOutcome>()),
        (size_of::<Session>(), align_of::<Session>()),
        (size_of::<TimedemoFigures>(), align_of::<TimedemoFigures>()),
        (
            size_of::<TextBuffer<REPORT_TAIL>>(),
            align_of::<TextBuffer<REPORT_TAIL>>(),
        ),
        (
            size_of::<Result<Scalers, DosError>>(),
            align_of::<Result<Scalers, DosError>>(),
        ),
        (
            size_of::<Result<(), PackError>>(),
            align_of::<Result<(), PackError>>(),
        ),
    ];
    let mut hash = 0x811C_9DC5_u32;
    let mut i = 0;
    while i < shapes.len() {
        hash = (hash ^ shapes[i].0 as u32).wrapping_mul(0x0100_0193);
        hash = (hash ^ shapes[i].1 as u32).wrapping_mul(0x0100_0193);
        i += 1;
    }
    hash
}

/// The layout fingerprint, exported for `tools exe` to compare between the images.
#[unsafe(no_mangle)]
#[used]
pub static SEGMENT_LAYOUT: u32 = layout_fingerprint();

#[cfg(not(feature = "cold"))]
pub use main_side::*;

/// The main image's side: its layout, and the far call into the cold segment.
#[cfg(not(feature = "cold"))]
mod main_side {
    use core::arch::asm;
    use core::sync::atomic::{AtomicU16, Ordering};

    use magic_rays::session::LevelSource;

    use super::*;

    /// Paragraphs from the main code segment to each other code segment, written into the
    /// file by `tools exe` (`0xFFFF` until then: an image run without its cold segment).
    #[unsafe(no_mangle)]
    #[unsafe(link_section = ".data.segment_table")]
    pub static SEGMENT_TABLE: [AtomicU16; 3] = [const { AtomicU16::new(0xFFFF) }; 3];

    /// [`SEGMENT_TABLE`]'s entry of the cold segment.
    const COLD_SEGMENT: usize = 0;
    /// [`SEGMENT_TABLE`]'s entry of the menus segment.
    const MENUS_SEGMENT: usize = 1;
    /// [`SEGMENT_TABLE`]'s entry of the menus image's data block: the bytes of its data
    /// window while they are not swapped in.
    const MENUS_DATA: usize = 2;

    unsafe extern "C" {
        static __cold_window: u8;
    }

    unsafe extern "C" {
        static __text_end: u8;
        static __image_end: u8;
        static __bss_start: u8;
        static __bss_end: u8;
        static __stack_bottom: u8;
        static __stack_top: u8;
    }

    impl NearLayout {
        /// The layout this image was linked with.
        pub fn current() -> Self {
            let text_end = (&raw const __text_end) as u32;
            let image_end = (&raw const __image_end) as u32;
            let bss_start = (&raw const __bss_start) as u32;
            let bss_end = (&raw const __bss_end) as u32;
            let stack_bottom = (&raw const __stack_bottom) as u32;
            let stack_top = (&raw const __stack_top) as u32;
            Self {
                code: text_end,
                data: image_end,
                bss: bss_end - bss_start,
                stack: stack_top - stack_bottom,
                stack_bottom,
                total: stack_top,
            }
        }
    }

    /// Calls `service` of the cold segment with `argument` (a near pointer to the struct
    /// the service names). A panic on the far side ends the program here, with its message.
    pub fn call_cold(service: u32, argument: u32) {
        call_far(COLD_SEGMENT, service, argument);
    }

    /// Calls `service` of the menus segment (`src/dos/menus.rs`) with `argument`, as
    /// [`call_cold`] calls the cold one's. The menus image's data lies at the same DS
    /// offsets as the cold image's (the data segment has no room for both): its bytes are
    /// exchanged with the cold window's for the call, and back after it, so each image
    /// finds its own statics.
    pub fn call_menus(service: u32, argument: u32) {
        exchange_menus_window();
        call_far(MENUS_SEGMENT, service, argument);
        exchange_menus_window();
    }

    /// Exchanges the cold window's bytes (DS offsets from 0) with the menus image's data
    /// block, dword by dword.
    fn exchange_menus_window() {
        let cs = super::code_segment();
        let distance = SEGMENT_TABLE[MENUS_DATA].load(Ordering::Relaxed);
        if distance == 0xFFFF {
            panic!("a code segment is missing: build the EXE with `cargo exe`");
        }
        let block = cs.wrapping_add(distance);
        let window = (&raw const __cold_window) as u32;
        // SAFETY: `tools exe` put the menus image's data block at `block`, as long as the
        // cold window (it refuses a longer one), and the window is whole dwords (its end is
        // aligned to 16). Only the main image's flow of control runs here: no cold or menus
        // code runs while their bytes are exchanged, and no interrupt handler touches the
        // window (they use the main image's data). ES is put back before the block ends.
        unsafe {
            asm!(
                "push es",
                "mov es, {block:x}",
                "xor {at:e}, {at:e}",
                "2:",
                "cmp {at:e}, {window:e}",
                "jae 3f",
                "mov {word:e}, es:[{at:e}]",
                "xchg {word:e}, [{at:e}]",
                "mov es:[{at:e}], {word:e}",
                "add {at:e}, 4",
                "jmp 2b",
                "3:",
                "pop es",
                block = in(reg) block,
                window = in(reg) window,
                at = out(reg) _,
                word = out(reg) _,
            );
        }
    }

    /// The far call into the code segment `segment` of [`SEGMENT_TABLE`].
    fn call_far(segment: usize, service: u32, argument: u32) {
        let cs = super::code_segment();
        let distance = SEGMENT_TABLE[segment].load(Ordering::Relaxed);
        if distance == 0xFFFF {
            panic!("a code segment is missing: build the EXE with `cargo exe`");
        }
        // The far pointer, as `lcall` reads it: offset 0 (the entry), then the segment.
        let target: [u16; 2] = [0, cs.wrapping_add(distance)];
        let mut call = FarCall {
            service,
            argument,
            panic_len: 0,
            panic_text: [0; PANIC_TEXT_LEN],
        };
        let status: u32;
        // SAFETY: `tools exe` laid the other image's code at `target` (its entry at offset
        // 0) and its data in a window below this image's data, so the far call reaches code
        // that uses only its own statics and the stack it is called on. The entry keeps EBX,
        // ESI, EDI and EBP, leaves the direction flag clear and returns with `lretw`; the
        // Rust code behind it follows the C convention (EAX, ECX, EDX are clobbered). `call`
        // and `target` live on this stack, which the other image shares (DS = SS).
        unsafe {
            asm!(
                "lcallw *(%ecx)",
                in("ecx") &raw const target,
                in("edx") &raw mut call,
                lateout("eax") status,
                clobber_abi("C"),
                options(att_syntax),
            );
        }
        if status == STATUS_PANICKED {
            let len = (call.panic_len as usize).min(PANIC_TEXT_LEN);
            super::super::exit::report_panic(&call.panic_text[..len]);
        }
    }

    /// Opens and checks the pack in `far_data`, in the cold segment: the main image keeps
    /// none of the code that checks a pack.
    pub fn open_pack(far_data: FarBlock) -> Result<Pack<FarBlock>, PackError> {
        let mut call = OpenPackCall {
            far_data,
            result: Err(PackError::Truncated),
        };
        call_cold(SERVICE_OPEN_PACK, (&raw mut call) as u32);
        call.result
    }

    /// What a run draws with, read from `pack` in the cold segment: the palette into
    /// `palette`, the HUD's art into `hud`, and the wall columns.
    pub fn drawing<'a>(
        pack: &'a Pack<FarBlock>,
        palette: &mut [u8; 768],
        hud: &mut HudArt,
    ) -> Result<WallColumns<'a>, PackError> {
        let mut call = DrawingCall {
            pack,
            palette,
            hud,
            result: Err(PackError::Truncated),
        };
        call_cold(SERVICE_DRAWING, (&raw mut call) as u32);
        call.result
    }

    /// Saves the picture on screen as the next free `SHOTnnnn.BMP`, in the cold segment, and
    /// returns its number.
    pub fn write_screenshot(frame: &BackBuffer, palette: &[u8; 768]) -> Result<u16, DosError> {
        let mut call = ScreenshotCall {
            frame,
            palette,
            result: Err(DosError(0)),
        };
        call_cold(SERVICE_SCREENSHOT, (&raw mut call) as u32);
        call.result
    }

    /// Draws `session`'s overlay into `frame` in the cold segment (see [`SERVICE_OVERLAY`]).
    pub fn draw_overlay(frame: &mut BackBuffer, session: &Session, map: &Map, art: &HudArt) {
        let mut call = OverlayCall {
            frame,
            session,
            map,
            art,
        };
        call_cold(SERVICE_OVERLAY, (&raw mut call) as u32);
    }

    /// Appends a report's closing lines to `text`, formatted in the cold segment: the
    /// timedemo's `figures` if any, then the final state of `session`.
    pub fn format_report(
        text: &mut TextBuffer<REPORT_TAIL>,
        session: &Session,
        figures: Option<&TimedemoFigures>,
    ) {
        let mut call = ReportCall {
            session,
            figures,
            text,
        };
        call_cold(SERVICE_REPORT, (&raw mut call) as u32);
    }

    /// The command line `tail` parsed, in the cold segment (the parser runs once); `None`
    /// when it is refused.
    pub fn parse_command_line(tail: &[u8]) -> Option<Options<'_>> {
        let mut call = ParseCall {
            tail,
            options: None,
        };
        call_cold(SERVICE_PARSE, (&raw mut call) as u32);
        call.options
    }

    /// Whether the program file is whole (its length and its seal), checked in the cold
    /// segment, which reads the file.
    pub fn program_file_is_intact(psp: u16) -> bool {
        let mut call = FileCheckCall { psp, intact: false };
        call_cold(SERVICE_CHECK_FILE, (&raw mut call) as u32);
        call.intact
    }

    /// The sound cards found, the effects' device chosen for `allowed` and the Sound
    /// Blaster set up for play, in the menus segment (about 110 ms, for the AdLib's timer
    /// test): the call, its `adlib`, `device` and `blaster` filled in. The Blaster's
    /// interrupt goes to `handler` (an offset in this code segment).
    pub fn find_effects<'a>(
        pack: &'a Pack<FarBlock>,
        psp: u16,
        allowed: EffectsAllowed,
        handler: u16,
    ) -> EffectsCall<'a> {
        let mut call = EffectsCall {
            pack,
            psp,
            handler: (super::code_segment(), handler),
            allowed,
            adlib: false,
            device: EffectsDevice::Off,
            blaster: None,
        };
        call_menus(SERVICE_EFFECTS, (&raw mut call) as u32);
        call
    }

    /// The song of `level` (from 1; 0 for the title's), found and checked in the cold
    /// segment; `None` when the pack has none.
    pub fn song(pack: &Pack<FarBlock>, level: u8) -> Option<Song<FarSpan>> {
        let mut call = MusicCall {
            pack,
            level,
            song: None,
        };
        call_cold(SERVICE_MUSIC, (&raw mut call) as u32);
        call.song
    }

    /// Generates the compiled scalers, in the cold segment: the main image keeps none of the
    /// code that assembles them.
    pub fn generate_scalers() -> Result<Scalers, DosError> {
        let mut result = Err(DosError(0));
        call_cold(SERVICE_SCALERS, (&raw mut result) as u32);
        result
    }

    /// The pack's levels, loaded by the cold segment: the main image keeps none of the code
    /// that decodes a level.
    pub struct ColdLevels<'a>(pub &'a Pack<FarBlock>);

    impl ColdLevels<'_> {
        /// Has the cold segment do `work` with `call`'s pointers, and returns the call.
        fn call(
            &self,
            work: LevelWork,
            index: u16,
            art: *mut Art,
            map: *mut Map,
            world: *mut World,
        ) -> LevelCall {
            let mut call = LevelCall {
                work,
                pack: self.0,
                index: u32::from(index),
                count: 0,
                art,
                map,
                world,
                result: Ok(()),
            };
            call_cold(SERVICE_LEVELS, (&raw mut call) as u32);
            call
        }
    }

    impl LevelSource for ColdLevels<'_> {
        fn level_count(&self) -> u16 {
            let none = core::ptr::null_mut();
            self.call(LevelWork::Count, 0, none, none.cast(), none.cast())
                .count as u16
        }

        fn art(&self) -> Result<Art, PackError> {
            let mut art = Art::NONE;
            let none = core::ptr::null_mut();
            self.call(LevelWork::Art, 0, &raw mut art, none, none.cast())
                .result
                .map(|()| art)
        }

        fn load(&self, index: u16, map: &mut Map, world: &mut World) -> Result<(), PackError> {
            self.call(LevelWork::Load, index, core::ptr::null_mut(), map, world)
                .result
        }
    }
}
