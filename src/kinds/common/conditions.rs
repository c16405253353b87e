//! The operating-condition lists two kinds share: the speed distribution (`Speeds`) and
//! the heading distribution (`Headings`), each column declared once (capsize risk and
//! operability read them; neither kind imports the other for them).

use crate::kinds::driver::sheet_spec::{self, Example as X, List, ANY, NONNEG};

/// The columns of the list `SPEEDS`, each declared once.
#[rustfmt::skip]
pub(crate) mod speeds {
    use super::*;
    use crate::kinds::driver::sheet_spec::{col, Column};
    pub const SPEED_KN: Column = col("speed_kn", NONNEG, true, "kn").plausible(0.0, 80.0);
    pub const PROBABILITY: Column = col("probability", ANY, true, "probability or count");
}

pub(crate) const SPEEDS: List = List {
    columns: &[speeds::SPEED_KN, speeds::PROBABILITY],
    unique: &[],
    examples: &[
        // counts (normalised when read): equal thirds, without 0.3333333333333333 in a cell
        &[X::Num(10.0), X::Num(1.0)],
        &[X::Num(17.0), X::Num(1.0)],
        &[X::Num(24.0), X::Num(1.0)],
    ],
};

const HEADING_EXAMPLES: [[X; 2]; 13] = {
    let mut out = [[X::Empty; 2]; 13];
    let mut i = 0;
    while i < 13 {
        // counts: the ends (following and head seas) half the others, as for a heading
        // distribution uniform over 0–360° folded onto 0–180°
        let p = if i == 0 || i == 12 { 1.0 } else { 2.0 };
        out[i] = [X::Num(15.0 * i as f64), X::Num(p)];
        i += 1;
    }
    out
};
const HEADING_REFS: [&[X]; 13] = sheet_spec::example_refs(&HEADING_EXAMPLES);

/// The columns of the list `HEADINGS`, each declared once.
#[rustfmt::skip]
pub(crate) mod headings {
    use super::*;
    use crate::kinds::driver::sheet_spec::{col, Column};
    pub const HEADING_DEG: Column = col("heading_deg", ANY, true, "deg: 0 following, 90 beam from starboard, 180 head");
    pub const PROBABILITY: Column = col("probability", ANY, true, "probability or count");
}

pub(crate) const HEADINGS: List = List {
    columns: &[headings::HEADING_DEG, headings::PROBABILITY],
    unique: &[],
    examples: &HEADING_REFS,
};
