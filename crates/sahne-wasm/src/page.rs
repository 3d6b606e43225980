//! What the page's main thread asks without a [`crate::Renderer`] (it holds none): the format's
//! schema for the editor, and the camera of a view (the scene's own, and the core's projection),
//! so that the page restates neither.

use sahne_core::camera::Camera;
use sahne_core::math::{Vec2, Vec3};
use wasm_bindgen::prelude::*;

use crate::{format_of, View};

/// The scene format's schema as JSON text (`sahne_scene::schema::SceneSchema::to_json`): for
/// each section (`render`, `camera`, `environment`, `materials.whitted`, `materials.pbr`,
/// `object_common`, `objects.TYPE`, `light_common`, `lights.TYPE`, `transform`,
/// `textures.TYPE`, `number_texture`), its keys in the format's order as `{ key, kind, default }`
/// (and `required`, `image` where true); `top`, `object_types` and `light_types` list the
/// top-level keys and the types in order. The editor takes every key list and default from it.
#[wasm_bindgen(js_name = sceneSchema)]
pub fn scene_schema() -> String {
    sahne_scene::schema::scene_schema_json()
}

/// The view (12 numbers, as `Renderer.setView` takes them) of a scene's `[camera]`, made as the
/// renderer makes it (`View::from_desc` of the parsed, validated description). `format`:
/// `"toml"`, `"json"` or a file name. Throws the CLI's message for a scene that does not parse.
#[wasm_bindgen(js_name = viewOfScene)]
pub fn view_of_scene(text: &str, format: &str) -> Result<Vec<f32>, JsError> {
    view_of(text, format).map_err(|e| JsError::new(&e))
}

fn view_of(text: &str, format: &str) -> Result<Vec<f32>, String> {
    let fmt = format_of(format)?;
    let desc = sahne_scene::parse(text, fmt, fmt.default_file()).map_err(|e| e.to_string())?;
    Ok(View::from_desc(&desc.camera).to_array())
}

/// The core's camera of `view` (12 numbers) for a `width x height` image.
fn camera_of(view: &[f32], width: u32, height: u32) -> Result<Camera, String> {
    View::from_array(view).ok_or("a view is 12 finite numbers")?.camera(width, height)
}

/// Where the world points `points` (3 numbers each) land in a `width x height` image of `view`:
/// 3 numbers each, film x and y in pixels (continuous: pixel (i, j) spans [i, i + 1) x [j, j +
/// 1), top left origin) and the depth along the view direction, as the core's
/// `Camera::project` does; `NaN`s for a point behind the camera. Throws for a degenerate view.
#[wasm_bindgen(js_name = projectPoints)]
pub fn project_points(
    view: &[f32],
    width: u32,
    height: u32,
    points: &[f32],
) -> Result<Vec<f32>, JsError> {
    let camera = camera_of(view, width, height).map_err(|e| JsError::new(&e))?;
    Ok(projected(&camera, points))
}

fn projected(camera: &Camera, points: &[f32]) -> Vec<f32> {
    let mut out = Vec::with_capacity(points.len());
    for p in points.chunks_exact(3) {
        let p = Vec3::new(p[0], p[1], p[2]);
        let depth = (p - camera.position()).dot(camera.forward());
        match camera.project(p) {
            Some(q) => out.extend_from_slice(&[q.x, q.y, depth]),
            None => out.extend_from_slice(&[f32::NAN; 3]),
        }
    }
    out
}

/// The camera frame of `view` for a `width x height` image, 10 numbers: the unit view
/// direction, the unit right and up directions of the image (world space), and the world
/// length one pixel spans at a depth of 1 along the view direction (at depth `z`, `z` times
/// it). The page's gestures move views by it. Throws for a degenerate view.
#[wasm_bindgen(js_name = cameraFrame)]
pub fn camera_frame(view: &[f32], width: u32, height: u32) -> Result<Vec<f32>, JsError> {
    let camera = camera_of(view, width, height).map_err(|e| JsError::new(&e))?;
    Ok(frame(&camera, width, height))
}

fn frame(camera: &Camera, width: u32, height: u32) -> Vec<f32> {
    // the ray through the image centre, and its neighbours one pixel right and one down, at
    // unit depth: the frame as the camera makes its rays
    let (w, h) = (width.max(1) as f32, height.max(1) as f32);
    let at_unit_depth = |x: f32, y: f32| {
        let d = camera.generate_ray(Vec2::new(x, y), Vec2::splat(0.5)).dir;
        d / d.dot(camera.forward())
    };
    let centre = at_unit_depth(0.5 * w, 0.5 * h);
    let right = at_unit_depth(0.5 * w + 1.0, 0.5 * h) - centre;
    let down = at_unit_depth(0.5 * w, 0.5 * h + 1.0) - centre;
    let forward = camera.forward();
    let mut v = Vec::with_capacity(10);
    v.extend_from_slice(&forward.to_array());
    v.extend_from_slice(&right.normalize_or_zero().to_array());
    v.extend_from_slice(&(-down).normalize_or_zero().to_array());
    v.push(right.length());
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    const SCENE: &str = "version = 1\n[camera]\nposition = [0, 0, 4]\nlook_at = [0, 0, 0]\n\
        fov = 90\n";

    #[test]
    fn the_scenes_view_is_the_renderers_and_projects_its_target_to_the_centre() {
        let view = view_of(SCENE, "toml").unwrap();
        assert_eq!(view, vec![0.0, 0.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 90.0, 0.0, 4.0]);
        assert!(view_of("version = 1\n[camera]\nfov = 200\n", "toml").unwrap_err().contains("fov"));
        let camera = camera_of(&view, 200, 100).unwrap();
        let p = projected(&camera, &[0.0, 0.0, 0.0, 0.0, 0.0, 5.0, 4.0, 0.0, 0.0]);
        assert_eq!(&p[..3], &[100.0, 50.0, 4.0]);
        assert!(p[3..6].iter().all(|v| v.is_nan()), "behind the camera: {p:?}");
        // fov 90: at depth 4 the top edge is 4 above the axis; aspect 2: the side edge 8
        assert!((p[6] - 150.0).abs() < 1e-3 && (p[7] - 50.0).abs() < 1e-3, "{p:?}");
    }

    #[test]
    fn the_frame_is_the_cameras_axes_and_pixel() {
        let view = view_of(SCENE, "toml").unwrap();
        let f = frame(&camera_of(&view, 200, 100).unwrap(), 200, 100);
        let close = |a: &[f32], b: &[f32]| a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-5);
        assert!(close(&f[0..3], &[0.0, 0.0, -1.0]), "{f:?}");
        assert!(close(&f[3..6], &[1.0, 0.0, 0.0]), "{f:?}");
        assert!(close(&f[6..9], &[0.0, 1.0, 0.0]), "{f:?}");
        // 100 pixels span 2 tan(45 degrees) = 2 at unit depth
        assert!((f[9] - 0.02).abs() < 1e-6, "{f:?}");
        assert!(camera_of(&[0.0; 12], 10, 10).is_err());
    }

    #[test]
    fn the_schema_is_the_scene_crates() {
        let v: serde_json::Value = serde_json::from_str(&scene_schema()).unwrap();
        assert_eq!(v, sahne_scene::schema::scene_schema().to_json());
        assert!(v["objects"]["mesh"].as_array().unwrap().iter().any(|k| k["key"] == "variant"));
    }
}
