//! Pigments: a colour, or a pattern with its colour map (POV-Ray 3.7 manual, sections 3.5.1,
//! "Pigment", and 3.5.11, "Patterns"), as the format's `type = "pattern"` texture.
//!
//! A pattern's place is POV-Ray's: transforms inside the pigment, then those of the texture
//! and of the object written after it, then the parents' (a transform before the texture
//! statement moves the object, not its texture). While an object is read the pattern's matrix
//! maps pattern space to the space read so far; [`Cx::place_pattern`] composes the transforms
//! that follow, and [`Cx::finish_pattern`] the parents' and the mirror into Sahne's world.
//!
//! Read and rendered: the patterns `checker gradient onion spherical cylindrical boxed planar
//! leopard wood marble radial spiral1 spiral2`, `color_map`/`colour_map` (entries `[v colour]` and the
//! old `[v1, v2 colour colour]`), `frequency phase` and the waves `ramp_wave triangle_wave
//! sine_wave scallop_wave cubic_wave poly_wave`. Filter and transmit of a map's colours are
//! left out (the material has one transparency). The noise patterns (`bozo spotted bumps
//! granite agate wrinkles dents crackle`) and `turbulence octaves omega lambda` render with
//! Sahne's own noise and a warning (its values are not POV-Ray's); `ripples` and `waves` are
//! drawn as their formula in the core; the other patterns are warnings.

use sahne_scene::desc::{BumpDesc, MaterialDesc};
use sahne_scene::values::{ColorDesc, PatternName, TextureDesc, TextureTableDesc, WaveName};

use super::{Cursor, Cx};
use crate::block::{Block, Item};
use crate::error::PovError;
use crate::transform::Affine;
use crate::value::Value;

impl Cx {
    /// A `pigment { .. }` block into `m.color` (and `m.transparency`).
    pub(super) fn pigment(&mut self, b: &Block, m: &mut MaterialDesc) -> Result<(), PovError> {
        self.deeper(&b.loc, |cx| cx.pigment_at(b, m))
    }

    fn pigment_at(&mut self, b: &Block, m: &mut MaterialDesc) -> Result<(), PovError> {
        let mut c = Cursor::new(b);
        let mut spec = Spec::default();
        let mut list: Vec<TextureDesc> = Vec::new();
        let mut map: Option<Vec<MapEntry>> = None;
        let mut pigment_map: Option<Vec<(f64, TextureDesc)>> = None;
        let mut place = Affine::IDENTITY;
        let mut inner_pattern = false;
        while let Some(item) = c.next() {
            match item {
                Item::Value(Value::Function(_), loc) => {
                    self.warn(loc, "a function pigment is not rendered");
                }
                Item::Value(v, loc) => {
                    let col = v.color().map_err(|e| PovError::new(loc.clone(), e))?;
                    if spec.is_checker() {
                        list.push(TextureDesc::Color(ColorDesc(self.rgb(&col, loc))));
                    } else {
                        m.color = TextureDesc::Color(ColorDesc(self.rgb(&col, loc)));
                        (m.transparency, m.filter) = see_through(col[3], col[4]);
                        spec.pattern = None;
                    }
                }
                Item::Block(inner) => match inner.kind.as_str() {
                    "color_map" | "colour_map" => map = Some(self.color_map(inner)?),
                    "pigment_map" => pigment_map = Some(self.pigment_map(inner)?),
                    "pigment" if spec.is_checker() => {
                        // `checker pigment { .. }, pigment { .. }`: each its own texture
                        list.push(self.sub_pigment(inner)?);
                    }
                    "pigment" => {
                        // a declared pigment: this block's map and transforms go to it
                        self.texture(inner, m)?;
                        inner_pattern = true;
                    }
                    _ => self.texture(inner, m)?,
                },
                Item::Word(w, loc) => {
                    if let Some(t) = self.transform_word(w, loc, &mut c)? {
                        place = place.then(&t);
                        continue;
                    }
                    if spec.read(w, loc, &mut c)? {
                        continue;
                    }
                    c.opt_value();
                    self.warn(loc, format!("pigment `{w}` is read but not rendered"));
                }
            }
        }
        let mut maps = Maps::default();
        if spec.is_checker() {
            let defaults = spec.default_list();
            while list.len() < defaults.len() {
                list.push(TextureDesc::Color(defaults[list.len()]));
            }
            list.truncate(defaults.len());
            if list.iter().all(|t| matches!(t, TextureDesc::Color(_))) {
                let colors = list.iter().filter_map(|t| match t {
                    TextureDesc::Color(c) => Some(*c),
                    TextureDesc::Table(_) => None,
                });
                maps.colors = Some(colors.collect());
            } else {
                maps.textures = Some(list);
            }
        } else if let Some(pm) = pigment_map.filter(|pm| !pm.is_empty()) {
            maps.texture_map = Some(pm);
        } else if let Some(map) = map {
            if map.iter().any(|(.., [f, t])| f + t > 0.0) {
                let ft = map.iter().map(|(v, _, [f, t])| {
                    let (kt, share) = see_through(*f, *t);
                    [*v, kt, share]
                });
                maps.see_through = Some(ft.collect());
            }
            maps.map = Some(map.into_iter().map(|(v, c, _)| (v, c)).collect());
        }
        spec.warn_noise(self);
        if spec.pattern.is_none() && inner_pattern {
            if let TextureDesc::Table(t) = &mut m.color {
                given_maps(t, maps);
                move_pattern(t, &place);
            }
            return Ok(());
        }
        let Some(mut table) = spec.table(maps, &place) else {
            return Ok(());
        };
        // the pigment's transforms move its entries too
        move_entries(&mut table, &place);
        m.color = TextureDesc::Table(table);
        m.transparency = 0.0;
        m.filter = 0.0;
        Ok(())
    }

