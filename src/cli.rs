//! The command line: switches from the DOS command tail (the PSP's bytes at 0x81).
//!
//! Parsed here, not in the platform code, so that every switch and every error is tested on
//! the host. Switches start with `/` or `-` and are case-insensitive, as DOS users expect.

/// What the program was asked to do.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Command {
    /// No switch: play the game.
    Play,
    /// `/selftest`: run the checks, write `SELFTEST.TXT`, exit.
    SelfTest,
    /// `/probe`: write `PROBE.TXT` (video mode, interrupt vectors) for the tests, exit.
    Probe,
    /// `/panic`: a test-only switch that panics on purpose, to test the panic path.
    Panic,
    /// `/?` or `/help`: print the usage and exit.
    Help,
}

/// Why a command tail was refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CliError<'a> {
    /// A switch that the program does not know, as typed.
    UnknownSwitch(&'a [u8]),
    /// A word that is not a switch at all.
    UnexpectedArgument(&'a [u8]),
    /// Two switches that each choose what the program does.
    TwoCommands,
}

/// The text printed by `/?` and after a bad switch. DOS line ends.
pub const USAGE: &str = concat!(
    "Magic Rays - a ray-casting game for DOS\r\n",
    "usage: MAGICRAY [switch]\r\n",
    "  (none)     play\r\n",
    "  /selftest  run the self-test, write SELFTEST.TXT\r\n",
    "  /probe     write PROBE.TXT (video mode, vectors)\r\n",
    "  /?         this text\r\n",
);

/// Parses a DOS command tail (without its length byte or the closing carriage return).
pub fn parse(tail: &[u8]) -> Result<Command, CliError<'_>> {
    let mut command = Command::Play;
    for word in tail
        .split(|&b| b == b' ' || b == b'\t')
        .filter(|w| !w.is_empty())
    {
        let Some((&lead, name)) = word.split_first() else {
            continue;
        };
        if lead != b'/' && lead != b'-' {
            return Err(CliError::UnexpectedArgument(word));
        }
        let found = match_switch(name).ok_or(CliError::UnknownSwitch(word))?;
        if command != Command::Play {
            return Err(CliError::TwoCommands);
        }
        command = found;
    }
    Ok(command)
}

fn match_switch(name: &[u8]) -> Option<Command> {
    const SWITCHES: [(&[u8], Command); 5] = [
        (b"selftest", Command::SelfTest),
        (b"probe", Command::Probe),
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

    #[test]
    fn no_switch_plays() {
        assert_eq!(parse(b""), Ok(Command::Play));
        assert_eq!(parse(b"   "), Ok(Command::Play));
    }

    #[test]
    fn switches_are_case_insensitive_with_either_lead() {
        assert_eq!(parse(b" /SELFTEST"), Ok(Command::SelfTest));
        assert_eq!(parse(b"-selftest"), Ok(Command::SelfTest));
        assert_eq!(parse(b"/Probe"), Ok(Command::Probe));
        assert_eq!(parse(b"/?"), Ok(Command::Help));
    }

    #[test]
    fn unknown_switches_and_words_are_refused() {
        assert_eq!(parse(b"/fly"), Err(CliError::UnknownSwitch(b"/fly")));
        assert_eq!(parse(b"hello"), Err(CliError::UnexpectedArgument(b"hello")));
        assert_eq!(parse(b"/selftest /probe"), Err(CliError::TwoCommands));
    }
}
