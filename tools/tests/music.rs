//! The songs: scores compiled to OPL events and played back through the game's player, the
//! default pack's `MUSC` section read back through the game's reader, the title's first
//! notes at their pitches (the table a test of the game's sound can check against), and the
//! scores the compiler refuses, each with its line.

use magic_rays::hardware::MUSIC_TICKS_PER_SECOND;
use magic_rays::music::{MusicPlayer, Opl, Song, TITLE_SONG, level_song};
use magic_rays::pack::Pack;
use magic_rays_tools::music::{self, CompiledSong, SoundedNote, compile, opening_notes};
use magic_rays_tools::packer;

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

/// The writes the game's player makes of `song` in its first `steps` steps, after the
/// set-up.
fn played(song: &CompiledSong, steps: u32) -> Vec<(u32, u8, u8)> {
    let bytes = song.to_bytes();
    let mut player = MusicPlayer::new();
    let mut opl = Recording::default();
    player.play(Song::open(bytes.as_slice()).unwrap(), &mut opl);
    for step in 0..steps {
        opl.step = step;
        player.step(&mut opl);
    }
    opl.writes.split_off(usize::from(song.header.loop_from))
}

fn compiled(text: &str) -> CompiledSong {
    compile(text, "test.song").unwrap_or_else(|problems| panic!("{problems}"))
}

/// The frequency of a note named as the scores name it, by equal temperament (A4 440 Hz).
fn hz(name: &str) -> f64 {
    let semitone = match &name[..1] {
        "c" => 0,
        "d" => 2,
        "e" => 4,
        "f" => 5,
        "g" => 7,
        "a" => 9,
        "b" => 11,
        _ => panic!("{name}"),
    };
    let (shift, octave) = match name.as_bytes()[1] {
        b'#' => (1, &name[2..]),
        b'b' => (-1, &name[2..]),
        _ => (0, &name[1..]),
    };
    let octave: i32 = octave.parse().unwrap();
    let number = 12 * (octave + 1) + semitone + shift;
    440.0 * 2f64.powf(f64::from(number - 69) / 12.0)
}

#[test]
fn notes_are_keyed_on_and_off_at_their_ticks() {
    // 120 quarters a minute: a quarter is 350 ticks, a key-off 28 ticks before the end.
    let song = compiled("tempo: 120\nvoice: lead flute\na4:4 r c5:2\n");
    assert_eq!(song.header.loop_from, 3 + 11);
    assert_eq!(song.header.loop_ticks, 1400);
    assert_eq!(song.header.event_count, 14 + 6);
    let writes = played(&song, 1500);
    assert_eq!(
        writes,
        [
            (0, 0xA0, 0x44),
            (0, 0xB0, 0x32),
            (322, 0xB0, 0x12),
            // C5, 523.25 Hz: F-number 690 (0x2B2) in block 4, as A4's 580 (0x244).
            (700, 0xA0, 0xB2),
            (700, 0xB0, 0x32),
            (1372, 0xB0, 0x12),
            (1400, 0xA0, 0x44),
            (1400, 0xB0, 0x32),
        ]
    );
    // The set-up: waveforms on, no keyboard split, no rhythm mode, then the flute's patch
    // into channel 0's operators 0 and 3, and its feedback.
    let flute = music::instrument("flute").unwrap();
    let setup: Vec<(u8, u8)> = song.events[..14]
        .iter()
        .map(|event| (event.register, event.value))
        .collect();
    let mut expected = vec![(0x01, 0x20), (0x08, 0), (0xBD, 0)];
    for (operator, registers) in [(0, flute.modulator), (3, flute.carrier)] {
        for (base, value) in [0x20, 0x40, 0x60, 0x80, 0xE0].into_iter().zip(registers) {
            expected.push((base + operator, value));
        }
    }
    expected.push((0xC0, flute.feedback_connection));
    assert_eq!(setup, expected);
}

#[test]
fn a_pitch_its_channel_holds_is_not_written_again_but_the_loop_writes_it_afresh() {
    let song = compiled("tempo: 120\nvoice: lead flute\na4:4 a4 c5 c5\n");
    let writes: Vec<(u32, u8)> = played(&song, 1500)
        .into_iter()
        .map(|(step, register, _)| (step, register))
        .collect();
    assert_eq!(
        writes,
        [
            (0, 0xA0),
            (0, 0xB0),
            (322, 0xB0),
            (350, 0xB0),
            (672, 0xB0),
            (700, 0xA0),
            (700, 0xB0),
            (1022, 0xB0),
            (1050, 0xB0),
            (1372, 0xB0),
            (1400, 0xA0),
            (1400, 0xB0),
        ]
    );
}

#[test]
fn a_song_that_starts_with_a_rest_waits_for_it_again_on_each_loop() {
    let song = compiled("tempo: 120\nvoice: lead flute\nr:4 a4\n");
    assert_eq!(song.header.loop_ticks, 700);
    let key_ons: Vec<u32> = played(&song, 2200)
        .into_iter()
        .filter(|&(_, register, value)| register == 0xB0 && value & 0x20 != 0)
        .map(|(step, ..)| step)
        .collect();
    assert_eq!(key_ons, [350, 1050, 1750]);
}

