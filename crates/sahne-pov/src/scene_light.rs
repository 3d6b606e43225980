//! `light_source`: POV-Ray's lights to Sahne's `[[lights]]` (POV-Ray 3.7 manual, 3.4.4.1,
//! "Light Source"; the shapes of the spot, cylinder and area lights as measured on POV-Ray's
//! pictures, see `sahne_core::light::povray`).
//!
//! A point light is Sahne's point light; `spotlight` its spot (`radius`, `falloff`,
//! `tightness`, `point_at`); `parallel` a directional light starting on the plane through
//! the light's position; `cylinder` Sahne's cylinder light (defaults `radius 0.75 falloff 1`,
//! measured); `area_light` an area light of `model = "povray"` (`circular`, `orient`,
//! `jitter`, `adaptive` as POV-Ray samples its shadow; `area_illumination on` is Sahne's
//! model, each sample shading by itself), with a spotlight's cone when it is also one.
//! `fade_distance` with `fade_power` fade every kind. A `looks_like` object is drawn at the
//! light, casting no shadow (for any light: POV-Ray's casts none for its own only).
//! `projected_through`, `media_interaction` and `media_attenuation` are read and warned where
//! they would change the picture.

use sahne_scene::desc::{
    AreaLightDesc, AreaModelDesc, AreaSpotDesc, CylinderLightDesc, DirectionalLightDesc, FadeDesc,
    LightDesc, PointLightDesc, SpotLightDesc,
};
use sahne_scene::values::ColorDesc;

use super::{Cursor, Cx};
use crate::block::{Block, Item};
use crate::error::PovError;
use crate::transform::Affine;
use std::rc::Rc;

/// An `area_light`'s settings as read.
struct Area {
    u: [f64; 3],
    v: [f64; 3],
    n: [u32; 2],
}

