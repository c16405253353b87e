//! The JSON Schema (draft 2020-12) of the result document that `run --json` and
//! `check --json` write (docs/CONTRACT.md §3), printed by `seakeep schema` and committed as
//! `docs/schema/result.schema.json`.

use serde_json::{json, Value};

/// A cell or value: a number, a string, a boolean, or `null`.
fn scalar(null_means: &str) -> Value {
    json!({ "type": ["number", "string", "boolean", "null"], "description": null_means })
}

/// The schema of the input document (a result document's `inputs`): the kind, its sheets
/// with the parameters entered, list rows, matrix and formulas, and streamed side files.
///
/// ```
/// let s = seakeep::json_schema::input_schema();
/// assert_eq!(s["required"][0], "kind");
/// ```
pub fn input_schema() -> Value {
    json!({
        "type": "object",
        "description": "what the user entered, as entered (parameters read from a cell, list rows, the scatter matrix, formulas, variants; side files replacing a list as that sheet's rows, streamed side files by path): itself a valid input document that reproduces the results",
        "required": ["kind", "sheets"],
        "additionalProperties": false,
        "properties": {
            "kind": { "type": "string" },
            "sheets": {
                "type": "object",
                "additionalProperties": {
                    "type": "object",
                    "description": "a sheet: its parameters by key, rows (list), matrix (scatter diagram) or formulas",
                    "properties": {
                        "rows": { "type": "array", "items": { "type": "object", "additionalProperties": scalar("a blank cell is left out") } },
                        "matrix": {
                            "type": "object",
                            "required": ["hs_m", "p"],
                            "properties": {
                                "hs_m": { "type": "array", "items": { "type": "number" } },
                                "tz_s": { "type": "array", "items": { "type": "number" } },
                                "tp_s": { "type": "array", "items": { "type": "number" } },
                                "p": { "type": "array", "items": { "type": "array", "items": { "type": "number" } } }
                            }
                        },
                        "formulas": {
                            "type": "array",
                            "items": {
                                "type": "object",
                                "required": ["name", "expression", "unit", "description"],
                                "properties": {
                                    "name": { "type": "string" }, "expression": { "type": "string" },
                                    "unit": { "type": "string" }, "description": { "type": "string" }
                                }
                            }
                        }
                    },
                    "additionalProperties": scalar("a parameter as entered")
                }
            },
            "side_files": { "type": "object", "additionalProperties": { "type": "string" } }
        }
    })
}

/// The schema of the result document, version 3, for the kinds named in `kinds`.
///
/// ```
/// let s = seakeep::json_schema::result_schema(&["short-term"]);
/// assert_eq!(s["$schema"], "https://json-schema.org/draft/2020-12/schema");
/// assert_eq!(s["properties"]["schema_version"]["const"], 3);
/// ```
pub fn result_schema(kinds: &[&str]) -> Value {
    let mut kind_enum: Vec<Value> = kinds.iter().map(|k| json!(k)).collect();
    kind_enum.push(Value::Null);
    json!({
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "$id": "urn:seakeep:result-document:3",
        "title": "seakeep result document, version 3",
        "description": "Written by `seakeep run --json` and `seakeep check --json` on exit 0 (ok: true) and exit 2 (ok: false). Units follow the key's suffix (docs/CONTRACT.md §3) and are stated per result in result_info.",
        "type": "object",
        "required": ["seakeep", "kind", "input", "ok", "warnings", "errors"],
        "additionalProperties": false,
        "properties": {
            "seakeep": { "type": "string", "description": "the engine's version" },
            "schema_version": { "const": 3, "description": "3 since 2026-12-25: tables carry units and descriptions; variants_list" },
            "kind": { "enum": kind_enum, "description": "null when the kind could not be detected (an error document)" },
            "input": { "type": "string", "description": "the input file as given" },
            "input_sha256": {
                "type": ["string", "null"],
                "pattern": "^[0-9a-f]{64}$",
                "description": "SHA-256 of the input file; null when it could not be read again"
            },
            "generated_at": { "type": "string", "pattern": "^[0-9]{4}-[0-9]{2}-[0-9]{2}T[0-9]{2}:[0-9]{2}:[0-9]{2}Z$" },
            "ok": { "type": "boolean" },
            "results": {
                "type": "object",
                "description": "every scalar result in the kind's order, then the plugin formulas",
                "additionalProperties": {
                    "type": ["number", "boolean", "null"],
                    "description": "null = not available in this case (the Note column of the Results sheet says why); never NaN or infinity"
                }
            },
            "result_info": {
                "type": "object",
                "additionalProperties": {
                    "type": "object",
                    "required": ["unit", "description", "format"],
                    "additionalProperties": false,
                    "properties": {
                        "unit": { "type": "string", "description": "'—' or '' for dimensionless" },
                        "description": { "type": "string" },
                        "format": { "enum": ["real", "count", "probability", "cost"] }
                    }
                }
            },
            "expected_largest": {
                "type": "object",
                "description": "per most probable peak (key of results), the expected largest value in the same reference period",
                "additionalProperties": { "type": "number" }
            },
            "tables": tables_schema(),
            "warnings": { "type": "array", "items": { "type": "string" } },
            "log": {
                "type": "array",
                "items": {
                    "type": "object",
                    "required": ["level", "message"],
                    "additionalProperties": false,
                    "properties": {
                        "level": { "enum": ["warning", "info"] },
                        "message": { "type": "string" }
                    }
                }
            },
            "defaults_applied": {
                "type": "object",
                "description": "every input key that took its default in the base case, with the value taken",
                "additionalProperties": scalar("null never appears")
            },
            "inputs": input_schema(),
            "criteria": criteria_schema(),
            "variants": variants_schema(),
            "variants_list": variants_list_schema(),
            "errors": {
                "type": "array",
                "items": {
                    "type": "object",
                    "required": ["sheet", "cell", "key", "message"],
                    "additionalProperties": false,
                    "properties": {
                        "sheet": { "type": ["string", "null"], "description": "sheet or CSV file; null for a problem of the whole file" },
                        "cell": { "type": ["string", "null"], "description": "A1 address (for a CSV: column letter and line)" },
                        "key": { "type": ["string", "null"] },
                        "message": { "type": "string" }
                    }
                }
            }
        },
        "if": { "properties": { "ok": { "const": true } } },
        "then": { "required": ["schema_version", "results", "result_info", "expected_largest", "tables", "log", "defaults_applied", "inputs", "criteria", "variants", "variants_list"] },
        "else": { "not": { "anyOf": [{ "required": ["results"] }, { "required": ["tables"] }] } }
    })
}

