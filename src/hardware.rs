//! Hardware arithmetic the DOS platform needs, kept in the core so it is tested on the host:
//! the PIT's divisors and the timer's count of tics, the DAC's levels, the VGA pages' ring.

/// The VGA DAC takes 6 bits per colour component: the 8-bit palette's value scaled down.
pub const fn dac_level(component: u8) -> u8 {
    component >> 2
}

/// Bytes (paragraphs of 16) needed to hold `bytes`, rounded up, as DOS counts memory.
pub const fn paragraphs(bytes: u32) -> u32 {
    bytes.div_ceil(16)
}

/// The pages of VGA memory a frame goes through in turn: drawn into, then shown (the CRTC
/// takes a new start address at the next vertical retrace), then on screen until the next
/// page is taken.
///
/// With three pages the page drawn into is never the one just shown nor the one before it,
/// so it is never on screen, whenever the retrace comes, as long as a retrace comes between
/// two pages shown: the play loop shows at most one frame a tic, and a tic (1/70 s) is
/// longer than mode 13h's refresh (1/70.09 s). No frame waits for the retrace.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PageRing {
    drawn: u8,
    shown: u8,
}

impl Default for PageRing {
    fn default() -> Self {
        Self::new()
    }
}

impl PageRing {
    /// How many pages there are.
    pub const PAGES: u8 = 3;

    /// Page 0 on screen, page 1 drawn into.
    pub const fn new() -> Self {
        Self { drawn: 1, shown: 0 }
    }

    /// The page being drawn into.
    pub const fn drawn(&self) -> u8 {
        self.drawn
    }

    /// The page last shown: on screen from the next retrace on.
    pub const fn shown(&self) -> u8 {
        self.shown
    }

    /// The page shown before the last one: on screen until the next retrace.
    pub const fn shown_before(&self) -> u8 {
        (self.shown + Self::PAGES - 1) % Self::PAGES
    }

    /// The drawn page is shown; the next one is drawn into.
    pub const fn flip(&mut self) {
        self.shown = self.drawn;
        self.drawn = (self.drawn + 1) % Self::PAGES;
    }
}

/// The PIT's input clock in Hz (the 14.31818 MHz crystal divided by 12).
pub const PIT_CLOCK_HZ: u32 = 1_193_182;

/// The PIT channel 0 divisor for a rate of `hz` interrupts a second, rounded to nearest.
/// 0 stands for 65536, the BIOS's own rate of about 18.2 Hz.
pub const fn pit_divisor(hz: u32) -> u16 {
    let divisor = (PIT_CLOCK_HZ + hz / 2) / hz;
    if divisor >= 0x10000 {
        0
    } else {
        divisor as u16
    }
}

/// PIT counts between two BIOS timer ticks: the BIOS keeps time with a divisor of 65536.
pub const PIT_COUNTS_PER_BIOS_TICK: u32 = 0x10000;

/// The lowest tone the speaker is asked for, in Hz: the PIT's 16-bit divisor reaches down to
/// about 18.2 Hz, and nothing lower is audible anyway.
pub const SPEAKER_MIN_HZ: u16 = 20;
/// The highest tone the speaker is asked for, in Hz: above it the square wave is barely heard.
pub const SPEAKER_MAX_HZ: u16 = 20_000;
/// The PIT command that sets channel 2 (the speaker's) to a square wave (mode 3), loaded low
/// byte then high byte, in binary: channel 2 (bits 7-6 = 10), lobyte/hibyte (11), mode 3
/// (011), binary (0).
pub const PIT_CHANNEL_2_SQUARE_WAVE: u8 = 0b1011_0110;
/// The bits of port 0x61 that sound the speaker: bit 0 gates PIT channel 2, bit 1 connects
/// its output to the speaker.
pub const SPEAKER_ENABLE_BITS: u8 = 0b11;

