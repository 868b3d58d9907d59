//! The play loop: input, update, draw, present, until Esc.
//!
//! One frame, as data: the keyboard ring is decoded into the table of keys held, the table
//! becomes the core's session [`Input`] (controls, a key pressed, the tics since the last
//! frame from the timer, whose 700 Hz handler also plays the music), the session plays those
//! tics and draws the frame into the back buffer (a VGA page not on screen), the status bar
//! is drawn into each page after it changed, and the page is shown from the next vertical
//! retrace on; at most one frame a tic. F12 saves the frame as a BMP, F11 switches the
//! frame-rate counter, Tab shows the automap. In a player's run Esc opens the menus over the
//! paused game instead of quitting, and F5 and F9 save and load ([`super::pause`]: while they
//! are shown no tic is played).
//!
//! What watches or steers a run from outside (replaying a demo, recording one, taking the
//! first frame's picture) is an [`Instruments`] value (see [`super::instruments`]); a
//! player's run has none.

use magic_rays::cli::Options;
use magic_rays::controls::{Controls, KeyTable, ScancodeDecoder, scancode};
use magic_rays::demo::Demo;
use magic_rays::game::{TICS_PER_SECOND, tics_since};
use magic_rays::hardware::PageRing;
use magic_rays::hud::{self, FrameRate, HudArt, Status};
use magic_rays::map::Map;
use magic_rays::pack::{Pack, TAG_DEMO};
use magic_rays::screen::{FrameStage, Screen};
use magic_rays::screenshot::shot_name;
use magic_rays::session::{Input, LevelSource, Outcome, Session};
use magic_rays::sound::{EffectsAllowed, EffectsDevice};

use super::demo_bytes::DemoBytes;
use super::exit::{self, ExitCode, fail, pack_failure};
use super::far::FarBlock;
use super::pause::{Pause, Pressed};
use super::run::Run;
use super::segments::{self, ColdLevels, MenuOutcome, NOTICE_LEN};
use super::vga::{self, BackBuffer};
use super::{blaster, keyboard, music, sound, stack, timer};

/// Scancodes of the keys the platform handles itself.
const F11: u8 = 0x57;
/// How long a message (such as a screenshot's name) stays on screen.
const MESSAGE_TICS: u32 = 2 * TICS_PER_SECOND;

