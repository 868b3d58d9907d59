//! The enemies, the guard and the elite guard: one small 3D figure of lit ellipsoids and
//! tubes in two uniforms ([`GUARD`], [`ELITE`]), drawn from 8 directions in a standing pose
//! and 4 walking frames, then facing the viewer aiming, firing, in pain, dying and dead.
//!
//! ## Rotation convention
//! `guard_r{R}_f{F}.png`: `R` counts 45-degree steps, clockwise as seen from above, from
//! the direction pointing from the guard to the viewer round to the direction the guard
//! faces. So R = 0 faces the viewer (front view), R = 2 faces the viewer's left (the
//! guard's left side is seen, in profile, looking to the left of the image), R = 4 faces
//! away (back view, no face), R = 6 faces the viewer's right; odd R are the diagonals in
//! between (R = 1 front three-quarter looking left, R = 3 back three-quarter looking left,
//! R = 5 back three-quarter looking right, R = 7 front three-quarter looking right).
//! In the game: with `facing` the guard's heading and `to_viewer` the heading from the
//! guard to the player, both measured clockwise from above,
//! `R = round((facing - to_viewer) / 45 degrees) mod 8`.
//!
//! `F` = 0 is standing; 1 to 4 are a walking cycle in order, which the game loops 1, 2, 3,
//! 4: in 1 the left leg swings forward under the body with the knee bent, in 2 it is
//! ahead while the right leg trails with its heel up, 3 and 4 are the same with the legs
//! swapped. The arm without the gun swings against the legs.
//!
//! ## The frames that face the viewer
//! After the 40 walking frames come, in the order of `magic_rays::things` (from
//! `GUARD_AIM_FRAME`): aiming (the gun raised to the shoulder and pointed at the viewer),
//! firing (the same with a muzzle flash), two pain frames (flinching back and to either side,
//! mouth open, a wound on the tunic), three dying frames (buckling and toppling over to the
//! image's right) and the corpse, lying on its side in a pool of blood.
//!
//! ## How it is drawn
//! Every body part is a surface (ellipsoid, tube or tapered column) in the guard's own
//! frame: x to his right, y up from the floor, z forward, in pixels. Points are sampled
//! densely over each surface, turned to the view, and splatted into a depth buffer, so
//! parts hide each other correctly from every side. Each point's colour comes from a paint
//! function in the guard's own frame (so the belt buckle is only in front and the face only
//! on the front of the head), then is lit from the upper left through the palette ramps.

use super::canvas::{Canvas, SIDE, Tone, light, sin_cos};
use crate::palette::{Extra, Ramp, TRANSPARENT};

/// Number of view directions drawn.
pub const ROTATIONS: u8 = 8;
/// Number of frames per direction: standing, then four walking frames.
pub const FRAMES: u8 = 5;
/// The frames facing the viewer, after the walking ones: aim, fire, pain A and B, three dying
/// frames and the corpse (the layout of `magic_rays::things`).
const FACING_FRAMES: u16 = 8;

/// A point or direction in the guard's frame: x to his right, y up, z forward.
type Vec3 = [f64; 3];

/// How far apart surface samples are, in pixels: well under one, so no holes appear.
const SAMPLE_SPACING: f64 = 0.35;

/// The image being drawn: a canvas and, per pixel, how close the drawn surface is.
struct Figure {
    canvas: Canvas,
    closeness: Vec<f64>,
    sine: f64,
    cosine: f64,
    /// How the whole body is turned and moved off its upright stance, if it is.
    tilt: Option<Tilt>,
}

/// A body leaning back and toppling sideways, pivoting on the floor under its feet.
#[derive(Clone, Copy)]
struct Tilt {
    /// Sine and cosine of the lean backwards, about the guard's x axis.
    lean: (f64, f64),
    /// Sine and cosine of the fall to his left (the image's right when he faces the
    /// viewer), about the guard's z axis.
    fall: (f64, f64),
    /// How far the body is moved to his right, in pixels, to keep it centred as it falls.
    shift: f64,
    /// How far the body is raised, so nothing ends up below the floor before it is settled.
    raise: f64,
}

