//! The digitised effects' section (`DIGI`) read and checked, the numbers of a Sound Blaster
//! transfer (the time constant, the DMA buffer's half, the ports and vectors), and the
//! mixer's choice of the device the effects play on.

use magic_rays::digitised::{
    DIGITISED_HEADER_LEN, ENTRY_LEN, MAX_RATE, MAX_SOUND_LEN, MIN_RATE, Sound, dma_half,
    time_constant,
};
use magic_rays::hash::fnv1a;
use magic_rays::pack::{HEADER_LEN, MAGIC, Pack, PackError, TAG_DIGITISED, VERSION};
use magic_rays::sound::{Effect, EffectsAllowed, EffectsDevice, EffectsHardware};
use magic_rays::sound_cards::{at_irq, dma_address_port, dma_page_port, irq_vector};

/// Where the one section starts in [`pack_with`]'s pack.
const SECTION_AT: u32 = 32;

/// A pack of one section, `DIGI`, holding `section`.
fn pack_with(section: &[u8]) -> Vec<u8> {
    let mut pack = Vec::new();
    pack.extend(MAGIC);
    pack.extend(VERSION.to_le_bytes());
    pack.extend(1u16.to_le_bytes());
    let total = SECTION_AT as usize + section.len();
    pack.extend((total as u32).to_le_bytes());
    pack.extend([0; 4]);
    pack.extend(TAG_DIGITISED);
    pack.extend(SECTION_AT.to_le_bytes());
    pack.extend((section.len() as u32).to_le_bytes());
    pack.extend([0; 4]);
    pack.extend(section);
    let checksum = fnv1a(&pack[HEADER_LEN as usize..]);
    pack[12..16].copy_from_slice(&checksum.to_le_bytes());
    pack
}

/// The table's end: where the first sound may start.
const TABLE_END: u32 = DIGITISED_HEADER_LEN + ENTRY_LEN * Effect::COUNT as u32;

/// A section of `count` entries (offset, len, rate) and then `data`.
fn section_of(entries: &[(u32, u16, u16)], data: &[u8]) -> Vec<u8> {
    let mut section = (entries.len() as u16).to_le_bytes().to_vec();
    section.extend([0, 0]);
    for &(offset, len, rate) in entries {
        section.extend(offset.to_le_bytes());
        section.extend(len.to_le_bytes());
        section.extend(rate.to_le_bytes());
    }
    section.extend(data);
    section
}

/// Every effect's entry: effect `i` has `10 + i` bytes at 11025 Hz, one after the other.
fn good_entries() -> (Vec<(u32, u16, u16)>, Vec<u8>) {
    let mut entries = Vec::new();
    let mut data = Vec::new();
    for index in 0..Effect::COUNT {
        let len = 10 + index as u16;
        entries.push((TABLE_END + data.len() as u32, len, 11025));
        data.extend(std::iter::repeat_n(index as u8, usize::from(len)));
    }
    (entries, data)
}

#[test]
fn a_section_reads_back_as_written() {
    let (entries, data) = good_entries();
    let bytes = pack_with(&section_of(&entries, &data));
    let pack = Pack::open(bytes.as_slice()).unwrap();
    let (section_offset, longest) = pack.digitised().unwrap();
    assert_eq!(section_offset, SECTION_AT);
    assert_eq!(longest, 10 + Effect::COUNT as u16 - 1);
    for (index, effect) in Effect::ALL.into_iter().enumerate() {
        let sound = pack.digitised_sound(effect).unwrap();
        assert_eq!(sound.len, 10 + index as u16);
        assert_eq!(sound.rate, 11025);
        assert_eq!(sound.offset, SECTION_AT + entries[index].0);
        // The offset is the pack's: the sound's own bytes are there.
        let start = sound.offset as usize;
        assert!(
            bytes[start..start + usize::from(sound.len)]
                .iter()
                .all(|&byte| byte == index as u8)
        );
    }
    let entry: [u8; 8] = section_of(&entries[..1], &[])[4..12].try_into().unwrap();
    assert_eq!(
        Sound::from_entry(&entry, 100),
        Sound {
            offset: 100 + TABLE_END,
            len: 10,
            rate: 11025
        }
    );
}

