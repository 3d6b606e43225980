//! POV-Ray's `text { ttf "font.ttf", "string", thickness, <offset> }` ("POV-Ray 3.7
//! reference", section 2.4.1.12) as one Sahne `prism`: the glyphs' TrueType outlines (lines and
//! quadratic Bezier arcs, each written as the cubic Bezier segment it equals) in the x-y plane,
//! one font unit being `1 / units_per_em`, extruded along +z from 0 to `thickness`. Glyph `i`
//! starts where glyph `i - 1` started plus its advance width and `offset` (POV-Ray's layout;
//! kerning is not applied). The prism's outline is in its own x-z plane: the turn by 90
//! degrees about x stands it up into the text's plane.

use std::collections::BTreeMap;

use sahne_scene::desc::{SplineDesc, SweepDesc};

use super::super::Cursor;
use super::sweeps::Sweep;
use crate::block::Item;
use crate::error::PovError;
use crate::transform::Affine;
use crate::value::Value;

/// The most characters one text object draws.
const MAX_CHARS: usize = 4096;

/// Collects a glyph's outline as cubic Bezier segments, 4 points each, in text units.
struct Outline {
    points: Vec<[f64; 2]>,
    start: [f64; 2],
    at: [f64; 2],
    scale: f64,
    origin: [f64; 2],
}

impl Outline {
    fn p(&self, x: f32, y: f32) -> [f64; 2] {
        [self.origin[0] + x as f64 * self.scale, self.origin[1] + y as f64 * self.scale]
    }

    fn cubic(&mut self, c1: [f64; 2], c2: [f64; 2], to: [f64; 2]) {
        self.points.extend([self.at, c1, c2, to]);
        self.at = to;
    }
}

fn lerp(a: [f64; 2], b: [f64; 2], f: f64) -> [f64; 2] {
    [a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f]
}

impl ttf_parser::OutlineBuilder for Outline {
    fn move_to(&mut self, x: f32, y: f32) {
        self.close();
        self.start = self.p(x, y);
        self.at = self.start;
    }

    fn line_to(&mut self, x: f32, y: f32) {
        let to = self.p(x, y);
        if to != self.at {
            self.cubic(lerp(self.at, to, 1.0 / 3.0), lerp(self.at, to, 2.0 / 3.0), to);
        }
    }

    fn quad_to(&mut self, x1: f32, y1: f32, x: f32, y: f32) {
        // the cubic of a quadratic: its control points 2/3 of the way to the quadratic's
        let (c, to) = (self.p(x1, y1), self.p(x, y));
        self.cubic(lerp(self.at, c, 2.0 / 3.0), lerp(to, c, 2.0 / 3.0), to);
    }

    fn curve_to(&mut self, x1: f32, y1: f32, x2: f32, y2: f32, x: f32, y: f32) {
        let (c1, c2, to) = (self.p(x1, y1), self.p(x2, y2), self.p(x, y));
        self.cubic(c1, c2, to);
    }

    fn close(&mut self) {
        if self.at != self.start {
            let (a, b) = (self.at, self.start);
            self.cubic(lerp(a, b, 1.0 / 3.0), lerp(a, b, 2.0 / 3.0), b);
        }
    }
}

