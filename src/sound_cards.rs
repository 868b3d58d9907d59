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
