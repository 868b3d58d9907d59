//! The play loop: input, update, draw, present, until Esc.
//!
//! One frame, as data: the keyboard ring is decoded into the table of keys held, the table
//! becomes the core's session [`Input`] (controls, a key pressed, the tics since the last
//! frame from the 70 Hz timer), the session plays those tics and draws the frame into the back
//! buffer (the VGA page not on screen), the status bar is redrawn when it changed, and the
//! page is flipped onto the screen at the next vertical retrace. F12 saves the frame as a
//! BMP, F11 switches the frame-rate counter, Tab shows the automap.
//!
//! Switches change the loop: `/record FILE` keeps the controls of every tic in far memory
//! and writes them as a demo, with the final state in `STATE.TXT`; `/play FILE` plays a demo
//! one tic a frame (so every frame comes out as on the host) and writes `PLAY.TXT`, with the
//! hash of every 35th frame, the final state, and whether the level was finished; `/shot`
//! saves the first frame and leaves.

use core::cell::Cell;

use magic_rays::cli::{Command, Options};
use magic_rays::controls::{Controls, KeyTable, ScancodeDecoder, scancode};
use magic_rays::demo::{self, Demo};
use magic_rays::game::{TICS_PER_SECOND, tics_since};
use magic_rays::hud::{self, FrameRate, HudArt, Status};
use magic_rays::map::Map;
use magic_rays::pack::{ByteSource, Pack, TAG_DEMO};
use magic_rays::screenshot::shot_name;
use magic_rays::session::{Input, Phase, Session};

use super::app::{fail, pack_failure};
use super::exit::{self, ExitCode};
use super::far::FarBlock;
use super::int21::{self, DosError};
use super::text::TextBuffer;
use super::textures::WallColumns;
use super::vga::{self, BackBuffer};
use super::{keyboard, selftest, shot, sound, stack, timer};

/// Paragraphs asked of DOS for a recording: 64 KiB, one byte a tic, over 15 minutes.
const RECORDING_PARAGRAPHS: u16 = 0x1000;
/// Frames between two hashes written by `/play`.
pub const PLAY_HASH_INTERVAL: u32 = 35;
/// Scancodes of the keys the platform handles itself.
const F11: u8 = 0x57;
/// How long a message (such as a screenshot's name) stays on screen.
const MESSAGE_TICS: u32 = 2 * TICS_PER_SECOND;

/// A far block of [`RECORDING_PARAGRAPHS`] from DOS.
fn recording_block() -> FarBlock {
    let segment = int21::allocate(RECORDING_PARAGRAPHS)
        .unwrap_or_else(|_| fail(ExitCode::NoMemory, "not enough memory to record"));
    // SAFETY: DOS just gave this program the block at `segment`.
    unsafe { FarBlock::new(segment, u32::from(RECORDING_PARAGRAPHS) * 16) }
}

/// The controls of every tic, kept in far memory while playing (`/record`).
struct Recording {
    block: FarBlock,
    tics: u32,
}

impl Recording {
    /// Appends `tics` tics of `controls`; what does not fit is dropped.
    fn push(&mut self, controls: &Controls, tics: u32) {
        let run = [controls.to_byte(); 64];
        let mut left = tics;
        while left > 0 {
            let n = left.min(run.len() as u32);
            let offset = demo::HEADER_LEN + self.tics;
            if self.block.copy_in(offset, &run[..n as usize]).is_err() {
                return;
            }
            self.tics += n;
            left -= n;
        }
    }

    /// Writes the demo (header and tics) to the file `name` (NUL-terminated).
    fn write(&self, name: &[u8], level: u8) -> Result<(), DosError> {
        let _ = self.block.copy_in(0, &demo::header(level, self.tics));
        let handle = int21::create(name)?;
        let mut chunk = [0u8; 512];
        let mut offset = 0;
        let end = demo::HEADER_LEN + self.tics;
        let mut result = Ok(());
        while offset < end && result.is_ok() {
            let n = (end - offset).min(chunk.len() as u32) as usize;
            let _ = self.block.copy_out(offset, &mut chunk[..n]);
            result = int21::write(handle, &chunk[..n]).map(|_| ());
            offset += n as u32;
        }
        int21::close(handle)?;
        result
    }
}

