//! Objects and their textures (see the module docs of [`crate::scene`]).

use std::rc::Rc;

use sahne_scene::desc::{
    BlobComponentDesc, BlobDesc, BoxDesc, ConeDesc, CsgChildDesc, CylinderDesc, DiscDesc,
    MaterialDesc, ObjectDesc, PlaneDesc, PolyDesc, SphereDesc, SuperellipsoidDesc, TorusDesc,
    TransformDesc, TriangleDesc,
};
use sahne_scene::values::{ColorDesc, MaterialRef, ScaleDesc, TextureDesc};

use super::pigment::has_pattern;
use super::{Ctx, Cursor, Cx};
use crate::block::{Block, Item};
use crate::error::{Loc, PovError};
use crate::transform::Affine;

/// The objects POV-Ray has and Sahne does not render yet.
const UNRENDERED: [&str; 5] =
    ["height_field", "isosurface", "parametric", "julia_fractal", "sphere_sweep"];

#[path = "scene_csg.rs"]
mod csg;
#[path = "scene_finish.rs"]
mod finish;
pub(in crate::scene) use finish::opacity_applied;
#[path = "scene_implicit.rs"]
mod implicit;

#[path = "scene_sweeps.rs"]
mod sweeps;

#[path = "scene_text.rs"]
mod text;

/// A shape read from its block, in POV-Ray's local space.
enum Shape {
    Sphere([f64; 3], f64),
    Box([f64; 3], [f64; 3]),
    Plane([f64; 3], f64),
    Disc([f64; 3], [f64; 3], f64, f64),
    /// Corners, and corner normals for a smooth triangle.
    Triangle([[f64; 3]; 3], Option<[[f64; 3]; 3]>),
    /// The triangles of a mesh, mesh2 or polygon.
    Mesh(Vec<super::mesh::Tri>),
    /// Base, base radius, cap, cap radius, open; a cylinder has equal radii.
    Cone([f64; 3], f64, [f64; 3], f64, bool),
    /// Major and minor radius.
    Torus(f64, f64),
    /// A polynomial's order and coefficients (POV-Ray's order).
    Poly(u32, Vec<f64>),
    /// A superellipsoid's exponents e and n.
    Superellipsoid(f64, f64),
    /// A blob's threshold and components.
    Blob(f64, Vec<implicit::Component>),
    /// A sor, lathe or prism.
    Sweep(sweeps::Sweep),
}

/// The object modifiers that hide an object from some rays, in the order of the material's
/// `no_shadow`, `no_reflection` and `no_image`.
const HIDDEN: [&str; 3] = ["no_shadow", "no_reflection", "no_image"];

/// Why a cylinder, cone or torus makes no solid, if it does not (POV-Ray warns and leaves a
/// degenerate cylinder or cone out, and Sahne has no spindle tori).
fn degenerate(shape: &Shape) -> Option<&'static str> {
    match *shape {
        Shape::Cone(b, r0, c, r1, _) => {
            if b == c {
                Some("its base and cap are the same point")
            } else if r0 < 0.0 || r1 < 0.0 || r0.max(r1) <= 0.0 {
                Some("it needs radii >= 0, one of them > 0")
            } else {
                None
            }
        }
        Shape::Torus(big, r) if !(r > 0.0 && r < big) => {
            Some("a torus needs 0 < minor radius < major radius (spindle tori are not rendered)")
        }
        Shape::Blob(_, ref comps) => implicit::degenerate_blob(comps),
        _ => None,
    }
}

impl Cx {
    /// An object block (an object, `union`, `object` or a CSG) under the inherited `ctx`, added
    /// to the scene: a plain `union` is flattened into its members; what needs CSG (`merge`,
    /// `intersection`, `difference`, `inverse`, `clipped_by`) becomes a `csg` object.
    pub(super) fn object(&mut self, b: &Block, ctx: &Ctx) -> Result<(), PovError> {
        let mut out = Vec::new();
        self.solid(b, ctx, false, &mut out)?;
        self.desc.objects.extend(out.into_iter().map(csg::alone));
        Ok(())
    }

    /// An object block under `ctx`, as CSG operands put into `out` (several for a flattened
    /// `union`). `in_csg`: the block is an operand of a CSG, where a `union` is a node.
    fn solid(
        &mut self,
        b: &Block,
        ctx: &Ctx,
        in_csg: bool,
        out: &mut Vec<CsgChildDesc>,
    ) -> Result<(), PovError> {
        self.deeper(&b.loc, |cx| cx.solid_at(b, ctx, in_csg, out))
    }

