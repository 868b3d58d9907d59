//! AdLib music in the core: the timer's 700 Hz count against the game's 70 Hz tics, the OPL
//! pitches against the OPL2's formula, the song format written and read back, and the
//! player's writes, tick by tick, through a loop and a stop.

use magic_rays::game::TICS_PER_SECOND;
use magic_rays::hardware::{
    MUSIC_PIT_DIVISOR, MUSIC_TICKS_PER_SECOND, PIT_CLOCK_HZ, PIT_COUNTS_PER_BIOS_TICK,
    TIC_PHASE_PER_INTERRUPT, TIMER_TICKS_PER_TIC, TimerClock, pit_divisor, pit_rate_millihertz,
    tics_in_pit_counts,
};
use magic_rays::hash::fnv1a;
use magic_rays::music::{
    EFFECTS_CHANNEL, Event, MAX_MUSIC_VOLUME, MAX_SONG_EVENTS, MusicPlayer, OPL_CHANNELS,
    OPL_LEVEL, OPL_MAX_BLOCK, OPL_MAX_FNUM, OPL_OPERATOR_OFFSETS, OPL_RHYTHM, Opl, OplPitch, Song,
    SongError, SongHeader, level_song, note_millihertz, operator_channel, register_allowed,
};
use magic_rays::pack::{HEADER_LEN, MAGIC, Pack, PackError, TAG_MUSIC, VERSION};

/// Every write the player made, with the step (from 0) it made it in.
#[derive(Default)]
struct Recording {
    step: u32,
    writes: Vec<(u32, u8, u8)>,
}

impl Opl for Recording {
    fn write(&mut self, register: u8, value: u8) {
        self.writes.push((self.step, register, value));
    }
}

fn event(register: u8, value: u8, delay: u16) -> Event {
    Event {
        register,
        value,
        delay,
    }
}

/// A song's bytes: the header (its loop's length added up from the events) and the events.
fn song_bytes(events: &[Event], loop_from: u16) -> Vec<u8> {
    let header = SongHeader {
        event_count: events.len() as u16,
        loop_from,
        loop_ticks: events[usize::from(loop_from)..]
            .iter()
            .map(|event| u32::from(event.delay))
            .sum(),
    };
    let mut bytes = header.to_bytes().to_vec();
    for event in events {
        bytes.extend(event.to_bytes());
    }
    bytes
}

/// Two set-up writes, then a loop: channel 0 on at tick 0, channel 3 on at 5, 0 off at 12,
/// 3 off at 40, and back (the loop 60 ticks long).
fn little_song() -> Vec<Event> {
    vec![
        event(0x01, 0x20, 0),
        event(0xC0, 0x0E, 0),
        event(0xA0, 0x44, 0),
        event(0xB0, 0x32, 5),
        event(0xA3, 0x81, 0),
        event(0xB3, 0x2D, 7),
        event(0xB0, 0x12, 28),
        event(0xB3, 0x0D, 20),
    ]
}

#[test]
fn the_timer_runs_at_700_hz_and_about_ten_interrupts_make_a_tic() {
    assert_eq!(
        MUSIC_TICKS_PER_SECOND,
        TIMER_TICKS_PER_TIC * TICS_PER_SECOND
    );
    // 1193182 / 700 = 1704.55: rounded to nearest.
    assert_eq!(MUSIC_PIT_DIVISOR, 1705);
    assert_eq!(MUSIC_PIT_DIVISOR, pit_divisor(700));
    assert_eq!(TIC_PHASE_PER_INTERRUPT, 1705 * 70);
    // What the PIT really gives: 699.813 Hz, within 0.03% of 700.
    assert_eq!(pit_rate_millihertz(MUSIC_PIT_DIVISOR), 699_813);
    assert_eq!(pit_rate_millihertz(0), 18_207);
    assert_eq!(tics_in_pit_counts(u64::from(PIT_CLOCK_HZ)), 70);
    assert_eq!(tics_in_pit_counts(u64::from(PIT_CLOCK_HZ) - 1), 69);
    assert_eq!(tics_in_pit_counts(60 * u64::from(PIT_CLOCK_HZ)), 4200);
}

/// The interrupts in `seconds` of the PIT's time at the music's rate (whole ones).
fn interrupts_in(seconds: u64) -> u64 {
    seconds * u64::from(PIT_CLOCK_HZ) / u64::from(MUSIC_PIT_DIVISOR)
}

