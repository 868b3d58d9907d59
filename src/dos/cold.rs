//! The cold image's entry: the far call from the main image lands here (see
//! [`super::segments`]).
//!
//! `cold_entry` is at offset 0 of the cold code segment. It keeps DS in this segment for the
//! cold image's own interrupt handlers, saves the registers the C convention keeps (EBX,
//! ESI, EDI, EBP) and the stack pointer, and calls [`dispatch`] with the [`FarCall`]; a
//! normal return and a panic (which puts the saved stack pointer back) both leave through
//! the same `lretw`.
// The menus image has this entry and panic path, with its own services behind them: the
// cold services' imports are unused there.
#![cfg_attr(
    feature = "menus",
    allow(
        unused_imports,
        reason = "the cold services are not in the menus image"
    )
)]

use core::arch::{asm, global_asm};
use core::sync::atomic::{AtomicU32, Ordering};

use magic_rays::cli::{self, Command};
use magic_rays::hardware::{PIT_CLOCK_HZ, tics_in_pit_counts};
use magic_rays::music::{Song, TITLE_SONG, level_song};
use magic_rays::pack::Pack;
use magic_rays::screen::FrameStage;
use magic_rays::session::{LevelSource, Session};
use magic_rays::sound::EffectsAllowed;

use super::exit::{self, ExitCode, pack_failure, require_vga};
use super::far::{FarBlock, FarSpan};
use super::figures::{TimedemoFigures, WORST_FRAMES};
use super::int21::{self, DosError};
use super::scalers::Scalers;
use super::segments::{
    Boot, DrawingCall, FarCall, FileCheckCall, LevelCall, LevelWork, MusicCall, NearLayout,
    OpenPackCall, OverlayCall, PANIC_TEXT_LEN, ParseCall, REPORT_TAIL, ReportCall,
    SERVICE_CHECK_FILE, SERVICE_DRAWING, SERVICE_LEVELS, SERVICE_MUSIC, SERVICE_OPEN_PACK,
    SERVICE_OVERLAY, SERVICE_PARSE, SERVICE_REPORT, SERVICE_RUN_MODE, SERVICE_SCALERS,
    SERVICE_SCREENSHOT, STATUS_DONE, STATUS_PANICKED, ScreenshotCall,
};
use super::text::Console;
use super::text::TextBuffer;
use super::textures::WallColumns;
use super::{bench, breaks, file_check, selftest, shot};

/// The stack pointer at entry, after the saved registers: where a panic unwinds to.
#[unsafe(no_mangle)]
static COLD_SAVED_ESP: AtomicU32 = AtomicU32::new(0);
/// The call being served (a near pointer to its [`FarCall`]), for the panic handler.
static CURRENT_CALL: AtomicU32 = AtomicU32::new(0);
/// The main image's layout, from the [`Boot`] of the mode being run.
static MAIN_LAYOUT: [AtomicU32; 6] = [const { AtomicU32::new(0) }; 6];

global_asm!(
    ".section .text.start, \"ax\"",
    ".globl cold_entry",
    "cold_entry:",
    "movw %ds, %cs:isr_data_segment",
    "pushl %ebp",
    "pushl %ebx",
    "pushl %esi",
    "pushl %edi",
    "movl %esp, COLD_SAVED_ESP",
    "pushl %edx",
    "calll {dispatch}",
    "addl $4, %esp",
    ".globl cold_return",
    "cold_return:",
    "popl %edi",
    "popl %esi",
    "popl %ebx",
    "popl %ebp",
    "cld",
    "lretw",
    // This image's interrupt handlers reach their data by loading DS from here.
    ".globl isr_data_segment",
    "isr_data_segment:",
    ".word 0",
    dispatch = sym dispatch,
    options(att_syntax),
);

