//! The layers of docs/ARCHITECTURE.md, checked on the source text: `models` and `workbook`
//! stand alone, `engine` knows no workbook, kind or CLI, `kinds` knows no CLI, and no two
//! files import each other. Every `use` path and every inline `crate::…` / `super::…` path of
//! a library file (test modules excluded) is resolved to the file that defines it.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// The module path of a source file: `src/kinds/driver/mod.rs` → `kinds::driver`.
fn module_of(src: &Path, file: &Path) -> Vec<String> {
    let rel = file.strip_prefix(src).expect("under src");
    let mut parts: Vec<String> = rel
        .iter()
        .map(|p| p.to_string_lossy().trim_end_matches(".rs").to_string())
        .collect();
    if parts
        .last()
        .is_some_and(|l| l == "mod" || l == "lib" || l == "main")
    {
        parts.pop();
    }
    parts
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).expect("dir").flatten() {
        let p = e.path();
        if p.is_dir() {
            // test modules (`#[path = "tests/…"]`) are not library code
            if p.file_name().is_some_and(|n| n != "tests") {
                rust_files(&p, out);
            }
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// Whether a line opens an inline module (`mod key {`, `pub(crate) mod gz {`).
fn opens_inline_module(line: &str) -> bool {
    let l = line.trim_start();
    let l = l
        .strip_prefix("pub(crate) ")
        .or_else(|| l.strip_prefix("pub "))
        .unwrap_or(l);
    l.strip_prefix("mod ")
        .is_some_and(|rest| rest.trim_end().ends_with('{'))
}

/// The text without comments, string literals and `#[cfg(test)]` items. Inside an inline
/// module (`mod key { use super::*; … }` in a kind's file) `super::` is the file's own module,
/// so it is written `self::` there.
fn code(text: &str) -> String {
    let mut out = String::new();
    let mut skip_depth: Option<i32> = None;
    let mut inline_depth: Option<i32> = None;
    let mut depth = 0i32;
    let mut pending_test = false;
    for line in text.lines() {
        let l = line.split("//").next().unwrap_or("");
        let l: String = {
            // drop string literals
            let mut s = String::new();
            let mut in_str = false;
            let mut prev = ' ';
            for c in l.chars() {
                if c == '"' && prev != '\\' {
                    in_str = !in_str;
                } else if !in_str {
                    s.push(c);
                }
                prev = c;
            }
            s
        };
        // a visibility path (`pub(in crate::kinds)`) is no import
        let l = match (l.find("pub(in "), l.find(')')) {
            (Some(i), Some(j)) if j > i => format!("{}pub{}", &l[..i], &l[j + 1..]),
            _ => l,
        };
        if l.trim_start().starts_with("#[cfg(test)]") {
            pending_test = true;
            continue;
        }
        let opens = l.matches('{').count() as i32;
        let closes = l.matches('}').count() as i32;
        if pending_test {
            pending_test = false;
            if opens > 0 {
                skip_depth = Some(depth);
            } else {
                continue; // `mod tests;` declaration
            }
        }
        if inline_depth.is_none() && skip_depth.is_none() && opens_inline_module(&l) {
            inline_depth = Some(depth);
        }
        depth += opens - closes;
        if let Some(d) = skip_depth {
            if depth <= d {
                skip_depth = None;
            }
            continue;
        }
        let l = match inline_depth {
            Some(_) => l.replace("super::", "self::"),
            None => l,
        };
        if inline_depth.is_some_and(|d| depth <= d) {
            inline_depth = None;
        }
        out.push_str(&l);
        out.push('\n');
    }
    out
}

/// Expands `a::{b, c::{d, e}}` into `a::b`, `a::c::d`, `a::c::e`.
fn expand(prefix: &str, tree: &str, out: &mut Vec<String>) {
    let tree = tree.trim();
    if let Some(open) = tree.find('{') {
        let head = tree[..open].trim().trim_end_matches("::");
        let inner = &tree[open + 1..tree.rfind('}').unwrap_or(tree.len())];
        let mut parts = Vec::new();
        let (mut level, mut start) = (0, 0);
        for (i, c) in inner.char_indices() {
            match c {
                '{' => level += 1,
                '}' => level -= 1,
                ',' if level == 0 => {
                    parts.push(&inner[start..i]);
                    start = i + 1;
                }
                _ => {}
            }
        }
        parts.push(&inner[start..]);
        let p = join(prefix, head);
        for part in parts.into_iter().filter(|x| !x.trim().is_empty()) {
            expand(&p, part, out);
        }
    } else {
        let path = tree.split(" as ").next().unwrap_or(tree).trim();
        out.push(join(prefix, path));
    }
}

fn join(a: &str, b: &str) -> String {
    match (a.is_empty(), b.is_empty()) {
        (true, _) => b.to_string(),
        (_, true) => a.to_string(),
        _ => format!("{a}::{b}"),
    }
}

/// Every path the code refers to through `crate`, `super` or `self`.
fn paths(code: &str, children: &[String]) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = code;
    while let Some(i) = rest.find("use ") {
        let before = rest[..i].chars().last();
        let stmt_end = rest[i..].find(';').map_or(rest.len(), |e| i + e);
        if before.is_none_or(|c| !c.is_alphanumeric() && c != '_') {
            expand("", &rest[i + 4..stmt_end], &mut out);
        }
        rest = &rest[stmt_end.min(rest.len())..];
        if rest.is_empty() {
            break;
        }
        rest = &rest[1.min(rest.len())..];
    }
    let bytes: Vec<char> = code.chars().collect();
    let text: String = bytes.iter().collect();
    let mut starts: Vec<String> = vec!["crate::".into(), "super::".into()];
    starts.extend(children.iter().map(|c| format!("{c}::")));
    for start in &starts {
        let start = start.as_str();
        let mut from = 0;
        while let Some(i) = text[from..].find(start) {
            let at = from + i;
            let prev = text[..at].chars().last();
            let end = text[at..]
                .find(|c: char| !(c.is_alphanumeric() || c == '_' || c == ':'))
                .map_or(text.len(), |e| at + e);
            if prev.is_none_or(|c| !c.is_alphanumeric() && c != '_' && c != ':') {
                out.push(text[at..end].trim_end_matches(':').to_string());
            }
            from = end.max(at + 1);
        }
    }
    out
}

/// The file (module path) a path from `module` resolves to.
fn resolve(
    module: &[String],
    is_mod_file: bool,
    path: &str,
    files: &BTreeSet<Vec<String>>,
) -> Option<Vec<String>> {
    let mut segs: Vec<&str> = path.split("::").filter(|s| !s.is_empty()).collect();
    // the module a `super` is relative to: a mod.rs file is its own directory's module
    let mut base: Vec<String> = module.to_vec();
    match segs.first().copied() {
        Some("crate") => {
            base.clear();
            segs.remove(0);
        }
        Some("super") => {
            while segs.first() == Some(&"super") {
                base.pop();
                segs.remove(0);
            }
        }
        Some("self") => {
            segs.remove(0);
        }
        Some(first) => {
            // a child module of this one (`use driver::Fmt;` in a mod.rs)
            let mut child = module.to_vec();
            child.push(first.to_string());
            if !files.contains(&child) {
                return None; // an external crate or a local name
            }
        }
        None => return None,
    }
    let _ = is_mod_file;
    let mut target = base.clone();
    let mut best = base;
    for s in segs {
        target.push(s.to_string());
        if files.contains(&target) {
            best = target.clone();
        } else {
            break;
        }
    }
    Some(best)
}

fn graph() -> BTreeMap<Vec<String>, BTreeSet<Vec<String>>> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut list = Vec::new();
    rust_files(&src, &mut list);
    let files: BTreeSet<Vec<String>> = list.iter().map(|f| module_of(&src, f)).collect();
    let mut g = BTreeMap::new();
    for f in &list {
        let module = module_of(&src, f);
        let is_mod = f
            .file_name()
            .is_some_and(|n| n == "mod.rs" || n == "lib.rs");
        let text = std::fs::read_to_string(f).expect("read");
        let mut deps = BTreeSet::new();
        let children: Vec<String> = files
            .iter()
            .filter(|m| m.len() == module.len() + 1 && m.starts_with(&module))
            .filter_map(|m| m.last().cloned())
            .collect();
        for p in paths(&code(&text), &children) {
            if let Some(t) = resolve(&module, is_mod, &p, &files) {
                if t != module {
                    deps.insert(t);
                }
            }
        }
        g.insert(module, deps);
    }
    g
}