impl Tilt {
    fn new(lean_degrees: f64, fall_degrees: f64) -> Tilt {
        let fall = sin_cos(fall_degrees);
        Tilt {
            lean: sin_cos(lean_degrees),
            fall,
            shift: 28.0 * fall.0,
            raise: 12.0 * fall.0.abs() + 1.0,
        }
    }

    /// Turns a direction in the upright body's frame (lean, then fall).
    fn turn(&self, v: Vec3) -> Vec3 {
        let (sine, cosine) = self.lean;
        let leaned = [
            v[0],
            v[1] * cosine - v[2] * sine,
            v[1] * sine + v[2] * cosine,
        ];
        let (sine, cosine) = self.fall;
        [
            leaned[0] * cosine - leaned[1] * sine,
            leaned[0] * sine + leaned[1] * cosine,
            leaned[2],
        ]
    }

    /// Moves a point of the upright body to where the tilted body has it.
    fn place(&self, point: Vec3) -> Vec3 {
        add(self.turn(point), [self.shift, self.raise, 0.0])
    }
}

impl Figure {
    fn new(rotation: u8, tilt: Option<Tilt>) -> Figure {
        let (sine, cosine) = sin_cos(f64::from(rotation) * 45.0);
        Figure {
            canvas: Canvas::transparent(),
            closeness: vec![f64::NEG_INFINITY; (SIDE * SIDE) as usize],
            sine,
            cosine,
            tilt,
        }
    }

    /// Turns a direction in the guard's frame into the view's (x right, y up, z toward
    /// the viewer).
    fn to_view(&self, v: Vec3) -> Vec3 {
        [
            -v[0] * self.cosine - v[2] * self.sine,
            v[1],
            -v[0] * self.sine + v[2] * self.cosine,
        ]
    }

    /// Where a point of the body lands on the image (column, row from the top), before the
    /// figure is settled on the floor.
    fn image_point(&self, point: Vec3) -> (f64, f64) {
        let placed = self.tilt.map_or(point, |tilt| tilt.place(point));
        let view = self.to_view(placed);
        (32.0 + view[0], 64.0 - view[1])
    }

    /// Draws one surface point with its outward normal, if nothing nearer is there yet.
    fn plot(&mut self, point: Vec3, normal: Vec3, tone: Tone) {
        let (point, normal) = match self.tilt {
            Some(tilt) => (tilt.place(point), tilt.turn(normal)),
            None => (point, normal),
        };
        let view = self.to_view(point);
        let x = (32.0 + view[0]).floor() as i32;
        let y = (64.0 - view[1]).floor() as i32;
        if !(0..SIDE).contains(&x) || !(0..SIDE).contains(&y) {
            return;
        }
        let offset = (y * SIDE + x) as usize;
        if view[2] > self.closeness[offset] {
            self.closeness[offset] = view[2];
            self.canvas
                .set(x, y, tone.shifted(light(self.to_view(normal))).index());
        }
    }

    /// An ellipsoid centred on `centre` with radii `radii`; `paint` gives the colour of the
    /// surface point with a given unit-sphere direction (or `None` to leave it out).
    fn ellipsoid(&mut self, centre: Vec3, radii: Vec3, paint: impl Fn(Vec3) -> Option<Tone>) {
        let largest = radii[0].max(radii[1]).max(radii[2]);
        let rings = (std::f64::consts::PI * largest / SAMPLE_SPACING).ceil() as u32;
        let around = circle((2.0 * std::f64::consts::PI * largest / SAMPLE_SPACING).ceil() as u32);
        for ring in 0..=rings {
            let (ring_sine, ring_cosine) = sin_cos(180.0 * f64::from(ring) / f64::from(rings));
            for &(sine, cosine) in &around {
                let direction = [ring_sine * cosine, ring_cosine, ring_sine * sine];
                let Some(tone) = paint(direction) else {
                    continue;
                };
                let point = [0, 1, 2].map(|axis| centre[axis] + radii[axis] * direction[axis]);
                let normal = normalised([0, 1, 2].map(|axis| direction[axis] / radii[axis]));
                self.plot(point, normal, tone);
            }
        }
    }

