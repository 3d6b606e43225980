//! Range and reference rules of the format, checked on the parsed description. Every problem is
//! collected with its key path.

use std::collections::BTreeSet;

use crate::desc::*;
use crate::error::KeyPath;
use crate::model::Key;
use crate::suggest::NameIndex;
use crate::values::{ColorDesc, MaterialRef, NumberDesc, TextureDesc, TextureTableDesc};

/// The scene format version this Sahne reads.
pub const FORMAT_VERSION: u32 = 1;

/// Largest image side accepted, in pixels.
pub const MAX_IMAGE_SIDE: u32 = 1 << 15;

/// Collects problems, each with its key path.
#[derive(Debug, Default)]
pub struct Problems(pub Vec<(KeyPath, String)>);

impl Problems {
    fn add(&mut self, path: KeyPath, msg: impl Into<String>) {
        self.0.push((path, msg.into()));
    }

    fn finite(&mut self, path: &KeyPath, key: &str, v: f64) -> bool {
        if v.is_finite() {
            return true;
        }
        self.add(path.key(key), format!("must be a finite number, found {v}"));
        false
    }

    fn non_negative(&mut self, path: &KeyPath, key: &str, v: f64) {
        if self.finite(path, key, v) && v < 0.0 {
            self.add(path.key(key), format!("must not be negative, found {v}"));
        }
    }

    fn positive(&mut self, path: &KeyPath, key: &str, v: f64) {
        if self.finite(path, key, v) && v <= 0.0 {
            self.add(path.key(key), format!("must be positive, found {v}"));
        }
    }

    fn vector(&mut self, path: &KeyPath, key: &str, v: &[f64; 3]) -> bool {
        if v.iter().all(|c| c.is_finite()) {
            return true;
        }
        self.add(path.key(key), format!("must hold finite numbers, found {v:?}"));
        false
    }

    fn direction(&mut self, path: &KeyPath, key: &str, v: &[f64; 3]) {
        if self.vector(path, key, v) && v.iter().all(|&c| c == 0.0) {
            self.add(path.key(key), "must not be the zero vector");
        }
    }

    fn color(&mut self, path: &KeyPath, key: &str, c: &ColorDesc) {
        self.color_at(path.key(key), c)
    }

    fn color_at(&mut self, at: KeyPath, c: &ColorDesc) {
        if !c.0.iter().all(|v| v.is_finite()) {
            self.add(at, format!("must hold finite numbers, found {:?}", c.0));
        } else if c.0.iter().any(|&v| v < 0.0) {
            self.add(at, format!("colour components must be >= 0, found {:?}", c.0));
        }
    }
}

/// Checks a parsed scene. `known_materials` are names defined in `[materials]` (including any
/// whose own table had errors, so that references to them are not reported twice).
pub fn validate(desc: &SceneDesc, known_materials: &BTreeSet<String>) -> Problems {
    let mut p = Problems::default();
    let root = KeyPath::root();
    if desc.version > FORMAT_VERSION {
        p.add(root.key("version"), newer_version(desc.version));
    } else if desc.version != FORMAT_VERSION {
        p.add(root.key("version"), format!("must be {FORMAT_VERSION}, found {}", desc.version));
    }
    render(&mut p, &desc.render);
    camera(&mut p, &desc.camera);
    if let Some(e) = &desc.environment {
        environment(&mut p, e);
    }
    for (name, m) in &desc.materials {
        material(&mut p, &root.key("materials").key(name), m);
    }
    // an object is checked with paths relative to it, which are made whole only for a problem
    // (scenes may hold millions of objects, nearly all of them fine); runs of objects are checked
    // in parallel, and their problems kept in the objects' order
    const RUN: usize = 8192;
    let runs: Vec<&[ObjectDesc]> = desc.objects.chunks(RUN).collect();
    // the names are indexed once, for the suggestions of every unknown material
    let names = NameIndex::new(known_materials.iter().map(String::as_str));
    let found = sahne_core::par::map(&runs, |run| {
        // each object with problems: its index in the run, and the problems
        let mut bad = Vec::new();
        for (k, o) in run.iter().enumerate() {
            let mut found = Problems::default();
            object(&mut found, &KeyPath::root(), o, known_materials, &names);
            if !found.0.is_empty() {
                bad.push((k, found.0));
            }
        }
        bad
    });
    let objects = root.key("objects");
    for (r, bad) in found.into_iter().enumerate() {
        for (k, problems) in bad {
            let path = objects.index(r * RUN + k);
            p.0.extend(problems.into_iter().map(|(rel, msg)| (path.join(&rel), msg)));
        }
    }
    let lights = root.key("lights");
    for (i, l) in desc.lights.iter().enumerate() {
        light(&mut p, &lights.index(i), l);
    }
    p
}

