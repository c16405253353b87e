//! `seakeep schema` is the committed `docs/schema/result.schema.json`, and the JSON document
//! of every worked example (and an error document) validates against it.

mod common;

fn schema() -> serde_json::Value {
    let (code, out, err) = common::run(&["schema"]);
    assert_eq!(code, 0, "{err}");
    serde_json::from_str(&out).expect("the schema is JSON")
}

#[test]
fn the_committed_schema_is_what_seakeep_prints() {
    let committed: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(common::root().join("docs/schema/result.schema.json"))
            .expect("docs/schema/result.schema.json"),
    )
    .expect("parses");
    assert_eq!(
        schema(),
        committed,
        "regenerate with `seakeep schema > docs/schema/result.schema.json`"
    );
}

fn validate(validator: &jsonschema::Validator, doc: &serde_json::Value, what: &str) {
    let errors: Vec<String> = validator
        .iter_errors(doc)
        .take(10)
        .map(|e| format!("{} at {}", e, e.instance_path))
        .collect();
    assert!(errors.is_empty(), "{what}:\n{}", errors.join("\n"));
}

#[test]
fn every_worked_example_and_an_error_document_validate() {
    let validator = jsonschema::validator_for(&schema()).expect("a valid draft 2020-12 schema");
    let dir = tempfile::tempdir().expect("tmp");
    for path in common::examples() {
        let doc = common::document_of(&path, &[]);
        validate(&validator, &doc, &path.display().to_string());
    }
    // an error document
    let bad = dir.path().join("bad.xlsx");
    std::fs::write(&bad, b"not a workbook").expect("write");
    let json = dir.path().join("e.json");
    let (code, _, _) = common::run(&[
        "check",
        bad.to_str().expect("utf8"),
        "--json",
        json.to_str().expect("utf8"),
    ]);
    assert_eq!(code, 2);
    let doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).expect("json")).expect("parse");
    validate(&validator, &doc, "the error document");
    // and the schema rejects what it must: a result document without its tables
    let mut broken = doc.clone();
    broken["ok"] = serde_json::json!(true);
    assert!(
        !validator.is_valid(&broken),
        "an ok document needs its results and tables"
    );
}

#[test]
fn the_input_schema_is_committed_and_every_inputs_echo_validates_against_it() {
    let (code, out, err) = common::run(&["schema", "--input"]);
    assert_eq!(code, 0, "{err}");
    let schema: serde_json::Value = serde_json::from_str(&out).expect("JSON");
    let committed: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(common::root().join("docs/schema/input.schema.json"))
            .expect("docs/schema/input.schema.json"),
    )
    .expect("parses");
    assert_eq!(
        schema, committed,
        "regenerate with `seakeep schema --input > docs/schema/input.schema.json`"
    );
    let validator = jsonschema::validator_for(&schema).expect("a valid draft 2020-12 schema");
    for path in common::examples() {
        let doc = common::document_of(&path, &[]);
        validate(&validator, &doc["inputs"], &path.display().to_string());
    }
    // a document of an unknown kind does not validate
    let bad = serde_json::json!({ "kind": "long-range", "sheets": {} });
    assert!(!validator.is_valid(&bad));
}
