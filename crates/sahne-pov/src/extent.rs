//! `min_extent(O)` and `max_extent(O)`: the corners of an object's bounding box, found by
//! converting the object alone and building it (the same geometry the scene renders).

use sahne_io::MemoryResolver;

use crate::block::Item;
use crate::error::{Loc, PovError};
use crate::reader::Reader;
use crate::value::Value;

/// POV-Ray's bound of what has none (a plane): its "huge" extent.
const HUGE: f64 = 2e10;

impl Reader<'_> {
    /// `min_extent(object)` or `max_extent(object)`, in POV-Ray's space.
    pub(crate) fn extent(&mut self, name: &str, loc: &Loc) -> Result<Value, PovError> {
        let args = self.args()?;
        let Some((Value::Block(b), _)) = args.first() else {
            return Err(self.fail(loc, format!("{name} takes an object")));
        };
        let read = crate::Read {
            items: vec![Item::Block(b.clone())],
            warnings: Vec::new(),
            messages: Vec::new(),
            // fonts are looked up once the scene is read: a text object bounds as nothing here
            fonts: Default::default(),
        };
        let built =
            crate::scene::convert(&read).map_err(|e| self.fail(loc, format!("{name}: {e}")))?;
        let built = sahne_scene::build(built.desc, &MemoryResolver::new(), "extent")
            .map_err(|e| self.fail(loc, format!("{name}: the object cannot be bounded: {e}")))?;
        let bounds = built.scene.bounds();
        let (lo, hi) = (bounds.min.as_dvec3(), bounds.max.as_dvec3());
        let clamp = |v: f64| if v.is_finite() { v.clamp(-HUGE, HUGE) } else { v.signum() * HUGE };
        if !(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z) {
            // nothing bounded (a plane alone): POV-Ray's huge box
            let s = if name == "min_extent" { -HUGE } else { HUGE };
            return Ok(Value::Vector(vec![s; 3]));
        }
        // the converter mirrors POV-Ray's z into Sahne's space: mirror it back
        let v = if name == "min_extent" { [lo.x, lo.y, -hi.z] } else { [hi.x, hi.y, -lo.z] };
        Ok(Value::Vector(v.map(clamp).to_vec()))
    }
}

#[cfg(test)]
mod tests {
    use crate::{read_str, Options};

    #[test]
    fn the_extents_of_an_object_are_its_bounding_box_in_povray_space() {
        let text = "#declare O = union { sphere { <1, 2, 3>, 1 } box { <-2, 0, 0>, <0, 1, 5> } }\n\
                    #declare A = min_extent(O)\n#declare B = max_extent(O)\n\
                    box { A.x A.y A.z B.x B.y B.z }";
        let r = read_str(text, "e.pov", &Options::default()).unwrap();
        let crate::Item::Block(b) = &r.items[0] else { panic!() };
        let got: Vec<f64> = b
            .items
            .iter()
            .filter_map(|i| match i {
                crate::Item::Value(crate::Value::Float(f), _) => Some(*f),
                _ => None,
            })
            .collect();
        let want = [-2.0, 0.0, 0.0, 2.0, 3.0, 5.0];
        assert_eq!(got.len(), 6);
        for (g, w) in got.iter().zip(want) {
            assert!((g - w).abs() < 1e-4, "{got:?}");
        }
    }
}
