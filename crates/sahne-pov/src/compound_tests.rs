use crate::{read_str, Item, Options, Value};

/// The floats of the top-level `box { .. }` blocks' items, in order.
fn out(text: &str) -> Result<Vec<f64>, String> {
    let r = read_str(text, "c.pov", &Options::default()).map_err(|e| e.to_string())?;
    let mut v = Vec::new();
    for i in &r.items {
        if let Item::Block(b) = i {
            for j in &b.items {
                if let Item::Value(Value::Float(f), _) = j {
                    v.push(*f);
                }
            }
        }
    }
    Ok(v)
}

fn err(text: &str) -> String {
    read_str(text, "c.pov", &Options::default()).unwrap_err().to_string()
}

#[test]
fn arrays_are_declared_initialised_assigned_and_indexed() {
    let text = "#declare A = array[3] { 1, 2, 3 }\n#declare A[1] = 20;\n\
                #declare B = array[2][2] { {1, 2}, {3, 4} }\n\
                box { A[0] A[1] A[2] B[1][0] dimensions(B) dimension_size(A, 1) }";
    assert_eq!(out(text).unwrap(), [1.0, 20.0, 3.0, 3.0, 2.0, 3.0]);
}

#[test]
fn an_array_element_never_assigned_is_an_error_and_ifdef_tells() {
    let text = "#declare A = array[2]\n#declare A[0] = 5;\n\
                #ifdef (A[0]) box { 1 } #end #ifdef (A[1]) box { 2 } #end";
    assert_eq!(out(text).unwrap(), [1.0]);
    assert_eq!(
        err("#declare A = array[2]\nbox { A[1] }"),
        "c.pov:2:8: this array element was never assigned"
    );
    assert_eq!(
        err("#declare A = array[2]\nbox { A[2] }"),
        "c.pov:2:8: index 2 is outside this array's 0 to 1"
    );
}

#[test]
fn an_array_of_objects_gives_its_blocks() {
    let text = "#declare O = array[2] { sphere { 0, 1 }, box { 0, 1 } }\nobject { O[1] }";
    let r = read_str(text, "c.pov", &Options::default()).unwrap();
    let Item::Block(b) = &r.items[0] else { panic!() };
    assert!(matches!(&b.items[0], Item::Block(inner) if inner.kind == "box"));
}

#[test]
fn functions_take_their_parameters_and_default_to_x_y_z() {
    let text =
        "#declare F = function(a, b) { a * b + 1 }\n#declare G = function { x + 2 * y + 3 * z }\n\
                box { F(2, 3) G(1, 1, 1) F(G(0, 0, 1), 2) + 1 }";
    assert_eq!(out(text).unwrap(), [7.0, 6.0, 8.0]);
}

#[test]
fn a_function_body_does_not_run_on_into_the_caller() {
    // the body ends at its closing brace: `* 10` is the caller's
    let text = "#declare F = function(a) { a + 1 }\nbox { F(1) * 10 }";
    assert_eq!(out(text).unwrap(), [20.0]);
}

#[test]
fn internal_functions_declare_but_do_not_evaluate() {
    let text = "#declare F = function { internal(76) }\nbox { 1 }";
    assert_eq!(out(text).unwrap(), [1.0]);
    let e = err("#declare F = function { internal(76) }\nbox { F(1, 2, 3) }");
    assert!(e.contains("POV-Ray's built-in functions are not evaluated"), "{e}");
}

#[test]
fn rand_streams_are_deterministic_in_zero_one_and_differ_by_seed() {
    let text = "#declare S = seed(7); #declare T = seed(8);\nbox { rand(S) rand(S) rand(T) }";
    let a = out(text).unwrap();
    assert_eq!(a, out(text).unwrap());
    assert!(a.iter().all(|v| (0.0..1.0).contains(v)));
    assert_ne!(a[0], a[1]);
    assert_ne!(a[0], a[2]);
}

