//! What several kinds share beyond the driver: the ship block of the closed-form kinds and its
//! resolution into a validated ship, and the normalisation of scatter diagrams and
//! probability lists.

pub mod conditions;
pub mod hull;
pub mod keys;
pub mod scatter;
pub mod ship;
pub mod simulator;
