//! Finishes and interiors: POV-Ray's `finish { .. }` and `interior { .. }` as the keys of a
//! "whitted" material (see the module docs of [`crate::scene`]).

use sahne_scene::desc::MaterialDesc;
use sahne_scene::values::NumberDesc;

use super::{Cursor, Cx};
use crate::block::Item;
use crate::error::{Loc, PovError};

impl Cx {
    /// Applies the items of an `interior { .. }` block to `m`.
    pub(super) fn interior(
        &mut self,
        c: &mut Cursor,
        m: &mut MaterialDesc,
    ) -> Result<(), PovError> {
        while let Some(item) = c.next() {
            match item {
                Item::Word(w, _) if w == "ior" => m.ior = Some(c.float("a number")?),
                other => {
                    self.warn(&other.loc(), "this part of the interior is read but not rendered")
                }
            }
        }
        Ok(())
    }

    pub(super) fn finish(&mut self, c: &mut Cursor, m: &mut MaterialDesc) -> Result<(), PovError> {
        let (mut highlight_metallic, mut reflection_metallic) = (None, None);
        let mut roughness = 0.05;
        let mut blinn: Option<f64> = None;
        let mut phong: Option<f64> = None;
        let mut emission: Option<f64> = None;
        while let Some(item) = c.next() {
            match item {
                Item::Word(w, loc) => match w.as_str() {
                    "ambient" => m.ambient = mean(c.value("a number or colour")?)?,
                    // POV-Ray 3.7 lights the pigment by `ambient * ambient_light + emission`:
                    // with ambient_light 1 (its default) that is Sahne's ambient term of
                    // `ambient + emission`
                    "emission" => emission = Some(mean(c.value("a number or colour")?)?),
                    "diffuse" => m.diffuse = c.float("a number")?,
                    "brilliance" => {
                        let b = c.float("a number")?;
                        if b < 0.0 {
                            return Err(PovError::new(
                                loc.clone(),
                                "brilliance must not be negative",
                            ));
                        }
                        // POV-Ray's brilliance 0 lights evenly (cos^0); Sahne's exponent must be
                        // positive, and cos^1e-6 is 1 to within 1e-5 where the light reaches
                        m.brilliance = b.max(1e-6);
                    }
                    "phong" => phong = Some(c.float("a number")?),
                    "phong_size" => m.shininess = c.float("a number")?,
                    "specular" => blinn = Some(c.float("a number")?),
                    "roughness" => {
                        roughness = c.float("a number")?;
                        if roughness <= 0.0 {
                            return Err(PovError::new(loc.clone(), "roughness must be positive"));
                        }
                    }
                    "reflection" => m.reflection = mean(c.value("a number or colour")?)?,
                    "metallic" => {
                        let v = c.opt_value().map(|v| v.float()).transpose();
                        let v = v.map_err(|e| PovError::new(loc.clone(), e))?;
                        highlight_metallic = Some(v.unwrap_or(1.0));
                    }
                    other => {
                        c.opt_value();
                        self.warn(loc, format!("finish `{other}` is read but not rendered"));
                    }
                },
                // a declared finish, amended by what follows
                Item::Block(inner) if inner.kind == "finish" => {
                    self.deeper(&inner.loc, |cx| cx.finish(&mut Cursor::new(inner), m))?;
                }
                Item::Block(inner) if inner.kind == "reflection" => {
                    // `reflection { [min,] max [metallic [m]] ... }`: the mean of min and max
                    // stands for POV-Ray's angle-dependent amount
                    let mut r = Cursor::new(inner);
                    let mut amounts = Vec::new();
                    while let Some(item) = r.next() {
                        match item {
                            Item::Value(v, l) => amounts.push(mean((v, l.clone()))?),
                            Item::Word(w, l) if w == "metallic" => {
                                let v = r.opt_value().map(|v| v.float()).transpose();
                                let v = v.map_err(|e| PovError::new(l.clone(), e))?;
                                reflection_metallic = Some(v.unwrap_or(1.0));
                            }
                            Item::Word(w, l) => {
                                r.opt_value();
                                self.warn(l, format!("reflection `{w}` is read but not rendered"));
                            }
                            other => self
                                .warn(&other.loc(), "this part of the reflection is not rendered"),
                        }
                    }
                    if !amounts.is_empty() {
                        m.reflection = amounts.iter().sum::<f64>() / amounts.len() as f64;
                    }
                }
                other => {
                    self.warn(&other.loc(), "this part of the finish is read but not rendered")
                }
            }
        }
        // POV-Ray's finish `metallic` tints the highlights, `reflection { metallic }` the
        // reflection; Sahne's `metallic` tints both: a tinted reflection is taken over a tinted
        // highlight, which shows less
        match (highlight_metallic, reflection_metallic) {
            (_, Some(r)) => m.metallic = NumberDesc::Value(r),
            (Some(h), None) if m.reflection == 0.0 => m.metallic = NumberDesc::Value(h),
            _ => {}
        }
        if let Some(p) = phong {
            m.specular = Some(NumberDesc::Value(p));
        } else if let Some(s) = blinn {
            // POV-Ray's specular: (N.H)^(1 / roughness)
            m.specular = Some(NumberDesc::Value(s));
            m.highlight = sahne_scene::desc::HighlightDesc::Blinn;
            m.shininess = 1.0 / roughness;
        }
        if let Some(e) = emission {
            m.ambient += e;
        }
        Ok(())
    }
}

/// POV-Ray lights a surface in proportion to how opaque its pigment is: its ambient and
/// diffuse terms are scaled by `1 - filter - transmit` (the light that passes is the
/// refracted ray's).
pub(in crate::scene) fn opacity_applied(mut m: MaterialDesc) -> MaterialDesc {
    if m.transparency > 0.0 {
        let opaque = (1.0 - m.transparency).max(0.0);
        m.ambient *= opaque;
        m.diffuse *= opaque;
    }
    m
}

/// A float, or the mean of a colour's red, green and blue.
fn mean((v, loc): (&crate::value::Value, Loc)) -> Result<f64, PovError> {
    if let crate::value::Value::Float(f) = v {
        return Ok(*f);
    }
    let c = v.color().map_err(|e| PovError::new(loc, e))?;
    Ok((c[0] + c[1] + c[2]) / 3.0)
}