#[test]
fn a_minute_of_the_pits_time_is_4200_tics_and_the_bios_keeps_its_time() {
    let mut clock = TimerClock::new();
    let minute = interrupts_in(60);
    // 60 s of 1705 counts: 41988.9 interrupts, not 42000.
    assert_eq!(minute, 41_988);
    let mut tics = 0u64;
    let mut bios_ticks = 0u64;
    let mut since_tic = 0;
    let mut short_tics = 0;
    for interrupt in 1..=minute {
        let tick = clock.tick();
        since_tic += 1;
        tics += u64::from(tick.tic);
        bios_ticks += u64::from(tick.bios_tick);
        // At every interrupt the tics are the whole 1/70 s in the PIT counts so far.
        let pit_counts = interrupt * u64::from(MUSIC_PIT_DIVISOR);
        assert_eq!(u64::from(clock.tics()), tics_in_pit_counts(pit_counts));
        if tick.tic {
            assert!(
                since_tic == 10 || since_tic == 9,
                "a tic of {since_tic} interrupts"
            );
            short_tics += u32::from(since_tic == 9);
            since_tic = 0;
        }
        assert_eq!(u32::from(clock.ticks_into_tic()), since_tic);
    }
    // The last whole tic ends 0.3 interrupts past the 41988th: 4199 here, the 4200th next.
    assert_eq!(tics, 4199);
    assert!(clock.tick().tic);
    assert_eq!(clock.tics(), 4200);
    // Ten interrupts a tic but for the ones that catch up with the PIT: 11 of 4200.
    assert_eq!(short_tics, 11);
    // A BIOS tick each time 65536 PIT counts have passed, none lost to rounding.
    let pit_counts = minute * u64::from(MUSIC_PIT_DIVISOR);
    assert_eq!(bios_ticks, pit_counts / u64::from(PIT_COUNTS_PER_BIOS_TICK));
    assert_eq!(bios_ticks, 1092);
}

#[test]
fn an_hour_of_the_pits_time_is_252000_tics() {
    let mut clock = TimerClock::new();
    for _ in 0..interrupts_in(3600) {
        clock.tick();
    }
    // 3600 s: the interrupts end 0.5 of one short of the hour, less than a tic.
    assert_eq!(clock.tics(), 251_999);
    clock.tick();
    assert_eq!(clock.tics(), 252_000);
}

#[test]
fn a4_is_fnum_580_in_block_4() {
    assert_eq!(note_millihertz(69), 440_000);
    let a4 = OplPitch::from_millihertz(440_000).unwrap();
    assert_eq!(
        a4,
        OplPitch {
            fnum: 580,
            block: 4
        }
    );
    // 580 * 49716 / 2^16 = 439.991 Hz.
    assert_eq!(a4.millihertz(), 439_991);
    assert_eq!(a4.fnum_low(), 0x44);
    assert_eq!(a4.key_block(true), 0x20 | 4 << 2 | 0x02);
    assert_eq!(a4.key_block(false), 4 << 2 | 0x02);
    assert_eq!(OplPitch::from_registers(0x44, 0x32), a4);
}

#[test]
fn every_note_the_opl_sounds_is_its_nearest_fnum_within_two_cents_from_c1_up() {
    let mut sounded = 0;
    for note in 0..=127u8 {
        let ideal = 440.0 * 2f64.powf((f64::from(note) - 69.0) / 12.0);
        let table = f64::from(note_millihertz(note)) / 1000.0;
        assert!(
            (table - ideal).abs() <= 0.001 + ideal * 2e-6,
            "note {note}: {table} Hz against {ideal} Hz"
        );
        let Some(pitch) = OplPitch::from_millihertz(note_millihertz(note)) else {
            // Only the notes above what block 7 reaches (1023 * 49716 / 2^13 = 6208 Hz).
            assert!(ideal > 6208.0, "note {note} ({ideal} Hz) has no pitch");
            continue;
        };
        sounded += 1;
        assert!(pitch.fnum <= OPL_MAX_FNUM && pitch.block <= OPL_MAX_BLOCK);
        // The OPL2's formula: f = fnum * 49716 / 2^(20 - block).
        let heard = f64::from(pitch.fnum) * 49716.0 / 2f64.powi(20 - i32::from(pitch.block));
        // The nearest F-number: off by at most half a step, 1/1024 of the pitch from block 1
        // up (where the F-number is at least 512), under two cents from C1 (note 24) up.
        let error = (heard / ideal - 1.0).abs();
        assert!(
            error <= 0.5 / f64::from(pitch.fnum) + 1e-6,
            "note {note}: {heard} Hz"
        );
        let cents = 1200.0 * (heard / ideal).log2();
        assert!(
            note < 24 || cents.abs() < 1.7,
            "note {note}: {heard} Hz, {cents} cents"
        );
        assert!(
            (f64::from(pitch.millihertz()) - heard * 1000.0).abs() <= 0.5,
            "note {note}"
        );
        // The lowest block that holds it: in the block below, the F-number would not fit.
        if pitch.block > 0 {
            let below = ideal * 2f64.powi(21 - i32::from(pitch.block)) / 49716.0;
            assert!(
                below.round() > 1023.0,
                "note {note} fits block {}",
                pitch.block - 1
            );
        }
        let registers = OplPitch::from_registers(pitch.fnum_low(), pitch.key_block(true));
        assert_eq!(registers, pitch);
    }
    assert_eq!(sounded, 115, "C-1 to F#8");
    assert_eq!(OplPitch::from_millihertz(0), None);
}

