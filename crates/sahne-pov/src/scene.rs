//! The scene: POV-Ray blocks to a [`SceneDesc`].
//!
//! Read and rendered: `camera` (perspective: `location look_at right up direction sky
//! angle`), `light_source { <pos>, colour }` (a point light), `background { colour }`,
//! `global_settings { ambient_light max_trace_level }`, the objects `sphere box plane disc
//! triangle`, and `union` / `object` (their children flattened), each with `pigment { colour
//! }`, `finish { .. }`, `texture { .. }`, `interior { ior }` and `translate rotate scale`.
//! Anything else is read and reported as a warning naming its place and the feature.
//!
//! Handedness: POV-Ray's space is left-handed (x right, y up, z into the screen), Sahne's is
//! right-handed; a point `<x, y, z>` becomes `[x, y, -z]` and a transform `M` becomes `F M F`
//! (see [`crate::transform`]), which keeps the picture as POV-Ray draws it. A scene whose
//! camera is right-handed (`right` against `up x direction`, e.g. `right -x*4/3`) is taken
//! as it is, without the mirror.
//!
//! The camera's aspect: POV-Ray spreads the picture over `right` horizontally and `up`
//! vertically whatever the image size, so a 4:3 scene drawn at another size stretches.
//! Sahne's camera keeps square pixels; the vertical field of view is POV-Ray's
//! (`2 atan(|up| / (2 |direction|))`, with `angle` setting `|direction| = |right| / (2 tan(angle
//! / 2))`), and the image size defaults to width 800 and the height that gives the ratio
//! `|right| : |up|`, where both agree. At another ratio the picture is wider or narrower
//! rather than stretched.
//!
//! Finish mapping onto Sahne's Whitted material (manual 3.4.6.3, "Finish"): `ambient` and
//! `diffuse` are k_a and k_d (POV-Ray's defaults 0.1 and 0.6 are Sahne's); `phong` is k_s with
//! `phong_size` the exponent (default 40); `specular` (Blinn's highlight, exponent
//! `1 / roughness`) becomes k_s with the Phong exponent `1 / (4 roughness)`, the usual
//! half-angle approximation; `reflection` (a float or colour, whose mean is taken) is k_r;
//! `metallic` sets metallic to 1; the pigment's `filter + transmit` is k_t with `interior {
//! ior }`. A colour given to `ambient` counts by its mean. The default pigment is black, as in
//! POV-Ray.

use std::rc::Rc;

use sahne_scene::desc::{BackgroundDesc, MaterialDesc};
use sahne_scene::values::ColorDesc;
use sahne_scene::SceneDesc;

use crate::block::{Block, Item};
use crate::error::{Loc, PovError, Warning};
use crate::transform::Affine;
use crate::value::Value;
use crate::Read;

/// A scene converted, with the warnings of the reading and of the conversion.
#[derive(Clone, Debug)]
pub struct Converted {
    /// The scene in Sahne's format.
    pub desc: SceneDesc,
    /// Everything read but not rendered, and `#warning` texts.
    pub warnings: Vec<Warning>,
    /// The `#debug` texts, in order (POV-Ray prints them on its console).
    pub messages: Vec<String>,
}

/// Converts a read scene.
pub fn convert(read: &Read) -> Result<Converted, PovError> {
    let mut cx = Cx {
        desc: SceneDesc {
            version: 1,
            render: Default::default(),
            camera: Default::default(),
            materials: Default::default(),
            objects: Vec::new(),
            lights: Vec::new(),
            environment: None,
        },
        warnings: read.warnings.clone(),
        mirror: true,
        objects_met: 0,
        default_mat: objects::default_material(),
        depth: 0,
        fonts: read.fonts.clone(),
    };
    cx.desc.render.background = BackgroundDesc::Color(ColorDesc([0.0; 3]));
    // POV-Ray's default `adc_bailout`: rays that bring less than one 8-bit step are not traced
    cx.desc.render.adc_bailout = 1.0 / 255.0;
    let camera = read
        .items
        .iter()
        .filter_map(|i| match i {
            Item::Block(b) if b.kind == "camera" => Some(b.clone()),
            _ => None,
        })
        .next_back();
    cx.camera(camera.as_deref())?;
    for item in &read.items {
        match item {
            Item::Block(b) if b.kind == "#default" => {
                // `#default { texture | pigment | finish }`: for the objects after it
                let mut m = cx.default_mat.clone();
                for i in &b.items {
                    match i {
                        Item::Block(t) => cx.texture(t, &mut m)?,
                        other => cx.warn(&other.loc(), "this part of `#default` is not applied"),
                    }
                }
                cx.default_mat = m;
            }
            Item::Block(b) => cx.top(b)?,
            Item::Word(w, loc) => cx.warn(loc, format!("`{w}` is read but not rendered")),
            Item::Value(_, loc) => cx.warn(loc, "a value outside any block is ignored"),
        }
    }
    Ok(Converted { desc: cx.desc, warnings: cx.warnings, messages: read.messages.clone() })
}

