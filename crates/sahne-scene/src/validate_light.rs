//! The rules of `[[lights]]`.

use super::Problems;
use crate::desc::*;
use crate::error::KeyPath;

pub(super) fn light(p: &mut Problems, path: &KeyPath, l: &LightDesc) {
    let (color, intensity) = l.color_intensity();
    p.color(path, "color", color);
    p.non_negative(path, "intensity", intensity);
    match l {
        LightDesc::Point(pl) => {
            p.vector(path, "position", &pl.position);
            if let Some(f) = pl.fade {
                fade(p, path, &f);
                if pl.falloff != FalloffDesc::None {
                    p.add(path.key("fade"), "fades a light of `falloff = \"none\"` only");
                }
            }
        }
        LightDesc::Directional(d) => {
            p.direction(path, "direction", &d.direction);
            if let Some(at) = &d.position {
                p.vector(path, "position", at);
            }
            if let Some(f) = d.fade {
                fade(p, path, &f);
                if d.position.is_none() {
                    p.add(path.key("fade"), "fades from the light's plane: needs `position`");
                }
            }
        }
        LightDesc::Spot(s) => {
            let ok =
                p.vector(path, "position", &s.position) & p.vector(path, "look_at", &s.look_at);
            if ok && s.position == s.look_at {
                p.add(path.key("look_at"), "must differ from position");
            }
            cone(p, path, s.angle, s.falloff_angle);
            p.non_negative(path, "tightness", s.tightness);
            if let Some(f) = s.fade {
                fade(p, path, &f);
            }
        }
        LightDesc::Cylinder(c) => {
            let ok =
                p.vector(path, "position", &c.position) & p.vector(path, "look_at", &c.look_at);
            if ok && c.position == c.look_at {
                p.add(path.key("look_at"), "must differ from position");
            }
            p.non_negative(path, "radius", c.radius);
            if let Some(f) = c.falloff_radius {
                if p.finite(path, "falloff_radius", f) && !(f >= c.radius && f > 0.0) {
                    p.add(
                        path.key("falloff_radius"),
                        format!("must be positive and at least radius ({}), found {f}", c.radius),
                    );
                }
            } else if c.radius == 0.0 {
                p.add(path.key("radius"), "must be positive without a `falloff_radius`");
            }
            p.non_negative(path, "tightness", c.tightness);
            if let Some(f) = c.fade {
                fade(p, path, &f);
            }
        }
        LightDesc::Area(a) => {
            p.vector(path, "position", &a.position);
            p.direction(path, "u", &a.u);
            p.direction(path, "v", &a.v);
            if a.samples.contains(&0) {
                p.add(
                    path.key("samples"),
                    format!("must be at least [1, 1], found {:?}", a.samples),
                );
            } else if a.samples[0] as u64 * a.samples[1] as u64 > 4096 {
                p.add(
                    path.key("samples"),
                    format!("at most 4096 samples per light, found {:?}", a.samples),
                );
            }
            if let Some(s) = &a.spot {
                let at = path.key("spot");
                if p.vector(&at, "look_at", &s.look_at) && s.look_at == a.position {
                    p.add(at.key("look_at"), "must differ from the light's position");
                }
                cone(p, &at, s.angle, s.falloff_angle);
                p.non_negative(&at, "tightness", s.tightness);
            }
            if let Some(f) = a.fade {
                fade(p, path, &f);
            }
            if a.adaptive.is_some() && a.model != AreaModelDesc::Povray {
                p.add(path.key("adaptive"), "needs `model = \"povray\"` (its lattice)");
            }
        }
    }
}

/// `fade = { distance, power }` of the light at `path`.
fn fade(p: &mut Problems, path: &KeyPath, f: &FadeDesc) {
    let at = path.key("fade");
    p.positive(&at, "distance", f.distance);
    p.non_negative(&at, "power", f.power);
}

/// A spot's `angle` and `falloff_angle` at `path`.
fn cone(p: &mut Problems, path: &KeyPath, angle: f64, falloff: Option<f64>) {
    if p.finite(path, "angle", angle) && !(angle > 0.0 && angle < 180.0) {
        p.add(path.key("angle"), format!("must be between 0 and 180 degrees, found {angle}"));
    }
    if let Some(f) = falloff {
        if p.finite(path, "falloff_angle", f) && !(0.0..=angle).contains(&f) {
            p.add(
                path.key("falloff_angle"),
                format!("must be between 0 and angle ({angle}), found {f}"),
            );
        }
    }
}
