//! The camera (see the module docs of [`crate::scene`] for the aspect and handedness rules).
//!
//! POV-Ray 3.7 manual, 3.4.2.1 ("Placing the camera"): defaults `location <0, 0, 0>`,
//! `direction <0, 0, 1>`, `up <0, 1, 0>`, `right <1.33, 0, 0>`, `sky <0, 1, 0>`; `angle A`
//! sets the length of `direction` to `|right| / (2 tan(A / 2))`; `look_at` turns `direction`
//! toward the point (its length kept) with `sky` as the up hint.

use super::Cx;
use crate::block::{Block, Item};
use crate::error::PovError;
use sahne_scene::desc::ProjectionDesc;

fn len(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

impl Cx {
    /// Sets the camera, the handedness and the default image size from the scene's last
    /// `camera` block (or POV-Ray's default camera).
    pub(super) fn camera(&mut self, b: Option<&Block>) -> Result<(), PovError> {
        let mut location = [0.0; 3];
        let mut direction = [0.0, 0.0, 1.0];
        let mut up = [0.0, 1.0, 0.0];
        let mut right = [1.33, 0.0, 0.0];
        let mut sky = [0.0, 1.0, 0.0];
        let mut look_at: Option<[f64; 3]> = None;
        let mut angle: Option<(f64, crate::Loc)> = None;
        // the second angle of a spherical camera
        let mut v_angle: Option<f64> = None;
        let mut ortho = false;
        // whether `right` or `up` was given (an orthographic view's size)
        let mut sized = false;
        let mut other_type: Option<String> = None;
        let mut cylinder = 1;
        // the camera's transforms, applied to the frame the other keywords make
        let mut moved = crate::transform::Affine::IDENTITY;
        if let Some(b) = b {
            // `camera { Declared .. }`: the declared camera's items, then these
            let b = &flattened(b);
            let mut c = super::Cursor::new(b);
            while let Some(item) = c.next() {
                match item {
                    Item::Word(w, loc) => match w.as_str() {
                        "location" => location = c.vec3("a point")?,
                        "look_at" => look_at = Some(c.vec3("a point")?),
                        "direction" => direction = c.vec3("a vector")?,
                        "up" => {
                            up = c.vec3("a vector")?;
                            sized = true;
                        }
                        "right" => {
                            right = c.vec3("a vector")?;
                            sized = true;
                        }
                        "sky" => sky = c.vec3("a vector")?,
                        "angle" => {
                            let a = c.float("an angle in degrees")?;
                            // fisheye and the other wide cameras take up to 360
                            if !(a > 0.0 && a <= 360.0) {
                                return Err(PovError::new(
                                    loc.clone(),
                                    format!("angle must be in (0, 360], found {a}"),
                                ));
                            }
                            angle = Some((a, loc.clone()));
                            if let Some(crate::value::Value::Float(v)) = c.opt_value() {
                                v_angle = Some(*v);
                            }
                        }
                        "perspective" => {}
                        "orthographic" => ortho = true,
                        kind @ ("fisheye" | "ultra_wide_angle" | "panoramic" | "cylinder"
                        | "spherical") => {
                            if kind == "cylinder" {
                                let k = c.float("the cylinder type (1 to 4)")?;
                                if ![1.0, 2.0, 3.0, 4.0].contains(&k) {
                                    return Err(PovError::new(
                                        loc.clone(),
                                        format!(
                                            "the cylinder camera's type is 1, 2, 3 or 4, found {k}"
                                        ),
                                    ));
                                }
                                cylinder = k as u8;
                            }
                            other_type = Some(kind.to_string());
                        }
                        kind @ ("omnimax" | "mesh_camera") => {
                            other_type = Some(kind.to_string());
                            self.warn(
                                loc,
                                format!("the {kind} camera is not rendered; a perspective camera is used"),
                            );
                        }
                        other => {
                            if let Some(t) = self.transform_word(other, loc, &mut c)? {
                                moved = moved.then(&t);
                            } else {
                                c.opt_value();
                                self.warn(
                                    loc,
                                    format!("camera `{other}` is read but not rendered"),
                                );
                            }
                        }
                    },
                    other => {
                        self.warn(&other.loc(), "this part of the camera is read but not rendered")
                    }
                }
            }
        }
        let (lr, lu) = (len(right), len(up));
        if lr == 0.0 || lu == 0.0 || len(direction) == 0.0 {
            let loc = b.map(|b| b.loc.clone());
            return Err(PovError::new(
                loc.unwrap_or_else(|| crate::Loc { file: "".into(), line: 1, col: 1 }),
                "the camera's right, up and direction must not be zero",
            ));
        }
        // POV-Ray tells the handedness from the vectors as given: `up x direction` along
        // `right` is its usual left-handed space.
        let c = cross(up, direction);
        self.mirror = c[0] * right[0] + c[1] * right[1] + c[2] * right[2] > 0.0;
        let wide_angle = angle.as_ref().map(|(a, _)| *a);
        let angle = match angle {
            Some((a, loc)) if a >= 180.0 => {
                if other_type.is_none() {
                    return Err(PovError::new(
                        loc,
                        format!("a perspective camera's angle must be below 180, found {a}"),
                    ));
                }
                None
            }
            other => other.map(|(a, _)| a),
        };
        let dlen = match angle {
            Some(a) => lr / (2.0 * (a.to_radians() / 2.0).tan()),
            None => len(direction),
        };
        let fov = 2.0 * (lu / (2.0 * dlen)).atan();
        let target = match look_at {
            Some(t) => t,
            None => {
                let d = len(direction);
                [0, 1, 2].map(|i| location[i] + direction[i] / d)
            }
        };
        let mut hint = if look_at.is_some() { sky } else { up };
        let view = [0, 1, 2].map(|i| target[i] - location[i]);
        if len(cross(hint, view)) <= 1e-12 * len(hint) * len(view) {
            // looking along the sky: POV-Ray keeps the `right` given and takes `up` square to
            // it and the view (`direction x right`)
            hint = cross(view, right);
        }
        let (location, target) = (moved.point(location), moved.point(target));
        let hint = [0, 1, 2].map(|i| (0..3).map(|j| moved.l[i][j] * hint[j]).sum::<f64>());
        self.desc.camera.position = self.p(location);
        self.desc.camera.look_at = self.p(target);
        self.desc.camera.up = self.p(hint);
        self.desc.camera.fov = fov.to_degrees();
        // POV-Ray's orthographic view is `right` by `up`; with `angle`, its width is what the
        // angle sees at the distance of `look_at` (manual 3.4.2.2.2), and with `look_at` but
        // neither `angle`, `right` nor `up`, what the angle of `direction` and `right` sees
        // there (measured on its pictures: the view grows with the distance)
        self.desc.camera.view_height = ortho.then(|| {
            let d = look_at.map(|t| len([0, 1, 2].map(|i| t[i] - location[i])));
            match (angle, d) {
                (Some(a), Some(d)) => 2.0 * d * (a.to_radians() / 2.0).tan() * lu / lr,
                (None, Some(d)) if !sized => lu * d / len(direction),
                _ => lu,
            }
        });
        // the wide projections, as POV-Ray draws them with `up` of length 1 and `right` as long
        // as the picture is wide (the usual `right x*image_width/image_height`)
        let degrees = |default: f64| wide_angle.unwrap_or(default);
        self.desc.camera.projection = match other_type.as_deref() {
            Some("fisheye") => Some(ProjectionDesc::Fisheye { angle: degrees(90.0) }),
            Some("ultra_wide_angle") => Some(ProjectionDesc::UltraWide { angle: degrees(90.0) }),
            Some("panoramic") => Some(ProjectionDesc::Panoramic),
            Some("cylinder") => Some(ProjectionDesc::Cylinder {
                angle: degrees(90.0),
                horizontal: cylinder % 2 == 0,
                moving: cylinder > 2,
                length: Some(if cylinder % 2 == 0 { lr } else { lu }),
            }),
            Some("spherical") => Some(ProjectionDesc::Spherical {
                angle: degrees(360.0),
                v_angle: v_angle.unwrap_or(180.0).clamp(f64::MIN_POSITIVE, 180.0),
            }),
            _ => None,
        };
        if let (Some(kind), Some(b)) = (other_type.as_deref(), b) {
            let cylinder =
                matches!(self.desc.camera.projection, Some(ProjectionDesc::Cylinder { .. }));
            if self.desc.camera.projection.is_some() && !cylinder && (lu - 1.0).abs() > 1e-9 {
                let msg = format!(
                    "the {kind} camera is drawn as with `up` of length 1 (this one is {lu})"
                );
                self.warn(&b.loc, msg);
            }
        }
        self.desc.render.width = 800;
        self.desc.render.height = ((800.0 * lu / lr).round() as u32).clamp(1, 16384);
        Ok(())
    }
}

/// A camera block with the declared cameras inside it replaced by their items, in place.
fn flattened(b: &Block) -> Block {
    let mut items = Vec::with_capacity(b.items.len());
    for item in &b.items {
        match item {
            Item::Block(inner) if inner.kind == "camera" => items.extend(flattened(inner).items),
            other => items.push(other.clone()),
        }
    }
    Block { kind: b.kind.clone(), loc: b.loc.clone(), items, depth: b.depth }
}