#[test]
fn a_song_written_reads_back_event_for_event() {
    let events = little_song();
    let bytes = song_bytes(&events, 2);
    assert_eq!(bytes.len(), 8 + 4 * events.len());
    assert_eq!(&bytes[..8], &[8, 0, 2, 0, 60, 0, 0, 0]);
    assert_eq!(&bytes[8 + 4 * 3..8 + 4 * 4], &[0xB0, 0x32, 5, 0]);
    let song = Song::open(bytes.as_slice()).unwrap();
    assert_eq!(
        song.header(),
        SongHeader {
            event_count: 8,
            loop_from: 2,
            loop_ticks: 60
        }
    );
    for (index, expected) in events.iter().enumerate() {
        assert_eq!(song.event(index as u16), *expected);
    }
}

#[test]
fn malformed_songs_are_refused() {
    let good = song_bytes(&little_song(), 2);
    let open = |bytes: &[u8]| Song::open(bytes).err();
    assert_eq!(open(&good), None);
    assert_eq!(open(&good[..7]), Some(SongError::BadLength));
    assert_eq!(open(&good[..good.len() - 1]), Some(SongError::BadLength));
    let mut longer = good.clone();
    longer.extend([0; 4]);
    assert_eq!(open(&longer), Some(SongError::BadLength));
    let with_header = |count: u16, loop_from: u16, loop_ticks: u32| {
        let mut bytes = good.clone();
        let header = SongHeader {
            event_count: count,
            loop_from,
            loop_ticks,
        };
        bytes[..8].copy_from_slice(&header.to_bytes());
        bytes
    };
    assert_eq!(open(&with_header(0, 0, 60)), Some(SongError::BadHeader));
    assert_eq!(open(&with_header(8, 8, 60)), Some(SongError::BadHeader));
    assert_eq!(
        open(&with_header(MAX_SONG_EVENTS + 1, 0, 60)),
        Some(SongError::BadHeader)
    );
    assert_eq!(open(&with_header(8, 2, 59)), Some(SongError::BadLoop));
    // From event 4 the delays add up to 55, not 60.
    assert_eq!(open(&with_header(8, 4, 60)), Some(SongError::BadLoop));
    // A loop that takes no time would never let a step end.
    let silent = song_bytes(&[event(0xA0, 1, 7), event(0xB0, 0x20, 0)], 1);
    assert_eq!(open(&silent), Some(SongError::BadLoop));
    // The timers, the test register and the gaps between the operators' slots.
    for register in [
        0x00, 0x02, 0x03, 0x04, 0x26, 0x2E, 0x36, 0xA9, 0xB9, 0xBC, 0xC9, 0xF6,
        // The effects' channel: its operators and its channel registers.
        0x32, 0x35, 0x52, 0x75, 0x92, 0xF5, 0xA8, 0xB8, 0xC8,
    ] {
        assert!(!register_allowed(register), "{register:#x}");
        let mut events = little_song();
        events[5].register = register;
        assert_eq!(
            open(&song_bytes(&events, 2)),
            Some(SongError::BadRegister(5)),
            "{register:#x}"
        );
    }
    for register in [
        0x01, 0x08, 0x20, 0x34, 0x4D, 0x51, 0xA7, 0xB7, 0xBD, 0xC7, 0xE0, 0xF4,
    ] {
        assert!(register_allowed(register), "{register:#x}");
    }
}

