//! Deserializing the entries tagged by `type` (objects, lights) without buffering them.
//!
//! serde's derived internally tagged enums read every entry into a generic buffer first, which
//! costs time and memory in scenes of a million objects. Here the `type` key, when it comes
//! first (as it does in files written by people and by tools alike), picks the variant and the
//! rest of the table is read straight into it; otherwise the entry is buffered (as a TOML value,
//! which, unlike a JSON value, keeps NaN and infinities for validation to report).

/// Implements `Deserialize` for a `type`-tagged enum whose variants are newtypes of structs.
macro_rules! tagged_enum {
    ($enum:ident, $kind:ident, $what:literal, { $($variant:ident => $name:ident($ty:ty)),* $(,)? }) => {
        /// The valid `type` names.
        #[derive(Clone, Copy, Debug, serde::Deserialize)]
        #[serde(rename_all = "lowercase")]
        #[allow(non_camel_case_types, missing_docs)]
        pub enum $kind { $($name),* }

        impl $enum {
            fn from_map<'de, M: serde::de::MapAccess<'de>>(kind: $kind, map: M) -> Result<Self, M::Error> {
                use serde::Deserialize;
                let d = serde::de::value::MapAccessDeserializer::new(map);
                Ok(match kind { $($kind::$name => $enum::$variant(<$ty>::deserialize(d)?)),* })
            }

            fn from_value(kind: $kind, v: toml::Value) -> Result<Self, toml::de::Error> {
                use serde::Deserialize;
                Ok(match kind { $($kind::$name => $enum::$variant(<$ty>::deserialize(v)?)),* })
            }
        }

        impl<'de> serde::Deserialize<'de> for $enum {
            fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                struct V;
                impl<'de> serde::de::Visitor<'de> for V {
                    type Value = $enum;
                    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                        write!(f, "a table with a `type` key ({})", $what)
                    }
                    fn visit_map<M: serde::de::MapAccess<'de>>(self, mut map: M) -> Result<$enum, M::Error> {
                        use serde::de::Error;
                        let Some(first) = map.next_key::<std::borrow::Cow<'de, str>>()? else {
                            return Err(M::Error::missing_field("type"));
                        };
                        if first == "type" {
                            let kind: $kind = map.next_value()?;
                            return $enum::from_map(kind, map);
                        }
                        // `type` comes later: buffer the entry
                        let mut rest = toml::Table::new();
                        rest.insert(first.into_owned(), map.next_value()?);
                        while let Some(k) = map.next_key::<String>()? {
                            let v: toml::Value = map.next_value()?;
                            rest.insert(k, v);
                        }
                        let tag = rest.remove("type").ok_or_else(|| M::Error::missing_field("type"))?;
                        let kind = $kind::deserialize(tag).map_err(M::Error::custom)?;
                        $enum::from_value(kind, toml::Value::Table(rest)).map_err(|e| M::Error::custom(e.message()))
                    }
                }
                d.deserialize_map(V)
            }
        }
    };
}

pub(crate) use tagged_enum;
