//! `[[lights]]` to the core's lights.

use sahne_core::light::{AreaOptions, Beam, Falloff, Light, SpotCone};
use sahne_core::math::Vec3;

use super::{rgb, v3};
use crate::desc::*;

fn fade(f: Option<FadeDesc>) -> Falloff {
    f.map_or(Falloff::None, |f| Falloff::Fade {
        distance: f.distance as f32,
        power: f.power as f32,
    })
}

/// The cosines of a validated cone's outer and inner half-angles (degrees).
fn cone(angle: f64, falloff_angle: Option<f64>) -> (f32, f32) {
    let outer = (angle as f32).to_radians();
    let inner = falloff_angle.map_or(outer, |f| (f as f32).to_radians());
    (outer.cos(), inner.cos())
}

/// The core's light of a validated description.
pub(super) fn light(l: &LightDesc) -> Light {
    let (color, intensity) = l.color_intensity();
    let power = rgb(color) * intensity as f32;
    match l {
        LightDesc::Point(p) => Light::Point {
            position: v3(&p.position),
            intensity: power,
            falloff: match (p.falloff, p.fade) {
                (_, Some(f)) => fade(Some(f)),
                (FalloffDesc::None, None) => Falloff::None,
                (FalloffDesc::InverseSquare, None) => Falloff::InverseSquare,
            },
        },
        LightDesc::Directional(d) => {
            let to_light = -v3(&d.direction).normalize();
            match &d.position {
                None => Light::Directional { to_light, intensity: power },
                Some(at) => Light::Parallel {
                    position: v3(at),
                    to_light,
                    beam: None,
                    intensity: power,
                    falloff: fade(d.fade),
                },
            }
        }
        LightDesc::Spot(s) => {
            let (cos_outer, cos_inner) = cone(s.angle, s.falloff_angle);
            Light::Spot {
                position: v3(&s.position),
                axis: (v3(&s.look_at) - v3(&s.position)).normalize(),
                cos_outer,
                cos_inner,
                intensity: power,
                tightness: s.tightness as f32,
                falloff: fade(s.fade),
            }
        }
        LightDesc::Cylinder(c) => {
            let radius = c.radius as f32;
            Light::Parallel {
                position: v3(&c.position),
                to_light: (v3(&c.position) - v3(&c.look_at)).normalize(),
                beam: Some(Beam {
                    radius,
                    falloff: c.falloff_radius.map_or(radius, |f| f as f32),
                    tightness: c.tightness as f32,
                }),
                intensity: power,
                falloff: fade(c.fade),
            }
        }
        LightDesc::Area(a) => {
            let center: Vec3 = v3(&a.position);
            // Sahne's plain area light unless an option is set (which keeps plain ones as they
            // were, to the bit)
            let plain = a.model == AreaModelDesc::Sahne
                && !a.circular
                && !a.orient
                && a.jitter
                && a.spot.is_none()
                && a.fade.is_none();
            let options = (!plain).then(|| {
                Box::new(AreaOptions {
                    povray: a.model == AreaModelDesc::Povray,
                    circular: a.circular,
                    orient: a.orient,
                    jitter: a.jitter,
                    cone: a.spot.as_ref().map(|s| {
                        let (cos_outer, cos_inner) = cone(s.angle, s.falloff_angle);
                        SpotCone {
                            axis: (v3(&s.look_at) - center).normalize(),
                            cos_outer,
                            cos_inner,
                            tightness: s.tightness as f32,
                        }
                    }),
                    falloff: fade(a.fade),
                    adaptive: a.adaptive,
                })
            });
            Light::Area {
                center,
                u: v3(&a.u),
                v: v3(&a.v),
                nu: a.samples[0],
                nv: a.samples[1],
                intensity: power,
                options,
            }
        }
    }
}
