//! The camera: where the eye is, which way it looks, and the plane the screen lies in.
//!
//! A camera is a position in tile units and a fine angle (see [`crate::trig`]). From the angle
//! come the direction vector (length 1) and the camera plane: the direction turned a quarter
//! turn to the viewer's right, [`PLANE_LENGTH`] (0.66) long: the bench's "66-degree" field
//! of view (exactly 2 x atan(0.66) = 66.8 degrees). A ray for screen column x goes along `dir + plane * c` with
//! `c` running from -1 at the left edge to +1 at the right edge.

use crate::fixed::Fixed;
use crate::trig;

/// Length of the camera plane for a direction of length 1: 0.66, the bench's definition of
/// its 66-degree field of view (tan 33 degrees is 0.649; 2 x atan 0.66 is 66.8 degrees).
pub const PLANE_LENGTH: Fixed = Fixed::from_ratio(66, 100);

/// A two-dimensional vector in tile units.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Vector {
    /// East component.
    pub x: Fixed,
    /// South component.
    pub y: Fixed,
}

/// The eye: a position and a facing.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Camera {
    /// East position in tiles.
    pub x: Fixed,
    /// South position in tiles.
    pub y: Fixed,
    /// Facing in fine angle steps: 0 east, [`trig::QUARTER_TURN`] south.
    pub angle: u16,
}

impl Camera {
    /// A camera at (x, y) tiles, facing `angle` fine steps.
    pub const fn new(x: Fixed, y: Fixed, angle: u16) -> Self {
        Self { x, y, angle }
    }

    /// The position as a vector.
    pub const fn position(&self) -> Vector {
        Vector {
            x: self.x,
            y: self.y,
        }
    }

    /// The unit vector the camera looks along.
    pub fn dir(&self) -> Vector {
        Vector {
            x: trig::cos(self.angle),
            y: trig::sin(self.angle),
        }
    }

    /// The camera plane: the direction turned a quarter turn to the right (from east to
    /// south, since y grows southward), [`PLANE_LENGTH`] long.
    pub fn plane(&self) -> Vector {
        let dir = self.dir();
        Vector {
            x: (-dir.y).mul(PLANE_LENGTH),
            y: dir.x.mul(PLANE_LENGTH),
        }
    }

    /// The camera turned by `steps` fine angle steps (positive turns right, toward south
    /// when facing east); wraps around a full turn.
    pub const fn turned(self, steps: i16) -> Self {
        let angle = (self.angle as i32 + steps as i32).rem_euclid(trig::ANGLES as i32);
        Self {
            angle: angle as u16,
            ..self
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn facing_east_the_plane_points_south() {
        let camera = Camera::new(Fixed::from_int(2), Fixed::from_int(3), 0);
        assert_eq!(
            camera.dir(),
            Vector {
                x: Fixed::ONE,
                y: Fixed::ZERO
            }
        );
        assert_eq!(
            camera.plane(),
            Vector {
                x: Fixed::ZERO,
                y: PLANE_LENGTH
            }
        );
    }

    #[test]
    fn turning_wraps_around() {
        let camera = Camera::new(Fixed::ZERO, Fixed::ZERO, 10);
        assert_eq!(camera.turned(-20).angle, trig::ANGLES - 10);
        assert_eq!(camera.turned(4096).angle, 10);
        assert_eq!(camera.turned(-10).turned(1024).dir().y, Fixed::ONE);
    }
}