/// The outline of `text` in `font` laid out as POV-Ray lays it (see the module docs), as
/// cubic Bezier segments in the text's x-y plane; `Err` with the reason when the font cannot
/// be read.
pub(super) fn outline(font: &[u8], text: &str, offset: [f64; 2]) -> Result<Vec<[f64; 2]>, String> {
    let face = ttf_parser::Face::parse(font, 0).map_err(|e| format!("the font: {e}"))?;
    let f = 1.0 / face.units_per_em().max(1) as f64;
    let mut o =
        Outline { points: Vec::new(), start: [0.0; 2], at: [0.0; 2], scale: f, origin: [0.0; 2] };
    let mut total = [0.0f64; 2];
    let mut last: Option<ttf_parser::GlyphId> = None;
    for (i, ch) in text.chars().take(MAX_CHARS).enumerate() {
        // a character the font lacks shows its missing-glyph outline, as in POV-Ray
        let g = face.glyph_index(ch).unwrap_or(ttf_parser::GlyphId(0));
        let advance = face.glyph_hor_advance(g).unwrap_or(0) as f64;
        let lsb = face.glyph_hor_side_bearing(g).unwrap_or(0) as f64;
        let x_min = face.glyph_bounding_box(g).map_or(0.0, |b| b.x_min as f64);
        if i == 0 {
            // the first glyph's left edge at the origin; the next one a width on, less the
            // bearing
            o.origin = [-x_min * f, total[1]];
            total[0] = (advance - lsb) * f;
        } else {
            let kern = last.map_or(0.0, |l| kerning(&face, l, g));
            o.origin = [total[0] + (lsb - x_min + kern) * f, total[1]];
            total[0] += (advance + kern) * f;
        }
        total = [total[0] + offset[0], total[1] + offset[1]];
        o.start = o.origin;
        o.at = o.origin;
        if face.outline_glyph(g, &mut o).is_some() {
            ttf_parser::OutlineBuilder::close(&mut o);
        }
        last = Some(g);
    }
    Ok(o.points)
}

/// The horizontal kerning of the pair in font units: the sum over the `kern` table's
/// horizontal subtables, at least minus one em (POV-Ray's rule).
fn kerning(face: &ttf_parser::Face, left: ttf_parser::GlyphId, right: ttf_parser::GlyphId) -> f64 {
    let Some(kern) = face.tables().kern else { return 0.0 };
    let k: f64 = kern
        .subtables
        .into_iter()
        .filter(|t| t.horizontal && !t.has_cross_stream && !t.variable)
        .filter_map(|t| t.glyphs_kerning(left, right))
        .map(f64::from)
        .sum();
    k.max(-(face.units_per_em() as f64))
}

/// Reads a `text` block's shape: the font (from `fonts`), the string, the thickness and the
/// offset. The outer `Err` is a syntax error; the inner one why the text is left out (its
/// font missing, a font other than TrueType, nothing to draw). The affine map stands the
/// prism up into the text's plane.
pub(super) fn read(
    c: &mut Cursor,
    fonts: &BTreeMap<String, Vec<u8>>,
) -> Result<Result<(Sweep, Affine), String>, PovError> {
    match c.items.get(c.i) {
        Some(Item::Word(w, _)) if w == "ttf" => {}
        // POV-Ray's built-in fonts (`internal n`) are not in Sahne
        Some(Item::Word(w, _)) => return Ok(Err(format!("`{w}` fonts are not read, only `ttf`"))),
        Some(other) => return Err(PovError::new(other.loc(), "expected `ttf`")),
        None => return Err(PovError::new(c.block.loc.clone(), "`text` needs `ttf` and a font")),
    }
    c.i += 1;
    let string = |c: &mut Cursor, what: &str| -> Result<String, PovError> {
        match c.value(what)? {
            (Value::Str(s), _) => Ok(s.clone()),
            (_, loc) => Err(PovError::new(loc, format!("{what}: expected a string"))),
        }
    };
    let font = string(c, "the font file")?;
    let text = string(c, "the text")?;
    let thickness = c.float("the thickness")?;
    let offset = c.vec3("the offset")?;
    let Some(bytes) = fonts.get(&font) else {
        return Ok(Err(format!("the font `{font}` was not found")));
    };
    let points = match outline(bytes, &text, [offset[0], offset[1]]) {
        Ok(p) if !p.is_empty() => p,
        Ok(_) => return Ok(Err("no glyph of the text has an outline".into())),
        Err(e) => return Ok(Err(e)),
    };
    // the prism's outline point (x, z) stands at (x, -z) in the text's plane: z = -y
    let points = points.into_iter().map(|[x, y]| [x, -y]).collect();
    let (h1, h2) = (0.0f64.min(thickness), 0.0f64.max(thickness));
    let sweep = Sweep::Prism(SplineDesc::Bezier, SweepDesc::Linear, [h1, h2], points, false);
    Ok(Ok((sweep, Affine::rotate([90.0, 0.0, 0.0]))))
}

