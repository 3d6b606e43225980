//! Settings a front end puts in place of a scene's own (the CLI's `--samples`, the server's
//! `?samples=`, the page's `{ samples }`): applied to the description *before* it is validated,
//! so that one check, the format's, judges them, and a bad value is reported under the name the
//! user typed.

use crate::desc::{EnvironmentDesc, EnvironmentType, IntegratorDesc, SceneDesc, ToneMapDesc};
use crate::error::{KeyPath, Seg};

/// Where overrides come from, which decides how a problem names them.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum OverrideSource {
    /// Command-line options: `--max-depth`.
    #[default]
    Cli,
    /// A URL's query string: `?max_depth=`.
    Query,
    /// A JavaScript object's keys: `overrides.max_depth`.
    Js,
    /// A batch job file's keys (`docs/batch.md`): `max_depth` in a `[[product]]` or
    /// `[defaults]`.
    Job,
}

impl OverrideSource {
    /// How this source spells the override of `render.<key>` (`key` as in the format).
    pub fn spell(self, key: &str) -> String {
        match self {
            OverrideSource::Cli => format!("--{}", key.replace('_', "-")),
            OverrideSource::Query => format!("?{key}="),
            OverrideSource::Js => format!("overrides.{key}"),
            OverrideSource::Job => format!("the job's `{key}`"),
        }
    }
}

/// Values to put in place of a scene's own; `None` keeps the file's. Each replaces the
/// `[render]` key of its name, except `environment`, which replaces the whole `[environment]`
/// by a built-in one (an environment *file* is read by the front end, from where the user names
/// it, not from the scene's folder).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Overrides {
    /// `render.width`, pixels.
    pub width: Option<u32>,
    /// `render.height`, pixels.
    pub height: Option<u32>,
    /// `render.samples`, per pixel.
    pub samples: Option<u32>,
    /// `render.max_depth` (the primary ray has depth 1).
    pub max_depth: Option<u32>,
    /// `render.seed`.
    pub seed: Option<u64>,
    /// `render.integrator`.
    pub integrator: Option<IntegratorDesc>,
    /// `render.exposure`, stops.
    pub exposure: Option<f64>,
    /// `render.tone_map`.
    pub tone_map: Option<ToneMapDesc>,
    /// A built-in `[environment]` in place of the scene's (its `visible` kept).
    pub environment: Option<EnvironmentType>,
}

impl Overrides {
    /// Puts the overrides that are set into `d`.
    pub fn apply(&self, d: &mut SceneDesc) {
        let r = &mut d.render;
        r.width = self.width.unwrap_or(r.width);
        r.height = self.height.unwrap_or(r.height);
        r.samples = self.samples.unwrap_or(r.samples);
        r.max_depth = self.max_depth.unwrap_or(r.max_depth);
        r.seed = self.seed.unwrap_or(r.seed);
        r.integrator = self.integrator.unwrap_or(r.integrator);
        r.exposure = self.exposure.unwrap_or(r.exposure);
        r.tone_map = self.tone_map.unwrap_or(r.tone_map);
        if let Some(kind) = self.environment {
            let visible = d.environment.as_ref().is_none_or(|e| e.visible);
            d.environment =
                Some(EnvironmentDesc { kind: Some(kind), visible, ..EnvironmentDesc::default() });
        }
    }

    /// The `[render]` keys these overrides replace.
    pub fn render_keys(&self) -> Vec<&'static str> {
        let set = [
            ("width", self.width.is_some()),
            ("height", self.height.is_some()),
            ("samples", self.samples.is_some()),
            ("max_depth", self.max_depth.is_some()),
            ("seed", self.seed.is_some()),
            ("integrator", self.integrator.is_some()),
            ("exposure", self.exposure.is_some()),
            ("tone_map", self.tone_map.is_some()),
        ];
        set.into_iter().filter(|(_, on)| *on).map(|(k, _)| k).collect()
    }

    /// The override a problem at `path` is about, spelt as `source` spells it; `None` for a
    /// problem of the file's own keys.
    pub(crate) fn spelling(&self, path: &KeyPath, source: OverrideSource) -> Option<String> {
        match path.0.as_slice() {
            [Seg::Key(r), Seg::Key(k), ..] if r == "render" => {
                self.render_keys().into_iter().find(|o| o == k).map(|o| source.spell(o))
            }
            [Seg::Key(e), ..] if e == "environment" && self.environment.is_some() => {
                Some(source.spell("environment"))
            }
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_source_spells_a_key_its_own_way() {
        assert_eq!(OverrideSource::Cli.spell("max_depth"), "--max-depth");
        assert_eq!(OverrideSource::Query.spell("samples"), "?samples=");
        assert_eq!(OverrideSource::Js.spell("seed"), "overrides.seed");
    }

    #[test]
    fn overrides_replace_only_the_keys_they_set() {
        let mut d: SceneDesc =
            toml::from_str("version = 1\n[render]\nwidth = 10\nseed = 3\n").expect("a valid scene");
        let o = Overrides {
            samples: Some(7),
            tone_map: Some(ToneMapDesc::Aces),
            environment: Some(EnvironmentType::Studio),
            ..Overrides::default()
        };
        o.apply(&mut d);
        assert_eq!((d.render.width, d.render.seed, d.render.samples), (10, 3, 7));
        assert_eq!(d.render.tone_map, ToneMapDesc::Aces);
        assert_eq!(d.environment.map(|e| e.kind), Some(Some(EnvironmentType::Studio)));
        assert_eq!(o.render_keys(), ["samples", "tone_map"]);
    }

    #[test]
    fn a_problem_is_the_overrides_only_when_it_set_that_key() {
        let o = Overrides { samples: Some(0), ..Overrides::default() };
        let at = |k: &str| KeyPath::root().key("render").key(k);
        assert_eq!(o.spelling(&at("samples"), OverrideSource::Query).as_deref(), Some("?samples="));
        assert_eq!(o.spelling(&at("width"), OverrideSource::Query), None);
        assert_eq!(o.spelling(&KeyPath::root().key("environment"), OverrideSource::Cli), None);
    }
}
