use crate::engine::registry::models;

#[test]
fn every_model_a_kind_names_is_registered_and_every_registered_model_is_used() {
    for k in super::KINDS {
        for m in k.models() {
            assert!(
                models().any(|x| x.id() == *m),
                "{} names the unregistered model {m}",
                k.name()
            );
        }
    }
    for m in models() {
        assert!(
            super::KINDS.iter().any(|k| k.models().contains(&m.id())),
            "no kind uses the model {}",
            m.id()
        );
        assert!(
            m.spec().starts_with("docs/models/"),
            "{}: {}",
            m.id(),
            m.spec()
        );
    }
}

#[test]
fn kind_names_and_signatures_are_unique() {
    let kinds = super::KINDS;
    for (i, a) in kinds.iter().enumerate() {
        for b in &kinds[i + 1..] {
            assert_ne!(a.name(), b.name());
            assert!(!a.signature().eq_ignore_ascii_case(b.signature()));
        }
    }
}
