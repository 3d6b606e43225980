//! POV-Ray's constructive solid geometry ("POV-Ray 3.7 reference", 2.4.4) as Sahne's `csg`
//! objects: `union` (flattened where it stands alone, a `union` node inside a CSG), `merge`,
//! `intersection`, `difference`, `inverse` on any object, `clipped_by { objects }` (an
//! intersection with clip-only operands, whose surfaces are not drawn: the object is open
//! where it is clipped and its inside shows through the cut, as in POV-Ray) and `bounded_by`
//! (a bound for speed only: read and not needed; `clipped_by { bounded_by }` clips by the
//! bound). The operands' textures are their own, inherited from the CSG where they have none,
//! and their transforms are folded into each operand, so the `csg` itself has neither.
//!
//! A disc or triangle in a CSG encloses no volume: it is left out with a warning (POV-Ray draws
//! such operands but cannot classify points against them either). A difference whose first
//! operand is left out is left out too.

use sahne_scene::desc::{CsgChildDesc, CsgDesc, CsgOperationDesc, ObjectDesc};

use super::{is_object, Ctx, Cx};
use crate::block::{Block, Item};
use crate::error::PovError;

/// The CSG operation of a block kind (`object` groups its one child like a union).
pub(super) fn operation(kind: &str) -> Option<CsgOperationDesc> {
    Some(match kind {
        "union" | "object" => CsgOperationDesc::Union,
        "merge" => CsgOperationDesc::Merge,
        "intersection" => CsgOperationDesc::Intersection,
        "difference" => CsgOperationDesc::Difference,
        _ => return None,
    })
}

/// The modifiers of an object block that need CSG.
#[derive(Default)]
pub(super) struct Modifiers<'b> {
    /// `inverse`.
    pub inverse: bool,
    /// The objects of `clipped_by { .. }`.
    pub clips: Vec<&'b Block>,
    /// The objects of `bounded_by { .. }`.
    bounds: Vec<&'b Block>,
    /// `clipped_by { bounded_by }`: the bound clips.
    clip_by_bound: bool,
}

/// An operand as a scene object of its own: a `csg` of it alone where it is complemented.
pub(super) fn alone(c: CsgChildDesc) -> ObjectDesc {
    if !c.inverse && !c.clip_only {
        return c.object;
    }
    csg(CsgOperationDesc::Intersection, vec![c])
}

fn csg(operation: CsgOperationDesc, children: Vec<CsgChildDesc>) -> ObjectDesc {
    ObjectDesc::Csg(Box::new(CsgDesc {
        name: None,
        material: None,
        transform: None,
        operation,
        children,
        inverse: false,
    }))
}

fn operand(object: ObjectDesc) -> CsgChildDesc {
    CsgChildDesc { object, inverse: false, clip_only: false }
}

impl Cx {
    /// Reads a `clipped_by` or `bounded_by` block into `mods`.
    pub(super) fn clip_or_bound<'b>(&mut self, b: &'b Block, mods: &mut Modifiers<'b>) {
        let clip = b.kind == "clipped_by";
        for item in &b.items {
            match item {
                Item::Block(o) if is_object(&o.kind) => {
                    if clip {
                        mods.clips.push(o)
                    } else {
                        mods.bounds.push(o)
                    }
                }
                // `clipped_by { bounded_by }` clips by the bound; `bounded_by { clipped_by }`
                // bounds by the clip, which changes nothing in the picture
                Item::Word(w, _) if clip && w == "bounded_by" => mods.clip_by_bound = true,
                Item::Word(w, _) if !clip && w == "clipped_by" => {}
                other => {
                    let msg = format!("this part of `{}` is read but not rendered", b.kind);
                    self.warn(&other.loc(), msg);
                }
            }
        }
    }

    /// The CSG of block `b` (`union`, `object`, `merge`, `intersection`, `difference`) over
    /// `children` under `inner`; `None` when no operand is left (or a difference lost its
    /// first one), with a warning.
    pub(super) fn operation(
        &mut self,
        b: &Block,
        children: &[&Block],
        inner: &Ctx,
    ) -> Result<Option<CsgChildDesc>, PovError> {
        let Some(op) = operation(&b.kind) else { return Ok(None) };
        let mut operands = Vec::new();
        for (i, child) in children.iter().enumerate() {
            let before = operands.len();
            self.solid(child, inner, true, &mut operands)?;
            if i == 0 && operands.len() == before && op == CsgOperationDesc::Difference {
                let msg =
                    "the first operand of this difference is not rendered: difference left out";
                self.warn(&b.loc, msg);
                return Ok(None);
            }
        }
        if operands.is_empty() {
            self.warn(&b.loc, format!("this `{}` has no operand that is rendered", b.kind));
            return Ok(None);
        }
        if b.kind == "object" && operands.len() == 1 {
            return Ok(operands.pop());
        }
        Ok(Some(operand(csg(op, operands))))
    }

    /// `made` with the modifiers of its block: complemented by `inverse`, and intersected with
    /// its clipping objects (placed as the object is, under `inner`) as clip-only operands.
    pub(super) fn modified(
        &mut self,
        mut made: CsgChildDesc,
        mods: Modifiers,
        inner: &Ctx,
    ) -> Result<CsgChildDesc, PovError> {
        made.inverse ^= mods.inverse;
        let mut clips = mods.clips;
        if mods.clip_by_bound {
            clips.extend(mods.bounds);
        }
        if clips.is_empty() {
            return Ok(made);
        }
        let ctx = Ctx { m: inner.m, mat: None };
        let mut cut = Vec::new();
        for clip in clips {
            self.solid(clip, &ctx, true, &mut cut)?;
        }
        cut.iter_mut().for_each(|c| c.clip_only = true);
        let mut children = vec![made];
        children.extend(cut);
        Ok(operand(csg(CsgOperationDesc::Intersection, children)))
    }
}