    fn solid_at(
        &mut self,
        b: &Block,
        ctx: &Ctx,
        in_csg: bool,
        out: &mut Vec<CsgChildDesc>,
    ) -> Result<(), PovError> {
        self.objects_met += 1;
        if self.objects_met > super::MAX_OBJECT_BLOCKS {
            let most = super::MAX_OBJECT_BLOCKS;
            return Err(PovError::new(b.loc.clone(), format!("more than {most} objects")));
        }
        let mut c = Cursor::new(b);
        // a frame the object's own transforms follow (a text's glyph plane)
        let mut frame = Affine::IDENTITY;
        let mut shape = match b.kind.as_str() {
            "sphere" => Some(Shape::Sphere(c.vec3("the centre")?, c.float("the radius")?)),
            "box" => Some(Shape::Box(c.vec3("a corner")?, c.vec3("the other corner")?)),
            "plane" => Some(Shape::Plane(c.vec3("the normal")?, c.float("the distance")?)),
            "disc" => {
                let (center, normal, r) =
                    (c.vec3("the centre")?, c.vec3("the normal")?, c.float("the radius")?);
                let hole = match c.items.get(c.i) {
                    Some(Item::Value(..)) => c.float("the hole radius")?,
                    _ => 0.0,
                };
                Some(Shape::Disc(center, normal, r, hole))
            }
            "triangle" | "smooth_triangle" => {
                let (v, n) = super::mesh::triangle(b)?;
                // the corners (and normals) are read; the cursor passes them
                c.i = if n.is_some() { 6 } else { 3 };
                Some(Shape::Triangle(v, n))
            }
            "mesh" | "mesh2" | "polygon" => {
                let mut notes = Vec::new();
                let tris = match b.kind.as_str() {
                    "mesh" => super::mesh::mesh(b, &mut notes)?,
                    "mesh2" => super::mesh::mesh2(b, &mut notes)?,
                    _ => {
                        let n = super::mesh::polygon(b)?;
                        // the count and the points are read
                        c.i = b.items.iter().take_while(|i| matches!(i, Item::Value(..))).count();
                        n
                    }
                };
                for (loc, msg) in notes {
                    self.warn(&loc, msg);
                }
                Some(Shape::Mesh(tris))
            }
            "cylinder" => {
                let (base, cap) = (c.vec3("the base point")?, c.vec3("the cap point")?);
                let r = c.float("the radius")?;
                Some(Shape::Cone(base, r, cap, r, false))
            }
            "cone" => Some(Shape::Cone(
                c.vec3("the base point")?,
                c.float("the base radius")?,
                c.vec3("the cap point")?,
                c.float("the cap radius")?,
                false,
            )),
            "torus" => {
                Some(Shape::Torus(c.float("the major radius")?, c.float("the minor radius")?))
            }
            k if implicit::is_implicit(k) => Some(self.implicit_shape(b, &mut c)?),
            "sor" | "lathe" | "prism" => {
                let s = sweeps::read(&b.kind, &mut c)?;
                if let Some(why) = sweeps::problem(&s) {
                    self.warn(&b.loc, format!("`{}` left out: {why}", b.kind));
                    return Ok(());
                }
                Some(Shape::Sweep(s))
            }
            "text" => match text::read(&mut c, &self.fonts)? {
                Ok((s, f)) => {
                    if let Some(why) = sweeps::problem(&s) {
                        self.warn(&b.loc, format!("`text` left out: {why}"));
                        return Ok(());
                    }
                    frame = f;
                    Some(Shape::Sweep(s))
                }
                Err(why) => {
                    self.warn(&b.loc, format!("`text` left out: {why}"));
                    return Ok(());
                }
            },
            k if csg::operation(k).is_some() => None,
            kind => {
                let msg = if UNRENDERED.contains(&kind) {
                    format!("`{kind}` is read but not rendered yet")
                } else {
                    format!("`{kind}` is read but not rendered")
                };
                self.warn(&b.loc, msg);
                return Ok(());
            }
        };
        // Children first (for union, object and CSG), then the modifiers that apply to them
        // all.
        let mut children: Vec<&Block> = Vec::new();
        let mut local = frame;
        let mut mat = ctx.mat.as_deref().cloned();
        // whether this block gave the object a pattern, which its later transforms move
        let mut own_pattern = false;
        // whether this block gave the object a texture already: the next ones are layers
        let mut textured = false;
        // POV-Ray's `no_shadow`, `no_reflection` and `no_image`: the object (all of it) casts no
        // shadow, is not seen in mirrors, is not seen by the camera
        let mut hidden = [false; 3];
        let mut mods = csg::Modifiers::default();
        while let Some(item) = c.next() {
            match item {
                Item::Word(w, _) if w == "inverse" => mods.inverse = true,
                Item::Word(w, _) if implicit::own_word(&b.kind, w, &mut c) => {}
                Item::Word(w, loc) => {
                    // `open` and `sturm` of a sor, lathe or prism
                    let swept = match &mut shape {
                        Some(Shape::Sweep(s)) => sweeps::modifier(s, w),
                        _ => false,
                    };
                    if let (Some(Shape::Cone(.., open)), "open") = (&mut shape, w.as_str()) {
                        *open = true;
                    } else if let Some(i) = HIDDEN.iter().position(|h| h == w) {
                        hidden[i] = true;
                    } else if w == "hollow" {
                        // POV-Ray's `hollow` lets fog inside an object: Sahne's fog fills every
                        // object (hollow or not), and without fog it changes nothing
                        c.opt_value();
                    } else if let (Some(Shape::Torus(..)), "sturm") = (&shape, w.as_str()) {
                        // Sahne's quartic solver isolates every root anyway
                    } else if swept {
                        // taken by the sweep
                    } else if let Some(t) = self.transform_word(w, loc, &mut c)? {
                        local = local.then(&t);
                        if let (true, Some(m)) = (own_pattern, mat.as_mut()) {
                            self.place_pattern(m, &t);
                        }
                    } else {
                        c.opt_value();
                        self.warn(loc, format!("`{w}` is read but not rendered"));
                    }
                }
                Item::Block(inner) if implicit::own_block(&b.kind, &inner.kind) => {}
                // a mesh's own parts, read with its shape
                Item::Block(inner)
                    if matches!(b.kind.as_str(), "mesh" | "mesh2")
                        && matches!(
                            inner.kind.as_str(),
                            "triangle"
                                | "smooth_triangle"
                                | "vertex_vectors"
                                | "normal_vectors"
                                | "uv_vectors"
                                | "texture_list"
                                | "face_indices"
                                | "normal_indices"
                                | "uv_indices"
                        ) => {}
                Item::Block(inner) => match inner.kind.as_str() {
                    "pigment" | "finish" | "texture" | "interior" | "normal" | "material" => {
                        let m = mat.get_or_insert_with(|| self.default_mat.clone());
                        let before = (m.color.clone(), m.bump.clone(), m.layers.clone());
                        self.object_texture(inner, m, &mut textured)?;
                        if (&m.color, &m.bump, &m.layers) != (&before.0, &before.1, &before.2) {
                            own_pattern = has_pattern(m);
                        }
                    }
                    "clipped_by" | "bounded_by" => self.clip_or_bound(inner, &mut mods),
                    k if shape.is_none() && is_object(k) => children.push(inner),
                    k => self.warn(&inner.loc, format!("`{k}` is read but not rendered")),
                },
                Item::Value(_, loc) => self.warn(loc, format!("unexpected value in `{}`", b.kind)),
            }
        }
        if let (true, Some(m)) = (own_pattern, mat.as_mut()) {
            self.finish_pattern(m, &ctx.m);
        }
        let operand = in_csg || mods.inverse || !mods.clips.is_empty();
        if let (true, Some(Shape::Cone(.., open @ true))) = (operand, &mut shape) {
            // POV-Ray classifies points against an open cylinder's closed solid in CSG, which is
            // what Sahne's closed one draws, caps included
            *open = false;
            let msg = format!("an open `{}` in CSG or clipped is drawn with its caps", b.kind);
            self.warn(&b.loc, msg);
        }
        if hidden.contains(&true) {
            let m = mat.get_or_insert_with(|| self.default_mat.clone());
            m.no_shadow |= hidden[0];
            m.no_reflection |= hidden[1];
            m.no_image |= hidden[2];
        }
        let m = local.then(&ctx.m);
        let inner = Ctx { m, mat: mat.map(Rc::new) };
        let made = match shape {
            Some(shape) => {
                if let Some(why) = degenerate(&shape) {
                    self.warn(&b.loc, format!("`{}` left out: {why}", b.kind));
                    return Ok(());
                }
                let mat = inner.mat.as_deref().cloned().unwrap_or_else(|| self.default_mat.clone());
                if let Shape::Mesh(tris) = shape {
                    // triangles enclose no volume: not an operand, not clipped, not inverted
                    if in_csg || mods.inverse || !mods.clips.is_empty() {
                        let msg =
                            format!("a `{}` in CSG, inverted or clipped is not rendered", b.kind);
                        self.warn(&b.loc, msg);
                        return Ok(());
                    }
                    for (v, n) in tris {
                        let tri = Shape::Triangle(v, n);
                        if let Some(object) = self.shape(tri, &inner.m, mat.clone(), &b.loc)? {
                            out.push(CsgChildDesc { object, inverse: false, clip_only: false });
                        }
                    }
                    return Ok(());
                }
                let open = matches!(shape, Shape::Disc(..) | Shape::Triangle(..))
                    || matches!(&shape, Shape::Sweep(s) if sweeps::is_open(s));
                let Some(object) = self.shape(shape, &inner.m, mat, &b.loc)? else {
                    return Ok(());
                };
                if open {
                    // a disc, triangle, open sor or open prism encloses no volume: as an operand
                    // it cannot be classified, a clip of it is not drawn, and its inverse looks
                    // the same
                    if in_csg {
                        let msg = format!("a `{}` encloses no volume: left out of the CSG", b.kind);
                        self.warn(&b.loc, msg);
                        return Ok(());
                    }
                    if !mods.clips.is_empty() {
                        let msg = format!("`clipped_by` of a `{}` is not rendered", b.kind);
                        self.warn(&b.loc, msg);
                        mods.clips.clear();
                    }
                    mods.inverse = false;
                }
                CsgChildDesc { object, inverse: false, clip_only: false }
            }
            None => {
                let flat = !in_csg && !mods.inverse && mods.clips.is_empty();
                if flat && matches!(b.kind.as_str(), "union" | "object") {
                    for child in children {
                        self.solid(child, &inner, false, out)?;
                    }
                    return Ok(());
                }
                match self.operation(b, &children, &inner)? {
                    Some(made) => made,
                    None => return Ok(()),
                }
            }
        };
        let made = self.modified(made, mods, &inner)?;
        out.push(made);
        Ok(())
    }

