//! Hardware arithmetic the DOS platform needs, kept in the core so it is tested on the host.

/// The VGA DAC takes 6 bits per colour component: the 8-bit palette's value scaled down.
pub const fn dac_level(component: u8) -> u8 {
    component >> 2
}

/// Bytes (paragraphs of 16) needed to hold `bytes`, rounded up, as DOS counts memory.
pub const fn paragraphs(bytes: u32) -> u32 {
    bytes.div_ceil(16)
}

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
    fn paragraphs_round_up() {
        assert_eq!(paragraphs(0), 0);
        assert_eq!(paragraphs(1), 1);
        assert_eq!(paragraphs(16), 1);
        assert_eq!(paragraphs(64000), 4000);
        assert_eq!(paragraphs(65521), 4096);
    }
}
