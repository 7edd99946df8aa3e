//! The horizontal wind as a profile in the altitude above the ground: up to
//! [`MAX_LEVELS`] levels (h_k, east_k, north_k), linear between two levels and constant
//! below the lowest and above the highest (OpenRocket's convention); no level is still air.
//!
//! Each level is a kink of w(h), which a solver steps across exactly: [`Wind::piece`] picks
//! the piece once and [`Wind::at_in`] extends its line beyond its bounds for a step that
//! overshoots a level.

use super::rules::{within, ParamError};

/// The most levels a profile may have.
pub const MAX_LEVELS: usize = 8;

/// The levels' parameter names (for messages).
const H: [&str; MAX_LEVELS] = [
    "wind_h_1", "wind_h_2", "wind_h_3", "wind_h_4", "wind_h_5", "wind_h_6", "wind_h_7", "wind_h_8",
];
const EAST: [&str; MAX_LEVELS] = [
    "wind_e_1", "wind_e_2", "wind_e_3", "wind_e_4", "wind_e_5", "wind_e_6", "wind_e_7", "wind_e_8",
];
const NORTH: [&str; MAX_LEVELS] = [
    "wind_n_1", "wind_n_2", "wind_n_3", "wind_n_4", "wind_n_5", "wind_n_6", "wind_n_7", "wind_n_8",
];

/// The largest wind component \[m/s\] a level may state (a jet stream's core is below 150).
pub const MAX_SPEED: f64 = 300.0;
/// The altitudes \[m\] a level may stand at (below the standard atmosphere's top).
pub const H_RANGE: (f64, f64) = (-1e5, 1e5);

/// One level: the altitude above the ground \[m\] and the wind there \[m/s\] (east, north).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Level {
    pub h: f64,
    pub east: f64,
    pub north: f64,
}

/// A validated profile.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Wind {
    len: usize,
    level: [Level; MAX_LEVELS],
}

impl Wind {
    /// Still air.
    pub fn still() -> Wind {
        Wind {
            len: 0,
            level: [Level::default(); MAX_LEVELS],
        }
    }

    /// The profile of `levels` (at most [`MAX_LEVELS`], altitudes strictly increasing,
    /// components within ±[`MAX_SPEED`]); each message names the parameter at fault.
    pub fn new(levels: &[Level]) -> Result<Wind, ParamError> {
        if levels.len() > MAX_LEVELS {
            return Err(ParamError::OutOfRange {
                name: "wind_levels",
                v: levels.len() as f64,
                min: 0.0,
                max: MAX_LEVELS as f64,
                what: "the levels a profile may have",
            });
        }
        let mut w = Wind::still();
        for (k, l) in levels.iter().enumerate() {
            within(H[k], l.h, H_RANGE.0, H_RANGE.1, "a level's altitude")?;
            let speed = "a wind component";
            within(EAST[k], l.east, -MAX_SPEED, MAX_SPEED, speed)?;
            within(NORTH[k], l.north, -MAX_SPEED, MAX_SPEED, speed)?;
            if k > 0 && l.h <= levels[k - 1].h {
                return Err(ParamError::NotIncreasing {
                    name: H[k],
                    v: l.h,
                    before: H[k - 1],
                    prev: levels[k - 1].h,
                });
            }
            w.level[k] = *l;
        }
        w.len = levels.len();
        Ok(w)
    }

    /// The levels, lowest first.
    pub fn levels(&self) -> &[Level] {
        &self.level[..self.len]
    }

    /// The altitudes of the levels \[m\] (the kinks of w(h)), lowest first.
    pub fn kinks(&self) -> impl Iterator<Item = f64> + '_ {
        self.levels().iter().map(|l| l.h)
    }

    /// The piece that holds the altitude `h` \[m\]: the number of levels at or below it (0:
    /// below the lowest, constant; the number of levels: above the highest, constant).
    pub fn piece(&self, h: f64) -> usize {
        self.kinks().take_while(|&k| k <= h).count()
    }

    /// The wind \[m/s\] (east, north) at `h` \[m\] on piece `i`'s line (extended beyond it),
    /// and its slope d/dh \[1/s\].
    pub fn at_in(&self, i: usize, h: f64) -> ([f64; 2], [f64; 2]) {
        let l = self.levels();
        let w = |l: &Level| [l.east, l.north];
        if i == 0 || i >= l.len() {
            // constant outside the levels (still air without any)
            let outer = if i == 0 { l.first() } else { l.last() };
            return (outer.map_or([0.0; 2], w), [0.0; 2]);
        }
        let (a, b) = (&l[i - 1], &l[i]);
        let slope = [
            (b.east - a.east) / (b.h - a.h),
            (b.north - a.north) / (b.h - a.h),
        ];
        let d = h - a.h;
        ([a.east + slope[0] * d, a.north + slope[1] * d], slope)
    }

    /// The wind \[m/s\] (east, north) at `h` \[m\].
    pub fn at(&self, h: f64) -> [f64; 2] {
        self.at_in(self.piece(h), h).0
    }
}

#[cfg(test)]
mod tests;
