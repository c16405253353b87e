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

#[test]
fn an_output_locked_by_another_run_is_waited_for_then_refused_and_left_alone() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r.json");
    std::fs::write(&out, b"the other run's").unwrap();
    // another run holds the lock (a fresh lock file)
    let lock = lock_path(&out);
    std::fs::write(&lock, b"12345\n").unwrap();
    let mut set = OutputSet::new(&[]);
    set.add(out.clone(), b"ours".to_vec());
    let start = std::time::Instant::now();
    let e = set
        .commit_waiting(std::time::Duration::from_millis(200))
        .unwrap_err();
    assert!(start.elapsed() >= std::time::Duration::from_millis(200));
    assert!(matches!(e, CommitError::Locked { .. }), "{e}");
    assert!(
        e.to_string().contains("another seakeep run is writing"),
        "{e}"
    );
    assert_eq!(std::fs::read(&out).unwrap(), b"the other run's");
    assert!(lock.is_file(), "another run's lock is not ours to remove");
    assert!(temp_files(dir.path()).is_empty());
}

#[test]
fn a_stale_lock_is_taken_over_and_a_commit_leaves_no_lock() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r.json");
    let lock = lock_path(&out);
    let f = std::fs::File::create(&lock).unwrap();
    let old = std::time::SystemTime::now() - LOCK_STALE - std::time::Duration::from_secs(5);
    f.set_modified(old).unwrap();
    drop(f);
    let mut set = OutputSet::new(&[]);
    set.add(out.clone(), b"ours".to_vec());
    set.commit_waiting(std::time::Duration::from_millis(200))
        .unwrap();
    assert_eq!(std::fs::read(&out).unwrap(), b"ours");
    assert!(!lock.exists(), "the lock is removed after the commit");
}

#[test]
fn two_sets_sharing_outputs_commit_one_after_the_other() {
    // two threads commit {a, b} with their own contents, many times: a and b always come
    // from the same set (without the locks the renames interleave)
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (dir.path().join("a.xlsx"), dir.path().join("b.json"));
    for round in 0..40 {
        std::thread::scope(|scope| {
            for who in [b'1', b'2'] {
                let (a, b) = (a.clone(), b.clone());
                scope.spawn(move || {
                    let mut set = OutputSet::new(&[]);
                    set.add(a, vec![who; 200_000]);
                    set.add(b, vec![who; 10]);
                    set.commit().unwrap();
                });
            }
        });
        let (x, y) = (std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
        assert_eq!(
            x[0], y[0],
            "round {round}: the outputs of two runs side by side"
        );
    }
}