/// The message for a file of a newer format version.
pub fn newer_version(found: u32) -> String {
    format!(
        "this scene is format version {found}, newer than this Sahne reads (version {FORMAT_VERSION}); update Sahne to render it"
    )
}

fn render(p: &mut Problems, r: &RenderDesc) {
    let path = KeyPath::root().key("render");
    for (key, v) in [("width", r.width), ("height", r.height)] {
        if v == 0 || v > MAX_IMAGE_SIDE {
            p.add(
                path.key(key),
                format!("must be between 1 and {MAX_IMAGE_SIDE} pixels, found {v}"),
            );
        }
    }
    if r.samples == 0 {
        p.add(path.key("samples"), "must be at least 1");
    }
    if r.max_depth == 0 {
        p.add(path.key("max_depth"), "must be at least 1 (the primary ray has depth 1)");
    }
    match &r.background {
        BackgroundDesc::Color(c) => p.color(&path, "background", c),
        // rendered with an alpha channel: nothing to check
        BackgroundDesc::Transparent => {}
    }
    p.color(&path, "ambient", &r.ambient);
    p.positive(&path, "assumed_gamma", r.assumed_gamma);
    if p.finite(&path, "adc_bailout", r.adc_bailout) && !(0.0..1.0).contains(&r.adc_bailout) {
        p.add(path.key("adc_bailout"), format!("must be in [0, 1), found {}", r.adc_bailout));
    }
    if let Some(f) = &r.fog {
        let fp = path.key("fog");
        p.color(&fp, "color", &f.color);
        p.positive(&fp, "distance", f.distance);
        for (k, v) in [("filter", f.filter), ("transmit", f.transmit)] {
            if !(0.0..=1.0).contains(&v) {
                p.add(fp.key(k), format!("must be between 0 and 1, found {v}"));
            }
        }
    }
    if p.finite(&path, "exposure", r.exposure) && r.exposure.abs() > 64.0 {
        p.add(
            path.key("exposure"),
            format!("must be between -64 and 64 stops, found {}", r.exposure),
        );
    }
}

fn environment(p: &mut Problems, e: &EnvironmentDesc) {
    let path = KeyPath::root().key("environment");
    let given = [e.file.is_some(), e.color.is_some(), e.kind.is_some(), e.pattern.is_some()];
    match given.iter().filter(|&&g| g).count() {
        0 => p.add(path.clone(), "needs one of `file`, `color`, `type = \"studio\"` or `pattern`"),
        1 => {}
        _ => p.add(path.clone(), "give only one of `file`, `color`, `type` and `pattern`"),
    }
    match &e.pattern {
        Some(t @ TextureTableDesc::Pattern { .. }) => {
            texture(p, &path.key("pattern"), &TextureDesc::Table(t.clone()))
        }
        Some(_) => p.add(path.key("pattern"), "must be a `type = \"pattern\"` table"),
        None => {}
    }
    if let Some(f) = &e.file {
        if f.is_empty() {
            p.add(path.key("file"), "must name a .hdr or .exr file");
        }
    }
    if let Some(c) = &e.color {
        p.color(&path, "color", c);
    }
    p.non_negative(&path, "intensity", e.intensity);
    p.finite(&path, "rotate", e.rotate);
}

/// A "pbr" parameter that must lie in [0, 1]: the number, or a texture's factor (the texture's
/// channel lies in [0, 1] by itself).
fn unit(p: &mut Problems, path: &KeyPath, key: &str, v: Option<&NumberDesc>) {
    let Some(v) = v else { return };
    let (path, key) = match v {
        NumberDesc::Value(_) => (path.clone(), key.to_string()),
        NumberDesc::Texture(t) => {
            let at = path.key(key);
            if t.file.is_empty() {
                p.add(at.key("file"), "must name an image file");
            }
            let [su, sv] = t.scale;
            if !(su.is_finite() && sv.is_finite() && su > 0.0 && sv > 0.0) {
                p.add(at.key("scale"), format!("must be two positive numbers, found [{su}, {sv}]"));
            }
            (at, "factor".to_string())
        }
    };
    let v = v.value();
    if p.finite(&path, &key, v) && !(0.0..=1.0).contains(&v) {
        p.add(path.key(&key), format!("must be between 0 and 1, found {v}"));
    }
}

/// A "whitted" parameter that must be a number (textures stand for numbers in "pbr" only).
fn plain_number(p: &mut Problems, path: &KeyPath, key: &str, v: &NumberDesc) -> Option<f64> {
    match v {
        NumberDesc::Value(v) => Some(*v),
        NumberDesc::Texture(_) => {
            p.add(
                path.key(key),
                "a texture stands for a number only in `model = \"pbr\"` materials; give a number",
            );
            None
        }
    }
}

