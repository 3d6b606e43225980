//! A zero-configuration studio for a glTF model: a camera fitted to its bounds, three soft area
//! lights (key, fill and rim) that keep their places around the camera, and a floor that
//! catches the model's shadow, coloured so that where it is lit it matches the background.
//! A file's own lights and cameras are used instead, where it has them.
//!
//! The studio is an ordinary [`SceneDesc`] with the model as a `mesh` object, so it can be
//! written out as a scene file and edited.

use glam::{DQuat, EulerRot};
use sahne_core::math::{Bounds3, Transform, Vec3};
use sahne_io::gltf::{LightKind, Model, ModelCamera, Projection};

use crate::desc::*;
use crate::values::{ColorDesc, MaterialRef, ScaleDesc, TextureDesc};

/// The vertical field of view of the fitted camera, degrees: a long lens, as product shots use.
pub const STUDIO_FOV: f64 = 30.0;
/// The default view: degrees of azimuth (from +z towards +x) and elevation.
pub const DEFAULT_ORBIT: [f64; 2] = [30.0, 20.0];
/// The default background, linear RGB (sRGB `#e6e6e6`).
pub const DEFAULT_BACKGROUND: [f64; 3] = [0.791, 0.791, 0.791];
/// The ambient coefficient of the floor (as the models' materials, see `docs/gltf.md`).
const FLOOR_AMBIENT: f64 = 0.15;
/// The diffuse coefficient of the floor.
const FLOOR_DIFFUSE: f64 = 0.8;

/// How to set up the studio.
#[derive(Clone, Debug, PartialEq)]
pub struct StudioOptions {
    /// Image width, pixels.
    pub width: u32,
    /// Image height, pixels; `None`: from the file camera's aspect ratio, or 3/4 of the width.
    pub height: Option<u32>,
    /// Samples per pixel.
    pub samples: u32,
    /// Depth limit of the ray tree.
    pub max_depth: u32,
    /// Camera azimuth and elevation around the model, degrees; `None`: the file's camera if it
    /// has one, else [`DEFAULT_ORBIT`].
    pub orbit: Option<[f64; 2]>,
    /// Moves the fitted camera closer (> 1) or further (< 1).
    pub zoom: f64,
    /// Background colour, linear RGB; `None`: [`DEFAULT_BACKGROUND`].
    pub background: Option<[f64; 3]>,
    /// The material variant to show.
    pub variant: Option<String>,
    /// The file's camera to use, by name or index.
    pub camera: Option<String>,
    /// Ignore the file's own lights and cameras.
    pub studio_only: bool,
    /// Leave the floor out.
    pub no_floor: bool,
    /// Frame the model for every turn about its vertical axis (a turntable), not only this one.
    pub turntable: bool,
    /// The integrator: the path tracer (default), lit by `environment`; or the paper's Whitted
    /// look, lit by three soft area lights.
    pub integrator: IntegratorDesc,
    /// The light all around for the path tracer; `None`: the built-in studio (not seen by camera
    /// rays, which see the background).
    pub environment: Option<EnvironmentDesc>,
    /// Turns the model (model-viewer's `orientation`): roll, pitch and yaw in degrees, yaw
    /// about +y first, then pitch about the turned x axis (positive: the front goes down),
    /// then roll about the turned z axis. The studio fits the model as it is turned; the file's
    /// cameras are left out, its lights turn with it. `None`: as the file places it.
    pub orientation: Option<[f64; 3]>,
    /// Scales the model along its x, y and z axes (model-viewer's `scale`), before it is
    /// turned; each factor finite and not zero. `None`: 1.
    pub scale: Option<[f64; 3]>,
}

impl Default for StudioOptions {
    fn default() -> Self {
        StudioOptions {
            width: 800,
            height: None,
            samples: 4,
            max_depth: 5,
            orbit: None,
            zoom: 1.0,
            background: None,
            variant: None,
            camera: None,
            studio_only: false,
            no_floor: false,
            turntable: false,
            integrator: IntegratorDesc::Path,
            environment: None,
            orientation: None,
            scale: None,
        }
    }
}