    /// `texture { PATTERN texture_map { [v texture { .. }] .. } }`, or a checker or brick of
    /// two textures: the first entry's material with the others laid over it, each seen where
    /// the pattern's value reaches its entry, blended with the one below from the entry
    /// before (Sahne's `"blended"` layering).
    pub(super) fn texture_map(&mut self, b: &Block, m: &mut MaterialDesc) -> Result<(), PovError> {
        let mut c = Cursor::new(b);
        let mut spec = Spec::default();
        let mut place = Affine::IDENTITY;
        let mut entries: Vec<(f64, MaterialDesc)> = Vec::new();
        while let Some(item) = c.next() {
            match item {
                Item::Block(inner) if inner.kind == "texture_map" => {
                    for e in &inner.items {
                        match e {
                            // `[T]` without a value (an `average`'s) is not read
                            Item::Block(e)
                                if e.kind == "["
                                    && matches!(
                                        e.items.first(),
                                        Some(Item::Value(Value::Float(_), _))
                                    ) =>
                            {
                                entries.push(self.texture_map_entry(e)?);
                            }
                            other => self
                                .warn(&other.loc(), "this part of the texture map is not rendered"),
                        }
                    }
                }
                Item::Block(inner) if inner.kind == "texture" && spec.is_checker() => {
                    let mut t = self.layer_base();
                    self.texture(inner, &mut t)?;
                    entries.push((entries.len() as f64, t));
                }
                Item::Word(w, loc) => {
                    if let Some(t) = self.transform_word(w, loc, &mut c)? {
                        place = place.then(&t);
                    } else if !spec.read(w, loc, &mut c)? {
                        c.opt_value();
                        self.warn(loc, format!("texture `{w}` is read but not rendered"));
                    }
                }
                other => {
                    self.warn(&other.loc(), "this part of the texture is read but not rendered")
                }
            }
        }
        spec.warn_noise(self);
        if spec.pattern.is_none() || entries.is_empty() {
            self.warn(&b.loc, "a texture map without a pattern or entries is not rendered");
            return Ok(());
        }
        if matches!(spec.pattern, Some((PatternName::Hexagon, ..))) || !m.layers.is_empty() {
            let msg =
                "a hexagon of textures, or a texture map over layers, is drawn as its first entry";
            self.warn(&b.loc, msg);
            entries.truncate(1);
        }
        if spec.is_checker() {
            entries.truncate(2);
        } else {
            ascending_in_unit(entries.iter_mut().map(|e| &mut e.0));
        }
        for (_, e) in entries.iter_mut() {
            // the texture's transforms move its entries' patterns too
            self.place_pattern(e, &place);
        }
        let mut it = entries.into_iter();
        let Some((mut last, bottom)) = it.next() else { return Ok(()) };
        *m = super::objects::opacity_applied(bottom);
        m.layering = sahne_scene::desc::LayeringDesc::Blended;
        for (v, mut layer) in it {
            let maps = Maps {
                texture_map: Some(vec![(0.0, layer.color.clone())]),
                see_through: Some(vec![[last, 1.0, 0.0], [v, 0.0, 0.0]]),
                ..Maps::default()
            };
            if let Some(t) = spec.table(maps, &place) {
                layer.color = TextureDesc::Table(t);
            }
            layer.transparency = 0.0;
            layer.filter = 0.0;
            m.layers.push(layer);
            last = v;
        }
        Ok(())
    }