fn pbr_material(p: &mut Problems, path: &KeyPath, m: &MaterialDesc) {
    for (key, differs) in m.whitted_keys() {
        if differs {
            let hint = if key == "color" { "; use `base_color`" } else { "" };
            p.add(path.key(key), format!("is a key of `model = \"whitted\"` materials{hint}"));
        }
    }
    if let Some(t) = &m.base_color {
        texture(p, &path.key("base_color"), t);
    }
    for (key, v) in [
        ("metallic", Some(&m.metallic)),
        ("roughness", m.roughness.as_ref()),
        ("specular", m.specular.as_ref()),
        ("transmission", m.transmission.as_ref()),
        ("sheen_roughness", m.sheen_roughness.as_ref()),
        ("clearcoat", m.clearcoat.as_ref()),
        ("clearcoat_roughness", m.clearcoat_roughness.as_ref()),
        ("alpha", m.alpha.as_ref()),
    ] {
        unit(p, path, key, v);
    }
    if let Some(ior) = m.ior {
        if p.finite(path, "ior", ior) && ior < 1.0 {
            p.add(path.key("ior"), format!("must be at least 1, found {ior}"));
        }
    }
    for (key, v) in [("thickness", m.thickness), ("attenuation_distance", m.attenuation_distance)] {
        if let Some(v) = v {
            p.non_negative(path, key, v);
        }
    }
    for (key, c) in [
        ("specular_color", &m.specular_color),
        ("attenuation_color", &m.attenuation_color),
        ("sheen_color", &m.sheen_color),
    ] {
        if let Some(c) = c {
            p.color(path, key, c);
        }
    }
    p.color(path, "emission", &m.emission);
}

fn camera(p: &mut Problems, c: &CameraDesc) {
    let path = KeyPath::root().key("camera");
    let ok = p.vector(&path, "position", &c.position) & p.vector(&path, "look_at", &c.look_at);
    p.direction(&path, "up", &c.up);
    if ok && c.position == c.look_at {
        p.add(path.key("look_at"), "must differ from position");
    } else if ok {
        let d = [
            c.look_at[0] - c.position[0],
            c.look_at[1] - c.position[1],
            c.look_at[2] - c.position[2],
        ];
        let u = c.up;
        let cross =
            [d[1] * u[2] - d[2] * u[1], d[2] * u[0] - d[0] * u[2], d[0] * u[1] - d[1] * u[0]];
        let len = |v: [f64; 3]| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        if len(cross) <= 1e-9 * len(d) * len(u) && len(u) > 0.0 {
            p.add(
                path.key("up"),
                "must not be parallel to the view direction (look_at - position)",
            );
        }
    }
    if p.finite(&path, "fov", c.fov) && !(c.fov > 0.0 && c.fov < 180.0) {
        p.add(path.key("fov"), format!("must be between 0 and 180 degrees, found {}", c.fov));
    }
    p.non_negative(&path, "aperture", c.aperture);
    if let Some(f) = c.focus_distance {
        p.positive(&path, "focus_distance", f);
    }
    if let Some(h) = c.view_height {
        p.positive(&path, "view_height", h);
    }
    if let Some(w) = &c.projection {
        let path = path.key("projection");
        let mut angle = |key: &str, a: f64, most: f64| {
            if p.finite(&path, key, a) && !(a > 0.0 && a <= most) {
                p.add(path.key(key), format!("must be in (0, {most}] degrees, found {a}"));
            }
        };
        match *w {
            ProjectionDesc::Fisheye { angle: a }
            | ProjectionDesc::UltraWide { angle: a }
            | ProjectionDesc::Cylinder { angle: a, length: None, .. } => angle("angle", a, 360.0),
            ProjectionDesc::Cylinder { angle: a, length: Some(l), .. } => {
                angle("angle", a, 360.0);
                p.positive(&path, "length", l);
            }
            ProjectionDesc::Spherical { angle: a, v_angle } => {
                angle("angle", a, 360.0);
                angle("v_angle", v_angle, 180.0);
            }
            ProjectionDesc::Panoramic => {}
        }
    }
}

