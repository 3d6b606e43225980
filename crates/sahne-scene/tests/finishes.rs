//! The material keys of POV-Ray's finish and interior terms (additions to the format): variable
//! reflection, reflection colour and exponent, POV-Ray's metallic weights, `conserve_energy`,
//! the interior's fade and filtered shadows; rendered by the Whitted integrator against values
//! worked out by hand from their formulas, read from TOML and JSON, and refused with located
//! errors.

use glam::Vec2;
use sahne_core::integrator::{Integrator, Whitted};
use sahne_core::sampler::Rng;
use sahne_io::MemoryResolver;
use sahne_scene::{load, Built, Format, SceneError};

/// A floor (the `material` keys, no light) seen at `cos` to its normal by a narrow camera,
/// against a background of grey `bg`: the centre pixel shows what the floor reflects and lets
/// through.
fn floor(material: &str, cos: f64, bg: f64) -> Result<Built, SceneError> {
    let sin = (1.0 - cos * cos).sqrt();
    let text = format!(
        "version = 1\n[render]\nwidth = 9\nheight = 9\nbackground = [{bg}, {bg}, {bg}]\n\
         [camera]\nposition = [0, {y}, {z}]\nlook_at = [0, 0, 0]\nup = [1, 0, 0]\nfov = 1\n\
         [[objects]]\ntype = \"plane\"\npoint = [0, 0, 0]\nnormal = [0, 1, 0]\n\
         material = {{ color = [1, 0.5, 0], ambient = 0, diffuse = 0, {material} }}\n",
        y = 10.0 * cos,
        z = 10.0 * sin,
    );
    load(&text, Format::Toml, "f.toml", &MemoryResolver::new())
}

fn centre(b: &Built) -> [f32; 3] {
    let ray = b.scene.camera().generate_ray(Vec2::new(4.5, 4.5), Vec2::ZERO);
    let mut stats = Default::default();
    let c = Whitted { max_depth: 5 }.sample(&b.scene, ray, &mut Rng::new(1, 2, 3), &mut stats).rgb;
    [c.r, c.g, c.b]
}

fn seen(material: &str, cos: f64, bg: f64) -> [f32; 3] {
    centre(&floor(material, cos, bg).unwrap_or_else(|e| panic!("{material}: {e}")))
}

fn close(a: [f32; 3], b: [f32; 3], tol: f32) -> bool {
    a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tol)
}

#[test]
fn a_variable_reflection_goes_from_min_straight_on_to_max_at_grazing_angles() {
    let m = "reflection = 0.8, reflection_min = [0.2, 0.2, 0.2]";
    // min + (max - min) (1 - cos): 0.2 straight on, 0.5 at cos 0.5, of a background of 1
    assert!(close(seen(m, 1.0, 1.0), [0.2; 3], 1e-3), "{:?}", seen(m, 1.0, 1.0));
    assert!(close(seen(m, 0.5, 1.0), [0.5; 3], 1e-3), "{:?}", seen(m, 0.5, 1.0));
    // falloff 2: 0.2 + 0.6 * 0.25 = 0.35
    let m2 = format!("{m}, reflection_falloff = 2");
    assert!(close(seen(&m2, 0.5, 1.0), [0.35; 3], 1e-3), "{:?}", seen(&m2, 0.5, 1.0));
    // without the keys the reflection is the same at every angle
    assert!(close(seen("reflection = 0.8", 0.5, 1.0), [0.8; 3], 1e-3));
}

#[test]
fn a_fresnel_reflection_follows_the_reflectance_of_the_ior() {
    // F = 0.04 straight on for ior 1.5; min 0 by default
    let m = "reflection = 1, reflection_fresnel = true, ior = 1.5";
    assert!(close(seen(m, 1.0, 1.0), [0.04; 3], 1e-3), "{:?}", seen(m, 1.0, 1.0));
    // cos 0.5 (60 degrees): Rs = 0.1778, Rp = 0.0017 by Fresnel's equations, F = 0.0898
    assert!(close(seen(m, 0.5, 1.0), [0.0898; 3], 1e-3), "{:?}", seen(m, 0.5, 1.0));
}

#[test]
fn the_reflection_colour_and_exponent_shape_the_reflected_light() {
    let c = seen("reflection = 0.5, reflection_color = [1, 0.5, 0]", 1.0, 1.0);
    assert!(close(c, [0.5, 0.25, 0.0], 1e-3), "{c:?}");
    // exponent 2: the reflected 0.25 becomes 0.25^(1/2) = 0.5, as POV-Ray renders it
    let c = seen("reflection = 1, reflection_exponent = 2", 1.0, 0.25);
    assert!(close(c, [0.5; 3], 1e-3), "{c:?}");
    let plain = seen("reflection = 1", 1.0, 0.25);
    assert!(close(plain, [0.25; 3], 1e-3), "{plain:?}");
}