#[test]
fn voices_repeats_lengths_and_loudness() {
    let song = compiled(
        "# a comment\nname: Test  # and one after\ntempo: 60\nmeter: 3/4\n\
         voice: tune piano\n[ c#4:8 db4 ]3 |\n[ [ bb3:4 ]3 | ]2\n\
         voice: low bass 9\ne2:2. | g2:4. a2:8 b2:4 | c3:2. |\n",
    );
    assert_eq!(song.name, "Test");
    // 60 quarters a minute: 3 bars of 3/4 are 9 s.
    assert_eq!(song.header.loop_ticks, 9 * MUSIC_TICKS_PER_SECOND);
    let bytes = song.to_bytes();
    // Its 17 notes, once through.
    let notes = opening_notes(&Song::open(bytes.as_slice()).unwrap(), 17);
    let tune: Vec<_> = notes.iter().filter(|note| note.channel == 0).collect();
    assert_eq!(tune.len(), 12);
    // C#4 and Db4 are one note; each eighth is 350 ticks at 60 quarters a minute.
    assert!(
        tune[..6]
            .iter()
            .all(|note| note.millihertz == tune[0].millihertz)
    );
    assert_eq!(
        tune.iter().map(|note| note.tick).collect::<Vec<_>>(),
        [
            0, 350, 700, 1050, 1400, 1750, 2100, 2800, 3500, 4200, 4900, 5600
        ]
    );
    let low: Vec<u32> = notes
        .iter()
        .filter(|note| note.channel == 1)
        .map(|note| note.tick)
        .collect();
    assert_eq!(low, [0, 2100, 3150, 3500, 4200]);
    // The bass 9 steps quieter: its carrier's attenuation (register 0x44 of channel 1)
    // raised by 9, its modulator's as the patch has it.
    let bass = music::instrument("bass").unwrap();
    let level = |register: u8| {
        song.events[..usize::from(song.header.loop_from)]
            .iter()
            .find(|event| event.register == register)
            .unwrap()
            .value
    };
    assert_eq!(level(0x44), bass.carrier[1] + 9);
    assert_eq!(level(0x41), bass.modulator[1]);
}

/// The title song's first ten notes, as its score writes them: the lead alone, channel 0.
const TITLE_OPENING: [(u32, &str); 10] = [
    (0, "a4"),
    (350, "c5"),
    (525, "e5"),
    (700, "a5"),
    (1225, "e5"),
    (1400, "f5"),
    (1750, "e5"),
    (1925, "d5"),
    (2100, "c5"),
    (2450, "a4"),
];

#[test]
fn the_title_song_opens_with_the_lead_alone_at_its_pitches() {
    let bytes = packer::default_pack_bytes().unwrap();
    let pack = Pack::open(bytes.as_slice()).unwrap();
    let title = pack.song(TITLE_SONG).unwrap();
    let notes = opening_notes(&title, 11);
    for (note, &(tick, name)) in notes.iter().zip(&TITLE_OPENING) {
        assert_eq!((note.tick, note.channel), (tick, 0), "{name}: {note:?}");
        let heard = f64::from(note.millihertz) / 1000.0;
        let cents = 1200.0 * (heard / hz(name)).log2();
        assert!(cents.abs() < 2.0, "{name}: {heard} Hz, {cents} cents");
    }
    // Nothing else sounds in the first two bars (4 s at 120): the next note is the 11th,
    // in bar 3, where the other voices come in.
    assert_eq!(
        notes[10],
        SoundedNote {
            tick: 2800,
            channel: 0,
            millihertz: notes[10].millihertz
        }
    );
    assert!((hz("g4") * 1000.0 - f64::from(notes[10].millihertz)).abs() < 500.0);
}

#[test]
fn the_default_pack_holds_the_title_song_and_one_for_each_level() {
    let spec = packer::default_spec().unwrap();
    let bytes = packer::build_pack(&spec).unwrap();
    let pack = Pack::open(bytes.as_slice()).unwrap();
    assert_eq!(spec.music.len(), 1 + spec.levels.len());
    assert_eq!(pack.song_count(), 4);
    for level in 1..=3 {
        assert_eq!(level_song(level, pack.song_count()), Some(u16::from(level)));
    }
    let mut total = 0;
    for (index, path) in (0..).zip(&spec.music) {
        let written = music::compile_file(path).unwrap();
        let song = pack.song(index).unwrap();
        // The writer's bytes and the reader's events are the same song.
        assert_eq!(song.header(), written.header, "{}", path.display());
        for (event_index, event) in (0..).zip(&written.events) {
            assert_eq!(song.event(event_index), *event);
        }
        let bytes = written.to_bytes();
        total += bytes.len();
        let seconds = written.loop_seconds();
        assert!(
            (20.0..=40.0).contains(&seconds),
            "{}: {seconds} s",
            path.display()
        );
        // A song is music: several voices, and notes of many pitches.
        let notes = opening_notes(&song, 400);
        let channels: std::collections::BTreeSet<u8> =
            notes.iter().map(|note| note.channel).collect();
        let pitches: std::collections::BTreeSet<u32> =
            notes.iter().map(|note| note.millihertz).collect();
        assert!(channels.len() >= 4, "{}: {channels:?}", path.display());
        assert!(pitches.len() >= 12, "{}: {pitches:?}", path.display());
    }
    let section = pack.section(magic_rays::pack::TAG_MUSIC).unwrap();
    assert_eq!(section.len as usize, 4 + 4 * 4 + total);
    // The music's budget: the pack lives in conventional memory, and the four songs take
    // 14,516 bytes of it (the section, its table entry and its alignment).
    let mut without = spec.clone();
    without.music.clear();
    let added = bytes.len() - packer::build_pack(&without).unwrap().len();
    assert!(
        added < 16 * 1024,
        "the music adds {added} bytes to the pack"
    );
}

