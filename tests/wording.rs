//! The articles of what the FMU says and writes: no "a output", "a Enumeration", "an parameter"
//! in the messages of both archives (each variable set and read the wrong way through every
//! typed function), in the generated texts (both modelDescription.xml, both documentation
//! pages, the variable lists) or in any string literal of the sources.

mod common;
#[path = "fmi3/common.rs"]
mod fmi3_common;

use std::path::Path;

use common::Fmu;
use escooter::fmi2::abi::*;
use escooter::fmi2::documentation::{fill, ranges_markdown, variables_markdown, Archive};
use escooter::fmi2::model_description::model_description;
use escooter::fmi2::variables::{Kind, VARIABLES};
use fmi3_common::*;

/// Words after "a" that are read with a consonant sound although they start with a vowel.
const CONSONANT_SOUND: [&str; 9] = ["uni", "use", "usa", "usu", "utf", "u8", "u16", "u32", "u64"];

/// Every "a"/"an" followed by a word that takes the other article, with its context.
fn article_errors(text: &str) -> Vec<String> {
    // Markup is not prose (`<a id=...>`); code is a word of its own.
    let text = text.replace("<code>", " `").replace("</code>", "` ");
    let mut prose = String::with_capacity(text.len());
    let mut in_tag = false;
    for c in text.chars() {
        match c {
            '<' => in_tag = true,
            '>' => {
                in_tag = false;
                prose.push(' ');
            }
            _ if !in_tag => prose.push(c),
            _ => {}
        }
    }
    let words: Vec<&str> = prose
        .split(|c: char| c.is_whitespace() || "\"'([{".contains(c))
        .map(|w| w.trim_end_matches(|c: char| ".,;:)!?".contains(c)))
        .filter(|w| !w.is_empty())
        .collect();
    let mut errors = Vec::new();
    for pair in words.windows(2) {
        let (article, next) = (pair[0], pair[1]);
        let lower = next.to_ascii_lowercase();
        let Some(first) = lower.chars().next() else {
            continue;
        };
        let vowel_sound = match first {
            'a' | 'e' | 'i' | 'o' => !lower.starts_with("one") && !lower.starts_with("eu"),
            'u' => !CONSONANT_SOUND.iter().any(|p| lower.starts_with(p)),
            // Letters read aloud: an FMU, an FMI 3.0 master, an fmpy master.
            'f' if lower.starts_with("fm") => true,
            'f' | 'l' | 'm' | 'n' | 'x' => {
                next.len() > 1 && next.chars().take(3).all(|c| c.is_ascii_uppercase())
            }
            _ => false,
        };
        let wrong = match article {
            "a" => vowel_sound,
            "an" => !vowel_sound && first.is_ascii_alphabetic() && first != 'h',
            _ => false,
        };
        if wrong {
            errors.push(format!("{article} {next}"));
        }
    }
    errors
}

#[test]
fn the_scanner_finds_wrong_articles() {
    let bad = "tire.k is a output; value reference 122 is a Enumeration variable, not an Float64; \
               a input, an parameter, a FMU";
    assert_eq!(
        article_errors(bad),
        [
            "a output",
            "a Enumeration",
            "an Float64",
            "a input",
            "an parameter",
            "a FMU"
        ]
    );
    let good = "an output, an Int32, a Float64, a unit, a UTF-8 string, an FMU, a one-line text, \
                <a id=\"x\"></a> a calculatedParameter, an hour, `a` is, a SHA-256, an fmpy master";
    assert_eq!(article_errors(good), Vec::<String>::new());
}

#[test]
fn generated_texts_use_the_right_articles() {
    let template = include_str!("../fmu/documentation/index.html");
    let texts = [
        ("modelDescription.xml", model_description()),
        (
            "fmi3 modelDescription.xml",
            escooter::fmi3::scooter::model_description(),
        ),
        ("FMI 2.0 page", fill(Archive::Fmi2, template)),
        ("FMI 3.0 page", fill(Archive::Fmi3, template)),
        ("variable list", variables_markdown()),
        ("ranges", ranges_markdown()),
    ];
    for (name, text) in texts {
        assert_eq!(article_errors(&text), Vec::<String>::new(), "{name}");
    }
}

/// Every string literal of the sources, docs and the help of the tools.
#[test]
fn string_literals_and_docs_use_the_right_articles() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    for dir in ["src", "units", "docs"] {
        collect(&root.join(dir), &mut files);
    }
    let mut errors = Vec::new();
    for f in files {
        let text = std::fs::read_to_string(&f).unwrap();
        let strings: Vec<&str> = if f.extension().is_some_and(|e| e == "rs") {
            text.split('"').skip(1).step_by(2).collect()
        } else {
            vec![text.as_str()]
        };
        for s in strings {
            for e in article_errors(s) {
                errors.push(format!("{}: {e}", f.strip_prefix(root).unwrap().display()));
            }
        }
    }
    assert_eq!(errors, Vec::<String>::new());
}

fn collect(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            collect(&p, out);
        } else if p.extension().is_some_and(|e| e == "rs" || e == "md") {
            out.push(p);
        }
    }
}

/// Each variable set and read through every typed function of both archives, before and after
/// initialisation: every message the FMU logs.
#[test]
fn messages_use_the_right_articles() {
    let mut messages = Vec::new();
    for after_init in [false, true] {
        let f = Fmu::new("wording");
        let s = Slave3::new();
        if after_init {
            f.init(0.0, None);
            s.init(0.0, None);
        }
        for v in VARIABLES {
            let vr = v.vr;
            unsafe {
                let mut x = 0.0;
                let mut i = 0;
                let mut b = 0;
                fmi2SetReal(f.c, &vr, 1, &1.0);
                fmi2SetInteger(f.c, &vr, 1, &1);
                fmi2SetBoolean(f.c, &vr, 1, &1);
                fmi2GetReal(f.c, &vr, 1, &mut x);
                fmi2GetInteger(f.c, &vr, 1, &mut i);
                fmi2GetBoolean(f.c, &vr, 1, &mut b);
                let (mut x3, mut i3, mut e3, mut b3) = (0.0, 0i32, 0i64, 0u8);
                fmi3SetFloat64(s.c, &vr, 1, &1.0, 1);
                fmi3SetInt32(s.c, &vr, 1, &1, 1);
                fmi3SetInt64(s.c, &vr, 1, &1, 1);
                fmi3SetBoolean(s.c, &vr, 1, &1, 1);
                fmi3GetFloat64(s.c, &vr, 1, &mut x3, 1);
                fmi3GetInt32(s.c, &vr, 1, &mut i3, 1);
                fmi3GetInt64(s.c, &vr, 1, &mut e3, 1);
                fmi3GetBoolean(s.c, &vr, 1, &mut b3, 1);
            }
            if v.kind == Kind::Real {
                f.set_real(v.name, f64::NAN);
                s.set_f64(v.name, -1e300);
            }
        }
        messages.extend(f.messages().into_iter().map(|m| m.2));
        messages.extend(s.messages().into_iter().map(|m| m.2));
    }
    assert!(messages.len() > 500, "{} messages", messages.len());
    let is_an_output = messages
        .iter()
        .any(|m| m.contains("is an output and cannot be set"));
    let is_an_enumeration = messages
        .iter()
        .any(|m| m.contains("is an Enumeration variable, not a Float64"));
    assert!(is_an_output && is_an_enumeration);
    let errors: Vec<String> = messages
        .iter()
        .flat_map(|m| {
            article_errors(m)
                .into_iter()
                .map(move |e| format!("{e}: {m}"))
        })
        .collect();
    assert_eq!(errors, Vec::<String>::new());
}
