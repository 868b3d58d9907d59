//! The synthesised digitised effects: the same bytes every time, each effect's sound as long
//! as it is meant to be and not silent, and the default pack's `DIGI` section read back
//! sound for sound as the generator wrote it; the section's writer refuses what the reader
//! would.

use magic_rays::digitised::{MAX_RATE, MAX_SOUND_LEN, MIN_RATE, SILENCE};
use magic_rays::pack::{Pack, TAG_DIGITISED};
use magic_rays::sound::Effect;
use magic_rays_tools::effects::{RATE, digitised_section, effects_section, synthesise};
use magic_rays_tools::packer;

/// The loudest sample's distance from silence, in `samples`.
fn peak(samples: &[u8]) -> u8 {
    samples
        .iter()
        .map(|&sample| sample.abs_diff(SILENCE))
        .max()
        .unwrap_or(0)
}

#[test]
fn every_effect_has_a_sound_the_same_every_time() {
    for effect in Effect::ALL {
        let sound = synthesise(effect);
        assert_eq!(sound, synthesise(effect), "{effect:?}");
        let seconds = sound.len() as f64 / f64::from(RATE);
        assert!((0.08..=0.5).contains(&seconds), "{effect:?}: {seconds} s");
        assert!(peak(&sound) >= 40, "{effect:?}: peak {}", peak(&sound));
    }
    // The sounds differ from each other.
    let sounds: std::collections::BTreeSet<Vec<u8>> = Effect::ALL
        .iter()
        .map(|&effect| synthesise(effect))
        .collect();
    assert_eq!(sounds.len(), Effect::COUNT);
    // A shot is loud at once (it is heard at its tic) and dies away by its end.
    let shot = synthesise(Effect::Shot);
    let tic = usize::from(RATE) / 70;
    assert!(peak(&shot[..tic]) >= 80, "{}", peak(&shot[..tic]));
    assert!(peak(&shot[shot.len() - tic..]) < 16);
}

#[test]
fn the_default_pack_holds_every_sound_as_synthesised() {
    let spec = packer::default_spec().unwrap();
    let bytes = packer::build_pack(&spec).unwrap();
    let pack = Pack::open(bytes.as_slice()).unwrap();
    let (section_offset, longest) = pack.digitised().unwrap();
    let section = pack.section(TAG_DIGITISED).unwrap();
    assert_eq!(section.offset, section_offset);
    let mut total = 0;
    let mut longest_made = 0;
    for effect in Effect::ALL {
        let made = synthesise(effect);
        let sound = pack.digitised_sound(effect).unwrap();
        assert_eq!(sound.rate, RATE);
        assert_eq!(usize::from(sound.len), made.len(), "{effect:?}");
        let start = sound.offset as usize;
        assert_eq!(&bytes[start..start + made.len()], made.as_slice());
        total += made.len();
        longest_made = longest_made.max(made.len());
    }
    assert_eq!(usize::from(longest), longest_made);
    assert_eq!(section.len as usize, 4 + 8 * Effect::COUNT + total);
    assert_eq!(effects_section().len(), section.len as usize);
    // The budget: the pack lives in conventional memory, and so does the DMA buffer of
    // twice the longest sound; a recording in DOSBox-X, with the scalers of whole walls,
    // leaves about 38 KiB for them and the code.
    assert!(total < 20 * 1024, "the sounds take {total} bytes");
    assert!(
        longest_made < 4 * 1024,
        "the longest sound is {longest_made} bytes"
    );
}

#[test]
fn the_writer_refuses_a_section_the_reader_would() {
    let sound = (vec![SILENCE; 100], RATE);
    let sounds = vec![sound.clone(); Effect::COUNT];
    assert!(digitised_section(&sounds).is_ok());
    assert!(digitised_section(&sounds[1..]).is_err());
    let mut more = sounds.clone();
    more.push(sound.clone());
    assert!(digitised_section(&more).is_err());
    let mut empty = sounds.clone();
    empty[4] = (Vec::new(), RATE);
    assert!(digitised_section(&empty).is_err());
    let mut slow = sounds.clone();
    slow[4].1 = MIN_RATE - 1;
    assert!(digitised_section(&slow).is_err());
    let mut fast = sounds.clone();
    fast[4].1 = MAX_RATE + 1;
    assert!(digitised_section(&fast).is_err());
    let mut long = sounds;
    long[4] = (vec![SILENCE; usize::from(MAX_SOUND_LEN) + 1], RATE);
    assert!(digitised_section(&long).is_err());
}