    /// The object of `shape` placed by `m` with material `mat`; `None` (with a warning) when it
    /// cannot be placed.
    fn shape(
        &mut self,
        shape: Shape,
        m: &Affine,
        mat: MaterialDesc,
        loc: &Loc,
    ) -> Result<Option<ObjectDesc>, PovError> {
        let material = Some(MaterialRef::Inline(Box::new(finish::opacity_applied(mat))));
        let n = if self.mirror { m.mirror_z() } else { *m };
        let transform = if n.is_identity() {
            None
        } else {
            n.to_srt().map(|s| {
                Box::new(TransformDesc {
                    translate: Some(s.translate),
                    rotate: Some(s.rotate),
                    scale: Some(ScaleDesc(s.scale)),
                })
            })
        };
        let sheared = !n.is_identity() && transform.is_none();
        let obj = match shape {
            Shape::Triangle(v, n) => {
                let normals = match n {
                    Some(n) => {
                        let mut out = [[0.0; 3]; 3];
                        for (o, x) in out.iter_mut().zip(n) {
                            let t = m.normal(x).ok_or_else(|| {
                                PovError::new(loc.clone(), "a singular transform")
                            })?;
                            *o = self.p(norm(t).unwrap_or([0.0, 1.0, 0.0]));
                        }
                        Some(out)
                    }
                    None => None,
                };
                ObjectDesc::Triangle(Box::new(TriangleDesc {
                    name: None,
                    material,
                    transform: None,
                    vertices: v.map(|p| self.p(m.point(p))),
                    normals,
                    uvs: None,
                }))
            }
            Shape::Mesh(_) => return Ok(None),
            Shape::Plane(normal, d) => {
                let nn = norm(normal)
                    .ok_or_else(|| PovError::new(loc.clone(), "a plane's normal is zero"))?;
                let point = m.point(nn.map(|c| c * d));
                let normal = m
                    .normal(normal)
                    .ok_or_else(|| PovError::new(loc.clone(), "a singular transform"))?;
                ObjectDesc::Plane(PlaneDesc {
                    name: None,
                    material,
                    transform: None,
                    point: self.p(point),
                    normal: self.p(normal),
                })
            }
            _ if sheared => {
                self.warn(
                    loc,
                    "a sheared transform of this object is not rendered; object left out",
                );
                return Ok(None);
            }
            Shape::Sphere(center, radius) => ObjectDesc::Sphere(SphereDesc {
                name: None,
                material,
                transform,
                center: self.p(center),
                radius,
            }),
            Shape::Box(a, b) => {
                let (pa, pb) = (self.p(a), self.p(b));
                let mut min = [0, 1, 2].map(|i| pa[i].min(pb[i]));
                let mut max = [0, 1, 2].map(|i| pa[i].max(pb[i]));
                // POV-Ray draws a box flat on an axis as a rectangle, the ray that enters it
                // leaving at once. Sahne's box gets a hair of thickness on that axis: a tenth of
                // the offset that lifts a secondary ray off a surface there (1e-4 of the
                // point's magnitude, at least 1e-4), so that a ray through it skips the far
                // face as POV-Ray's does (a box of its size's thickness would be a slab of
                // glass whose edge shows and whose inside reflects)
                for i in 0..3 {
                    let mid = 0.5 * (max[i] + min[i]);
                    let hair = 1e-5 * mid.abs().max(1.0);
                    if max[i] - min[i] < hair {
                        (min[i], max[i]) = (mid - 0.5 * hair, mid + 0.5 * hair);
                    }
                }
                ObjectDesc::Box(BoxDesc { name: None, material, transform, min, max })
            }
            Shape::Disc(center, normal, radius, inner_radius) => ObjectDesc::Disc(DiscDesc {
                name: None,
                material,
                transform,
                center: self.p(center),
                normal: self.p(normal),
                radius,
                inner_radius,
            }),
            Shape::Cone(base, base_radius, cap, cap_radius, open) if base_radius == cap_radius => {
                ObjectDesc::Cylinder(CylinderDesc {
                    name: None,
                    material,
                    transform,
                    base: self.p(base),
                    cap: self.p(cap),
                    radius: base_radius,
                    open,
                })
            }
            Shape::Cone(base, base_radius, cap, cap_radius, open) => ObjectDesc::Cone(ConeDesc {
                name: None,
                material,
                transform,
                base: self.p(base),
                base_radius,
                cap: self.p(cap),
                cap_radius,
                open,
            }),
            Shape::Poly(order, coefficients) => ObjectDesc::Poly(Box::new(PolyDesc {
                name: None,
                material,
                transform,
                order,
                coefficients: if self.mirror {
                    implicit::mirrored_poly(order, &coefficients)
                } else {
                    coefficients
                },
            })),
            // symmetric in z: the mirror keeps it
            Shape::Superellipsoid(e, n) => ObjectDesc::Superellipsoid(SuperellipsoidDesc {
                name: None,
                material,
                transform,
                exponents: [e, n],
            }),
            Shape::Blob(threshold, comps) => ObjectDesc::Blob(Box::new(BlobDesc {
                name: None,
                material,
                transform,
                threshold,
                components: comps
                    .into_iter()
                    .map(|(a, cap, radius, strength)| BlobComponentDesc {
                        center: cap.is_none().then(|| self.p(a)),
                        base: cap.is_some().then(|| self.p(a)),
                        cap: cap.map(|c| self.p(c)),
                        radius,
                        strength,
                    })
                    .collect(),
            })),
            Shape::Sweep(s) => sweeps::object(&s, material, transform, self.mirror),
            // POV-Ray's torus lies in the xz plane around y, as Sahne's: the z mirror keeps it
            Shape::Torus(major_radius, minor_radius) => ObjectDesc::Torus(TorusDesc {
                name: None,
                material,
                transform,
                center: [0.0; 3],
                major_radius,
                minor_radius,
            }),
        };
        Ok(Some(obj))
    }