#[test]
fn a_bad_section_is_refused() {
    let bad = Err(PackError::BadSection(TAG_DIGITISED));
    let (entries, data) = good_entries();
    let refused = |entries: &[(u32, u16, u16)], data: &[u8]| {
        let bytes = pack_with(&section_of(entries, data));
        Pack::open(bytes.as_slice()).unwrap().digitised()
    };
    let changed = |index: usize, entry: (u32, u16, u16)| {
        let mut entries = entries.clone();
        entries[index] = entry;
        refused(&entries, &data)
    };
    let (offset, len, rate) = entries[3];
    // Too few, too many.
    assert_eq!(refused(&entries[..Effect::COUNT - 1], &data), bad);
    let mut more = entries.clone();
    more.push(entries[0]);
    assert_eq!(refused(&more, &data), bad);
    // A sound inside the table, past the end, empty, too long, too slow, too fast.
    assert_eq!(changed(3, (TABLE_END - 1, len, rate)), bad);
    assert_eq!(changed(3, (offset, len, rate)), Ok((SECTION_AT, 22)));
    let end = TABLE_END + data.len() as u32;
    assert_eq!(changed(12, (end - 21, 21, rate)), Ok((SECTION_AT, 21)));
    assert_eq!(changed(12, (end - 21, 22, rate)), bad);
    assert_eq!(changed(3, (u32::MAX - 2, len, rate)), bad);
    assert_eq!(changed(3, (offset, 0, rate)), bad);
    let long_data = vec![0x80; usize::from(MAX_SOUND_LEN) + 1];
    let mut long = entries.clone();
    long[0] = (end, MAX_SOUND_LEN + 1, rate);
    let mut all = data.clone();
    all.extend(&long_data);
    assert_eq!(refused(&long, &all), bad);
    long[0] = (end, MAX_SOUND_LEN, rate);
    assert_eq!(refused(&long, &all), Ok((SECTION_AT, MAX_SOUND_LEN)));
    assert_eq!(changed(3, (offset, len, MIN_RATE - 1)), bad);
    assert_eq!(changed(3, (offset, len, MAX_RATE + 1)), bad);
    assert!(changed(3, (offset, len, MIN_RATE)).is_ok());
    assert!(changed(3, (offset, len, MAX_RATE)).is_ok());
    // The reserved word, and a section cut short inside its table.
    let mut section = section_of(&entries, &data);
    section[2] = 1;
    let bytes = pack_with(&section);
    assert_eq!(Pack::open(bytes.as_slice()).unwrap().digitised(), bad);
    let section = section_of(&entries, &data);
    let bytes = pack_with(&section[..TABLE_END as usize - 1]);
    assert_eq!(Pack::open(bytes.as_slice()).unwrap().digitised(), bad);
}

#[test]
fn a_pack_without_the_section_says_so() {
    let bytes = pack_with(&[]);
    let mut without = bytes.clone();
    without[16..20].copy_from_slice(b"NONE");
    let checksum = fnv1a(&without[HEADER_LEN as usize..]);
    without[12..16].copy_from_slice(&checksum.to_le_bytes());
    let pack = Pack::open(without.as_slice()).unwrap();
    assert_eq!(
        pack.digitised(),
        Err(PackError::MissingSection(TAG_DIGITISED))
    );
}

#[test]
fn the_time_constant_gives_the_rate_back() {
    assert_eq!(time_constant(11025), 165);
    assert_eq!(time_constant(22050), 211);
    assert_eq!(time_constant(8000), 131);
    assert_eq!(time_constant(4000), 6);
    // Each rate's constant gives the sample period (256 - constant microseconds) nearest
    // the rate's own.
    for rate in MIN_RATE..=MAX_RATE {
        let period = 256.0 - f64::from(time_constant(rate));
        let wanted = 1e6 / f64::from(rate);
        assert!((period - wanted).abs() <= 0.5, "{rate}");
    }
}