fn material(p: &mut Problems, path: &KeyPath, m: &MaterialDesc) {
    if m.model == MaterialModel::Pbr {
        return pbr_material(p, path, m);
    }
    for (key, set) in m.pbr_keys() {
        if set {
            p.add(path.key(key), "is a key of `model = \"pbr\"` materials; add `model = \"pbr\"`");
        }
    }
    texture(p, &path.key("color"), &m.color);
    let specular = match &m.specular {
        Some(s) => plain_number(p, path, "specular", s).unwrap_or(0.0),
        None => 0.0,
    };
    for (key, v) in [
        ("ambient", m.ambient),
        ("diffuse", m.diffuse),
        ("specular", specular),
        ("shininess", m.shininess),
        ("reflection", m.reflection),
        ("transparency", m.transparency),
    ] {
        p.non_negative(path, key, v);
    }
    p.positive(path, "ior", m.ior.unwrap_or(1.0));
    p.positive(path, "brilliance", m.brilliance);
    if !(0.0..=1.0).contains(&m.filter) {
        p.add(path.key("filter"), format!("must be between 0 and 1, found {}", m.filter));
    }
    if let Some(b) = &m.bump {
        let at = path.key("bump");
        p.finite(&at, "amount", b.amount);
        match &b.pattern {
            t @ TextureTableDesc::Pattern { .. } => {
                texture(p, &at.key("pattern"), &TextureDesc::Table(t.clone()))
            }
            _ => p.add(at.key("pattern"), "must be a `type = \"pattern\"` table"),
        }
    }
    if let Some(metallic) = plain_number(p, path, "metallic", &m.metallic) {
        if p.finite(path, "metallic", metallic) && !(0.0..=1.0).contains(&metallic) {
            p.add(path.key("metallic"), format!("must be between 0 and 1, found {metallic}"));
        }
    }
    p.color(path, "emission", &m.emission);
    pov_finish(p, path, m);
    for (i, layer) in m.layers.iter().enumerate() {
        let at = path.key("layers").index(i);
        if layer.model != MaterialModel::Whitted {
            p.add(at.key("model"), "a layer is a \"whitted\" material");
            continue;
        }
        if !layer.layers.is_empty() {
            p.add(at.key("layers"), "a layer has no layers of its own");
        }
        material(p, &at, layer);
    }
}

/// The keys of POV-Ray's finish and interior terms ("whitted" additions).
fn pov_finish(p: &mut Problems, path: &KeyPath, m: &MaterialDesc) {
    for (key, c) in
        [("reflection_color", &m.reflection_color), ("reflection_min", &m.reflection_min)]
    {
        if let Some(c) = c {
            p.color(path, key, c);
        }
    }
    for (key, v) in [
        ("reflection_falloff", m.reflection_falloff),
        ("reflection_exponent", m.reflection_exponent),
        ("fade_distance", m.fade_distance),
    ] {
        if let Some(v) = v {
            p.positive(path, key, v);
        }
    }
    if let Some(v) = m.fade_power {
        p.non_negative(path, "fade_power", v);
    }
    for (key, v) in [
        ("highlight_metallic", m.highlight_metallic),
        ("reflection_metallic", m.reflection_metallic),
    ] {
        if let Some(v) = v {
            if p.finite(path, key, v) && !(0.0..=1.0).contains(&v) {
                p.add(path.key(key), format!("must be between 0 and 1, found {v}"));
            }
        }
    }
    if let Some(c) = &m.fade_color {
        p.color(path, "fade_color", c);
    }
}

/// A pattern's maps and lists of textures, and its see-through map, at `t`: one map and one
/// list at most, entries ascending, the textures colours, checkers or patterns.
fn pattern_textures(
    p: &mut Problems,
    t: &KeyPath,
    (has_map, texture_map): (bool, &Option<Vec<(f64, TextureDesc)>>),
    (has_colors, textures): (bool, &Option<Vec<TextureDesc>>),
    see_through: &Option<Vec<[f64; 3]>>,
) {
    if has_map && texture_map.is_some() {
        p.add(t.key("texture_map"), "takes the place of `map`: give one of them");
    }
    if has_colors && textures.is_some() {
        p.add(t.key("textures"), "takes the place of `colors`: give one of them");
    }
    let entry = |p: &mut Problems, at: KeyPath, tex: &TextureDesc| {
        if matches!(tex, TextureDesc::Table(TextureTableDesc::Image { .. })) {
            p.add(at, "must be a colour, a checker or a pattern: images are not read here");
        } else {
            texture(p, &at, tex);
        }
    };
    if let Some(m) = texture_map {
        if m.is_empty() {
            p.add(t.key("texture_map"), "must hold at least one [value, texture] entry");
        }
        ascending(p, &t.key("texture_map"), m.iter().map(|e| e.0));
        for (i, (_, tex)) in m.iter().enumerate() {
            entry(p, t.key("texture_map").index(i).index(1), tex);
        }
    }
    for (i, tex) in textures.iter().flatten().enumerate() {
        entry(p, t.key("textures").index(i), tex);
    }
    if let Some(s) = see_through {
        if s.is_empty() {
            p.add(t.key("see_through"), "must hold at least one [value, transparency, filter]");
        }
        ascending(p, &t.key("see_through"), s.iter().map(|e| e[0]));
        for (i, e) in s.iter().enumerate() {
            if !(0.0..=1.0).contains(&e[1]) || !(0.0..=1.0).contains(&e[2]) {
                let at = t.key("see_through").index(i);
                p.add(at, format!("transparency and filter must be in [0, 1], found {e:?}"));
            }
        }
    }
}