/// Bytes of a file [`FileBytes`] keeps in memory at a time.
const FILE_WINDOW: usize = 512;

/// An open file read through DOS as a [`ByteSource`], a window of it at a time: a demo may be
/// longer than any block of memory left (the soak's is over 100 KiB), and a demo is read
/// front to back, so one read of DOS serves 512 tics.
struct FileBytes {
    handle: u16,
    len: u32,
    window: Cell<[u8; FILE_WINDOW]>,
    window_start: Cell<u32>,
}

impl FileBytes {
    /// Opens the file `name` (NUL-terminated).
    fn open(name: &[u8]) -> Result<Self, DosError> {
        let handle = int21::open_read(name)?;
        let file = Self {
            handle,
            len: int21::seek(handle, 0, true)?,
            window: Cell::new([0; FILE_WINDOW]),
            window_start: Cell::new(u32::MAX),
        };
        Ok(file)
    }

    /// The window holding `offset`, read from the file if it is not the one in memory.
    fn window_at(&self, offset: u32) -> [u8; FILE_WINDOW] {
        let start = offset - offset % FILE_WINDOW as u32;
        if self.window_start.get() != start {
            let mut window = [0u8; FILE_WINDOW];
            if int21::seek(self.handle, start, false).is_ok() {
                let _ = int21::read(self.handle, &mut window);
            }
            self.window.set(window);
            self.window_start.set(start);
        }
        self.window.get()
    }
}

impl ByteSource for FileBytes {
    fn len(&self) -> u32 {
        self.len
    }

    fn read(&self, offset: u32, out: &mut [u8]) {
        for (at, byte) in (offset..).zip(out.iter_mut()) {
            *byte = if at < self.len {
                self.window_at(at)[at as usize % FILE_WINDOW]
            } else {
                0
            };
        }
    }
}

/// The bytes of a demo: the pack's attract demo, or a file given with `/play`. Only one
/// lives at a time, on the play loop's stack, so the file's window is not boxed.
#[expect(
    clippy::large_enum_variant,
    reason = "no heap; one value for the whole run"
)]
enum DemoBytes {
    Packed(FarBlock),
    File(FileBytes),
}

impl ByteSource for DemoBytes {
    fn len(&self) -> u32 {
        match self {
            Self::Packed(block) => block.len(),
            Self::File(file) => file.len(),
        }
    }

    fn read(&self, offset: u32, out: &mut [u8]) {
        match self {
            Self::Packed(block) => block.read(offset, out),
            Self::File(file) => file.read(offset, out),
        }
    }
}

/// Copies `name` into `out` with a closing NUL, for DOS.
fn asciiz<'a>(name: &[u8], out: &'a mut [u8; 64]) -> &'a [u8] {
    let n = name.len().min(out.len() - 1);
    out[..n].copy_from_slice(&name[..n]);
    out[n] = 0;
    &out[..=n]
}

/// Keys that went down this frame, found by comparing the key table with the last frame's.
struct Edges {
    any: bool,
    screenshot: bool,
    frame_rate: bool,
}

/// Drains the keyboard ring into `keys` and reports the keys that went down.
fn read_keys(decoder: &mut ScancodeDecoder, keys: &mut KeyTable) -> Edges {
    let mut edges = Edges {
        any: false,
        screenshot: false,
        frame_rate: false,
    };
    while let Some(byte) = keyboard::next_byte() {
        if let Some(event) = decoder.feed(byte) {
            if event.pressed && !keys.is_held(event.index) {
                edges.any = true;
                edges.screenshot |= event.index == scancode::F12;
                edges.frame_rate |= event.index == F11;
            }
            keys.apply(event);
        }
    }
    edges
}

/// A report file written line by line as the run goes (`PLAY.TXT`, `STATE.TXT`).
struct ReportFile(u16);

impl ReportFile {
    fn create(name: &[u8]) -> Self {
        Self(
            int21::create(name)
                .unwrap_or_else(|_| fail(ExitCode::WriteFailed, "cannot create a report file")),
        )
    }

    fn write(&self, text: &TextBuffer<256>) {
        if int21::write(self.0, text.as_bytes()).is_err() {
            fail(ExitCode::WriteFailed, "cannot write a report file");
        }
    }

