//! Writing the outputs of a run together, without ever touching an input.
//!
//! A run's outputs (result workbook, JSON, later side outputs) go through one [`OutputSet`]:
//! 1. [`OutputSet::check`] compares every output with every input and with each other as
//!    *files* — canonical paths, and device + inode for existing files, so a hard link or
//!    another spelling of the same path is caught — before any work is written;
//! 2. [`OutputSet::commit`] writes every output to a temporary file beside its target
//!    (`.seakeep-*.tmp`), and only when all of them are written and synced renames them into
//!    place, so a failed run leaves nothing behind;
//! 3. temporary files are registered while they exist; [`install_signal_cleanup`] removes
//!    them on Ctrl-C (SIGINT) or SIGTERM before the process exits with 130;
//! 4. while a set is staged and renamed it holds a lock beside each of its outputs
//!    (`.seakeep-lock-NAME`, taken in path order), so two runs writing the same outputs at
//!    once commit one after the other: the workbook of one run never ends up beside the JSON
//!    of the other. A run waits up to [`LOCK_WAIT`] for another's lock; a lock older than
//!    [`LOCK_STALE`] was left by a run that died and is taken over.
//!
//! The renames of step 2 are individually atomic; a failure between two renames (the disk
//! vanishing mid-way) can leave the earlier outputs in place, never a partial file.

use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// Temporary files that exist right now (removed by the signal handler).
static TEMP_FILES: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// Why the outputs cannot be written.
#[derive(Debug, thiserror::Error)]
pub enum CommitError {
    /// An output is the same file as an input.
    #[error("the output {output} is the same file as the input {input}; choose another output")]
    SameAsInput {
        /// The output as given.
        output: String,
        /// The input as given.
        input: String,
    },
    /// Two outputs are the same file.
    #[error("the outputs {first} and {second} are the same file; give each output its own path")]
    SameOutputs {
        /// The first output as given.
        first: String,
        /// The second output as given.
        second: String,
    },
    /// An output path names a directory.
    #[error("the output {0} is a directory; give a file name")]
    IsDirectory(String),
    /// Another run holds the lock on an output for longer than this run waits.
    #[error("another seakeep run is writing {output} (its lock {lock} is held for more than {waited_s} s); wait for it to finish, or remove the lock if no run is going")]
    Locked {
        /// The output as given.
        output: String,
        /// The lock file.
        lock: String,
        /// How long this run waited, s.
        waited_s: u64,
    },
    /// The file system refused a write.
    #[error("cannot write {path}: {source}")]
    Io {
        /// Target path.
        path: String,
        /// Cause.
        source: std::io::Error,
    },
}

/// The inputs of a run or a batch, identified once: by canonical path and by device + inode.
#[derive(Debug, Default)]
pub struct InputIds {
    by_path: std::collections::HashMap<PathBuf, PathBuf>,
    by_inode: std::collections::HashMap<(u64, u64), PathBuf>,
}

impl InputIds {
    /// The identities of `inputs` (one file-system lookup each).
    pub fn of(inputs: &[&Path]) -> Self {
        let mut ids = Self::default();
        for p in inputs {
            if let Some(id) = FileId::of(p) {
                if let Some(i) = id.inode {
                    ids.by_inode.entry(i).or_insert_with(|| p.to_path_buf());
                }
                ids.by_path
                    .entry(id.canonical)
                    .or_insert_with(|| p.to_path_buf());
            }
        }
        ids
    }

    /// The input that is the file `id`, if any.
    fn find(&self, id: &FileId) -> Option<&Path> {
        self.by_path
            .get(&id.canonical)
            .or_else(|| id.inode.and_then(|i| self.by_inode.get(&i)))
            .map(PathBuf::as_path)
    }
}

/// The identity of a file: its canonical path, and device + inode where it exists.
#[derive(Debug, PartialEq, Eq)]
struct FileId {
    canonical: PathBuf,
    inode: Option<(u64, u64)>,
}

