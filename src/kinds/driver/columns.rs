//! What each result-table column means: its unit (by the suffix rule, [`super::units`]) and a
//! description, for the `units` and `descriptions` of every table in the result document
//! (docs/CONTRACT.md §3).
//!
//! A column name means the same in every table and kind (`hs_m` is always the significant wave
//! height of the row's sea state), so the meanings are kept here once, by name, in [`COLUMNS`].
//! The columns of the `variants` comparison are named after the variants and described from
//! them ([`of_table`]). A test runs every worked example and every template and fails on a
//! column with no description here.

use super::types::{TCell, Table};

/// Column name → description, in alphabetical order (a test keeps it sorted and unique).
pub const COLUMNS: &[(&str, &str)] = &[
    ("a_deg", "location parameter a of the Gumbel distribution fitted to the condition's roll maxima"),
    ("acc_horizontal_max_g", "most probable largest horizontal acceleration in the reference period (longitudinal and transverse combined)"),
    ("acc_longitudinal_max_g", "most probable largest longitudinal acceleration in the reference period"),
    ("acc_transverse_max_g", "most probable largest transverse acceleration in the reference period (gravity component of roll included)"),
    ("acc_vertical_max_g", "most probable largest vertical acceleration in the reference period"),
    ("acc_vertical_rms_g", "RMS vertical acceleration"),
    ("availability", "share of the time the acceleration limits hold (probability-weighted over the sea states)"),
    ("awp_m2", "waterplane area"),
    ("b_deg", "scale parameter b of the Gumbel distribution fitted to the condition's roll maxima"),
    ("bm_m", "transverse metacentric radius BM = I_T / ∇"),
    ("bml_m", "longitudinal metacentric radius BM_L = I_L / ∇"),
    ("breadth_m", "waterline breadth"),
    ("capsize_time_s", "time of capsize (the roll passing the capsize angle); empty when the realisation did not capsize"),
    ("capsized", "whether the realisation capsized (the roll passed the capsize angle)"),
    ("capsizes", "number of realisations that capsized"),
    ("case", "row of the `Waves for GZ` sheet the wave comes from"),
    ("cb", "block coefficient C_B = ∇ / (L B T)"),
    ("cm", "midship-section coefficient C_M"),
    ("condition", "row number of the condition (1 = the first of the `Conditions` sheet)"),
    ("cp", "prismatic coefficient C_P = C_B / C_M"),
    ("crest_x_m", "position of the wave crest, from the aft perpendicular"),
    ("criterion", "the criterion's key (operability criteria: the response and the location)"),
    ("cwp", "waterplane-area coefficient C_WP = A_WP / (L B)"),
    ("deck_wetness_in_period", "expected number of deck wetnesses in the reference period"),
    ("deck_wetness_per_hour", "deck wetnesses per hour (relative motion exceeding the freeboard)"),
    ("description", "the criterion in words with its unit"),
    ("displacement_t", "displacement (mass) in sea water"),
    ("draught_m", "draught at the reference point"),
    ("emergence_per_hour", "keel emergences per hour (relative motion exceeding the draught at the point)"),
    ("eta_m", "wave elevation the wave maker generates"),
    ("eta_mid_m", "wave elevation at midship (without the start-up ramp)"),
    ("eta_probe_m", "wave elevation at the wave probe"),
    ("fit", "how the roll maxima were fitted: gumbel, empirical (share of maxima at or beyond the capsize angle) or none"),
    ("governing_criterion", "the criterion that limits Hs first; empty when none limits it within the scatter diagram"),
    ("gz_calm_m", "righting arm in calm water"),
    ("gz_crest_m", "righting arm with a wave crest at midship"),
    ("gz_m", "righting arm GZ"),
    ("gz_trough_m", "righting arm with a wave trough at midship"),
    ("heading_deg", "wave heading μ (0° following, 90° beam seas from starboard, 180° head seas)"),
    ("heave_amp_m_m", "heave RAO amplitude, per metre of wave amplitude"),
    ("heave_phase_deg", "heave RAO phase, a lead positive, relative to the crest at midship"),
    ("heel_deg", "heel angle"),
    ("horizontal_acc_g", "horizontal acceleration at the governing location (RMS or most probable largest, as the class criterion states)"),
    ("hs_lim_m", "largest significant wave height at which every criterion of the mission holds; empty when no criterion limits it within the scatter diagram"),
    ("hs_m", "significant wave height of the sea state"),
    ("il_m4", "longitudinal second moment of the waterplane about its centre of flotation"),
    ("it_m4", "transverse second moment of the waterplane about the centreline"),
    ("kb_m", "height of the centre of buoyancy above the baseline"),
    ("km_m", "height of the transverse metacentre above the baseline"),
    ("kn_m", "cross-curve lever KN (the righting arm about the keel point)"),
    ("lcb_m", "longitudinal centre of buoyancy, from the aft perpendicular"),
    ("lcf_m", "longitudinal centre of flotation, from the aft perpendicular"),
    ("lfe_rms_g", "RMS lateral force estimator (the lateral acceleration that tips a standing person)"),
    ("longitudinal_acc_m_s2_m", "longitudinal acceleration RAO at the point, per metre of wave amplitude"),
    ("longitudinal_amp_m_m", "longitudinal motion RAO at the point, per metre of wave amplitude"),
    ("max_3h_mnm", "most probable largest vertical bending moment in three hours of the check sea state"),
    ("max_roll_deg", "largest roll angle of the realisation"),
    ("mct1cm_t_m_cm", "moment to change trim one centimetre"),
    ("mean_deg", "mean of the Gumbel distribution fitted to the roll maxima"),
    ("mii_per_hour", "motion-induced interruptions per hour"),
    ("mii_per_minute", "motion-induced interruptions per minute"),
    ("mission", "the mission's name"),
    ("moment_mnm", "roll excitation moment of the wave"),
    ("msi_pct", "motion sickness incidence: share of unadapted people who vomit within the exposure time"),
    ("n", "number of roll maxima (samples) of the condition"),
    ("name", "the location's name"),
    ("omega_e_rad_s", "encounter frequency ω_e = ω − ω² U cos μ / g"),
    ("omega_rad_s", "wave frequency ω"),
    ("operability_pct", "share of the time every criterion of the mission holds"),
    ("p_capsize", "probability of capsize in the exposure time, per condition (in a marginal table: weighted over its conditions)"),
    ("p_capsize_sd", "standard deviation of the capsize probability estimate"),
    ("p_given_capsize", "share of the total capsize probability that comes from the row's conditions"),
    ("p_max", "probability that the largest bending moment of the operational life exceeds the level"),
    ("pass", "whether the governing acceleration is within its limit"),
    ("period_s", "the sea state's period (Tz or Tp, as the scatter diagram states)"),
    ("pitch_amp_deg_m", "pitch RAO amplitude, per metre of wave amplitude"),
    ("pitch_over_k", "pitch RAO amplitude over the wave slope amplitude k (rad per rad)"),
    ("pitch_phase_deg", "pitch RAO phase, a lead positive, relative to the crest at midship"),
    ("pitch_stabilised_amp_deg_m", "pitch RAO amplitude with active stabilisation, per metre of wave amplitude"),
    ("probability", "probability of the row's conditions in the operating profile"),
    ("q_annual", "probability per year that the roll exceeds the angle"),
    ("q_conditional_at_peak", "probability that a peak of the row's sea states exceeds the level of the peak bending moment"),
    ("q_exposure", "probability that the roll exceeds the angle in the exposure time"),
    ("q_hog", "probability that a hogging peak exceeds the level (with the hog/sag non-linearity)"),
    ("q_linear", "probability that a peak of the linear bending moment exceeds the level (all sea states)"),
    ("q_sag", "probability that a sagging peak exceeds the level (with the hog/sag non-linearity)"),
    ("q_weibull", "the Weibull distribution fitted to q_linear, at the level"),
    ("q_whipping", "probability that a peak with whipping added exceeds the level"),
    ("ratio_to_limit", "governing acceleration over its limit (1 or more fails)"),
    ("realisation", "number of the realisation (random phases) within the condition"),
    ("realisations", "number of realisations simulated"),
    ("relative_motion_m_m", "vertical motion of the point relative to the wave, per metre of wave amplitude"),
    ("relative_motion_max_m", "most probable largest relative motion in the reference period"),
    ("relative_velocity_m_s_m", "vertical velocity of the point relative to the wave, per metre of wave amplitude"),
    ("relative_velocity_max_m_s", "most probable largest relative velocity in the reference period"),
    ("roll_amp_deg_m", "roll RAO amplitude, per metre of wave amplitude"),
    ("roll_cycles", "number of roll cycles in the realisation"),
    ("roll_deg", "roll angle (time series: the simulated roll; exceedance: the level)"),
    ("roll_max_deg", "largest roll angle of the realisation"),
    ("roll_max_largest_deg", "largest roll angle of all realisations"),
    ("roll_max_mean_deg", "mean of the realisations' largest roll angles"),
    ("roll_measured_deg", "measured roll angle (the series given)"),
    ("roll_phase_deg", "roll RAO phase, a lead positive, relative to the crest at midship"),
    ("roll_rate_deg_s", "roll rate"),
    ("roll_rms_deg", "RMS roll angle of the simulation"),
    ("roll_rms_linear_deg", "RMS roll of the linearised equation with the same damping (irregular seas)"),
    ("roll_rms_slope_deg", "RMS roll of the short-term kind's wave-slope model (irregular seas)"),
    ("roll_stabilised_amp_deg_m", "roll RAO amplitude with active stabilisation, per metre of wave amplitude"),
    ("s_m2_s", "wave spectral density S(ω)"),
    ("scaled", "whether the condition's maxima were scaled from another condition instead of simulated"),
    ("sd_deg", "standard deviation of the Gumbel distribution fitted to the roll maxima"),
    ("share_of_q_at_peak", "share of the exceedance probability at the peak bending moment that comes from the row's sea states"),
    ("sigma_mnm", "standard deviation of the vertical bending moment in the check sea state"),
    ("slams_in_period", "expected number of slams in the reference period"),
    ("slams_per_hour", "slams per hour (keel emergence with a relative velocity above the threshold)"),
    ("speed_kn", "ship speed"),
    ("steepness", "wave steepness of the sea state, 2π Hs / (g Tp²)"),
    ("time_s", "time from the start of the simulation"),
    ("tp_s", "peak period of the sea state"),
    ("tpc_t_cm", "tonnes per centimetre immersion"),
    ("transverse_acc_m_s2_m", "transverse acceleration RAO at the point, per metre of wave amplitude"),
    ("transverse_amp_m_m", "transverse motion RAO at the point, per metre of wave amplitude"),
    ("trim_m", "trim τ·L_pp: draught forward minus draught aft, bow down positive"),
    ("tz_response_s", "mean zero-crossing period of the bending moment in the check sea state"),
    ("tz_s", "mean zero-crossing period of the sea state"),
    ("vbm_mnm", "vertical bending moment level"),
    ("vbm_mnm_m", "vertical bending moment RAO amidships, per metre of wave amplitude"),
    ("vertical_acc_g", "vertical acceleration at the governing location (RMS or most probable largest, as the class criterion states)"),
    ("vertical_acc_m_s2_m", "vertical acceleration RAO at the point, per metre of wave amplitude"),
    ("vertical_amp_m_m", "vertical motion RAO at the point, per metre of wave amplitude"),
    ("vertical_motion_max_m", "most probable largest vertical motion in the reference period"),
    ("vertical_phase_deg", "vertical motion RAO phase at the point, a lead positive, relative to the crest at midship"),
    ("volume_m3", "displaced volume ∇"),
    ("waterline_m", "height of the waterline above the keel at the reference point (the balance's draught)"),
    ("wave_height_m", "wave height, crest to trough"),
    ("wave_length_m", "wave length"),
    ("x_m", "longitudinal position, from the aft perpendicular, forward positive"),
    ("y_m", "transverse position, from the centreline, to port positive"),
    ("z_m", "vertical position, above the baseline"),
    ("zeta_eff_m", "effective wave elevation at midship (the level the GZ table is read at)"),
];

