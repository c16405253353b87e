//! The Python package (`python/`): builds it into a virtual environment of its own with
//! `pip install ./python` (maturin, from PyPI), installs pytest and pandas there, and runs
//! `python/tests` against this build's CLI. The environment is kept in the target folder
//! (`target/tmp/python-venv`), so that later runs only rebuild what changed.
//!
//! Needs `python3` (3.8 or later, with `venv` and `pip`) and the package registries.

mod common;

use std::path::Path;
use std::process::Command;

fn ok(cmd: &mut Command, what: &str) {
    let out = cmd
        .output()
        .unwrap_or_else(|e| panic!("{what}: cannot start: {e}"));
    assert!(
        out.status.success(),
        "{what} failed:\n{}\n{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn the_python_package_gives_the_cli_documents_and_input_errors() {
    let root = common::root();
    let venv = Path::new(env!("CARGO_TARGET_TMPDIR")).join("python-venv");
    let python = venv.join("bin").join("python");
    if !python.exists() {
        ok(
            Command::new("python3").args(["-m", "venv"]).arg(&venv),
            "python3 -m venv",
        );
    }
    ok(
        Command::new(&python).args([
            "-m",
            "pip",
            "install",
            "--quiet",
            "--disable-pip-version-check",
            "pytest",
            "pandas",
        ]),
        "pip install pytest pandas",
    );
    // the package as a user installs it, from the source tree
    ok(
        Command::new(&python)
            .args([
                "-m",
                "pip",
                "install",
                "--quiet",
                "--disable-pip-version-check",
                "--force-reinstall",
                "--no-deps",
            ])
            .arg(root.join("python"))
            .env(
                "CARGO_TARGET_DIR",
                Path::new(env!("CARGO_TARGET_TMPDIR")).join("python-build"),
            ),
        "pip install ./python",
    );
    ok(
        Command::new(&python)
            .args(["-m", "pytest", "-q", "-p", "no:cacheprovider"])
            .arg(root.join("python").join("tests"))
            .env("SEAKEEP_EXE", common::bin())
            .current_dir(&root),
        "pytest python/tests",
    );
}