    /// Writes the final state of the run, for the host to compare with its replay, and
    /// closes the file. Built for size: it runs once.
    #[optimize(size)]
    fn finish(self, session: &Session) {
        let mut text = TextBuffer::<256>::new();
        let player = session.game.player;
        text.decimal(b"level", u32::from(session.level()));
        text.decimal(b"phase", session.phase() as u32);
        text.decimal(b"x", player.x.0 as u32);
        text.decimal(b"y", player.y.0 as u32);
        text.decimal(b"angle", u32::from(player.angle));
        text.decimal(b"tics", session.game.tics);
        text.decimal(b"score", session.world.score);
        text.decimal(b"health", u32::from(session.world.health));
        let canary: &[u8] = if stack::canary_intact() {
            b"intact"
        } else {
            b"broken"
        };
        text.field(b"stack_canary", canary);
        text.decimal(b"stack_deepest", stack::deepest_use());
        self.write(&text);
        let _ = int21::close(self.0);
    }
}

/// Runs the game as `options` ask (no switch: the title screen; `/level`, `/record`,
/// `/play`, `/shot`: straight into a level). Built for size: the frame stages it calls are
/// built for speed, and the code segment is the scarce resource.
#[optimize(size)]
pub fn run(pack: &Pack<FarBlock>, options: &Options<'_>) -> ! {
    let textures = WallColumns::open(pack).unwrap_or_else(|e| pack_failure(e));
    let mut palette = [0u8; 768];
    pack.palette(&mut palette)
        .unwrap_or_else(|e| pack_failure(e));
    let mut art = HudArt::new();
    pack.load_hud(&mut art).unwrap_or_else(|e| pack_failure(e));
    let mut map = Map::empty(1, 1).unwrap_or_else(|_| fail(ExitCode::BadPack, "no map"));
    let mut session = Session::new(pack, &mut map).unwrap_or_else(|e| pack_failure(e));
    // Before the frame, which leaves the scalers of clipped walls out when DOS cannot give
    // their memory too, so that they never take the memory a recording needs.
    let mut recording = options.record.map(|_| Recording {
        block: recording_block(),
        tics: 0,
    });
    let mut frame = BackBuffer::allocate()
        .unwrap_or_else(|_| fail(ExitCode::NoMemory, "not enough memory for the frame"));
    sound::set_enabled(options.sound);

    let mut buffer = [0u8; 64];
    let demo_file = options.play.map(|name| {
        let file = FileBytes::open(asciiz(name, &mut buffer))
            .unwrap_or_else(|_| fail(ExitCode::Usage, "cannot read the demo file"));
        Demo::open(DemoBytes::File(file)).unwrap_or_else(|e| fail(ExitCode::Usage, e.message()))
    });
    let attract = pack
        .section(TAG_DEMO)
        .ok()
        .and_then(|section| pack.source().slice(section.offset, section.len))
        .and_then(|block| Demo::open(DemoBytes::Packed(block)).ok());
    let playing_back = demo_file.is_some();
    let start_level = options
        .level
        .or((recording.is_some() || options.command == Command::Shot).then_some(1));
    let started = match (&demo_file, start_level) {
        (Some(demo), _) => session.start_demo(pack, &mut map, demo, true),
        (None, Some(level)) => session.start_game(pack, &mut map, level),
        (None, None) => Ok(()),
    };
    if started.is_err() {
        fail(ExitCode::Usage, "there is no such level in the pack");
    }
    let demo = demo_file.as_ref().or(attract.as_ref());

    let mut decoder = ScancodeDecoder::new();
    let mut keys = KeyTable::new();
    let mut frame_rate = FrameRate::new();
    let mut show_frame_rate = false;
    let mut shown_status: Option<Status> = None;
    let mut message = ([0u8; 20], 0usize, 0u32);
    let play_report = playing_back.then(|| ReportFile::create(b"PLAY.TXT\0"));
    let mut frames = 0u32;
    frame.enter_mode();
    vga::set_palette(&palette);
    keyboard::hook();
    timer::hook();
    let mut last_tics = timer::tics();
    loop {
        let edges = read_keys(&mut decoder, &mut keys);
        let now = timer::tics();
        let elapsed = tics_since(last_tics, now);
        last_tics = now;
        let controls = Controls::from_keys(&keys);
        let input = Input {
            controls,
            key_pressed: edges.any && !playing_back,
            tics: match (playing_back, options.command) {
                (true, _) => 1,
                // `/shot` shows the level as it starts, before anything moves.
                (false, Command::Shot) => 0,
                (false, _) => elapsed,
            },
            automap: keys.is_held(scancode::TAB),
        };
        let tics_before = session.game.tics;
        let outcome = session
            .frame(pack, &mut map, demo, &input)
            .unwrap_or_else(|e| pack_failure(e));
        if outcome.quit {
            break;
        }
        if let Some(effect) = outcome.sound {
            sound::start(effect);
        }
        sound::tick(elapsed);
        if let Some(recording) = recording.as_mut() {
            // Exactly the tics the level played: all of the frame's, or up to the exit.
            recording.push(&controls, tics_since(tics_before, session.game.tics));
            if session.phase() != Phase::Playing {
                // A demo is one level: the recording ends where the level does.
                break;
            }
        }

        session.draw(&mut frame, &map, &textures, &art);
        show_frame_rate ^= edges.frame_rate;
        let rate_changed = frame_rate.frame(elapsed, TICS_PER_SECOND);
        let status = Status {
            fps: show_frame_rate.then(|| frame_rate.rate()).flatten(),
            ..session.status()
        };
        // The bar is drawn only when it changed (into both pages: see `vga`).
        if shown_status != Some(status) {
            hud::draw_status_bar(&mut frame, &status, &art);
            shown_status = Some(status);
        } else if rate_changed && show_frame_rate {
            hud::draw_fps(&mut frame, status.fps, &art);
        }
        if message.2 > 0 {
            hud::draw_message(&mut frame, &art, &message.0[..message.1]);
            message.2 = message.2.saturating_sub(elapsed);
        }
        if playing_back {
            frame.flip();
        } else {
            frame.present();
        }
        if edges.screenshot || options.command == Command::Shot {
            match shot::write_screenshot(&frame, &palette) {
                Ok(number) => {
                    message.0[..6].copy_from_slice(b"SAVED ");
                    message.0[6..18].copy_from_slice(&shot_name(number));
                    message = (message.0, 18, MESSAGE_TICS);
                }
                Err(_) => fail(ExitCode::WriteFailed, "cannot write the screenshot"),
            }
            if options.command == Command::Shot {
                break;
            }
        }
        if let Some(report) = &play_report {
            if frames.is_multiple_of(PLAY_HASH_INTERVAL) {
                let mut line = TextBuffer::<256>::new();
                let mut digits = [0u8; 10];
                line.push_bytes(b"frame ");
                line.push_bytes(hud::decimal(frames, 1, &mut digits));
                line.hex(b" hash", selftest::vga_hash(&frame), 8);
                report.write(&line);
            }
            frames += 1;
            if outcome.demo_finished {
                break;
            }
        }
        stack::check();
    }
    let went_on = playing_back && session.next_level(pack, &mut map).unwrap_or(false);
    if let Some(report) = play_report.as_ref().filter(|_| went_on) {
        session.draw(&mut frame, &map, &textures, &art);
        hud::draw_status_bar(&mut frame, &session.status(), &art);
        frame.flip();
        let mut line = TextBuffer::<256>::new();
        line.hex(b"next_level_hash", selftest::vga_hash(&frame), 8);
        report.write(&line);
    }
    let speaker_at_end = sound::is_sounding();
    exit::restore();
    if let Some(report) = play_report {
        let mut line = TextBuffer::<256>::new();
        line.field(
            b"speaker_at_end",
            if speaker_at_end { b"on" } else { b"off" },
        );
        report.write(&line);
        report.finish(&session);
    }
    if let (Some(recording), Some(name)) = (recording, options.record) {
        let written = recording.write(asciiz(name, &mut buffer), session.level());
        if written.is_err() {
            fail(ExitCode::WriteFailed, "cannot write the recording");
        }
        ReportFile::create(b"STATE.TXT\0").finish(&session);
    }
    exit::exit(ExitCode::Ok)
}
