//! What a glTF scene expands to, counted before anything is built: a node used by several
//! parents is copied once per path from a root, so a file of a few dozen nodes that each list
//! the next one twice (a DAG) would expand to billions of instances. Each node's subtree is
//! counted once (memoized), so the count costs time in proportion to the file's nodes and
//! edges, and the import is refused past [`Limits`](crate::Limits) before it allocates.

use gltf::mesh::Mode;

use super::data::Source;
use super::nodes::MAX_DEPTH;
use crate::limits::over;
use crate::IoError;

/// What a subtree (or a mesh) makes: node instances, triangles, and accessor elements read.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct Cost {
    /// Node instances.
    pub instances: u64,
    /// Triangles.
    pub triangles: u64,
    /// Accessor elements read (vertex attributes and indices).
    pub elements: u64,
    /// Of those, the elements of accessors without a buffer view (sparse only), which no bytes
    /// of the file back.
    pub unbacked: u64,
}

impl Cost {
    fn add(self, o: Cost) -> Cost {
        Cost {
            instances: self.instances.saturating_add(o.instances),
            triangles: self.triangles.saturating_add(o.triangles),
            elements: self.elements.saturating_add(o.elements),
            unbacked: self.unbacked.saturating_add(o.unbacked),
        }
    }
}

/// The cost of one instance of a mesh, from the counts its accessors claim (what the importer
/// will read for it).
fn mesh_cost(mesh: &gltf::Mesh) -> Cost {
    let mut c = Cost::default();
    for p in mesh.primitives() {
        let mode = p.mode();
        if matches!(mode, Mode::Points | Mode::Lines | Mode::LineLoop | Mode::LineStrip) {
            continue;
        }
        let Some(pos) = p.get(&gltf::Semantic::Positions) else { continue };
        let corners = p.indices().map_or(pos.count(), |a| a.count()) as u64;
        let triangles = match mode {
            Mode::TriangleStrip | Mode::TriangleFan => corners.saturating_sub(2),
            _ => corners / 3,
        };
        let read = [
            Some(pos),
            p.get(&gltf::Semantic::Normals),
            p.get(&gltf::Semantic::TexCoords(0)),
            p.get(&gltf::Semantic::TexCoords(1)),
            p.get(&gltf::Semantic::Colors(0)),
            p.indices(),
        ];
        let elements = read.iter().flatten().map(|a| a.count() as u64).sum::<u64>();
        let unbacked = read.iter().flatten().filter(|a| a.view().is_none());
        let unbacked = unbacked.map(|a| a.count() as u64).sum::<u64>();
        c = c.add(Cost { instances: 0, triangles, elements, unbacked });
    }
    c
}

/// Counts what the scene's `roots` expand to and refuses it past the source's limits; a cycle
/// in the hierarchy, or one deeper than [`MAX_DEPTH`], is refused too.
pub(crate) fn check(
    doc: &gltf::Document,
    roots: &[gltf::Node],
    src: &Source,
) -> Result<Cost, IoError> {
    let mut c = Counter {
        src,
        meshes: doc.meshes().map(|m| mesh_cost(&m)).collect(),
        nodes: vec![State::New; doc.nodes().len()],
    };
    let mut total = Cost::default();
    for n in roots {
        total = total.add(c.node(n, 0)?);
    }
    let l = src.limits;
    let checks = [
        (
            "the number of node instances",
            total.instances,
            l.max_gltf_instances,
            "max_gltf_instances",
        ),
        (
            "the number of accessor elements without a bufferView (sparse only) read",
            total.unbacked,
            l.max_unbacked_elements,
            "max_unbacked_elements",
        ),
        (
            "the number of accessor elements read",
            total.elements,
            l.max_accessor_elements,
            "max_accessor_elements",
        ),
        ("the number of triangles", total.triangles, l.max_triangles, "max_triangles"),
    ];
    for (what, found, limit, field) in checks {
        if found > limit {
            return Err(src
                .error(format!("the scene expands too far: {}", over(what, found, limit, field))));
        }
    }
    Ok(total)
}

#[derive(Clone, Copy, Debug)]
enum State {
    New,
    Open,
    Done(Cost),
}

struct Counter<'a, 'b> {
    src: &'a Source<'b>,
    meshes: Vec<Cost>,
    nodes: Vec<State>,
}

impl Counter<'_, '_> {
    fn node(&mut self, n: &gltf::Node, depth: usize) -> Result<Cost, IoError> {
        let i = n.index();
        match self.nodes.get(i).copied() {
            Some(State::Done(c)) => return Ok(c),
            Some(State::Open) => {
                return Err(self.src.error(format!(
                    "nodes[{i}] is its own ancestor: the node hierarchy has a cycle"
                )))
            }
            _ if depth > MAX_DEPTH => {
                return Err(self.src.error(format!(
                "nodes[{i}] is more than {MAX_DEPTH} levels deep: the node hierarchy is too deep"
            )))
            }
            _ => {}
        }
        if let Some(s) = self.nodes.get_mut(i) {
            *s = State::Open;
        }
        let own = n.mesh().and_then(|m| self.meshes.get(m.index()).copied()).unwrap_or_default();
        let mut c = Cost { instances: 1, ..Default::default() }.add(own);
        for child in n.children() {
            c = c.add(self.node(&child, depth + 1)?);
        }
        if let Some(s) = self.nodes.get_mut(i) {
            *s = State::Done(c);
        }
        Ok(c)
    }
}