impl FileId {
    fn of(path: &Path) -> Option<Self> {
        let canonical = match path.canonicalize() {
            Ok(c) => c,
            Err(_) => {
                let parent = match path.parent() {
                    Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
                    _ => PathBuf::from("."),
                };
                parent.canonicalize().ok()?.join(path.file_name()?)
            }
        };
        Some(Self {
            inode: inode(path),
            canonical,
        })
    }

    fn same(&self, other: &Self) -> bool {
        self.canonical == other.canonical
            || matches!((self.inode, other.inode), (Some(a), Some(b)) if a == b)
    }
}

#[cfg(unix)]
fn inode(path: &Path) -> Option<(u64, u64)> {
    use std::os::unix::fs::MetadataExt;
    std::fs::metadata(path).ok().map(|m| (m.dev(), m.ino()))
}

#[cfg(not(unix))]
fn inode(_path: &Path) -> Option<(u64, u64)> {
    None
}

/// The outputs of one run, written together.
///
/// # Examples
/// ```
/// use seakeep::workbook::commit::OutputSet;
/// let dir = tempfile::tempdir()?;
/// let input = dir.path().join("in.xlsx");
/// std::fs::write(&input, b"input")?;
/// let mut outputs = OutputSet::new(&[input.as_path()]);
/// outputs.add(dir.path().join("out.json"), b"{}".to_vec());
/// outputs.add(input.clone(), b"overwrite".to_vec());
/// assert!(outputs.check().is_err()); // the input is never an output
/// assert_eq!(std::fs::read(&input)?, b"input");
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Default)]
pub struct OutputSet {
    inputs: Vec<PathBuf>,
    outputs: Vec<(PathBuf, Vec<u8>)>,
}

impl OutputSet {
    /// An empty set that must not touch any of `inputs`.
    pub fn new(inputs: &[&Path]) -> Self {
        Self {
            inputs: inputs.iter().map(|p| p.to_path_buf()).collect(),
            outputs: Vec::new(),
        }
    }

    /// Adds an output with its content.
    pub fn add(&mut self, path: PathBuf, bytes: Vec<u8>) {
        self.outputs.push((path, bytes));
    }

    /// Checks the paths of `outputs` (with or without content yet) against the inputs and
    /// each other.
    ///
    /// # Errors
    /// An output that is an input, two outputs that are one file, or a directory.
    pub fn check_paths(inputs: &[&Path], outputs: &[&Path]) -> Result<(), CommitError> {
        Self::check_against(&InputIds::of(inputs), outputs)
    }

    /// [`OutputSet::check_paths`] against inputs identified once ([`InputIds::of`]), so that a
    /// batch of N inputs checks its outputs in O(N), not by identifying every input again for
    /// each output.
    ///
    /// # Errors
    /// See [`OutputSet::check_paths`].
    pub fn check_against(ins: &InputIds, outputs: &[&Path]) -> Result<(), CommitError> {
        let shown = |p: &Path| p.display().to_string();
        let mut seen: Vec<(&Path, FileId)> = Vec::new();
        for out in outputs {
            if out.is_dir() {
                return Err(CommitError::IsDirectory(shown(out)));
            }
            let Some(id) = FileId::of(out) else { continue };
            if let Some(input) = ins.find(&id) {
                return Err(CommitError::SameAsInput {
                    output: shown(out),
                    input: shown(input),
                });
            }
            if let Some((first, _)) = seen.iter().find(|(_, s)| s.same(&id)) {
                return Err(CommitError::SameOutputs {
                    first: shown(first),
                    second: shown(out),
                });
            }
            seen.push((out, id));
        }
        Ok(())
    }