/// Values of a map at `at` that do not ascend within [0, 1], each a problem at its entry.
fn ascending(p: &mut Problems, at: &KeyPath, values: impl Iterator<Item = f64>) {
    let mut last = f64::NEG_INFINITY;
    for (i, v) in values.enumerate() {
        if !(0.0..=1.0).contains(&v) || v < last {
            p.add(at.index(i), format!("values must ascend within [0, 1], found {v}"));
        }
        last = v;
    }
}

/// A colour or texture table at `t` (the key path of the colour itself).
fn texture(p: &mut Problems, t: &KeyPath, tex: &TextureDesc) {
    match tex {
        TextureDesc::Color(c) => p.color_at(t.clone(), c),
        TextureDesc::Table(TextureTableDesc::Checker { even, odd, scale }) => {
            let t = t.clone();
            p.color(&t, "even", even);
            p.color(&t, "odd", odd);
            p.positive(&t, "scale", *scale);
        }
        TextureDesc::Table(TextureTableDesc::Pattern {
            pattern,
            vector,
            arms,
            map,
            colors,
            exponent,
            frequency,
            phase,
            matrix,
            turbulence,
            octaves,
            omega,
            lambda,
            brick_size,
            mortar,
            texture_map,
            textures,
            see_through,
            ..
        }) => {
            let t = t.clone();
            let (has_map, has_colors) = (map.is_some(), colors.is_some());
            pattern_textures(p, &t, (has_map, texture_map), (has_colors, textures), see_through);
            if let Some(s) = brick_size {
                if !s.iter().all(|c| c.is_finite() && *c > 0.0) {
                    p.add(t.key("brick_size"), format!("must be positive, found {s:?}"));
                }
            }
            if let Some(m) = mortar {
                let least =
                    brick_size.map_or(3.0, |s| s.iter().copied().fold(f64::INFINITY, f64::min));
                if !(m.is_finite() && *m >= 0.0 && *m < least) {
                    p.add(t.key("mortar"), format!("must be in [0, the brick's size), found {m}"));
                }
            }
            if let Some(v) = turbulence {
                if !v.iter().all(|c| c.is_finite()) {
                    p.add(t.key("turbulence"), format!("must be finite, found {v:?}"));
                }
            }
            if let Some(n) = octaves {
                if !(1..=10).contains(n) {
                    p.add(t.key("octaves"), format!("must be 1 to 10, found {n}"));
                }
            }
            for (k, v) in [("omega", omega), ("lambda", lambda)] {
                if let Some(v) = v {
                    if !v.is_finite() {
                        p.add(t.key(k), format!("must be a finite number, found {v}"));
                    }
                }
            }
            if let Some(v) = vector {
                if !v.iter().all(|c| c.is_finite()) || v.iter().all(|c| *c == 0.0) {
                    p.add(
                        t.key("vector"),
                        format!("must be a finite, non-zero vector, found {v:?}"),
                    );
                }
            }
            if let Some(a) = arms {
                if !a.is_finite() {
                    p.add(t.key("arms"), format!("must be a finite number, found {a}"));
                }
            }
            if let Some(e) = exponent {
                p.positive(&t, "exponent", *e);
            }
            for (k, v) in [("frequency", frequency), ("phase", phase)] {
                if !v.is_finite() {
                    p.add(t.key(k), format!("must be a finite number, found {v}"));
                }
            }
            if let Some(map) = map {
                if map.is_empty() {
                    p.add(t.key("map"), "must hold at least one [value, colour] entry");
                }
                let mut last = f64::NEG_INFINITY;
                for (i, (v, c)) in map.iter().enumerate() {
                    let at = t.key("map").index(i);
                    if !(0.0..=1.0).contains(v) || *v < last {
                        p.add(at.clone(), format!("values must ascend within [0, 1], found {v}"));
                    }
                    last = *v;
                    if !c.0.iter().all(|v| v.is_finite() && *v >= 0.0) {
                        p.add(
                            at,
                            format!("colours must hold finite numbers >= 0, found {:?}", c.0),
                        );
                    }
                }
            }
            let listed = match (colors, textures) {
                (Some(c), _) => Some(("colors", c.len())),
                (None, Some(t)) => Some(("textures", t.len())),
                (None, None) => None,
            };
            if let Some((k, len)) = listed {
                use crate::values::PatternName as N;
                let want = match pattern {
                    N::Checker | N::Brick => Some(2),
                    N::Hexagon => Some(3),
                    _ => None,
                };
                match want {
                    None => p.add(
                        t.key(k),
                        "is for checker, hexagon and brick; other patterns take a `map`",
                    ),
                    Some(n) if len != n => {
                        p.add(t.key(k), format!("must hold {n} entries, found {len}"))
                    }
                    Some(_) => {}
                }
            }
            for (i, c) in colors.iter().flatten().enumerate() {
                if !c.0.iter().all(|v| v.is_finite() && *v >= 0.0) {
                    let at = t.key("colors").index(i);
                    p.add(at, format!("must hold finite numbers >= 0, found {:?}", c.0));
                }
            }
            if let Some(m) = matrix {
                let finite = m.iter().flatten().all(|c| c.is_finite());
                let det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
                    - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                    + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
                if !finite || det.abs() < 1e-12 {
                    p.add(t.key("matrix"), "must be a finite, invertible map");
                }
            }
        }
        TextureDesc::Table(TextureTableDesc::Image { file, scale }) => {
            let t = t.clone();
            if file.is_empty() {
                p.add(t.key("file"), "must name an image file");
            }
            for s in scale {
                if !s.is_finite() || *s == 0.0 {
                    p.add(
                        t.key("scale"),
                        format!("must hold finite, non-zero numbers, found {scale:?}"),
                    );
                    break;
                }
            }
        }
    }
}

