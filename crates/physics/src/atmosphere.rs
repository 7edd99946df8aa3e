//! The air a descent falls through: a constant density (the paper's), or the U.S. Standard
//! Atmosphere 1976 (NOAA/NASA/USAF, U.S. Government Printing Office, 1976) from the ground
//! up to 86 km, with a temperature offset for the day.
//!
//! The standard's own constants and layers: geopotential altitude H = r0·z/(r0 + z) with
//! r0 = 6,356,766 m; in each layer b the molecular-scale temperature T = T_b + L_b·(H - H_b)
//! and the hydrostatic pressure p = p_b·(T_b/T)^(g0·M0/(R*·L_b)) (or p_b·exp(-g0·M0·(H -
//! H_b)/(R*·T_b)) where L_b = 0), g0 = 9.80665 m/s², R* = 8.31432 J/(mol·K), M0 =
//! 0.0289644 kg/mol. The offset dT changes the temperature, not the pressure:
//! ρ = p·M0/(R*·(T + dT)). Below 86 km the molecular-scale temperature gives the density
//! exactly (the standard's M/M0 correction above 80 km changes the kinetic temperature only).
//!
//! A layer's formula is smooth; the layer bases are kinks of ρ(h), which a solver steps
//! across exactly: [`Atmosphere::layer`] picks the layer once, [`Atmosphere::rho_in`] extends
//! its formula beyond its bounds for a step that overshoots a base, and
//! [`Atmosphere::kinks`] gives the bases as altitudes above the ground.

use super::rules::{positive, within, ParamError};

/// The standard's effective Earth radius r0 \[m\] for geopotential altitude.
pub const R0: f64 = 6_356_766.0;
/// The standard's sea-level gravity g0 \[m/s²\] in the hydrostatic law.
pub const G0: f64 = 9.80665;
/// The standard's universal gas constant R* \[J/(mol·K)\].
pub const R_STAR: f64 = 8.31432;
/// The standard's sea-level mean molar mass of air M0 \[kg/mol\].
pub const M0: f64 = 0.028_964_4;
/// Sea-level temperature T0 \[K\] and pressure p0 \[Pa\].
pub const T0: f64 = 288.15;
pub const P0: f64 = 101_325.0;
/// The lowest and highest geometric altitudes above sea level \[m\] the model covers (the
/// standard's tables start at -5 km geopotential; 86 km is the top of its lower part).
pub const Z_MIN: f64 = -5_000.0;
pub const Z_MAX: f64 = 86_000.0;
/// The layers' bases H_b \[m, geopotential\] and lapse rates L_b \[K/m\] (the standard's
/// Table 4).
const LAYERS: [(f64, f64); 7] = [
    (0.0, -0.0065),
    (11_000.0, 0.0),
    (20_000.0, 0.001),
    (32_000.0, 0.0028),
    (47_000.0, 0.0),
    (51_000.0, -0.0028),
    (71_000.0, -0.002),
];
/// The most layers a model has (its kinks are the bases above the first).
pub const MAX_LAYERS: usize = LAYERS.len();

/// g0·M0/R* \[K/m\], the hydrostatic constant.
const HYDROSTATIC: f64 = G0 * M0 / R_STAR;

/// One layer of the standard: its base and the state there.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Layer {
    /// Base H_b \[m, geopotential\].
    H_b: f64,
    /// Lapse rate L_b \[K/m\].
    L: f64,
    /// Temperature T_b \[K\] and pressure p_b \[Pa\] at the base.
    T_b: f64,
    p_b: f64,
}

impl Layer {
    /// Molecular-scale temperature \[K\] and pressure \[Pa\] at geopotential `H` \[m\].
    fn T_p(&self, H: f64) -> (f64, f64) {
        let T = self.T_b + self.L * (H - self.H_b);
        let p = if self.L == 0.0 {
            self.p_b * (-HYDROSTATIC * (H - self.H_b) / self.T_b).exp()
        } else {
            // (T_b/T)^(g0·M0/(R*·L)) as exp(e·ln): the same to a few ulps, at half the
            // cost of powf, in what a descent evaluates most
            self.p_b * (HYDROSTATIC / self.L * (self.T_b / T).ln()).exp()
        };
        (T, p)
    }
}

/// The standard's layers, each base's temperature and pressure from the one below (worked
/// out once per process).
fn layers() -> &'static [Layer; MAX_LAYERS] {
    static LAYERS76: std::sync::OnceLock<[Layer; MAX_LAYERS]> = std::sync::OnceLock::new();
    LAYERS76.get_or_init(chained)
}

fn chained() -> [Layer; MAX_LAYERS] {
    let mut out = [Layer {
        H_b: 0.0,
        L: LAYERS[0].1,
        T_b: T0,
        p_b: P0,
    }; MAX_LAYERS];
    for b in 1..MAX_LAYERS {
        let (H_b, L) = LAYERS[b];
        let (T_b, p_b) = out[b - 1].T_p(H_b);
        out[b] = Layer { H_b, L, T_b, p_b };
    }
    out
}