/// Plays `song` for `steps` steps, each step's writes stamped with its number.
fn play(song: &[u8], steps: u32) -> (MusicPlayer<&[u8]>, Recording) {
    let mut player = MusicPlayer::new();
    let mut opl = Recording::default();
    player.play(Song::open(song).unwrap(), &mut opl);
    assert!(
        opl.writes.is_empty(),
        "nothing was playing: nothing to stop"
    );
    for step in 0..steps {
        opl.step = step;
        player.step(&mut opl);
    }
    (player, opl)
}

#[test]
fn events_land_at_their_ticks_and_the_loop_comes_round() {
    let bytes = song_bytes(&little_song(), 2);
    let (player, opl) = play(&bytes, 130);
    assert!(player.is_playing());
    let loop_writes = |start: u32| {
        vec![
            (start, 0xA0, 0x44),
            (start, 0xB0, 0x32),
            (start + 5, 0xA3, 0x81),
            (start + 5, 0xB3, 0x2D),
            (start + 12, 0xB0, 0x12),
            (start + 40, 0xB3, 0x0D),
        ]
    };
    let mut expected = vec![(0, 0x01, 0x20), (0, 0xC0, 0x0E)];
    expected.extend(loop_writes(0));
    expected.extend(loop_writes(60));
    expected.extend(loop_writes(120));
    expected.retain(|&(step, ..)| step < 130);
    assert_eq!(opl.writes, expected);
}

#[test]
fn after_n_tics_the_player_has_stepped_ten_times_n() {
    let bytes = song_bytes(&little_song(), 2);
    let mut player = MusicPlayer::new();
    let mut opl = Recording::default();
    player.play(Song::open(bytes.as_slice()).unwrap(), &mut opl);
    let mut clock = TimerClock::new();
    let mut steps = 0;
    // Each write as the tic it came in and the interrupt of that tic.
    let mut at_tics = Vec::new();
    while clock.tics() < 70 {
        let tic_before = clock.tics();
        let into_tic = clock.ticks_into_tic();
        opl.step = steps;
        let writes = opl.writes.len();
        player.step(&mut opl);
        for &(_, register, _) in &opl.writes[writes..] {
            at_tics.push((tic_before, into_tic, register));
        }
        steps += 1;
        clock.tick();
    }
    assert_eq!(steps, 700);
    assert_eq!(clock.tics(), 70);
    // Channel 3's writes: on 5 ticks into the loop (tic 0, 5 interrupts in), off 40 in (tic
    // 4, its first interrupt), then the same 60 ticks later.
    let channel_3: Vec<_> = at_tics
        .iter()
        .filter(|&&(_, _, register)| register == 0xB3)
        .collect();
    assert_eq!(
        channel_3[..4],
        [&(0, 5, 0xB3), &(4, 0, 0xB3), &(6, 5, 0xB3), &(10, 0, 0xB3)]
    );
    // A second's writes: the set-up's 2, 11 whole loops of 6 and the 5 of the 12th before
    // its key-off at tick 700.
    assert_eq!(opl.writes.len(), 2 + 6 * 11 + 5);
}

#[test]
fn stop_keys_off_every_channel_the_song_keyed_where_it_was() {
    let mut events = little_song();
    // The depth bits (0xC0), which must stay, the rhythm mode (0x20) and its bass drum on.
    events.insert(2, event(OPL_RHYTHM, 0xF0, 0));
    let bytes = song_bytes(&events, 2);
    let (mut player, mut opl) = play(&bytes, 8);
    opl.writes.clear();
    let song = player.stop(&mut opl);
    assert!(song.is_some());
    assert!(!player.is_playing());
    // Channels 0 and 3, the ones the song keyed, off with their pitches' top bits; the
    // other channels are left alone (sound effects may use them).
    let expected = vec![(7, 0xB0, 0x12), (7, 0xB3, 0x0D), (7, OPL_RHYTHM, 0xE0)];
    assert_eq!(opl.writes, expected);
    // Stopped, it writes nothing: not on a step, not on a second stop.
    opl.writes.clear();
    player.step(&mut opl);
    assert!(player.stop(&mut opl).is_none());
    assert!(opl.writes.is_empty());
    // Played again, the song starts from its first event.
    player.play(song.unwrap(), &mut opl);
    player.step(&mut opl);
    assert_eq!(opl.writes[0], (7, 0x01, 0x20));
}

