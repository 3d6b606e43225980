//! `--limit KEY=VALUE`: the readers' bounds (`sahne_io::Limits`, docs/limits.md) changed from
//! their defaults, for `sahne render`, `check`, `raytree` and `serve` alike.

use clap::Args;
use sahne_io::Limits;

/// The option shared by the commands that read scenes.
#[derive(Args, Debug, Clone, Default)]
pub struct LimitArgs {
    /// Change one of the readers' limits (repeatable): `max_image_pixels`,
    /// `max_gltf_instances`, `max_triangles`, `max_accessor_elements`,
    /// `max_unbacked_elements`, `max_file_bytes` or `max_problems`, to a whole number
    /// (`_` may group digits). See docs/limits.md.
    #[arg(long = "limit", value_name = "KEY=VALUE", value_parser = parse_limit)]
    pub limits: Vec<(String, u64)>,
}

impl LimitArgs {
    /// The defaults with each `--limit` put in, the last one of a key winning.
    pub fn limits(&self) -> Limits {
        let mut l = Limits::DEFAULT;
        for (key, value) in &self.limits {
            // the keys were checked by `parse_limit`
            let _ = set(&mut l, key, *value);
        }
        l
    }
}

/// The keys `--limit` takes, in the order of `sahne_io::Limits`.
const KEYS: [&str; 7] = [
    "max_image_pixels",
    "max_gltf_instances",
    "max_triangles",
    "max_accessor_elements",
    "max_unbacked_elements",
    "max_file_bytes",
    "max_problems",
];

/// Sets the field `key` of `l`; `Err` for a key that is not one.
fn set(l: &mut Limits, key: &str, v: u64) -> Result<(), String> {
    match key {
        "max_image_pixels" => l.max_image_pixels = v,
        "max_gltf_instances" => l.max_gltf_instances = v,
        "max_triangles" => l.max_triangles = v,
        "max_accessor_elements" => l.max_accessor_elements = v,
        "max_unbacked_elements" => l.max_unbacked_elements = v,
        "max_file_bytes" => l.max_file_bytes = v,
        "max_problems" => l.max_problems = usize::try_from(v).unwrap_or(usize::MAX),
        _ => return Err(format!("unknown limit `{key}`; the limits are {}", KEYS.join(", "))),
    }
    Ok(())
}

/// `KEY=VALUE`, checked.
fn parse_limit(s: &str) -> Result<(String, u64), String> {
    let (key, value) = s.split_once('=').ok_or("expected KEY=VALUE, such as max_triangles=1000")?;
    let key = key.trim().replace('-', "_");
    let mut probe = Limits::DEFAULT;
    set(&mut probe, &key, 0)?;
    let digits = value.trim().replace('_', "");
    let v = digits
        .parse::<u64>()
        .map_err(|_| format!("`{key}` must be a whole number, found `{}`", value.trim()))?;
    Ok((key, v))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn limits_are_the_defaults_with_each_option_put_in() {
        let a = LimitArgs {
            limits: vec![
                parse_limit("max_triangles=1_000").unwrap(),
                parse_limit("max-problems=5").unwrap(),
                parse_limit("max_triangles=7").unwrap(),
            ],
        };
        let l = a.limits();
        assert_eq!((l.max_triangles, l.max_problems), (7, 5));
        assert_eq!(l.max_image_pixels, Limits::DEFAULT.max_image_pixels);
    }

    #[test]
    fn bad_keys_and_values_are_named() {
        assert!(parse_limit("max_tris=4").unwrap_err().contains("unknown limit `max_tris`"));
        assert!(parse_limit("max_triangles=lots").unwrap_err().contains("whole number"));
        assert!(parse_limit("max_triangles").is_err());
    }
}