#[test]
fn map_entries_are_blocks_of_their_items() {
    let r = read_str(
        "pigment { color_map { [0 rgb 1] [0.5, 1 rgb 0] } }",
        "c.pov",
        &Options::default(),
    )
    .unwrap();
    let Item::Block(p) = &r.items[0] else { panic!() };
    let Item::Block(m) = &p.items[0] else { panic!() };
    assert_eq!(m.items.len(), 2);
    assert!(matches!(&m.items[1], Item::Block(e) if e.kind == "[" && e.items.len() == 3));
    assert_eq!(err("pigment { color_map { [0 rgb 1 } }"), "c.pov:1:32: unexpected `}`");
}

#[test]
fn macros_take_optional_parameters_and_trailing_commas() {
    let text = "#macro M(A, optional B,) #ifdef (B) box { A + B } #else box { A } #end #end\n\
                M(1, 2) M(3) M(4, )";
    assert_eq!(out(text).unwrap(), [3.0, 3.0, 4.0]);
    assert!(err("#macro M(A, optional B) #end\nM()").contains("takes 1 to 2 arguments"));
    // a comma between arguments may be left out where the first ends (an object, then -2)
    let text = "#macro Second(O, V) box { V } #end\n#declare S = sphere { 0, 1 }\nSecond(S -2)";
    assert_eq!(out(text).unwrap(), [-2.0]);
}

#[test]
fn vectors_without_commas_and_strings_over_lines_read_as_povray_reads_them() {
    assert_eq!(out("box { vlength(< -3 0 4 >) strlen(\"a\nb\") }").unwrap(), [5.0, 3.0]);
}

#[test]
fn vaxis_rotate_about_an_axis_equals_vrotate_about_it() {
    let a = out("#declare P = vrotate(<1, 2, 3>, <30, 0, 0>);\n#declare Q = vaxis_rotate(<1, 2, 3>, x, 30);\n\
                 box { P.x P.y P.z Q.x Q.y Q.z }").unwrap();
    for i in 0..3 {
        assert!((a[i] - a[i + 3]).abs() < 1e-12, "{a:?}");
    }
    let b = out("#declare P = vrotate(<1, 2, 3>, <0, 0, 90>);\nbox { P.x P.y }").unwrap();
    // POV-Ray's rotate <0, 0, 90> takes x to y
    assert!((b[0] + 2.0).abs() < 1e-12 && (b[1] - 1.0).abs() < 1e-12, "{b:?}");
}

#[test]
fn image_width_and_height_are_the_options_size() {
    let opts = Options { image_size: Some((160, 120)), ..Options::default() };
    let r = read_str("box { image_width / image_height }", "c.pov", &opts).unwrap();
    let Item::Block(b) = &r.items[0] else { panic!() };
    assert!(matches!(b.items[0], Item::Value(Value::Float(f), _) if (f - 4.0 / 3.0).abs() < 1e-12));
}

#[test]
fn in_a_block_a_number_or_vector_then_a_vector_are_two_values() {
    // bezier.pov's `v_steps 8 <0, 0, 2>` and sor1.pov's `<0, 0> <1, 0>`
    let r = read_str(
        "bicubic_patch { v_steps 8 <0, 0, 2> }\nsor { 2, <0, 0> <1, 0> }",
        "c.pov",
        &Options::default(),
    )
    .unwrap();
    let lens: Vec<usize> = r
        .items
        .iter()
        .map(|i| match i {
            Item::Block(b) => b.items.len(),
            _ => 0,
        })
        .collect();
    assert_eq!(lens, [3, 3]);
    assert_eq!(out("#declare B = 1 < 2;\nbox { B (2 < 1) }").unwrap(), [1.0, 0.0]);
    let r = read_str(
        "#declare S = sor { 2, <0, 0> <1, 0> }\nobject { S }",
        "c.pov",
        &Options::default(),
    );
    assert!(r.is_ok(), "{r:?}");
}

