//! The sound cards' side of finding them, as DOS games found them, kept in the core so it is
//! tested on the host: the `BLASTER` variable a Sound Blaster's installer puts in the
//! environment, the verdict of the AdLib's timer test, and the Sound Blaster DSP's answers.
//! The DOS program does the port I/O (`src/dos/sound_cards.rs`) and asks these.
//!
//! # The AdLib (OPL2 at ports 0x388/0x389)
//! Its status port shows the two timers' flags in bits 7 (either), 6 (timer 1) and 5
//! (timer 2). With both timers stopped and their flags reset the top three bits read 0;
//! timer 1 started at count 0xFF runs out after 80 microseconds, and then they read 0xC0
//! (an interrupt, from timer 1). A port with no OPL behind it reads 0xFF, or whatever the
//! bus floats: it does not give both answers ([`adlib_answered`]).
//!
//! # The Sound Blaster
//! `BLASTER=A220 I7 D1 H5 T6` names its base port (hex), IRQ and 8-bit DMA channel
//! (decimal), with other fields (a 16-bit DMA channel, a card type) that the game does not
//! need ([`BlasterSettings::parse`]). Its DSP is reset by writing 1 then 0 to base + 6, and
//! answers [`DSP_READY`] at base + 0xA; asked [`DSP_GET_VERSION`] it gives its major and
//! minor version (2.x for a Sound Blaster 2.0, 3.x a Pro, 4.x a 16).

/// The AdLib's register-select (and status) port.
pub const ADLIB_STATUS: u16 = 0x388;
/// The AdLib's data port.
pub const ADLIB_DATA: u16 = 0x389;
/// The OPL register of timer 1's count.
pub const OPL_TIMER_1_COUNT: u8 = 0x02;
/// The OPL register that starts, masks and resets the timers.
pub const OPL_TIMER_CONTROL: u8 = 0x04;
/// [`OPL_TIMER_CONTROL`]: mask both timers (which stops them).
pub const OPL_TIMERS_MASKED: u8 = 0x60;
/// [`OPL_TIMER_CONTROL`]: reset the timers' flags.
pub const OPL_RESET_FLAGS: u8 = 0x80;
/// [`OPL_TIMER_CONTROL`]: start timer 1, timer 2 masked.
pub const OPL_START_TIMER_1: u8 = 0x21;
/// The status bits of the timers' flags.
const OPL_FLAG_BITS: u8 = 0xE0;
/// The flags after timer 1 ran out: an interrupt (bit 7), from timer 1 (bit 6).
const OPL_TIMER_1_EXPIRED: u8 = 0xC0;

/// Whether an OPL answered the timer test: its status before timer 1 was started (`idle`)
/// showed no flag, and after it ran out (`expired`) timer 1's.
pub const fn adlib_answered(idle: u8, expired: u8) -> bool {
    idle & OPL_FLAG_BITS == 0 && expired & OPL_FLAG_BITS == OPL_TIMER_1_EXPIRED
}

/// What a reset DSP answers.
pub const DSP_READY: u8 = 0xAA;
/// The DSP command that asks its version (two bytes come back: major, minor).
pub const DSP_GET_VERSION: u8 = 0xE1;
/// From the base port: the DSP's reset port.
pub const DSP_RESET: u16 = 0x6;
/// From the base port: the port the DSP's answers are read from.
pub const DSP_READ_DATA: u16 = 0xA;
/// From the base port: commands are written here (bit 7 reads 1 while it is busy).
pub const DSP_WRITE: u16 = 0xC;
/// From the base port: bit 7 reads 1 when an answer waits at [`DSP_READ_DATA`].
pub const DSP_READ_STATUS: u16 = 0xE;

/// A Sound Blaster's settings, from the `BLASTER` variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BlasterSettings {
    /// The base I/O port: 0x210 to 0x280, a multiple of 0x10.
    pub port: u16,
    /// The interrupt line: 2, 3, 5, 7 or 10.
    pub irq: u8,
    /// The 8-bit DMA channel: 0, 1 or 3.
    pub dma: u8,
}

