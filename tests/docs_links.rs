//! The repository explains its own formulas: every `docs/…` file named in the code and the
//! docs exists, every `§N` after a docs page names a heading of that page, every relative
//! Markdown link resolves, and nothing cites a specification outside the repository.

use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn files(dir: &Path, exts: &[&str], out: &mut Vec<PathBuf>) {
    let Ok(rd) = std::fs::read_dir(dir) else {
        return;
    };
    for e in rd.flatten() {
        let p = e.path();
        if p.is_dir() {
            if p.file_name().is_some_and(|n| n != "target" && n != ".git") {
                files(&p, exts, out);
            }
        } else if p.extension().is_some_and(|x| exts.iter().any(|e| x == *e)) {
            out.push(p);
        }
    }
}

/// Every text file of the repository that can cite a document.
fn sources() -> Vec<PathBuf> {
    let r = root();
    let mut out = Vec::new();
    for d in [
        "src", "docs", "tests", "benches", "examples", "tools", "data",
    ] {
        files(&r.join(d), &["rs", "md", "py", "sh"], &mut out);
    }
    out.push(r.join("README.md"));
    out.retain(|p| !p.ends_with("tests/docs_links.rs"));
    out
}

/// The section numbers of a Markdown page: `## 3. Roll` → "3", `### 2.1 Complex` → "2.1".
fn sections(page: &Path) -> Vec<String> {
    std::fs::read_to_string(page)
        .unwrap_or_default()
        .lines()
        .filter(|l| l.starts_with('#'))
        .filter_map(|l| {
            let t = l.trim_start_matches('#').trim();
            let n: String = t
                .chars()
                .take_while(|c| c.is_ascii_digit() || *c == '.')
                .collect();
            let n = n.trim_end_matches('.').to_string();
            (!n.is_empty()).then_some(n)
        })
        .collect()
}

/// `docs/…` references with their optional section: ("docs/models/cfe.md", Some("2.1")).
fn doc_refs(text: &str) -> Vec<(String, Option<String>)> {
    let mut out = Vec::new();
    let mut rest = text;
    while let Some(i) = rest.find("docs/") {
        let prev = rest[..i].chars().last();
        let tail = &rest[i..];
        let end = tail
            .find(|c: char| !(c.is_alphanumeric() || "/_.-".contains(c)))
            .unwrap_or(tail.len());
        let path = tail[..end].trim_end_matches('.').to_string();
        let after = &tail[end..];
        let section = after.strip_prefix(" §").map(|s| {
            s.chars()
                .take_while(|c| c.is_ascii_digit() || *c == '.')
                .collect::<String>()
                .trim_end_matches('.')
                .to_string()
        });
        if prev.is_none_or(|c| !c.is_alphanumeric() && c != '/' && c != '_') && path.contains('.') {
            out.push((path, section.filter(|s| !s.is_empty())));
        }
        rest = &tail[end.max(1)..];
    }
    out
}

#[test]
fn every_docs_reference_resolves() {
    let mut bad = Vec::new();
    let mut seen = 0;
    for f in sources() {
        let text = std::fs::read_to_string(&f).unwrap_or_default();
        for (path, section) in doc_refs(&text) {
            seen += 1;
            let target = root().join(&path);
            if !target.exists() {
                bad.push(format!("{}: {path} does not exist", f.display()));
                continue;
            }
            if let Some(s) = section {
                if !sections(&target).contains(&s) {
                    bad.push(format!("{}: {path} has no section §{s}", f.display()));
                }
            }
        }
    }
    assert!(seen > 100, "only {seen} docs references found");
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

#[test]
fn markdown_links_resolve() {
    let mut bad = Vec::new();
    for f in sources()
        .into_iter()
        .filter(|p| p.extension().is_some_and(|x| x == "md"))
    {
        let text = std::fs::read_to_string(&f).unwrap_or_default();
        for (i, _) in text.match_indices("](") {
            let link: String = text[i + 2..].chars().take_while(|c| *c != ')').collect();
            let link = link.split('#').next().unwrap_or("").to_string();
            if link.is_empty() || link.contains("://") || link.starts_with("mailto:") {
                continue;
            }
            let target = f.parent().unwrap_or(Path::new(".")).join(&link);
            if !target.exists() {
                bad.push(format!("{}: link {link} does not resolve", f.display()));
            }
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

#[test]
fn nothing_cites_a_specification_outside_the_repository() {
    let mut bad = Vec::new();
    for f in sources() {
        let text = std::fs::read_to_string(&f).unwrap_or_default();
        for (n, line) in text.lines().enumerate() {
            for needle in ["SPEC.md", "spec/", "cfe_validation", "../shared"] {
                if line.contains(needle) {
                    bad.push(format!("{}:{}: {needle}", f.display(), n + 1));
                }
            }
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

#[test]
fn every_model_module_has_its_page() {
    let mut missing = Vec::new();
    for e in std::fs::read_dir(root().join("src/models"))
        .expect("models")
        .flatten()
    {
        let p = e.path();
        let Some(stem) = p.file_stem().map(|s| s.to_string_lossy().to_string()) else {
            continue;
        };
        if p.is_dir() || stem == "mod" {
            continue;
        }
        if !root()
            .join("docs/models")
            .join(format!("{stem}.md"))
            .exists()
        {
            missing.push(stem);
        }
    }
    assert!(missing.is_empty(), "no docs/models page for {missing:?}");
}