#[test]
fn a_macro_declaring_its_parameter_sets_the_callers_identifier() {
    // macro2.pov's Turn_Me: POV-Ray passes a bare identifier by reference
    let text = "#macro Twice(V) #declare V = V * 2; #end\n#declare A = 3;\nTwice(A) Twice(A)\n\
                #declare B = 5;\nTwice(B + 0)\nbox { A B }";
    assert_eq!(out(text).unwrap(), [12.0, 5.0]);
}

#[test]
fn an_array_passed_down_through_macros_is_the_callers_array() {
    // arrays.inc's sort: `Sort_Swap_Data(Array, ..)` assigns elements of a parameter that is
    // a parameter of the macro calling it, and so on up to the scene's array
    let text = "#macro Swap(Arr, I, J) #local T = Arr[I]; #declare Arr[I] = Arr[J]; \
                #declare Arr[J] = T; #end\n\
                #macro Outer(Arr) Swap(Arr, 0, 2.5) #end\n\
                #declare A = array[3] { 1, 2, 3 }\nOuter(A)\n\
                #declare B = array[3] { 1, 2, 3 }\n#declare C = B;\nSwap(C, 0, 1)\n\
                box { A[0] A[1] A[2] B[0] C[0] C[1] }";
    // A swapped through two macros (2.5 truncated to 2); B is not C's caller-side name
    assert_eq!(out(text).unwrap(), [3.0, 2.0, 1.0, 1.0, 2.0, 1.0]);
}

#[test]
fn a_local_declared_from_a_macro_in_a_macro_is_the_callers_local() {
    // the value (`Q;`) is read before the macro's `#end`: the local is not the inner macro's
    let text = "#macro F() #local Q = 2; Q; #end\n#macro G() #local A = F() box { A } #end\nG()";
    assert_eq!(out(text).unwrap(), [2.0]);
}

#[test]
fn default_textures_reach_the_objects_after_them() {
    let load = |text: &str| {
        let (path, opts) = (std::path::Path::new("c.pov"), Options::default());
        crate::load(text, path, &opts, &crate::MemoryLoader::default()).unwrap()
    };
    let c = load("sphere { 0, 1 }\n#default { finish { ambient 0.5 } }\nsphere { 0, 1 }");
    let ambient: Vec<f64> = c
        .desc
        .objects
        .iter()
        .map(|o| match o.common().material() {
            Some(sahne_scene::values::MaterialRef::Inline(m)) => m.ambient,
            _ => -1.0,
        })
        .collect();
    assert_eq!(ambient, [0.1, 0.5]);
    // a `#default` followed by a declared object is not an item of that object (quilt2.pov)
    let c = load("#default { finish { ambient 0.5 } }\n#declare T = sphere { 0, 1 }\nobject { T }");
    let Some(sahne_scene::values::MaterialRef::Inline(m)) = c.desc.objects[0].common().material()
    else {
        panic!("{:?}", c.desc.objects)
    };
    assert_eq!(m.ambient, 0.5);
}

#[test]
fn nesting_without_bound_is_an_error_not_a_stack_overflow() {
    // a union holding itself, declared again and again
    let e = err("#declare A = sphere { 0, 1 }\n#for (I, 1, 100000) #declare A = union { object { A } } #end\nobject { A }");
    assert!(e.contains("nested deeper than"), "{e}");
    // an array holding itself
    let e = err("#declare A = array[1]\n#for (I, 1, 100000) #declare B = array[1] #declare B[0] = A; #declare A = B; #end");
    assert!(e.contains("nested deeper than"), "{e}");
    // parentheses, calls and signs
    let deep = |open: &str, close: &str| {
        format!("box {{ {}1{} }}", open.repeat(100_000), close.repeat(100_000))
    };
    for text in [deep("(", ")"), deep("abs(", ")"), deep("-", ""), deep("sphere { ", " }")] {
        let e = err(&text);
        assert!(e.contains("nested deeper than"), "{e}");
    }
    // the fuzzer's: a loop's `#end` inside a block opens a block per turn
    let e = err(
        "#declare I = 0;\n#while (I < 100000)\n sphere { 0, 1 pigment { #declare I = I + 1; #end",
    );
    assert!(e.contains("nested deeper than"), "{e}");
}
