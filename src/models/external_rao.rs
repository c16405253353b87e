//! External RAO tables from a panel or strip-theory code, in place of the closed-form motions
//! (docs/WORKBOOKS.md §4): heave, pitch and roll per metre of wave amplitude at a reference point,
//! with phases relative to the wave crest at that point, moved to midship on the centreline by
//! rigid-body kinematics (docs/models/responses.md §1) and interpolated linearly in ω as complex
//! numbers (real and imaginary parts, never amplitude and wrapped phase).

use super::{ModelError, Quantity, G};
use num_complex::Complex64;

/// How the table's phases are counted.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PhaseConvention {
    /// A positive phase is a lead on the wave crest (H = A e^{iφ}; seakeep's own convention).
    Lead,
    /// A positive phase is a lag behind the wave crest (H = A e^{−iφ}).
    Lag,
}

impl PhaseConvention {
    /// The complex RAO of an amplitude and a phase in degrees \[S\] (docs/CONTRACT.md §3: seakeep's phases
    /// lead; docs/WORKBOOKS.md §4: a table declares lead or lag).
    ///
    /// # Formula
    /// ```text
    /// lead: H = A e^(iφ);   lag: H = A e^(−iφ)
    /// ```
    pub fn complex(self, amplitude: f64, phase_deg: f64) -> Complex64 {
        let phi = phase_deg.to_radians();
        let phi = match self {
            PhaseConvention::Lead => phi,
            PhaseConvention::Lag => -phi,
        };
        Complex64::from_polar(amplitude, phi)
    }
}

/// The reference point of a table, in model coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reference {
    /// x − Lpp/2, m.
    pub x_m: f64,
    /// y, m (to port).
    pub y: f64,
}

/// Heave (m/m), pitch (rad/m) and roll (rad/m) at one frequency.
pub type Motions = [Complex64; 3];

/// Moves RAOs given at `r` with phases relative to the crest at `r` to midship on the
/// centreline with phases relative to the crest at midship \[R\] (docs/models/responses.md §1, §2):
/// the phases are shifted by the wave phase at `r`, e^{−ik(x_r cos μ + y_r sin μ)}, and the
/// vertical motion of `r`, H_w + x_r H_θ + y_r H_φ, gives the heave at midship.
///
/// # Formula
/// ```text
/// H_θ, H_φ ← H_θ(r), H_φ(r) · e^(−ik(x_r cos μ + y_r sin μ)),
/// H_w ← H_w(r) e^(−ik(x_r cos μ + y_r sin μ)) − x_r H_θ − y_r H_φ
/// ```
pub fn to_midship(h: Motions, k: f64, cos_mu: f64, sin_mu: f64, r: Reference) -> Motions {
    let shift = Complex64::from_polar(1.0, -k * (r.x_m * cos_mu + r.y * sin_mu));
    let [w, p, q] = h.map(|z| z * shift);
    [w - p * r.x_m - q * r.y, p, q]
}

/// The inverse of [`to_midship`]: RAOs at midship, phases on the midship crest, to the point
/// `r` with phases on the crest at `r`.
pub fn from_midship(h: Motions, k: f64, cos_mu: f64, sin_mu: f64, r: Reference) -> Motions {
    let [w, p, q] = h;
    let at_r = [w + p * r.x_m + q * r.y, p, q];
    let shift = Complex64::from_polar(1.0, k * (r.x_m * cos_mu + r.y * sin_mu));
    at_r.map(|z| z * shift)
}

/// One speed and heading of an external table, as given (reference point, its own crest,
/// lead convention, radians).
#[derive(Debug, Clone, PartialEq)]
pub struct RaoTable {
    /// Speed, kn.
    pub speed_kn: f64,
    /// Heading, deg in [0, 360).
    pub heading_deg: f64,
    /// Wave frequencies, rad/s, strictly increasing.
    pub omega: Vec<f64>,
    /// Heave, pitch and roll at each frequency.
    pub motions: Vec<Motions>,
}

/// Where a frequency fell relative to a table.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Coverage {
    /// Some frequency lay below the first row (the first row was held).
    pub below: bool,
    /// Some frequency lay above the last row (the RAO was set to 0).
    pub above: bool,
}

