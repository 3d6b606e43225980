use std::path::{Path, PathBuf};

use crate::{read, read_str, Item, MemoryLoader, Options, Value};

/// The floats of the top-level `box { .. }` blocks' items, in order: what a scene "printed".
fn out(text: &str) -> Result<Vec<f64>, String> {
    let r = read_str(text, "d.pov", &Options::default()).map_err(|e| e.to_string())?;
    Ok(floats(&r.items))
}

fn floats(items: &[Item]) -> Vec<f64> {
    let mut v = Vec::new();
    for i in items {
        if let Item::Block(b) = i {
            for j in &b.items {
                if let Item::Value(Value::Float(f), _) = j {
                    v.push(*f);
                }
            }
        }
    }
    v
}

fn err(text: &str) -> String {
    read_str(text, "d.pov", &Options::default()).unwrap_err().to_string()
}

#[test]
fn declare_local_and_undef_bind_and_unbind() {
    assert_eq!(out("#declare A = 2; #local B = A * 3; box { A B }").unwrap(), [2.0, 6.0]);
    assert_eq!(
        err("#declare A = 1; #undef A #declare B = A;"),
        "d.pov:1:39: undeclared identifier `A`"
    );
}

#[test]
fn if_elseif_else_take_the_first_true_branch() {
    let s = |n: i32| {
        format!("#declare N = {n};\n#if (N = 1) box {{ 10 }} #elseif (N = 2) box {{ 20 }} #else box {{ 30 }} #end")
    };
    assert_eq!(out(&s(1)).unwrap(), [10.0]);
    assert_eq!(out(&s(2)).unwrap(), [20.0]);
    assert_eq!(out(&s(3)).unwrap(), [30.0]);
    assert_eq!(
        out("#if (0) #if (1) box { 1 } #end box { 2 } #else box { 3 } #end").unwrap(),
        [3.0]
    );
}

#[test]
fn ifdef_and_ifndef_test_whether_a_name_is_declared() {
    assert_eq!(
        out("#declare A = 1; #ifdef (A) box { 1 } #end #ifndef (B) box { 2 } #end #ifdef (B) box { 3 } #end")
            .unwrap(),
        [1.0, 2.0]
    );
}

#[test]
fn while_and_for_loops_repeat_their_bodies() {
    assert_eq!(
        out("#declare I = 0; #while (I < 3) box { I } #declare I = I + 1; #end").unwrap(),
        [0.0, 1.0, 2.0]
    );
    assert_eq!(out("#for (I, 1, 3) box { I } #end").unwrap(), [1.0, 2.0, 3.0]);
    assert_eq!(out("#for (I, 6, 0, -3) box { I } #end").unwrap(), [6.0, 3.0, 0.0]);
    assert_eq!(out("#for (I, 1, 0) box { I } #end box { 9 }").unwrap(), [9.0]);
    assert_eq!(
        out("#for (I, 1, 2) #for (J, 1, 2) box { I * 10 + J } #end #end").unwrap(),
        [11.0, 12.0, 21.0, 22.0]
    );
}

#[test]
fn switch_falls_through_cases_until_break() {
    let s = |n: i32| {
        format!(
            "#switch ({n}) #case (1) box {{ 1 }} #case (2) box {{ 2 }} #break \
             #range (3, 5) box {{ 35 }} #break #else box {{ 0 }} #end"
        )
    };
    assert_eq!(out(&s(1)).unwrap(), [1.0, 2.0]);
    assert_eq!(out(&s(2)).unwrap(), [2.0]);
    assert_eq!(out(&s(4)).unwrap(), [35.0]);
    assert_eq!(out(&s(9)).unwrap(), [0.0]);
    assert_eq!(
        out("#switch (1) #case (1) #if (1) #break #end box { 5 } #end box { 6 }").unwrap(),
        [6.0]
    );
}

#[test]
fn macros_take_arguments_and_keep_locals_in_their_scope() {
    let text = "#macro Twice(A) #local T = A * 2; T #end\n\
                #declare T = 100;\n\
                box { Twice(3) T Twice(Twice(1)) }";
    assert_eq!(out(text).unwrap(), [6.0, 100.0, 4.0]);
    let rec = "#macro F(N) #if (N > 0) N F(N - 1) #end #end box { F(3) }";
    assert_eq!(out(rec).unwrap(), [3.0, 2.0, 1.0]);
    let obj = "#macro Ball(R) sphere { 0, R } #end #declare B = Ball(2); B";
    let r = read_str(obj, "d.pov", &Options::default()).unwrap();
    let Item::Block(b) = &r.items[0] else { panic!("{r:?}") };
    assert_eq!(b.kind, "sphere");
}

#[test]
fn blocks_can_be_declared_and_used() {
    let r = read_str(
        "#declare S = sphere { <0, 1, 2>, 3 pigment { color rgb 1 } }\nobject { S translate x }",
        "d.pov",
        &Options::default(),
    )
    .unwrap();
    let Item::Block(o) = &r.items[0] else { panic!() };
    assert_eq!(o.kind, "object");
    let Item::Block(s) = &o.items[0] else { panic!() };
    assert_eq!(s.kind, "sphere");
    assert_eq!(s.items.len(), 3);
    assert!(matches!(&o.items[1], Item::Word(w, _) if w == "translate"));
}

