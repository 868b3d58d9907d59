//! Hardware arithmetic the DOS platform needs, kept in the core so it is tested on the host.

/// The VGA DAC takes 6 bits per colour component: the 8-bit palette's value scaled down.
pub const fn dac_level(component: u8) -> u8 {
    component >> 2
}

/// Bytes (paragraphs of 16) needed to hold `bytes`, rounded up, as DOS counts memory.
pub const fn paragraphs(bytes: u32) -> u32 {
    bytes.div_ceil(16)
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

#[cfg(test)]
mod tests {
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
    fn paragraphs_round_up() {
        assert_eq!(paragraphs(0), 0);
        assert_eq!(paragraphs(1), 1);
        assert_eq!(paragraphs(16), 1);
        assert_eq!(paragraphs(64000), 4000);
        assert_eq!(paragraphs(65521), 4096);
    }
}
