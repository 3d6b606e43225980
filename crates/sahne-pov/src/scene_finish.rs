//! Finishes and interiors: POV-Ray's `finish { .. }` and `interior { .. }` as the keys of a
//! "whitted" material (see the module docs of [`crate::scene`]). POV-Ray's terms that Sahne's
//! Whitted formula lacks are the material's additions: `reflection { min max fresnel falloff
//! exponent metallic }` (`reflection_min`, `reflection_color`, ...), the finish's `metallic`
//! with POV-Ray's angle-dependent weight (`highlight_metallic`, `metallic_fresnel`),
//! `conserve_energy`, the interior's fade (`fade_distance`, `fade_power`, `fade_color`) and
//! shadows tinted by filtering surfaces (`filter_shadows`).

use sahne_scene::desc::MaterialDesc;
use sahne_scene::values::{ColorDesc, NumberDesc};

use super::{Cursor, Cx};
use crate::block::{Block, Item};
use crate::error::{Loc, PovError};

impl Cx {
    /// Applies the items of an `interior { .. }` block to `m`.
    pub(super) fn interior(
        &mut self,
        c: &mut Cursor,
        m: &mut MaterialDesc,
    ) -> Result<(), PovError> {
        let (mut distance, mut power, mut color) = (None, None, None);
        while let Some(item) = c.next() {
            match item {
                Item::Word(w, loc) => match w.as_str() {
                    "ior" => m.ior = Some(c.float("a number")?),
                    "fade_distance" => distance = Some(c.float("a number")?),
                    "fade_power" => power = Some(c.float("a number")?),
                    "fade_color" | "fade_colour" => {
                        let v = c.color("a colour")?;
                        color = Some([v[0], v[1], v[2]]);
                    }
                    other => {
                        // `caustics`, `dispersion`, `dispersion_samples`: photons' and
                        // spectral terms, read and not drawn
                        c.opt_value();
                        self.warn(loc, format!("interior `{other}` is read but not rendered"));
                    }
                },
                Item::Block(b) if b.kind == "interior" => {
                    // a declared interior, amended by what follows
                    self.deeper(&b.loc, |cx| cx.interior(&mut Cursor::new(b), m))?;
                }
                other => {
                    self.warn(&other.loc(), "this part of the interior is read but not rendered")
                }
            }
        }
        let (d, p) = (distance.or(m.fade_distance), power.or(m.fade_power));
        if let Some(d) = d.filter(|&d| d > 0.0) {
            // POV-Ray fades only with a fade distance; its fade power is 0 by default (the same
            // fade at every depth) and its fade colour black
            if p.is_some_and(|p| p < 0.0) {
                return Err(PovError::new(c.block.loc.clone(), "fade_power must not be negative"));
            }
            m.fade_distance = Some(d);
            m.fade_power = Some(p.unwrap_or(0.0));
            let fc = color.or(m.fade_color.as_ref().map(|c| c.0)).unwrap_or([0.0; 3]);
            m.fade_color = Some(ColorDesc(fc.map(|v| v.max(0.0))));
        } else if d.is_some() {
            // fade_distance 0: no fade
            (m.fade_distance, m.fade_power, m.fade_color) = (None, None, None);
        }
        Ok(())
    }

