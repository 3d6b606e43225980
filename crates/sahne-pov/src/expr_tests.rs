use crate::{read_str, Item, Options, Value};

/// The value of `expr` as the scene `#declare X = expr;` would hold it.
fn eval(expr: &str) -> Result<Value, String> {
    let text = format!("#declare X = {expr};\nbox {{ X }}");
    let r = read_str(&text, "e.pov", &Options::default()).map_err(|e| e.to_string())?;
    match &r.items[..] {
        [Item::Block(b)] => match &b.items[..] {
            [Item::Value(v, _)] => Ok(v.clone()),
            other => Err(format!("{other:?}")),
        },
        other => Err(format!("{other:?}")),
    }
}

fn num(expr: &str) -> f64 {
    match eval(expr) {
        Ok(Value::Float(f)) => f,
        other => panic!("{expr}: {other:?}"),
    }
}

fn vector(expr: &str) -> Vec<f64> {
    match eval(expr) {
        Ok(Value::Vector(v)) => v,
        other => panic!("{expr}: {other:?}"),
    }
}

fn color(expr: &str) -> [f64; 5] {
    match eval(expr) {
        Ok(Value::Color(c)) => c,
        other => panic!("{expr}: {other:?}"),
    }
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-12
}

#[test]
fn arithmetic_follows_the_usual_precedence() {
    let table: [(&str, f64); 9] = [
        ("1 + 2 * 3", 7.0),
        ("(1 + 2) * 3", 9.0),
        ("10 - 4 - 3", 3.0),
        ("8 / 4 / 2", 1.0),
        ("-2 * -3", 6.0),
        ("2.5e1 + .5", 25.5),
        ("1 + 2 = 3", 1.0),
        ("1 < 2 & 2 < 1 | 1", 1.0),
        ("!(3 > 2) ? 10 : 20", 20.0),
    ];
    for (e, want) in table {
        assert!(close(num(e), want), "{e} = {} not {want}", num(e));
    }
}

#[test]
fn comparisons_give_one_or_zero() {
    let table: [(&str, f64); 6] = [
        ("1 < 2", 1.0),
        ("2 <= 1", 0.0),
        ("3 = 3", 1.0),
        ("3 != 3", 0.0),
        ("4 >= 4", 1.0),
        ("4 > 5", 0.0),
    ];
    for (e, want) in table {
        assert_eq!(num(e), want, "{e}");
    }
}

#[test]
fn floats_are_promoted_to_vectors() {
    assert_eq!(vector("<1, 2, 3> * 2"), [2.0, 4.0, 6.0]);
    assert_eq!(vector("1 + <1, 2>"), [2.0, 3.0]);
    assert_eq!(vector("x * 3 + y"), [3.0, 1.0, 0.0]);
    assert_eq!(vector("<1, 2, 3, 4, 5>"), [1.0, 2.0, 3.0, 4.0, 5.0]);
    assert_eq!(vector("-z"), [0.0, 0.0, -1.0]);
}

#[test]
fn components_are_full_expressions_and_comparisons_need_parentheses() {
    assert_eq!(vector("<1 + 1, 2 * 3, -(4)>"), [2.0, 6.0, -4.0]);
    assert_eq!(vector("<(1 < 2), (3 > 4)>"), [1.0, 0.0]);
}

#[test]
fn dot_access_reads_one_component() {
    assert_eq!(num("<1, 2, 3>.y"), 2.0);
    assert_eq!(num("(x + 2 * z).z"), 2.0);
    assert_eq!(num("(rgb <0.1, 0.2, 0.3>).blue"), 0.3);
    assert_eq!(num("(rgbft <0, 0, 0, 0.4, 0.5>).transmit"), 0.5);
    assert!(eval("<1, 2>.z").unwrap_err().contains("no component `.z`"));
}