#[test]
fn a_metallic_reflection_weighs_its_tint_by_the_angle_as_povray_does() {
    // colour (1, 0.5, 0): 0.8 (1 + (1 - F) (C - 1)), F(60 degrees) = 0.0593
    let m = "reflection = 0.8, reflection_metallic = 1, metallic_fresnel = true";
    let c = seen(m, 0.5, 1.0);
    assert!(close(c, [0.8, 0.4237, 0.0474], 1e-3), "{c:?}");
    // without the angle's weight the tint is the colour
    let c = seen("reflection = 0.8, reflection_metallic = 1", 0.5, 1.0);
    assert!(close(c, [0.8, 0.4, 0.0], 1e-3), "{c:?}");
}

#[test]
fn conserve_energy_takes_what_is_reflected_from_the_light_let_through() {
    // 0.3 of 0.5 reflected; 0.7 of 0.5 let through, against all of it without
    let m = "transparency = 1, reflection = 0.3";
    assert!(close(seen(m, 1.0, 0.5), [0.65; 3], 1e-3), "{:?}", seen(m, 1.0, 0.5));
    let c = seen(&format!("{m}, conserve_energy = true"), 1.0, 0.5);
    assert!(close(c, [0.5; 3], 1e-3), "{c:?}");
}

/// A slab of glass of ior 1 `thick` deep under a narrow camera, over a background of 0.8.
fn slab(material: &str, thick: f64) -> Result<Built, SceneError> {
    let text = format!(
        "version = 1\n[render]\nwidth = 9\nheight = 9\nbackground = [0.8, 0.8, 0.8]\n\
         [camera]\nposition = [0, 10, 0]\nlook_at = [0, 0, 0]\nup = [1, 0, 0]\nfov = 1\n\
         [[objects]]\ntype = \"box\"\nmin = [-5, -{thick}, -5]\nmax = [5, 0, 5]\n\
         material = {{ ambient = 0, diffuse = 0, transparency = 1, {material} }}\n"
    );
    load(&text, Format::Toml, "s.toml", &MemoryResolver::new())
}

#[test]
fn light_through_a_fading_solid_fades_with_its_depth() {
    let m = "fade_distance = 1, fade_power = 2, fade_color = [0.5, 0.25, 0]";
    // F + (1 - F) / (1 + (d / D)^P) at d = 2: 0.6, 0.4, 0.2 of the background
    let c = centre(&slab(m, 2.0).unwrap());
    assert!(close(c, [0.48, 0.32, 0.16], 1e-3), "{c:?}");
    // P = 1000: exp(-(1 - F) d / D)
    let m = "fade_distance = 1, fade_power = 1000, fade_color = [0.5, 0.25, 0]";
    let c = centre(&slab(m, 1.0).unwrap());
    let e = |x: f32| 0.8 * (-x).exp();
    assert!(close(c, [e(0.5), e(0.75), e(1.0)], 1e-3), "{c:?}");
    let plain = centre(&slab("", 2.0).unwrap());
    assert!(close(plain, [0.8; 3], 1e-3), "{plain:?}");
}

/// A floor lit through a sheet of `material` (colour (0.5, 1, 0))
/// that leans over it: the camera sees the floor beside the sheet, not through it. `csg`: the
/// sheet is a CSG union of a box and a sphere beside it.
fn under_sheet(material: &str, csg: bool) -> [f32; 3] {
    let sheet = if csg {
        "type = \"csg\"\noperation = \"union\"\nMATERIAL\n\
         [[objects.children]]\ntype = \"box\"\nmin = [4, 1, -1]\nmax = [6, 1.5, 1]\n\
         [[objects.children]]\ntype = \"sphere\"\ncenter = [5, 3, 0]\nradius = 0.5\n"
    } else {
        "type = \"box\"\nmin = [4, 1, -1]\nmax = [6, 1.5, 1]\nMATERIAL\n"
    };
    let m = format!("material = {{ color = [0.5, 1, 0], ambient = 0, diffuse = 0, {material} }}");
    let text = format!(
        "version = 1\n[render]\nwidth = 9\nheight = 9\n[camera]\nposition = [0, 10, 0.01]\n\
         look_at = [0, 0, 0]\nfov = 1\n\
         [[lights]]\ntype = \"point\"\nposition = [100, 20, 0]\n\
         [[objects]]\ntype = \"plane\"\npoint = [0, 0, 0]\nnormal = [0, 1, 0]\n\
         material = {{ ambient = 0, diffuse = 1 }}\n\
         [[objects]]\n{}",
        sheet.replace("MATERIAL", &m)
    );
    centre(&load(&text, Format::Toml, "s.toml", &MemoryResolver::new()).unwrap())
}

