//! The final check of the computed results: a kind whose model returns a NaN or a
//! probability above 1 must not produce a clean run.

use super::*;
use crate::kinds::short_term::ShortTerm;

/// A kind that reads the short-term example's Hs and reports values chosen by `BAD`.
struct Faulty<const BAD: bool>;

struct Hs<const BAD: bool>(f64);

impl<const BAD: bool> Reported for Hs<BAD> {
    const RESULTS: &'static [ResultRow<Self>] = &[
        ResultRow::new("half_hs_m", "half the wave height", "m", Fmt::Real, |o| {
            Some(if BAD { f64::NAN } else { o.0 / 2.0 })
        }),
        ResultRow::new("p", "a probability", "—", Fmt::Probability, |o| {
            Some(if BAD { 1.0 + o.0 } else { 1.0 / (1.0 + o.0) })
        }),
    ];
}

impl<const BAD: bool> Kind for Faulty<BAD> {
    type Input = f64;
    type Output = Hs<BAD>;
    const INFO: KindInfo = <ShortTerm as Kind>::INFO;
    // The example's formulas name short-term results this kind does not have.
    const OWN_FORMULAS: bool = true;

    fn read(ctx: &mut ReadCtx<'_>) -> Result<f64, Vec<Problem>> {
        ctx.num(&crate::kinds::common::keys::HS_M)
    }
    fn compute(hs: &f64, _notes: &mut Notes) -> Result<Hs<BAD>, Vec<Problem>> {
        Ok(Hs(*hs))
    }
    fn report(_input: &f64, _out: &Hs<BAD>) -> Report {
        Report::default()
    }
}

fn example() -> Book {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("workbooks")
        .join("short_term_fast_ferry.xlsx");
    Book::open(&path).expect("the worked example opens")
}

#[test]
fn a_nan_and_a_probability_above_one_are_faults_and_blanked() {
    let out = evaluate::<Faulty<true>>(&example(), &[]).expect("the input is valid");
    assert_eq!(out.faults.len(), 2, "{:?}", out.faults);
    assert!(out.faults[0].contains("'half_hs_m'") && out.faults[0].contains("NaN"));
    assert!(out.faults[1].contains("'p'") && out.faults[1].contains("outside [0, 1]"));
    assert!(out.results.iter().all(|r| r.value.is_none()));
}

#[test]
fn finite_results_and_true_probabilities_are_no_faults() {
    let out = evaluate::<Faulty<false>>(&example(), &[]).expect("the input is valid");
    assert!(out.faults.is_empty(), "{:?}", out.faults);
    assert!(out.results.iter().all(|r| r.value.is_some()));
}

#[test]
fn no_worked_example_has_a_fault() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("workbooks");
    for name in [
        "short_term_fast_ferry.xlsx",
        "availability_fast_ferry.xlsx",
        "long_term_vbm_s175.xlsx",
        "operability_frigate.xlsx",
        "capsize_risk_frigate.xlsx",
    ] {
        let book = Book::open(&dir.join(name)).expect("opens");
        let kind = crate::kinds::detect(&book).expect("a kind");
        let out = kind.run(&book).expect("runs");
        assert!(out.faults.is_empty(), "{name}: {:?}", out.faults);
    }
}

/// A kind with `Faulty<false>`'s results whose Summary headline misspells a result key and
/// names a plugin formula the example does not define.
struct Headlined;

const MISSPELT: &[&str] = &["half_hs"];

impl Kind for Headlined {
    type Input = f64;
    type Output = Hs<false>;
    const INFO: KindInfo = <ShortTerm as Kind>::INFO;
    const OWN_FORMULAS: bool = true;

    fn read(ctx: &mut ReadCtx<'_>) -> Result<f64, Vec<Problem>> {
        ctx.num(&crate::kinds::common::keys::HS_M)
    }
    fn compute(hs: &f64, _notes: &mut Notes) -> Result<Hs<false>, Vec<Problem>> {
        Ok(Hs(*hs))
    }
    fn report(_input: &f64, _out: &Hs<false>) -> Report {
        Report {
            headline: MISSPELT,
            headline_formulas: &["a_formula_the_user_deleted"],
            ..Report::default()
        }
    }
}

#[test]
fn a_headline_key_that_names_no_result_is_a_fault_an_absent_formula_is_not() {
    let out = evaluate::<Headlined>(&example(), &[]).expect("the input is valid");
    assert_eq!(
        out.faults,
        ["the Summary's headline names 'half_hs', which is no result of the kind"]
    );
}
