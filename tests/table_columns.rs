//! Every table of every worked example's and every template's result document states each
//! column's unit (by the suffix rule) and what it holds, in words (docs/CONTRACT.md §3).

mod common;

use serde_json::Value;

/// The result documents of the worked examples and of each kind's template as run.
fn documents() -> Vec<(String, Value)> {
    let mut docs: Vec<(String, Value)> = common::examples()
        .into_iter()
        .map(|p| (p.display().to_string(), common::document_of(&p, &[])))
        .collect();
    let dir = tempfile::tempdir().expect("tmp");
    for (kind, book) in common::template_books(dir.path()) {
        docs.push((format!("template {kind}"), common::document_of(&book, &[])));
    }
    docs
}

/// The unit a column's name states, as docs/CONTRACT.md §3 lists the suffixes (most of them,
/// longest first).
fn suffix_unit(name: &str) -> Option<&'static str> {
    [
        ("_m_s2_m", "m/s² per m"),
        ("_m_s_m", "m/s per m"),
        ("_mnm_m", "MN·m per m"),
        ("_t_m_cm", "t·m/cm"),
        ("_t_cm", "t/cm"),
        ("_m_s2", "m/s²"),
        ("_m2_s", "m²·s"),
        ("_deg_s", "deg/s"),
        ("_m_s", "m/s"),
        ("_m3", "m³"),
        ("_m4", "m⁴"),
        ("_m2", "m²"),
        ("_m_m", "m per m"),
        ("_deg_m", "deg per m"),
        ("_rad_s", "rad/s"),
        ("_mnm", "MN·m"),
        ("_deg", "deg"),
        ("_kn", "kn"),
        ("_g", "g"),
        ("_m", "m"),
        ("_s", "s"),
        ("_t", "t"),
    ]
    .iter()
    .find(|(s, _)| name.ends_with(s))
    .map(|(_, u)| *u)
}

#[test]
fn every_table_column_has_its_unit_and_a_description() {
    let mut checked = 0;
    for (what, doc) in documents() {
        let tables = doc["tables"].as_object().expect("tables");
        assert!(!tables.is_empty(), "{what}: tables");
        for (name, t) in tables {
            let columns: Vec<&str> = t["columns"]
                .as_array()
                .expect("columns")
                .iter()
                .map(|c| c.as_str().expect("name"))
                .collect();
            let (units, descriptions) = (&t["units"], &t["descriptions"]);
            let keys = |v: &Value| -> Vec<String> {
                v.as_object()
                    .map(|o| o.keys().cloned().collect())
                    .unwrap_or_default()
            };
            assert_eq!(keys(units), columns, "{what}: {name}.units");
            assert_eq!(keys(descriptions), columns, "{what}: {name}.descriptions");
            for (i, c) in columns.iter().enumerate() {
                let d = descriptions[c].as_str().expect("text");
                assert!(
                    !d.is_empty() && !d.starts_with("column "),
                    "{what}: {name}.{c} has no description ({d:?}): add it to kinds/driver/columns.rs"
                );
                let unit = units[c].as_str().expect("text");
                let rows = t["rows"].as_array().expect("rows");
                let numeric = rows.iter().any(|r| r[i].is_number());
                // a column with no value in any row (not available in this case) keeps the
                // unit its name states
                let empty = rows.iter().all(|r| r[i].is_null());
                if name == "variants" {
                    assert_eq!(
                        unit, "",
                        "{what}: the variants table's rows have their own units"
                    );
                } else if numeric || empty {
                    if let Some(u) = suffix_unit(c) {
                        assert_eq!(unit, u, "{what}: {name}.{c}");
                    } else {
                        assert!(
                            !unit.is_empty(),
                            "{what}: {name}.{c}: a number has a unit or —"
                        );
                    }
                } else {
                    assert_eq!(unit, "", "{what}: {name}.{c} holds no number");
                }
                checked += 1;
            }
        }
    }
    assert!(checked > 500, "{checked} columns checked");
}

#[test]
fn the_variants_are_listed_as_given_with_their_columns() {
    let doc = common::document_of(
        &common::root().join("workbooks/availability_fast_ferry.xlsx"),
        &[],
    );
    let list = doc["variants_list"].as_array().expect("variants_list");
    assert!(list.len() >= 2);
    let columns = doc["tables"]["variants"]["columns"]
        .as_array()
        .expect("variants table")
        .clone();
    for v in list {
        let name = v["name"].as_str().expect("name");
        let column = v["column"].as_str().expect("column");
        assert!(
            columns.contains(&Value::from(column)),
            "{column} in the table"
        );
        assert!(columns.contains(&Value::from(format!("{column}_delta"))));
        assert!(v["overrides"].as_object().is_some_and(|o| !o.is_empty()));
        let d = doc["tables"]["variants"]["descriptions"][column]
            .as_str()
            .expect("description");
        assert!(d.contains(name), "{d} names the variant '{name}'");
    }
    assert!(
        list.iter().any(|v| v["name"] != v["column"]),
        "a name that is not a column name"
    );
}
