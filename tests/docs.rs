//! The repository documents itself: every `docs/<file>.md#<anchor>` cited in a tracked text
//! file names a file and an anchor that exist, and nothing refers to files outside the
//! repository (a reader who has only this repository must be able to follow every reference).

use std::collections::HashSet;
use std::path::{Path, PathBuf};
use std::process::Command;

/// Directories never searched when the file list has to come from walking the tree.
const SKIPPED_DIRS: [&str; 10] = [
    ".git",
    "target",
    ".venv",
    "out",
    "node_modules",
    "corpus",
    "__pycache__",
    ".pytest_cache",
    ".mypy_cache",
    ".ruff_cache",
];

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Tracked files (from `git ls-files`), or every file under the root outside
/// [`SKIPPED_DIRS`] where git is not available (a source archive).
fn repository_files() -> Vec<PathBuf> {
    let root = root();
    let listed = Command::new("git")
        .args(["ls-files", "-z"])
        .current_dir(&root)
        .output()
        .ok()
        .filter(|o| o.status.success() && !o.stdout.is_empty());
    match listed {
        Some(out) => out
            .stdout
            .split(|b| *b == 0)
            .filter(|p| !p.is_empty())
            .map(|p| root.join(String::from_utf8_lossy(p).as_ref()))
            // Deleted in the working tree but still in the index.
            .filter(|p| p.is_file())
            .collect(),
        None => {
            let mut files = Vec::new();
            walk(&root, &mut files);
            files
        }
    }
}

fn walk(dir: &Path, files: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        let name = entry.file_name();
        if path.is_dir() {
            if !SKIPPED_DIRS.contains(&name.to_string_lossy().as_ref()) {
                walk(&path, files);
            }
        } else if path.is_file() {
            files.push(path);
        }
    }
}

/// The text of every repository file that is UTF-8 text (images and other binaries skipped),
/// with its path relative to the root.
fn text_files() -> Vec<(String, String)> {
    let root = root();
    let mut texts: Vec<(String, String)> = repository_files()
        .into_iter()
        .filter_map(|path| {
            let bytes = std::fs::read(&path).ok()?;
            if bytes.contains(&0) {
                return None;
            }
            let text = String::from_utf8(bytes).ok()?;
            let rel = path
                .strip_prefix(&root)
                .ok()?
                .to_string_lossy()
                .replace('\\', "/");
            Some((rel, text))
        })
        .collect();
    texts.sort();
    texts
}

fn is_path_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.' | '/')
}

fn is_anchor_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || matches!(c, '_' | '-')
}

/// Every `docs/<file>.md#<anchor>` in `text`, as (`docs/<file>.md`, anchor).
fn citations(text: &str) -> Vec<(String, String)> {
    let mut found = Vec::new();
    for (start, _) in text.match_indices("docs/") {
        // A longer name ending in `docs/` (`mydocs/`) is not the repository's docs folder;
        // `../docs/` from a subfolder is.
        let before = text[..start].chars().next_back();
        if before.is_some_and(|c| is_path_char(c) && c != '.' && c != '/') {
            continue;
        }
        let rest = &text[start..];
        let path_len = rest.find(|c: char| !is_path_char(c)).unwrap_or(rest.len());
        let path = &rest[..path_len];
        // `#` directly after the path; the anchor runs to the first character no slug holds.
        let Some(after) = rest[path_len..].strip_prefix('#') else {
            continue;
        };
        let anchor_len = after
            .find(|c: char| !is_anchor_char(c))
            .unwrap_or(after.len());
        let anchor = &after[..anchor_len];
        if path.ends_with(".md") && !anchor.is_empty() {
            found.push((path.to_string(), anchor.to_string()));
        }
    }
    found
}

/// GitHub's anchor for a heading: lower case, punctuation dropped (letters, digits, `-` and
/// `_` kept), spaces to hyphens.
fn slug(heading: &str) -> String {
    heading
        .trim()
        .to_lowercase()
        .chars()
        .filter_map(|c| match c {
            ' ' => Some('-'),
            c if c.is_alphanumeric() || c == '-' || c == '_' => Some(c),
            _ => None,
        })
        .collect()
}