/// The schema of the `tables` object: each table's columns, units, descriptions and rows.
fn tables_schema() -> Value {
    json!({
        "type": "object",
        "additionalProperties": {
            "type": "object",
            "required": ["columns", "units", "descriptions", "rows"],
            "additionalProperties": false,
            "properties": {
                "columns": { "type": "array", "items": { "type": "string" } },
                "units": {
                    "type": "object",
                    "description": "column → unit by the suffix rule; '—' for a dimensionless number, '' for a column of text or yes/no (and for the variants table, whose rows are in their key's unit)",
                    "additionalProperties": { "type": "string" }
                },
                "descriptions": {
                    "type": "object",
                    "description": "column → what it holds, in words",
                    "additionalProperties": { "type": "string" }
                },
                "rows": {
                    "type": "array",
                    "items": {
                        "type": "array",
                        "items": scalar("null = no value in this row: not available, or not applicable to the row; in limiting_hs.hs_lim_m (and governing_criterion) null means unbounded: no criterion limits Hs within the scatter diagram")
                    }
                }
            }
        }
    })
}

/// The schema of the `variants` array (version 2): each design variant's name and overrides.
fn variants_schema() -> Value {
    json!({
        "type": "array",
        "items": {
            "type": "object",
            "required": ["name", "overrides"],
            "additionalProperties": false,
            "properties": {
                "name": { "type": "string" },
                "overrides": { "type": "object", "additionalProperties": scalar("the value as read") }
            }
        }
    })
}

/// The schema of the `variants_list` array (version 3): each variant's name as given, its
/// column name in the variants table and its overrides.
fn variants_list_schema() -> Value {
    json!({
        "type": "array",
        "description": "the design variants as given: name as written on the Variants sheet, column = the name of its columns in the variants table (lower case, words joined by _), and its overrides",
        "items": {
            "type": "object",
            "required": ["name", "column", "overrides"],
            "additionalProperties": false,
            "properties": {
                "name": { "type": "string" },
                "column": { "type": "string", "pattern": "^[a-z0-9_]+$" },
                "overrides": { "type": "object", "additionalProperties": scalar("the value as read") }
            }
        }
    })
}

/// The schema of the `criteria` array: the criteria judged in the base case.
fn criteria_schema() -> Value {
    json!({
        "type": "array",
        "description": "the criteria judged in the base case (availability: the acceleration limits; operability: every criterion of every mission); empty for kinds without criteria",
        "items": {
            "type": "object",
            "required": ["criterion", "limit", "share", "pass", "governing"],
            "additionalProperties": false,
            "properties": {
                "criterion": { "type": "string" },
                "limit": { "type": "string", "description": "the limit in words with its unit" },
                "share": { "type": ["number", "null"], "minimum": 0, "maximum": 1, "description": "the share of the operating time the criterion alone holds; null = not available" },
                "pass": { "type": "boolean", "description": "the verdict: with `required`, the share reaches it; without, it holds in every operating condition (share 1), or the design meets it" },
                "required": { "type": "number", "exclusiveMinimum": 0, "maximum": 1, "description": "the share of the operating time the criterion must hold for a pass (operability: required_operability_pct / 100)" },
                "holds_everywhere": { "type": ["boolean", "null"], "description": "with `required`: whether the criterion holds in every operating condition (share 1); null when the share is not available" },
                "governing": { "type": "boolean", "description": "the criterion that holds least in its group (mission); at most one per group" },
                "value": { "type": "number", "description": "a design criterion's value (stability: the area, the GZ, the angle), in the limit's unit" },
                "margin": { "type": "number", "description": "how far a design criterion's value is on the right side of its limit (negative: it fails)" }
            }
        }
    })
}