impl BlasterSettings {
    /// Reads a `BLASTER` value such as `A220 I7 D1 H5 P330 T6`: fields apart by spaces, each a
    /// letter (either case) and a number; `A` in hex, `I` and `D` in decimal, the others
    /// ignored. `None` when `A`, `I` or `D` is missing, not a number or not one a Sound
    /// Blaster can have.
    pub fn parse(value: &[u8]) -> Option<Self> {
        // A, I and D as read: a number, `None` for a field that is not one.
        let mut fields = [None; 3];
        for field in value.split(|&byte| byte == b' ' || byte == b'\t') {
            let (slot, radix) = match field.first().map(u8::to_ascii_uppercase) {
                Some(b'A') => (0, 16),
                Some(b'I') => (1, 10),
                Some(b'D') => (2, 10),
                _ => continue,
            };
            let mut number = 0u32;
            let mut valid = field.len() > 1;
            for &digit in &field[1..] {
                match char::from(digit).to_digit(radix) {
                    Some(digit) if number <= 0xFFFF => number = number * radix + digit,
                    _ => valid = false,
                }
            }
            fields[slot] = valid.then_some(number);
        }
        let [Some(port), Some(irq), Some(dma)] = fields else {
            return None;
        };
        let port_ok = (0x210..=0x280).contains(&port) && port % 0x10 == 0;
        let irq_ok = matches!(irq, 2 | 3 | 5 | 7 | 10);
        let dma_ok = matches!(dma, 0 | 1 | 3);
        (port_ok && irq_ok && dma_ok).then_some(Self {
            port: port as u16,
            irq: irq as u8,
            dma: dma as u8,
        })
    }
}

/// The DSP command that turns its speaker (its output) on.
pub const DSP_SPEAKER_ON: u8 = 0xD1;
/// The DSP command that turns its speaker off.
pub const DSP_SPEAKER_OFF: u8 = 0xD3;
/// The DSP command that halts the 8-bit DMA transfer playing.
pub const DSP_HALT_DMA: u8 = 0xD0;
/// The DSP command that sets the sample rate: a time constant byte follows
/// ([`crate::digitised::time_constant`]).
pub const DSP_TIME_CONSTANT: u8 = 0x40;
/// The DSP command that plays one 8-bit DMA transfer (single cycle): the length minus one
/// follows, low byte then high byte. The DSP interrupts at its end.
pub const DSP_PLAY_8_BIT: u8 = 0x14;

/// The 8-bit DMA controller's single-channel mask register: the channel, plus 4 to mask it.
pub const DMA_MASK: u16 = 0x0A;
/// [`DMA_MASK`]: the bit that masks the channel written with it.
pub const DMA_MASK_ON: u8 = 0x04;
/// The 8-bit DMA controller's mode register.
pub const DMA_MODE: u16 = 0x0B;
/// [`DMA_MODE`] (plus the channel): single transfer, no auto-initialisation, the address
/// counting up, memory read to the device (playback).
pub const DMA_MODE_PLAY: u8 = 0x48;
/// The 8-bit DMA controller's byte-pointer flip-flop: any write clears it, so the next
/// address or count byte written is the low one.
pub const DMA_CLEAR_FLIP_FLOP: u16 = 0x0C;

/// The address port of 8-bit DMA channel `channel` (0..=3); its count port is one on.
pub const fn dma_address_port(channel: u8) -> u16 {
    2 * (channel & 3) as u16
}

/// The page register of 8-bit DMA channel `channel` (0..=3): bits 16..24 of the address.
pub const fn dma_page_port(channel: u8) -> u16 {
    [0x87, 0x83, 0x81, 0x82][(channel & 3) as usize]
}

/// The first PIC's command port (end of interrupt) and, one on, its mask register.
pub const PIC_1: u16 = 0x20;
/// The second PIC's (IRQs 8..16).
pub const PIC_2: u16 = 0xA0;
/// The non-specific end of interrupt, written to a PIC's command port.
pub const PIC_END_OF_INTERRUPT: u8 = 0x20;

/// Where an IRQ line comes in on an AT: IRQ 2 is the second PIC's cascade, so a card
/// wired to it interrupts as IRQ 9.
pub const fn at_irq(irq: u8) -> u8 {
    if irq == 2 { 9 } else { irq }
}

/// The interrupt vector of IRQ `irq` on an AT ([`at_irq`] first): 8 on for the first
/// PIC's lines 0..8, 0x70 on for the second's 8..16.
pub const fn irq_vector(irq: u8) -> u8 {
    let irq = at_irq(irq);
    if irq < 8 { 8 + irq } else { 0x70 + irq - 8 }
}

/// What the DOS program keeps of a Sound Blaster it set up for play, to start effects on it
/// and to put everything back on the way out (`src/dos/blaster.rs`; the set-up hands it
/// from one code segment to the other, so its layout is C's).
#[derive(Clone, Copy, Debug)]
#[repr(C)]
pub struct BlasterPlay {
    /// The base port of the DSP.
    pub base: u16,
    /// The segment of the DMA buffer: room for the longest sound, inside one 64 KiB page.
    pub buffer: u16,
    /// Where the `DIGI` section starts in the pack.
    pub digitised_at: u32,
    /// The IRQ's vector as it was (segment, offset), to put back.
    pub old_vector: (u16, u16),
    /// The 8-bit DMA channel.
    pub dma: u8,
    /// The IRQ line, as an AT numbers it (IRQ 2 is 9).
    pub irq: u8,
    /// Whether the PIC masked the IRQ before: its mask bit is put back so.
    pub was_masked: bool,
}
