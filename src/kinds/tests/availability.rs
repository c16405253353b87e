use super::*;
use crate::models::availability::Scatter;
use crate::models::short_term::Spreading;
use crate::models::test_ships as ships;

/// A small case of its own (a length no other test uses, so that no other test shares it).
fn case(lpp: f64, speed_kn: f64) -> AvailabilityCase {
    AvailabilityCase {
        ship: ships::ship([lpp, 17.1, 2.7, 0.4, 0.72, 2.0, 6.0], |p| {
            p.roll_added_damping = 2.0;
            p.pitch_damping = 0.5;
        }),
        speed_kn,
        shape: SpectrumShape::new(1.0).unwrap(),
        spreading: Spreading::LongCrested,
        include_gravity: false,
        scatter: Scatter {
            hs: vec![1.5, 2.5],
            tz: vec![5.5, 7.5],
            p: vec![vec![0.3, 0.3], vec![0.2, 0.2]],
        },
        incidence: vec![(150.0, 0.5), (90.0, 0.5)],
        locations: vec![Location {
            kind: LocationKind::Vertical,
            x_m: 30.0,
            y: 0.0,
            z_rel: 0.0,
        }],
        criterion: Criterion {
            reference_period: 300.0,
            max_horizontal: 0.2 * G,
            max_vertical: 0.3 * G,
        },
        modes: [
            Damping {
                roll_added: 1.0,
                pitch: 0.0,
            },
            Damping {
                roll_added: 2.0,
                pitch: 0.5,
            },
        ],
        fold_mirror: true,
    }
}

#[test]
fn a_case_the_model_sees_unchanged_is_evaluated_once() {
    let base = case(87.123, 38.0);
    let direct = base.evaluate().unwrap();
    let (first, shared) = evaluate_shared(&base);
    assert_eq!(first.unwrap(), direct);
    assert!(!shared, "the first evaluation is the run's own");
    // the selected mode's damping on the ship (active_stabilisation) changes nothing the
    // model uses: the evaluation is shared, and equal to a direct one
    let mut stabilised = base.clone();
    stabilised.ship = base.ship.with_damping(1.0, 0.0).unwrap();
    let (again, shared) = evaluate_shared(&stabilised);
    assert!(shared);
    assert_eq!(again.unwrap(), stabilised.evaluate().unwrap());
    // another speed is another case
    let faster = case(87.123, 30.0);
    let (other, shared) = evaluate_shared(&faster);
    assert!(!shared);
    assert_eq!(other.unwrap(), faster.evaluate().unwrap());
}

#[test]
fn runs_asking_at_once_share_one_evaluation() {
    use rayon::prelude::*;
    // eight runs of one case at the same time, on the pool and on this thread: one
    // evaluates, the others wait (pool threads helping with the pool's work) and get the same
    let c = case(91.456, 35.0);
    let runs: Vec<(Result<Computed, ModelError>, bool)> = (0..8)
        .into_par_iter()
        .map(|_| evaluate_shared(&c))
        .collect();
    let direct = c.evaluate().unwrap();
    assert_eq!(runs.iter().filter(|(_, shared)| !shared).count(), 1);
    for (r, _) in runs {
        assert_eq!(r.unwrap(), direct);
    }
}
