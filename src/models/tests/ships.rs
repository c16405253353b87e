//! Ship fixtures shared by the model tests: the principal dimensions, with every other
//! particular at its default (IMO roll period, δ = 0.4, μ_r = 1, no pitch stabilisation,
//! full Smith factor, full roll model).

use crate::models::cfe::{RollModel, Ship, ShipParticulars, SmithFactor};

/// Particulars from [Lpp, B0, T, C_B, C_WP, GM, KG] and the defaults, changed by `edit`.
pub fn particulars(dims: [f64; 7], edit: impl FnOnce(&mut ShipParticulars)) -> ShipParticulars {
    let [lpp, breadth, draught, block_coefficient, waterplane_coefficient, gm, kg] = dims;
    let mut p = ShipParticulars {
        lpp,
        breadth,
        draught,
        block_coefficient,
        waterplane_coefficient,
        gm,
        kg,
        roll_period: 0.0,
        roll_split: 0.4,
        roll_added_damping: 1.0,
        pitch_damping: 0.0,
        smith_factor: SmithFactor::Full,
        roll_model: RollModel::Full,
        effective_wave_slope: None,
        lcg: None,
    };
    edit(&mut p);
    p
}

/// The ship of [`particulars`].
pub fn ship(dims: [f64; 7], edit: impl FnOnce(&mut ShipParticulars)) -> Ship {
    Ship::new(particulars(dims, edit)).unwrap()
}