struct Cx {
    desc: SceneDesc,
    warnings: Vec<Warning>,
    /// Whether to mirror z (POV-Ray's usual left-handed space).
    mirror: bool,
    /// Object blocks met so far (a union of a union of ... declared in a loop doubles them).
    objects_met: u64,
    /// The texture of objects that give none: POV-Ray's default, as `#default` amends it.
    default_mat: MaterialDesc,
    /// Blocks being converted now, one inside the other (see [`MAX_BLOCK_DEPTH`]).
    depth: u32,
    /// The fonts of `text` objects, by name (see [`crate::Read::fonts`]).
    fonts: std::collections::BTreeMap<String, Vec<u8>>,
}

/// Deepest nesting of objects and textures converted (a union holding a declared union
/// holding ..., declared in a loop, nests without bound): deeper is an error.
pub const MAX_BLOCK_DEPTH: u32 = 256;

/// The most object blocks (unions and their members, counted each time they are met) a scene
/// converts.
pub const MAX_OBJECT_BLOCKS: u64 = 1_000_000;

/// The items of a block, read in order.
struct Cursor<'b> {
    items: &'b [Item],
    i: usize,
    block: &'b Block,
}

impl<'b> Cursor<'b> {
    fn new(block: &'b Block) -> Cursor<'b> {
        Cursor { items: &block.items, i: 0, block }
    }

    fn next(&mut self) -> Option<&'b Item> {
        let it = self.items.get(self.i);
        self.i += 1;
        it
    }

    fn value(&mut self, what: &str) -> Result<(&'b Value, Loc), PovError> {
        match self.items.get(self.i) {
            Some(Item::Value(v, loc)) => {
                self.i += 1;
                Ok((v, loc.clone()))
            }
            Some(other) => Err(PovError::new(other.loc(), format!("expected {what}"))),
            None => Err(PovError::new(
                self.block.loc.clone(),
                format!("`{}` needs {what}", self.block.kind),
            )),
        }
    }

    fn vec3(&mut self, what: &str) -> Result<[f64; 3], PovError> {
        let (v, loc) = self.value(what)?;
        v.vec3().map_err(|m| PovError::new(loc, format!("{what}: {m}")))
    }

    fn float(&mut self, what: &str) -> Result<f64, PovError> {
        let (v, loc) = self.value(what)?;
        v.float().map_err(|m| PovError::new(loc, format!("{what}: {m}")))
    }

    fn color(&mut self, what: &str) -> Result<[f64; 5], PovError> {
        let (v, loc) = self.value(what)?;
        v.color().map_err(|m| PovError::new(loc, format!("{what}: {m}")))
    }

    /// A value when one comes next.
    fn opt_value(&mut self) -> Option<&'b Value> {
        match self.items.get(self.i) {
            Some(Item::Value(v, _)) => {
                self.i += 1;
                Some(v)
            }
            _ => None,
        }
    }
}

/// What an object inherits and accumulates: its transform in POV-Ray space and its material.
#[derive(Clone)]
struct Ctx {
    m: Affine,
    mat: Option<Rc<MaterialDesc>>,
}

