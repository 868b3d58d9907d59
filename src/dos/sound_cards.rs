//! The sound cards, found the way DOS games found them, in the cold segment: the AdLib by
//! its timer test at ports 0x388/0x389, the Sound Blaster from the `BLASTER` variable, a
//! DSP reset and its version. What the answers mean is the core's
//! ([`magic_rays::sound_cards`]); this module only does the port I/O and the waiting.
//!
//! `/probe` and `/selftest` report what was found. Nothing is left running: the OPL's timers
//! are stopped and their flags reset again, and a reset DSP is silent.
//!
//! At the start of play the effects' device is chosen here too ([`set_up_effects`], the
//! core's [`EffectsDevice::choose`]), and a Sound Blaster chosen is set up: its DMA buffer,
//! its speaker, its interrupt. What is hooked, the main image keeps and puts back
//! (`src/dos/blaster.rs`).

use magic_rays::digitised::dma_half;
use magic_rays::pack::Pack;
use magic_rays::sound::{EffectsAllowed, EffectsDevice, EffectsHardware};
use magic_rays::sound_cards::BlasterPlay;
use magic_rays::sound_cards::{
    ADLIB_DATA, ADLIB_STATUS, BlasterSettings, DSP_GET_VERSION, DSP_READ_DATA, DSP_READ_STATUS,
    DSP_READY, DSP_RESET, DSP_SPEAKER_ON, DSP_WRITE, OPL_RESET_FLAGS, OPL_START_TIMER_1,
    OPL_TIMER_1_COUNT, OPL_TIMER_CONTROL, OPL_TIMERS_MASKED, PIC_1, PIC_2, adlib_answered, at_irq,
    irq_vector,
};

use super::environment;
use super::far::FarBlock;
use super::int21;
use super::port::Port;
use super::segments::EffectsCall;
use super::text::TextBuffer;

/// Reads of the status port after selecting an OPL register, and after writing its value:
/// the 3.3 and 23 microseconds the chip needs, at a microsecond or so a read on the ISA bus.
const OPL_SELECT_READS: u16 = 6;
const OPL_WRITE_READS: u16 = 35;
/// Reads of a DSP port before a reset or a command is given up on (a card answers within
/// 100 microseconds).
const DSP_PATIENCE: u16 = 2000;
/// The BIOS data area's tick count (18.2 Hz), at 0040:006C.
const BIOS_DATA_SEGMENT: u16 = 0x40;
const BIOS_TICKS: u32 = 0x6C;
/// Room for [`SoundCards::report`]'s lines: the probe's size, so that the text buffer's
/// code is the probe's and not a copy of its own.
pub const REPORT_BYTES: usize = 512;

/// What was found of a Sound Blaster.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Blaster {
    /// No `BLASTER` variable.
    NotSet,
    /// A `BLASTER` variable the card cannot have (see [`BlasterSettings::parse`]).
    BadSetting,
    /// The settings, but no DSP answered at their port.
    Silent(BlasterSettings),
    /// A DSP answered, with its version (major, minor).
    Found(BlasterSettings, u8, u8),
}

/// What the sound hardware is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SoundCards {
    /// Whether an OPL2 (AdLib or compatible) answered at 0x388.
    pub adlib: bool,
    /// The Sound Blaster.
    pub blaster: Blaster,
}

impl SoundCards {
    /// Finds the cards, for the program whose PSP is at `psp` (its environment has the
    /// `BLASTER` variable). Takes up to two BIOS ticks (110 ms), for the OPL's timer.
    #[inline(never)]
    pub fn find(psp: u16) -> Self {
        let mut value = [0u8; 64];
        let blaster = match environment::value(psp, b"BLASTER=", &mut value) {
            None => Blaster::NotSet,
            Some(len) => match BlasterSettings::parse(&value[..len]) {
                None => Blaster::BadSetting,
                Some(settings) => match dsp_version(settings.port) {
                    Some((major, minor)) => Blaster::Found(settings, major, minor),
                    None => Blaster::Silent(settings),
                },
            },
        };
        Self {
            adlib: adlib_present(),
            blaster,
        }
    }

