//! The high scores on the host: where a new score goes (above the scores it beats, below
//! the ones it equals), the lowest falling off, the file's round trip and every refusal
//! (another file, another version, a cut file, each flipped byte, forged contents), and the
//! screen: each row's name, level and points where they belong, the new score's row in the
//! message colour with the cursor, kept as a golden frame.
//!
//! Re-bless after a deliberate change: `MAGIC_RAYS_BLESS=1 cargo test --test core_scores --
//! --nocapture`, look at `tests/golden/scores_*.png`, paste the printed hash below.

mod golden_check;

use magic_rays::hash::fnv1a;
use magic_rays::hud::{self, HudArt};
use magic_rays::mock_vga::MockVga;
use magic_rays::pack::Pack;
use magic_rays::save::SlotName;
use magic_rays::scores::{
    self, CURSOR, FILE_LEN, FIRST_ROW_Y, ROW_HEIGHT, SCORE_COUNT, Score, Scores, ScoresError,
};
use magic_rays_tools::{packer, preview};

/// FNV-1a of each golden frame's 64000 pixels.
const GOLDEN: &[(&str, u32)] = &[("scores_typing", 0xbf9934e4)];

fn score(name: &str, points: u32, level: u8) -> Score {
    Score {
        name: SlotName::new(name.as_bytes()).unwrap(),
        points,
        level,
    }
}

fn points(scores: &Scores) -> Vec<u32> {
    scores.scores().iter().map(|score| score.points).collect()
}

#[test]
fn the_first_table_is_in_order() {
    let table = Scores::DEFAULT;
    let points = points(&table);
    assert_eq!(points.len(), SCORE_COUNT);
    assert!(
        points.windows(2).all(|pair| pair[0] > pair[1]),
        "{points:?}"
    );
    assert_eq!(Scores::default(), table);
}

#[test]
fn a_new_score_goes_below_the_ones_it_does_not_beat() {
    let mut table = Scores::DEFAULT;
    let lowest = *table.scores().last().unwrap();
    assert_eq!(
        table.rank(lowest.points),
        None,
        "equal to the lowest is not enough"
    );
    assert_eq!(table.insert(score("tied", lowest.points, 1)), None);
    assert_eq!(table, Scores::DEFAULT, "a score too low changes nothing");

    let top = table.scores()[0];
    assert_eq!(table.insert(score("first", top.points + 1, 3)), Some(0));
    assert_eq!(table.scores()[0], score("first", top.points + 1, 3));
    assert_eq!(table.scores()[1], top, "the old best one place down");
    assert!(!table.scores().contains(&lowest), "the old lowest fell off");

    // A tie with the third goes fourth, the third staying above it.
    let third = table.scores()[2];
    assert_eq!(table.insert(score("tie", third.points, 2)), Some(3));
    assert_eq!(table.scores()[2], third);
    assert_eq!(table.scores()[3].name.as_bytes(), b"tie");
    let points = points(&table);
    assert!(
        points.windows(2).all(|pair| pair[0] >= pair[1]),
        "{points:?}"
    );

    // One just above the lowest takes the last place.
    let last = table.scores()[SCORE_COUNT - 1].points;
    assert_eq!(
        table.insert(score("last", last + 1, 1)),
        Some(SCORE_COUNT - 1)
    );
}

#[test]
fn the_name_being_typed_goes_on_its_score() {
    let mut table = Scores::DEFAULT;
    let rank = table.insert(score("", 1_000_000, 3)).unwrap();
    table.set_name(rank, SlotName::new(b"Ray").unwrap());
    assert_eq!(table.scores()[rank].name.as_bytes(), b"Ray");
    let before = table;
    table.set_name(SCORE_COUNT, SlotName::new(b"nobody").unwrap());
    assert_eq!(table, before, "past the table, nothing");
}