    /// A tube from `start` to `end` with radii `start_radius` and `end_radius`, its ends
    /// rounded off with balls, all in one tone.
    fn tube(&mut self, start: Vec3, end: Vec3, start_radius: f64, end_radius: f64, tone: Tone) {
        let axis = [0, 1, 2].map(|i| end[i] - start[i]);
        let length = dot(axis, axis).sqrt();
        let along = normalised(axis);
        let helper = if along[0].abs() < 0.9 {
            [1.0, 0.0, 0.0]
        } else {
            [0.0, 1.0, 0.0]
        };
        let side = normalised(cross(along, helper));
        let other = cross(along, side);
        let largest = start_radius.max(end_radius);
        let around = circle((2.0 * std::f64::consts::PI * largest / SAMPLE_SPACING).ceil() as u32);
        let steps = (length / SAMPLE_SPACING).ceil().max(1.0) as u32;
        for step in 0..=steps {
            let t = f64::from(step) / f64::from(steps);
            let radius = start_radius + (end_radius - start_radius) * t;
            for &(sine, cosine) in &around {
                let normal = [0, 1, 2].map(|i| side[i] * cosine + other[i] * sine);
                let point = [0, 1, 2].map(|i| start[i] + axis[i] * t + normal[i] * radius);
                self.plot(point, normal, tone);
            }
        }
        let radii = |radius: f64| [radius; 3];
        self.ellipsoid(start, radii(start_radius), |_| Some(tone));
        self.ellipsoid(end, radii(end_radius), |_| Some(tone));
    }

    /// An upright column with an elliptic cross-section, from height `bottom` to `top`,
    /// its half-widths (x, z) going from `bottom_radii` to `top_radii`; `paint` gives the
    /// colour at a point (in the guard's frame) and its outward normal.
    fn column(
        &mut self,
        (bottom, top): (f64, f64),
        bottom_radii: (f64, f64),
        top_radii: (f64, f64),
        paint: impl Fn(Vec3, Vec3) -> Tone,
    ) {
        let largest = bottom_radii.0.max(top_radii.0);
        let around = circle((2.0 * std::f64::consts::PI * largest / SAMPLE_SPACING).ceil() as u32);
        let steps = ((top - bottom) / SAMPLE_SPACING).ceil() as u32;
        for step in 0..=steps {
            let t = f64::from(step) / f64::from(steps);
            let half_x = bottom_radii.0 + (top_radii.0 - bottom_radii.0) * t;
            let half_z = bottom_radii.1 + (top_radii.1 - bottom_radii.1) * t;
            let y = bottom + (top - bottom) * t;
            for &(sine, cosine) in &around {
                let point = [half_x * cosine, y, half_z * sine];
                let normal = normalised([cosine / half_x, 0.0, sine / half_z]);
                self.plot(point, normal, paint(point, normal));
            }
        }
    }

    /// Moves the drawing down so its lowest pixel stands on the bottom row (for a tilted
    /// body, which was raised to keep it clear of the floor); returns how far it moved.
    fn settle(&mut self) -> i32 {
        let lowest = (0..SIDE)
            .rev()
            .find(|&y| (0..SIDE).any(|x| self.canvas.get(x, y) != Some(TRANSPARENT)))
            .unwrap_or(SIDE - 1);
        let drop = SIDE - 1 - lowest;
        if drop > 0 {
            let before = self.canvas.clone();
            let closeness = self.closeness.clone();
            for y in (0..SIDE).rev() {
                for x in 0..SIDE {
                    let (index, near) = if y >= drop {
                        let from = ((y - drop) * SIDE + x) as usize;
                        (before.pixels()[from], closeness[from])
                    } else {
                        (TRANSPARENT, f64::NEG_INFINITY)
                    };
                    self.canvas.set(x, y, index);
                    self.closeness[(y * SIDE + x) as usize] = near;
                }
            }
        }
        drop
    }

