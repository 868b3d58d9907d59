//! What a timedemo measured, as plain values: the main image's instrument gathers them, and
//! the cold segment formats them into the report (see [`super::segments`]), so the main
//! segment keeps none of that code.

use magic_rays::screen::FrameStage;

/// Frames in a timedemo's slowest stretch: a second at 70 fps.
pub const WORST_FRAMES: u32 = 70;

/// What a timedemo measured.
#[derive(Clone, Copy, Debug, Default)]
#[repr(C)]
pub struct TimedemoFigures {
    /// Frames shown.
    pub frames: u32,
    /// The most PIT counts any [`WORST_FRAMES`] frames in a row took.
    pub worst: u32,
    /// Each stage's PIT counts, in [`FrameStage::ALL`] order.
    pub counts: [u32; FrameStage::COUNT],
}
