use super::*;

fn roundtrip<T: Word + PartialEq + std::fmt::Debug>() {
    assert_eq!(T::WORDS.len(), T::VALUES.len());
    for (w, v) in T::WORDS.iter().zip(T::VALUES) {
        assert_eq!(T::from_word(w), Some(*v), "{w}");
    }
    assert_eq!(T::from_word("no such word"), None);
}

#[test]
fn every_word_maps_to_its_value_and_back() {
    roundtrip::<Spreading>();
    roundtrip::<SmithFactor>();
    roundtrip::<RollModel>();
    roundtrip::<LocationKind>();
    roundtrip::<PhaseConvention>();
    roundtrip::<PeakBasis>();
    roundtrip::<crate::kinds::common::simulator::SeawayKind>();
    roundtrip::<crate::kinds::capsize_risk::SamplesSource>();
    roundtrip::<crate::models::hydrostatics::TrimMode>();
}

#[test]
fn every_schema_word_list_is_a_word_type() {
    use crate::kinds::driver::sheet_spec::{Content, Row, Ty};
    let typed: &[&[&str]] = &[
        Spreading::WORDS,
        SmithFactor::WORDS,
        RollModel::WORDS,
        LocationKind::WORDS,
        PhaseConvention::WORDS,
        PeakBasis::WORDS,
        crate::kinds::capsize_risk::GumbelFit::WORDS,
        crate::kinds::operability::StatisticWord::WORDS,
        crate::kinds::common::simulator::SeawayKind::WORDS,
        crate::kinds::capsize_risk::SamplesSource::WORDS,
        crate::models::hydrostatics::TrimMode::WORDS,
    ];
    for k in crate::kinds::KINDS {
        for spec in k.sheets() {
            let mut tys = Vec::new();
            let (rows, list): (&[Row], _) = match spec.content {
                Content::Params(rows, list) => (rows, list),
                Content::ParamsMatrix(rows, _) => (rows, None),
                Content::List(l) => (&[], Some(l)),
                Content::Matrix(_) | Content::Formulas => (&[], None),
            };
            for r in rows {
                if let Row::Param(p) = r {
                    tys.push((p.key, p.ty));
                }
            }
            if let Some(l) = list {
                tys.extend(l.columns.iter().map(|c| (c.key, c.ty)));
            }
            for (key, ty) in tys {
                if let Ty::Word(w) = ty {
                    assert!(
                        typed.iter().any(|t| std::ptr::eq(*t, w) || *t == w),
                        "{}: '{key}' lists words {w:?} that no Word type reads",
                        k.name()
                    );
                }
            }
        }
    }
}