/// The PIT channel 2 divisor for a speaker tone of `hz`, rounded to nearest, with `hz`
/// first clamped to [`SPEAKER_MIN_HZ`]..=[`SPEAKER_MAX_HZ`] so the divisor always fits.
pub const fn speaker_divisor(hz: u16) -> u16 {
    let hz = if hz < SPEAKER_MIN_HZ {
        SPEAKER_MIN_HZ
    } else if hz > SPEAKER_MAX_HZ {
        SPEAKER_MAX_HZ
    } else {
        hz
    };
    pit_divisor(hz as u32)
}

/// The timer's rate while AdLib music plays, in interrupts a second: Wolfenstein 3D's 700 Hz,
/// about ten to each 1/70 s tic, so one handler steps the music every interrupt and counts
/// the tics by the PIT's time ([`TimerClock`]).
pub const MUSIC_TICKS_PER_SECOND: u32 = 700;
/// Timer interrupts at [`MUSIC_TICKS_PER_SECOND`] in one tic of 1/70 s, as the rates are
/// named (the PIT's own rate makes a tic 9.997 of them on average: [`TimerClock`]).
pub const TIMER_TICKS_PER_TIC: u32 = 10;
/// The PIT channel 0 divisor for [`MUSIC_TICKS_PER_SECOND`]: 1193182 / 700 = 1704.55, rounded
/// to 1705, so the timer runs at 699.81 Hz.
pub const MUSIC_PIT_DIVISOR: u16 = pit_divisor(MUSIC_TICKS_PER_SECOND);
/// What one interrupt at [`MUSIC_PIT_DIVISOR`] adds to a tic's phase, in PIT counts times the
/// tic rate: a tic is whole when its phase reaches [`PIT_CLOCK_HZ`] (1/70 s of PIT counts,
/// times 70), so that no fraction of a PIT count is rounded away.
pub const TIC_PHASE_PER_INTERRUPT: u32 = MUSIC_PIT_DIVISOR as u32 * TIC_HZ;
/// The tic rate, 70 Hz (the game's `TICS_PER_SECOND`, from the rates above).
const TIC_HZ: u32 = MUSIC_TICKS_PER_SECOND / TIMER_TICKS_PER_TIC;

/// Whole tics of 1/70 s in `counts` PIT counts.
pub const fn tics_in_pit_counts(counts: u64) -> u64 {
    counts * TIC_HZ as u64 / PIT_CLOCK_HZ as u64
}

/// The rate of a PIT channel 0 divisor in millihertz: what the hardware really gives for it
/// (0 stands for 65536, as the PIT reads it).
pub const fn pit_rate_millihertz(divisor: u16) -> u32 {
    let counts = if divisor == 0 {
        0x10000
    } else {
        divisor as u64
    };
    ((PIT_CLOCK_HZ as u64 * 1000 + counts / 2) / counts) as u32
}

/// What one timer interrupt at the music's rate brings besides the music's step.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TimerTick {
    /// A tic of 1/70 s ended with this interrupt: the game's tic count went up by one.
    pub tic: bool,
    /// 65536 PIT counts have passed since the last BIOS tick: the BIOS's own handler must
    /// have this interrupt, to keep the time of day.
    pub bios_tick: bool,
}

/// The count the timer interrupt keeps at the music's rate: the game's tics of 1/70 s by the
/// PIT's own time, and the BIOS's 18.2 Hz ticks.
///
/// Nothing is rounded away. Each interrupt adds its 1705 PIT counts, times 70, to the phase
/// of the tic under way ([`TIC_PHASE_PER_INTERRUPT`]), and a tic ends when the phase reaches
/// [`PIT_CLOCK_HZ`], the rest carried into the next: so after the interrupts of `t` seconds
/// of PIT time there have been `70 * t` tics, less a fraction of one, whatever the frames took
/// (a tic is ten interrupts, and one in about 374 is nine: 1705 counts make 699.81
/// interrupts a second, not 700). The PIT counts since the last BIOS tick are kept modulo
/// 65536 in the same way, so the BIOS clock keeps the PIT's time too.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct TimerClock {
    tics: u32,
    tic_phase: u32,
    ticks_into_tic: u8,
    bios_counts: u16,
}