/// Geopotential altitude H \[m\] of the geometric altitude `z` \[m\] above sea level.
pub fn geopotential(z: f64) -> f64 {
    R0 * z / (R0 + z)
}

/// Geometric altitude z \[m\] above sea level of the geopotential altitude `H` \[m\].
pub fn geometric(H: f64) -> f64 {
    R0 * H / (R0 - H)
}

/// The air's density as a function of the altitude h above the ground.
#[allow(non_snake_case)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Atmosphere {
    /// ρ = `rho` \[kg/m3\] at every altitude (the paper's).
    Constant { rho: f64 },
    /// The U.S. Standard Atmosphere 1976, the ground `h_ground` \[m\] above sea level, the
    /// temperature offset `dT` \[K\].
    Us76 { h_ground: f64, dT: f64 },
}

/// The hottest and coldest days the offset may describe \[K\] (the coldest layer, 186.9 K
/// at 86 km, stays above 36.9 K).
pub const DT_RANGE: (f64, f64) = (-150.0, 150.0);

#[allow(non_snake_case)]
impl Atmosphere {
    /// A constant density `rho` \[kg/m3\] (> 0), named `name` in messages.
    pub fn constant(name: &'static str, rho: f64) -> Result<Atmosphere, ParamError> {
        Ok(Atmosphere::Constant {
            rho: positive(name, rho)?,
        })
    }

    /// The standard with the ground `h_ground` \[m\] above sea level (within the standard's
    /// range) and the offset `dT` \[K\] (within [`DT_RANGE`]).
    pub fn us76(h_ground: f64, dT: f64) -> Result<Atmosphere, ParamError> {
        let what = "the U.S. Standard Atmosphere 1976's altitudes";
        within("h_ground", h_ground, Z_MIN, Z_MAX, what)?;
        within("dT", dT, DT_RANGE.0, DT_RANGE.1, "a day's offset")?;
        Ok(Atmosphere::Us76 { h_ground, dT })
    }

    /// The highest altitude above the ground \[m\] the model covers (infinite for a constant
    /// density).
    pub fn h_max(&self) -> f64 {
        match self {
            Atmosphere::Constant { .. } => f64::INFINITY,
            Atmosphere::Us76 { h_ground, .. } => Z_MAX - h_ground,
        }
    }

    /// The layer that holds the altitude `h` \[m\] above the ground: the number of
    /// [`Atmosphere::kinks`] at or below it (so a base belongs to the layer above it);
    /// always 0 for a constant density.
    pub fn layer(&self, h: f64) -> usize {
        self.kinks().take_while(|&k| k <= h).count()
    }

    /// The altitudes above the ground \[m\] of the layer bases above the first (the kinks of
    /// ρ(h)), lowest first; none for a constant density.
    pub fn kinks(&self) -> impl Iterator<Item = f64> + '_ {
        let (h_ground, n) = match self {
            Atmosphere::Constant { .. } => (0.0, 1),
            Atmosphere::Us76 { h_ground, .. } => (*h_ground, MAX_LAYERS),
        };
        LAYERS[1..n]
            .iter()
            .map(move |&(H_b, _)| geometric(H_b) - h_ground)
    }

    /// ρ \[kg/m3\] at the altitude `h` \[m\] above the ground by layer `b`'s formula (extended
    /// beyond the layer's bounds).
    pub fn rho_in(&self, b: usize, h: f64) -> f64 {
        self.rho_slope_in(b, h).0
    }

    /// ρ \[kg/m3\] and dρ/dh \[kg/m4\] at `h` \[m\] by layer `b`'s formula. With H the
    /// geopotential: dp/dH = -g0·M0·p/(R*·T) (hydrostatic), dT/dH = L_b, dH/dz = (r0/(r0 +
    /// z))², so dρ/dh = ρ·(-g0·M0/(R*·T) - L_b/(T + dT))·(r0/(r0 + z))².
    pub fn rho_slope_in(&self, b: usize, h: f64) -> (f64, f64) {
        match self {
            Atmosphere::Constant { rho } => (*rho, 0.0),
            Atmosphere::Us76 { h_ground, dT } => {
                let z = h_ground + h;
                let H = geopotential(z);
                let l = &layers()[b];
                let (T, p) = l.T_p(H);
                let rho = p * M0 / (R_STAR * (T + dT));
                let dH_dz = (R0 / (R0 + z)).powi(2);
                (rho, rho * (-HYDROSTATIC / T - l.L / (T + dT)) * dH_dz)
            }
        }
    }

    /// ρ \[kg/m3\] at the altitude `h` \[m\] above the ground.
    pub fn rho(&self, h: f64) -> f64 {
        self.rho_in(self.layer(h), h)
    }
}

#[cfg(test)]
mod tests;