    /// Checks this set's outputs against its inputs and each other.
    ///
    /// # Errors
    /// See [`OutputSet::check_paths`].
    pub fn check(&self) -> Result<(), CommitError> {
        let ins: Vec<&Path> = self.inputs.iter().map(PathBuf::as_path).collect();
        let outs: Vec<&Path> = self.outputs.iter().map(|(p, _)| p.as_path()).collect();
        Self::check_paths(&ins, &outs)
    }

    /// Checks, writes every output to a temporary file, then renames them all into place.
    /// Nothing is left behind when a write fails.
    ///
    /// # Errors
    /// See [`OutputSet::check`]; a temporary file that cannot be written or renamed.
    pub fn commit(self) -> Result<(), CommitError> {
        self.commit_waiting(LOCK_WAIT)
    }

    /// [`OutputSet::commit`] waiting at most `wait` for another run's locks.
    fn commit_waiting(self, wait: std::time::Duration) -> Result<(), CommitError> {
        self.check()?;
        let _locks = lock_all(self.outputs.iter().map(|(p, _)| p.as_path()), wait)?;
        let mut staged = Vec::with_capacity(self.outputs.len());
        for (path, bytes) in &self.outputs {
            match stage(path, bytes) {
                Ok(tmp) => staged.push((path, tmp)),
                Err(e) => {
                    for (_, tmp) in staged {
                        discard(tmp);
                    }
                    return Err(e);
                }
            }
        }
        pause_for_signal_test();
        let mut first_error = None;
        for (path, tmp) in staged {
            if first_error.is_some() {
                discard(tmp);
                continue;
            }
            let temp = tmp.path().to_path_buf();
            match tmp.persist(path) {
                Ok(_) => unregister(&temp),
                Err(e) => {
                    first_error = Some(io_error(path, e.error));
                    discard(e.file);
                }
            }
        }
        first_error.map_or(Ok(()), Err)
    }
}

/// How long a run waits for another run's lock on one of its outputs: a commit (staging and
/// renaming) takes seconds at most.
pub const LOCK_WAIT: std::time::Duration = std::time::Duration::from_secs(60);
/// A lock older than this was left by a run that died without its handler (`kill -9`, a
/// power cut) and is taken over.
pub const LOCK_STALE: std::time::Duration = std::time::Duration::from_secs(600);

/// The lock file beside `output`.
fn lock_path(output: &Path) -> PathBuf {
    let name = output
        .file_name()
        .map_or_else(|| "output".into(), |n| n.to_string_lossy().to_string());
    output.with_file_name(format!(".seakeep-lock-{name}"))
}

/// The locks of a set's outputs, removed when dropped.
struct Locks(Vec<PathBuf>);

impl Drop for Locks {
    fn drop(&mut self) {
        for l in &self.0 {
            let _ = std::fs::remove_file(l);
            unregister(l);
        }
    }
}

/// Takes the lock of every output, in path order (two sets sharing outputs cannot wait on
/// each other), waiting up to `wait` for each one another run holds.
fn lock_all<'a>(
    outputs: impl Iterator<Item = &'a Path>,
    wait: std::time::Duration,
) -> Result<Locks, CommitError> {
    let mut targets: Vec<&Path> = outputs.collect();
    targets.sort();
    targets.dedup();
    let mut locks = Locks(Vec::with_capacity(targets.len()));
    for out in targets {
        let lock = lock_path(out);
        let start = std::time::Instant::now();
        loop {
            match std::fs::OpenOptions::new()
                .write(true)
                .create_new(true)
                .open(&lock)
            {
                Ok(mut f) => {
                    register(&lock);
                    let _ = writeln!(f, "{}", std::process::id());
                    locks.0.push(lock);
                    break;
                }
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
                    let age = std::fs::metadata(&lock)
                        .and_then(|m| m.modified())
                        .ok()
                        .and_then(|t| t.elapsed().ok());
                    if age.is_some_and(|a| a > LOCK_STALE) {
                        let _ = std::fs::remove_file(&lock);
                        continue;
                    }
                    if start.elapsed() > wait {
                        return Err(CommitError::Locked {
                            output: out.display().to_string(),
                            lock: lock.display().to_string(),
                            waited_s: wait.as_secs(),
                        });
                    }
                    std::thread::sleep(std::time::Duration::from_millis(25));
                }
                Err(e) => return Err(io_error(out, e)),
            }
        }
    }
    Ok(locks)
}