impl TimerClock {
    /// No interrupt yet: no tic, no BIOS tick.
    pub const fn new() -> Self {
        Self {
            tics: 0,
            tic_phase: 0,
            ticks_into_tic: 0,
            bios_counts: 0,
        }
    }

    /// One interrupt at [`MUSIC_PIT_DIVISOR`]: what it brings.
    pub const fn tick(&mut self) -> TimerTick {
        self.tic_phase += TIC_PHASE_PER_INTERRUPT;
        let tic = self.tic_phase >= PIT_CLOCK_HZ;
        if tic {
            self.tic_phase -= PIT_CLOCK_HZ;
            self.ticks_into_tic = 0;
            self.tics = self.tics.wrapping_add(1);
        } else {
            self.ticks_into_tic += 1;
        }
        let (counts, bios_tick) = self.bios_counts.overflowing_add(MUSIC_PIT_DIVISOR);
        self.bios_counts = counts;
        TimerTick { tic, bios_tick }
    }

    /// Whole tics since [`TimerClock::new`]; wraps after about 2 years.
    pub const fn tics(&self) -> u32 {
        self.tics
    }

    /// The interrupts of the tic under way since the last tic ended (0 to 9).
    pub const fn ticks_into_tic(&self) -> u8 {
        self.ticks_into_tic
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_page_drawn_into_is_never_one_that_may_be_on_screen() {
        let mut pages = PageRing::new();
        let mut drawn = [0u32; PageRing::PAGES as usize];
        for _ in 0..100 {
            assert_ne!(pages.drawn(), pages.shown(), "{pages:?}");
            assert_ne!(pages.drawn(), pages.shown_before(), "{pages:?}");
            assert!(pages.drawn() < PageRing::PAGES);
            drawn[usize::from(pages.drawn())] += 1;
            pages.flip();
        }
        assert!(
            drawn.iter().all(|&count| count >= 33),
            "each page in turn: {drawn:?}"
        );
    }

    use super::*;

    #[test]
    fn dac_levels_span_six_bits() {
        assert_eq!(dac_level(0), 0);
        assert_eq!(dac_level(255), 63);
        assert_eq!(dac_level(128), 32);
    }

    #[test]
    fn pit_divisors() {
        assert_eq!(pit_divisor(70), 17045);
        assert_eq!(
            pit_divisor(18),
            0,
            "below 18.2 Hz the divisor does not fit 16 bits"
        );
        assert_eq!(pit_divisor(1000), 1193);
        // 70 Hz is within 0.01% of the rate asked for.
        let actual_millihertz = PIT_CLOCK_HZ as u64 * 1000 / pit_divisor(70) as u64;
        assert!(
            actual_millihertz.abs_diff(70_000) < 7,
            "{actual_millihertz}"
        );
    }

    #[test]
    fn speaker_divisors() {
        // Concert A: 1193182 / 440 = 2711.8, rounded up.
        assert_eq!(speaker_divisor(440), 2712);
        assert_eq!(speaker_divisor(1000), 1193);
        // Out-of-range tones are clamped, never 0 (which the PIT reads as 65536).
        assert_eq!(speaker_divisor(0), speaker_divisor(SPEAKER_MIN_HZ));
        assert_eq!(speaker_divisor(20), 59659);
        assert_eq!(speaker_divisor(u16::MAX), 60);
        // Channel 2, lobyte/hibyte, mode 3, binary: the command every PC game sends.
        assert_eq!(PIT_CHANNEL_2_SQUARE_WAVE, 0xB6);
    }

    #[test]
    fn paragraphs_round_up() {
        assert_eq!(paragraphs(0), 0);
        assert_eq!(paragraphs(1), 1);
        assert_eq!(paragraphs(16), 1);
        assert_eq!(paragraphs(64000), 4000);
        assert_eq!(paragraphs(65521), 4096);
    }
}