    /// A texture block of an object (or of its `material { texture { .. } interior { .. } }`)
    /// applied to `m`: the first `texture` is the whole texture, the next ones are laid over it.
    fn object_texture(
        &mut self,
        b: &Block,
        m: &mut MaterialDesc,
        textured: &mut bool,
    ) -> Result<(), PovError> {
        match b.kind.as_str() {
            "material" => {
                for item in &b.items {
                    match item {
                        Item::Block(inner)
                            if matches!(
                                inner.kind.as_str(),
                                "texture" | "interior" | "material"
                            ) =>
                        {
                            self.object_texture(inner, m, textured)?
                        }
                        other => {
                            self.warn(&other.loc(), "this part of the material is not rendered")
                        }
                    }
                }
            }
            // `texture { A } texture { B }`: B is laid over A
            "texture" if *textured => self.texture_layer(b, m)?,
            _ => {
                if b.kind == "texture" {
                    // a texture is the whole of it: the inherited layers go
                    m.layers.clear();
                    *textured = true;
                }
                self.texture(b, m)?;
            }
        }
        Ok(())
    }

    /// A texture of its own (a layer, an entry of a texture map) starts from POV-Ray's
    /// default texture, without its layers.
    pub(super) fn layer_base(&self) -> MaterialDesc {
        MaterialDesc { layers: Vec::new(), ..self.default_mat.clone() }
    }