#[cfg(test)]
mod tests {
    use std::path::Path;

    use sahne_scene::desc::{ObjectDesc, SplineDesc};
    use ttf_parser::OutlineBuilder;

    use super::Outline;
    use crate::{load, FsLoader, Options, SYSTEM_INCLUDE_DIR};

    #[test]
    fn lines_and_quadratic_arcs_become_the_cubic_segments_they_equal() {
        let mut o = Outline {
            points: Vec::new(),
            start: [0.0; 2],
            at: [0.0; 2],
            scale: 0.5,
            origin: [1.0, 0.0],
        };
        o.move_to(0.0, 0.0);
        o.line_to(6.0, 0.0);
        o.quad_to(6.0, 6.0, 0.0, 6.0);
        o.close();
        // scaled by 0.5 and moved by the origin: (1, 0) -> (4, 0) -> arc to (1, 3) -> back
        assert_eq!(o.points.len(), 12);
        assert_eq!(&o.points[..4], &[[1.0, 0.0], [2.0, 0.0], [3.0, 0.0], [4.0, 0.0]]);
        // the quadratic's control point (4, 3): the cubic's are 2/3 of the way to it
        assert_eq!(&o.points[4..8], &[[4.0, 0.0], [4.0, 2.0], [3.0, 3.0], [1.0, 3.0]]);
        assert_eq!(o.points[11], [1.0, 0.0]);
    }

    #[test]
    fn a_text_whose_font_is_missing_is_left_out_with_a_warning() {
        let text = r#"text { ttf "no-such-font.ttf", "Hi", 0.5, 0 }"#;
        let c = load(text, Path::new("s.pov"), &Options::default(), &FsLoader).unwrap();
        assert!(c.desc.objects.is_empty());
        let w = c.warnings[0].to_string();
        assert!(w.contains("`text` left out: the font `no-such-font.ttf` was not found"), "{w}");
    }

    #[test]
    fn a_text_in_povray_s_own_font_is_a_bezier_prism_standing_in_the_xy_plane() {
        // only where POV-Ray's fonts are installed
        if !Path::new(SYSTEM_INCLUDE_DIR).join("crystal.ttf").is_file() {
            return;
        }
        let opts = Options { system_includes: true, ..Options::default() };
        let text = r#"text { ttf "crystal.ttf", "HH", 0.25, 0 }"#;
        let c = load(text, Path::new("s.pov"), &opts, &FsLoader).unwrap();
        assert!(c.warnings.is_empty(), "{:?}", c.warnings);
        let ObjectDesc::Prism(p) = &c.desc.objects[0] else { panic!("{:?}", c.desc.objects) };
        assert_eq!((p.spline, p.bottom, p.top), (SplineDesc::Bezier, 0.0, 0.25));
        assert!(p.points.len() % 4 == 0 && p.points.len() >= 16);
        // the first glyph's left edge at x = 0; two glyphs about an em wide; capitals about
        // 0.7 em high (the z mirror and the turn into the x-y plane leave z = y)
        let min_x = p.points.iter().map(|q| q[0]).fold(f64::INFINITY, f64::min);
        let max_x = p.points.iter().map(|q| q[0]).fold(f64::NEG_INFINITY, f64::max);
        let max_y = p.points.iter().map(|q| q[1]).fold(f64::NEG_INFINITY, f64::max);
        assert!(min_x.abs() < 1e-9, "{min_x}");
        assert!(max_x > 0.8 && max_x < 1.6, "{max_x}");
        assert!(max_y > 0.5 && max_y < 1.0, "{max_y}");
        let t = p.transform.as_ref().expect("the turn into the x-y plane");
        assert!(t.rotate.is_some(), "{t:?}");
    }
}