/// A table unlike the first one: every name and number of its own.
fn played() -> Scores {
    let mut table = Scores::DEFAULT;
    for (index, points) in [999_999u32, 123_456, 40_000, 2_001].into_iter().enumerate() {
        let name = format!("player {index} ~!@ the longest na");
        table.insert(score(&name[..23.min(name.len())], points, index as u8 + 1));
    }
    table
}

#[test]
fn the_file_round_trips() {
    for table in [Scores::DEFAULT, played()] {
        let bytes = table.to_bytes();
        assert_eq!(bytes.len(), FILE_LEN);
        assert_eq!(&bytes[..4], b"MRHI");
        assert_eq!(Scores::from_bytes(&bytes), Ok(table));
    }
    assert_ne!(played().to_bytes(), Scores::DEFAULT.to_bytes());
}

#[test]
fn a_file_not_ours_cut_or_damaged_is_refused() {
    let bytes = played().to_bytes();
    assert_eq!(Scores::from_bytes(b""), Err(ScoresError::NotScores));
    assert_eq!(Scores::from_bytes(b"MRSG\x01"), Err(ScoresError::NotScores));
    let mut version = bytes;
    version[4] = 2;
    assert_eq!(Scores::from_bytes(&version), Err(ScoresError::OtherVersion));
    for len in [4, 5, 100, FILE_LEN - 1] {
        assert_eq!(
            Scores::from_bytes(&bytes[..len]),
            Err(ScoresError::WrongLength),
            "cut to {len}"
        );
    }
    let mut longer = bytes.to_vec();
    longer.push(0);
    assert_eq!(Scores::from_bytes(&longer), Err(ScoresError::WrongLength));
    for index in 5..FILE_LEN {
        let mut flipped = bytes;
        flipped[index] ^= 0x10;
        assert_eq!(
            Scores::from_bytes(&flipped),
            Err(ScoresError::Damaged),
            "byte {index} flipped"
        );
    }
}

/// `bytes` with its checksum made right again.
fn sealed(mut bytes: [u8; FILE_LEN]) -> [u8; FILE_LEN] {
    let checksum = fnv1a(&bytes[..FILE_LEN - 4]);
    bytes[FILE_LEN - 4..].copy_from_slice(&checksum.to_le_bytes());
    bytes
}

#[test]
fn forged_contents_with_a_good_checksum_are_refused() {
    let bytes = Scores::DEFAULT.to_bytes();
    let record = |rank: usize| 5 + rank * scores::SCORE_LEN;
    // Scores out of order: the second's points above the first's.
    let mut unordered = bytes;
    unordered[record(1) + 24..record(1) + 28].copy_from_slice(&u32::MAX.to_le_bytes());
    // A name longer than a name can be.
    let mut long_name = bytes;
    long_name[record(0)] = 24;
    // A byte past the name's length.
    let mut tail = bytes;
    tail[record(1) + 1 + 22] = b'x';
    // A character that is not printable.
    let mut unprintable = bytes;
    unprintable[record(2) + 1] = 7;
    for (what, forged) in [
        ("unordered", unordered),
        ("long name", long_name),
        ("tail", tail),
        ("unprintable", unprintable),
    ] {
        assert_eq!(
            Scores::from_bytes(&sealed(forged)),
            Err(ScoresError::Damaged),
            "{what}"
        );
    }
    assert_eq!(Scores::from_bytes(&sealed(bytes)), Ok(Scores::DEFAULT));
}

fn art_and_palette() -> (HudArt, [[u8; 3]; 256]) {
    let bytes = packer::default_pack_bytes().expect("the default pack builds");
    let pack = Pack::open(bytes.as_slice()).unwrap();
    let mut art = HudArt::new();
    pack.load_hud(&mut art).unwrap();
    (art, preview::pack_palette(&pack).unwrap())
}

/// Pixels of `colour` in rows `y0..y1`, as (x, y).
fn inked(vga: &MockVga, y0: u16, y1: u16, colour: u8) -> Vec<(u16, u16)> {
    (y0..y1)
        .flat_map(|y| (0..320).map(move |x| (x, y)))
        .filter(|&(x, y)| vga.pixel(x, y) == colour)
        .collect()
}

