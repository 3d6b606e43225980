//! glTF animations: node channels with the three interpolations, morph weights and a two-joint
//! skin, posed at known times on small files the testkit writes (known answers), broken
//! animation data kept out with warnings, and the animated Khronos samples of
//! `shared/gltf-anim/` (only where that folder is there).

use std::path::{Path, PathBuf};

use sahne_core::math::Vec3;
use sahne_io::gltf::{import_gltf, Model};
use sahne_io::DirResolver;
use sahne_testkit::animated;

fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("sahne-gltf-anim-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn import(path: &Path) -> Model {
    let bytes = std::fs::read(path).unwrap();
    let name = path.file_name().unwrap().to_string_lossy().into_owned();
    import_gltf(&bytes, &name, &DirResolver::new(path.parent().unwrap()))
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn written(name: &str, write: fn(&Path) -> std::io::Result<()>) -> Model {
    let path = dir(name).join(format!("{name}.gltf"));
    write(&path).unwrap();
    import(&path)
}

/// Imports `write`'s file with `edit` applied to its JSON text.
fn edited(
    name: &str,
    write: fn(&Path) -> std::io::Result<()>,
    edit: &dyn Fn(String) -> String,
) -> Model {
    let path = dir(name).join(format!("{name}.gltf"));
    write(&path).unwrap();
    let text = edit(std::fs::read_to_string(&path).unwrap());
    std::fs::write(&path, text).unwrap();
    import(&path)
}

fn close(a: Vec3, b: [f32; 3]) -> bool {
    (a - Vec3::from(b)).abs().max_element() < 1e-5
}

fn vertex(m: &Model, animation: &str, t: f32, v: usize) -> Vec3 {
    let i = m.animation_index(animation).unwrap_or_else(|| panic!("no animation {animation}"));
    m.posed(i, t).parts[0].mesh.positions[v]
}

#[track_caller]
fn assert_at(m: &Model, animation: &str, t: f32, v: usize, want: [f32; 3]) {
    let got = vertex(m, animation, t, v);
    assert!(close(got, want), "{animation} at t = {t}: vertex {v} at {got}, expected {want:?}");
}

#[test]
fn a_linear_translation_moves_the_node_to_its_interpolated_place() {
    let m = written("slide", animated::write_node_animations);
    // at t = 0.5 of 0..2 from (1,0,0) to (3,0,0): (1.5,0,0)
    assert_at(&m, "slide", 0.5, 1, [2.5, 0.0, 0.0]);
    assert_at(&m, "slide", 0.5, 2, [1.5, 1.0, 0.0]);
    // at t = 0 it is at (1,0,0), not where the rest pose has it
    assert_at(&m, "slide", 0.0, 0, [1.0, 0.0, 0.0]);
    assert!(close(m.parts[0].mesh.positions[0], [0.0; 3]));
    // before the first key and past the last one: held
    assert_at(&m, "slide", -3.0, 0, [1.0, 0.0, 0.0]);
    assert_at(&m, "slide", 7.0, 0, [3.0, 0.0, 0.0]);
}

#[test]
fn a_linear_rotation_is_slerped() {
    let m = written("spin", animated::write_node_animations);
    let h = std::f32::consts::FRAC_1_SQRT_2;
    assert_at(&m, "spin", 0.5, 1, [h, h, 0.0]);
    let (c, s) = (std::f32::consts::FRAC_PI_8.cos(), std::f32::consts::FRAC_PI_8.sin());
    // at a quarter of 90 degrees, 22.5 degrees (a linear blend of quaternions would not be)
    assert_at(&m, "spin", 0.25, 1, [c, s, 0.0]);
    assert_at(&m, "spin", 1.0, 1, [0.0, 1.0, 0.0]);
}

#[test]
fn a_step_channel_holds_each_keys_value_until_the_next() {
    let m = written("hold", animated::write_node_animations);
    assert_at(&m, "hold", 0.99, 0, [0.0, 0.0, 0.0]);
    assert_at(&m, "hold", 1.0, 0, [0.0, 1.0, 0.0]);
    assert_at(&m, "hold", 1.5, 0, [0.0, 1.0, 0.0]);
    assert_at(&m, "hold", 2.5, 0, [0.0, 2.0, 0.0]);
}

#[test]
fn a_cubic_spline_channel_is_the_hermite_value_with_tangents_scaled_by_the_interval() {
    let m = written("curve", animated::write_node_animations);
    // s = 0.25 of the interval 0..2: h00 = 0.84375, h10 = 0.140625, h01 = 0.15625,
    // h11 = -0.046875; x = h10 * 2 * 1 + h01 * 1 + h11 * 2 * 3 = 0.15625,
    // y = h10 * 2 * 2 = 0.5625
    assert_at(&m, "curve", 0.5, 0, [0.15625, 0.5625, 0.0]);
    // s = 0.5: x = 0.125 * 2 + 0.5 - 0.125 * 2 * 3 = 0, y = 0.125 * 2 * 2 = 0.5
    assert_at(&m, "curve", 1.0, 0, [0.0, 0.5, 0.0]);
    assert_at(&m, "curve", 2.0, 0, [1.0, 0.0, 0.0]);
}

#[test]
fn a_scale_channel_stretches_the_node() {
    let m = written("squash", animated::write_node_animations);
    assert_at(&m, "squash", 0.0, 1, [2.0, 0.0, 0.0]);
    assert_at(&m, "squash", 0.5, 1, [1.5, 0.0, 0.0]);
    assert_at(&m, "squash", 0.5, 2, [0.0, 1.0, 0.0]);
}

#[test]
fn animations_are_found_by_name_or_index_and_listed_with_their_durations() {
    let m = written("names", animated::write_node_animations);
    let names: Vec<_> = m.animations.iter().map(|a| a.name.as_deref().unwrap()).collect();
    assert_eq!(names, ["slide", "spin", "hold", "curve", "squash"]);
    assert_eq!(m.animation_index("hold"), Some(2));
    assert_eq!(m.animation_index("3"), Some(3));
    assert_eq!(m.animation_index("5"), None);
    assert_eq!(m.animation_index("jump"), None);
    let durations: Vec<f32> = m.animations.iter().map(|a| a.duration()).collect();
    assert_eq!(durations, [2.0, 1.0, 2.0, 2.0, 1.0]);
    assert!(m.warnings.is_empty(), "{:?}", m.warnings);
}

#[test]
fn posing_by_key_finds_names_and_indices_clamps_the_time_and_names_the_animations_it_lacks() {
    let m = written("posed-by", animated::write_node_animations);
    let at = |key: &str, t: f64| m.posed_by(key, t).unwrap().parts[0].mesh.positions[0];
    // `slide` (index 0): from (1,0,0) at t = 0 to (3,0,0) at t = 2
    assert!(close(at("slide", 0.5), [1.5, 0.0, 0.0]));
    assert!(close(at("0", 0.5), [1.5, 0.0, 0.0]));
    // past the end and before the start: the last and first poses, even for huge times
    assert!(close(at("slide", 1e30), [3.0, 0.0, 0.0]));
    assert!(close(at("slide", -7.0), [1.0, 0.0, 0.0]));
    let e = m.posed_by("jump", 0.0).unwrap_err();
    assert_eq!(
        e,
        "no animation `jump`; the file's animations are `slide`, `spin`, `hold`, `curve`, `squash` \
         (or their index, 0 to 4)"
    );
    assert!(m.posed_by("slide", f64::NAN).unwrap_err().contains("finite"));
    let still = Model::default().posed_by("0", 0.0).unwrap_err();
    assert_eq!(still, "no animation `0`: the file has no animations");
}

#[test]
fn a_pose_that_moves_nothing_keeps_the_rest_poses_bits_and_posing_is_repeatable() {
    let m = written("still", animated::write_node_animations);
    let spin = m.animation_index("spin").unwrap();
    // at t = 0 the rotation is the identity
    let p = m.posed(spin, 0.0);
    assert_eq!(p.parts[0].mesh.positions, m.parts[0].mesh.positions);
    assert_eq!(p.parts[0].mesh.normals, m.parts[0].mesh.normals);
    let a = m.posed(spin, 0.3);
    let b = m.posed(spin, 0.3);
    assert_eq!(a.parts[0].mesh.positions, b.parts[0].mesh.positions);
    assert_ne!(a.parts[0].mesh.positions, m.parts[0].mesh.positions);
    let kept = a.parts.iter().zip(&m.parts).all(|(p, q)| p.origin == q.origin);
    assert!(kept && m.parts[0].origin.node.is_some(), "posing keeps each part's origin");
    // an index out of range gives the model as it is
    assert_eq!(m.posed(99, 0.5).parts[0].mesh.positions, m.parts[0].mesh.positions);
}

#[test]
fn a_morph_target_at_weight_a_quarter_moves_its_vertex_a_quarter_of_the_way() {
    let m = written("morph", animated::write_morph_triangle);
    assert_at(&m, "grow", 0.25, 2, [0.0, 1.0, 0.5]);
    assert_at(&m, "grow", 0.25, 1, [1.0, 0.0, 0.0]);
    assert_at(&m, "grow", 1.0, 2, [0.0, 1.0, 2.0]);
    assert!(close(m.parts[0].mesh.positions[2], [0.0, 1.0, 0.0]));
}

#[test]
fn a_two_joint_skin_bends_the_strip_at_the_knee() {
    let m = written("skin", animated::write_two_joint_skin);
    assert!(m.warnings.is_empty(), "{:?}", m.warnings);
    // at t = 0 the joints are at their bind pose: the strip where its vertices say (the mesh
    // node's own (5,0,0) does not apply to a skinned mesh)
    assert_at(&m, "bend", 0.0, 5, [1.0, 2.0, 0.0]);
    // at t = 1 the knee has turned 90 degrees about +z
    assert_at(&m, "bend", 1.0, 5, [-1.0, 2.0, 0.0]);
    assert_at(&m, "bend", 1.0, 4, [-1.0, 1.0, 0.0]);
    assert_at(&m, "bend", 1.0, 3, [0.5, 1.5, 0.0]);
    assert_at(&m, "bend", 1.0, 1, [1.0, 0.0, 0.0]);
    // the import's rest pose is the file's nodes as they are (the mesh node's translation)
    assert!(close(m.parts[0].mesh.positions[1], [6.0, 0.0, 0.0]));
}

#[test]
fn a_sampler_whose_output_does_not_fit_its_keys_is_left_out_with_a_located_warning() {
    // `slide`'s two keys as CUBICSPLINE need six values, and it has two
    let m = edited("badcount", animated::write_node_animations, &|s| {
        s.replacen(r#""interpolation":"LINEAR"}"#, r#""interpolation":"CUBICSPLINE"}"#, 1)
    });
    assert!(m.animations[0].channels.is_empty());
    assert_eq!(m.animations[1].channels.len(), 1);
    let w = m.warnings.join("\n");
    assert!(w.contains("animations[0].channels[0]") && w.contains("left out"), "{w}");
    // the model itself still imports and poses (at rest for the broken animation)
    assert_eq!(m.posed(0, 1.0).parts[0].mesh.positions, m.parts[0].mesh.positions);
}

#[test]
fn a_sampler_input_of_the_wrong_type_is_left_out_with_a_located_warning() {
    // input 0 is the triangle's POSITION accessor, a VEC3: not keyframe times
    let m = edited("badinput", animated::write_node_animations, &|s| {
        s.replacen(r#""samplers":[{"input":3"#, r#""samplers":[{"input":0"#, 1)
    });
    let w = m.warnings.join("\n");
    assert!(w.contains("animations[0].channels[0]") && w.contains("input"), "{w}");
    assert!(m.animations[0].channels.is_empty());
}

#[test]
fn a_model_without_animations_has_no_rig_and_poses_as_it_is() {
    let path = dir("cube").join("cube.gltf");
    sahne_testkit::models::write_variant_cube(&path, &[("red", [1.0, 0.0, 0.0])]).unwrap();
    let m = import(&path);
    assert!(m.animations.is_empty() && m.rig.is_none());
    assert_eq!(m.posed(0, 1.0).parts[0].mesh.positions, m.parts[0].mesh.positions);
}

/// Every animated Khronos sample imports, and each of its animations poses at a few times with
/// finite vertices that the animation moves.
#[test]
fn the_animated_khronos_samples_pose_at_a_few_times() {
    let Some(shared) = sahne_testkit::shared_dir("gltf-anim") else { return };
    let files = sahne_testkit::gltf_model_files(&shared);
    assert!(files.len() >= 10, "{files:?}");
    for f in files {
        let m = import(&f);
        let name = f.file_name().unwrap().to_string_lossy().into_owned();
        if name.starts_with("MorphPrimitivesTest") {
            // the one without an animation (its morph weights are not animated)
            assert!(m.animations.is_empty(), "{name}");
            continue;
        }
        assert!(!m.animations.is_empty(), "{name}: no animations");
        let dropped = ["animations", "not skinned", "not posed", "not used"];
        let bad = m.warnings.iter().any(|w| dropped.iter().any(|d| w.contains(d)));
        assert!(!bad, "{name}: {:?}", m.warnings);
        for (i, a) in m.animations.iter().enumerate() {
            assert!(!a.channels.is_empty(), "{name}: animation {i} has no channels");
            let d = a.duration();
            assert!(d > 0.0, "{name}: animation {i} lasts {d}");
            let poses: Vec<Model> =
                [0.0, 0.3, 0.5, 0.8].iter().map(|s| m.posed(i, s * d)).collect();
            for p in &poses {
                assert_eq!(p.parts.len(), m.parts.len());
                for part in &p.parts {
                    assert!(part.mesh.positions.iter().all(|v| v.is_finite()), "{name}");
                    assert!(!part.mesh.indices.is_empty(), "{name}: a part lost its triangles");
                }
            }
            // the bounds of some part differ between two of the times (a file may animate one
            // of several objects, inside the bounds of the others)
            let bounds: Vec<Vec<_>> =
                poses.iter().map(|p| p.parts.iter().map(|q| q.bounds()).collect()).collect();
            let moved = bounds.windows(2).any(|w| {
                w[0].iter().zip(&w[1]).any(|(a, b)| {
                    (a.min - b.min).abs().max_element() > 1e-4
                        || (a.max - b.max).abs().max_element() > 1e-4
                })
            });
            assert!(moved, "{name}: animation {i}: no part's posed bounds move");
        }
    }
}

#[test]
fn the_khronos_simple_skin_bends_its_top_and_keeps_its_bottom() {
    let Some(shared) = sahne_testkit::shared_dir("gltf-anim") else { return };
    let m = import(&shared.join("SimpleSkin/glTF-Embedded/SimpleSkin.gltf"));
    let d = m.animations[0].duration();
    let rest = m.posed(0, 0.0).bounds();
    let widest = (1..=8)
        .map(|k| m.posed(0, d * k as f32 / 8.0).bounds())
        .max_by(|a, b| (a.max.x - a.min.x).total_cmp(&(b.max.x - b.min.x)))
        .unwrap();
    // the bottom row (y = 0) is held by the root joint, which does not move
    assert!((rest.min.y - widest.min.y).abs() < 1e-4, "{rest:?} {widest:?}");
    // the top leans over: the strip grows wider in x
    assert!(widest.max.x - widest.min.x > rest.max.x - rest.min.x + 0.1, "{rest:?} {widest:?}");
}