#[test]
fn a_new_song_stops_the_one_playing_first() {
    let bytes = song_bytes(&little_song(), 2);
    let (mut player, mut opl) = play(&bytes, 1);
    opl.writes.clear();
    player.play(Song::open(bytes.as_slice()).unwrap(), &mut opl);
    // Channel 0 was keyed on at step 0 (channel 3 not yet): off, before anything new.
    assert_eq!(opl.writes, [(0, 0xB0, 0x12)]);
    player.step(&mut opl);
    assert_eq!(opl.writes[1], (0, 0x01, 0x20));
}

#[test]
fn the_volume_makes_the_heard_operators_quieter() {
    let events = [
        // Channel 0 modulated: its modulator (KSL bits kept) is not heard, its carrier is.
        event(0x40, 0x50, 0),
        event(0x43, 0x05, 0),
        // Channel 1 added: both heard, once its connection says so.
        event(0x41, 0x08, 0),
        event(0x44, 0x3C, 0),
        event(0xC1, 0x01, 0),
        event(0xC0, 0x00, 0),
        event(0xA0, 0x44, 0),
        event(0xB0, 0x32, 10),
    ];
    let bytes = song_bytes(&events, 0);
    let mut player = MusicPlayer::new();
    let mut opl = Recording::default();
    assert_eq!(player.volume(), MAX_MUSIC_VOLUME);
    // Not playing: the volume is kept for the next song, and nothing is written.
    player.set_volume(13, &mut opl);
    assert!(opl.writes.is_empty());
    player.play(Song::open(bytes.as_slice()).unwrap(), &mut opl);
    player.step(&mut opl);
    // Two volume steps down: 8 steps of 0.75 dB more on the heard operators, at most 63.
    assert_eq!(
        opl.writes,
        [
            (0, 0x40, 0x50),
            (0, 0x43, 0x0D),
            (0, 0x41, 0x08),
            (0, 0x44, 0x3F),
            (0, 0xC1, 0x01),
            (0, 0x41, 0x10),
            (0, 0xC0, 0x00),
            (0, 0xA0, 0x44),
            (0, 0xB0, 0x32),
        ]
    );
    // Louder while it plays: every level the song wrote, again.
    opl.writes.clear();
    player.set_volume(200, &mut opl);
    assert_eq!(player.volume(), MAX_MUSIC_VOLUME);
    assert_eq!(
        opl.writes,
        [
            (0, 0x40, 0x50),
            (0, 0x43, 0x05),
            (0, 0x41, 0x08),
            (0, 0x44, 0x3C)
        ]
    );
    opl.writes.clear();
    player.set_volume(0, &mut opl);
    assert_eq!(
        opl.writes,
        [
            (0, 0x40, 0x50),
            (0, 0x43, 0x3F),
            (0, 0x41, 0x3F),
            (0, 0x44, 0x3F)
        ]
    );
    // The loop comes round: the levels as the song gives them, at the volume set.
    opl.writes.clear();
    for step in 1..=10 {
        opl.step = step;
        player.step(&mut opl);
    }
    assert_eq!(opl.writes[..2], [(10, 0x40, 0x50), (10, 0x43, 0x3F)]);
    // The connection written again as it was: nothing more to write for it.
    assert_eq!(opl.writes[4..6], [(10, 0xC1, 0x01), (10, 0xC0, 0x00)]);
    // A stop keeps the volume.
    player.stop(&mut opl);
    assert_eq!(player.volume(), 0);
}

#[test]
fn each_operator_offset_belongs_to_its_channel() {
    let mut found = Vec::new();
    for offset in 0..0x20u8 {
        if let Some((channel, carrier)) = operator_channel(offset) {
            let modulator = OPL_OPERATOR_OFFSETS[usize::from(channel)];
            assert_eq!(
                offset,
                modulator + if carrier { 3 } else { 0 },
                "{offset:#x}"
            );
            assert_eq!(
                register_allowed(OPL_LEVEL + offset),
                channel != EFFECTS_CHANNEL,
                "{offset:#x}"
            );
            found.push(offset);
        } else {
            assert!(
                !register_allowed(OPL_LEVEL + offset) || offset > 0x15,
                "{offset:#x}"
            );
        }
    }
    assert_eq!(found.len(), 2 * usize::from(OPL_CHANNELS));
}

