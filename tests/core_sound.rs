//! Sound tests: the effects' note tables are playable on the PC speaker and short, and the
//! sequencer walks through them tic by tic as the timer runs.

use magic_rays::hardware::{PIT_CLOCK_HZ, SPEAKER_MAX_HZ, SPEAKER_MIN_HZ, speaker_divisor};
use magic_rays::sound::{Effect, Sequencer, notes};

#[test]
fn every_effect_is_short_and_playable() {
    for effect in Effect::ALL {
        let sequence = notes(effect);
        assert!(!sequence.is_empty(), "{effect:?}");
        assert!(sequence[0].hz != 0, "{effect:?} starts with a rest");
        let total: u32 = sequence.iter().map(|note| u32::from(note.tics)).sum();
        // At most a second (70 tics): effects must not drown each other out.
        assert!(total <= 70, "{effect:?} lasts {total} tics");
        for note in sequence {
            assert!(note.tics >= 1, "{effect:?}");
            if note.hz != 0 {
                assert!(
                    (SPEAKER_MIN_HZ..=SPEAKER_MAX_HZ).contains(&note.hz),
                    "{effect:?}"
                );
                // The PIT plays the note within 0.5% of its frequency.
                let divisor = u32::from(speaker_divisor(note.hz));
                let played = PIT_CLOCK_HZ as f64 / divisor as f64;
                let error = (played - f64::from(note.hz)).abs() / f64::from(note.hz);
                assert!(error < 0.005, "{effect:?} {} Hz plays at {played}", note.hz);
            }
        }
    }
    for (i, &a) in Effect::ALL.iter().enumerate() {
        for &b in &Effect::ALL[i + 1..] {
            assert_ne!(notes(a), notes(b), "{a:?} and {b:?} sound the same");
        }
    }
}

#[test]
fn the_sequencer_plays_each_note_for_its_tics() {
    for effect in Effect::ALL {
        let sequence = notes(effect);
        let mut sequencer = Sequencer::new();
        assert_eq!(sequencer.tone(), None);
        sequencer.start(effect);
        assert_eq!(sequencer.playing(), Some(effect));
        // One tic at a time: each note's tone lasts exactly its tics.
        let mut heard = Vec::new();
        let mut tone = sequencer.tone();
        while sequencer.playing().is_some() {
            heard.push(tone);
            tone = sequencer.advance(1);
        }
        let expected: Vec<Option<u16>> = sequence
            .iter()
            .flat_map(|note| {
                let tone = (note.hz != 0).then_some(note.hz);
                std::iter::repeat_n(tone, usize::from(note.tics))
            })
            .collect();
        assert_eq!(heard, expected, "{effect:?}");
        assert_eq!(tone, None, "silent after the end");
    }
}

#[test]
fn big_steps_skip_notes_and_zero_steps_change_nothing() {
    let sequence = notes(Effect::Door);
    let mut sequencer = Sequencer::new();
    sequencer.start(Effect::Door);
    assert_eq!(sequencer.advance(0), Some(sequence[0].hz));
    let first_two = u32::from(sequence[0].tics) + u32::from(sequence[1].tics);
    assert_eq!(sequencer.advance(first_two), Some(sequence[2].hz));
    assert_eq!(sequencer.advance(1000), None);
    assert_eq!(sequencer.playing(), None);
}

#[test]
fn a_new_effect_cuts_off_the_old_one() {
    let mut sequencer = Sequencer::new();
    sequencer.start(Effect::PushWall);
    sequencer.advance(5);
    sequencer.start(Effect::Pickup);
    assert_eq!(sequencer.tone(), Some(notes(Effect::Pickup)[0].hz));
    sequencer.stop();
    assert_eq!(sequencer.tone(), None);
}

#[test]
fn the_state_survives_a_round_trip_through_a_word() {
    let mut states = vec![Sequencer::new()];
    for effect in Effect::ALL {
        let mut sequencer = Sequencer::new();
        sequencer.start(effect);
        while sequencer.playing().is_some() {
            states.push(sequencer);
            sequencer.advance(1);
        }
    }
    for state in states {
        assert_eq!(Sequencer::from_word(state.to_word()), state);
    }
    // Nonsense reads as silence rather than panicking.
    for word in [0xFE, 0x0000_FF00 | Effect::Key as u32, u32::MAX] {
        assert_eq!(Sequencer::from_word(word), Sequencer::new());
    }
}

#[test]
fn the_adlib_effects_write_only_the_channel_no_song_may_touch() {
    use magic_rays::music::{EFFECTS_CHANNEL, OPL_OPERATOR_OFFSETS, register_allowed};
    use magic_rays::sound::opl_patch;
    let modulator = OPL_OPERATOR_OFFSETS[usize::from(EFFECTS_CHANNEL)];
    let mut expected: Vec<u8> = [0x20, 0x40, 0x60, 0x80, 0xE0]
        .into_iter()
        .flat_map(|base| [base + modulator, base + modulator + 3])
        .collect();
    expected.push(0xC0 + EFFECTS_CHANNEL);
    expected.sort_unstable();
    for effect in Effect::ALL {
        let patch = opl_patch(effect);
        let writes = patch.writes(EFFECTS_CHANNEL);
        let mut registers: Vec<u8> = writes.iter().map(|&(register, _)| register).collect();
        registers.sort_unstable();
        assert_eq!(registers, expected, "{effect:?}");
        for (register, _) in writes {
            assert!(!register_allowed(register), "{effect:?}: {register:#x}");
        }
        // The values are the patch's, each operator's in its place.
        assert!(writes.contains(&(0x20 + modulator, patch.modulator[0])));
        assert!(writes.contains(&(0xE3 + modulator, patch.carrier[4])));
        assert!(writes.contains(&(0xC0 + EFFECTS_CHANNEL, patch.feedback)));
    }
    // The guns, the chimes, the machines and the voices sound unlike each other.
    assert_ne!(opl_patch(Effect::Shot), opl_patch(Effect::Pickup));
    assert_ne!(opl_patch(Effect::Door), opl_patch(Effect::Alert));
}

#[test]
fn the_32_bit_pitch_is_the_exact_one() {
    use magic_rays::music::OplPitch;
    for hz in 0..=7000u16 {
        assert_eq!(
            OplPitch::from_hz(hz),
            OplPitch::from_millihertz(u32::from(hz) * 1000),
            "{hz} Hz"
        );
    }
    // Every effect's note has a pitch.
    for effect in Effect::ALL {
        for note in magic_rays::sound::notes(effect) {
            assert!(
                note.hz == 0 || OplPitch::from_hz(note.hz).is_some(),
                "{effect:?}"
            );
        }
    }
}
