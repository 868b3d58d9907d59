//! The player's weapons: which are held, the ammunition, and the attack's frames tic by tic.
//!
//! As in Wolfenstein 3D, every weapon attacks through the same four frames of
//! [`ATTACK_FRAME_TICS`] tics each, after its ready frame 0. The blow lands, or the shot is
//! fired, as frame 2 begins; the chain gun fires again as frame 3 begins; the machine gun and
//! the chain gun go back from frame 3 to frame 2 while the fire key is held and there are
//! rounds left, so the machine gun fires every 12 tics and the chain gun twice in 12. An
//! attack starts when the fire key goes down (holding it does not start another with the
//! knife or the pistol). A gun uses a round a shot; with none left, the player holds the knife
//! until a clip is picked up, and then the gun chosen before.

use crate::things::WEAPON_SHOT_FRAME;

/// A weapon, in the order of the keys 1 to 4 and of the art's frames.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Weapon {
    /// Reaches [`KNIFE_REACH`]; needs no ammunition and makes no noise.
    Knife,
    /// One shot an attack.
    Pistol,
    /// A shot every 12 tics while fire is held.
    MachineGun,
    /// Two shots every 12 tics while fire is held.
    ChainGun,
}

impl Weapon {
    /// Every weapon, in key order.
    pub const ALL: [Self; 4] = [Self::Knife, Self::Pistol, Self::MachineGun, Self::ChainGun];

    /// The weapon of key `number` (1 to 4).
    pub const fn from_number(number: u8) -> Option<Self> {
        match number {
            1 => Some(Self::Knife),
            2 => Some(Self::Pistol),
            3 => Some(Self::MachineGun),
            4 => Some(Self::ChainGun),
            _ => None,
        }
    }

    /// Whether it fires rounds (everything but the knife).
    pub const fn is_gun(self) -> bool {
        !matches!(self, Self::Knife)
    }

    const fn bit(self) -> u8 {
        1 << self as u8
    }
}

/// Tics each attack frame is shown (Wolfenstein 3D's 6).
pub const ATTACK_FRAME_TICS: u8 = 6;
/// The last attack frame.
const LAST_ATTACK_FRAME: u8 = 4;
/// Rounds a game starts with.
pub const START_AMMO: u8 = 8;
/// The most rounds the player can carry.
pub const MAX_AMMO: u8 = 99;
/// How far the knife reaches, in tiles (1.5).
pub const KNIFE_REACH: crate::fixed::Fixed = crate::fixed::Fixed::from_ratio(3, 2);

/// Bytes of an arsenal in a saved game ([`Arsenal::to_bytes`]).
pub const ARSENAL_LEN: usize = 7;

/// The weapons held, the rounds, and where the attack is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Arsenal {
    /// One bit per weapon held ([`Weapon`] order).
    owned: u8,
    /// The weapon the player chose (kept while the knife stands in for an empty gun).
    chosen: Weapon,
    /// The weapon in hand.
    current: Weapon,
    /// Rounds, 0..=[`MAX_AMMO`].
    ammo: u8,
    /// 0 when ready, else the attack frame shown (1..=4).
    frame: u8,
    /// Tics left of the attack frame.
    frame_tics: u8,
    /// Whether fire was held in the previous tic.
    fire_held: bool,
}

impl Default for Arsenal {
    fn default() -> Self {
        Self::new()
    }
}

impl Arsenal {
    /// What a game starts with: the knife and the pistol in hand, [`START_AMMO`] rounds.
    pub const fn new() -> Self {
        Self {
            owned: Weapon::Knife.bit() | Weapon::Pistol.bit(),
            chosen: Weapon::Pistol,
            current: Weapon::Pistol,
            ammo: START_AMMO,
            frame: 0,
            frame_tics: 0,
            fire_held: false,
        }
    }

    /// The weapon in hand.
    pub const fn current(&self) -> Weapon {
        self.current
    }

    /// The rounds left.
    pub const fn ammo(&self) -> u8 {
        self.ammo
    }

    /// The frame to draw: 0 ready, 1..=4 the attack's.
    pub const fn frame(&self) -> u8 {
        self.frame
    }

    /// Whether `weapon` is held.
    pub const fn has(&self, weapon: Weapon) -> bool {
        self.owned & weapon.bit() != 0
    }