    /// `[v texture { .. }]` of a texture map: its value and a texture's body (`[0.2 T]`,
    /// `[0.4 pigment { .. } finish { .. } rotate x*90]`).
    fn texture_map_entry(&mut self, e: &Block) -> Result<(f64, MaterialDesc), PovError> {
        let Some((v, body)) = map_entry(e, "texture") else {
            let msg = "a texture map entry is `[value texture { .. }]`";
            return Err(PovError::new(e.loc.clone(), msg));
        };
        let mut t = self.layer_base();
        self.texture(&body, &mut t)?;
        if !t.layers.is_empty() {
            self.warn(&e.loc, "the upper layers of a texture map's entry are not rendered");
            t.layers.clear();
        }
        Ok((v, t))
    }

    /// A pigment inside another (an entry of a checker or of a pigment map) as a texture of its
    /// own; its filter and transmit are not rendered there (warned).
    fn sub_pigment(&mut self, b: &Block) -> Result<TextureDesc, PovError> {
        let mut sub = MaterialDesc::default();
        self.pigment(b, &mut sub)?;
        let see_through = matches!(
            &sub.color,
            TextureDesc::Table(TextureTableDesc::Pattern { see_through: Some(_), .. })
        );
        if sub.transparency > 0.0 || see_through {
            let msg = "filter and transmit of a pigment inside a pattern are not rendered";
            self.warn(&b.loc, msg);
        }
        if let TextureDesc::Table(TextureTableDesc::Pattern { see_through, .. }) = &mut sub.color {
            *see_through = None;
        }
        Ok(sub.color)
    }

    /// `pigment_map { [v pigment { .. }] .. }`: each entry's value and texture (an entry is
    /// its value and a pigment's body: `[0.4 radial frequency 10]`, `[0.2 Jade]`).
    fn pigment_map(&mut self, b: &Block) -> Result<Vec<(f64, TextureDesc)>, PovError> {
        let mut out = Vec::new();
        for item in &b.items {
            let entry = match item {
                Item::Block(e) => map_entry(e, "pigment"),
                _ => None,
            };
            let Some((v, body)) = entry else {
                self.warn(&item.loc(), "this part of the pigment map is not rendered");
                continue;
            };
            out.push((v, self.sub_pigment(&body)?));
        }
        if out.is_empty() {
            // every entry was warned of: the pigment keeps its colour
            self.warn(&b.loc, "a pigment map with no entry Sahne reads is not rendered");
        }
        ascending_in_unit(out.iter_mut().map(|e| &mut e.0));
        Ok(out)
    }

    /// A `normal { pattern [amount] .. }` block into `m.bump` (POV-Ray's default amount is
    /// 0.5); noise and the normal-only patterns (`bumps dents ripples waves wrinkles` ...)
    /// are warnings.
    pub(super) fn normal(&mut self, b: &Block, m: &mut MaterialDesc) -> Result<(), PovError> {
        self.deeper(&b.loc, |cx| cx.normal_at(b, m))
    }

