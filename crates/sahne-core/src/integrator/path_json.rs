//! The JSON form of a sampled path ([`SampledPath`]), shared by `sahne raytree --json` and the
//! web app's inspector.

use glam::Vec3;
use serde_json::{json, Value};

use super::path_record::{EmissionRecord, PathEnd, SampledPath};
use crate::light::Emitter;
use crate::math::Rgb;
use crate::raytree::json::label;
use crate::scene::Scene;

fn v(p: Vec3) -> Value {
    json!([p.x, p.y, p.z])
}

fn c(c: Rgb) -> Value {
    json!([c.r, c.g, c.b])
}

fn emission(e: &EmissionRecord) -> Value {
    json!({"le": c(e.le), "weight": e.weight, "contribution": c(e.contribution)})
}

/// The JSON form of a sampled path, shared by `sahne raytree --json` (path scenes) and the
/// web app's inspector: `{"integrator": "path", origin, direction, radiance, vertices: [..],
/// end: {reason, ..}}`; each vertex has `depth`, `point`, `normal`, `object` (index),
/// `name`, `material`, `throughput`, and `emission`, `light`, `bsdf`, `roulette` (or
/// null). Colours are linear RGB triples.
pub fn sampled_path_json(scene: &Scene, p: &SampledPath) -> Value {
    let vertices: Vec<Value> = p
        .vertices
        .iter()
        .map(|x| {
            let light = x.light.map(|l| {
                let (kind, index) = match l.emitter {
                    Emitter::Light(i) => ("light", Some(i)),
                    Emitter::Surface(prim) => ("surface", Some(prim)),
                    Emitter::Environment => ("environment", None),
                };
                let name = match l.emitter {
                    Emitter::Light(i) => format!("light {i}"),
                    Emitter::Surface(prim) => label(scene, scene.primitive(prim).object),
                    Emitter::Environment => "environment".to_string(),
                };
                json!({"emitter": kind, "index": index, "name": name, "pmf": l.pmf,
                       "direction": v(l.wi), "point": l.point.map(v), "li": c(l.li),
                       "pdf": l.pdf, "delta": l.delta, "bsdf_pdf": l.bsdf_pdf,
                       "weight": l.weight, "visibility": l.visibility,
                       "outcome": l.outcome.name(), "contribution": c(l.contribution)})
            });
            let bsdf = x.bsdf.map(|b| {
                json!({"direction": v(b.wi), "f": c(b.f), "pdf": b.pdf, "delta": b.delta,
                       "transmitted": b.transmitted, "lobe": b.lobe(), "weight": c(b.weight)})
            });
            let roulette = x.roulette.map(|r| json!({"q": r.q, "survived": r.survived}));
            json!({"depth": x.depth, "point": v(x.point), "normal": v(x.normal),
                   "front_face": x.front_face, "object": x.object,
                   "name": label(scene, x.object), "material": x.material,
                   "throughput": c(x.throughput), "emission": x.emission.as_ref().map(emission),
                   "light": light, "bsdf": bsdf, "roulette": roulette})
        })
        .collect();
    let mut end = json!({"reason": p.end.name()});
    match &p.end {
        PathEnd::Escaped { direction, emission: e, .. } => {
            end["direction"] = v(*direction);
            end["emission"] = emission(e);
        }
        PathEnd::HitLight { light, point, emission: e } => {
            end["light"] = json!(light);
            end["point"] = v(*point);
            end["emission"] = emission(e);
        }
        _ => {}
    }
    json!({"integrator": "path", "origin": v(p.origin), "direction": v(p.direction),
           "radiance": c(p.radiance), "vertices": vertices, "end": end})
}
