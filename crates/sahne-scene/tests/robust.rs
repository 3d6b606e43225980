//! Fuzzing the parser with proptest: mutated example scenes and random documents never panic,
//! and every error names a place (a key path, or a line for syntax errors).

use proptest::prelude::*;
use sahne_io::MemoryResolver;
use sahne_scene::{load, Format};

const SCENES: [&str; 4] = [
    include_str!("../../../scenes/paper.toml"),
    include_str!("../../../scenes/area.toml"),
    include_str!("../../../scenes/textures.toml"),
    include_str!("../../../scenes/mesh.toml"),
];

fn check(text: &str, format: Format) {
    match load(text, format, "fuzz", &MemoryResolver::new()) {
        Ok(b) => assert!(b.settings.width > 0),
        Err(e) => {
            assert!(!e.problems.is_empty());
            for p in &e.problems {
                assert!(!p.message.is_empty());
                assert!(
                    !p.path.is_empty() || p.line.is_some() || p.message.contains("table"),
                    "{p:?}"
                );
            }
        }
    }
}

#[derive(Debug, Clone)]
enum Edit {
    Delete(usize, usize),
    Insert(usize, String),
    Replace(usize, char),
}

fn edits() -> impl Strategy<Value = Vec<Edit>> {
    let tokens = prop_oneof![
        Just("-1".to_string()),
        Just("nan".to_string()),
        Just("\"x\"".to_string()),
        Just("[".to_string()),
        Just("]".to_string()),
        Just("{".to_string()),
        Just("\n[[objects]]\n".to_string()),
        Just("type = \"disc\"\n".to_string()),
        Just("1e40".to_string()),
        Just("0".to_string()),
        "[a-z_]{1,8} = [0-9.]{1,4}\n",
    ];
    prop::collection::vec(
        prop_oneof![
            (any::<usize>(), 1usize..40).prop_map(|(a, n)| Edit::Delete(a, n)),
            (any::<usize>(), tokens).prop_map(|(a, t)| Edit::Insert(a, t)),
            (any::<usize>(), any::<char>()).prop_map(|(a, c)| Edit::Replace(a, c)),
        ],
        1..6,
    )
}

fn apply(text: &str, edits: &[Edit]) -> String {
    let mut chars: Vec<char> = text.chars().collect();
    for e in edits {
        let n = chars.len().max(1);
        match e {
            Edit::Delete(a, len) => {
                let a = a % n;
                let b = (a + len).min(chars.len());
                chars.drain(a.min(b)..b);
            }
            Edit::Insert(a, t) => {
                let a = a % (chars.len() + 1);
                chars.splice(a..a, t.chars());
            }
            Edit::Replace(a, c) => {
                if !chars.is_empty() {
                    let a = a % chars.len();
                    chars[a] = *c;
                }
            }
        }
    }
    chars.into_iter().collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn mutated_toml_scenes_never_panic(which in 0usize..4, e in edits()) {
        check(&apply(SCENES[which], &e), Format::Toml);
    }

    #[test]
    fn mutated_json_scenes_never_panic(which in 0usize..4, e in edits()) {
        let desc = sahne_scene::parse(SCENES[which], Format::Toml, "x").unwrap();
        let json = serde_json::to_string_pretty(&desc).unwrap();
        check(&apply(&json, &e), Format::Json);
    }

    #[test]
    fn arbitrary_text_never_panics(s in "\\PC{0,200}") {
        check(&s, Format::Toml);
        check(&s, Format::Json);
    }
}

#[test]
fn an_unknown_word_is_a_bad_value_of_its_key_and_an_unknown_type_a_bad_type_of_its_table() {
    let text = "version = 1\n[render]\nintegrator = \"pth\"\n[[objects]]\ntype = \"sphre\"\n";
    let err =
        sahne_scene::parse(text, sahne_scene::Format::Toml, "t.toml").unwrap_err().to_string();
    assert!(
        err.contains("render.integrator: unknown value `pth`; valid values: whitted, path (did you mean `path`?)"),
        "{err}"
    );
    assert!(err.contains("objects[0].type: unknown type `sphre`"), "{err}");
}

#[test]
fn a_document_only_the_typed_reader_refuses_is_still_a_located_error() {
    // two lights run together (the end of one and the start of the next cut out): the document
    // is a table, but one light holds keys no light has; once this gave an error without a
    // problem
    let desc = sahne_scene::parse(SCENES[0], Format::Toml, "x").unwrap();
    let json = serde_json::to_string_pretty(&desc).unwrap();
    let cut = "\n      \"falloff\": \"none\"\n    },\n    {";
    assert!(json.contains(cut));
    let text = json.replacen(cut, "", 1);
    let e = load(&text, Format::Json, "fuzz", &MemoryResolver::new()).unwrap_err();
    assert!(!e.problems.is_empty(), "{e:?}");
    assert!(e.problems[0].line.is_some(), "{e:?}");
    check(&text, Format::Json);
}