/// A studio scene for a model, and what it took from the file.
#[derive(Clone, Debug)]
pub struct Studio {
    /// The scene; its one `mesh` object names the model's file.
    pub desc: SceneDesc,
    /// The file camera used, as `name` or `#index`; `None`: the fitted one.
    pub file_camera: Option<String>,
    /// How many of the file's lights are used (0: the studio's three).
    pub file_lights: usize,
}

fn v3(v: Vec3) -> [f64; 3] {
    [v.x as f64, v.y as f64, v.z as f64]
}

/// The unit direction from the model towards a camera at `azimuth` and `elevation` degrees.
pub fn orbit_direction(azimuth: f64, elevation: f64) -> Vec3 {
    let (az, el) = (azimuth.to_radians(), elevation.to_radians());
    Vec3::new((az.sin() * el.cos()) as f32, el.sin() as f32, (az.cos() * el.cos()) as f32)
}

/// The distance from `target` along `dir` at which a camera with vertical field of view `fov`
/// (degrees) and aspect ratio `aspect` sees every point, with a margin of 8%.
pub fn fit_distance(points: &[Vec3], target: Vec3, dir: Vec3, fov: f64, aspect: f64) -> f32 {
    let forward = -dir;
    let right = forward.cross(Vec3::Y).try_normalize().unwrap_or(Vec3::X);
    let up = right.cross(forward);
    let ty = (fov.to_radians() * 0.5).tan() as f32 * 0.92;
    let tx = ty * aspect as f32;
    let fits = |d: f32| {
        let eye = target + dir * d;
        points.iter().all(|&p| {
            let q = p - eye;
            let z = q.dot(forward);
            z > 0.0 && q.dot(right).abs() <= tx * z && q.dot(up).abs() <= ty * z
        })
    };
    let radius = points.iter().map(|p| (*p - target).length()).fold(0.0f32, f32::max).max(1e-6);
    let (mut lo, mut hi) = (0.0f32, radius * 1e3);
    if !fits(hi) {
        return radius / (ty.min(tx).atan().sin().max(1e-3));
    }
    for _ in 0..48 {
        let mid = 0.5 * (lo + hi);
        if fits(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    hi
}

/// The eight corners of a box; for a turntable, of the box that holds it at every turn about
/// the vertical axis through its centre.
fn frame_points(b: &Bounds3, turntable: bool) -> Vec<Vec3> {
    let (mut lo, mut hi) = (b.min, b.max);
    if turntable {
        let c = b.centroid();
        let r = Vec3::new(b.max.x - c.x, 0.0, b.max.z - c.z).length();
        lo = Vec3::new(c.x - r, lo.y, c.z - r);
        hi = Vec3::new(c.x + r, hi.y, c.z + r);
    }
    Bounds3::new(lo, hi).corners().to_vec()
}

/// `R = Ry(yaw) Rx(pitch) Rz(roll)` (model-viewer's `orientation`) as the format's rotation
/// angles: degrees about x, then y, then z (`R = Rz(c) Ry(b) Rx(a)`), the same matrix.
fn format_angles([roll, pitch, yaw]: [f64; 3]) -> [f64; 3] {
    let r = |d: f64| d.to_radians();
    let q = DQuat::from_euler(EulerRot::YXZ, r(yaw), r(pitch), r(roll));
    // the format's order: about the fixed x, then y, then z axes
    let (a, b, c) = q.to_euler(EulerRot::XYZEx);
    [a, b, c].map(f64::to_degrees)
}

/// The model's transform for `orientation` and `scale`: as the format writes it and as the
/// core applies it; `None` when neither is given.
fn placement(o: &StudioOptions) -> Result<Option<(TransformDesc, Transform)>, String> {
    if o.orientation.is_none() && o.scale.is_none() {
        return Ok(None);
    }
    if let Some(s) = o.scale {
        if s.iter().any(|k| *k == 0.0 || !k.is_finite()) {
            return Err(format!("scale: each factor must be finite and not zero, found {s:?}"));
        }
    }
    if let Some(a) = o.orientation {
        if a.iter().any(|k| !k.is_finite()) {
            return Err(format!("orientation: angles must be finite, found {a:?}"));
        }
    }
    let rotate = o.orientation.map(format_angles);
    let desc = TransformDesc { translate: None, rotate, scale: o.scale.map(ScaleDesc) };
    // as the build will place the mesh object
    let t = crate::transform_of(Some(&desc));
    Ok(Some((desc, t)))
}

/// The studio scene for `model`, read from `file` (as the scene's `mesh` object names it).
pub fn studio(model: &Model, file: &str, o: &StudioOptions) -> Result<Studio, String> {
    let placed = placement(o).map_err(|e| format!("{file}: {e}"))?;
    let b = match &placed {
        Some((_, t)) => t.bounds(&model.bounds()),
        None => model.bounds(),
    };
    if b.is_empty() {
        return Err(format!("{file}: the model has no triangles to render"));
    }
    if let Some(v) = &o.variant {
        if model.variant_index(v).is_none() {
            let names: Vec<String> = model.variants.iter().map(|n| format!("`{n}`")).collect();
            return Err(if names.is_empty() {
                format!("{file}: no variant `{v}`: the file has no material variants")
            } else {
                format!("{file}: no variant `{v}`; the file's variants are {}", names.join(", "))
            });
        }
    }
    let file_camera = match (&o.camera, o.studio_only || o.orbit.is_some() || placed.is_some()) {
        (Some(key), _) => Some(model.camera(key).ok_or_else(|| no_camera(model, file, key))?),
        (None, false) => model.cameras.first(),
        (None, true) => None,
    };
    let aspect_of = |c: &ModelCamera| match c.projection {
        Projection::Perspective { aspect_ratio: Some(a), .. } if a > 0.0 => Some(a as f64),
        Projection::Orthographic { xmag, ymag } if xmag > 0.0 && ymag > 0.0 => {
            Some((xmag / ymag) as f64)
        }
        _ => None,
    };
    let width = o.width.max(1);
    let height = o.height.unwrap_or_else(|| {
        let aspect = file_camera.and_then(aspect_of).unwrap_or(4.0 / 3.0);
        ((width as f64 / aspect).round() as u32).clamp(1, crate::MAX_IMAGE_SIDE)
    });
    let aspect = width as f64 / height as f64;
    let centre = b.centroid();
    let [az, el] = o.orbit.unwrap_or(DEFAULT_ORBIT);
    // straight above or below, the camera's up (+y) would be its view direction
    let el = el.clamp(-89.0, 89.0);
    let camera = match file_camera {
        Some(c) => camera_from_file(c, &b),
        None => {
            let dir = orbit_direction(az, el);
            let d = fit_distance(&frame_points(&b, o.turntable), centre, dir, STUDIO_FOV, aspect)
                / o.zoom.max(1e-3) as f32;
            CameraDesc {
                position: v3(centre + dir * d),
                look_at: v3(centre),
                fov: STUDIO_FOV,
                ..CameraDesc::default()
            }
        }
    };
    let background = o.background.unwrap_or(DEFAULT_BACKGROUND);
    let use_file_lights = !o.studio_only && !model.lights.is_empty();
    let path = o.integrator == IntegratorDesc::Path;
    let lights = if use_file_lights {
        let turned = |l: &sahne_io::gltf::ModelLight| match &placed {
            Some((_, t)) => sahne_io::gltf::ModelLight {
                position: t.point(l.position),
                direction: t.vector(l.direction).normalize_or_zero(),
                ..l.clone()
            },
            None => l.clone(),
        };
        model.lights.iter().map(|l| file_light(&turned(l), centre)).collect()
    } else if path {
        // the studio environment lights the model
        Vec::new()
    } else {
        studio_lights(&b, az)
    };
    let environment = path.then(|| {
        o.environment.clone().unwrap_or(EnvironmentDesc {
            kind: Some(EnvironmentType::Studio),
            visible: false,
            rotate: az,
            ..EnvironmentDesc::default()
        })
    });
    let mut objects = vec![ObjectDesc::Mesh(MeshDesc {
        name: Some(file.rsplit('/').next().unwrap_or(file).to_string()),
        material: None,
        transform: placed.map(|(d, _)| Box::new(d)),
        file: file.to_string(),
        variant: o.variant.clone(),
        material_colors: Default::default(),
        part_materials: Default::default(),
        part_emission: Default::default(),
        hidden_parts: Vec::new(),
        material_textures: Default::default(),
    })];
    if !o.no_floor {
        objects.push(floor(&b, &lights, background, use_file_lights, path));
    }
    let desc = SceneDesc {
        version: crate::FORMAT_VERSION,
        render: RenderDesc {
            width,
            height,
            samples: o.samples.max(1),
            max_depth: o.max_depth.max(1),
            background: BackgroundDesc::Color(ColorDesc(background)),
            integrator: o.integrator,
            ..RenderDesc::default()
        },
        camera,
        materials: Default::default(),
        objects,
        lights,
        environment,
    };
    let file_camera = file_camera.map(|c| {
        let i = model.cameras.iter().position(|k| k == c).unwrap_or(0);
        c.name.clone().or_else(|| c.node_name.clone()).unwrap_or_else(|| format!("#{i}"))
    });
    let file_lights = if use_file_lights { model.lights.len() } else { 0 };
    Ok(Studio { desc, file_camera, file_lights })
}

fn no_camera(model: &Model, file: &str, key: &str) -> String {
    if model.cameras.is_empty() {
        return format!("{file}: no camera `{key}`: the file has no cameras");
    }
    let names: Vec<String> = model
        .cameras
        .iter()
        .enumerate()
        .map(|(i, c)| match c.name.as_ref().or(c.node_name.as_ref()) {
            Some(n) => format!("{i} (`{n}`)"),
            None => i.to_string(),
        })
        .collect();
    format!("{file}: no camera `{key}`; the file's cameras are {}", names.join(", "))
}

/// A file's camera. An orthographic one becomes a distant perspective camera with the same
/// view of the model (Sahne's cameras are perspective).
fn camera_from_file(c: &ModelCamera, b: &Bounds3) -> CameraDesc {
    let centre = b.centroid();
    let radius = 0.5 * b.diagonal().length();
    let depth = (centre - c.position).dot(c.forward);
    let up = if c.up.cross(c.forward).length() > 1e-6 { c.up } else { Vec3::Y };
    match c.projection {
        Projection::Perspective { yfov, .. } => {
            let fov = (yfov as f64).to_degrees().clamp(0.1, 179.0);
            let d = if depth > 1e-6 { depth } else { 1.0 };
            CameraDesc {
                position: v3(c.position),
                look_at: v3(c.position + c.forward * d),
                up: v3(up),
                fov,
                ..CameraDesc::default()
            }
        }
        Projection::Orthographic { ymag, .. } => {
            let back = 20.0 * depth.max(radius).max(ymag.abs()).max(1e-3);
            let eye = c.position + c.forward * depth.max(0.0) - c.forward * back;
            let fov = (2.0 * (ymag.abs().max(1e-6) / back).atan() as f64).to_degrees();
            CameraDesc {
                position: v3(eye),
                look_at: v3(eye + c.forward * back),
                up: v3(up),
                fov: fov.clamp(0.01, 179.0),
                ..CameraDesc::default()
            }
        }
    }
}

/// A punctual light of the file. Candela and lux become Sahne's intensity divided by pi (the
/// radiance of a white Lambertian surface under them); a spot light, which has no distance
/// fall-off in Sahne, takes the fall-off it has at the model's centre.
fn file_light(l: &sahne_io::gltf::ModelLight, centre: Vec3) -> LightDesc {
    let color = ColorDesc([l.color.r as f64, l.color.g as f64, l.color.b as f64]);
    let i = l.intensity.max(0.0) as f64 / std::f64::consts::PI;
    let name = l.name.clone();
    match l.kind {
        LightKind::Directional => LightDesc::Directional(DirectionalLightDesc {
            name,
            color,
            intensity: i,
            shadowless: false,
            direction: v3(l.direction),
            position: None,
            fade: None,
        }),
        LightKind::Point => LightDesc::Point(PointLightDesc {
            name,
            color,
            intensity: i,
            shadowless: false,
            position: v3(l.position),
            falloff: FalloffDesc::InverseSquare,
            fade: None,
        }),
        LightKind::Spot { inner_cone_angle, outer_cone_angle } => {
            let d2 = (centre - l.position).length_squared().max(1e-6) as f64;
            let outer = (outer_cone_angle as f64).to_degrees().clamp(0.01, 89.99);
            let inner = (inner_cone_angle as f64).to_degrees().clamp(0.0, outer);
            LightDesc::Spot(SpotLightDesc {
                name,
                color,
                intensity: i / d2,
                shadowless: false,
                position: v3(l.position),
                look_at: v3(l.position + l.direction),
                angle: outer,
                falloff_angle: Some(inner),
                tightness: 0.0,
                fade: None,
            })
        }
    }
}

/// The studio's three area lights, placed around the model relative to the camera's azimuth
/// (sizes are in model radii as seen from 4 radii away):
/// a key light high on the camera's left, a weaker fill low on its right, and a rim light
/// behind the model.
fn studio_lights(b: &Bounds3, azimuth: f64) -> Vec<LightDesc> {
    let centre = b.centroid();
    let r = (0.5 * b.diagonal().length()).max(1e-3);
    let light = |name: &str, daz: f64, el: f64, intensity: f64, size: f32, n: u32| {
        let dir = orbit_direction(azimuth + daz, el);
        // far away and large: the same soft shadows as a light at 4 r of a tenth the size, but
        // a floor lit almost alike everywhere in view, so that it fades into the background
        let (size, distance) = (size * 10.0, 40.0 * r);
        let pos = centre + dir * distance;
        let u = dir.cross(Vec3::Y).try_normalize().unwrap_or(Vec3::X) * (size * r);
        let v = u.cross(dir).normalize() * (size * r);
        LightDesc::Area(AreaLightDesc {
            name: Some(name.to_string()),
            color: ColorDesc([1.0, 1.0, 1.0]),
            intensity,
            shadowless: false,
            position: v3(pos),
            u: v3(u),
            v: v3(v),
            samples: [n, n],
            model: Default::default(),
            circular: false,
            orient: false,
            jitter: true,
            spot: None,
            fade: None,
            adaptive: None,
        })
    };
    vec![
        light("key", -40.0, 45.0, 0.85, 2.5, 4),
        light("fill", 55.0, 15.0, 0.3, 3.0, 3),
        light("rim", 165.0, 55.0, 0.45, 2.0, 3),
    ]
}

/// A matte floor under the model. Under the studio lights its colour makes a lit patch right
/// under the model match the background, so the floor shows little but the shadow. For the
/// path tracer (`catcher`) it is a shadow catcher: the camera sees the background darkened by
/// the model's shadow alone, exactly the background elsewhere (and on a transparent
/// background, the shadow alone in the alpha channel), while the model's paths still meet the
/// same matte floor, its light from below as before.
fn floor(
    b: &Bounds3,
    lights: &[LightDesc],
    background: [f64; 3],
    file_lights: bool,
    catcher: bool,
) -> ObjectDesc {
    let centre = Vec3::new(b.centroid().x, b.min.y, b.centroid().z);
    let color = if file_lights {
        [0.5; 3]
    } else {
        let irradiance: f64 = lights
            .iter()
            .map(|l| match l {
                LightDesc::Area(a) => {
                    let to =
                        Vec3::new(a.position[0] as f32, a.position[1] as f32, a.position[2] as f32)
                            - centre;
                    a.intensity * to.normalize_or_zero().y.max(0.0) as f64
                }
                _ => 0.0,
            })
            .sum();
        let k = FLOOR_AMBIENT + FLOOR_DIFFUSE * irradiance;
        background.map(|c| (c / k).clamp(0.0, 1.0))
    };
    // a disc, not a plane: far out, the lights stand low and the floor would darken into a
    // band at the horizon; beyond the disc the background shows instead
    let radius = 10.0 * (0.5 * b.diagonal().length()).max(1e-3) as f64;
    ObjectDesc::Disc(DiscDesc {
        name: Some("floor".into()),
        material: Some(MaterialRef::Inline(Box::new(MaterialDesc {
            color: TextureDesc::Color(ColorDesc(color)),
            ambient: FLOOR_AMBIENT,
            diffuse: FLOOR_DIFFUSE,
            shadow_catcher: catcher,
            ..MaterialDesc::default()
        }))),
        transform: None,
        center: v3(centre),
        normal: [0.0, 1.0, 0.0],
        radius,
        inner_radius: 0.0,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// model-viewer's order, `Ry(yaw) Rx(pitch) Rz(roll)`.
    fn orientation_matrix([roll, pitch, yaw]: [f64; 3]) -> sahne_core::math::Mat3 {
        use sahne_core::math::Mat3;
        let r = |a: f64| a.to_radians() as f32;
        Mat3::from_rotation_y(r(yaw))
            * Mat3::from_rotation_x(r(pitch))
            * Mat3::from_rotation_z(r(roll))
    }

    #[test]
    fn the_format_angles_of_an_orientation_turn_every_point_as_it_does() {
        let cases = [
            [0.0, 0.0, 90.0],
            [30.0, -20.0, 45.0],
            [-170.0, 60.0, 200.0],
            [10.0, 90.0, 25.0],
            [0.0, -90.0, -30.0],
            [123.0, 45.0, -67.0],
        ];
        for o in cases {
            let [a, b, c] = format_angles(o).map(|d| d.to_radians() as f32);
            let ours = Transform::from_srt(Vec3::ONE, Vec3::new(a, b, c), Vec3::ZERO).unwrap();
            let theirs = orientation_matrix(o);
            for p in [Vec3::X, Vec3::Y, Vec3::Z, Vec3::new(0.3, -0.7, 0.2)] {
                let d = ours.point(p) - theirs * p;
                assert!(d.length() < 1e-5, "{o:?} at {p}: {} vs {}", ours.point(p), theirs * p);
            }
        }
        // a pure pitch is a pure turn about x, to the last digits (a viewer's scene carries it)
        let [a, b, c] = format_angles([0.0, -90.0, 0.0]);
        assert!((a + 90.0).abs() < 1e-9 && b.abs() < 1e-9 && c.abs() < 1e-9, "{a} {b} {c}");
        // yaw turns the front (+z) towards +x; a positive pitch turns it down
        assert!((orientation_matrix([0.0, 0.0, 90.0]) * Vec3::Z).distance(Vec3::X) < 1e-6);
        assert!((orientation_matrix([0.0, 30.0, 0.0]) * Vec3::Z).y < -0.49);
    }

    /// One triangle in the xy plane, from x 0 to 2 and y 0 to 1.
    fn triangle_model() -> Model {
        let mesh = sahne_io::MeshData {
            positions: vec![Vec3::ZERO, Vec3::new(2.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0)],
            indices: vec![[0, 1, 2]],
            ..Default::default()
        };
        Model {
            parts: vec![sahne_io::gltf::Part { mesh, ..Default::default() }],
            ..Default::default()
        }
    }

    #[test]
    fn an_oriented_and_scaled_model_is_placed_so_and_framed_as_placed() {
        let m = triangle_model();
        let o = StudioOptions { width: 64, ..Default::default() };
        let plain = studio(&m, "t.gltf", &o).unwrap().desc;
        let turned = StudioOptions {
            orientation: Some([0.0, 0.0, 90.0]),
            scale: Some([2.0, 1.0, 1.0]),
            ..o.clone()
        };
        let desc = studio(&m, "t.gltf", &turned).unwrap().desc;
        let ObjectDesc::Mesh(mesh) = &desc.objects[0] else { panic!("the model first") };
        let t = mesh.transform.as_deref().expect("placed");
        assert_eq!(t.scale, Some(ScaleDesc([2.0, 1.0, 1.0])));
        // the triangle now runs along -z, 4 long: the camera looks at its new centre
        let look = desc.camera.look_at;
        assert!(
            (look[2] + 2.0).abs() < 1e-3 && look[0].abs() < 1e-3,
            "{look:?} vs {:?}",
            plain.camera.look_at
        );
        let built = crate::build_with(
            desc.clone(),
            &sahne_io::MemoryResolver::default(),
            "t.toml",
            &crate::Models::from([("t.gltf".to_string(), std::sync::Arc::new(m.clone()))]),
        )
        .unwrap();
        let sahne_core::shape::Shape::Triangle(tri) = &built.scene.primitive(0).shape else {
            panic!("the model's triangle first")
        };
        // (2, 0, 0) scaled to (4, 0, 0), then turned by yaw 90 degrees to (0, 0, -4)
        assert!(tri.p[1].distance(Vec3::new(0.0, 0.0, -4.0)) < 1e-4, "{:?}", tri.p);
        let bad = StudioOptions { scale: Some([1.0, 0.0, 1.0]), ..o };
        assert!(studio(&m, "t.gltf", &bad).unwrap_err().contains("t.gltf: scale: each factor"));
    }

    #[test]
    fn fitted_camera_sees_every_corner_and_no_more_than_needed() {
        let b = Bounds3::new(Vec3::splat(-1.0), Vec3::splat(1.0));
        let pts = frame_points(&b, false);
        let dir = orbit_direction(0.0, 0.0);
        let d = fit_distance(&pts, Vec3::ZERO, dir, 30.0, 1.0);
        // the front face at distance d - 1 must span at most the view: tan(15) * 0.92 * (d - 1) >= 1
        let t = (15f64.to_radians().tan() * 0.92) as f32;
        assert!(t * (d - 1.0) >= 1.0 - 1e-3, "{d}");
        assert!(t * (d - 1.0) <= 1.01, "{d}: tight");
        assert!(orbit_direction(90.0, 0.0).x > 0.99, "positive azimuth turns +z towards +x");
    }

    fn floor_material(o: &ObjectDesc) -> &MaterialDesc {
        match o {
            ObjectDesc::Disc(DiscDesc { material: Some(MaterialRef::Inline(m)), .. }) => m,
            _ => panic!("the floor is a disc with its own material"),
        }
    }

    #[test]
    fn the_path_tracers_floor_catches_shadows_and_whitteds_is_as_it_was() {
        let b = Bounds3::new(Vec3::splat(-1.0), Vec3::splat(1.0));
        let path = floor(&b, &[], DEFAULT_BACKGROUND, false, true);
        let whitted = floor(&b, &[], DEFAULT_BACKGROUND, false, false);
        assert!(floor_material(&path).shadow_catcher);
        assert!(!floor_material(&whitted).shadow_catcher);
        // the same matte floor otherwise: the light it sends back to the model is unchanged
        let mut same = floor_material(&path).clone();
        same.shadow_catcher = false;
        assert_eq!(&same, floor_material(&whitted));
        let text = |o: &ObjectDesc| toml::to_string(floor_material(o)).unwrap();
        assert!(text(&path).contains("shadow_catcher = true"), "{}", text(&path));
        assert!(!text(&whitted).contains("shadow_catcher"), "{}", text(&whitted));
    }

    #[test]
    fn a_transparent_catching_scene_builds_with_its_catcher_and_its_alpha() {
        let text = r#"
            version = 1
            [render]
            width = 8
            height = 6
            integrator = "path"
            background = "transparent"
            [camera]
            position = [0, 1, 5]
            look_at = [0, 0, 0]
            [materials.floor]
            shadow_catcher = true
            [[objects]]
            type = "sphere"
            center = [0, 1, 0]
            radius = 1
            [[objects]]
            type = "plane"
            normal = [0, 1, 0]
            material = "floor"
            [[objects]]
            type = "disc"
            center = [3, 0, 0]
            normal = [0, 1, 0]
            radius = 1
            material = { model = "pbr", shadow_catcher = true }
        "#;
        let assets = sahne_io::MemoryResolver::default();
        let built = crate::load(text, crate::Format::Toml, "t.toml", &assets).expect("valid");
        assert!(built.transparent);
        assert!(built.scene.transparent_background());
        let catching: Vec<bool> = (0..built.scene.primitive_count() as u32)
            .map(|p| built.scene.is_shadow_catcher(p))
            .collect();
        assert_eq!(catching.iter().filter(|&&c| c).count(), 2, "{catching:?}");
        assert!(catching.iter().any(|&c| !c), "the sphere is not one");
        // written out and read again, the key stays
        let desc = crate::parse(text, crate::Format::Toml, "t.toml").unwrap();
        let again = toml::to_string(&desc).unwrap();
        assert_eq!(again.matches("shadow_catcher = true").count(), 2, "{again}");
    }
}
