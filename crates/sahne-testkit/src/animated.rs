//! Small animated glTF files written by the tests themselves, with known answers at known
//! times: a triangle moved by its node (LINEAR translation, slerped rotation, STEP,
//! CUBICSPLINE), a triangle with a morph target, and a strip bent by a two-joint skin. Each
//! `.gltf` carries its buffer inline (base64).

use std::path::Path;

use crate::models::base64;

/// A buffer, its views and accessors, and the JSON of a file around them.
#[derive(Default)]
struct Builder {
    buffer: Vec<u8>,
    views: Vec<String>,
    accessors: Vec<String>,
}

impl Builder {
    /// An accessor of `ty` (`SCALAR`, `VEC3`, ...) over `data` as f32, with its min and max.
    fn floats(&mut self, ty: &str, data: &[f32]) -> usize {
        let width = match ty {
            "SCALAR" => 1,
            "VEC2" => 2,
            "VEC3" => 3,
            "VEC4" => 4,
            _ => 16,
        };
        let bytes: Vec<u8> = data.iter().flat_map(|f| f.to_le_bytes()).collect();
        let count = data.len() / width;
        let mut min = vec![f32::INFINITY; width];
        let mut max = vec![f32::NEG_INFINITY; width];
        for e in data.chunks(width) {
            for (k, &v) in e.iter().enumerate() {
                min[k] = min[k].min(v);
                max[k] = max[k].max(v);
            }
        }
        let bounds =
            if width <= 4 { format!(r#","min":{min:?},"max":{max:?}"#) } else { String::new() };
        self.accessor(&bytes, 5126, count, ty, &bounds)
    }

    /// An accessor of unsigned bytes (`JOINTS_0`), `ty` as in [`Builder::floats`].
    fn bytes(&mut self, ty: &str, data: &[u8], per: usize) -> usize {
        self.accessor(data, 5121, data.len() / per, ty, "")
    }

    /// An accessor of u16 indices.
    fn indices(&mut self, data: &[u16]) -> usize {
        let bytes: Vec<u8> = data.iter().flat_map(|i| i.to_le_bytes()).collect();
        self.accessor(&bytes, 5123, data.len(), "SCALAR", "")
    }

    fn accessor(
        &mut self,
        bytes: &[u8],
        component: u32,
        count: usize,
        ty: &str,
        extra: &str,
    ) -> usize {
        // views start on 4-byte boundaries, as glTF asks of float and VEC4 data
        while self.buffer.len() % 4 != 0 {
            self.buffer.push(0);
        }
        let offset = self.buffer.len();
        self.buffer.extend_from_slice(bytes);
        self.views
            .push(format!(r#"{{"buffer":0,"byteOffset":{offset},"byteLength":{}}}"#, bytes.len()));
        let view = self.views.len() - 1;
        self.accessors.push(format!(
            r#"{{"bufferView":{view},"componentType":{component},"count":{count},"type":"{ty}"{extra}}}"#
        ));
        self.accessors.len() - 1
    }

    /// The file: `body` is the JSON members other than the buffer, views and accessors.
    fn write(self, path: &Path, body: &str) -> std::io::Result<()> {
        let json = format!(
            r#"{{"asset":{{"version":"2.0","generator":"sahne-testkit"}},
{body},
"buffers":[{{"byteLength":{len},"uri":"data:application/octet-stream;base64,{data}"}}],
"bufferViews":[{views}],
"accessors":[{accessors}]}}"#,
            len = self.buffer.len(),
            data = base64(&self.buffer),
            views = self.views.join(","),
            accessors = self.accessors.join(",\n"),
        );
        std::fs::write(path, json)
    }
}

/// The triangle of the node animations: (0,0,0), (1,0,0), (0,1,0) in its node's space.
pub const TRIANGLE: [[f32; 3]; 3] = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];

/// Writes `path`: [`TRIANGLE`] on node 0 ("mover", at rest at the origin), facing +z, and five
/// animations of that node:
/// - `slide` (0): LINEAR translation from (1,0,0) at t = 0 to (3,0,0) at t = 2 (so at t = 0.5
///   the node is at (1.5,0,0); its rest pose is not its pose at t = 0);
/// - `spin` (1): LINEAR rotation about +z from none at t = 0 to 90 degrees at t = 1 (slerp: 45
///   degrees at t = 0.5);
/// - `hold` (2): STEP translation (0,0,0), (0,1,0), (0,2,0) at t = 0, 1, 2 (at t = 1.5: (0,1,0));
/// - `curve` (3): CUBICSPLINE translation with keys at t = 0 and 2, values (0,0,0) and (1,0,0),
///   the first key's out-tangent (1,2,0), the second's in-tangent (3,0,0), others zero;
/// - `squash` (4): LINEAR scale from (2,1,1) at t = 0 to (1,1,1) at t = 1 (a shape at t = 0
///   that the rest pose does not have, where the others only move it).
pub fn write_node_animations(path: &Path) -> std::io::Result<()> {
    let mut b = Builder::default();
    let pos = b.floats("VEC3", &TRIANGLE.concat());
    let nor = b.floats("VEC3", &[0.0, 0.0, 1.0].repeat(3));
    let idx = b.indices(&[0, 1, 2]);
    let t2 = b.floats("SCALAR", &[0.0, 2.0]);
    let slide = b.floats("VEC3", &[1.0, 0.0, 0.0, 3.0, 0.0, 0.0]);
    let t1 = b.floats("SCALAR", &[0.0, 1.0]);
    let h = std::f32::consts::FRAC_1_SQRT_2;
    let spin = b.floats("VEC4", &[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, h, h]);
    let t3 = b.floats("SCALAR", &[0.0, 1.0, 2.0]);
    let hold = b.floats("VEC3", &[0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 2.0, 0.0]);
    // per key: in-tangent, value, out-tangent
    let curve = b.floats(
        "VEC3",
        &[0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 0.0, 3.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    );
    let squash = b.floats("VEC3", &[2.0, 1.0, 1.0, 1.0, 1.0, 1.0]);
    let anim = |name: &str, path: &str, input: usize, output: usize, interp: &str| {
        format!(
            r#"{{"name":"{name}","channels":[{{"sampler":0,"target":{{"node":0,"path":"{path}"}}}}],"samplers":[{{"input":{input},"output":{output},"interpolation":"{interp}"}}]}}"#
        )
    };
    let animations = [
        anim("slide", "translation", t2, slide, "LINEAR"),
        anim("spin", "rotation", t1, spin, "LINEAR"),
        anim("hold", "translation", t3, hold, "STEP"),
        anim("curve", "translation", t2, curve, "CUBICSPLINE"),
        anim("squash", "scale", t1, squash, "LINEAR"),
    ];
    let body = format!(
        r#""scene":0,"scenes":[{{"nodes":[0]}}],"nodes":[{{"mesh":0,"name":"mover"}}],
"meshes":[{{"name":"triangle","primitives":[{{"attributes":{{"POSITION":{pos},"NORMAL":{nor}}},"indices":{idx}}}]}}],
"animations":[{}]"#,
        animations.join(",\n")
    );
    b.write(path, &body)
}

/// Writes `path`: [`TRIANGLE`] with one morph target that moves its third vertex by (0,0,2),
/// default weight 0, and the animation `grow`: LINEAR weight from 0 at t = 0 to 1 at t = 1 (so
/// at t = 0.25 the third vertex is at (0,1,0.5)).
pub fn write_morph_triangle(path: &Path) -> std::io::Result<()> {
    let mut b = Builder::default();
    let pos = b.floats("VEC3", &TRIANGLE.concat());
    let idx = b.indices(&[0, 1, 2]);
    let delta = b.floats("VEC3", &[0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.0]);
    let t = b.floats("SCALAR", &[0.0, 1.0]);
    let w = b.floats("SCALAR", &[0.0, 1.0]);
    let body = format!(
        r#""scene":0,"scenes":[{{"nodes":[0]}}],"nodes":[{{"mesh":0,"name":"blob"}}],
"meshes":[{{"name":"blob","weights":[0],"primitives":[{{"attributes":{{"POSITION":{pos}}},"indices":{idx},"targets":[{{"POSITION":{delta}}}]}}]}}],
"animations":[{{"name":"grow","channels":[{{"sampler":0,"target":{{"node":0,"path":"weights"}}}}],"samplers":[{{"input":{t},"output":{w}}}]}}]"#
    );
    b.write(path, &body)
}

/// The strip of the skin: x = 0 and 1 at heights y = 0, 1, 2 (vertex `2 * row + column`).
pub const STRIP: [[f32; 3]; 6] = [
    [0.0, 0.0, 0.0],
    [1.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [1.0, 1.0, 0.0],
    [0.0, 2.0, 0.0],
    [1.0, 2.0, 0.0],
];

/// Writes `path`: [`STRIP`] skinned to two joints, `hip` (node 0, at the origin) and its child
/// `knee` (node 1, at (0,1,0)); the bottom row follows the hip alone, the middle one both
/// halves, the top one the knee alone. The mesh's node (node 2) is at (5,0,0), which glTF
/// says a skinned mesh ignores. The animation `bend` turns the knee about +z from none at t = 0
/// to 90 degrees at t = 1: at t = 1 vertex 5 is at (-1,2,0) and vertex 3 at (0.5,1.5,0).
pub fn write_two_joint_skin(path: &Path) -> std::io::Result<()> {
    let mut b = Builder::default();
    let pos = b.floats("VEC3", &STRIP.concat());
    let idx = b.indices(&[0, 1, 3, 0, 3, 2, 2, 3, 5, 2, 5, 4]);
    let joints = b.bytes("VEC4", &[0, 1, 0, 0].repeat(6), 4);
    let weights = b.floats(
        "VEC4",
        &[
            [1.0, 0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0, 0.0],
            [0.5, 0.5, 0.0, 0.0],
            [0.5, 0.5, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
        ]
        .concat(),
    );
    // column-major: the hip's bind is the identity, the knee's a translation by (0,-1,0)
    let mut ibm = Vec::new();
    for ty in [0.0, -1.0] {
        ibm.extend_from_slice(&[1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0]);
        ibm.extend_from_slice(&[0.0, ty, 0.0, 1.0]);
    }
    let ibm = b.floats("MAT4", &ibm);
    let t = b.floats("SCALAR", &[0.0, 1.0]);
    let h = std::f32::consts::FRAC_1_SQRT_2;
    let r = b.floats("VEC4", &[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, h, h]);
    let body = format!(
        r#""scene":0,"scenes":[{{"nodes":[0,2]}}],
"nodes":[{{"name":"hip","children":[1]}},{{"name":"knee","translation":[0,1,0]}},{{"name":"strip","mesh":0,"skin":0,"translation":[5,0,0]}}],
"skins":[{{"joints":[0,1],"inverseBindMatrices":{ibm}}}],
"meshes":[{{"name":"strip","primitives":[{{"attributes":{{"POSITION":{pos},"JOINTS_0":{joints},"WEIGHTS_0":{weights}}},"indices":{idx}}}]}}],
"animations":[{{"name":"bend","channels":[{{"sampler":0,"target":{{"node":1,"path":"rotation"}}}}],"samplers":[{{"input":{t},"output":{r}}}]}}]"#
    );
    b.write(path, &body)
}