/// With `SEAKEEP_TEST_COMMIT_DELAY_MS` set, waits that long between writing the temporary
/// files and renaming them: the signal test interrupts a run there. Unset in normal use.
fn pause_for_signal_test() {
    if let Some(ms) = std::env::var("SEAKEEP_TEST_COMMIT_DELAY_MS")
        .ok()
        .and_then(|v| v.parse::<u64>().ok())
    {
        std::thread::sleep(std::time::Duration::from_millis(ms.min(60_000)));
    }
}

fn io_error(path: &Path, source: std::io::Error) -> CommitError {
    CommitError::Io {
        path: path.display().to_string(),
        source,
    }
}

/// Writes `bytes` to a registered temporary file beside `path`.
fn stage(path: &Path, bytes: &[u8]) -> Result<tempfile::NamedTempFile, CommitError> {
    let io = |e| io_error(path, e);
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let mut tmp = tempfile::Builder::new()
        .prefix(".seakeep-")
        .suffix(".tmp")
        .tempfile_in(&dir)
        .map_err(io)?;
    register(tmp.path());
    let written = (|| {
        // A temporary file is private (0600); the result gets the target's permissions, or
        // ordinary ones for a new file.
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            let perms = match std::fs::metadata(path) {
                Ok(m) => m.permissions(),
                Err(_) => std::fs::Permissions::from_mode(0o644),
            };
            tmp.as_file().set_permissions(perms)?;
        }
        tmp.write_all(bytes)?;
        tmp.as_file().sync_all()
    })();
    match written {
        Ok(()) => Ok(tmp),
        Err(e) => {
            discard(tmp);
            Err(io(e))
        }
    }
}

fn discard(tmp: tempfile::NamedTempFile) {
    let p = tmp.path().to_path_buf();
    drop(tmp); // removes the file
    unregister(&p);
}

fn register(p: &Path) {
    if let Ok(mut v) = TEMP_FILES.lock() {
        v.push(p.to_path_buf());
    }
}

fn unregister(p: &Path) {
    if let Ok(mut v) = TEMP_FILES.lock() {
        v.retain(|q| q != p);
    }
}

/// Removes every temporary file that exists now (the signal handler's work).
pub fn remove_temporary_files() {
    if let Ok(mut v) = TEMP_FILES.lock() {
        for p in v.drain(..) {
            let _ = std::fs::remove_file(p);
        }
    }
}

/// Installs the Ctrl-C / SIGTERM handler: temporary files are removed and the process exits
/// with 130. Call once, from the binary.
///
/// # Errors
/// A handler is already installed.
pub fn install_signal_cleanup() -> Result<(), String> {
    ctrlc::set_handler(|| {
        remove_temporary_files();
        let said = INTERRUPT_REPORT
            .lock()
            .ok()
            .and_then(|r| *r)
            .map_or_else(|| "nothing was written".to_string(), |f| f());
        eprintln!("interrupted: {said}");
        std::process::exit(130);
    })
    .map_err(|e| e.to_string())
}

/// What the signal handler says was written, when a caller (a batch) wrote some outputs
/// before it; `None`: "nothing was written".
static INTERRUPT_REPORT: Mutex<Option<fn() -> String>> = Mutex::new(None);

/// Sets what the signal handler says after "interrupted: " (a batch's count of the inputs
/// whose results were written).
pub fn set_interrupt_report(report: fn() -> String) {
    if let Ok(mut r) = INTERRUPT_REPORT.lock() {
        *r = Some(report);
    }
}

#[cfg(test)]
#[path = "tests/commit.rs"]
mod tests;