fn name(m: &[String]) -> String {
    if m.is_empty() {
        "crate".into()
    } else {
        m.join("::")
    }
}

#[test]
fn layers_point_one_way() {
    let g = graph();
    // (layer, layers it must not use)
    let rules: &[(&str, &[&str])] = &[
        (
            "models",
            &["workbook", "engine", "kinds", "api", "batch", "cli"],
        ),
        (
            "workbook",
            &["models", "engine", "kinds", "api", "batch", "cli"],
        ),
        (
            "engine",
            &["workbook", "kinds", "api", "batch", "cli", "models"],
        ),
        ("kinds", &["api", "batch", "cli"]),
        ("input_json", &["api", "batch", "cli"]),
        ("result_json", &["api", "batch", "cli"]),
        (
            "json_schema",
            &[
                "models",
                "workbook",
                "engine",
                "kinds",
                "input_json",
                "result_json",
                "api",
                "batch",
                "cli",
            ],
        ),
        ("api", &["batch", "cli", "testing"]),
        ("testing", &["batch", "cli"]),
        ("batch", &["cli"]),
    ];
    let mut bad = Vec::new();
    for (m, deps) in &g {
        let Some(layer) = m.first() else { continue };
        for (l, forbidden) in rules {
            if layer != l {
                continue;
            }
            for d in deps {
                if d.first().is_some_and(|x| forbidden.contains(&x.as_str())) {
                    bad.push(format!("{} uses {}", name(m), name(d)));
                }
            }
        }
    }
    assert!(bad.is_empty(), "layer violations:\n{}", bad.join("\n"));
    // the checker sees imports at all
    let module = |m: &str| m.split("::").map(String::from).collect::<Vec<_>>();
    assert!(g[&module("kinds::driver")].contains(&module("kinds::driver::sheet_spec")));
}