#[test]
fn debug_warning_and_error_report_their_text() {
    let r =
        read_str("#debug \"hello\\n\" #warning concat(\"w\", \"1\")", "d.pov", &Options::default())
            .unwrap();
    assert_eq!(r.messages, ["hello\n"]);
    assert_eq!(r.warnings[0].to_string(), "d.pov:1:18: warning: w1");
    assert_eq!(err("#version 3.7;\n  #error \"stop here\""), "d.pov:2:3: stop here");
}

#[test]
fn errors_in_macros_carry_the_call_chain() {
    let text = "#macro Inner(A) 1 / A #end\n#macro Outer() box { Inner(0) } #end\n\nOuter()";
    assert_eq!(
        err(text),
        "d.pov:1:19: division by zero\n  in macro Inner called at d.pov:2:22\n  in macro Outer called at d.pov:4:1"
    );
}

#[test]
fn includes_are_found_beside_the_scene_then_in_include_folders() {
    let mut files = MemoryLoader::default();
    files.0.insert(PathBuf::from("scenes/a.inc"), "#declare A = 1;".into());
    files.0.insert(PathBuf::from("lib/b.inc"), "#declare B = 2;\n#include \"c.inc\"".into());
    files.0.insert(PathBuf::from("lib/c.inc"), "#local L = 5; #declare C = L + 1;".into());
    files.0.insert(PathBuf::from("lib/bad.inc"), "\n  box { 1 / 0 }".into());
    let opts = Options { include_dirs: vec![PathBuf::from("lib")], ..Options::default() };
    let scene = Path::new("scenes/s.pov");
    let r =
        read("#include \"a.inc\" #include \"b.inc\" box { A B C }", scene, &opts, &files).unwrap();
    assert_eq!(floats(&r.items), [1.0, 2.0, 6.0]);
    let e = read("#include \"c.inc\" #declare M = L;", scene, &opts, &files).unwrap_err();
    assert_eq!(e.message, "undeclared identifier `L`");
    let e = read("\n#include \"bad.inc\"", scene, &opts, &files).unwrap_err();
    assert_eq!(
        e.to_string(),
        "lib/bad.inc:2:11: division by zero\n  in file lib/bad.inc included at scenes/s.pov:2:1"
    );
    let e = read("#include \"none.inc\"", scene, &opts, &files).unwrap_err();
    assert_eq!(e.to_string(), "scenes/s.pov:1:1: include file \"none.inc\" not found");
}

#[test]
fn runaway_recursion_loops_and_includes_are_errors_not_hangs() {
    assert!(err("#macro F() F() #end F()").contains("macros nested deeper than 200"));
    let few = Options { max_loop_steps: 1000, ..Options::default() };
    let e = read_str("#while (1) #end", "d.pov", &few).unwrap_err();
    assert_eq!(
        e.to_string(),
        "d.pov:1:12: loops, macro calls and includes ran more than 1000 steps"
    );
    let mut files = MemoryLoader::default();
    files.0.insert(PathBuf::from("self.inc"), "#include \"self.inc\"".into());
    let e =
        read("#include \"self.inc\"", Path::new("s.pov"), &Options::default(), &files).unwrap_err();
    assert!(e.message.contains("includes nested deeper than 32"), "{e}");
    // a macro that calls itself twice would take 2^100 calls: the steps stop it
    let e = read_str("#macro F(N) #if (N < 100) F(N + 1) F(N + 1) #end #end F(0)", "d.pov", &few)
        .unwrap_err();
    assert!(e.message.contains("ran more than 1000 steps"), "{e}");
    // an include is a step too: 1001 of them stop as 1001 turns of a loop would
    files.0.insert(PathBuf::from("one.inc"), "#declare K = K + 1;".into());
    let many = format!("#declare K = 0; {}", "#include \"one.inc\" ".repeat(1001));
    let e = read(&many, Path::new("s.pov"), &few, &files).unwrap_err();
    assert!(e.message.contains("ran more than 1000 steps"), "{e}");
}

#[test]
fn unbalanced_directives_are_located_errors() {
    assert_eq!(err("box { 1 }\n#if (1) box { 2 }"), "d.pov:2:1: this directive has no `#end`");
    assert_eq!(err("#end"), "d.pov:1:1: `#end` without an opening directive");
    assert_eq!(err("#else"), "d.pov:1:1: `#else` without `#if`");
    assert_eq!(err("#render \"x\""), "d.pov:1:1: unknown or unsupported directive `#render`");
    assert_eq!(err("sphere { 1"), "d.pov:1:1: `sphere {` has no closing `}`");
    assert_eq!(
        err("#macro M(A) A #end M(1, 2)").lines().next().unwrap(),
        "d.pov:1:20: macro M (declared at d.pov:1:1) takes 1 arguments, found 2"
    );
}