#[test]
fn colours_take_each_form() {
    assert_eq!(color("rgb <1, 0.5, 0>"), [1.0, 0.5, 0.0, 0.0, 0.0]);
    assert_eq!(color("rgb 0.5"), [0.5, 0.5, 0.5, 0.0, 0.0]);
    assert_eq!(color("rgbf <1, 1, 1, 0.5>"), [1.0, 1.0, 1.0, 0.5, 0.0]);
    assert_eq!(color("rgbt <1, 1, 1, 0.5>"), [1.0, 1.0, 1.0, 0.0, 0.5]);
    assert_eq!(color("rgbft <1, 1, 1, 0.2, 0.3>"), [1.0, 1.0, 1.0, 0.2, 0.3]);
    assert_eq!(color("color red 1 green 0.5"), [1.0, 0.5, 0.0, 0.0, 0.0]);
    assert_eq!(color("colour rgb <0, 0, 1> filter 0.5"), [0.0, 0.0, 1.0, 0.5, 0.0]);
    assert_eq!(color("rgb <1, 0, 0> * 0.5 + rgb <0, 0.5, 0>"), [0.5, 0.5, 0.0, 0.0, 0.0]);
    let s = color("srgb <1, 0.5, 0>");
    assert!(close(s[0], 1.0) && (s[1] - 0.214_041).abs() < 1e-5 && s[2] == 0.0, "{s:?}");
}

#[test]
fn built_in_functions_give_known_values() {
    let table: [(&str, f64); 26] = [
        ("abs(-2)", 2.0),
        ("sin(pi / 2)", 1.0),
        ("cos(0)", 1.0),
        ("tan(pi / 4)", 1.0),
        ("asin(1)", std::f64::consts::FRAC_PI_2),
        ("acos(1)", 0.0),
        ("atan2(1, 1)", std::f64::consts::FRAC_PI_4),
        ("sqrt(16)", 4.0),
        ("pow(2, 10)", 1024.0),
        ("exp(0)", 1.0),
        ("log(1000)", 3.0),
        ("ln(exp(2))", 2.0),
        ("min(3, 1, 2)", 1.0),
        ("max(3, 1, 2)", 3.0),
        ("mod(7, 3)", 1.0),
        ("mod(-7, 3)", -1.0),
        ("int(-2.7)", -2.0),
        ("floor(-2.5)", -3.0),
        ("ceil(2.1)", 3.0),
        ("radians(180)", std::f64::consts::PI),
        ("degrees(pi)", 180.0),
        ("vlength(<3, 4, 0>)", 5.0),
        ("vdot(<1, 2, 3>, <4, 5, 6>)", 32.0),
        ("vnormalize(<0, 0, 5>).z", 1.0),
        ("vcross(x, y).z", 1.0),
        ("strlen(concat(\"ab\", str(1.5, 0, 1)))", 5.0),
    ];
    for (e, want) in table {
        let got = num(e);
        assert!((got - want).abs() < 1e-9, "{e} = {got} not {want}");
    }
}

#[test]
fn constants_and_clock_have_their_values() {
    assert_eq!(num("true + yes + on + false + no + off"), 3.0);
    assert_eq!(num("clock"), 0.0);
    let opts = Options { clock: 0.25, ..Options::default() };
    let r = read_str("box { clock * 4 }", "c.pov", &opts).unwrap();
    let Item::Block(b) = &r.items[0] else { panic!() };
    assert_eq!(b.items[0], Item::Value(Value::Float(1.0), b.items[0].loc()));
}

#[test]
fn bad_operations_are_located_errors() {
    let table = [
        ("1 / 0", "e.pov:1:16: division by zero"),
        ("<1, 2> / <1, 0>", "e.pov:1:21: division by zero"),
        ("sqrt(-1)", "e.pov:1:14: sqrt: the square root of the negative number -1"),
        ("log(0)", "e.pov:1:14: log: the logarithm of 0, which is not positive"),
        ("asin(2)", "e.pov:1:14: asin: 2 is outside [-1, 1]"),
        ("mod(1, 0)", "e.pov:1:14: mod: division by zero"),
        ("vnormalize(0)", "e.pov:1:14: vnormalize: the zero vector has no direction"),
        ("exp(1000)", "e.pov:1:14: exp: the result is not a finite number"),
        ("nothing + 1", "e.pov:1:14: undeclared identifier `nothing`"),
        ("<1>", "e.pov:1:14: a vector has 2 to 120 components, found 1"),
        ("\"a\" + 1", "e.pov:1:18: expected a number or vector, found a string"),
        ("pow(2)", "e.pov:1:14: pow: takes 2 argument(s), found 1"),
    ];
    for (e, want) in table {
        assert_eq!(eval(e).unwrap_err(), want, "{e}");
    }
}