    /// A texture laid over `m` (POV-Ray's layered textures): its own colour, finish and
    /// normal, on POV-Ray's default texture, lit in proportion to how opaque it is.
    fn texture_layer(&mut self, b: &Block, m: &mut MaterialDesc) -> Result<(), PovError> {
        let mut layer = self.layer_base();
        self.texture(b, &mut layer)?;
        // a layered texture inside a layer: its layers go on top of the stack
        let above = std::mem::take(&mut layer.layers);
        m.layers.push(finish::opacity_applied(layer));
        m.layers.extend(above);
        Ok(())
    }

    /// Applies `pigment`, `finish`, `texture` or `interior` to `m`.
    pub(super) fn texture(&mut self, b: &Block, m: &mut MaterialDesc) -> Result<(), PovError> {
        self.deeper(&b.loc, |cx| cx.texture_at(b, m))
    }

    fn texture_at(&mut self, b: &Block, m: &mut MaterialDesc) -> Result<(), PovError> {
        let mut c = Cursor::new(b);
        match b.kind.as_str() {
            "texture" | "texture layer" if is_texture_map(b) => self.texture_map(b, m)?,
            "texture" | "texture layer" => {
                while let Some(item) = c.next() {
                    match item {
                        Item::Block(inner)
                            if matches!(
                                inner.kind.as_str(),
                                "pigment" | "finish" | "texture" | "normal"
                            ) =>
                        {
                            self.texture(inner, m)?
                        }
                        Item::Block(inner) if inner.kind == "texture layer" => {
                            self.texture_layer(inner, m)?
                        }
                        Item::Word(w, loc) => match self.transform_word(w, loc, &mut c)? {
                            Some(t) => self.place_pattern(m, &t),
                            None => {
                                c.opt_value();
                                self.warn(loc, format!("texture `{w}` is read but not rendered"));
                            }
                        },
                        other => self.warn(
                            &other.loc(),
                            "this part of the texture is read but not rendered",
                        ),
                    }
                }
            }
            "pigment" => self.pigment(b, m)?,
            "finish" => self.finish(&mut c, m)?,
            "normal" => self.normal(b, m)?,
            "interior" => self.interior(&mut c, m)?,
            _ => {}
        }
        Ok(())
    }
}