    /// The report's lines: `adlib=yes|no`; `blaster=none|bad|silent|found`, and for the last
    /// two `blaster_port=220` (hex), `blaster_irq=7`, `blaster_dma=1`; for a DSP that
    /// answered, `dsp_major=4` and `dsp_minor=5`.
    #[inline(never)]
    pub fn report(&self) -> TextBuffer<REPORT_BYTES> {
        let mut report = TextBuffer::new();
        report.field(b"adlib", if self.adlib { b"yes" } else { b"no" });
        let (found, settings, version): (&[u8], _, _) = match self.blaster {
            Blaster::NotSet => (b"none", None, None),
            Blaster::BadSetting => (b"bad", None, None),
            Blaster::Silent(settings) => (b"silent", Some(settings), None),
            Blaster::Found(settings, major, minor) => {
                (b"found", Some(settings), Some((major, minor)))
            }
        };
        report.field(b"blaster", found);
        if let Some(settings) = settings {
            report.hex(b"blaster_port", u32::from(settings.port), 3);
            report.decimal(b"blaster_irq", u32::from(settings.irq));
            report.decimal(b"blaster_dma", u32::from(settings.dma));
        }
        if let Some((major, minor)) = version {
            report.decimal(b"dsp_major", u32::from(major));
            report.decimal(b"dsp_minor", u32::from(minor));
        }
        report
    }
}

/// The BIOS's tick count.
fn bios_ticks() -> u32 {
    // SAFETY: the BIOS data area is always there, and reading it has no effect.
    let data = unsafe { FarBlock::new(BIOS_DATA_SEGMENT, 256) };
    let mut ticks = [0u8; 4];
    let _ = data.copy_out(BIOS_TICKS, &mut ticks);
    u32::from_le_bytes(ticks)
}

/// Reads `port` `times` times, for the time it takes.
fn delay_reads(port: &Port<u8>, times: u16) -> u8 {
    let mut value = 0;
    for _ in 0..times {
        // SAFETY: reading an OPL's status or a DSP's ports has no side effect.
        value = unsafe { port.read() };
    }
    value
}

/// Writes `value` into OPL register `register`, with the waits the chip needs.
#[inline(never)]
fn write_opl(register: u8, value: u8) {
    let status = Port::<u8>::new(ADLIB_STATUS);
    // SAFETY: selecting an OPL register and writing a timer register only set the timers
    // (every caller stops them again); a port with no OPL behind it ignores the writes.
    unsafe { status.write(register) };
    delay_reads(&status, OPL_SELECT_READS);
    // SAFETY: as above.
    unsafe { Port::<u8>::new(ADLIB_DATA).write(value) };
    delay_reads(&status, OPL_WRITE_READS);
}

/// The AdLib timer test: timer 1 started at 0xFF must run out (80 microseconds; the wait is
/// a BIOS tick, at least one full one) and flag it, with no flag before.
pub fn adlib_present() -> bool {
    let status = Port::<u8>::new(ADLIB_STATUS);
    write_opl(OPL_TIMER_CONTROL, OPL_TIMERS_MASKED);
    write_opl(OPL_TIMER_CONTROL, OPL_RESET_FLAGS);
    let idle = delay_reads(&status, 1);
    write_opl(OPL_TIMER_1_COUNT, 0xFF);
    write_opl(OPL_TIMER_CONTROL, OPL_START_TIMER_1);
    let start = bios_ticks();
    while bios_ticks().wrapping_sub(start) < 2 {}
    let expired = delay_reads(&status, 1);
    write_opl(OPL_TIMER_CONTROL, OPL_TIMERS_MASKED);
    write_opl(OPL_TIMER_CONTROL, OPL_RESET_FLAGS);
    adlib_answered(idle, expired)
}

/// Resets the DSP at `base` and asks its version; `None` if it does not answer.
fn dsp_version(base: u16) -> Option<(u8, u8)> {
    let reset = Port::<u8>::new(base + DSP_RESET);
    let read_status = Port::<u8>::new(base + DSP_READ_STATUS);
    // SAFETY: the DSP reset sequence (1, at least 3 microseconds, 0): it stops whatever the
    // DSP was doing, which is nothing of this program's.
    unsafe { reset.write(1) };
    delay_reads(&read_status, 8);
    // SAFETY: as above.
    unsafe { reset.write(0) };
    if dsp_answer(base)? != DSP_READY {
        return None;
    }
    if !dsp_write(base, DSP_GET_VERSION) {
        return None;
    }
    Some((dsp_answer(base)?, dsp_answer(base)?))
}

/// Gives the DSP at `base` `command` (or a command's byte) once it takes one; `false` if it
/// stays busy.
#[inline(never)]
fn dsp_write(base: u16, command: u8) -> bool {
    let write = Port::<u8>::new(base + DSP_WRITE);
    for _ in 0..DSP_PATIENCE {
        // SAFETY: bit 7 of the write port reads 0 when the DSP takes a command; the callers'
        // commands ask for an answer, turn the speaker on or off.
        unsafe {
            if write.read() & 0x80 == 0 {
                write.write(command);
                return true;
            }
        }
    }
    false
}

