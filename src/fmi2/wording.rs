//! Small pieces of English shared by the messages of both dialects.

pub use crate::model::limits::Short;

/// The indefinite article before `word`, as it is read aloud: "an input", "an Int32",
/// "an Enumeration", "a Float64", "a calculatedParameter".
pub fn article(word: &str) -> &'static str {
    match word.chars().next().map(|c| c.to_ascii_lowercase()) {
        Some('a' | 'e' | 'i' | 'o' | 'u') => "an",
        _ => "a",
    }
}

#[cfg(test)]
mod tests {
    use super::article;

    #[test]
    fn articles() {
        for (word, a) in [
            ("input", "an"),
            ("output", "an"),
            ("Int32", "an"),
            ("Int64", "an"),
            ("Enumeration", "an"),
            ("Float64", "a"),
            ("Boolean", "a"),
            ("String", "a"),
            ("calculatedParameter", "a"),
            ("local", "a"),
            ("parameter", "a"),
        ] {
            assert_eq!(article(word), a, "{word}");
        }
    }
}