/// The description of a column named `name`, if [`COLUMNS`] has it.
///
/// ```
/// use seakeep::kinds::driver::columns::description;
/// assert_eq!(description("hs_m"), Some("significant wave height of the sea state"));
/// assert_eq!(description("no_such_column"), None);
/// ```
pub fn description(name: &str) -> Option<&'static str> {
    COLUMNS
        .binary_search_by(|(n, _)| n.cmp(&name))
        .ok()
        .map(|i| COLUMNS[i].1)
}

/// The range a column's values lie in by its name, for the ends of a chart's axis: (0, 1) for
/// a probability, a share of the time or of a total (`probability`, `availability`, `p_…`
/// but a standard deviation, `q_…`, `share_…`), (0, 100) for a percentage (`…_pct`).
///
/// ```
/// use seakeep::kinds::driver::columns::bounds;
/// assert_eq!(bounds("q_annual"), Some((0.0, 1.0)));
/// assert_eq!(bounds("operability_pct"), Some((0.0, 100.0)));
/// assert_eq!(bounds("p_capsize_sd"), None);
/// assert_eq!(bounds("roll_deg"), None);
/// ```
pub fn bounds(name: &str) -> Option<(f64, f64)> {
    let probability = matches!(name, "probability" | "availability")
        || name.starts_with("q_")
        || name.starts_with("share_")
        || (name.starts_with("p_") && !name.ends_with("_sd"));
    if probability {
        Some((0.0, 1.0))
    } else if name.ends_with("_pct") {
        Some((0.0, 100.0))
    } else {
        None
    }
}

