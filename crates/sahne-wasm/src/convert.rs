//! Scene text from one syntax to the other. The editor keeps a scene as a JSON document, so a
//! TOML file is turned into the same data model as JSON (the format's keys, nothing renamed
//! and no defaults added); writing TOML back is done by the page, which keeps the key order.

use sahne_scene::Format;

/// The scene document as a JSON value. Syntax errors come from the TOML or JSON parser; the
/// scene's own checks are `sahne-scene`'s.
pub fn to_json_value(text: &str, format: Format) -> Result<serde_json::Value, String> {
    match format {
        Format::Toml => {
            let v: toml::Value = toml::from_str(text).map_err(|e| e.to_string())?;
            serde_json::to_value(v).map_err(|e| e.to_string())
        }
        Format::Json => serde_json::from_str(text).map_err(|e| e.to_string()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn toml_becomes_the_same_json_document() {
        let v = to_json_value(
            "version = 1\n[camera]\nposition = [0, 2, 7.5]\n[[objects]]\ntype = \"sphere\"\n",
            Format::Toml,
        )
        .unwrap();
        assert_eq!(
            v,
            serde_json::json!({"version": 1, "camera": {"position": [0, 2, 7.5]},
                "objects": [{"type": "sphere"}]})
        );
    }
}
