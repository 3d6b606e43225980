//! Output patterns: `out/{product}/{variant}/{frame:03}.png`.

use std::fmt::Write;

/// The names a pattern may use.
const NAMES: [&str; 5] = ["product", "variant", "frame", "width", "height"];

/// One piece of a pattern.
#[derive(Clone, Debug, PartialEq)]
enum Piece {
    Text(String),
    /// A name, and the width to pad a number to with zeros.
    Field(&'static str, usize),
}

/// A path with placeholders, checked when read.
#[derive(Clone, Debug, PartialEq)]
pub struct Pattern {
    pieces: Vec<Piece>,
    text: String,
}

/// What a picture's path is made of.
#[derive(Clone, Debug, PartialEq)]
pub struct Fields<'a> {
    /// The product's name.
    pub product: &'a str,
    /// The variant's name (`default` for the model as it loads).
    pub variant: &'a str,
    /// The turntable frame, from 0.
    pub frame: u32,
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
}

impl Pattern {
    /// Reads a pattern: `{name}` or `{name:0N}` for a number padded to N digits; `{{` and `}}`
    /// are braces. It must end in `.png` or `.exr`.
    pub fn new(text: &str) -> Result<Pattern, String> {
        let mut pieces = Vec::new();
        let mut literal = String::new();
        let mut chars = text.chars().peekable();
        while let Some(c) = chars.next() {
            match c {
                '{' if chars.peek() == Some(&'{') => {
                    chars.next();
                    literal.push('{');
                }
                '}' if chars.peek() == Some(&'}') => {
                    chars.next();
                    literal.push('}');
                }
                '{' => {
                    let inner: String = chars.by_ref().take_while(|&c| c != '}').collect();
                    let (name, width) = match inner.split_once(':') {
                        Some((n, w)) => {
                            let digits = w.strip_prefix('0').unwrap_or(w);
                            match digits.parse::<usize>() {
                                Ok(d) if (1..=9).contains(&d) => (n, d),
                                _ => {
                                    return Err(format!("`{{{inner}}}`: a width is written `:03`"))
                                }
                            }
                        }
                        None => (inner.as_str(), 0),
                    };
                    let Some(known) = NAMES.iter().find(|&&k| k == name) else {
                        return Err(format!(
                            "`{{{inner}}}` is not one of {}",
                            NAMES.map(|n| format!("{{{n}}}")).join(", ")
                        ));
                    };
                    if !literal.is_empty() {
                        pieces.push(Piece::Text(std::mem::take(&mut literal)));
                    }
                    pieces.push(Piece::Field(known, width));
                }
                '}' => return Err("a `}` without its `{` (write `}}` for a brace)".into()),
                c => literal.push(c),
            }
        }
        if !literal.is_empty() {
            pieces.push(Piece::Text(literal));
        }
        let lower = text.to_ascii_lowercase();
        if !(lower.ends_with(".png") || lower.ends_with(".exr")) {
            return Err(format!("`{text}` must end in .png or .exr"));
        }
        Ok(Pattern { pieces, text: text.to_string() })
    }

    /// The pattern as written.
    pub fn as_str(&self) -> &str {
        &self.text
    }

    /// Whether it names `field`.
    pub fn uses(&self, field: &str) -> bool {
        self.pieces.iter().any(|p| matches!(p, Piece::Field(f, _) if *f == field))
    }

    /// The path for `f`. Names are made safe for a path: each character other than a letter,
    /// a digit, `-`, `_` or `.` becomes `_`, and `.` or `..` alone becomes `_`.
    pub fn fill(&self, f: &Fields) -> String {
        let mut out = String::new();
        for p in &self.pieces {
            match p {
                Piece::Text(t) => out.push_str(t),
                Piece::Field(name, width) => {
                    let _ = match *name {
                        "product" => write!(out, "{}", safe(f.product)),
                        "variant" => write!(out, "{}", safe(f.variant)),
                        "frame" => write!(out, "{:0width$}", f.frame),
                        "width" => write!(out, "{:0width$}", f.width),
                        _ => write!(out, "{:0width$}", f.height),
                    };
                }
            }
        }
        out
    }
}

/// `name` made safe as one segment of a path.
fn safe(name: &str) -> String {
    let s: String = name
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() || "-_.".contains(c) { c } else { '_' })
        .collect();
    if s.is_empty() || s == "." || s == ".." {
        "_".into()
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_pattern_fills_names_and_padded_numbers() {
        let p =
            Pattern::new("out/{product}/{variant}/{frame:03}-{width}x{height}{{1}}.png").unwrap();
        let f = Fields { product: "shoe", variant: "beach", frame: 7, width: 64, height: 48 };
        assert_eq!(p.fill(&f), "out/shoe/beach/007-64x48{1}.png");
        assert!(p.uses("frame") && !Pattern::new("a.png").unwrap().uses("frame"));
    }

    #[test]
    fn names_from_a_model_cannot_leave_the_folder() {
        let p = Pattern::new("{product}/{variant}.exr").unwrap();
        let f = Fields { product: "..", variant: "../../etc/x y", frame: 0, width: 1, height: 1 };
        assert_eq!(p.fill(&f), "_/.._.._etc_x_y.exr");
    }

    #[test]
    fn bad_patterns_are_explained() {
        for (text, words) in [
            ("{prodct}.png", "is not one of"),
            ("{frame:x}.png", "width"),
            ("a}.png", "without its"),
            ("{product}.jpg", ".png or .exr"),
        ] {
            let e = Pattern::new(text).unwrap_err();
            assert!(e.contains(words), "{text}: {e}");
        }
    }
}