    fn normal_at(&mut self, b: &Block, m: &mut MaterialDesc) -> Result<(), PovError> {
        let mut c = Cursor::new(b);
        let mut spec = Spec::default();
        let mut amount = 0.5;
        let mut place = Affine::IDENTITY;
        while let Some(item) = c.next() {
            match item {
                Item::Value(Value::Function(_), loc) => {
                    self.warn(loc, "a function normal is not rendered");
                    return Ok(());
                }
                Item::Value(v, loc) => {
                    amount = v.float().map_err(|e| PovError::new(loc.clone(), e))?;
                }
                Item::Block(inner) if inner.kind == "normal" => self.normal(inner, m)?,
                Item::Block(inner) => self
                    .warn(&inner.loc, format!("normal `{}` is read but not rendered", inner.kind)),
                Item::Word(w, loc) => {
                    if let Some(t) = self.transform_word(w, loc, &mut c)? {
                        place = place.then(&t);
                        if let Some(bump) = m.bump.as_mut() {
                            if spec.pattern.is_none() {
                                // a transform of a declared normal read above
                                move_pattern(&mut bump.pattern, &t);
                            }
                        }
                        continue;
                    }
                    if spec.read(w, loc, &mut c)? {
                        continue;
                    }
                    match w.as_str() {
                        "bump_size" => amount = c.float("a number")?,
                        other => {
                            c.opt_value();
                            self.warn(loc, format!("normal `{other}` is read but not rendered"));
                            return Ok(());
                        }
                    }
                }
            }
        }
        if spec.is_checker() {
            self.warn(&b.loc, "a checker, hexagon or brick normal is not rendered");
            return Ok(());
        }
        spec.warn_noise(self);
        if let Some(pattern) = spec.table(Maps::default(), &place) {
            m.bump = Some(BumpDesc { amount, pattern });
        }
        Ok(())
    }

    /// `color_map { [v colour] .. }` (or the old `[v1, v2 colour colour]`): each entry's value,
    /// colour, and filter and transmit.
    fn color_map(&mut self, b: &Block) -> Result<Vec<MapEntry>, PovError> {
        self.deeper(&b.loc, |cx| cx.color_map_at(b))
    }

    fn color_map_at(&mut self, b: &Block) -> Result<Vec<MapEntry>, PovError> {
        let mut out: Vec<MapEntry> = Vec::new();
        for item in &b.items {
            match item {
                Item::Block(e) if e.kind == "[" => {
                    let mut nums = Vec::new();
                    let mut cols = Vec::new();
                    // POV-Ray's old colour words: `[0.5 red 1 blue 0.4]`
                    let mut words: Option<[f64; 5]> = None;
                    let mut it = e.items.iter().peekable();
                    while let Some(i) = it.next() {
                        if let Item::Word(w, loc) = i {
                            let k = match w.as_str() {
                                "red" => 0,
                                "green" => 1,
                                "blue" => 2,
                                "filter" => 3,
                                "transmit" => 4,
                                _ => {
                                    return Err(PovError::new(
                                        loc.clone(),
                                        format!("`{w}` is not part of a colour map entry"),
                                    ))
                                }
                            };
                            let Some(Item::Value(Value::Float(f), _)) = it.next() else {
                                return Err(PovError::new(
                                    loc.clone(),
                                    format!("`{w}` needs a number"),
                                ));
                            };
                            words.get_or_insert([0.0; 5])[k] = *f;
                            if !matches!(it.peek(), Some(Item::Word(..))) {
                                let c = words.take().unwrap_or_default();
                                cols.push((ColorDesc(self.rgb(&c, loc)), [c[3], c[4]]));
                            }
                            continue;
                        }
                        match i {
                            Item::Value(Value::Float(f), _) if cols.is_empty() => nums.push(*f),
                            Item::Value(v, loc) => {
                                let c = v.color().map_err(|e| PovError::new(loc.clone(), e))?;
                                cols.push((ColorDesc(self.rgb(&c, loc)), [c[3], c[4]]));
                            }
                            other => {
                                return Err(PovError::new(
                                    other.loc(),
                                    "expected a value and a colour in this colour map entry",
                                ))
                            }
                        }
                    }
                    match (nums.as_slice(), cols.as_slice()) {
                        ([v], [(c, ft)]) => out.push((*v, *c, *ft)),
                        ([a, b], [(c, cf), (d, df)]) => {
                            out.push((*a, *c, *cf));
                            out.push((*b, *d, *df));
                        }
                        _ => return Err(PovError::new(
                            e.loc.clone(),
                            "a colour map entry is `[value colour]` or `[v1, v2 colour colour]`",
                        )),
                    }
                }
                Item::Block(inner) if matches!(inner.kind.as_str(), "color_map" | "colour_map") => {
                    out.extend(self.color_map(inner)?)
                }
                other => self.warn(&other.loc(), "this part of the colour map is not rendered"),
            }
        }
        ascending_in_unit(out.iter_mut().map(|e| &mut e.0));
        if out.is_empty() {
            return Err(PovError::new(b.loc.clone(), "an empty colour map"));
        }
        Ok(out)
    }