    /// Darkens pixels next to a much nearer one (a contact shadow that separates an arm
    /// from the body) and then outlines the whole figure.
    fn finish(mut self) -> Canvas {
        let before = self.canvas.clone();
        for y in 0..SIDE {
            for x in 0..SIDE {
                if before.get(x, y) == Some(TRANSPARENT) {
                    continue;
                }
                let here = self.closeness[(y * SIDE + x) as usize];
                let shadowed = [(-1, 0), (1, 0), (0, -1)].iter().any(|(dx, dy)| {
                    let (nx, ny) = (x + dx, y + dy);
                    (0..SIDE).contains(&nx)
                        && (0..SIDE).contains(&ny)
                        && self.closeness[(ny * SIDE + nx) as usize] > here + 2.5
                });
                if shadowed {
                    self.canvas.shift(x, y, -2);
                }
            }
        }
        self.canvas.outline(2);
        self.canvas
    }
}

/// `count` evenly spaced points on the unit circle, as (sine, cosine).
fn circle(count: u32) -> Vec<(f64, f64)> {
    (0..count)
        .map(|i| sin_cos(360.0 * f64::from(i) / f64::from(count)))
        .collect()
}

fn dot(a: Vec3, b: Vec3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: Vec3, b: Vec3) -> Vec3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn normalised(v: Vec3) -> Vec3 {
    let length = dot(v, v).sqrt();
    v.map(|c| c / length)
}

fn add(a: Vec3, b: Vec3) -> Vec3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// `length` pixels from `from`, in the y-z plane, `degrees` forward from straight down.
fn limb(from: Vec3, length: f64, degrees: f64, outward: f64) -> Vec3 {
    let (sine, cosine) = sin_cos(degrees);
    add(from, [outward, -length * cosine, length * sine])
}

/// The colours of a uniform, and of the man and the gun in it.
pub struct Uniform {
    tunic: Tone,
    trousers: Tone,
    boots: Tone,
    belt: Tone,
    brass: Tone,
    skin: Tone,
    helmet: Tone,
    /// The band round the lower edge of the helmet, if it has one.
    helmet_band: Option<Tone>,
    hair: Tone,
    eyes: Tone,
    gun: Tone,
    stock: Tone,
}

/// The guard: a khaki uniform and a moss-green helmet.
pub const GUARD: Uniform = Uniform {
    tunic: Tone::new(Ramp::Khaki, 9),
    trousers: Tone::new(Ramp::Khaki, 6),
    boots: Tone::new(Ramp::Grey, 3),
    belt: Tone::new(Ramp::Brown, 4),
    brass: Tone::new(Ramp::Gold, 11),
    skin: Tone::new(Ramp::Flesh, 10),
    helmet: Tone::new(Ramp::Moss, 6),
    helmet_band: None,
    hair: Tone::new(Ramp::Brown, 4),
    eyes: Tone::new(Ramp::Grey, 1),
    gun: Tone::new(Ramp::Steel, 4),
    stock: Tone::new(Ramp::Brown, 6),
};

/// The elite guard: a blue-grey uniform, black boots and belt, and a dark cap with a white
/// band, so he stands apart from the khaki guard at a glance.
pub const ELITE: Uniform = Uniform {
    tunic: Tone::new(Ramp::Steel, 9),
    trousers: Tone::new(Ramp::Steel, 5),
    boots: Tone::new(Ramp::Grey, 1),
    belt: Tone::new(Ramp::Grey, 2),
    brass: Tone::new(Ramp::Grey, 14),
    skin: Tone::new(Ramp::Flesh, 10),
    helmet: Tone::new(Ramp::Steel, 3),
    helmet_band: Some(Tone::new(Ramp::Grey, 15)),
    hair: Tone::new(Ramp::Tan, 9),
    eyes: Tone::new(Ramp::Grey, 1),
    gun: Tone::new(Ramp::Steel, 4),
    stock: Tone::new(Ramp::Grey, 3),
};

