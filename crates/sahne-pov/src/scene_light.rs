//! `light_source`: POV-Ray's lights to Sahne's `[[lights]]`.

use sahne_scene::desc::{
    AreaLightDesc, DirectionalLightDesc, FadeDesc, LightDesc, PointLightDesc, SpotLightDesc,
};
use sahne_scene::values::ColorDesc;

use super::{Cursor, Cx};
use crate::block::{Block, Item};
use crate::error::PovError;
use crate::transform::Affine;

impl Cx {
    /// `light_source { <pos>, colour .. }`: a point light, or with `spotlight`, `parallel` or
    /// `area_light`, Sahne's spot, directional or area light.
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
        // POV-Ray's defaults (manual 3.4.4.1.2 and 3.4.4.1.4)
        let (mut point_at, mut radius, mut falloff) = ([0.0, 0.0, 1.0], 30.0, 45.0);
        let mut area: Option<([f64; 3], [f64; 3], u32, u32)> = None;
        let mut shadowless = false;
        let mut fade: (Option<f64>, Option<f64>) = (None, None);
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
                        "parallel" => {
                            kind = "parallel";
                            point_at = [0.0; 3];
                        }
                        "point_at" => point_at = c.vec3("a point")?,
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
                        "radius" => radius = c.float("an angle in degrees")?,
                        "falloff" => falloff = c.float("an angle in degrees")?,
                        "area_light" => {
                            let (u, v) = (c.vec3("an axis")?, c.vec3("an axis")?);
                            let (nu, nv) = (c.float("a count")?, c.float("a count")?);
                            let n = |x: f64| x.clamp(1.0, 64.0) as u32;
                            area = Some((u, v, n(nu), n(nv)));
                        }
                        // sampling settings of an area light: Sahne jitters every light's
                        // stratified samples
                        "adaptive" | "jitter" | "orient" | "circular" | "area_illumination" => {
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
                Item::Block(inner) => {
                    let msg = format!("light_source `{}` is read but not rendered", inner.kind);
                    self.warn(&inner.loc, msg);
                }
            }
        }
        let color = ColorDesc(color);
        let position = self.p(m.point(pos));
        // point_at moves with the light's transforms
        let target = self.p(m.point(point_at));
        let light = match (kind, area) {
            ("spot", _) => {
                if area.is_some() {
                    self.warn(&b.loc, "an area spotlight is rendered as a spotlight");
                }
                let outer = falloff.max(radius).clamp(0.01, 179.9);
                LightDesc::Spot(sahne_scene::desc::SpotLightDesc {
                    name: None,
                    color,
                    intensity: 1.0,
                    shadowless: false,
                    position,
                    look_at: target,
                    angle: outer,
                    falloff_angle: Some(radius.clamp(0.0, outer)),
                })
            }
            ("parallel", _) => {
                let d = [0, 1, 2].map(|i| target[i] - position[i]);
                if d == [0.0; 3] {
                    return Err(PovError::new(
                        b.loc.clone(),
                        "a parallel light's point_at is its position",
                    ));
                }
                LightDesc::Directional(sahne_scene::desc::DirectionalLightDesc {
                    name: None,
                    color,
                    intensity: 1.0,
                    shadowless: false,
                    direction: d,
                })
            }
            (_, Some((u, v, nu, nv))) => {
                // the axes turn with the light's transforms (not its translation)
                let axis = |a: [f64; 3]| {
                    let o = m.point([0.0; 3]);
                    let q = m.point(a);
                    self.p([q[0] - o[0], q[1] - o[1], q[2] - o[2]])
                };
                LightDesc::Area(sahne_scene::desc::AreaLightDesc {
                    name: None,
                    color,
                    intensity: 1.0,
                    shadowless: false,
                    position,
                    u: axis(u),
                    v: axis(v),
                    samples: [nu, nv],
                })
            }
            _ => LightDesc::Point(PointLightDesc {
                name: None,
                color,
                intensity: 1.0,
                shadowless: false,
                position,
                falloff: Default::default(),
                // POV-Ray fades only with both given (fade_power 0 is no fading)
                fade: match fade {
                    (Some(distance), Some(power)) => Some(FadeDesc { distance, power }),
                    _ => None,
                },
            }),
        };
        if (kind != "point" || area.is_some()) && fade.0.is_some() && fade.1.is_some() {
            let kind = if area.is_some() { "area" } else { kind };
            self.warn(&b.loc, format!("the fading of a {kind} light is not rendered"));
        }
        let light = match light {
            LightDesc::Point(l) => LightDesc::Point(PointLightDesc { shadowless, ..l }),
            LightDesc::Directional(l) => {
                LightDesc::Directional(DirectionalLightDesc { shadowless, ..l })
            }
            LightDesc::Spot(l) => LightDesc::Spot(SpotLightDesc { shadowless, ..l }),
            LightDesc::Area(l) => LightDesc::Area(AreaLightDesc { shadowless, ..l }),
        };
        self.desc.lights.push(light);
        Ok(())
    }
}