    pub(super) fn finish(&mut self, c: &mut Cursor, m: &mut MaterialDesc) -> Result<(), PovError> {
        let mut roughness = 0.05;
        let mut blinn: Option<f64> = None;
        let mut phong: Option<f64> = None;
        let mut emission: Option<f64> = None;
        while let Some(item) = c.next() {
            match item {
                Item::Word(w, loc) => match w.as_str() {
                    "ambient" => {
                        let a = mean(c.value("a number or colour")?)?;
                        if a < 0.0 {
                            // POV-Ray subtracts light with it; Sahne's ambient is >= 0
                            self.warn(loc, format!("a negative ambient is drawn as 0, found {a}"));
                        }
                        m.ambient = a.max(0.0);
                    }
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
                    "reflection" => {
                        // the old form: the same reflection at every angle
                        set_reflection(m, rgb(c.value("a number or colour")?)?);
                        m.reflection_min = None;
                        m.reflection_fresnel = false;
                    }
                    "reflection_exponent" => m.reflection_exponent = Some(positive(c, loc)?),
                    "metallic" => {
                        // POV-Ray tints the highlight by `1 + metallic (1 - F) (C - 1)`, F its
                        // empirical Fresnel curve of the angle to the light
                        m.highlight_metallic = Some(flag(c, loc)?);
                        m.metallic_fresnel = true;
                    }
                    "conserve_energy" => m.conserve_energy = flag(c, loc)? != 0.0,
                    other => {
                        c.opt_value();
                        self.warn(loc, format!("finish `{other}` is read but not rendered"));
                    }
                },
                // a declared finish, amended by what follows
                Item::Block(inner) if inner.kind == "finish" => {
                    self.deeper(&inner.loc, |cx| cx.finish(&mut Cursor::new(inner), m))?;
                }
                Item::Block(inner) if inner.kind == "reflection" => self.reflection(inner, m)?,
                other => {
                    self.warn(&other.loc(), "this part of the finish is read but not rendered")
                }
            }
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

    /// `reflection { [min,] max [fresnel [on]] [falloff F] [exponent E] [metallic [M]] }`: the
    /// reflection varies from min at normal incidence to max at grazing incidence, by
    /// `(1 - cos)^falloff` or by Fresnel with the interior's ior. One amount is both min and max,
    /// unless `fresnel`: then min is 0 (as POV-Ray 3.7 renders `reflection { 0.8 fresnel }`).
    fn reflection(&mut self, b: &Block, m: &mut MaterialDesc) -> Result<(), PovError> {
        let mut r = Cursor::new(b);
        let mut amounts = Vec::new();
        let mut fresnel = false;
        while let Some(item) = r.next() {
            match item {
                Item::Value(v, l) => amounts.push(rgb((v, l.clone()))?),
                Item::Word(w, l) => match w.as_str() {
                    "fresnel" => fresnel = flag(&mut r, l)? != 0.0,
                    "falloff" => m.reflection_falloff = Some(positive(&mut r, l)?),
                    "exponent" => m.reflection_exponent = Some(positive(&mut r, l)?),
                    "metallic" => {
                        // `1 + metallic (1 - F) (C - 1)`, F of the angle to the eye
                        m.reflection_metallic = Some(flag(&mut r, l)?);
                        m.metallic_fresnel = true;
                    }
                    _ => {
                        r.opt_value();
                        self.warn(l, format!("reflection `{w}` is read but not rendered"));
                    }
                },
                other => self.warn(&other.loc(), "this part of the reflection is not rendered"),
            }
        }
        let (min, max) = match amounts[..] {
            [] => return Ok(()),
            [max] if fresnel => ([0.0; 3], max),
            [max] => (max, max),
            [min, max, ..] => (min, max),
        };
        set_reflection(m, max);
        m.reflection_fresnel = fresnel;
        // the same at every angle: no variation to draw
        m.reflection_min = (min != max || fresnel).then_some(ColorDesc(min));
        Ok(())
    }
}

/// Sets the reflection to the colour `c`: Sahne's number where it is grey, otherwise 1 and the
/// colour (`reflection_color`).
fn set_reflection(m: &mut MaterialDesc, c: [f64; 3]) {
    if c[0] == c[1] && c[1] == c[2] {
        m.reflection = c[0].max(0.0);
        m.reflection_color = None;
    } else {
        m.reflection = 1.0;
        m.reflection_color = Some(ColorDesc(c.map(|v| v.max(0.0))));
    }
}

/// A word's optional number (POV-Ray's `metallic`, `fresnel on`, `conserve_energy`): 1 when
/// none follows.
fn flag(c: &mut Cursor, loc: &Loc) -> Result<f64, PovError> {
    let v = c.opt_value().map(|v| v.float()).transpose();
    Ok(v.map_err(|e| PovError::new(loc.clone(), e))?.unwrap_or(1.0))
}

/// A word's number, which must be positive.
fn positive(c: &mut Cursor, loc: &Loc) -> Result<f64, PovError> {
    let v = c.float("a number")?;
    if v.is_nan() || v <= 0.0 {
        return Err(PovError::new(loc.clone(), format!("must be positive, found {v}")));
    }
    Ok(v)
}

/// A float as a grey, or a colour's red, green and blue.
fn rgb((v, loc): (&crate::value::Value, Loc)) -> Result<[f64; 3], PovError> {
    if let crate::value::Value::Float(f) = v {
        return Ok([*f; 3]);
    }
    let c = v.color().map_err(|e| PovError::new(loc, e))?;
    Ok([c[0], c[1], c[2]])
}

/// POV-Ray lights a surface in proportion to how opaque its pigment is: its ambient and
/// diffuse terms are scaled by `1 - filter - transmit` (the light that passes is the
/// refracted ray's); its shadows are tinted as its refracted light.
pub(in crate::scene) fn opacity_applied(mut m: MaterialDesc) -> MaterialDesc {
    if m.transparency > 0.0 {
        // POV-Ray's shadow rays pass a surface as its refracted light does, `filter * C +
        // transmit`
        m.filter_shadows = true;
        let opaque = (1.0 - m.transparency).max(0.0);
        m.ambient *= opaque;
        m.diffuse *= opaque;
    }
    if let sahne_scene::values::TextureDesc::Table(
        sahne_scene::values::TextureTableDesc::Pattern { see_through: Some(_), .. },
    ) = &m.color
    {
        // a transparency that varies over the surface: its shadows vary with it
        m.filter_shadows = true;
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

#[cfg(test)]
#[path = "scene_finish_tests.rs"]
mod tests;