    /// Composes `t` onto the patterns of `m` (its colour's and its bump's), if it has them (a
    /// transform written after them).
    pub(super) fn place_pattern(&self, m: &mut MaterialDesc, t: &Affine) {
        if let TextureDesc::Table(p) = &mut m.color {
            move_pattern(p, t);
        }
        if let Some(b) = m.bump.as_mut() {
            move_pattern(&mut b.pattern, t);
        }
        for layer in &mut m.layers {
            self.place_pattern(layer, t);
        }
    }

    /// Places the pattern of `m` in Sahne's world: `outer` (the parents' transforms), then the
    /// mirror of POV-Ray's left-handed space when the scene is mirrored.
    pub(super) fn finish_pattern(&self, m: &mut MaterialDesc, outer: &Affine) {
        self.place_pattern(m, outer);
        if self.mirror {
            let mut f = Affine::IDENTITY;
            f.l[2][2] = -1.0;
            self.place_pattern(m, &f);
        }
    }
}

/// A pattern as a pigment or normal block writes it: which pattern with its arguments, and how
/// its value is shaped (`frequency`, `phase`, the wave words).
struct Spec {
    pattern: Option<PatternWord>,
    wave: Option<WaveName>,
    exponent: Option<f64>,
    frequency: f64,
    phase: f64,
    turbulence: Option<[f64; 3]>,
    brick_size: Option<[f64; 3]>,
    mortar: Option<f64>,
    octaves: Option<u32>,
    omega: Option<f64>,
    lambda: Option<f64>,
    /// Where the noise was asked for (a noise pattern or `turbulence`), for one warning.
    noise_at: Option<crate::Loc>,
}

impl Default for Spec {
    fn default() -> Self {
        Spec {
            pattern: None,
            wave: None,
            exponent: None,
            frequency: 1.0,
            phase: 0.0,
            turbulence: None,
            brick_size: None,
            mortar: None,
            octaves: None,
            omega: None,
            lambda: None,
            noise_at: None,
        }
    }
}

impl Spec {
    /// Reads `w` (and its arguments) when it is a pattern's name or one of the shaping words.
    fn read(&mut self, w: &str, loc: &crate::Loc, c: &mut Cursor) -> Result<bool, PovError> {
        if let Some(p) = pattern_word(w, c)? {
            if NOISE.contains(&w) {
                self.noise_at.get_or_insert_with(|| loc.clone());
            }
            self.pattern = Some(p);
            return Ok(true);
        }
        match w {
            "turbulence" => {
                let v = c.opt_value().ok_or_else(|| {
                    PovError::new(loc.clone(), "`turbulence` needs an amount or a vector")
                })?;
                let t = match v {
                    Value::Float(f) => [*f; 3],
                    other => other.vec3().map_err(|e| PovError::new(loc.clone(), e))?,
                };
                self.turbulence = Some(t);
                self.noise_at.get_or_insert_with(|| loc.clone());
            }
            "brick_size" => {
                let v = c.opt_value().ok_or_else(|| {
                    PovError::new(loc.clone(), "`brick_size` needs a size or a vector")
                })?;
                self.brick_size = Some(match v {
                    Value::Float(f) => [*f; 3],
                    other => other.vec3().map_err(|e| PovError::new(loc.clone(), e))?,
                });
            }
            "mortar" => self.mortar = Some(c.float("a thickness")?),
            "octaves" => self.octaves = Some(c.float("a count")?.round().clamp(1.0, 10.0) as u32),
            "omega" => self.omega = Some(c.float("a number")?),
            "lambda" => self.lambda = Some(c.float("a number")?),
            "frequency" => self.frequency = c.float("a number")?,
            "phase" => self.phase = c.float("a number")?,
            "ramp_wave" => self.wave = Some(WaveName::Ramp),
            "triangle_wave" => self.wave = Some(WaveName::Triangle),
            "sine_wave" => self.wave = Some(WaveName::Sine),
            "scallop_wave" => self.wave = Some(WaveName::Scallop),
            "cubic_wave" => self.wave = Some(WaveName::Cubic),
            "poly_wave" => {
                self.wave = Some(WaveName::Poly);
                self.exponent = c.opt_value().map(Value::float).transpose().ok().flatten();
            }
            _ => return Ok(false),
        }
        Ok(true)
    }