/// Serves one far call; returns its status to the main image. The menus image (the `menus`
/// feature) has this entry too, with its own services behind it (`super::menus`).
extern "C" fn dispatch(call: *mut FarCall) -> u32 {
    CURRENT_CALL.store(call as u32, Ordering::Relaxed);
    // SAFETY: the main image passes a pointer to a live `FarCall` on its stack (DS = SS).
    let (service, argument) = unsafe { ((*call).service, (*call).argument) };
    #[cfg(feature = "menus")]
    super::menus::serve(service, argument);
    #[cfg(not(feature = "menus"))]
    serve(service, argument);
    STATUS_DONE
}

/// Serves one of the cold image's services. Built for size: a frame calls one at most (the
/// overlay), and the cold segment is nearly full.
#[cfg(not(feature = "menus"))]
#[optimize(size)]
fn serve(service: u32, argument: u32) {
    match service {
        SERVICE_RUN_MODE => {
            // SAFETY: for this service the argument is a pointer to the caller's `Boot`.
            let boot = unsafe { *(argument as *const Boot) };
            run_mode(&boot)
        }
        SERVICE_LEVELS => {
            // SAFETY: for this service the argument is a pointer to the caller's
            // `LevelCall`, whose pointers name the caller's live values (null where the work
            // needs none); nothing else touches them during the call.
            let call = unsafe { &mut *(argument as *mut LevelCall) };
            serve_levels(call);
        }
        SERVICE_OPEN_PACK => {
            // SAFETY: for this service the argument is a pointer to the caller's
            // `OpenPackCall`, which nothing else touches during the call.
            let call = unsafe { &mut *(argument as *mut OpenPackCall) };
            call.result = Pack::open(call.far_data);
        }
        SERVICE_DRAWING => {
            // SAFETY: for this service the argument is a pointer to the caller's
            // `DrawingCall`, which nothing else touches during the call.
            let call = unsafe { &mut *(argument as *mut DrawingCall<'_, '_>) };
            let pack = call.pack;
            call.result = pack
                .palette(call.palette)
                .and_then(|()| pack.load_hud(call.hud))
                .and_then(|()| WallColumns::open(pack));
        }
        SERVICE_SCREENSHOT => {
            // SAFETY: for this service the argument is a pointer to the caller's
            // `ScreenshotCall`, which nothing else touches during the call; GS still holds
            // VGA memory's segment, as the main image set it (no Rust code changes GS).
            let call = unsafe { &mut *(argument as *mut ScreenshotCall<'_>) };
            call.result = shot::write_screenshot(call.frame, call.palette);
        }
        SERVICE_REPORT => {
            // SAFETY: for this service the argument is a pointer to the caller's
            // `ReportCall`, whose references are the caller's live values.
            let call = unsafe { &mut *(argument as *mut ReportCall<'_>) };
            if let Some(figures) = call.figures {
                write_timedemo(call.text, figures);
            }
            write_state(call.text, call.session);
        }
        SERVICE_PARSE => {
            // SAFETY: for this service the argument is a pointer to the caller's
            // `ParseCall`, whose tail is the caller's live command line.
            let call = unsafe { &mut *(argument as *mut ParseCall<'_>) };
            call.options = cli::parse(call.tail).ok();
        }
        SERVICE_SCALERS => {
            // SAFETY: for this service the argument is a pointer to the caller's result,
            // which nothing else touches during the call.
            let result = unsafe { &mut *(argument as *mut Result<Scalers, DosError>) };
            *result = Scalers::generate();
        }
        SERVICE_CHECK_FILE => {
            // SAFETY: for this service the argument is a pointer to the caller's
            // `FileCheckCall`, which nothing else touches during the call.
            let call = unsafe { &mut *(argument as *mut FileCheckCall) };
            call.intact = file_check::program_file_is_intact(call.psp);
        }
        SERVICE_MUSIC => {
            // SAFETY: for this service the argument is a pointer to the caller's
            // `MusicCall`, whose pack is the caller's live value.
            let call = unsafe { &mut *(argument as *mut MusicCall<'_>) };
            call.song = song_of(call.pack, call.level);
        }
        SERVICE_OVERLAY => {
            // SAFETY: for this service the argument is a pointer to the caller's
            // `OverlayCall`, whose references are the caller's live values; GS still holds
            // VGA memory's segment, as the main image set it (no Rust code changes GS).
            let call = unsafe { &mut *(argument as *mut OverlayCall<'_>) };
            call.session.draw_overlay(call.frame, call.map, call.art);
        }
        _ => panic!("a service the cold segment does not have"),
    }
}

/// The song of `level` (from 1; 0 for the title's), checked whole, as a span of the pack's
/// far memory that the main image's player reads in place.
fn song_of(pack: &Pack<FarBlock>, level: u8) -> Option<Song<FarSpan>> {
    let index = if level == 0 {
        TITLE_SONG
    } else {
        level_song(level, pack.song_count())?
    };
    let section = pack.song_bytes(index).ok()?.section();
    Song::open(FarSpan::new(*pack.source(), section.offset, section.len)?).ok()
}

/// What the command line allows the effects.
fn effects_allowed(options: &cli::Options<'_>) -> EffectsAllowed {
    EffectsAllowed {
        sound: options.sound,
        blaster: options.blaster,
        adlib: options.adlib_effects,
    }
}

/// Does a [`LevelCall`]'s work with the core's own level loader (`LevelSource` for the pack).
fn serve_levels(call: &mut LevelCall) {
    // SAFETY: the caller's pack, alive for the call; a `Pack<FarBlock>` has the same layout
    // in both images (`SEGMENT_LAYOUT`).
    let pack = unsafe { &*call.pack };
    match call.work {
        LevelWork::Count => call.count = u32::from(LevelSource::level_count(pack)),
        LevelWork::Art => {
            call.result = pack.art().map(|art| {
                // SAFETY: for this work `art` points at the caller's `Art`.
                unsafe { *call.art = art };
            });
        }
        LevelWork::Load => {
            // SAFETY: for this work `map` and `world` point at the caller's values, which
            // nothing else borrows during the call.
            let (map, world) = unsafe { (&mut *call.map, &mut *call.world) };
            call.result = pack.load(call.index as u16, map, world);
        }
    }
}

impl NearLayout {
    /// The main image's layout, as the mode being run was told it.
    pub fn current() -> Self {
        let [code, data, bss, stack, stack_bottom, total] = MAIN_LAYOUT
            .each_ref()
            .map(|word| word.load(Ordering::Relaxed));
        Self {
            code,
            data,
            bss,
            stack,
            stack_bottom,
            total,
        }
    }
}

/// Runs the mode the command line asks for. Built for size: it runs once.
#[optimize(size)]
fn run_mode(boot: &Boot) -> ! {
    let near = boot.near;
    let words = [
        near.code,
        near.data,
        near.bss,
        near.stack,
        near.stack_bottom,
        near.total,
    ];
    for (slot, word) in MAIN_LAYOUT.iter().zip(words) {
        slot.store(word, Ordering::Relaxed);
    }
    let (tail, length) = boot.startup.command_tail();
    let options = match cli::parse(&tail[..length]) {
        Ok(options) => options,
        Err(error) => {
            report_cli_error(&error);
            Console::print(cli::USAGE.as_bytes());
            exit::exit(ExitCode::Usage)
        }
    };
    // The probe reports the vectors as the program found them.
    if options.command != Command::Probe {
        breaks::hook();
    }
    match options.command {
        Command::Panic => {
            // With a file half written, as a panic in a report's formatting would leave it:
            // the way out deletes its temporary name (`int21::abandon_pending`).
            let _half_written = int21::AtomicFile::create(b"PANIC.TXT\0");
            panic!("forced by the /panic switch")
        }
        Command::Probe => selftest::probe(&boot.startup, effects_allowed(&options)),
        Command::SelfTest => selftest::run(&boot.startup),
        Command::Bench => {
            require_vga();
            let pack = Pack::open(boot.startup.far_data).unwrap_or_else(|e| pack_failure(e));
            bench::run(&pack)
        }
        // The main image plays; it sends nothing else here.
        Command::Shot | Command::Play => exit::exit(ExitCode::Usage),
        Command::Help => {
            Console::print(cli::USAGE.as_bytes());
            exit::exit(ExitCode::Ok)
        }
    }
}

/// Prints why the command line was refused.
fn report_cli_error(error: &cli::CliError<'_>) {
    let (what, word): (&[u8], &[u8]) = match error {
        cli::CliError::UnknownSwitch(word) => (b"unknown switch ", word),
        cli::CliError::UnexpectedArgument(word) => (b"unexpected argument ", word),
        cli::CliError::MissingValue(word) => (b"a value is needed after ", word),
        cli::CliError::BadValue(word) => (b"bad value ", word),
        cli::CliError::TwoCommands => (b"give only one switch", b""),
    };
    for part in [b"MAGICRAY: ".as_slice(), what, word, b"\r\n"] {
        let _ = int21::write(1, part);
    }
}

/// Puts back what this image hooked and returns to the main image as [`STATUS_PANICKED`]
/// with `text`, from wherever the panic happened.
pub fn return_panicked(text: &[u8]) -> ! {
    exit::restore();
    int21::abandon_pending();
    breaks::unhook();
    let call = CURRENT_CALL.load(Ordering::Relaxed) as *mut FarCall;
    let len = text.len().min(PANIC_TEXT_LEN);
    // SAFETY: `dispatch` stored the live call's pointer before running any service, and a
    // panic can only happen inside a service; the call lives on the caller's stack, above
    // the saved stack pointer, so unwinding to that pointer keeps it.
    let call = unsafe { &mut *call };
    call.panic_text[..len].copy_from_slice(&text[..len]);
    call.panic_len = len as u32;
    // SAFETY: `cold_entry` saved this stack pointer after pushing the registers that
    // `cold_return` pops; nothing below it is needed again.
    unsafe {
        asm!(
            "movl COLD_SAVED_ESP, %esp",
            "movl ${status}, %eax",
            "jmp cold_return",
            status = const STATUS_PANICKED,
            options(noreturn, att_syntax),
        );
    }
}

/// Appends the timedemo's figures: `frames`, `tics`, `fps_total`, `fps_worst_second`,
/// `pit_hz`, `pit_total` and each stage's PIT counts (`pit_update`, ...).
pub fn write_timedemo(text: &mut TextBuffer<REPORT_TAIL>, figures: &TimedemoFigures) {
    let frames = figures.frames;
    let total: u32 = figures.counts.iter().sum();
    // Frames a second, in hundredths, for `frames` frames in `counts` PIT counts (from the
    // counts a frame, which keeps to 32 bits: a frame is over 1,000 counts).
    let rate = |frames: u32, counts: u32| PIT_CLOCK_HZ * 100 / (counts / frames.max(1)).max(1);
    text.decimal(b"frames", frames);
    text.decimal(b"tics", tics_in_pit_counts(u64::from(total)) as u32);
    text.hundredths(b"fps_total", rate(frames, total));
    let worst = if frames > WORST_FRAMES {
        rate(WORST_FRAMES, figures.worst)
    } else {
        rate(frames, total)
    };
    text.hundredths(b"fps_worst_second", worst);
    text.decimal(b"pit_hz", PIT_CLOCK_HZ);
    text.decimal(b"pit_total", total);
    for (stage, &counts) in FrameStage::ALL.iter().zip(&figures.counts) {
        text.push_bytes(b"pit_");
        text.decimal(stage.name(), counts);
    }
}

/// Appends the final state of a run, for the host to compare with its replay: `level`,
/// `phase`, `x`, `y`, `angle`, `game_tics`, `score`, `health`.
pub fn write_state(text: &mut TextBuffer<REPORT_TAIL>, session: &Session) {
    let player = session.game.player;
    text.decimal(b"level", u32::from(session.level()));
    text.decimal(b"phase", session.phase() as u32);
    text.decimal(b"x", player.x.0 as u32);
    text.decimal(b"y", player.y.0 as u32);
    text.decimal(b"angle", u32::from(player.angle));
    text.decimal(b"game_tics", session.game.tics);
    text.decimal(b"score", session.world.score);
    text.decimal(b"health", u32::from(session.world.health));
}
