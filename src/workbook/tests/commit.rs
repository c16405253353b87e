use super::*;

fn temp_files(dir: &Path) -> Vec<PathBuf> {
    std::fs::read_dir(dir)
        .unwrap()
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| p.to_string_lossy().ends_with(".tmp"))
        .collect()
}

#[test]
fn an_output_that_is_an_input_is_refused_by_any_spelling_and_by_hard_link() {
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("in.xlsx");
    std::fs::write(&input, b"input").unwrap();
    let dotted = dir.path().join(".").join("in.xlsx");
    let link = dir.path().join("link.xlsx");
    std::fs::hard_link(&input, &link).unwrap();
    for out in [&input, &dotted, &link] {
        let e = OutputSet::check_paths(&[&input], &[out]).unwrap_err();
        assert!(matches!(e, CommitError::SameAsInput { .. }), "{e}");
    }
    assert!(OutputSet::check_paths(&[&input], &[&dir.path().join("other.xlsx")]).is_ok());
}

#[test]
fn two_outputs_that_are_one_file_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let a = dir.path().join("a.json");
    let b = dir.path().join(".").join("a.json");
    let e = OutputSet::check_paths(&[], &[&a, &b]).unwrap_err();
    assert!(matches!(e, CommitError::SameOutputs { .. }), "{e}");
}

#[test]
fn a_directory_is_not_an_output() {
    let dir = tempfile::tempdir().unwrap();
    let e = OutputSet::check_paths(&[], &[dir.path()]).unwrap_err();
    assert!(matches!(e, CommitError::IsDirectory(_)), "{e}");
}

#[test]
fn all_outputs_or_none() {
    let dir = tempfile::tempdir().unwrap();
    let good = dir.path().join("good.xlsx");
    let bad = dir.path().join("missing").join("x.json");
    let mut set = OutputSet::new(&[]);
    set.add(good.clone(), b"workbook".to_vec());
    set.add(bad, b"{}".to_vec());
    assert!(matches!(set.commit(), Err(CommitError::Io { .. })));
    assert!(!good.exists(), "the first output must not be left behind");
    assert!(temp_files(dir.path()).is_empty());
    assert!(!TEMP_FILES
        .lock()
        .unwrap()
        .iter()
        .any(|p| p.starts_with(dir.path())));

    let mut set = OutputSet::new(&[]);
    set.add(good.clone(), b"workbook".to_vec());
    set.add(dir.path().join("r.json"), b"{}".to_vec());
    set.commit().unwrap();
    assert_eq!(std::fs::read(&good).unwrap(), b"workbook");
    assert_eq!(std::fs::read(dir.path().join("r.json")).unwrap(), b"{}");
    assert!(temp_files(dir.path()).is_empty());
}

#[test]
fn a_staged_file_is_registered_for_the_signal_cleanup() {
    // The cleanup itself (`remove_temporary_files`, run by the SIGINT/SIGTERM handler) removes
    // every registered file of the process, so calling it here would race with the other
    // tests' outputs; `tests/outputs.rs` interrupts a real run and checks that nothing is
    // left. Here: staging registers the temporary file, committing unregisters it.
    let dir = tempfile::tempdir().unwrap();
    let tmp = stage(&dir.path().join("x.xlsx"), b"abc").unwrap();
    let registered = |p: &Path| TEMP_FILES.lock().unwrap().iter().any(|q| q == p);
    assert!(registered(tmp.path()));
    let mut set = OutputSet::new(&[]);
    set.add(dir.path().join("y.xlsx"), b"abc".to_vec());
    set.commit().unwrap();
    assert!(!TEMP_FILES
        .lock()
        .unwrap()
        .iter()
        .any(|q| q.starts_with(dir.path()) && !q.ends_with(tmp.path().file_name().unwrap())));
}