#[cfg(test)]
mod tests {
    use sahne_scene::desc::{CsgChildDesc, CsgDesc, CsgOperationDesc, ObjectDesc};
    use sahne_scene::values::{ColorDesc, MaterialRef, TextureDesc};
    use sahne_scene::{apply_overrides, OverrideSource, Overrides};

    use crate::scene::{convert, Converted};
    use crate::{read_str, Options};

    fn conv(text: &str) -> Converted {
        let mut c = convert(&read_str(text, "s.pov", &Options::default()).unwrap()).unwrap();
        // what the reader makes is a valid scene
        apply_overrides(&mut c.desc, &Overrides::default(), OverrideSource::Cli, "s.pov")
            .unwrap_or_else(|e| panic!("{e}"));
        c
    }

    fn only_csg(c: &Converted) -> &CsgDesc {
        assert_eq!(c.desc.objects.len(), 1, "{:?}", c.desc.objects);
        let ObjectDesc::Csg(csg) = &c.desc.objects[0] else { panic!("{:?}", c.desc.objects) };
        csg
    }

    fn kinds(children: &[CsgChildDesc]) -> Vec<(&'static str, bool, bool)> {
        children.iter().map(|c| (c.object.kind(), c.inverse, c.clip_only)).collect()
    }

    fn color(c: &CsgChildDesc) -> [f64; 3] {
        match c.object.common().material() {
            Some(MaterialRef::Inline(m)) => match &m.color {
                TextureDesc::Color(ColorDesc(c)) => *c,
                other => panic!("{other:?}"),
            },
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn a_difference_becomes_a_csg_with_its_operands_in_order_and_mirrored() {
        let c = conv("difference { sphere { 0, 1 } box { <-2, -2, -2>, <2, 2, 0.5> } }");
        let csg = only_csg(&c);
        assert_eq!(csg.operation, CsgOperationDesc::Difference);
        assert_eq!(kinds(&csg.children), [("sphere", false, false), ("box", false, false)]);
        // POV-Ray's z runs into the screen: the box's z in [-2, 0.5] is Sahne's [-0.5, 2]
        let ObjectDesc::Box(b) = &csg.children[1].object else { panic!() };
        assert_eq!((b.min[2], b.max[2]), (-0.5, 2.0));
        assert!(c.warnings.is_empty(), "{:?}", c.warnings);
    }

    #[test]
    fn intersection_and_merge_keep_inverse_and_the_operands_textures() {
        let c = conv(
            "intersection { box { -1, 1 } sphere { 0, 1.2 inverse } }\n\
             merge { sphere { 0, 1 } sphere { x, 1 pigment { color rgb <1, 0, 0> } }\n\
             pigment { color rgb <0, 1, 0> } }",
        );
        assert_eq!(c.desc.objects.len(), 2);
        let ObjectDesc::Csg(i) = &c.desc.objects[0] else { panic!() };
        assert_eq!(i.operation, CsgOperationDesc::Intersection);
        assert_eq!(kinds(&i.children), [("box", false, false), ("sphere", true, false)]);
        let ObjectDesc::Csg(m) = &c.desc.objects[1] else { panic!() };
        assert_eq!(m.operation, CsgOperationDesc::Merge);
        // the merge's pigment is the default of the operand without its own
        assert_eq!(color(&m.children[0]), [0.0, 1.0, 0.0]);
        assert_eq!(color(&m.children[1]), [1.0, 0.0, 0.0]);
    }

    #[test]
    fn clipped_by_intersects_with_clip_only_operands_placed_as_the_object_is() {
        let c = conv("sphere { 0, 1 clipped_by { plane { y, 0 } } translate <0, 3, 0> }");
        let csg = only_csg(&c);
        assert_eq!(csg.operation, CsgOperationDesc::Intersection);
        assert_eq!(kinds(&csg.children), [("sphere", false, false), ("plane", false, true)]);
        let ObjectDesc::Plane(p) = &csg.children[1].object else { panic!() };
        assert_eq!((p.point[1], p.normal), (3.0, [0.0, 1.0, 0.0]));
        // clipped by its own bound; a bound alone changes nothing
        let c =
            conv("sphere { 0, 1 bounded_by { box { -1, <1, 0, 1> } } clipped_by { bounded_by } }");
        assert_eq!(kinds(&only_csg(&c).children), [("sphere", false, false), ("box", false, true)]);
        let c = conv("sphere { 0, 1 bounded_by { box { -1, 1 } } }");
        assert!(matches!(c.desc.objects[..], [ObjectDesc::Sphere(_)]), "{:?}", c.desc.objects);
        assert!(c.warnings.is_empty(), "{:?}", c.warnings);
    }

    #[test]
    fn a_union_is_flattened_alone_and_a_node_inside_a_csg() {
        let c = conv("union { sphere { 0, 1 } sphere { x, 1 } }");
        assert_eq!(c.desc.objects.len(), 2);
        assert!(c.desc.objects.iter().all(|o| o.kind() == "sphere"));
        let c = conv("difference { union { sphere { 0, 1 } sphere { x, 1 } } box { -1, 1 } }");
        let csg = only_csg(&c);
        let ObjectDesc::Csg(u) = &csg.children[0].object else { panic!() };
        assert_eq!(u.operation, CsgOperationDesc::Union);
        assert_eq!(u.children.len(), 2);
        // an inverse union needs the csg too, as does a lone inverse sphere
        let c = conv("union { sphere { 0, 1 } sphere { x, 1 } inverse }");
        let csg = only_csg(&c);
        assert_eq!(kinds(&csg.children), [("csg", true, false)]);
        let c = conv("sphere { 0, 1 inverse }");
        assert_eq!(kinds(&only_csg(&c).children), [("sphere", true, false)]);
    }

    #[test]
    fn nested_csg_and_declared_objects_convert_two_levels_deep() {
        let c = conv(
            "#declare Hole = intersection { sphere { 0, 1 } box { -0.8, 0.8 } }\n\
             difference { box { -2, 2 } object { Hole scale 1.5 } object { Hole translate x*2 } }",
        );
        let csg = only_csg(&c);
        assert_eq!(
            kinds(&csg.children),
            [("box", false, false), ("csg", false, false), ("csg", false, false)]
        );
        let ObjectDesc::Csg(h) = &csg.children[1].object else { panic!() };
        assert_eq!(h.operation, CsgOperationDesc::Intersection);
        let ObjectDesc::Sphere(s) = &h.children[0].object else { panic!() };
        assert_eq!(s.transform.as_ref().and_then(|t| t.scale).map(|s| s.0), Some([1.5; 3]));
    }

    #[test]
    fn open_operands_are_left_out_with_a_warning() {
        let c = conv("difference { box { -1, 1 } disc { 0, z, 2 } }");
        assert_eq!(kinds(&only_csg(&c).children), [("box", false, false)]);
        assert!(
            c.warnings.iter().any(|w| w.message.contains("encloses no volume")),
            "{:?}",
            c.warnings
        );
        // a difference without its first operand is nothing
        // alone, a disc stays a disc, its inverse and clip aside
        let c = conv("disc { 0, z, 1 inverse clipped_by { plane { x, 0 } } }");
        assert!(matches!(c.desc.objects[..], [ObjectDesc::Disc(_)]), "{:?}", c.desc.objects);
        let c = conv("difference { triangle { 0, x, y } sphere { 0, 1 } }");
        assert!(c.desc.objects.is_empty(), "{:?}", c.desc.objects);
        assert!(c.warnings.iter().any(|w| w.message.contains("first operand")), "{:?}", c.warnings);
    }
}