#[test]
fn the_dma_half_never_crosses_a_page() {
    // The first half lies inside a page: it is the one.
    assert_eq!(dma_half(0x1000, 0x4000), 0x1000);
    // Ending exactly on the page's last byte still fits.
    assert_eq!(dma_half(0x1C00, 0x4000), 0x1C00);
    // One paragraph later it crosses: the second half, which starts past the boundary.
    assert_eq!(dma_half(0x1C01, 0x4000), 0x2001);
    for segment in (0..0xF000u16).step_by(7) {
        for half in [16, 0x1000, 0x2B70, MAX_SOUND_LEN] {
            let chosen = dma_half(segment, half);
            assert!(chosen == segment || chosen == segment + half / 16);
            let start = u32::from(chosen) << 4;
            let last = start + u32::from(half) - 1;
            assert_eq!(start >> 16, last >> 16, "{segment:04x} {half}");
            // Inside the block of two halves.
            assert!(last < (u32::from(segment) << 4) + 2 * u32::from(half));
        }
    }
}

#[test]
fn the_ports_and_vectors_of_a_card() {
    assert_eq!(dma_address_port(0), 0x00);
    assert_eq!(dma_address_port(1), 0x02);
    assert_eq!(dma_address_port(3), 0x06);
    assert_eq!(dma_page_port(0), 0x87);
    assert_eq!(dma_page_port(1), 0x83);
    assert_eq!(dma_page_port(3), 0x82);
    assert_eq!(irq_vector(5), 0x0D);
    assert_eq!(irq_vector(7), 0x0F);
    assert_eq!(irq_vector(3), 0x0B);
    assert_eq!(irq_vector(10), 0x72);
    assert_eq!(at_irq(2), 9);
    assert_eq!(irq_vector(2), 0x71);
}

#[test]
fn the_mixer_chooses_the_best_device_allowed_and_found() {
    use EffectsDevice::{Adlib, Blaster, Off, Speaker};
    let all = [false, true];
    for sound in all {
        for allow_blaster in all {
            for allow_adlib in all {
                for dsp in all {
                    for adlib in all {
                        for digitised in all {
                            let allowed = EffectsAllowed {
                                sound,
                                blaster: allow_blaster,
                                adlib: allow_adlib,
                            };
                            let found = EffectsHardware {
                                dsp,
                                adlib,
                                digitised,
                            };
                            let expected = if !sound {
                                Off
                            } else if allow_blaster && dsp && digitised {
                                Blaster
                            } else if allow_adlib && adlib {
                                Adlib
                            } else {
                                Speaker
                            };
                            assert_eq!(
                                EffectsDevice::choose(allowed, found),
                                expected,
                                "{allowed:?} {found:?}"
                            );
                        }
                    }
                }
            }
        }
    }
    // The cases spelt out: both cards, the Blaster; a Blaster turned off, the AdLib; no
    // cards, the speaker; `/nosound`, nothing.
    let everything = EffectsHardware {
        dsp: true,
        adlib: true,
        digitised: true,
    };
    let allowed = EffectsAllowed {
        sound: true,
        blaster: true,
        adlib: true,
    };
    assert_eq!(EffectsDevice::choose(allowed, everything), Blaster);
    let no_sb = EffectsAllowed {
        blaster: false,
        ..allowed
    };
    assert_eq!(EffectsDevice::choose(no_sb, everything), Adlib);
    let nothing = EffectsHardware {
        dsp: false,
        adlib: false,
        digitised: true,
    };
    assert_eq!(EffectsDevice::choose(allowed, nothing), Speaker);
    let silent = EffectsAllowed {
        sound: false,
        ..allowed
    };
    assert_eq!(EffectsDevice::choose(silent, everything), Off);
    assert_eq!(Blaster.name(), "blaster");
    assert_eq!(Off.name(), "off");
}