fn object(
    p: &mut Problems,
    path: &KeyPath,
    o: &ObjectDesc,
    known: &BTreeSet<String>,
    names: &NameIndex,
) {
    let common = o.common();
    match common.material() {
        Some(MaterialRef::Named(n)) if !known.contains(n) => {
            let mut msg = format!("material `{n}` is not defined in [materials]");
            if let (Some(near), _) = names.nearest(n) {
                msg.push_str(&format!("; did you mean `{near}`?"));
            }
            p.add(path.key("material"), msg);
        }
        Some(MaterialRef::Inline(m)) => material(p, &path.key("material"), m),
        _ => {}
    }
    if let Some(t) = common.transform() {
        let tp = path.key("transform");
        if let Some(v) = &t.translate {
            p.vector(&tp, "translate", v);
        }
        if let Some(v) = &t.rotate {
            p.vector(&tp, "rotate", v);
        }
        if let Some(s) = &t.scale {
            if p.vector(&tp, "scale", &s.0) && s.0.contains(&0.0) {
                p.add(tp.key("scale"), "must not be zero");
            }
        }
    }
    match o {
        ObjectDesc::Sphere(s) => {
            p.vector(path, "center", &s.center);
            p.positive(path, "radius", s.radius);
        }
        ObjectDesc::Disc(d) => {
            p.vector(path, "center", &d.center);
            p.direction(path, "normal", &d.normal);
            p.positive(path, "radius", d.radius);
            p.non_negative(path, "inner_radius", d.inner_radius);
            if d.inner_radius >= d.radius && d.radius > 0.0 {
                p.add(
                    path.key("inner_radius"),
                    format!("must be less than radius ({}), found {}", d.radius, d.inner_radius),
                );
            }
        }
        ObjectDesc::Plane(pl) => {
            p.vector(path, "point", &pl.point);
            p.direction(path, "normal", &pl.normal);
        }
        ObjectDesc::Triangle(t) => {
            for (i, v) in t.vertices.iter().enumerate() {
                p.vector(&path.key("vertices"), &i.to_string(), v);
            }
            if let Some(ns) = &t.normals {
                for (i, n) in ns.iter().enumerate() {
                    p.direction(&path.key("normals"), &i.to_string(), n);
                }
            }
            if let Some(uvs) = &t.uvs {
                if uvs.iter().flatten().any(|c| !c.is_finite()) {
                    p.add(path.key("uvs"), "must hold finite numbers");
                }
            }
        }
        ObjectDesc::Box(b) => {
            if p.vector(path, "min", &b.min) & p.vector(path, "max", &b.max)
                && (0..3).any(|i| b.min[i] >= b.max[i])
            {
                p.add(
                    path.key("max"),
                    format!(
                        "must be greater than min on every axis (min {:?}, max {:?})",
                        b.min, b.max
                    ),
                );
            }
        }
        ObjectDesc::Cylinder(c) => {
            let before = p.0.len();
            let ends = p.vector(path, "base", &c.base) & p.vector(path, "cap", &c.cap);
            p.positive(path, "radius", c.radius);
            let ok = p.0.len() == before;
            if ends && c.base == c.cap {
                p.add(
                    path.key("cap"),
                    format!("must differ from base, found {:?} for both", c.cap),
                );
            } else if ok && crate::build::cone_of(o).is_none() {
                p.add(path.key("cap"), "lies too close to base for a cylinder of this radius");
            }
        }
        ObjectDesc::Cone(c) => {
            let before = p.0.len();
            let ends = p.vector(path, "base", &c.base) & p.vector(path, "cap", &c.cap);
            p.non_negative(path, "base_radius", c.base_radius);
            p.non_negative(path, "cap_radius", c.cap_radius);
            let ok = p.0.len() == before;
            if c.base_radius == 0.0 && c.cap_radius == 0.0 {
                p.add(path.key("cap_radius"), "base_radius and cap_radius must not both be 0");
            } else if ends && c.base == c.cap {
                p.add(
                    path.key("cap"),
                    format!("must differ from base, found {:?} for both", c.cap),
                );
            } else if ok && crate::build::cone_of(o).is_none() {
                p.add(path.key("cap"), "lies too close to base for a cone of these radii");
            }
        }
        ObjectDesc::Torus(t) => {
            let before = p.0.len();
            p.vector(path, "center", &t.center);
            p.positive(path, "major_radius", t.major_radius);
            p.positive(path, "minor_radius", t.minor_radius);
            if p.0.len() == before && crate::build::torus_of(o).is_none() {
                p.add(
                    path.key("minor_radius"),
                    format!(
                        "must be less than major_radius ({}), found {}: spindle and horn tori are not supported",
                        t.major_radius, t.minor_radius
                    ),
                );
            }
        }
        ObjectDesc::Poly(poly) => {
            let at = path.key("coefficients");
            if !(2..=sahne_core::shape::MAX_POLY_ORDER).contains(&poly.order) {
                p.add(path.key("order"), format!("must be 2 to 15, found {}", poly.order));
            } else if poly.coefficients.len() != sahne_core::shape::poly_len(poly.order) {
                p.add(
                    at,
                    format!(
                        "must hold {} numbers for order {}, found {}",
                        sahne_core::shape::poly_len(poly.order),
                        poly.order,
                        poly.coefficients.len()
                    ),
                );
            } else if let Some(i) = poly.coefficients.iter().position(|c| !c.is_finite()) {
                p.add(
                    at.index(i),
                    format!("must be a finite number, found {}", poly.coefficients[i]),
                );
            } else if poly.coefficients.iter().all(|&c| c == 0.0) {
                p.add(at, "must not all be 0");
            }
        }
        ObjectDesc::Superellipsoid(s) => {
            let at = path.key("exponents");
            for (i, v) in s.exponents.iter().enumerate() {
                if !(v.is_finite() && *v > 0.0) {
                    p.add(at.index(i), format!("must be positive, found {v}"));
                }
            }
        }
        ObjectDesc::Blob(b) => {
            let before = p.0.len();
            p.positive(path, "threshold", b.threshold);
            let at = path.key("components");
            if b.components.is_empty() {
                p.add(at.clone(), "must hold at least one component");
            }
            for (i, c) in b.components.iter().enumerate() {
                let cp = at.index(i);
                p.positive(&cp, "radius", c.radius);
                if p.finite(&cp, "strength", c.strength) && c.strength == 0.0 {
                    p.add(cp.key("strength"), "must not be 0");
                }
                match (&c.center, &c.base, &c.cap) {
                    (Some(v), None, None) => {
                        p.vector(&cp, "center", v);
                    }
                    (None, Some(a), Some(b)) => {
                        if p.vector(&cp, "base", a) & p.vector(&cp, "cap", b) && a == b {
                            p.add(
                                cp.key("cap"),
                                format!("must differ from base, found {b:?} for both"),
                            );
                        }
                    }
                    _ => p.add(
                        cp.clone(),
                        "must have either `center` (a sphere) or `base` and `cap` (a cylinder)",
                    ),
                }
            }
            if p.0.len() == before && !b.components.iter().any(|c| c.strength > 0.0) {
                p.add(at, "must hold a component of positive strength (the blob is empty)");
            } else if p.0.len() == before && crate::build::implicit_of(o).is_none() {
                p.add(at, "make no blob in single precision");
            }
        }
        ObjectDesc::Sor(_) | ObjectDesc::Lathe(_) | ObjectDesc::Prism(_) => {
            p.0.extend(crate::sweeps::problems(o, path))
        }
        ObjectDesc::Mesh(m) => {
            let lower = m.file.to_ascii_lowercase();
            let gltf = sahne_io::gltf::is_gltf_path(&m.file);
            if !lower.ends_with(".obj") && !gltf {
                p.add(
                    path.key("file"),
                    format!("`{}`: meshes must be Wavefront .obj or glTF .gltf/.glb files", m.file),
                );
            }
            match &m.variant {
                Some(_) if !gltf => p.add(
                    path.key("variant"),
                    "material variants exist only in glTF files (.gltf, .glb)",
                ),
                Some(v) if v.is_empty() => p.add(path.key("variant"), "must name a variant"),
                _ => {}
            }
            material_colors(p, path, m, gltf);
            part_keys(p, path, m, gltf);
        }
        ObjectDesc::Csg(c) => {
            let at = path.key("children");
            if c.children.is_empty() {
                p.add(at.clone(), "must hold at least one object");
            }
            for (i, child) in c.children.iter().enumerate() {
                let cp = at.index(i);
                match &child.object {
                    ObjectDesc::Cylinder(o) if o.open => p.add(
                        cp.key("open"),
                        "an open cylinder encloses no volume: not a csg child",
                    ),
                    ObjectDesc::Cone(o) if o.open => {
                        p.add(cp.key("open"), "an open cone encloses no volume: not a csg child")
                    }
                    ObjectDesc::Sor(o) if o.open => {
                        p.add(cp.key("open"), "an open sor encloses no volume: not a csg child")
                    }
                    ObjectDesc::Prism(o) if o.open => {
                        p.add(cp.key("open"), "an open prism encloses no volume: not a csg child")
                    }
                    ObjectDesc::Sphere(_)
                    | ObjectDesc::Box(_)
                    | ObjectDesc::Plane(_)
                    | ObjectDesc::Cylinder(_)
                    | ObjectDesc::Cone(_)
                    | ObjectDesc::Torus(_)
                    | ObjectDesc::Poly(_)
                    | ObjectDesc::Superellipsoid(_)
                    | ObjectDesc::Blob(_)
                    | ObjectDesc::Sor(_)
                    | ObjectDesc::Lathe(_)
                    | ObjectDesc::Prism(_)
                    | ObjectDesc::Csg(_) => object(p, &cp, &child.object, known, names),
                    other => p.add(
                        cp.key("type"),
                        format!(
                            "a csg child must be a closed solid (sphere, box, plane, cylinder, \
                             cone, torus, sor, lathe, prism, poly, superellipsoid, blob or csg), \
                             found `{}`",
                            other.kind()
                        ),
                    ),
                }
            }
        }
    }
}

