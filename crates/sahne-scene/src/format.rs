//! The two syntaxes of the scene format, and the one way every front end tells them apart: from
//! a file name, a name (`"toml"`, `"json"`), a MIME type, or the text itself.

/// The two syntaxes of the format.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Format {
    /// TOML (`.toml`, `application/toml`).
    Toml,
    /// JSON (`.json`, `application/json`).
    Json,
}

impl Format {
    /// The format a file name's extension names (`.toml` or `.json`, any case).
    pub fn from_path(path: &str) -> Option<Format> {
        let lower = path.to_ascii_lowercase();
        if lower.ends_with(".toml") {
            Some(Format::Toml)
        } else if lower.ends_with(".json") {
            Some(Format::Json)
        } else {
            None
        }
    }

    /// The format `name` names: `"toml"` or `"json"` (any case), or a file name with one of
    /// their extensions.
    pub fn from_name(name: &str) -> Option<Format> {
        match name.to_ascii_lowercase().as_str() {
            "toml" => Some(Format::Toml),
            "json" => Some(Format::Json),
            _ => Format::from_path(name),
        }
    }

    /// The format a MIME type names (parameters such as `; charset=utf-8` ignored, any case):
    /// `application/toml`, `text/toml`, `text/x-toml`; `application/json`, `text/json`.
    pub fn from_media_type(media: &str) -> Option<Format> {
        let essence = media.split(';').next().unwrap_or("").trim().to_ascii_lowercase();
        match essence.as_str() {
            "application/toml" | "text/x-toml" | "text/toml" => Some(Format::Toml),
            "application/json" | "text/json" => Some(Format::Json),
            _ => None,
        }
    }

    /// The format of `text` judged from its first character that is not white space or part
    /// of a comment line: `{` is JSON (a scene is an object), anything else TOML. JSON has no
    /// comments, so a `#` line means TOML too.
    pub fn sniff(text: &str) -> Format {
        let first = text.trim_start_matches('\u{feff}').trim_start().chars().next();
        if first == Some('{') {
            Format::Json
        } else {
            Format::Toml
        }
    }

    /// The one rule of every front end: the MIME type when it names a format, else the file
    /// name's extension, else the text ([`Format::sniff`]).
    pub fn detect(media: Option<&str>, name: Option<&str>, text: &str) -> Format {
        media
            .and_then(Format::from_media_type)
            .or_else(|| name.and_then(Format::from_name))
            .unwrap_or_else(|| Format::sniff(text))
    }

    /// `"toml"` or `"json"`: the name in messages, and the extension.
    pub fn name(self) -> &'static str {
        match self {
            Format::Toml => "toml",
            Format::Json => "json",
        }
    }

    /// The MIME type of the format's files.
    pub fn media_type(self) -> &'static str {
        match self {
            Format::Toml => "application/toml",
            Format::Json => "application/json",
        }
    }

    /// The name a document of this format gets when its sender gave none: `scene.toml` or
    /// `scene.json`.
    pub fn default_file(self) -> &'static str {
        match self {
            Format::Toml => "scene.toml",
            Format::Json => "scene.json",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_paths_and_media_types_pick_the_format() {
        assert_eq!(Format::from_name("JSON"), Some(Format::Json));
        assert_eq!(Format::from_name("scenes/a.TOML"), Some(Format::Toml));
        assert_eq!(Format::from_name("a.obj"), None);
        assert_eq!(Format::from_path("toml"), None);
        assert_eq!(Format::from_media_type("application/json; charset=utf-8"), Some(Format::Json));
        assert_eq!(Format::from_media_type("Text/X-TOML"), Some(Format::Toml));
        assert_eq!(Format::from_media_type("text/plain"), None);
    }

    #[test]
    fn text_is_sniffed_by_its_first_character() {
        assert_eq!(Format::sniff("  \n{\"version\": 1}"), Format::Json);
        assert_eq!(Format::sniff("\u{feff}{}"), Format::Json);
        assert_eq!(Format::sniff("# a comment\nversion = 1"), Format::Toml);
        assert_eq!(Format::sniff(""), Format::Toml);
    }

    #[test]
    fn detect_prefers_the_media_type_then_the_name_then_the_text() {
        let json = "{\"version\": 1}";
        assert_eq!(Format::detect(Some("application/toml"), Some("a.json"), json), Format::Toml);
        assert_eq!(
            Format::detect(Some("application/octet-stream"), Some("a.json"), ""),
            Format::Json
        );
        assert_eq!(Format::detect(None, Some("a.txt"), json), Format::Json);
        assert_eq!(Format::detect(None, None, "version = 1"), Format::Toml);
    }

    #[test]
    fn names_and_media_types_round_trip() {
        for f in [Format::Toml, Format::Json] {
            assert_eq!(Format::from_name(f.name()), Some(f));
            assert_eq!(Format::from_media_type(f.media_type()), Some(f));
            assert_eq!(Format::from_path(f.default_file()), Some(f));
        }
    }
}
