//! What the reader asks of an object's geometry while it reads: `min_extent(O)` and
//! `max_extent(O)` (the corners of its bounding box), `trace(O, A, B [, N])` (where the ray
//! from A along B first meets it, and its normal there) and `inside(O, P)`. Each converts the
//! object alone and builds it: the same geometry the scene renders. The last object built is
//! kept, as loops trace the same one again and again.

use std::rc::Rc;

use glam::Vec3;
use sahne_core::geometry::Ray;
use sahne_core::scene::Scene;
use sahne_io::MemoryResolver;

use crate::block::{Block, Item};
use crate::error::{Loc, PovError};
use crate::reader::{FrameKind, Reader};
use crate::value::Value;

/// POV-Ray's bound of what has none (a plane): its "huge" extent.
const HUGE: f64 = 2e10;

/// A point or direction between POV-Ray's space and Sahne's: the converter mirrors z.
fn mirrored(v: [f64; 3]) -> Vec3 {
    Vec3::new(v[0] as f32, v[1] as f32, -v[2] as f32)
}

fn unmirrored(v: Vec3) -> Value {
    Value::Vector(vec![f64::from(v.x), f64::from(v.y), -f64::from(v.z)])
}

impl Reader<'_> {
    /// The object `b` converted alone and built (the last one asked for is kept).
    fn built(&mut self, b: &Rc<Block>, name: &str, loc: &Loc) -> Result<Rc<Scene>, PovError> {
        if let Some((kept, scene)) = &self.geometry {
            if Rc::ptr_eq(kept, b) {
                return Ok(scene.clone());
            }
        }
        let items = vec![Item::Block(b.clone())];
        // a text object's font, looked up as the scene's fonts are (beside the scene first)
        let dir = self.frames.iter().find_map(|f| match &f.kind {
            FrameKind::File { dir, .. } => Some(dir.clone()),
            FrameKind::Macro { .. } => None,
        });
        let scene_file = dir.unwrap_or_default().join("scene.pov");
        let fonts = crate::fonts_of(&items, &scene_file, self.opts, self.loader);
        let read = crate::Read { items, warnings: Vec::new(), messages: Vec::new(), fonts };
        let built =
            crate::scene::convert(&read).map_err(|e| self.fail(loc, format!("{name}: {e}")))?;
        let built = sahne_scene::build(built.desc, &MemoryResolver::new(), name)
            .map_err(|e| self.fail(loc, format!("{name}: the object cannot be built: {e}")))?;
        let scene = Rc::new(built.scene);
        self.geometry = Some((b.clone(), scene.clone()));
        Ok(scene)
    }

    /// `min_extent(object)` or `max_extent(object)`, in POV-Ray's space.
    pub(crate) fn extent(&mut self, name: &str, loc: &Loc) -> Result<Value, PovError> {
        let args = self.args()?;
        let Some((Value::Block(b), _)) = args.first() else {
            return Err(self.fail(loc, format!("{name} takes an object")));
        };
        let scene = self.built(b, name, loc)?;
        let bounds = scene.bounds();
        let (lo, hi) = (bounds.min.as_dvec3(), bounds.max.as_dvec3());
        let clamp = |v: f64| if v.is_finite() { v.clamp(-HUGE, HUGE) } else { v.signum() * HUGE };
        if !(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z) {
            // nothing bounded (a plane alone): POV-Ray's huge box
            let s = if name == "min_extent" { -HUGE } else { HUGE };
            return Ok(Value::Vector(vec![s; 3]));
        }
        // the converter mirrors POV-Ray's z into Sahne's space: mirror it back
        let v = if name == "min_extent" { [lo.x, lo.y, -hi.z] } else { [hi.x, hi.y, -lo.z] };
        Ok(Value::Vector(v.map(clamp).to_vec()))
    }

    /// `trace(object, start, direction [, normal])`: the first point where the ray meets the
    /// object's surface, and in the identifier `normal` (if given) the surface's outward
    /// normal there (the shape's, not leaned by a `normal` pattern); where it meets nothing,
    /// `<0, 0, 0>` for both, as POV-Ray gives.
    pub(crate) fn trace(&mut self, loc: &Loc) -> Result<Value, PovError> {
        self.expect("(")?;
        let saved = std::mem::take(&mut self.in_vector);
        let args = (|| {
            let b = self.expr()?;
            self.expect(",")?;
            let from = self.expr()?;
            self.expect(",")?;
            let dir = self.expr()?;
            let normal = if self.eat(",")? { Some(self.raw_name()?) } else { None };
            self.expect(")")?;
            Ok((b, from, dir, normal))
        })();
        self.in_vector = saved;
        let (b, from, dir, normal) = args?;
        let Value::Block(b) = b else {
            return Err(self.fail(loc, "trace takes an object, a start point and a direction"));
        };
        let from = from.vec3().map_err(|m| self.fail(loc, format!("trace's start: {m}")))?;
        let dir = dir.vec3().map_err(|m| self.fail(loc, format!("trace's direction: {m}")))?;
        let scene = self.built(&b, "trace", loc)?;
        let d = mirrored(dir);
        let (point, n) = if d.length_squared() > 0.0 && d.is_finite() {
            let ray = Ray::new(mirrored(from), d);
            match scene.intersect(&ray, f32::INFINITY) {
                Some(hit) => {
                    let si = scene.interaction(&ray, &hit, false);
                    (unmirrored(si.p), unmirrored(si.ng.normalize_or_zero()))
                }
                None => (Value::Vector(vec![0.0; 3]), Value::Vector(vec![0.0; 3])),
            }
        } else {
            (Value::Vector(vec![0.0; 3]), Value::Vector(vec![0.0; 3]))
        };
        if let Some(name) = normal {
            // the identifier where it is declared (a macro's #local), else a new global one
            let scope = (0..self.scopes.len()).rev().find(|&i| self.scopes[i].contains_key(&name));
            if !self.assign_through_reference(&name, &n) {
                self.scopes[scope.unwrap_or(0)].insert(name, n);
            }
        }
        Ok(point)
    }

    /// `inside(object, point)`: 1 where the point lies inside the object's solid, else 0 (a
    /// mesh, disc or other surface without an inside contains nothing).
    pub(crate) fn inside(&mut self, loc: &Loc) -> Result<Value, PovError> {
        let args = self.args()?;
        let (Some((Value::Block(b), _)), Some((p, _)), 2) = (args.first(), args.get(1), args.len())
        else {
            return Err(self.fail(loc, "inside takes an object and a point"));
        };
        let p = p.vec3().map_err(|m| self.fail(loc, format!("inside's point: {m}")))?;
        let scene = self.built(b, "inside", loc)?;
        Ok(Value::Float(f64::from(u8::from(scene.contains(mirrored(p))))))
    }
}