    /// Adds `rounds`, up to [`MAX_AMMO`]; false (nothing taken) when full. The gun chosen
    /// comes back into hand if the knife stood in for it.
    pub fn add_ammo(&mut self, rounds: u8) -> bool {
        if self.ammo >= MAX_AMMO {
            return false;
        }
        self.ammo = self.ammo.saturating_add(rounds).min(MAX_AMMO);
        if self.frame == 0 && !self.current.is_gun() && self.chosen.is_gun() {
            self.current = self.chosen;
        }
        true
    }

    /// Picks up `weapon` with 6 rounds, and takes it in hand if it is better than the one
    /// chosen.
    pub fn add_weapon(&mut self, weapon: Weapon) {
        self.owned |= weapon.bit();
        self.ammo = self.ammo.saturating_add(6).min(MAX_AMMO);
        if weapon as u8 > self.chosen as u8 {
            self.chosen = weapon;
        }
        if self.frame == 0 {
            self.current = self.chosen;
        }
    }

    /// The arsenal as a saved game keeps it: the weapons held (a bit each, [`Weapon`]
    /// order), the weapon chosen, the one in hand, the rounds, the attack frame, its tics
    /// left, and whether fire was held.
    pub const fn to_bytes(&self) -> [u8; ARSENAL_LEN] {
        [
            self.owned,
            self.chosen as u8,
            self.current as u8,
            self.ammo,
            self.frame,
            self.frame_tics,
            self.fire_held as u8,
        ]
    }

    /// The arsenal of [`Arsenal::to_bytes`]; `None` for bytes no arsenal has (an unknown
    /// weapon, more than [`MAX_AMMO`], an attack frame past the last or out of tics).
    pub const fn from_bytes(bytes: [u8; ARSENAL_LEN]) -> Option<Self> {
        let [owned, chosen, current, ammo, frame, frame_tics, fire_held] = bytes;
        let (Some(chosen), Some(current)) = (
            Weapon::from_number(chosen.wrapping_add(1)),
            Weapon::from_number(current.wrapping_add(1)),
        ) else {
            return None;
        };
        let attack_fits = frame == 0 || (frame <= LAST_ATTACK_FRAME && frame_tics > 0);
        if owned >= 1 << Weapon::ALL.len() || ammo > MAX_AMMO || !attack_fits || fire_held > 1 {
            return None;
        }
        Some(Self {
            owned,
            chosen,
            current,
            ammo,
            frame,
            frame_tics,
            fire_held: fire_held == 1,
        })
    }

    /// One tic with fire held or not and weapon key `select` (1..=4, 0 for none): the
    /// weapon that attacks this tic, if one does. A gun's shot has used its round.
    pub fn tic(&mut self, fire: bool, select: u8) -> Option<Weapon> {
        let pressed = fire && !self.fire_held;
        self.fire_held = fire;
        if self.frame == 0 {
            if let Some(weapon) = Weapon::from_number(select)
                && self.has(weapon)
                && (!weapon.is_gun() || self.ammo > 0)
            {
                self.chosen = weapon;
                self.current = weapon;
            }
            if pressed {
                self.frame = 1;
                self.frame_tics = ATTACK_FRAME_TICS;
            }
            return None;
        }
        self.frame_tics -= 1;
        if self.frame_tics > 0 {
            return None;
        }
        self.frame_tics = ATTACK_FRAME_TICS;
        let weapon = self.current;
        let repeats = matches!(weapon, Weapon::MachineGun | Weapon::ChainGun);
        self.frame = match self.frame {
            3 if repeats && fire && self.ammo > 0 => WEAPON_SHOT_FRAME as u8,
            LAST_ATTACK_FRAME => 0,
            frame => frame + 1,
        };
        let shot_frame = WEAPON_SHOT_FRAME as u8;
        let strikes = self.frame == shot_frame
            || (self.frame == shot_frame + 1 && weapon == Weapon::ChainGun);
        if self.frame == 0 && weapon.is_gun() && self.ammo == 0 {
            self.current = Weapon::Knife;
        }
        if !strikes {
            return None;
        }
        if weapon.is_gun() {
            if self.ammo == 0 {
                return None;
            }
            self.ammo -= 1;
        }
        Some(weapon)
    }
}