/// Watches and steers a run of the play loop; every method's default is a player's run.
pub trait Instruments {
    /// The demo this run replays, if it replays one: then every frame plays one tic, keys
    /// pressed are not the player's, and frames are shown without waiting for the retrace.
    fn replay(&self) -> Option<&Demo<DemoBytes>> {
        None
    }
    /// Whether an instrument watches the run: then Esc ends it, as it always did, and
    /// there are no menus (a player's run: false).
    fn watched(&self) -> bool {
        false
    }
    /// The level to start in, skipping the title (`/level`, or what the instrument needs).
    fn start_level(&self, options: &Options<'_>) -> Option<u8> {
        options.level
    }
    /// The tics a frame plays, given those the timer counted.
    fn tics(&self, elapsed: u32) -> u32 {
        elapsed
    }
    /// Before the first frame, in the game's video mode with the timer running.
    fn starting(&mut self, _run: &mut Run<'_>) {}
    /// After a frame's update, with its controls and the tics the level played; true ends
    /// the run.
    fn played(&mut self, _session: &Session, _controls: &Controls, _tics: u32) -> bool {
        false
    }
    /// After a frame is on screen; true ends the run.
    fn shown(&mut self, _run: &mut Run<'_>, _outcome: &Outcome) -> bool {
        false
    }
    /// After the last frame, still in the game's video mode.
    fn ended(&mut self, _run: &mut Run<'_>) {}
    /// After everything the loop hooked was put back.
    fn finish(self, _session: &Session)
    where
        Self: Sized,
    {
    }
}

/// An instrument or none: `None` is a player's run.
impl<I: Instruments> Instruments for Option<I> {
    fn replay(&self) -> Option<&Demo<DemoBytes>> {
        self.as_ref().and_then(I::replay)
    }
    fn watched(&self) -> bool {
        self.is_some()
    }
    fn start_level(&self, options: &Options<'_>) -> Option<u8> {
        match self {
            Some(instrument) => instrument.start_level(options),
            None => options.level,
        }
    }
    fn tics(&self, elapsed: u32) -> u32 {
        self.as_ref()
            .map_or(elapsed, |instrument| instrument.tics(elapsed))
    }
    fn starting(&mut self, run: &mut Run<'_>) {
        if let Some(instrument) = self {
            instrument.starting(run);
        }
    }
    fn played(&mut self, session: &Session, controls: &Controls, tics: u32) -> bool {
        self.as_mut()
            .is_some_and(|instrument| instrument.played(session, controls, tics))
    }
    fn shown(&mut self, run: &mut Run<'_>, outcome: &Outcome) -> bool {
        self.as_mut()
            .is_some_and(|instrument| instrument.shown(run, outcome))
    }
    fn ended(&mut self, run: &mut Run<'_>) {
        if let Some(instrument) = self {
            instrument.ended(run);
        }
    }
    fn finish(self, session: &Session) {
        if let Some(instrument) = self {
            instrument.finish(session);
        }
    }
}

/// Keys that went down this frame, found by comparing the key table with the last frame's.
struct Edges {
    any: bool,
    screenshot: bool,
    frame_rate: bool,
    pressed: Pressed,
}

/// Drains the keyboard ring into `keys` and reports the keys that went down.
fn read_keys(decoder: &mut ScancodeDecoder, keys: &mut KeyTable) -> Edges {
    let mut edges = Edges {
        any: false,
        screenshot: false,
        frame_rate: false,
        pressed: Pressed::new(),
    };
    while let Some(byte) = keyboard::next_byte() {
        if let Some(event) = decoder.feed(byte) {
            if event.pressed && !keys.is_held(event.index) {
                edges.any = true;
                edges.screenshot |= event.index == scancode::F12;
                edges.frame_rate |= event.index == F11;
                edges.pressed.push(event.index);
            }
            keys.apply(event);
        }
    }
    edges
}

/// Runs the game as `options` ask, watched by `instruments` (a player's run: `None`).
/// Built for size: the frame stages it calls are built for speed, and the code segment is
/// the scarce resource.
#[optimize(size)]
pub fn run<I: Instruments>(
    pack: &Pack<FarBlock>,
    options: &Options<'_>,
    psp: u16,
    mut instruments: I,
) -> ! {
    let mut palette = [0u8; 768];
    let mut art = HudArt::new();
    let textures =
        segments::drawing(pack, &mut palette, &mut art).unwrap_or_else(|e| pack_failure(e));
    let mut map = Map::empty(1, 1).unwrap_or_else(|_| fail(ExitCode::BadPack, "no map"));
    let levels = ColdLevels(pack);
    // Made where it stays (`Session::new` would hand its 14 KiB through a `Result`).
    let mut session = Session::unloaded(levels.art().unwrap_or_else(|e| pack_failure(e)));
    session
        .open(&levels, &mut map)
        .unwrap_or_else(|e| pack_failure(e));
    // The main image has the cold segment generate the scalers (see `segments`).
    let mut frame = segments::generate_scalers()
        .map(BackBuffer::new)
        .unwrap_or_else(|_| fail(ExitCode::NoMemory, "not enough memory for the frame"));
    let mut run = Run {
        levels: &levels,
        session: &mut session,
        map: &mut map,
        frame: &mut frame,
        textures: &textures,
        art: &art,
        palette: &palette,
    };
    let mut pause = Pause::start(pack);
    let menus = !instruments.watched();
    sound::set_enabled(options.sound && pause.settings().sound);
    if let Some(difficulty) = options.difficulty {
        run.session.set_difficulty(difficulty);
    }

    let attract = pack
        .section(TAG_DEMO)
        .ok()
        .and_then(|section| pack.source().slice(section.offset, section.len))
        .and_then(|block| Demo::open(DemoBytes::Packed(block)).ok());
    let replaying = instruments.replay().is_some();
    let started = match (instruments.replay(), instruments.start_level(options)) {
        (Some(demo), _) => run.session.start_demo(run.levels, run.map, demo, true),
        (None, Some(level)) => run.session.start_game(run.levels, run.map, level),
        (None, None) => Ok(()),
    };
    if started.is_err() {
        fail(ExitCode::Usage, "there is no such level in the pack");
    }

    let mut decoder = ScancodeDecoder::new();
    let mut keys = KeyTable::new();
    let mut frame_rate = FrameRate::new();
    let mut show_frame_rate = false;
    let mut shown_status: Option<Status> = None;
    // Pages still to draw the whole status bar, or its frame-rate panel, into.
    let (mut bar_pages_left, mut fps_pages_left) = (0, 0);
    let mut message = ([0u8; NOTICE_LEN], 0usize, 0u32);
    // Before the timer is hooked: the AdLib's test counts BIOS ticks. After the scalers,
    // which the Sound Blaster's DMA buffer must not take memory from.
    let allowed = EffectsAllowed {
        sound: options.sound,
        blaster: options.blaster,
        adlib: options.adlib_effects,
    };
    let effects = segments::find_effects(pack, psp, allowed, blaster::handler_offset());
    if let Some(card) = effects.blaster {
        blaster::keep(card, *pack.source());
    }
    if effects.device == EffectsDevice::Adlib {
        sound::use_adlib();
    }
    music::enable(options.music && effects.adlib);
    run.frame.enter_mode();
    vga::set_palette(run.palette);
    keyboard::hook();
    timer::hook();
    instruments.starting(&mut run);
    let mut last_tics = timer::tics();
    loop {
        // At most one frame a tic, as Wolfenstein 3D showed them: then a vertical retrace
        // comes between any two pages shown (see `vga`). A replay shows its frames at once.
        while !replaying && timer::tics() == last_tics {}
        let edges = read_keys(&mut decoder, &mut keys);
        let now = timer::tics();
        let elapsed = tics_since(last_tics, now);
        last_tics = now;
        if let Some(outcome) = menus
            .then(|| pause.frame(&mut run, &edges.pressed, &keys))
            .flatten()
        {
            keys.end_frame();
            // The menus covered the status bar: it is drawn anew when play goes on.
            shown_status = None;
            sound::set_enabled(options.sound && pause.settings().sound);
            music::follow(pack, run.session, pause.settings());
            match outcome {
                MenuOutcome::Quit => break,
                MenuOutcome::NewGame(difficulty) => {
                    run.session.set_difficulty(difficulty);
                    run.session
                        .start_game(run.levels, run.map, 1)
                        .unwrap_or_else(|e| pack_failure(e));
                }
                MenuOutcome::Loaded | MenuOutcome::Stay => {}
            }
            run.frame.flip();
            continue;
        }
        let tics = instruments.tics(elapsed);
        let mut controls = pause.controls(&keys, tics, !replaying);
        // In a player's run Esc opens the menus (and Quit there ends the game).
        controls.quit &= !menus;
        // A tap shorter than a frame counted for this one frame.
        keys.end_frame();
        let input = Input {
            controls,
            key_pressed: edges.any && !replaying,
            tics,
            automap: keys.is_held(scancode::TAB),
        };
        let phase_before = run.session.phase();
        let tics_before = run.session.game.tics;
        let demo = instruments.replay().or(attract.as_ref());
        let outcome = run
            .session
            .frame(run.levels, run.map, demo, &input)
            .unwrap_or_else(|e| pack_failure(e));
        if outcome.quit {
            break;
        }
        if let Some(effect) = outcome.sound {
            sound::start(effect);
        }
        music::follow(pack, run.session, pause.settings());
        sound::tick(elapsed);
        let played = tics_since(tics_before, run.session.game.tics);
        if instruments.played(run.session, &controls, played) {
            break;
        }
        if menus && pause.after_play(&mut run, phase_before, &edges.pressed) == MenuOutcome::Loaded
        {
            shown_status = None;
        }
        if let Some(len) = pause.take_notice(&mut message.0) {
            message = (message.0, len, MESSAGE_TICS);
        }
        run.frame.stage_done(FrameStage::Update);

        // The view's stages mark themselves; the text over it follows.
        run.draw();
        run.frame.stage_done(FrameStage::Text);
        show_frame_rate ^= edges.frame_rate;
        let rate_changed = frame_rate.frame(elapsed, TICS_PER_SECOND);
        let status = Status {
            fps: show_frame_rate.then(|| frame_rate.rate()).flatten(),
            ..run.session.status()
        };
        // The bar is drawn only after it changed, into each page in turn (every write goes to
        // the page being drawn into: see `vga`).
        if shown_status != Some(status) {
            shown_status = Some(status);
            bar_pages_left = PageRing::PAGES;
            fps_pages_left = 0;
        } else if rate_changed && show_frame_rate {
            fps_pages_left = PageRing::PAGES;
        }
        if bar_pages_left > 0 {
            hud::draw_status_bar(run.frame, &status, run.art);
            bar_pages_left -= 1;
        } else if fps_pages_left > 0 {
            hud::draw_fps(run.frame, status.fps, run.art);
            fps_pages_left -= 1;
        }
        if message.2 > 0 {
            hud::draw_message(run.frame, run.art, &message.0[..message.1]);
            message.2 = message.2.saturating_sub(elapsed);
        }
        run.frame.stage_done(FrameStage::StatusBar);
        run.frame.flip();
        run.frame.stage_done(FrameStage::Present);
        if edges.screenshot {
            let number = segments::write_screenshot(run.frame, run.palette)
                .unwrap_or_else(|_| fail(ExitCode::WriteFailed, "cannot write the screenshot"));
            message.0[..6].copy_from_slice(b"SAVED ");
            message.0[6..18].copy_from_slice(&shot_name(number));
            message = (message.0, 18, MESSAGE_TICS);
        }
        if instruments.shown(&mut run, &outcome) {
            break;
        }
        stack::check();
    }
    instruments.ended(&mut run);
    exit::restore();
    instruments.finish(run.session);
    exit::exit(ExitCode::Ok)
}