impl Cx {
    /// Runs `f` one block deeper (see [`MAX_BLOCK_DEPTH`]).
    fn deeper<T>(
        &mut self,
        loc: &Loc,
        f: impl FnOnce(&mut Self) -> Result<T, PovError>,
    ) -> Result<T, PovError> {
        if self.depth >= MAX_BLOCK_DEPTH {
            let msg = format!("objects and textures nested deeper than {MAX_BLOCK_DEPTH}");
            return Err(PovError::new(loc.clone(), msg));
        }
        self.depth += 1;
        let r = f(self);
        self.depth -= 1;
        r
    }

    fn warn(&mut self, loc: &Loc, message: impl Into<String>) {
        self.warnings.push(Warning { loc: loc.clone(), message: message.into() });
    }

    fn p(&self, p: [f64; 3]) -> [f64; 3] {
        if self.mirror {
            [p[0], p[1], -p[2]]
        } else {
            p
        }
    }

    fn top(&mut self, b: &Block) -> Result<(), PovError> {
        match b.kind.as_str() {
            "camera" => Ok(()),
            "light_source" => self.light(b),
            "background" => {
                let mut c = Cursor::new(b);
                let col = c.color("a colour")?;
                self.desc.render.background =
                    BackgroundDesc::Color(ColorDesc(self.rgb(&col, &b.loc)));
                Ok(())
            }
            "global_settings" => self.global(b),
            "fog" => self.fog(b),
            "sky_sphere" => {
                // a plain pigment is the colour of every ray that leaves the scene
                let mut m = MaterialDesc::default();
                if !self.sky_pigment(b, &mut m)? {
                    return Ok(());
                }
                match m.color {
                    sahne_scene::values::TextureDesc::Color(c) => {
                        self.desc.render.background = BackgroundDesc::Color(c)
                    }
                    _ => {
                        // a pattern of the direction: Sahne's pattern environment, seen by
                        // camera rays and in reflections
                        self.finish_pattern(&mut m, &Affine::IDENTITY);
                        let sahne_scene::values::TextureDesc::Table(t) = m.color else {
                            return Ok(());
                        };
                        self.desc.environment = Some(sahne_scene::desc::EnvironmentDesc {
                            pattern: Some(t),
                            ..Default::default()
                        });
                    }
                }
                Ok(())
            }
            _ => self.object(b, &Ctx { m: Affine::IDENTITY, mat: None }),
        }
    }

    /// The pigment of a `sky_sphere` (or of a declared one inside it) into `m`; false when it
    /// has none.
    fn sky_pigment(&mut self, b: &Block, m: &mut MaterialDesc) -> Result<bool, PovError> {
        let mut found = false;
        for item in &b.items {
            match item {
                Item::Block(p) if p.kind == "pigment" && found => {
                    // POV-Ray lays each further pigment over the ones before (clouds of
                    // filtered colours over a sky): Sahne's sky keeps the first
                    self.warn(&p.loc, "an upper layer of the sky_sphere is not rendered");
                }
                Item::Block(p) if p.kind == "pigment" => {
                    self.pigment(p, m)?;
                    found = true;
                }
                Item::Block(s) if s.kind == "sky_sphere" => {
                    found |= self.deeper(&s.loc, |cx| cx.sky_pigment(s, m))?
                }
                other => self.warn(&other.loc(), "this part of sky_sphere is not rendered"),
            }
        }
        Ok(found)
    }

    /// `fog { colour C distance D }`: constant fog (`fog_type 1`, the default).
    fn fog(&mut self, b: &Block) -> Result<(), PovError> {
        let mut c = Cursor::new(b);
        let (mut color, mut distance) = ([0.0; 5], None);
        while let Some(item) = c.next() {
            match item {
                Item::Value(v, loc) => {
                    color = v.color().map_err(|e| PovError::new(loc.clone(), e))?;
                }
                Item::Word(w, loc) => match w.as_str() {
                    "distance" => {
                        let d = c.float("a distance")?;
                        if d <= 0.0 {
                            return Err(PovError::new(
                                loc.clone(),
                                "a fog's distance must be positive",
                            ));
                        }
                        distance = Some(d);
                    }
                    "fog_type" => {
                        if c.float("a fog type")? != 1.0 {
                            self.warn(loc, "ground fog (fog_type 2) is not rendered");
                            return Ok(());
                        }
                    }
                    other => {
                        c.opt_value();
                        self.warn(loc, format!("fog `{other}` is read but not rendered"));
                    }
                },
                Item::Block(inner) => {
                    self.warn(&inner.loc, format!("fog `{}` is read but not rendered", inner.kind))
                }
            }
        }
        let Some(distance) = distance else {
            return Err(PovError::new(b.loc.clone(), "a fog needs a `distance`"));
        };
        self.desc.render.fog = Some(sahne_scene::desc::FogDesc {
            color: ColorDesc([color[0], color[1], color[2]]),
            distance,
            filter: color[3].clamp(0.0, 1.0),
            transmit: color[4].clamp(0.0, 1.0),
        });
        Ok(())
    }