/// The unit and the description of each column of `t`, in column order.
///
/// The unit follows the suffix rule ([`super::units::of_name`], `—` for a dimensionless
/// number); a column of text or yes/no values has the unit `""`. `variants` (given name →
/// overrides) describes the columns of the `variants` comparison table, which are named
/// after the variants; their units are the row's (its key's `result_info`), so `""`.
pub fn of_table(t: &Table, variants: &[(String, Vec<(String, TCell)>)]) -> Vec<(String, String)> {
    t.columns
        .iter()
        .enumerate()
        .map(|(i, c)| {
            if t.name == "variants" {
                return (String::new(), variant_column(c, variants));
            }
            let textual = t
                .rows
                .iter()
                .any(|r| matches!(r.get(i), Some(TCell::Text(_) | TCell::Bool(_))))
                && !t
                    .rows
                    .iter()
                    .any(|r| matches!(r.get(i), Some(TCell::Number(_))));
            let unit = if textual {
                ""
            } else {
                super::units::of_name(c)
            };
            let what = description(c).map_or_else(|| format!("column {c}"), str::to_string);
            (unit.to_string(), what)
        })
        .collect()
}

/// The description of a column of the `variants` comparison table.
fn variant_column(c: &str, variants: &[(String, Vec<(String, TCell)>)]) -> String {
    match c {
        "key" => return "the result's key (its unit and meaning in result_info)".into(),
        "base" => return "the result in the base case, in its key's unit".into(),
        _ => {}
    }
    for (name, _) in variants {
        let col = super::variants::column_name(name);
        if c == col {
            return format!("the result in variant '{name}', in its key's unit");
        }
        if c.strip_suffix("_delta") == Some(col.as_str()) {
            return format!("variant '{name}' minus the base case, in the key's unit");
        }
    }
    format!("column {c}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_meanings_are_sorted_unique_and_worded() {
        // `description` searches by halves: the table must stay sorted, one row per name
        for w in COLUMNS.windows(2) {
            assert!(w[0].0 < w[1].0, "{} before {}", w[0].0, w[1].0);
        }
        for (name, what) in COLUMNS {
            assert!(what.len() > 5, "{name}: a description in words");
            assert_eq!(description(name), Some(*what));
        }
    }

    #[test]
    fn a_table_gets_units_by_suffix_and_none_for_text() {
        let t = Table {
            name: "t".into(),
            columns: vec!["hs_m".into(), "fit".into(), "probability".into()],
            rows: vec![vec![
                TCell::Number(1.0),
                TCell::Text("gumbel".into()),
                TCell::Number(0.5),
            ]],
        };
        let m = of_table(&t, &[]);
        assert_eq!(m[0].0, "m");
        assert_eq!(m[1].0, "");
        assert_eq!(m[2].0, "—");
        assert_eq!(m[0].1, "significant wave height of the sea state");
    }

    #[test]
    fn the_variants_columns_are_described_by_the_names_given() {
        let t = Table {
            name: "variants".into(),
            columns: ["key", "base", "gm_plus_20_pct", "gm_plus_20_pct_delta"]
                .map(String::from)
                .to_vec(),
            rows: Vec::new(),
        };
        let m = of_table(&t, &[("GM +20 %".into(), Vec::new())]);
        assert!(m[2].1.contains("'GM +20 %'"), "{}", m[2].1);
        assert!(m[3].1.contains("minus the base"), "{}", m[3].1);
        assert!(m.iter().all(|(u, _)| u.is_empty()));
    }
}
