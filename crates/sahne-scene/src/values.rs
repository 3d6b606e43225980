//! Values that take more than one form in a scene file: colours (`[r, g, b]` or `"#rrggbb"`),
//! textures (a colour or a texture table), material references (a name or an inline table) and
//! scales (a number or one per axis). Their deserializers say what forms they accept.

use std::fmt;

use serde::de::{self, MapAccess, SeqAccess, Visitor};
use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::desc::MaterialDesc;

/// A colour: linear RGB. In files, `[r, g, b]` (linear, each >= 0) or `"#rrggbb"` (sRGB-encoded,
/// converted to linear when read).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ColorDesc(pub [f64; 3]);

impl Serialize for ColorDesc {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.0.serialize(s)
    }
}

/// Parses `#rrggbb` into linear RGB.
pub fn parse_hex_color(text: &str) -> Option<[f64; 3]> {
    let hex = text.strip_prefix('#')?;
    if hex.len() != 6 || !hex.bytes().all(|b| b.is_ascii_hexdigit()) {
        return None;
    }
    let ch = |i: usize| u8::from_str_radix(&hex[i..i + 2], 16).ok().map(|v| v as f32 / 255.0);
    let lin = |c: f32| sahne_core::math::Rgb::srgb_to_linear(c) as f64;
    Some([lin(ch(0)?), lin(ch(2)?), lin(ch(4)?)])
}

struct ColorVisitor;

impl<'de> Visitor<'de> for ColorVisitor {
    type Value = ColorDesc;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a colour: [r, g, b] or \"#rrggbb\"")
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<ColorDesc, E> {
        parse_hex_color(v).map(ColorDesc).ok_or_else(|| {
            E::custom(format!("`{v}` is not a colour: expected \"#rrggbb\" or [r, g, b]"))
        })
    }

    fn visit_seq<A: SeqAccess<'de>>(self, seq: A) -> Result<ColorDesc, A::Error> {
        <[f64; 3]>::deserialize(de::value::SeqAccessDeserializer::new(seq)).map(ColorDesc)
    }
}

impl<'de> Deserialize<'de> for ColorDesc {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(ColorVisitor)
    }
}

/// A texture table, tagged by `type`.
// a scene has few texture tables: the pattern table's size is not worth a box
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "lowercase", deny_unknown_fields)]
pub enum TextureTableDesc {
    /// A 3D checker of cubes of side `scale`, in world space.
    Checker {
        /// Colour where the sum of the cube indices is even.
        even: ColorDesc,
        /// Colour where it is odd.
        odd: ColorDesc,
        /// Side of a cube, default 1.
        #[serde(default = "one")]
        scale: f64,
    },
    /// An image looked up with the surface's (u, v), tiled.
    Image {
        /// A PNG or JPEG file, relative to the scene's folder.
        file: String,
        /// Repeats per unit of (u, v), default `[1, 1]`.
        #[serde(default = "ones")]
        scale: [f64; 2],
    },
    /// A solid pattern (an addition to the format, for POV-Ray's pattern pigments): a value
    /// computed from the point in the pattern's space, shaped by frequency, phase and a wave,
    /// looked up in a colour map (`checker`: one of two colours).
    Pattern {
        /// Which pattern.
        pattern: PatternName,
        /// `gradient`'s direction, default `[1, 0, 0]`.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        vector: Option<[f64; 3]>,
        /// `spiral1`'s and `spiral2`'s number of arms, default 1.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        arms: Option<f64>,
        /// `[value, colour]` pairs, values ascending in [0, 1]; default black at 0 to white
        /// at 1. Every pattern but `checker`.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        map: Option<Vec<(f64, ColorDesc)>>,
        /// The colours of the patterns of whole values: `checker`'s two (default white and
        /// black), `hexagon`'s three (default blue, green, red), `brick`'s mortar and brick
        /// (default grey and brick red).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        colors: Option<Vec<ColorDesc>>,
        /// As `map`, with a colour or a texture table (a pattern or a checker, no image) per
        /// entry: `[[value, texture], ..]`; between two entries their textures' colours at the
        /// point are interpolated (POV-Ray's `pigment_map`). Instead of `map`.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        texture_map: Option<Vec<(f64, TextureDesc)>>,
        /// As `colors`, with a colour or a texture table (no image) each. Instead of `colors`.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        textures: Option<Vec<TextureDesc>>,
        /// `[[value, transparency, filter], ..]`, values ascending in [0, 1], the others in
        /// [0, 1]: where the pattern is a "whitted" material's `color`, the material's
        /// `transparency` and `filter` vary with the pattern's value as its colours do (POV-Ray's
        /// colour maps with filter and transmit); there the ambient and diffuse terms are scaled
        /// by `1 - transparency`. Default none.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        see_through: Option<Vec<[f64; 3]>>,
        /// `ramp`, `triangle`, `sine`, `scallop`, `cubic` or `poly`; default `triangle` for
        /// wood, marble, spiral1 and spiral2, `ramp` for the others.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        wave: Option<WaveName>,
        /// `poly`'s exponent, default 1.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        exponent: Option<f64>,
        /// The value is multiplied by this, default 1 ...
        #[serde(default = "one")]
        frequency: f64,
        /// ... and this is added, default 0.
        #[serde(default)]
        phase: f64,
        /// Where the pattern's space is in the world: three rows of an affine map from pattern
        /// space to world space, `[[a, b, c, tx], [d, e, f, ty], [g, h, i, tz]]`; default the
        /// identity.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        matrix: Option<[[f64; 4]; 3]>,
        /// A turbulence warp's scale per axis (POV-Ray's `turbulence`), default none: the point
        /// moves by this times a sum of noise before the pattern is computed.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        turbulence: Option<[f64; 3]>,
        /// `brick`'s brick (with its mortar) per axis, default `[8, 3, 4.5]`.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        brick_size: Option<[f64; 3]>,
        /// `brick`'s mortar thickness, default 0.5.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        mortar: Option<f64>,
        /// The turbulence's number of noise octaves, 1 to 10, default 6.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        octaves: Option<u32>,
        /// The amplitude ratio between octaves, default 0.5.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        omega: Option<f64>,
        /// The frequency ratio between octaves, default 2.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        lambda: Option<f64>,
    },
}