    fn global(&mut self, b: &Block) -> Result<(), PovError> {
        let mut c = Cursor::new(b);
        while let Some(item) = c.next() {
            match item {
                Item::Word(w, loc) if w == "ambient_light" => {
                    let col = c.color("a colour")?;
                    self.desc.render.ambient = ColorDesc(self.rgb(&col, loc));
                    let _ = loc;
                }
                Item::Word(w, loc) if w == "assumed_gamma" => {
                    let g = c.float("a gamma")?;
                    if g > 0.0 && g.is_finite() {
                        self.desc.render.assumed_gamma = g;
                    } else {
                        self.warn(loc, "assumed_gamma must be positive; 1 is used");
                    }
                }
                Item::Word(w, loc) if w == "adc_bailout" => {
                    let b = c.float("a number")?;
                    if (0.0..1.0).contains(&b) {
                        self.desc.render.adc_bailout = b;
                    } else {
                        self.warn(loc, "adc_bailout must be in [0, 1); POV-Ray's 1/255 is used");
                    }
                }
                Item::Word(w, loc) if w == "max_trace_level" => {
                    let n = c.float("a number")?;
                    if n >= 1.0 {
                        self.desc.render.max_depth = n.min(256.0) as u32;
                    } else {
                        self.warn(loc, "max_trace_level below 1 is ignored");
                    }
                }
                Item::Word(w, loc) => {
                    c.opt_value();
                    self.warn(loc, format!("global setting `{w}` is read but not applied"));
                }
                Item::Block(inner) => {
                    let msg = format!("`{}` is read but not rendered", inner.kind);
                    self.warn(&inner.loc, msg);
                }
                Item::Value(_, loc) => self.warn(loc, "unexpected value in global_settings"),
            }
        }
        Ok(())
    }

    /// The red, green and blue of a colour read at `loc`; negative ones (POV-Ray's light that
    /// takes light away) are drawn as 0, with a warning.
    pub(super) fn rgb(&mut self, col: &[f64; 5], loc: &Loc) -> [f64; 3] {
        let c = [col[0], col[1], col[2]];
        if c.iter().any(|v| *v < 0.0) {
            self.warn(loc, format!("negative colour components are drawn as 0: {c:?}"));
        }
        c.map(|v| v.max(0.0))
    }

    /// `translate`, `rotate` and `scale` with their value, or `None` for another word.
    fn transform_word(
        &mut self,
        w: &str,
        loc: &Loc,
        c: &mut Cursor,
    ) -> Result<Option<Affine>, PovError> {
        Ok(Some(match w {
            "translate" => Affine::translate(c.vec3("a vector")?),
            "rotate" => Affine::rotate(c.vec3("a vector")?),
            "scale" => {
                let s = c.vec3("a vector or factor")?;
                if s.contains(&0.0) {
                    return Err(PovError::new(loc.clone(), "scale by 0"));
                }
                Affine::scale(s)
            }
            _ => return Ok(None),
        }))
    }
}

#[path = "scene_objects.rs"]
mod objects;

#[path = "scene_camera.rs"]
mod camera;

#[path = "scene_pigment.rs"]
mod pigment;

#[path = "scene_mesh.rs"]
mod mesh;

#[path = "scene_light.rs"]
mod light;

#[cfg(test)]
#[path = "scene_tests.rs"]
mod tests;