/// What the compiler says of `text`, which it must refuse.
fn refused(text: &str) -> String {
    match compile(text, "bad.song") {
        Ok(song) => panic!("compiled: {song:?}"),
        Err(problems) => problems,
    }
}

#[test]
fn bad_scores_are_refused_with_their_lines() {
    let cases = [
        (
            "voice: a flute\na4\n",
            "bad.song:1: the song has no `tempo:`",
        ),
        ("tempo: 120\n", "bad.song:1: the song has no `voice:`"),
        (
            "tempo: 500\nvoice: a flute\na4\n",
            "bad.song:1: `500`: the tempo",
        ),
        (
            "tempo: 120\na4\n",
            "bad.song:2: notes before the first `voice:`",
        ),
        (
            "tempo: 120\nvoice: a kazoo\na4\n",
            "bad.song:2: `kazoo` is not an instrument",
        ),
        (
            "tempo: 120\nvoice: a flute 64\na4\n",
            "bad.song:2: `64`: how much quieter",
        ),
        (
            "tempo: 120\nvoice: a flute\nh4\n",
            "bad.song:3: `h4` is not a note",
        ),
        (
            "tempo: 120\nvoice: a flute\na9\n",
            "bad.song:3: `a9`: the octave",
        ),
        (
            "tempo: 120\nvoice: a flute\nb8\n",
            "bad.song:3: `b8` is higher than the OPL2",
        ),
        (
            "tempo: 120\nvoice: a flute\na4:3\n",
            "bad.song:3: `a4:3`: a length is",
        ),
        (
            "tempo: 120\nvoice: a flute\n[ a4\n",
            "bad.song:3: a `[` whose repeat",
        ),
        (
            "tempo: 120\nvoice: a flute\na4 ]2\n",
            "bad.song:3: a repeat's end without",
        ),
        (
            "tempo: 120\nvoice: a flute\n[ a4 ]1\n",
            "bad.song:3: `]1`: a repeat's end",
        ),
        (
            "tempo: 120\nvoice: a flute\nr:1\n",
            "bad.song: the song has only rests",
        ),
        (
            "tempo: 120\nvoice: a flute\n",
            "bad.song:2: the song has no notes",
        ),
        (
            "tempo: 120\nmeter: 4/4\nvoice: a flute\na4:2 | a4:1 |\n",
            "bad.song:4: voice `a`: this bar lasts 2 quarter notes, not 4",
        ),
        (
            "tempo: 120\nvoice: a flute\na4:1\nvoice: b bass\na2:2\n",
            "bad.song:4: voice `b` lasts 2 quarter notes, but `a` lasts 4",
        ),
        (
            "tempo: 120\nvoice: a flute\na4\nvoice: a bass\na2\n",
            "bad.song:4: a second voice named `a`",
        ),
    ];
    for (text, expected) in cases {
        let problems = refused(text);
        assert!(
            problems.lines().any(|line| line.starts_with(expected)),
            "{text:?}: {problems:?}, not {expected:?}"
        );
    }
    // Nine voices: one more than the OPL2 has channels beside the effects'.
    let mut nine = String::from("tempo: 120\n");
    for voice in 0..9 {
        nine.push_str(&format!("voice: v{voice} organ\na4\n"));
    }
    assert!(refused(&nine).starts_with("bad.song:18: a song has at most 8 voices"));
    let eight = nine.lines().take(17).collect::<Vec<_>>().join("\n");
    compiled(&eight);
    // A wrong tempo is one problem, not a missing one too.
    let problems = refused("tempo: fast\nvoice: a flute\na4\n");
    assert_eq!(problems.lines().count(), 1, "{problems}");
    // A voice whose line is wrong still owns its notes: their problems, not a cascade.
    let problems = refused("tempo: 120\nvoice: a kazoo\nh4\n");
    assert_eq!(problems.lines().count(), 2, "{problems}");
    assert!(
        problems
            .lines()
            .nth(1)
            .unwrap()
            .starts_with("bad.song:3: `h4` is not a note")
    );
    // Every problem at once, in line order.
    let problems = refused("tempo: 120\nvoice: a flute\nc4 h4 a4:3\nq2\n");
    assert_eq!(problems.lines().count(), 3, "{problems}");
    assert!(problems.lines().nth(2).unwrap().starts_with("bad.song:4:"));
}
