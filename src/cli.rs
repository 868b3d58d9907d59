//! The command line: switches from the DOS command tail (the PSP's bytes at 0x81).
//!
//! Parsed here, not in the platform code, so that every switch and every error is tested on
//! the host. Switches start with `/` or `-` and are case-insensitive, as DOS users expect.

use crate::things::Difficulty;

/// What the program was asked to do.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Command {
    /// No command switch: play the game.
    Play,
    /// `/selftest`: run the checks, write `SELFTEST.TXT`, exit.
    SelfTest,
    /// `/probe`: write `PROBE.TXT` (video mode, interrupt vectors) for the tests, exit.
    Probe,
    /// `/bench`: render the benchmark path once, timed, write `BENCH.TXT`, exit.
    Bench,
    /// `/shot`: start the level, save its first frame as `SHOT0001.BMP` (or the next free
    /// number), exit.
    Shot,
    /// `/panic`: a test-only switch that panics on purpose, to test the panic path.
    Panic,
    /// `/?` or `/help`: print the usage and exit.
    Help,
}

/// Everything the command line asked for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Options<'a> {
    /// What to do.
    pub command: Command,
    /// `/record FILE`: while playing, record the input of every tic to FILE (and the final
    /// state to `STATE.TXT`).
    pub record: Option<&'a [u8]>,
    /// `/play FILE`: play the demo in FILE, one tic a frame, write `PLAY.TXT`, exit.
    pub play: Option<&'a [u8]>,
    /// `/timedemo FILE`: play the demo in FILE one tic a frame as fast as the machine
    /// allows, timed, write `TIMEDEMO.TXT`, exit.
    pub timedemo: Option<&'a [u8]>,
    /// `/level N`: skip the title and start at level N (1-based).
    pub level: Option<u8>,
    /// `/nosound`: play no effects, on any device.
    pub sound: bool,
    /// `/nomusic`: play no AdLib music, even with an AdLib there.
    pub music: bool,
    /// `/nosb`: play no effects on the Sound Blaster, even with one there.
    pub blaster: bool,
    /// `/noadlib`: play no effects on the AdLib (its music is `/nomusic`'s).
    pub adlib_effects: bool,
    /// `/difficulty NAME` (`easy`, `medium`, `hard`, `hardest`): how hard the games started
    /// are (a demo plays at its own).
    pub difficulty: Option<Difficulty>,
}