#[test]
fn filtered_shadows_take_the_colour_of_the_filter_through_solids_and_csg() {
    for csg in [false, true] {
        let lit = under_sheet("transparency = 1", csg);
        let plain = under_sheet("transparency = 0.8, filter = 0.5", csg);
        let tinted = under_sheet("transparency = 0.8, filter = 0.5, filter_shadows = true", csg);
        // the light crosses the box's two faces: k_t^2 = 0.64 untinted; tinted
        // 0.64 (0.5 + 0.5 C)^2 per channel: red 0.64 * 0.5625 = 0.36, green 0.64, blue 0.16
        assert!(lit[0] > 0.1, "{lit:?}");
        let ratio = |c: [f32; 3]| [c[0] / lit[0], c[1] / lit[1], c[2] / lit[2]];
        assert!(close(ratio(plain), [0.64; 3], 1e-3), "csg {csg}: {:?}", ratio(plain));
        assert!(close(ratio(tinted), [0.36, 0.64, 0.16], 1e-3), "csg {csg}: {:?}", ratio(tinted));
        // an opaque sheet casts its full shadow either way
        let opaque = under_sheet("transparency = 0, filter_shadows = true", csg);
        assert!(opaque == [0.0; 3], "csg {csg}: {opaque:?}");
    }
}

#[test]
fn the_keys_read_from_json_as_from_toml() {
    let text = r#"{"version": 1, "materials": {"m": {"reflection": 0.5,
        "reflection_min": [0.1, 0.2, 0.3], "reflection_falloff": 2, "reflection_fresnel": true,
        "reflection_exponent": 3, "reflection_color": [1, 0.5, 0.25],
        "highlight_metallic": 0.5, "reflection_metallic": 0.25, "metallic_fresnel": true,
        "conserve_energy": true, "fade_distance": 2, "fade_power": 1001,
        "fade_color": [0.5, 0.5, 0.5], "filter_shadows": true}},
        "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"}]}"#;
    let b = load(text, Format::Json, "m.json", &MemoryResolver::new()).unwrap();
    let m = b.scene.whitted_material_of(0);
    let v = m.reflection_variation.expect("varies");
    assert_eq!((v.min.g, v.falloff, v.fresnel), (0.2, 2.0, true));
    assert_eq!((m.reflection_color.b, m.reflection_exponent), (0.25, 3.0));
    assert_eq!((m.highlight_metallic, m.reflection_metallic), (Some(0.5), Some(0.25)));
    assert!(m.metallic_fresnel && m.conserve_energy && m.filter_shadows);
    let f = m.fade.expect("fades");
    assert_eq!((f.distance, f.power, f.color.r), (2.0, 1001.0, 0.5));
    // and written back out, read again the same
    let desc = sahne_scene::parse(text, Format::Json, "m.json").unwrap();
    let written = serde_json::to_string(&desc).unwrap();
    assert!(written.contains(r#""reflection_fresnel":true"#), "{written}");
    let again = sahne_scene::parse(&written, Format::Json, "m.json").unwrap();
    assert_eq!(serde_json::to_string(&again).unwrap(), written);
}

#[test]
fn explicit_defaults_make_the_same_material_as_none() {
    let keys = "reflection = 0.5, reflection_color = [1, 1, 1], reflection_exponent = 1, \
                metallic_fresnel = false, conserve_energy = false, filter_shadows = false";
    let a = floor(keys, 1.0, 1.0).unwrap();
    let b = floor("reflection = 0.5", 1.0, 1.0).unwrap();
    assert_eq!(a.scene.whitted_material_of(0), b.scene.whitted_material_of(0));
    assert_eq!(centre(&a), centre(&b));
}

fn problem(material: &str) -> (String, Option<u32>, String) {
    let text = format!(
        "version = 1\n[materials.m]\ncolor = [1, 1, 1]\n{material}\n[[objects]]\n\
         type = \"sphere\"\ncenter = [0, 0, 0]\nradius = 1\nmaterial = \"m\"\n"
    );
    let e = load(&text, Format::Toml, "p.toml", &MemoryResolver::new()).unwrap_err();
    let p = &e.problems[0];
    (p.path.to_string(), p.line, p.message.clone())
}

#[test]
fn bad_values_are_refused_at_their_keys() {
    for (line, key) in [
        ("reflection_falloff = 0", "reflection_falloff"),
        ("reflection_exponent = -1", "reflection_exponent"),
        ("reflection_min = [-0.5, 0, 0]", "reflection_min"),
        ("reflection_color = [0, -1, 0]", "reflection_color"),
        ("highlight_metallic = 2", "highlight_metallic"),
        ("reflection_metallic = -0.5", "reflection_metallic"),
        ("fade_distance = 0", "fade_distance"),
        ("fade_power = -1", "fade_power"),
        ("fade_color = [0, 0, -1]", "fade_color"),
    ] {
        let (path, at, msg) = problem(line);
        assert_eq!(path, format!("materials.m.{key}"), "{line}: {msg}");
        assert_eq!(at, Some(4), "{line}: {msg}");
    }
    // a "pbr" material has none of them
    let (path, _, msg) = problem("model = \"pbr\"\nconserve_energy = true");
    assert_eq!(path, "materials.m.conserve_energy", "{msg}");
}