#[cfg(test)]
mod tests {
    use crate::{read_str, Options};

    #[test]
    fn the_extents_of_an_object_are_its_bounding_box_in_povray_space() {
        let text = "#declare O = union { sphere { <1, 2, 3>, 1 } box { <-2, 0, 0>, <0, 1, 5> } }\n\
                    #declare A = min_extent(O)\n#declare B = max_extent(O)\n\
                    box { A.x A.y A.z B.x B.y B.z }";
        let r = read_str(text, "e.pov", &Options::default()).unwrap();
        let crate::Item::Block(b) = &r.items[0] else { panic!() };
        let got: Vec<f64> = b
            .items
            .iter()
            .filter_map(|i| match i {
                crate::Item::Value(crate::Value::Float(f), _) => Some(*f),
                _ => None,
            })
            .collect();
        let want = [-2.0, 0.0, 0.0, 2.0, 3.0, 5.0];
        assert_eq!(got.len(), 6);
        for (g, w) in got.iter().zip(want) {
            assert!((g - w).abs() < 1e-4, "{got:?}");
        }
    }

    fn floats(text: &str) -> Vec<f64> {
        let r = read_str(text, "e.pov", &Options::default()).unwrap();
        let crate::Item::Block(b) = &r.items[0] else { panic!() };
        b.items
            .iter()
            .filter_map(|i| match i {
                crate::Item::Value(crate::Value::Float(f), _) => Some(*f),
                _ => None,
            })
            .collect()
    }

    #[test]
    fn trace_finds_where_a_ray_meets_the_object_and_its_normal_in_povray_space() {
        // a ball at z = 3 (POV-Ray's z, mirrored in Sahne's space), met from the front and
        // from its side; a ray past it meets nothing
        let text =
            "#declare O = difference { sphere { <0, 0, 3>, 1 } box { <-2, -2, 3>, <2, 2, 5> } }\n\
                    #declare P = trace(O, <0, 0, -5>, z, N)\n\
                    #macro Side() #local M = <9, 9, 9>; #local S = trace(O, <5, 0, 2.5>, -x, M) \
                    S.x M.x #end\n\
                    #declare Q = trace(O, <5, 5, 0>, x, Miss)\n\
                    box { P.x P.y P.z N.x N.y N.z Side() Q.x vlength(Miss) }";
        let got = floats(text);
        let side = (1.0f64 - 0.25).sqrt();
        let want = [0.0, 0.0, 2.0, 0.0, 0.0, -1.0, side, side, 0.0, 0.0];
        assert_eq!(got.len(), want.len(), "{got:?}");
        for (g, w) in got.iter().zip(want) {
            assert!((g - w).abs() < 1e-4, "{got:?}");
        }
    }

    #[test]
    fn inside_tells_points_in_the_solid_from_points_out_of_it() {
        let text = "#declare O = difference { sphere { 0, 1 } sphere { <1, 0, 0>, 0.5 } }\n\
                    #declare T = object { O translate 5*z }\n\
                    box { inside(O, <0, 0, 0.5>) inside(O, <0.9, 0, 0>) inside(O, <0, 2, 0>) \
                    inside(T, <0, 0, 5>) }";
        assert_eq!(floats(text), [1.0, 0.0, 0.0, 1.0]);
    }
}