#[test]
fn levels_past_the_songs_take_the_level_songs_over_again() {
    assert_eq!(level_song(1, 4), Some(1));
    assert_eq!(level_song(3, 4), Some(3));
    assert_eq!(level_song(4, 4), Some(1));
    assert_eq!(level_song(5, 2), Some(1));
    assert_eq!(level_song(0, 4), None);
    assert_eq!(level_song(1, 1), None);
    assert_eq!(level_song(1, 0), None);
}

/// A pack of one section, `MUSC`, holding `section`.
fn pack_with_music(section: &[u8]) -> Vec<u8> {
    let mut pack = Vec::new();
    pack.extend(MAGIC);
    pack.extend(VERSION.to_le_bytes());
    pack.extend(1u16.to_le_bytes());
    let total = 32 + section.len();
    pack.extend((total as u32).to_le_bytes());
    pack.extend([0; 4]);
    pack.extend(TAG_MUSIC);
    pack.extend(32u32.to_le_bytes());
    pack.extend((section.len() as u32).to_le_bytes());
    pack.extend([0; 4]);
    pack.extend(section);
    let checksum = fnv1a(&pack[HEADER_LEN as usize..]);
    pack[12..16].copy_from_slice(&checksum.to_le_bytes());
    pack
}

/// A `MUSC` section of `songs`, offsets as the table says.
fn music_section(songs: &[&[u8]]) -> Vec<u8> {
    let mut section = (songs.len() as u16).to_le_bytes().to_vec();
    section.extend([0, 0]);
    let mut offset = 4 + 4 * songs.len();
    for song in songs {
        section.extend((offset as u32).to_le_bytes());
        offset += song.len();
    }
    for song in songs {
        section.extend(*song);
    }
    section
}

#[test]
fn the_pack_finds_each_song_and_refuses_a_bad_table() {
    let first = song_bytes(&little_song(), 2);
    let second = song_bytes(&[event(0xA0, 1, 3), event(0xB0, 0x21, 9)], 0);
    let bytes = pack_with_music(&music_section(&[&first, &second]));
    let pack = Pack::open(bytes.as_slice()).unwrap();
    assert_eq!(pack.song_count(), 2);
    assert_eq!(pack.song(0).unwrap().header().loop_ticks, 60);
    let song = pack.song(1).unwrap();
    assert_eq!(song.header().event_count, 2);
    assert_eq!(song.event(1), event(0xB0, 0x21, 9));
    assert_eq!(pack.song(2).err(), Some(PackError::BadSection(TAG_MUSIC)));

    let refused = |section: Vec<u8>| {
        let bytes = pack_with_music(&section);
        let pack = Pack::open(bytes.as_slice()).unwrap();
        (pack.song_count(), pack.song(0).err())
    };
    let error = Some(PackError::BadSection(TAG_MUSIC));
    let mut section = music_section(&[&first, &second]);
    section[0] = 0;
    assert_eq!(refused(section), (0, error));
    let mut section = music_section(&[&first, &second]);
    section[2] = 1;
    assert_eq!(refused(section), (0, error));
    // The first song's offset inside the table.
    let mut section = music_section(&[&first, &second]);
    section[4] = 8;
    assert_eq!(refused(section), (2, error));
    // The first song cut short by the second's offset.
    let mut section = music_section(&[&first, &second]);
    section[8] -= 4;
    assert_eq!(refused(section), (2, error));
    // A song with a register it may not write, inside a good table.
    let mut timer = little_song();
    timer[0].register = 0x04;
    let timer = song_bytes(&timer, 2);
    assert_eq!(refused(music_section(&[&timer])), (1, error));
    // No section: no songs, and the game plays none.
    let bytes = pack_with_music(&[]);
    let mut without = bytes.clone();
    without[16..20].copy_from_slice(b"NONE");
    let checksum = fnv1a(&without[HEADER_LEN as usize..]);
    without[12..16].copy_from_slice(&checksum.to_le_bytes());
    let pack = Pack::open(without.as_slice()).unwrap();
    assert_eq!(pack.song_count(), 0);
    assert_eq!(
        pack.song(0).err(),
        Some(PackError::MissingSection(TAG_MUSIC))
    );
}
