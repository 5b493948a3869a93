//! No comment line in the Rust sources is wider than 100 characters (rustfmt wraps code to
//! that width but leaves comments alone).

use std::path::{Path, PathBuf};

const WIDTH: usize = 100;
const ROOTS: [&str; 6] = [
    "src",
    "tests",
    "benches",
    "examples",
    "fuzz/harness",
    "fuzz/fuzz_targets",
];

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// Whether a line is a comment (or ends in one), and the width of the whole line.
fn wide_comment(line: &str) -> Option<usize> {
    let width = line.chars().count();
    let comment = line.trim_start().starts_with("//") || line.contains(" // ");
    (comment && width > WIDTH).then_some(width)
}

#[test]
fn no_comment_line_is_wider_than_100_characters() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    for dir in ROOTS {
        rust_files(&root.join(dir), &mut files);
    }
    assert!(files.len() > 50, "found only {} .rs files", files.len());
    let mut wide = Vec::new();
    for file in &files {
        let text = std::fs::read_to_string(file).unwrap();
        for (n, line) in text.lines().enumerate() {
            if let Some(width) = wide_comment(line) {
                let name = file.strip_prefix(root).unwrap().display();
                wide.push(format!("{name}:{}: {width} characters", n + 1));
            }
        }
    }
    assert!(
        wide.is_empty(),
        "comment lines over {WIDTH} characters:\n{}",
        wide.join("\n")
    );
}

#[test]
fn the_check_sees_wide_comments() {
    let long = "x".repeat(WIDTH);
    assert_eq!(wide_comment(&format!("/// {long}")), Some(WIDTH + 4));
    assert_eq!(
        wide_comment(&format!("let a = 1; // {long}")),
        Some(WIDTH + 14)
    );
    assert_eq!(wide_comment(&format!("//{}", "x".repeat(WIDTH - 2))), None);
    assert_eq!(wide_comment(&format!("let s = \"{long}\";")), None);
}