/// A solid pattern's name (see `sahne_core::texture::Pattern`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
#[allow(missing_docs)]
pub enum PatternName {
    Gradient,
    Onion,
    Spherical,
    Cylindrical,
    Boxed,
    Planar,
    Leopard,
    Wood,
    Marble,
    Radial,
    Spiral1,
    Spiral2,
    Checker,
    Bozo,
    Granite,
    Agate,
    Wrinkles,
    Dents,
    Crackle,
    Ripples,
    Waves,
    Hexagon,
    Brick,
}

/// A pattern's wave (see `sahne_core::texture::Wave`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
#[allow(missing_docs)]
pub enum WaveName {
    Ramp,
    Triangle,
    Sine,
    Scallop,
    Cubic,
    Poly,
}

fn one() -> f64 {
    1.0
}
fn ones() -> [f64; 2] {
    [1.0, 1.0]
}

/// Where a material expects a colour: a colour, or a texture table.
// a scene has few materials: the pattern table's size is not worth a box
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug, PartialEq)]
pub enum TextureDesc {
    /// One colour.
    Color(ColorDesc),
    /// A texture.
    Table(TextureTableDesc),
}

impl Serialize for TextureDesc {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            TextureDesc::Color(c) => c.serialize(s),
            TextureDesc::Table(t) => t.serialize(s),
        }
    }
}

struct TextureVisitor;

impl<'de> Visitor<'de> for TextureVisitor {
    type Value = TextureDesc;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a colour ([r, g, b] or \"#rrggbb\") or a texture table ({ type = \"checker\" | \"image\" | \"pattern\", ... })")
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<TextureDesc, E> {
        ColorVisitor.visit_str(v).map(TextureDesc::Color)
    }

    fn visit_seq<A: SeqAccess<'de>>(self, seq: A) -> Result<TextureDesc, A::Error> {
        ColorVisitor.visit_seq(seq).map(TextureDesc::Color)
    }

    fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<TextureDesc, A::Error> {
        TextureTableDesc::deserialize(de::value::MapAccessDeserializer::new(map))
            .map(TextureDesc::Table)
    }
}

impl<'de> Deserialize<'de> for TextureDesc {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(TextureVisitor)
    }
}

/// An object's `material`: the name of a `[materials]` entry, or an inline table.
#[derive(Clone, Debug, PartialEq)]
pub enum MaterialRef {
    /// A name from `[materials]`.
    Named(String),
    /// A material given in place.
    Inline(Box<MaterialDesc>),
}

impl Serialize for MaterialRef {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            MaterialRef::Named(n) => n.serialize(s),
            MaterialRef::Inline(m) => m.serialize(s),
        }
    }
}

struct MaterialRefVisitor;

impl<'de> Visitor<'de> for MaterialRefVisitor {
    type Value = MaterialRef;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a material name or an inline material table")
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<MaterialRef, E> {
        Ok(MaterialRef::Named(v.to_string()))
    }

    fn visit_string<E: de::Error>(self, v: String) -> Result<MaterialRef, E> {
        Ok(MaterialRef::Named(v))
    }

    fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<MaterialRef, A::Error> {
        MaterialDesc::deserialize(de::value::MapAccessDeserializer::new(map))
            .map(|m| MaterialRef::Inline(Box::new(m)))
    }
}

impl<'de> Deserialize<'de> for MaterialRef {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(MaterialRefVisitor)
    }
}

/// A transform's `scale`: one factor for all axes, or `[x, y, z]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScaleDesc(pub [f64; 3]);

impl Serialize for ScaleDesc {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let [x, y, z] = self.0;
        if x == y && y == z {
            x.serialize(s)
        } else {
            self.0.serialize(s)
        }
    }
}

struct ScaleVisitor;

impl<'de> Visitor<'de> for ScaleVisitor {
    type Value = ScaleDesc;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a number or [x, y, z]")
    }

    fn visit_f64<E: de::Error>(self, v: f64) -> Result<ScaleDesc, E> {
        Ok(ScaleDesc([v; 3]))
    }

    fn visit_i64<E: de::Error>(self, v: i64) -> Result<ScaleDesc, E> {
        Ok(ScaleDesc([v as f64; 3]))
    }

    fn visit_u64<E: de::Error>(self, v: u64) -> Result<ScaleDesc, E> {
        Ok(ScaleDesc([v as f64; 3]))
    }

    fn visit_seq<A: SeqAccess<'de>>(self, seq: A) -> Result<ScaleDesc, A::Error> {
        <[f64; 3]>::deserialize(de::value::SeqAccessDeserializer::new(seq)).map(ScaleDesc)
    }
}

impl<'de> Deserialize<'de> for ScaleDesc {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(ScaleVisitor)
    }
}

/// Where a "pbr" material expects a number (`metallic`, `roughness`, ...): the number, or a
/// texture table whose one channel, as stored (not sRGB-decoded), multiplies a `factor`, as
/// glTF's textures multiply their factors.
#[derive(Clone, Debug, PartialEq)]
pub enum NumberDesc {
    /// One value.
    Value(f64),
    /// A channel of an image.
    Texture(NumberTextureDesc),
}

impl NumberDesc {
    /// The number, or the texture's factor.
    pub fn value(&self) -> f64 {
        match self {
            NumberDesc::Value(v) => *v,
            NumberDesc::Texture(t) => t.factor,
        }
    }
}

impl From<f64> for NumberDesc {
    fn from(v: f64) -> Self {
        NumberDesc::Value(v)
    }
}

/// `{ type = "image", file = "rough.png", channel = "g", scale = [1, 1], factor = 1 }`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NumberTextureDesc {
    /// Always `"image"`.
    #[serde(rename = "type")]
    pub kind: ImageKind,
    /// A PNG or JPEG file, relative to the scene's folder.
    pub file: String,
    /// Which channel: `"r"` (default), `"g"`, `"b"` or `"a"`.
    #[serde(default)]
    pub channel: Channel,
    /// Repeats per unit of (u, v), default `[1, 1]`.
    #[serde(default = "ones")]
    pub scale: [f64; 2],
    /// Multiplies the channel's value (0..1), default 1.
    #[serde(default = "one")]
    pub factor: f64,
}

/// The one kind of texture that stands for a number.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ImageKind {
    /// An image file.
    Image,
}

/// A channel of an image: R, G, B or A.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Channel {
    /// Red (grey images: their value).
    #[default]
    R,
    /// Green (glTF keeps roughness here).
    G,
    /// Blue (glTF keeps metalness here).
    B,
    /// Alpha.
    A,
}

impl Channel {
    /// 0 for R .. 3 for A.
    pub fn index(self) -> u8 {
        self as u8
    }
}

impl Serialize for NumberDesc {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            NumberDesc::Value(v) => v.serialize(s),
            NumberDesc::Texture(t) => t.serialize(s),
        }
    }
}

struct NumberVisitor;

impl<'de> Visitor<'de> for NumberVisitor {
    type Value = NumberDesc;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a number or an image texture table ({ type = \"image\", file = \"...\", channel = \"r\" })")
    }

    fn visit_f64<E: de::Error>(self, v: f64) -> Result<NumberDesc, E> {
        Ok(NumberDesc::Value(v))
    }

    fn visit_i64<E: de::Error>(self, v: i64) -> Result<NumberDesc, E> {
        Ok(NumberDesc::Value(v as f64))
    }

    fn visit_u64<E: de::Error>(self, v: u64) -> Result<NumberDesc, E> {
        Ok(NumberDesc::Value(v as f64))
    }

    fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<NumberDesc, A::Error> {
        NumberTextureDesc::deserialize(de::value::MapAccessDeserializer::new(map))
            .map(NumberDesc::Texture)
    }
}

impl<'de> Deserialize<'de> for NumberDesc {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(NumberVisitor)
    }
}