/// Where the arms are.
#[derive(Clone, Copy, PartialEq)]
enum Arms {
    /// The gun held at the hip by the right hand; the left arm hangs, swinging this many
    /// degrees forward of straight down.
    GunAtHip { left_arm: f64 },
    /// The gun raised to the right shoulder and pointed forward, the left hand under its
    /// barrel.
    Aiming,
}

/// The pose of one frame: leg angles in degrees forward of straight down, the arms, and how
/// the whole body is tilted.
struct Pose {
    thighs: [f64; 2],
    knees: [f64; 2],
    arms: Arms,
    /// Lean backwards and fall sideways, in degrees (see [`Tilt`]).
    tilt: Option<(f64, f64)>,
    /// The mouth wide open, in pain.
    pained: bool,
    /// Where a wound shows on the front of the tunic: (x, height above the hips).
    wound: Option<(f64, f64)>,
}

/// What is drawn over a finished figure.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Extras {
    None,
    /// The muzzle flash in front of the gun.
    MuzzleFlash,
    /// A pool of blood on the floor around the body.
    BloodPool,
}

impl Pose {
    /// Standing still, or a walking frame: the rotations' frames.
    fn standing() -> Pose {
        Pose {
            thighs: [0.0, 0.0],
            knees: [0.0, 0.0],
            arms: Arms::GunAtHip { left_arm: 4.0 },
            tilt: None,
            pained: false,
            wound: None,
        }
    }

    /// The facing frame `facing` (0 aim .. 7 dead) and what is drawn over it.
    fn facing(facing: u16) -> (Pose, Extras) {
        let hurt = |fall: f64, wound: (f64, f64)| Pose {
            thighs: [4.0, -4.0],
            knees: [8.0, 8.0],
            arms: Arms::GunAtHip { left_arm: -30.0 },
            tilt: Some((-10.0, fall)),
            pained: true,
            wound: Some(wound),
        };
        let dying = |fall: f64, knees: f64| Pose {
            thighs: [knees * 0.6, knees * 0.4],
            knees: [knees, knees * 0.8],
            arms: Arms::GunAtHip {
                left_arm: -40.0 - fall,
            },
            tilt: Some((-8.0, fall)),
            pained: true,
            wound: Some((-3.0, 11.0)),
        };
        match facing {
            0 | 1 => (
                Pose {
                    arms: Arms::Aiming,
                    ..Pose::standing()
                },
                if facing == 1 {
                    Extras::MuzzleFlash
                } else {
                    Extras::None
                },
            ),
            2 => (hurt(7.0, (-3.0, 11.0)), Extras::None),
            3 => (hurt(-7.0, (4.0, 14.0)), Extras::None),
            4 => (dying(18.0, 30.0), Extras::None),
            5 => (dying(48.0, 40.0), Extras::None),
            6 => (dying(74.0, 30.0), Extras::None),
            _ => (
                Pose {
                    pained: false,
                    ..dying(90.0, 12.0)
                },
                Extras::BloodPool,
            ),
        }
    }

    fn of_frame(frame: u8) -> Pose {
        if frame == 0 {
            return Pose::standing();
        }
        // Phase 0 has the left leg passing under the body, 90 degrees later it is ahead.
        let (ahead, moving) = sin_cos(f64::from(frame - 1) * 90.0);
        // A leg swinging forward bends its knee to clear the floor; a leg trailing behind
        // bends a little as it pushes off, which lifts its heel.
        let knee = |ahead: f64, moving: f64| 50.0 * moving.max(0.0) + 25.0 * (-ahead).max(0.0);
        Pose {
            // [left, right]
            thighs: [26.0 * ahead, -26.0 * ahead],
            knees: [knee(ahead, moving), knee(-ahead, -moving)],
            arms: Arms::GunAtHip {
                left_arm: -24.0 * ahead,
            },
            ..Pose::standing()
        }
    }
}