/// Whether a texture block is a texture map, or a checker or other pattern of textures.
fn is_texture_map(b: &Block) -> bool {
    b.items.iter().any(|i| match i {
        Item::Block(inner) => inner.kind == "texture_map",
        Item::Word(w, _) => matches!(w.as_str(), "checker" | "brick" | "hexagon"),
        _ => false,
    })
}

fn is_object(kind: &str) -> bool {
    matches!(
        kind,
        "sphere"
            | "box"
            | "plane"
            | "disc"
            | "triangle"
            | "cylinder"
            | "cone"
            | "torus"
            | "sor"
            | "lathe"
            | "prism"
            | "text"
            | "smooth_triangle"
            | "mesh"
            | "mesh2"
            | "polygon"
            | "union"
            | "object"
    ) || csg::operation(kind).is_some()
        || implicit::is_implicit(kind)
        || UNRENDERED.contains(&kind)
}

/// POV-Ray's default texture: a black pigment, ambient 0.1, diffuse 0.6.
pub(super) fn default_material() -> MaterialDesc {
    MaterialDesc { color: TextureDesc::Color(ColorDesc([0.0; 3])), ..MaterialDesc::default() }
}

fn norm(v: [f64; 3]) -> Option<[f64; 3]> {
    let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    (l > 0.0).then(|| v.map(|c| c / l))
}

#[cfg(test)]
#[path = "scene_solids_tests.rs"]
mod solids_tests;

#[cfg(test)]
#[path = "scene_implicit_tests.rs"]
mod implicit_tests;
#[cfg(test)]
#[path = "scene_sweeps_tests.rs"]
mod sweeps_tests;
