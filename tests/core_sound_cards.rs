//! Finding the sound cards: the `BLASTER` variable read as installers wrote it, and the
//! AdLib timer test's verdict on what the status port can read.

use magic_rays::sound_cards::{BlasterSettings, adlib_answered};

fn parsed(value: &str) -> Option<BlasterSettings> {
    BlasterSettings::parse(value.as_bytes())
}

#[test]
fn blaster_values_as_installers_and_emulators_write_them() {
    let sb16 = BlasterSettings {
        port: 0x220,
        irq: 7,
        dma: 1,
    };
    // DOSBox's own, and the same in other orders, cases and spacings.
    assert_eq!(parsed("A220 I7 D1 H5 T6"), Some(sb16));
    assert_eq!(parsed("T6 D1 I7 A220"), Some(sb16));
    assert_eq!(parsed("a220 i7 d1"), Some(sb16));
    assert_eq!(parsed("  A220\tI7  D1 P330 "), Some(sb16));
    assert_eq!(
        parsed("A240 I5 D3 T4"),
        Some(BlasterSettings {
            port: 0x240,
            irq: 5,
            dma: 3,
        })
    );
    assert_eq!(
        parsed("A280 I10 D0"),
        Some(BlasterSettings {
            port: 0x280,
            irq: 10,
            dma: 0,
        })
    );
}

#[test]
fn blaster_values_a_sound_blaster_cannot_have_are_refused() {
    for value in [
        "",
        "I7 D1",             // no port
        "A220 D1",           // no IRQ
        "A220 I7",           // no DMA channel
        "A22G I7 D1",        // not hex
        "A I7 D1",           // no digits
        "A200 I7 D1",        // below 0x210
        "A290 I7 D1",        // above 0x280
        "A225 I7 D1",        // not a multiple of 0x10
        "A220 I4 D1",        // an IRQ no card uses
        "A220 I7 D2",        // DMA 2 is the floppy's
        "A220 I7 D5",        // a 16-bit channel as the 8-bit one
        "A220 I7 D99999999", // past any number
    ] {
        assert_eq!(parsed(value), None, "{value:?}");
    }
}

#[test]
fn the_adlib_answers_only_with_both_timer_states() {
    // An OPL2: no flag while idle, an interrupt from timer 1 once it ran out (the low bits
    // are whatever the chip leaves there).
    assert!(adlib_answered(0x00, 0xC0));
    assert!(adlib_answered(0x06, 0xC6));
    // No card: the bus floats high, or reads the same either time.
    assert!(!adlib_answered(0xFF, 0xFF));
    assert!(!adlib_answered(0x00, 0x00));
    // Timer 2's flag instead of timer 1's, or a flag before the timer started.
    assert!(!adlib_answered(0x00, 0xA0));
    assert!(!adlib_answered(0xC0, 0xC0));
}