impl RaoTable {
    /// A validated table.
    ///
    /// # Errors
    /// Fewer than two rows, lengths that differ, a non-finite value, a frequency that is not
    /// positive, or a frequency column that does not strictly increase (named by row index).
    pub fn new(
        speed_kn: f64,
        heading_deg: f64,
        omega: Vec<f64>,
        motions: Vec<Motions>,
    ) -> Result<Self, ModelError> {
        if omega.len() != motions.len() {
            return Err(ModelError::new(
                Quantity::Omega,
                "the frequency and RAO columns differ in length",
            ));
        }
        if omega.len() < 2 {
            return Err(ModelError::new(
                Quantity::Omega,
                format!(
                    "speed {speed_kn} kn, heading {heading_deg}°: at least two frequencies are needed"
                ),
            ));
        }
        for (i, w) in omega.iter().enumerate() {
            if !(w.is_finite() && *w > 0.0) {
                return Err(ModelError::new(
                    Quantity::Omega,
                    format!("row {i}: frequency must be positive, found {w}"),
                ));
            }
            if i > 0 && *w <= omega[i - 1] {
                return Err(ModelError::new(
                    Quantity::Omega,
                    format!(
                        "row {i}: frequencies must increase strictly ({} then {w})",
                        omega[i - 1]
                    ),
                ));
            }
        }
        if motions
            .iter()
            .flatten()
            .any(|z| !(z.re.is_finite() && z.im.is_finite()))
        {
            return Err(ModelError::new(Quantity::Rao, "non-finite RAO value"));
        }
        Ok(Self {
            speed_kn,
            heading_deg: heading_deg.rem_euclid(360.0),
            omega,
            motions,
        })
    }

    /// The RAOs at ω by linear interpolation of the complex values (real and imaginary parts);
    /// below the first row the first row is held, above the last the RAOs are 0
    /// (docs/WORKBOOKS.md §4).
    pub fn at(&self, omega: f64, coverage: &mut Coverage) -> Motions {
        let n = self.omega.len();
        if omega <= self.omega[0] {
            if omega < self.omega[0] {
                coverage.below = true;
            }
            return self.motions[0];
        }
        if omega > self.omega[n - 1] {
            coverage.above = true;
            return [Complex64::new(0.0, 0.0); 3];
        }
        // The interval [ω_i, ω_{i+1}] holding ω (ω_0 < ω ≤ ω_{n−1}).
        let i = self
            .omega
            .partition_point(|w| *w < omega)
            .saturating_sub(1)
            .min(n - 2);
        let (w0, w1) = (self.omega[i], self.omega[i + 1]);
        let t = (omega - w0) / (w1 - w0);
        let (a, b) = (self.motions[i], self.motions[i + 1]);
        [0, 1, 2].map(|j| a[j] + (b[j] - a[j]) * t)
    }
}

/// A whole external table: one [`RaoTable`] per (speed, heading), the reference point and
/// which phases were given.
#[derive(Debug, Clone, PartialEq)]
pub struct ExternalRaos {
    /// The tables.
    pub tables: Vec<RaoTable>,
    /// The reference point of the rotations.
    pub reference: Reference,
    /// Whether the heave, pitch and roll phases were given (amplitudes only otherwise).
    pub phases: [bool; 3],
}

/// Speeds (kn) and headings (deg) are matched to 1e-9.
const MATCH: f64 = 1e-9;

impl ExternalRaos {
    /// The table of a speed and heading, if given.
    pub fn table(&self, speed_kn: f64, heading_deg: f64) -> Option<&RaoTable> {
        let h = heading_deg.rem_euclid(360.0);
        self.tables.iter().find(|t| {
            let dh = (t.heading_deg - h).abs();
            (t.speed_kn - speed_kn).abs() <= MATCH && (dh <= MATCH || (360.0 - dh) <= MATCH)
        })
    }

    /// RAOs at midship/centreline (phases on the midship crest) at wave frequency ω for the
    /// table `t`: interpolated as given, then moved by [`to_midship`].
    pub fn midship(
        &self,
        t: &RaoTable,
        omega: f64,
        cos_mu: f64,
        sin_mu: f64,
        coverage: &mut Coverage,
    ) -> Motions {
        let h = t.at(omega, coverage);
        to_midship(h, omega * omega / G, cos_mu, sin_mu, self.reference)
    }
}

#[cfg(test)]
#[path = "tests/external_rao.rs"]
mod tests;