const THIGH: f64 = 12.5;
const SHIN: f64 = 11.0;
const ANKLE_HEIGHT: f64 = 4.0;

/// Frame `frame` of an enemy in `uniform`, in the frame layout of `magic_rays::things`
/// (`GUARD_FRAMES` frames): the walking figure from direction `frame / 5` (0..8) in walking
/// frame `frame % 5`, then from frame 40 the frames facing the viewer, as described in the
/// module documentation.
pub fn guard(uniform: &Uniform, frame: u16) -> Canvas {
    let walking = u16::from(ROTATIONS) * u16::from(FRAMES);
    if frame < walking {
        let rotation = (frame / u16::from(FRAMES)) as u8;
        let walk = (frame % u16::from(FRAMES)) as u8;
        return figure(uniform, rotation, &Pose::of_frame(walk), Extras::None);
    }
    let (pose, extras) = Pose::facing((frame - walking).min(FACING_FRAMES - 1));
    figure(uniform, 0, &pose, extras)
}

/// The figure in `uniform` seen from direction `rotation` in `pose`, with `extras` drawn
/// over it.
fn figure(c: &Uniform, rotation: u8, pose: &Pose, extras: Extras) -> Canvas {
    let tilt = pose.tilt.map(|(lean, fall)| Tilt::new(lean, fall));
    let mut figure = Figure::new(rotation % ROTATIONS, tilt);

    // Legs: find the ankles relative to the hips, then lift the body so the lower foot
    // stands on the floor.
    let legs: Vec<(f64, Vec3, Vec3)> = [(-3.6, 0), (3.6, 1)]
        .iter()
        .map(|&(x, leg)| {
            let hip = [x, 0.0, 0.0];
            let knee = limb(hip, THIGH, pose.thighs[leg], 0.0);
            let ankle = limb(knee, SHIN, pose.thighs[leg] - pose.knees[leg], 0.0);
            (x, knee, ankle)
        })
        .collect();
    let lowest = legs.iter().map(|leg| leg.2[1]).fold(f64::MAX, f64::min);
    let hip_height = ANKLE_HEIGHT - lowest;
    let lift = |p: Vec3| [p[0], p[1] + hip_height, p[2]];
    for &(x, knee, ankle) in &legs {
        let (hip, knee, ankle) = (lift([x, 0.0, 0.0]), lift(knee), lift(ankle));
        figure.tube(hip, knee, 3.3, 2.8, c.trousers);
        figure.tube(knee, ankle, 2.8, 2.6, c.boots.shifted(1));
        let toe = add(ankle, [0.0, -2.0, 4.5]);
        figure.tube(add(ankle, [0.0, -1.5, -0.8]), toe, 2.5, 2.0, c.boots);
    }

    // Body: the tunic with its belt, buttons and pockets.
    let belt_low = hip_height + 1.0;
    let belt_high = belt_low + 2.5;
    figure.ellipsoid([0.0, hip_height, 0.0], [7.0, 4.0, 4.2], |_| {
        Some(c.trousers)
    });
    figure.column(
        (hip_height - 2.0, hip_height + 17.0),
        (7.2, 4.4),
        (8.6, 4.6),
        |p, n| {
            let front = n[2] > 0.75;
            let wounded = pose.wound.is_some_and(|(x, height)| {
                let (dx, dy) = (p[0] - x, p[1] - hip_height - height);
                n[2] > 0.5 && dx * dx + dy * dy < 3.2
            });
            if wounded {
                Tone::new(Ramp::Red, 6)
            } else if (belt_low..belt_high).contains(&p[1]) {
                if front && p[0].abs() < 1.6 {
                    c.brass
                } else {
                    c.belt
                }
            } else if front
                && p[0].abs() < 0.6
                && [7.0, 10.5, 14.0]
                    .iter()
                    .any(|&h| (p[1] - hip_height - h).abs() < 0.6)
            {
                c.brass
            } else if front
                && (2.5..6.0).contains(&p[0].abs())
                && (p[1] - hip_height - 12.5).abs() < 0.5
            {
                c.tunic.shifted(-3)
            } else {
                c.tunic
            }
        },
    );
    let shoulder_height = hip_height + 17.0;
    figure.ellipsoid([0.0, shoulder_height, 0.0], [8.6, 2.8, 4.6], |direction| {
        Some(if direction[1] > 0.7 {
            c.tunic.shifted(-1)
        } else {
            c.tunic
        })
    });

    // Head, with a helmet, on a neck.
    let head = [0.0, shoulder_height + 7.0, 0.6];
    figure.tube(
        [0.0, shoulder_height, 0.4],
        [0.0, shoulder_height + 4.0, 0.5],
        2.4,
        2.2,
        c.skin.shifted(-1),
    );
    figure.ellipsoid(head, [4.1, 4.8, 4.5], |n| {
        Some(if n[2] < -0.35 && n[1] > -0.5 {
            c.hair
        } else if n[2] > 0.55 && (-0.05..0.22).contains(&n[1]) && (n[0].abs() - 0.38).abs() < 0.17 {
            c.eyes
        } else if pose.pained && n[2] > 0.6 && (-0.7..-0.35).contains(&n[1]) && n[0].abs() < 0.3 {
            Tone::new(Ramp::Red, 2)
        } else if n[2] > 0.6 && (-0.6..-0.42).contains(&n[1]) && n[0].abs() < 0.3 {
            c.skin.shifted(-3)
        } else {
            c.skin
        })
    });
    figure.ellipsoid(add(head, [0.0, 1.4, -0.4]), [5.0, 4.4, 5.4], |n| {
        (n[1] > 0.12).then_some(match c.helmet_band {
            Some(band) if n[1] < 0.34 => band,
            _ if n[1] < 0.3 => c.helmet.shifted(-1),
            _ => c.helmet,
        })
    });

    let muzzle = match pose.arms {
        Arms::GunAtHip { left_arm } => gun_at_hip(&mut figure, c, shoulder_height, left_arm),
        Arms::Aiming => gun_aimed(&mut figure, c, shoulder_height),
    };
    let (muzzle_x, muzzle_y) = figure.image_point(muzzle);
    let drop = if figure.tilt.is_some() {
        figure.settle()
    } else {
        0
    };
    match extras {
        Extras::None => {}
        Extras::MuzzleFlash => {
            muzzle_flash(&mut figure.canvas, muzzle_x, muzzle_y + f64::from(drop))
        }
        Extras::BloodPool => blood_pool(&mut figure.canvas),
    }
    figure.finish()
}