#[test]
fn the_screen_shows_each_score_on_its_row() {
    let (art, palette) = art_and_palette();
    let colours = art.colours;
    let mut table = played();
    let rank = table.insert(score("", 500_000, 2)).unwrap();
    table.set_name(rank, SlotName::new(b"New").unwrap());
    let mut vga = Box::new(MockVga::new());
    vga.palette = palette;
    scores::draw(&mut *vga, &art, &table, Some(rank));
    for (row, entry) in table.scores().iter().enumerate() {
        let y = FIRST_ROW_Y + row as u16 * ROW_HEIGHT;
        let colour = if row == rank {
            colours.message
        } else {
            colours.text
        };
        // The row's pixels of its colour are exactly its name, level and points (and the
        // cursor on the new score's row) drawn alone.
        let mut alone = Box::new(MockVga::new());
        alone.fill(colours.panel);
        let end = hud::draw_text(
            &mut *alone,
            &art,
            24,
            i32::from(y),
            entry.name.as_bytes(),
            colour,
            1,
        );
        if row == rank {
            hud::draw_text(&mut *alone, &art, end, i32::from(y), &[CURSOR], colour, 1);
        }
        let level = entry.level.to_string();
        let level_x = 238 - i32::from(hud::text_width(level.as_bytes(), 1));
        hud::draw_text(
            &mut *alone,
            &art,
            level_x,
            i32::from(y),
            level.as_bytes(),
            colour,
            1,
        );
        let points = entry.points.to_string();
        let points_x = 296 - i32::from(hud::text_width(points.as_bytes(), 1));
        hud::draw_text(
            &mut *alone,
            &art,
            points_x,
            i32::from(y),
            points.as_bytes(),
            colour,
            1,
        );
        assert_eq!(
            inked(&vga, y, y + ROW_HEIGHT, colour),
            inked(&alone, y, y + ROW_HEIGHT, colour),
            "row {row}"
        );
        assert!(!inked(&alone, y, y + ROW_HEIGHT, colour).is_empty());
    }
    if let Err(failure) = golden_check::check("scores_typing", &vga, GOLDEN) {
        panic!("{failure}");
    }
}

#[test]
fn a_winners_name_is_typed_as_a_slots_name() {
    use magic_rays::controls::{scancode, typed_character};
    use magic_rays::typing::{NameEntry, Typing};
    let mut table = Scores::DEFAULT;
    let rank = table.insert(score("", 77_777, 2)).unwrap();
    let mut entry = NameEntry::new();
    // R with Shift, a, y, Shift+1, then Backspace and a space and 2.
    let keys = [(0x13, true), (0x1E, false), (0x15, false), (0x02, true)];
    for (index, shifted) in keys {
        let character = typed_character(index, shifted).unwrap();
        assert_eq!(entry.press(index, character), Typing::Editing);
        table.set_name(rank, entry.name());
    }
    assert_eq!(table.scores()[rank].name.as_bytes(), b"Ray!");
    assert_eq!(entry.press(scancode::BACKSPACE, 0), Typing::Editing);
    assert_eq!(entry.press(scancode::SPACE, b' '), Typing::Editing);
    assert_eq!(entry.press(0x03, b'2'), Typing::Editing);
    assert_eq!(
        entry.press(scancode::TAB, 0),
        Typing::Editing,
        "Tab types nothing"
    );
    assert_eq!(entry.name().as_bytes(), b"Ray 2");
    assert_eq!(entry.press(scancode::ENTER, 0), Typing::Done);
    assert_eq!(entry.press(scancode::ESC, 0), Typing::Cancelled);
    assert_eq!(
        entry.name().as_bytes(),
        b"Ray 2",
        "Enter and Esc type nothing"
    );
}