fn len(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

impl Cx {
    /// `light_source { <pos>, colour .. }` to one of Sahne's lights (see the module's docs).
    pub(super) fn light(&mut self, b: &Block) -> Result<(), PovError> {
        // `light_source { Declared translate .. }`: the declared light's items, then these
        if let Some(Item::Block(first)) = b.items.first() {
            if first.kind == "light_source" {
                let mut merged = (**first).clone();
                merged.items.extend(b.items[1..].iter().cloned());
                merged.loc = b.loc.clone();
                return self.deeper(&b.loc, |cx| cx.light(&merged));
            }
        }
        let mut c = Cursor::new(b);
        let pos = c.vec3("the light's position")?;
        let mut color = [1.0; 3];
        let mut m = Affine::IDENTITY;
        let mut kind = "point";
        let mut parallel = false;
        // POV-Ray's defaults (manual 3.4.4.1.2 and 3.4.4.1.4); a cylinder's measured
        let mut point_at = None;
        let (mut radius, mut falloff, mut tightness) = (None, None, 0.0);
        let mut area: Option<Area> = None;
        let (mut circular, mut orient, mut jitter, mut area_illumination) =
            (false, false, false, false);
        let mut adaptive = None;
        let mut shadowless = false;
        let mut fade: (Option<f64>, Option<f64>) = (None, None);
        let mut looks: Vec<&Block> = Vec::new();
        while let Some(item) = c.next() {
            match item {
                Item::Value(v, loc) => {
                    let col = v.color().map_err(|e| PovError::new(loc.clone(), e))?;
                    color = self.rgb(&col, loc);
                }
                Item::Word(w, loc) => {
                    if let Some(t) = self.transform_word(w, loc, &mut c)? {
                        m = m.then(&t);
                        continue;
                    }
                    match w.as_str() {
                        "spotlight" => kind = "spot",
                        "cylinder" => kind = "cylinder",
                        "parallel" => parallel = true,
                        "point_at" => point_at = Some(c.vec3("a point")?),
                        "shadowless" => shadowless = true,
                        "fade_distance" => {
                            let d = c.float("a distance")?;
                            if d <= 0.0 {
                                return Err(PovError::new(
                                    loc.clone(),
                                    format!("fade_distance must be positive, found {d}"),
                                ));
                            }
                            fade.0 = Some(d);
                        }
                        "fade_power" => fade.1 = Some(c.float("a power")?.max(0.0)),
                        "radius" => radius = Some(c.float("a radius")?),
                        "falloff" => falloff = Some(c.float("a falloff")?),
                        "tightness" => tightness = c.float("a tightness")?.max(0.0),
                        "area_light" => {
                            let (u, v) = (c.vec3("an axis")?, c.vec3("an axis")?);
                            let (nu, nv) = (c.float("a count")?, c.float("a count")?);
                            let n = |x: f64| x.clamp(1.0, 64.0) as u32;
                            area = Some(Area { u, v, n: [n(nu), n(nv)] });
                        }
                        "circular" => circular = flag(&mut c),
                        "orient" => orient = flag(&mut c),
                        "jitter" => jitter = flag(&mut c),
                        "area_illumination" => area_illumination = flag(&mut c),
                        "adaptive" => adaptive = Some(c.float("a level")?.clamp(0.0, 16.0) as u32),
                        "media_interaction" | "media_attenuation" => {
                            // media are not rendered: neither is what the light does in them
                            c.opt_value();
                        }
                        other => {
                            c.opt_value();
                            self.warn(
                                loc,
                                format!("light_source `{other}` is read but not rendered"),
                            );
                        }
                    }
                }
                Item::Block(inner) if inner.kind == "looks_like" => looks.push(inner),
                Item::Block(inner) => {
                    let msg = match inner.kind.as_str() {
                        "projected_through" => {
                            "light_source `projected_through` is read but not rendered: the \
                             light shines everywhere"
                                .to_string()
                        }
                        k => format!("light_source `{k}` is read but not rendered"),
                    };
                    self.warn(&inner.loc, msg);
                }
            }
        }
        // `looks_like { object }`: the object moved to the light (and by its transforms),
        // casting no shadow (POV-Ray: none for its own light; Sahne's no_shadow is for all)
        for l in looks {
            let mut mat = self.default_mat.clone();
            mat.no_shadow = true;
            let ctx = super::Ctx { m: Affine::translate(pos).then(&m), mat: Some(Rc::new(mat)) };
            for item in &l.items {
                match item {
                    Item::Block(o) => self.object(o, &ctx)?,
                    other => self.warn(&other.loc(), "this part of looks_like is not rendered"),
                }
            }
        }
        let color = ColorDesc(color);
        let position = self.p(m.point(pos));
        // point_at moves with the light's transforms; POV-Ray's default is <0, 0, 1> for a
        // spotlight and the origin for parallel and cylinder lights
        let default_at = if kind == "spot" && !parallel { [0.0, 0.0, 1.0] } else { [0.0; 3] };
        let target = self.p(m.point(point_at.unwrap_or(default_at)));
        // POV-Ray fades only with both given (fade_power 0 is no fading)
        let fade = match fade {
            (Some(distance), Some(power)) if power > 0.0 => Some(FadeDesc { distance, power }),
            _ => None,
        };
        let toward = |what: &str| -> Result<(), PovError> {
            if target == position {
                return Err(PovError::new(
                    b.loc.clone(),
                    format!("a {what} light's point_at is its position"),
                ));
            }
            Ok(())
        };
        let base = |color: ColorDesc| (None::<String>, color, 1.0, shadowless);
        let (name, color, intensity, shadowless) = base(color);
        if area.is_some() && (kind == "cylinder" || parallel) {
            let what = if kind == "cylinder" { "cylinder" } else { "parallel" };
            self.warn(&b.loc, format!("an area {what} light is rendered as a {what} light"));
        }
        let light = match (kind, parallel, area) {
            ("cylinder", _, _) => {
                toward("cylinder")?;
                let radius = radius.unwrap_or(0.75).max(0.0);
                let falloff = falloff.unwrap_or(1.0).max(radius).max(1e-9);
                LightDesc::Cylinder(CylinderLightDesc {
                    name,
                    color,
                    intensity,
                    shadowless,
                    position,
                    look_at: target,
                    radius,
                    falloff_radius: Some(falloff),
                    tightness,
                    fade,
                })
            }
            (_, true, _) => {
                toward("parallel")?;
                if kind == "spot" {
                    self.warn(&b.loc, "a parallel spotlight is rendered as a parallel light");
                }
                LightDesc::Directional(DirectionalLightDesc {
                    name,
                    color,
                    intensity,
                    shadowless,
                    direction: [0, 1, 2].map(|i| target[i] - position[i]),
                    position: Some(position),
                    fade,
                })
            }
            ("spot", _, None) => {
                toward("spot")?;
                let (angle, falloff_angle) = cone(radius, falloff);
                LightDesc::Spot(SpotLightDesc {
                    name,
                    color,
                    intensity,
                    shadowless,
                    position,
                    look_at: target,
                    angle,
                    falloff_angle: Some(falloff_angle),
                    tightness,
                    fade,
                })
            }
            (_, _, Some(a)) => {
                let spot = if kind == "spot" {
                    toward("spot")?;
                    let (angle, falloff_angle) = cone(radius, falloff);
                    Some(AreaSpotDesc {
                        look_at: target,
                        angle,
                        falloff_angle: Some(falloff_angle),
                        tightness,
                    })
                } else {
                    None
                };
                // the axes turn with the light's transforms (not its translation)
                let axis = |a: [f64; 3]| {
                    let o = m.point([0.0; 3]);
                    let q = m.point(a);
                    self.p([q[0] - o[0], q[1] - o[1], q[2] - o[2]])
                };
                let (u, v) = (axis(a.u), axis(a.v));
                if orient && !(circular && (len(u) - len(v)).abs() <= 1e-6 * len(u).max(len(v))) {
                    // POV-Ray turns off orient then, and says so
                    self.warn(&b.loc, "orient needs circular and axes of one length: not applied");
                    orient = false;
                }
                LightDesc::Area(AreaLightDesc {
                    name,
                    color,
                    intensity,
                    shadowless,
                    position,
                    u,
                    v,
                    samples: a.n,
                    model: if area_illumination {
                        AreaModelDesc::Sahne
                    } else {
                        AreaModelDesc::Povray
                    },
                    circular,
                    orient,
                    jitter,
                    spot,
                    fade,
                    // Sahne's model has no lattice to adapt
                    adaptive: adaptive.filter(|_| !area_illumination),
                })
            }
            _ => LightDesc::Point(PointLightDesc {
                name,
                color,
                intensity,
                shadowless,
                position,
                falloff: Default::default(),
                fade,
            }),
        };
        self.desc.lights.push(light);
        Ok(())
    }
}

/// A spotlight's `(angle, falloff_angle)` in Sahne's terms from POV-Ray's `radius` (full
/// light) and `falloff` (none beyond), degrees.
fn cone(radius: Option<f64>, falloff: Option<f64>) -> (f64, f64) {
    let (radius, falloff) = (radius.unwrap_or(30.0), falloff.unwrap_or(45.0));
    let outer = falloff.max(radius).clamp(0.01, 179.9);
    (outer, radius.clamp(0.0, outer))
}

/// An area light's `circular`, `orient`, `jitter` or `area_illumination`, with its optional
/// boolean (`jitter off`): on without one.
fn flag(c: &mut Cursor) -> bool {
    c.opt_value().is_none_or(|v| !matches!(v.float(), Ok(f) if f == 0.0))
}

#[cfg(test)]
#[path = "scene_light_tests.rs"]
mod tests;