/// The left arm swinging `left_arm` degrees; the right arm holding the gun at the hip,
/// pointing forward. Returns the muzzle.
fn gun_at_hip(figure: &mut Figure, c: &Uniform, shoulder_height: f64, left_arm: f64) -> Vec3 {
    let left_shoulder = [-8.6, shoulder_height - 1.0, 0.0];
    let left_elbow = limb(left_shoulder, 9.0, left_arm, -0.6);
    let left_wrist = limb(left_elbow, 8.0, left_arm + 18.0, 0.0);
    figure.tube(left_shoulder, left_elbow, 2.6, 2.3, c.tunic);
    figure.tube(left_elbow, left_wrist, 2.3, 2.0, c.tunic);
    figure.ellipsoid(left_wrist, [1.8, 2.0, 1.8], |_| Some(c.skin));

    let right_shoulder = [8.6, shoulder_height - 1.0, 0.0];
    let right_elbow = add(right_shoulder, [0.8, -8.5, -1.0]);
    let right_wrist = add(right_elbow, [-1.8, -2.0, 7.0]);
    figure.tube(right_shoulder, right_elbow, 2.6, 2.3, c.tunic);
    figure.tube(right_elbow, right_wrist, 2.3, 2.0, c.tunic);
    let grip = add(right_wrist, [-0.4, 0.0, 0.8]);
    gun(figure, c, grip);
    figure.ellipsoid(grip, [1.9, 2.0, 1.9], |_| Some(c.skin));
    add(grip, [0.0, 2.0, 13.0])
}

