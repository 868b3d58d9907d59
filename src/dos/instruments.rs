//! The play loop's instruments as one type (see [`super::play::Instruments`]): `/play`,
//! `/record` and `/shot`, so that the main image holds one copy of the loop.

use magic_rays::cli::Options;
use magic_rays::controls::Controls;
use magic_rays::demo::Demo;
use magic_rays::session::{Outcome, Session};

use super::demo_bytes::DemoBytes;
use super::play::Instruments;
use super::record::{FirstShot, Recorder};
use super::replay::Replay;
use super::run::Run;

/// An instrument of the play loop.
#[expect(
    clippy::large_enum_variant,
    reason = "no heap; one value for the whole run"
)]
pub enum Instrument {
    /// `/play FILE`.
    Replay(Replay),
    /// `/record FILE`.
    Record(Recorder),
    /// `/shot`.
    Shot(FirstShot),
}

/// Calls `$method` of whichever instrument `$self` is.
macro_rules! each_instrument {
    ($self:expr, $instrument:ident => $call:expr) => {
        match $self {
            Instrument::Replay($instrument) => $call,
            Instrument::Record($instrument) => $call,
            Instrument::Shot($instrument) => $call,
        }
    };
}

impl Instruments for Instrument {
    fn replay(&self) -> Option<&Demo<DemoBytes>> {
        each_instrument!(self, instrument => instrument.replay())
    }
    fn start_level(&self, options: &Options<'_>) -> Option<u8> {
        each_instrument!(self, instrument => instrument.start_level(options))
    }
    fn tics(&self, elapsed: u32) -> u32 {
        each_instrument!(self, instrument => instrument.tics(elapsed))
    }
    fn starting(&mut self, run: &mut Run<'_>) {
        each_instrument!(self, instrument => instrument.starting(run))
    }
    fn played(&mut self, session: &Session, controls: &Controls, tics: u32) -> bool {
        each_instrument!(self, instrument => instrument.played(session, controls, tics))
    }
    fn shown(&mut self, run: &mut Run<'_>, outcome: &Outcome) -> bool {
        each_instrument!(self, instrument => instrument.shown(run, outcome))
    }
    fn ended(&mut self, run: &mut Run<'_>) {
        each_instrument!(self, instrument => instrument.ended(run))
    }
    fn finish(self, session: &Session) {
        each_instrument!(self, instrument => instrument.finish(session))
    }
}
