"""The Python package against the command line: the same documents for every worked example,
dict inputs, side inputs, InputError with located problems, the result workbook, pandas.

Run by the Rust test ``tests/python.rs`` (``cargo test``) in a virtual environment it makes;
``SEAKEEP_EXE`` names the CLI binary to compare with.
"""

import csv
import json
import os
import pathlib
import subprocess

import pytest

import seakeep

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXAMPLES = sorted(p for p in (ROOT / "workbooks").glob("*.xlsx") if ".results." not in p.name)
# what a run computed, not when
VOLATILE = {"generated_at"}


def cli_document(path, *extra):
    exe = os.environ.get("SEAKEEP_EXE") or str(ROOT / "target" / "debug" / "seakeep")
    out = subprocess.run(
        [exe, "check", str(path), "--json", "-", "--quiet", *extra],
        capture_output=True,
        text=True,
        check=False,
    )
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout)


def computed(doc):
    return {k: v for k, v in doc.items() if k not in VOLATILE}


def test_there_are_worked_examples():
    assert len(EXAMPLES) >= 6


@pytest.mark.parametrize("example", EXAMPLES, ids=lambda p: p.stem)
def test_run_gives_the_cli_document_of_every_worked_example(example):
    doc = seakeep.run(example)
    assert doc["ok"] is True and doc["schema_version"] == 3
    assert computed(doc) == computed(cli_document(example))


@pytest.mark.parametrize("example", EXAMPLES, ids=lambda p: p.stem)
def test_the_inputs_echo_as_a_dict_runs_to_the_same_results(example):
    doc = seakeep.run(str(example))
    again = seakeep.run(doc["inputs"])
    for key in ("results", "tables", "warnings", "defaults_applied", "variants", "criteria"):
        assert again[key] == doc[key], key
    assert again["input_sha256"] is None, "a dict has no file to hash"


def test_a_template_runs_and_an_edit_changes_the_result():
    t = seakeep.template("short-term")
    base = seakeep.run(t)["results"]["heave_rms_m"]
    t["sheets"]["Short_term_stat"]["hs_m"] = 2 * t["sheets"]["Short_term_stat"]["hs_m"]
    doubled = seakeep.run(t)["results"]["heave_rms_m"]
    # linear in the wave height
    assert doubled == pytest.approx(2 * base, rel=1e-12)


def test_a_bad_value_raises_input_error_with_its_json_pointer():
    t = seakeep.template("short-term")
    t["sheets"]["Short_term_stat"]["lpp_m"] = "abc"
    with pytest.raises(seakeep.InputError) as e:
        seakeep.run(t)
    first = e.value.problems[0]
    assert first["location"] == "/sheets/Short_term_stat/lpp_m"
    assert "must be a positive number" in first["message"]
    assert first["key"] == "lpp_m"
    assert e.value.kind == "short-term"
    assert "/sheets/Short_term_stat/lpp_m" in str(e.value)
    with pytest.raises(seakeep.InputError):
        seakeep.check(t)


def test_a_missing_file_an_unknown_kind_and_a_wrong_type_are_errors():
    with pytest.raises(seakeep.InputError) as e:
        seakeep.run(ROOT / "no_such_workbook.xlsx")
    assert "no_such_workbook.xlsx" in e.value.problems[0]["message"]
    with pytest.raises(seakeep.InputError) as e:
        seakeep.template("long-range")
    assert "unknown kind" in e.value.problems[0]["message"]
    with pytest.raises(seakeep.InputError) as e:
        seakeep.run({"kind": "long-range", "sheets": {}})
    assert e.value.problems[0]["location"] == "/kind"
    with pytest.raises(TypeError):
        seakeep.run(42)


def test_side_inputs_are_the_cli_side_files(tmp_path):
    t = seakeep.template("capsize-risk")
    rows = t["sheets"]["Samples"]["rows"]
    # larger maxima, so that the file and the template's sheet differ
    picked = [dict(r, max_roll_deg=1.1 * r["max_roll_deg"]) for r in rows]
    path = tmp_path / "samples.csv"
    with path.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(picked)
    from_file = seakeep.run(t, side_inputs={"samples": path})
    t_sheet = json.loads(json.dumps(t))
    t_sheet["sheets"]["Samples"]["rows"] = picked
    from_sheet = seakeep.run(t_sheet)
    assert from_file["results"] == from_sheet["results"]
    assert from_file["results"] != seakeep.run(t)["results"]
    assert from_file["inputs"]["side_files"]["samples"] == str(path)
    # a side file of another kind is refused, naming its kind
    with pytest.raises(seakeep.InputError) as e:
        seakeep.run(seakeep.template("short-term"), side_inputs={"samples": path})
    assert "capsize-risk" in e.value.problems[0]["message"]


def test_check_returns_the_warnings_of_run():
    ex = ROOT / "workbooks" / "long_term_vbm_s175.xlsx"
    assert seakeep.check(ex) == seakeep.run(ex)["warnings"]
    assert seakeep.check(ex), "the example has warnings"


def test_the_result_workbook_is_written_and_never_over_the_input(tmp_path):
    ex = tmp_path / "st.xlsx"
    ex.write_bytes((ROOT / "workbooks" / "short_term_fast_ferry.xlsx").read_bytes())
    out = tmp_path / "st.results.xlsx"
    seakeep.run(ex, workbook=out)
    assert out.read_bytes()[:2] == b"PK"
    before = ex.read_bytes()
    with pytest.raises(seakeep.SeakeepError):
        seakeep.run(ex, workbook=ex)
    assert ex.read_bytes() == before


def test_models_and_schemas():
    kinds = {k["kind"]: k for k in seakeep.models()}
    assert set(kinds) == {"short-term", "long-term-vbm", "availability", "operability", "capsize-risk", "roll-simulation", "stability"}
    assert "--samples" in kinds["capsize-risk"]["side_inputs"]
    result, input_ = seakeep.schemas()
    assert "results" in result["properties"]
    assert "sheets" in input_["properties"]


def test_to_pandas_gives_the_table_with_its_columns():
    pd = pytest.importorskip("pandas")
    doc = seakeep.run(ROOT / "workbooks" / "operability_frigate.xlsx")
    name = next(iter(doc["tables"]))
    df = seakeep.to_pandas(doc, name)
    assert isinstance(df, pd.DataFrame)
    assert list(df.columns) == doc["tables"][name]["columns"]
    assert df.shape[0] == len(doc["tables"][name]["rows"])
    assert df.attrs["units"]["speed_kn"] == "kn"
    assert set(df.attrs["descriptions"]) == set(df.columns)
    assert all(df.attrs["descriptions"].values())
    with pytest.raises(KeyError):
        seakeep.to_pandas(doc, "no such table")


def test_to_pandas_gives_the_results_as_one_row_with_units():
    pd = pytest.importorskip("pandas")
    doc = seakeep.run(ROOT / "workbooks" / "short_term_fast_ferry.xlsx")
    df = seakeep.to_pandas(doc)
    assert df.shape == (1, len(doc["results"]))
    assert list(df.columns) == list(doc["results"])
    assert df["roll_rms_deg"][0] == pytest.approx(doc["results"]["roll_rms_deg"])
    assert df.attrs["units"]["roll_rms_deg"] == "deg"
    two = seakeep.to_pandas([doc, doc])
    assert two.shape[0] == 2
    other = seakeep.run(ROOT / "workbooks" / "long_term_vbm_s175.xlsx")
    with pytest.raises(ValueError):
        seakeep.to_pandas([doc, other])