/// Why a command tail was refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CliError<'a> {
    /// A switch that the program does not know, as typed.
    UnknownSwitch(&'a [u8]),
    /// A word that is not a switch at all.
    UnexpectedArgument(&'a [u8]),
    /// A switch that needs a value came last.
    MissingValue(&'a [u8]),
    /// A value that is not what its switch needs (a file name too long for DOS, a bad number).
    BadValue(&'a [u8]),
    /// Two switches that each choose what the program does (a mode, or one of `/record`,
    /// `/play`, `/timedemo`).
    TwoCommands,
}

/// The text printed by `/?` and after a bad switch. DOS line ends.
pub const USAGE: &str = concat!(
    "Magic Rays - a ray-casting game for DOS\r\n",
    "usage: MAGICRAY [switches]\r\n",
    "  (none)        play, from the title screen\r\n",
    "  /level N      start at level N\r\n",
    "  /difficulty D easy, medium (the default), hard or hardest\r\n",
    "  /record FILE  record the input of every tic to FILE\r\n",
    "  /play FILE    play the demo in FILE, write PLAY.TXT\r\n",
    "  /timedemo FILE  play the demo in FILE timed, write TIMEDEMO.TXT\r\n",
    "  /nosound      no sound effects\r\n",
    "  /nomusic      no AdLib music\r\n",
    "  /nosb         no Sound Blaster effects\r\n",
    "  /noadlib      no AdLib effects\r\n",
    "  /shot         save the first frame as SHOTnnnn.BMP\r\n",
    "  /selftest     run the self-test, write SELFTEST.TXT\r\n",
    "  /probe        write PROBE.TXT (video mode, vectors)\r\n",
    "  /bench        time the benchmark path, write BENCH.TXT\r\n",
    "  /?            this text\r\n",
);

/// The longest file name a switch takes: DOS's 8.3 names, with a drive and a short path.
pub const MAX_FILE_NAME: usize = 63;

/// Parses a DOS command tail (without its length byte or the closing carriage return).
pub fn parse(tail: &[u8]) -> Result<Options<'_>, CliError<'_>> {
    let mut options = Options {
        command: Command::Play,
        record: None,
        play: None,
        timedemo: None,
        level: None,
        sound: true,
        music: true,
        blaster: true,
        adlib_effects: true,
        difficulty: None,
    };
    let mut words = tail
        .split(|&b| b == b' ' || b == b'\t' || b == b'\r')
        .filter(|w| !w.is_empty());
    while let Some(word) = words.next() {
        let Some((&lead, name)) = word.split_first() else {
            continue;
        };
        if lead != b'/' && lead != b'-' {
            return Err(CliError::UnexpectedArgument(word));
        }
        let is = |switch: &[u8]| switch.eq_ignore_ascii_case(name);
        if is(b"record") || is(b"play") || is(b"timedemo") {
            let file = words.next().ok_or(CliError::MissingValue(word))?;
            if file.len() > MAX_FILE_NAME {
                return Err(CliError::BadValue(file));
            }
            let slot = if is(b"record") {
                &mut options.record
            } else if is(b"play") {
                &mut options.play
            } else {
                &mut options.timedemo
            };
            *slot = Some(file);
        } else if is(b"level") {
            let value = words.next().ok_or(CliError::MissingValue(word))?;
            options.level = Some(parse_level(value).ok_or(CliError::BadValue(value))?);
        } else if is(b"difficulty") {
            let value = words.next().ok_or(CliError::MissingValue(word))?;
            let names: [&[u8]; 4] = [b"easy", b"medium", b"hard", b"hardest"];
            let code = names
                .iter()
                .position(|name| name.eq_ignore_ascii_case(value));
            let difficulty = code.and_then(|code| Difficulty::from_code(code as u8));
            options.difficulty = Some(difficulty.ok_or(CliError::BadValue(value))?);
        } else if is(b"nosound") {
            options.sound = false;
        } else if is(b"nomusic") {
            options.music = false;
        } else if is(b"nosb") {
            options.blaster = false;
        } else if is(b"noadlib") {
            options.adlib_effects = false;
        } else {
            let command = command_switch(name).ok_or(CliError::UnknownSwitch(word))?;
            if options.command != Command::Play {
                return Err(CliError::TwoCommands);
            }
            options.command = command;
        }
    }
    // `/record`, `/play`, `/timedemo` and the mode switches each choose what the run does.
    let choices = [
        options.record.is_some(),
        options.play.is_some(),
        options.timedemo.is_some(),
        options.command != Command::Play,
    ];
    if choices.iter().filter(|&&chosen| chosen).count() > 1 {
        return Err(CliError::TwoCommands);
    }
    Ok(options)
}

fn parse_level(digits: &[u8]) -> Option<u8> {
    if digits.is_empty() || digits.len() > 3 || !digits.iter().all(u8::is_ascii_digit) {
        return None;
    }
    let value = digits
        .iter()
        .fold(0u16, |n, &d| n * 10 + u16::from(d - b'0'));
    u8::try_from(value).ok().filter(|&level| level >= 1)
}

fn command_switch(name: &[u8]) -> Option<Command> {
    const SWITCHES: [(&[u8], Command); 7] = [
        (b"selftest", Command::SelfTest),
        (b"probe", Command::Probe),
        (b"bench", Command::Bench),
        (b"shot", Command::Shot),
        (b"panic", Command::Panic),
        (b"?", Command::Help),
        (b"help", Command::Help),
    ];
    SWITCHES
        .iter()
        .find(|(switch, _)| switch.eq_ignore_ascii_case(name))
        .map(|&(_, command)| command)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn command(tail: &[u8]) -> Result<Command, CliError<'_>> {
        parse(tail).map(|options| options.command)
    }

    #[test]
    fn no_switch_plays_from_the_title() {
        let options = parse(b"").unwrap();
        assert_eq!(options.command, Command::Play);
        assert_eq!(options.level, None);
        assert_eq!(options.record, None);
        assert_eq!(options.play, None);
        assert!(options.sound);
        assert!(options.music);
        assert_eq!(command(b"   "), Ok(Command::Play));
    }

    #[test]
    fn switches_are_case_insensitive_with_either_lead() {
        assert_eq!(command(b" /SELFTEST"), Ok(Command::SelfTest));
        assert_eq!(command(b"-selftest"), Ok(Command::SelfTest));
        assert_eq!(command(b"/Probe"), Ok(Command::Probe));
        assert_eq!(command(b"/BENCH"), Ok(Command::Bench));
        assert_eq!(command(b"/?"), Ok(Command::Help));
    }

    #[test]
    fn switches_with_values() {
        let options = parse(b"/record DEMO.BIN /LEVEL 2 /nosound").unwrap();
        assert_eq!(options.record, Some(&b"DEMO.BIN"[..]));
        assert_eq!(options.level, Some(2));
        assert!(!options.sound);
        assert!(options.music);
        assert_eq!(options.command, Command::Play);
        let options = parse(b"/NOMUSIC /timedemo T.DEM").unwrap();
        assert!(!options.music);
        assert!(options.sound);
        assert!(options.blaster && options.adlib_effects);
        let options = parse(b"/NoSB /play A.DEM").unwrap();
        assert!(!options.blaster);
        assert!(options.adlib_effects && options.sound && options.music);
        let options = parse(b"-noadlib").unwrap();
        assert!(!options.adlib_effects);
        assert!(options.blaster && options.sound && options.music);
        let options = parse(b"/play A:\\DEMO1.DEM").unwrap();
        assert_eq!(options.play, Some(&b"A:\\DEMO1.DEM"[..]));
        assert_eq!(command(b"/shot"), Ok(Command::Shot));
        assert_eq!(parse(b"/play"), Err(CliError::MissingValue(b"/play")));
        assert_eq!(parse(b"/record"), Err(CliError::MissingValue(b"/record")));
        assert_eq!(parse(b"/level 0"), Err(CliError::BadValue(b"0")));
        assert_eq!(parse(b"/level x1"), Err(CliError::BadValue(b"x1")));
        assert_eq!(parse(b"/level 300"), Err(CliError::BadValue(b"300")));
        let options = parse(b"/difficulty HARDEST /level 1").unwrap();
        assert_eq!(options.difficulty, Some(Difficulty::Hardest));
        assert_eq!(parse(b"/difficulty").ok(), None);
        assert_eq!(parse(b"/difficulty x"), Err(CliError::BadValue(b"x")));
        assert_eq!(parse(b"").unwrap().difficulty, None);
        let long = [b'A'; 64];
        let mut tail = b"/record ".to_vec();
        tail.extend_from_slice(&long);
        assert!(matches!(parse(&tail), Err(CliError::BadValue(_))));
    }

    #[test]
    fn unknown_switches_and_words_are_refused() {
        assert_eq!(command(b"/fly"), Err(CliError::UnknownSwitch(b"/fly")));
        assert_eq!(
            command(b"hello"),
            Err(CliError::UnexpectedArgument(b"hello"))
        );
        assert_eq!(command(b"/selftest /probe"), Err(CliError::TwoCommands));
        assert_eq!(command(b"/bench /selftest"), Err(CliError::TwoCommands));
    }

    #[test]
    fn a_timedemo_takes_its_file() {
        let options = parse(b"/TIMEDEMO TITLE.DEM /nosound").unwrap();
        assert_eq!(options.timedemo, Some(&b"TITLE.DEM"[..]));
        assert_eq!(options.play, None);
        assert_eq!(options.command, Command::Play);
        assert_eq!(
            parse(b"/timedemo"),
            Err(CliError::MissingValue(b"/timedemo"))
        );
    }

    #[test]
    fn switches_that_each_choose_the_run_are_refused_together() {
        for tail in [
            &b"/play A.DEM /record B.DEM"[..],
            b"/record B.DEM /play A.DEM",
            b"/timedemo A.DEM /play A.DEM",
            b"/record B.DEM /shot",
            b"/selftest /timedemo A.DEM",
            b"/play A.DEM /bench",
        ] {
            assert_eq!(command(tail), Err(CliError::TwoCommands), "{tail:?}");
        }
        // A level, or the speaker off, goes with any of them.
        assert!(parse(b"/record B.DEM /level 2 /nosound").is_ok());
        assert!(parse(b"/shot /level 3").is_ok());
    }
}