    /// Whether the pattern read takes a list of colours (checker, hexagon, brick), not a map.
    fn is_checker(&self) -> bool {
        matches!(
            self.pattern,
            Some((PatternName::Checker | PatternName::Hexagon | PatternName::Brick, ..))
        )
    }

    /// How many colours the listed pattern read takes, and POV-Ray's defaults for them.
    fn default_list(&self) -> Vec<ColorDesc> {
        match self.pattern {
            Some((PatternName::Hexagon, ..)) => vec![
                ColorDesc([0.0, 0.0, 1.0]),
                ColorDesc([0.0, 1.0, 0.0]),
                ColorDesc([1.0, 0.0, 0.0]),
            ],
            Some((PatternName::Brick, ..)) => {
                vec![ColorDesc([0.5; 3]), ColorDesc([0.6, 0.15, 0.15])]
            }
            // POV-Ray's checker: blue and green unless given
            _ => vec![ColorDesc([0.0, 0.0, 1.0]), ColorDesc([0.0, 1.0, 0.0])],
        }
    }

    /// The format's pattern table of the pattern read, placed by `place` (pattern space to the
    /// space read so far); `None` when no pattern was read.
    fn table(&self, maps: Maps, place: &Affine) -> Option<TextureTableDesc> {
        let (name, vector, arms) = self.pattern?;
        Some(TextureTableDesc::Pattern {
            pattern: name,
            vector,
            arms,
            map: maps.map,
            colors: maps.colors,
            texture_map: maps.texture_map,
            textures: maps.textures,
            see_through: maps.see_through,
            wave: self.wave,
            exponent: self.exponent,
            frequency: self.frequency,
            phase: self.phase,
            matrix: Some(rows(place)),
            turbulence: self.turbulence,
            brick_size: self.brick_size,
            mortar: self.mortar,
            octaves: self.octaves,
            omega: self.omega,
            lambda: self.lambda,
        })
    }

    /// Warns once, where the block first asked for noise, that Sahne's noise is not POV-Ray's.
    fn warn_noise(&self, cx: &mut Cx) {
        if let (Some(loc), Some(_)) = (&self.noise_at, &self.pattern) {
            cx.warn(
                loc,
                "noise is drawn with Sahne's own noise: the pattern differs from POV-Ray's",
            );
        }
    }
}

/// A map entry `[v ..]` as its value and the rest as a block of `kind` (a pigment's or a
/// texture's body); `None` when the item is no entry that starts with a number.
fn map_entry(e: &Block, kind: &str) -> Option<(f64, Block)> {
    let (Some(Item::Value(Value::Float(v), _)), true) = (e.items.first(), e.kind == "[") else {
        return None;
    };
    let body = Block {
        kind: kind.into(),
        loc: e.loc.clone(),
        items: e.items[1..].to_vec(),
        depth: e.depth,
    };
    Some((*v, body))
}

/// An entry of a colour map: value, colour, and POV-Ray's filter and transmit.
type MapEntry = (f64, ColorDesc, [f64; 2]);

/// The colours of a pattern table: a map or a list, of colours or of textures, and where the
/// colour map has filter or transmit, the see-through map along it.
#[derive(Default)]
struct Maps {
    map: Option<Vec<(f64, ColorDesc)>>,
    colors: Option<Vec<ColorDesc>>,
    texture_map: Option<Vec<(f64, TextureDesc)>>,
    textures: Option<Vec<TextureDesc>>,
    see_through: Option<Vec<[f64; 3]>>,
}

/// Gives a declared pattern the maps written after it (`pigment { P color_map { .. } }`): a map
/// replaces its map, texture map and see-through map, a list its lists.
fn given_maps(t: &mut TextureTableDesc, maps: Maps) {
    let TextureTableDesc::Pattern { map, colors, texture_map, textures, see_through, .. } = t
    else {
        return;
    };
    if maps.map.is_some() || maps.texture_map.is_some() {
        (*map, *texture_map, *see_through) = (maps.map, maps.texture_map, maps.see_through);
    }
    if maps.colors.is_some() || maps.textures.is_some() {
        (*colors, *textures) = (maps.colors, maps.textures);
    }
}