/// The rifle held at `grip`, pointing along z: receiver, barrel, magazine and stock.
fn gun(figure: &mut Figure, c: &Uniform, grip: Vec3) {
    figure.tube(
        add(grip, [0.0, 1.2, -5.0]),
        add(grip, [0.0, 1.6, 8.0]),
        1.4,
        1.2,
        c.gun,
    );
    figure.tube(
        add(grip, [0.0, 1.8, 8.0]),
        add(grip, [0.0, 2.0, 13.0]),
        0.6,
        0.6,
        c.gun,
    );
    figure.tube(
        add(grip, [0.0, 0.6, 4.0]),
        add(grip, [0.0, -4.0, 4.6]),
        0.9,
        0.8,
        c.gun,
    );
    figure.tube(
        add(grip, [0.0, 1.0, -5.0]),
        add(grip, [0.2, 0.0, -9.0]),
        1.3,
        1.5,
        c.stock,
    );
}

/// Both arms raising the gun to the right shoulder, pointed straight ahead at the viewer.
/// Returns the muzzle.
fn gun_aimed(figure: &mut Figure, c: &Uniform, shoulder_height: f64) -> Vec3 {
    let grip = [3.4, shoulder_height - 5.0, 9.5];
    let right_shoulder = [8.6, shoulder_height - 1.0, 0.0];
    let right_elbow = [9.0, shoulder_height - 8.0, 4.5];
    figure.tube(right_shoulder, right_elbow, 2.6, 2.3, c.tunic);
    figure.tube(right_elbow, grip, 2.3, 2.0, c.tunic);
    gun(figure, c, grip);
    figure.ellipsoid(grip, [1.9, 2.0, 1.9], |_| Some(c.skin));

    let support = add(grip, [-0.6, -0.4, 6.5]);
    let left_shoulder = [-8.6, shoulder_height - 1.0, 0.0];
    let left_elbow = [-6.5, shoulder_height - 9.0, 6.0];
    figure.tube(left_shoulder, left_elbow, 2.6, 2.3, c.tunic);
    figure.tube(left_elbow, support, 2.3, 2.0, c.tunic);
    figure.ellipsoid(support, [1.8, 2.0, 1.8], |_| Some(c.skin));
    add(grip, [0.0, 2.0, 13.0])
}

/// A star of fire around (`x`, `y`): a white-hot core in yellow, rays of orange.
fn muzzle_flash(canvas: &mut Canvas, x: f64, y: f64) {
    let (cx, cy) = (x.floor() as i32, y.floor() as i32);
    let ray = Tone::new(Ramp::Orange, 12).index();
    for (dx, dy) in [(1, 0), (0, 1), (1, 1), (1, -1)] {
        for sign in [-1, 1] {
            let length = if dx != 0 && dy != 0 { 4 } else { 6 };
            canvas.line(
                cx,
                cy,
                cx + sign * dx * length,
                cy + sign * dy * length,
                ray,
            );
        }
    }
    canvas.ellipse(x, y, 3.2, 3.2, Extra::Yellow.index());
    canvas.ellipse(x, y, 1.7, 1.7, Extra::LampLight.index());
}

/// A dark red pool on the floor under and around the lying body, where nothing else is.
fn blood_pool(canvas: &mut Canvas) {
    let before = canvas.clone();
    let blood = Extra::DarkRed.index();
    canvas.for_ellipse(30.0, 62.0, 22.0, 2.6, |canvas, x, y, _| {
        if before.get(x, y) == Some(TRANSPARENT) {
            canvas.set(x, y, blood);
        }
    });
}