/// The `material_colors` of a mesh object: glTF only, keys that name a material or an index,
/// valid colours.
fn material_colors(p: &mut Problems, path: &KeyPath, m: &MeshDesc, gltf: bool) {
    if m.material_colors.is_empty() {
        return;
    }
    let colors = path.key("material_colors");
    if !gltf {
        p.add(colors, "material colours exist only for glTF files (.gltf, .glb)");
        return;
    }
    if m.material.is_some() {
        p.add(colors, "has no effect: `material` replaces every material of the file");
        return;
    }
    for (key, c) in &m.material_colors {
        if let Err(e) = Key::parse(key, "material") {
            p.add(colors.key(key), e);
        } else {
            p.color(&colors, key, c);
        }
    }
}

/// The part by part keys of a mesh object (`part_materials`, `part_emission`, `hidden_parts`,
/// `material_textures`): glTF only, keys that name a part or material by name or index, valid
/// colours; the ones that change materials have no effect beside `material`.
fn part_keys(p: &mut Problems, path: &KeyPath, m: &MeshDesc, gltf: bool) {
    let given = [
        ("part_materials", !m.part_materials.is_empty()),
        ("part_emission", !m.part_emission.is_empty()),
        ("hidden_parts", !m.hidden_parts.is_empty()),
        ("material_textures", !m.material_textures.is_empty()),
    ];
    for (key, _) in given.iter().filter(|(_, g)| *g) {
        if !gltf {
            p.add(
                path.key(key),
                "parts and their materials exist only for glTF files (.gltf, .glb)",
            );
        } else if m.material.is_some() && *key != "hidden_parts" {
            p.add(path.key(key), "has no effect: `material` replaces every material of the file");
        }
    }
    if !gltf {
        return;
    }
    let key = |p: &mut Problems, at: KeyPath, k: &str, what: &str| {
        if let Err(e) = Key::parse(k, what) {
            p.add(at, e);
        }
    };
    for (part, mat) in &m.part_materials {
        key(p, path.key("part_materials").key(part), part, "part");
        key(p, path.key("part_materials").key(part), mat, "material");
    }
    for (part, c) in &m.part_emission {
        key(p, path.key("part_emission").key(part), part, "part");
        p.color(&path.key("part_emission"), part, c);
    }
    for (i, part) in m.hidden_parts.iter().enumerate() {
        key(p, path.key("hidden_parts").index(i), part, "part");
    }
    for (mat, slots) in &m.material_textures {
        let at = path.key("material_textures").key(mat);
        key(p, at.clone(), mat, "material");
        for (slot, file) in slots {
            if TextureSlotName::parse(slot).is_none() {
                let names: Vec<&str> = TextureSlotName::ALL.iter().map(|s| s.name()).collect();
                let e = format!("no texture slot `{slot}`; the slots are {}", names.join(", "));
                p.add(at.key(slot), e);
            } else if file.is_empty() {
                p.add(at.key(slot), "must name an image file");
            }
        }
    }
}

/// The candidate nearest to `word` by edit distance, when it is near enough to be a typo.
pub fn nearest<'a>(word: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    candidates
        .into_iter()
        .map(|c| (strsim::levenshtein(word, c), c))
        .filter(|(d, c)| *d <= 2.max(c.len() / 3))
        .min_by_key(|(d, _)| *d)
        .map(|(_, c)| c)
}

#[path = "validate_light.rs"]
mod light_rules;
use light_rules::light;