#[test]
fn no_two_files_import_each_other() {
    let g = graph();
    let mut bad = Vec::new();
    for (a, deps) in &g {
        for b in deps {
            if a < b && g.get(b).is_some_and(|d| d.contains(a)) {
                bad.push(format!("{} ↔ {}", name(a), name(b)));
            }
        }
    }
    assert!(
        bad.is_empty(),
        "files that import each other:\n{}",
        bad.join("\n")
    );
}

/// A kind is a folder or file directly under `src/kinds` other than the driver and what the
/// kinds share (`common`): e.g. `kinds::roll_simulation` with its `parts` and `types`.
fn kind_of(m: &[String]) -> Option<&str> {
    match m {
        [k, kind, ..] if k == "kinds" && kind != "driver" && kind != "common" => Some(kind),
        _ => None,
    }
}

#[test]
fn no_kind_imports_another_kind() {
    let g = graph();
    let mut bad = Vec::new();
    let mut kinds = BTreeSet::new();
    for (m, deps) in &g {
        let from = kind_of(m);
        kinds.extend(from);
        // the driver and the shared modules know no kind either (the registry in
        // kinds/mod.rs is the one place that lists them)
        let shared =
            matches!(m.as_slice(), [k, s, ..] if k == "kinds" && (s == "driver" || s == "common"));
        for d in deps {
            match (from, kind_of(d)) {
                (Some(a), Some(b)) if a != b => bad.push(format!("{} uses {}", name(m), name(d))),
                (None, Some(_)) if shared => bad.push(format!("{} uses {}", name(m), name(d))),
                _ => {}
            }
        }
    }
    assert!(
        bad.is_empty(),
        "kind files that import another kind:\n{}",
        bad.join("\n")
    );
    // the checker sees the kinds and their imports of what they share
    assert!(kinds.len() >= 7, "kinds found: {kinds:?}");
    let module = |m: &str| m.split("::").map(String::from).collect::<Vec<_>>();
    assert!(g[&module("kinds::capsize_risk")].contains(&module("kinds::common::simulator")));
}

/// The counts of `tools/fn_lengths.py` (the one measure, also the lister a newcomer runs):
/// functions, over 80 lines, over 120 lines.
fn function_lengths() -> [usize; 3] {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let out = std::process::Command::new("python3")
        .arg(root.join("tools/fn_lengths.py"))
        .arg(root.join("src"))
        .args(["--over", "100000"])
        .output()
        .expect("python3 runs tools/fn_lengths.py");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    let last = text.lines().last().unwrap_or_default();
    // "functions: N; over 80 lines: M; over 120 lines: K"
    let n: Vec<usize> = last
        .split(';')
        .filter_map(|part| part.rsplit(':').next()?.trim().parse().ok())
        .collect();
    assert_eq!(n.len(), 3, "unexpected summary line: {last}");
    [n[0], n[1], n[2]]
}

/// docs/ARCHITECTURE.md, "Checking the rules": no function over 120 lines and at most 2 %
/// over 80 (test code excluded).
#[test]
fn functions_stay_short() {
    let [all, over_80, over_120] = function_lengths();
    assert!(all > 500, "only {all} functions found");
    assert_eq!(
        over_120, 0,
        "functions over 120 lines: run tools/fn_lengths.py src --over 120"
    );
    assert!(
        over_80 * 50 <= all,
        "{over_80} of {all} functions over 80 lines, more than 2 %: run tools/fn_lengths.py src --over 80"
    );
}

/// docs/ARCHITECTURE.md, "Checking the rules": no file in `src` over 1 500 lines.
#[test]
fn no_source_file_is_over_1500_lines() {
    let mut files = Vec::new();
    rust_files(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("src"),
        &mut files,
    );
    assert!(files.len() > 50);
    for f in files {
        let n = std::fs::read_to_string(&f).expect("read").lines().count();
        assert!(n <= 1500, "{}: {n} lines", f.display());
    }
}