#[test]
fn a_macro_called_first_in_a_branch_or_loop_runs_inside_it() {
    let r = read_str(
        "#declare C = 0; #macro G() #declare C = C + 1; #end\n\
         #if (1) G() G() #end #while (C < 5) G() #end\n\
         #switch (C) #case (5) G() #break #else G() G() #end\n\
         #macro F(N) #if (N < 3) F(N + 1) F(N + 1) #end #declare C = C + 1; #end F(0)\n\
         box { C }",
        "d.pov",
        &Options::default(),
    )
    .unwrap();
    // 2 in the #if, 3 more in the #while, 1 in the #case, then F: 15 calls of a binary tree
    assert_eq!(floats(&r.items), [21.0]);
}

#[test]
fn a_string_that_doubles_in_a_loop_stops_at_its_limit() {
    let e = err("#declare S = \"ab\"; #while (1) #declare S = concat(S, S); #end");
    assert!(e.contains("concat: strings are at most 1048576 bytes"), "{e}");
}

#[test]
fn a_macro_called_after_a_declaration_without_semicolon_sees_it() {
    // POV-Ray's portfolio scenes: `#declare Comment = ""` and, on the next line, a macro
    // called with it
    let text =
        "#macro M(A) box { A } #end\n#declare C = 3\nM(C)\n#declare S = \"\"\nM(strlen(S) + 1)";
    assert_eq!(out(text).unwrap(), [3.0, 1.0]);
}

#[test]
fn povray_sample_scene_forms_read_as_povray_reads_them() {
    // an array with a comma missing at a line's end, a vector with a comma before `>`, a
    // declared value chosen by `#if`, a height field's function resolution
    let text = "#declare A = array[4] { <1, 2>, <3, 4>\n <5, 6>, <7, 8,> }\n\
                #declare B = #if (1) 9 #else 10 #end\n\
                #declare F = function 30, 30 { x }\n\
                box { A[2] A[3] B }";
    assert_eq!(out(text).unwrap(), [9.0]);
    let r = read_str(text, "d.pov", &Options::default()).unwrap();
    let Item::Block(b) = &r.items[0] else { panic!() };
    let vals: Vec<&Value> = b
        .items
        .iter()
        .filter_map(|i| if let Item::Value(v, _) = i { Some(v) } else { None })
        .collect();
    assert_eq!(vals[0], &Value::Vector(vec![5.0, 6.0]));
    assert_eq!(vals[1], &Value::Vector(vec![7.0, 8.0]));
}

#[test]
fn a_macro_whose_if_gives_a_value_ends_its_branch_inside_an_expression() {
    // benchmark.pov: `<FnA(I / ResSpl), I / ResSpl, 0>` with FnA an `#if .. #else .. #end`
    let text = "#macro F(X)\n #if (X < 0.13)\n 0.5 + X\n #else\n 0.2\n #end\n#end\n\
                #declare P = <F(0.1), F(0.5) + 1, 0>;\n#declare Q = P.x\n#declare R = Q * 2\n\
                box { P.x P.y R }";
    assert_eq!(out(text).unwrap(), [0.6, 1.2, 1.2]);
}

#[test]
fn vstr_writes_a_vectors_components_and_vturbulence_is_warned() {
    let text = "#declare S = vstr(3, <1, 2.5, -3>, \", \", 0, 1)\n\
                #declare T = vturbulence(2, 0.5, 6, <0.3, 0.2, 0.1>)\n\
                box { strcmp(S, \"1.0, 2.5, -3.0\") (vlength(T) > 0) }";
    assert_eq!(out(text).unwrap(), [0.0, 1.0]);
    let r = read_str(text, "d.pov", &Options::default()).unwrap();
    assert!(r.warnings[0].to_string().contains("vturbulence is Sahne's own noise"));
}

#[test]
fn files_written_stay_in_memory_and_read_back_until_their_end() {
    // language/fileio.pov: write a file, read it back; the identifier is undefined at the end
    let text =
        "#fopen F \"t.txt\" write\n#write (F, \"\\\"a\\\",\", 5, \",\", <1, 2, 3>, \"\\n\")\n\
                #write (F \",\", -2)\n#fclose F\n#fopen G \"t.txt\" read\n\
                #read (G, S, N, V)\n#read (G, M)\n#declare K = 0;\n\
                #while (defined(G)) #read (G, X) #declare K = K + 1; #end\n\
                box { strlen(S) N V.z M K }";
    // the loop turns once more: its read meets the end, as in POV-Ray
    assert_eq!(out(text).unwrap(), [1.0, 5.0, 3.0, -2.0, 1.0]);
    let r = read_str(text, "d.pov", &Options::default()).unwrap();
    assert!(r.warnings[0].to_string().contains("written to memory only"), "{:?}", r.warnings);
    // a macro's name is defined, and not called
    assert_eq!(out("#macro M() box { 7 } #end box { defined(M) defined(Q) }").unwrap(), [1.0, 0.0]);
    assert!(out("#fopen F \"none.txt\" read").unwrap_err().contains("file \"none.txt\" not found"));
    assert!(out("#fopen F \"a\" write #read (F, X)")
        .unwrap_err()
        .contains("not a file open to read"));
}