/// Anchors a Markdown file defines: `<a id="...">` and its headings' slugs (a repeated slug
/// gets `-1`, `-2`, ... as on GitHub). Headings inside fenced code blocks are not headings.
fn anchors(markdown: &str) -> HashSet<String> {
    let mut defined = HashSet::new();
    for (start, _) in markdown.match_indices("<a id=\"") {
        let rest = &markdown[start + "<a id=\"".len()..];
        if let Some(end) = rest.find('"') {
            defined.insert(rest[..end].to_string());
        }
    }
    let mut in_fence = false;
    let mut seen: HashSet<String> = HashSet::new();
    for line in markdown.lines() {
        if line.trim_start().starts_with("```") {
            in_fence = !in_fence;
            continue;
        }
        if in_fence {
            continue;
        }
        let hashes = line.chars().take_while(|c| *c == '#').count();
        if !(1..=6).contains(&hashes) || !line[hashes..].starts_with(' ') {
            continue;
        }
        let base = slug(&line[hashes..]);
        let mut s = base.clone();
        let mut n = 0;
        while seen.contains(&s) {
            n += 1;
            s = format!("{base}-{n}");
        }
        seen.insert(s.clone());
        defined.insert(s);
    }
    defined
}

#[test]
fn slugs_and_anchors_follow_github() {
    assert_eq!(slug(" Equations of motion"), "equations-of-motion");
    assert_eq!(slug(" ISO 2631-1 metrics"), "iso-2631-1-metrics");
    assert_eq!(
        slug(" What the FMU does (choices)"),
        "what-the-fmu-does-choices"
    );
    let md = "<a id=\"frame\"></a>\n## Coordinates\n# Top\n## Top\n```\n# not a heading\n```\n";
    let got = anchors(md);
    let want: HashSet<String> = ["frame", "coordinates", "top", "top-1"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    assert_eq!(got, want);
}

#[test]
fn citations_are_parsed_exactly() {
    // Written with a placeholder so that this file cites nothing itself.
    let text = "see D/model.md#tyre-contact, `D/model.md#numerics`) and \
                D/model.md#<anchor> or myD/x.md#y, ../D/a.md#b and D/study-report.md."
        .replace('D', "docs");
    assert_eq!(
        citations(&text),
        vec![
            ("docs/model.md".to_string(), "tyre-contact".to_string()),
            ("docs/model.md".to_string(), "numerics".to_string()),
            ("docs/a.md".to_string(), "b".to_string()),
        ]
    );
}

/// The sections of docs/model.md that the code cites: stable, whether cited today or not.
const MODEL_ANCHORS: [&str; 18] = [
    "frame",
    "mechanics",
    "suspension",
    "tyre-contact",
    "point-kinematics",
    "parameters",
    "initial-state",
    "road",
    "road-amplitude",
    "external-road",
    "iso-weighting",
    "iso-metrics",
    "comfort",
    "health",
    "numerics",
    "contact-changes",
    "fmi-interface",
    "study",
];

#[test]
fn model_documentation_keeps_its_stable_anchors() {
    let files = text_files();
    let (_, model) = files
        .iter()
        .find(|(p, _)| p == "docs/model.md")
        .expect("docs/model.md is in the repository");
    let missing: Vec<&str> = MODEL_ANCHORS
        .iter()
        .copied()
        .filter(|a| !model.contains(&format!("<a id=\"{a}\"></a>")))
        .collect();
    assert!(missing.is_empty(), "docs/model.md lost anchors {missing:?}");
}

#[test]
fn every_cited_docs_anchor_exists() {
    let files = text_files();
    assert!(
        files.iter().any(|(p, _)| p == "docs/model.md"),
        "docs/model.md is missing from the repository"
    );
    let mut cited = 0;
    let mut broken = Vec::new();
    for (path, text) in &files {
        for (doc, anchor) in citations(text) {
            cited += 1;
            let Some((_, target)) = files.iter().find(|(p, _)| *p == doc) else {
                broken.push(format!("{path}: {doc}#{anchor}: no such file"));
                continue;
            };
            if !anchors(target).contains(&anchor) {
                broken.push(format!("{path}: {doc}#{anchor}: no such anchor"));
            }
        }
    }
    assert!(
        broken.is_empty(),
        "broken citations:\n{}",
        broken.join("\n")
    );
    eprintln!("{cited} citations of docs/*.md#anchor, all resolved");
}

/// `text` without its fenced code blocks (code is no link, whatever its brackets).
fn prose(text: &str) -> String {
    let mut in_fence = false;
    let mut kept = String::new();
    for line in text.lines() {
        if line.trim_start().starts_with("```") {
            in_fence = !in_fence;
            continue;
        }
        if !in_fence {
            kept.push_str(line);
            kept.push('\n');
        }
    }
    kept
}

/// Targets of the inline links and images `](target)` in the prose of `text` that point into
/// the repository, as (path relative to the file, anchor): `#anchor` (this file), `path`,
/// `path#anchor`; web and mail links are skipped, a `"title"` after the target dropped.
fn relative_links(text: &str) -> Vec<(String, Option<String>)> {
    let text = prose(text);
    let mut links = Vec::new();
    for (start, _) in text.match_indices("](") {
        let rest = &text[start + 2..];
        let target = &rest[..rest.find([')', ' ', '\n']).unwrap_or(rest.len())];
        if target.contains("://") || target.starts_with("mailto:") {
            continue;
        }
        let (file, anchor) = match target.split_once('#') {
            Some((file, anchor)) => (file, Some(anchor.to_string())),
            None => (target, None),
        };
        links.push((file.to_string(), anchor));
    }
    links
}

/// `rel` (with `..` and `.` parts) relative to the folder of `from`, both from the root; `None`
/// when it leaves the repository.
fn resolve(from: &str, rel: &str) -> Option<String> {
    let mut parts: Vec<&str> = from.split('/').collect();
    parts.pop();
    for part in rel.split('/') {
        match part {
            "." | "" => {}
            ".." => {
                parts.pop()?;
            }
            p => parts.push(p),
        }
    }
    Some(parts.join("/"))
}

#[test]
fn relative_links_are_parsed() {
    let text = "[a](#x) [b](model.md#numerics) [c](../README.md) [d](https://e.org/f.md#g) \
                ![h](study/fig.png \"title\") [i](../units/a/)\n```\nx[k](y)\n```\n";
    assert_eq!(
        relative_links(text),
        vec![
            (String::new(), Some("x".to_string())),
            ("model.md".to_string(), Some("numerics".to_string())),
            ("../README.md".to_string(), None),
            ("study/fig.png".to_string(), None),
            ("../units/a/".to_string(), None),
        ]
    );
    let resolved = |from, rel| resolve(from, rel).unwrap();
    assert_eq!(
        resolved("docs/architecture.md", "model.md"),
        "docs/model.md"
    );
    assert_eq!(
        resolved("docs/architecture.md", "../README.md"),
        "README.md"
    );
    assert_eq!(resolved("README.md", "docs/model.md"), "docs/model.md");
    assert_eq!(resolved("docs/fmi.md", "./study/a.png"), "docs/study/a.png");
    assert_eq!(resolve("docs/fmi.md", "../../elsewhere.md"), None);
}

/// Every relative link of every Markdown file (README.md, docs/*.md, the units' READMEs)
/// names a file or folder of the repository, and an anchor that Markdown file defines.
#[test]
fn relative_links_resolve() {
    let root = root();
    let paths: Vec<String> = repository_files()
        .iter()
        .filter_map(|p| p.strip_prefix(&root).ok())
        .map(|p| p.to_string_lossy().replace('\\', "/"))
        .collect();
    let files = text_files();
    let mut broken = Vec::new();
    let mut checked = 0;
    for (path, text) in files.iter().filter(|(p, _)| p.ends_with(".md")) {
        for (file, anchor) in relative_links(text) {
            checked += 1;
            let Some(target) = (if file.is_empty() {
                Some(path.clone())
            } else {
                resolve(path, &file)
            }) else {
                broken.push(format!("{path}: {file}: outside the repository"));
                continue;
            };
            let target = target.trim_end_matches('/').to_string();
            let exists = paths
                .iter()
                .any(|p| *p == target || p.starts_with(&format!("{target}/")));
            if !exists {
                broken.push(format!("{path}: {file}: no such file"));
                continue;
            }
            let (Some(anchor), Some((_, target_text))) =
                (anchor, files.iter().find(|(p, _)| *p == target))
            else {
                continue;
            };
            if target.ends_with(".md") && !anchors(target_text).contains(&anchor) {
                broken.push(format!("{path}: {file}#{anchor}: no such anchor"));
            }
        }
    }
    assert!(
        checked > 100,
        "only {checked} links found: is the parser broken?"
    );
    assert!(
        broken.is_empty(),
        "broken relative links:\n{}",
        broken.join("\n")
    );
}

/// The README is the short way in: at most 200 lines, its two commands, and the sections
/// whose details other pages own, each linking its page.
#[test]
fn readme_is_short_and_links_its_pages() {
    let files = text_files();
    let (_, readme) = files
        .iter()
        .find(|(p, _)| p == "README.md")
        .expect("README.md is in the repository");
    let lines = readme.lines().count();
    assert!(lines <= 200, "README.md has {lines} lines (at most 200)");
    for command in ["tools/ride", "tools/test"] {
        assert!(
            readme.contains(command),
            "README.md does not name {command}"
        );
    }
    for (heading, page) in [
        ("## Compatibility", "docs/compatibility.md"),
        ("## Inputs", "docs/inputs.md"),
    ] {
        let at = readme
            .find(&format!("\n{heading}\n"))
            .unwrap_or_else(|| panic!("README.md has no section {heading:?}"));
        let section = &readme[at + 1..];
        let section = &section[..section[1..].find("\n## ").map_or(section.len(), |e| e + 1)];
        assert!(
            section.contains(&format!("]({page})")),
            "README.md's {heading:?} does not link {page}"
        );
    }
}

/// The name of the specification the docs were first written from, which is not in the
/// repository; built from parts (as is everything below) so that this file does not match.
fn spec() -> String {
    ["SP", "EC"].concat()
}

/// Text that points outside the repository.
fn outside_references() -> Vec<String> {
    let spec = spec();
    vec![
        ["..", "/shared"].concat(),
        format!("{spec}.md"),
        format!("{spec} §"),
        format!("{spec} section"),
        // The machine the project is built on.
        ["/wo", "rk/"].concat(),
    ]
}

/// Whether `text` has `word` with no letter, digit or `_` on either side.
fn has_word(text: &str, word: &str) -> bool {
    let word_char = |c: char| c.is_alphanumeric() || c == '_';
    text.match_indices(word).any(|(i, _)| {
        let before = text[..i].chars().next_back();
        let after = text[i + word.len()..].chars().next();
        !before.is_some_and(word_char) && !after.is_some_and(word_char)
    })
}

#[test]
fn word_search_respects_boundaries() {
    let spec = spec();
    assert!(has_word(&format!("the {spec} equations"), &spec));
    assert!(has_word(&format!("({spec})"), &spec));
    assert!(!has_word(&format!("{spec}IFIC {spec}_X X{spec}"), &spec));
}

#[test]
fn nothing_refers_outside_the_repository() {
    let patterns = outside_references();
    let spec = spec();
    let mut offending = Vec::new();
    for (path, text) in text_files() {
        for (n, line) in text.lines().enumerate() {
            let hit = patterns.iter().find(|p| line.contains(p.as_str()));
            if hit.is_some() || has_word(line, &spec) {
                offending.push(format!("{path}:{}: {}", n + 1, line.trim()));
            }
        }
    }
    assert!(
        offending.is_empty(),
        "{} lines refer outside the repository (cite docs/model.md#<anchor> instead):\n{}",
        offending.len(),
        offending.join("\n")
    );
}