/// The cards found and the effects' device chosen for `allowed`, as `/probe` and play see
/// them: a Sound Blaster counts when its DSP answered, the pack's sounds when `DIGI` reads.
fn choose(
    cards: &SoundCards,
    allowed: EffectsAllowed,
    pack: &Pack<FarBlock>,
) -> (EffectsDevice, Option<(u32, u16)>) {
    let digitised = pack.digitised().ok();
    let found = EffectsHardware {
        dsp: matches!(cards.blaster, Blaster::Found(..)),
        adlib: cards.adlib,
        digitised: digitised.is_some(),
    };
    (EffectsDevice::choose(allowed, found), digitised)
}

/// Appends to `report` the `/probe` line of the effects' device that play would choose for
/// `allowed` with `cards` and the pack in `far_data` (checked as play checks it):
/// `effects=off|speaker|adlib|blaster`.
pub fn report_effects(
    report: &mut TextBuffer<REPORT_BYTES>,
    cards: &SoundCards,
    allowed: EffectsAllowed,
    far_data: FarBlock,
) {
    let device =
        Pack::open(far_data).map_or(EffectsDevice::Off, |pack| choose(cards, allowed, &pack).0);
    report.field(b"effects", device.name().as_bytes());
}

/// [`super::segments::SERVICE_EFFECTS`], in the menus image: finds the cards, chooses the device and, for the
/// Sound Blaster, sets it up for play: a DOS block of twice the longest sound, of which the
/// half inside one 64 KiB page is the DMA buffer; the DSP's speaker on; the main image's
/// handler at the IRQ's vector (the old one kept) and the IRQ unmasked at its PIC. A
/// Blaster that cannot be set up (no memory) leaves the effects to the next device.
pub fn set_up_effects(call: &mut EffectsCall<'_>) {
    let cards = SoundCards::find(call.psp);
    call.adlib = cards.adlib;
    let (device, digitised) = choose(&cards, call.allowed, call.pack);
    call.device = device;
    if let (EffectsDevice::Blaster, Blaster::Found(settings, ..), Some((at, longest))) =
        (device, cards.blaster, digitised)
    {
        call.blaster = set_up_blaster(settings, at, longest, call.handler);
        if call.blaster.is_none() {
            let allowed = EffectsAllowed {
                blaster: false,
                ..call.allowed
            };
            call.device = choose(&cards, allowed, call.pack).0;
        }
    }
}

/// The Sound Blaster at `settings` made ready to play sounds of up to `longest` bytes from
/// the `DIGI` section at `digitised_at`, its interrupt sent to `handler` (segment, offset);
/// `None` when DOS has no memory for the DMA buffer.
fn set_up_blaster(
    settings: BlasterSettings,
    digitised_at: u32,
    longest: u16,
    handler: (u16, u16),
) -> Option<BlasterPlay> {
    let half = longest.div_ceil(16) * 16;
    let block = int21::allocate(half / 8).ok()?;
    let irq = at_irq(settings.irq);
    let vector = irq_vector(irq);
    let mask = Port::<u8>::new(if irq < 8 { PIC_1 } else { PIC_2 } + 1);
    let bit = 1 << (irq & 7);
    dsp_write(settings.port, DSP_SPEAKER_ON);
    let old_vector = int21::vector(vector);
    // SAFETY: the main image's handler (acknowledges the DSP and the PIC, keeps every
    // register, ends with IRET) in its code segment; the main image puts the old vector back
    // on every way out (`blaster::release`, from `exit::restore`).
    unsafe { int21::set_vector_far(vector, handler.0, handler.1) };
    // SAFETY: the PIC's mask register read and written back with only this IRQ's bit
    // cleared; the handler is in place, and the main image puts the bit back.
    let was_masked = unsafe {
        let before = mask.read();
        mask.write(before & !bit);
        before & bit != 0
    };
    Some(BlasterPlay {
        base: settings.port,
        buffer: dma_half(block, half),
        digitised_at,
        old_vector,
        dma: settings.dma,
        irq,
        was_masked,
    })
}

/// The DSP's next answer at `base`, when its status says one waits; `None` if none comes.
#[inline(never)]
fn dsp_answer(base: u16) -> Option<u8> {
    let read_status = Port::<u8>::new(base + DSP_READ_STATUS);
    for _ in 0..DSP_PATIENCE {
        // SAFETY: reading a DSP's status has no side effect; its data port is read only when
        // the status says an answer waits there.
        unsafe {
            if read_status.read() & 0x80 != 0 {
                return Some(Port::<u8>::new(base + DSP_READ_DATA).read());
            }
        }
    }
    None
}