/// POV-Ray clamps a map's values into [0, 1] and reads them in order.
fn ascending_in_unit<'a>(values: impl Iterator<Item = &'a mut f64>) {
    let mut last = 0.0f64;
    for v in values {
        *v = v.clamp(last, 1.0);
        last = *v;
    }
}

/// Sahne's transparency and filter share of POV-Ray's filter `f` and transmit `t`: `f + t`, and
/// the share of it the colour tints, `f / (f + t)`.
pub(super) fn see_through(f: f64, t: f64) -> (f64, f64) {
    let (f, t) = (f.max(0.0), t.max(0.0));
    if f + t > 0.0 {
        ((f + t).clamp(0.0, 1.0), (f / (f + t)).clamp(0.0, 1.0))
    } else {
        (0.0, 0.0)
    }
}

/// The patterns made of noise.
const NOISE: &[&str] =
    &["bozo", "spotted", "bumps", "granite", "agate", "wrinkles", "dents", "crackle"];

/// Whether `m`'s colour or bump, or a layer's, is a pattern.
pub(super) fn has_pattern(m: &MaterialDesc) -> bool {
    matches!(m.color, TextureDesc::Table(TextureTableDesc::Pattern { .. }))
        || m.bump.is_some()
        || m.layers.iter().any(has_pattern)
}

/// Composes `t` onto a pattern table's matrix.
fn move_pattern(p: &mut TextureTableDesc, t: &Affine) {
    if let TextureTableDesc::Pattern { matrix: Some(rows_), .. } = p {
        *rows_ = rows(&from_rows(rows_).then(t));
    }
    move_entries(p, t);
}

/// Composes `t` onto the patterns of a pattern table's texture map or list (a transform of the
/// pigment holding them).
fn move_entries(p: &mut TextureTableDesc, t: &Affine) {
    if let TextureTableDesc::Pattern { texture_map, textures, .. } = p {
        let entries = texture_map.iter_mut().flatten().map(|e| &mut e.1);
        for e in entries.chain(textures.iter_mut().flatten()) {
            if let TextureDesc::Table(table) = e {
                move_pattern(table, t);
            }
        }
    }
}

/// A pattern's name and its arguments (`gradient`'s vector, the spirals' arms), or `None` for a
/// word that is no pattern Sahne draws.
type PatternWord = (PatternName, Option<[f64; 3]>, Option<f64>);

fn pattern_word(w: &str, c: &mut Cursor) -> Result<Option<PatternWord>, PovError> {
    let name = match w {
        "checker" => PatternName::Checker,
        "hexagon" => PatternName::Hexagon,
        "brick" => PatternName::Brick,
        "gradient" => PatternName::Gradient,
        "onion" => PatternName::Onion,
        "spherical" => PatternName::Spherical,
        "cylindrical" => PatternName::Cylindrical,
        "boxed" => PatternName::Boxed,
        "planar" => PatternName::Planar,
        "leopard" => PatternName::Leopard,
        "wood" => PatternName::Wood,
        "marble" => PatternName::Marble,
        "radial" => PatternName::Radial,
        "spiral1" => PatternName::Spiral1,
        "spiral2" => PatternName::Spiral2,
        "bozo" | "spotted" | "bumps" => PatternName::Bozo,
        "granite" => PatternName::Granite,
        "agate" => PatternName::Agate,
        "wrinkles" => PatternName::Wrinkles,
        "dents" => PatternName::Dents,
        "crackle" => PatternName::Crackle,
        "ripples" => PatternName::Ripples,
        "waves" => PatternName::Waves,
        _ => return Ok(None),
    };
    let vector = match name {
        PatternName::Gradient => Some(c.vec3("a direction")?),
        _ => None,
    };
    let arms = match name {
        PatternName::Spiral1 | PatternName::Spiral2 => Some(c.float("the number of arms")?),
        _ => None,
    };
    Ok(Some((name, vector, arms)))
}

fn rows(a: &Affine) -> [[f64; 4]; 3] {
    [0, 1, 2].map(|r| [a.l[r][0], a.l[r][1], a.l[r][2], a.t[r]])
}

fn from_rows(m: &[[f64; 4]; 3]) -> Affine {
    Affine { l: [0, 1, 2].map(|r| [m[r][0], m[r][1], m[r][2]]), t: [m[0][3], m[1][3], m[2][3]] }
}
