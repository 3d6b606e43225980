//! Scene text from one syntax to the other. The editor keeps a scene as a JSON document, so a
//! TOML file is turned into the same data model as JSON (the format's keys, nothing renamed
//! and no defaults added); writing TOML back is done by the page, which keeps the key order.

/// A scene's syntax.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Syntax {
    /// TOML (`.toml`).
    Toml,
    /// JSON (`.json`).
    Json,
}

impl Syntax {
    /// `"toml"` or `"json"`, or a file name ending in `.toml` or `.json` (any case).
    pub fn parse(s: &str) -> Option<Syntax> {
        let s = s.to_ascii_lowercase();
        if s == "toml" || s.ends_with(".toml") {
            Some(Syntax::Toml)
        } else if s == "json" || s.ends_with(".json") {
            Some(Syntax::Json)
        } else {
            None
        }
    }

    /// The name used in messages and MIME types.
    pub fn name(self) -> &'static str {
        match self {
            Syntax::Toml => "toml",
            Syntax::Json => "json",
        }
    }
}

/// The scene document as a JSON value. Syntax errors come from the TOML or JSON parser; the
/// scene's own checks are `sahne-scene`'s.
pub fn to_json_value(text: &str, syntax: Syntax) -> Result<serde_json::Value, String> {
    match syntax {
        Syntax::Toml => {
            let v: toml::Value = toml::from_str(text).map_err(|e| e.to_string())?;
            serde_json::to_value(v).map_err(|e| e.to_string())
        }
        Syntax::Json => serde_json::from_str(text).map_err(|e| e.to_string()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn toml_becomes_the_same_json_document() {
        let v = to_json_value(
            "version = 1\n[camera]\nposition = [0, 2, 7.5]\n[[objects]]\ntype = \"sphere\"\n",
            Syntax::Toml,
        )
        .unwrap();
        assert_eq!(
            v,
            serde_json::json!({"version": 1, "camera": {"position": [0, 2, 7.5]},
                "objects": [{"type": "sphere"}]})
        );
    }

    #[test]
    fn syntax_comes_from_a_name_or_a_file() {
        assert_eq!(Syntax::parse("JSON"), Some(Syntax::Json));
        assert_eq!(Syntax::parse("scenes/a.toml"), Some(Syntax::Toml));
        assert_eq!(Syntax::parse("a.obj"), None);
    }
}
