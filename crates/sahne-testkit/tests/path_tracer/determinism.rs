//! The path tracer's images depend on the scene, the seed and the settings only: not on the
//! number of threads, nor on the tile size.

use sahne_core::film::Image;
use sahne_testkit::render_built;

use super::scene;

fn bits(img: &Image) -> Vec<u32> {
    img.pixels.iter().flat_map(|p| [p.r.to_bits(), p.g.to_bits(), p.b.to_bits()]).collect()
}

/// Every kind of emitter (area and point lights, an emitting sphere, the studio environment)
/// and lobes that draw many random numbers (rough glass, clearcoat, sheen), with roulette.
const SCENE: &str = r#"
version = 1
[render]
width = 40
height = 30
samples = 4
integrator = "path"
max_depth = 12
seed = 5
[camera]
position = [0, 1.2, 4]
look_at = [0, 0.5, 0]
fov = 45
[environment]
type = "studio"
intensity = 0.5
[[objects]]
type = "plane"
normal = [0, 1, 0]
material = { model = "pbr", base_color = [0.7, 0.6, 0.5], roughness = 0.6, clearcoat = 1, clearcoat_roughness = 0.2 }
[[objects]]
type = "sphere"
center = [-0.8, 0.5, 0]
radius = 0.5
material = { model = "pbr", roughness = 0.3, transmission = 1, thickness = 1 }
[[objects]]
type = "sphere"
center = [0.7, 0.5, 0.2]
radius = 0.5
material = { model = "pbr", base_color = [0.2, 0.3, 0.8], sheen_color = [1, 0.8, 0.6], sheen_roughness = 0.4 }
[[objects]]
type = "sphere"
center = [0, 2.2, -1]
radius = 0.2
material = { model = "pbr", base_color = [0, 0, 0], emission = [20, 18, 15] }
[[lights]]
type = "area"
position = [1.5, 2.5, 1]
u = [0.5, 0, 0]
v = [0, 0, 0.5]
intensity = 4
[[lights]]
type = "point"
position = [-2, 2, 2]
intensity = 3
"#;

#[test]
fn a_path_traced_image_is_bit_identical_at_one_and_two_threads_and_any_tile_size() {
    let mut built = scene(SCENE);
    let one = bits(&render_built(&built, 1));
    assert!(one.iter().any(|&b| f32::from_bits(b) > 0.0), "a black image proves nothing");
    assert_eq!(one, bits(&render_built(&built, 2)), "1 vs 2 threads");
    built.settings.tile_size = 7;
    assert_eq!(one, bits(&render_built(&built, 2)), "tile size 16 vs 7");
    // and the seed matters: the comparison can fail
    built.settings.seed = 6;
    assert_ne!(one, bits(&render_built(&built, 2)), "another seed, the same image");
}
