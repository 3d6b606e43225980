//! The built-in functions of expressions (POV-Ray 3.7 manual, section 3.3.1.3.5, "Float
//! functions", 3.3.1.4.4, "Vector functions" and 3.3.1.7.4, "String functions"). Angles are in
//! radians, as in POV-Ray; `log` is base 10 and `ln` natural, as in POV-Ray; `mod` keeps the
//! sign of its first argument (C's `fmod`), `int` truncates toward zero.

use crate::error::Loc;
use crate::value::Value;

fn float(args: &[(Value, Loc)], i: usize) -> Result<f64, String> {
    args[i].0.float()
}

fn vec3(args: &[(Value, Loc)], i: usize) -> Result<[f64; 3], String> {
    args[i].0.vec3()
}

fn string(args: &[(Value, Loc)], i: usize) -> Result<String, String> {
    match &args[i].0 {
        Value::Str(s) => Ok(s.clone()),
        other => Err(format!("expected a string, found {}", other.kind())),
    }
}

fn arity(name: &str) -> (usize, usize) {
    match name {
        "atan2" | "pow" | "mod" | "vdot" | "vcross" | "vrotate" | "div" | "strcmp" => (2, 2),
        "vaxis_rotate" | "substr" => (3, 3),
        "select" => (3, 4),
        "min" | "max" => (1, usize::MAX),
        "concat" => (1, usize::MAX),
        "str" => (3, 3),
        "vstr" => (5, 5),
        "vturbulence" => (4, 4),
        _ => (1, 1),
    }
}

/// The longest string `concat` makes, bytes.
pub const MAX_STRING: usize = 1 << 20;

/// Calls the built-in `name` on `args`: the value, or what is wrong (a domain error, a wrong
/// number or kind of arguments).
pub fn call(name: &str, args: &[(Value, Loc)]) -> Result<Value, String> {
    let (lo, hi) = arity(name);
    if args.len() < lo || args.len() > hi {
        return Err(format!("takes {lo} argument(s), found {}", args.len()));
    }
    let f = |x: f64| Ok(Value::Float(x));
    match name {
        "abs" => f(float(args, 0)?.abs()),
        "sin" => f(float(args, 0)?.sin()),
        "cos" => f(float(args, 0)?.cos()),
        "tan" => f(float(args, 0)?.tan()),
        "asin" | "acos" => {
            let a = float(args, 0)?;
            if !(-1.0..=1.0).contains(&a) {
                return Err(format!("{a} is outside [-1, 1]"));
            }
            f(if name == "asin" { a.asin() } else { a.acos() })
        }
        "atan" => f(float(args, 0)?.atan()),
        "atan2" => f(float(args, 0)?.atan2(float(args, 1)?)),
        "sqrt" => {
            let a = float(args, 0)?;
            if a < 0.0 {
                return Err(format!("the square root of the negative number {a}"));
            }
            f(a.sqrt())
        }
        "pow" => f(float(args, 0)?.powf(float(args, 1)?)),
        "exp" => f(float(args, 0)?.exp()),
        "log" | "ln" => {
            let a = float(args, 0)?;
            if a <= 0.0 {
                return Err(format!("the logarithm of {a}, which is not positive"));
            }
            f(if name == "log" { a.log10() } else { a.ln() })
        }
        "min" | "max" => {
            let mut m = float(args, 0)?;
            for i in 1..args.len() {
                let a = float(args, i)?;
                m = if name == "min" { m.min(a) } else { m.max(a) };
            }
            f(m)
        }
        "mod" => {
            let b = float(args, 1)?;
            if b == 0.0 {
                return Err("division by zero".to_string());
            }
            f(float(args, 0)? % b)
        }
        "int" => f(float(args, 0)?.trunc()),
        "floor" => f(float(args, 0)?.floor()),
        "ceil" => f(float(args, 0)?.ceil()),
        "radians" => f(float(args, 0)?.to_radians()),
        "degrees" => f(float(args, 0)?.to_degrees()),
        "vlength" => {
            let v = vec3(args, 0)?;
            f(dot(v, v).sqrt())
        }
        "vnormalize" => {
            let v = vec3(args, 0)?;
            let l = dot(v, v).sqrt();
            if l == 0.0 {
                return Err("the zero vector has no direction".to_string());
            }
            Ok(Value::Vector(v.iter().map(|c| c / l).collect()))
        }
        "vdot" => f(dot(vec3(args, 0)?, vec3(args, 1)?)),
        "vcross" => {
            let (a, b) = (vec3(args, 0)?, vec3(args, 1)?);
            Ok(Value::Vector(vec![
                a[1] * b[2] - a[2] * b[1],
                a[2] * b[0] - a[0] * b[2],
                a[0] * b[1] - a[1] * b[0],
            ]))
        }
        "vrotate" => Ok(Value::Vector(
            crate::transform::Affine::rotate(vec3(args, 1)?).point(vec3(args, 0)?).to_vec(),
        )),
        "vaxis_rotate" => {
            // Rodrigues' rotation about the axis, in POV-Ray's left-handed sense (as `rotate`)
            let (p, a) = (vec3(args, 0)?, vec3(args, 1)?);
            let l = dot(a, a).sqrt();
            if l == 0.0 {
                return Err("the zero vector is no axis".to_string());
            }
            let k = a.map(|c| c / l);
            let th = float(args, 2)?.to_radians();
            let (s, c) = th.sin_cos();
            let kxp =
                [k[1] * p[2] - k[2] * p[1], k[2] * p[0] - k[0] * p[2], k[0] * p[1] - k[1] * p[0]];
            let kp = dot(k, p);
            Ok(Value::Vector(
                (0..3).map(|i| p[i] * c + kxp[i] * s + k[i] * kp * (1.0 - c)).collect(),
            ))
        }
        "select" => {
            // select(a, neg, zero, pos) or select(a, neg, non-negative)
            let a = float(args, 0)?;
            let i = if a < 0.0 {
                1
            } else if args.len() == 3 || a > 0.0 {
                args.len() - 1
            } else {
                2
            };
            Ok(args[i].0.clone())
        }
        "div" => {
            let b = float(args, 1)?;
            if b == 0.0 {
                return Err("division by zero".to_string());
            }
            f((float(args, 0)? / b).trunc())
        }
        "sinh" => f(float(args, 0)?.sinh()),
        "cosh" => f(float(args, 0)?.cosh()),
        "tanh" => f(float(args, 0)?.tanh()),
        "asinh" => f(float(args, 0)?.asinh()),
        "acosh" => f(float(args, 0)?.acosh()),
        "atanh" => f(float(args, 0)?.atanh()),
        "strupr" => Ok(Value::Str(string(args, 0)?.to_uppercase())),
        "strlwr" => Ok(Value::Str(string(args, 0)?.to_lowercase())),
        "asc" => f(string(args, 0)?.chars().next().map_or(0.0, |c| c as u32 as f64)),
        "strcmp" => f(match string(args, 0)?.cmp(&string(args, 1)?) {
            std::cmp::Ordering::Less => -1.0,
            std::cmp::Ordering::Equal => 0.0,
            std::cmp::Ordering::Greater => 1.0,
        }),
        "substr" => {
            // POV-Ray counts from 1
            let s: Vec<char> = string(args, 0)?.chars().collect();
            let (start, len) = (float(args, 1)?, float(args, 2)?);
            if start < 1.0 || len < 0.0 || (start - 1.0 + len) as usize > s.len() {
                return Err(format!("substr: {start}, {len} is outside the string"));
            }
            let a = start as usize - 1;
            Ok(Value::Str(s[a..a + len as usize].iter().collect()))
        }
        "concat" => {
            let mut s = String::new();
            for i in 0..args.len() {
                s += &string(args, i)?;
                // a string that doubles in a loop would take all memory
                if s.len() > MAX_STRING {
                    return Err(format!("concat: strings are at most {MAX_STRING} bytes"));
                }
            }
            Ok(Value::Str(s))
        }
        "vstr" => {
            // vstr(n, vector, separator, width, precision): the first n components as `str`
            // writes them, between separators
            let n = float(args, 0)?.clamp(0.0, 5.0) as usize;
            let v = args[1].0.components()?;
            let sep = string(args, 2)?;
            let mut parts = Vec::new();
            for i in 0..n {
                let c = v.get(i).copied().unwrap_or(0.0);
                let a = [(Value::Float(c), args[0].1.clone()), args[3].clone(), args[4].clone()];
                let Value::Str(s) = call("str", &a)? else { unreachable!("str gives a string") };
                parts.push(s);
            }
            Ok(Value::Str(parts.join(&sep)))
        }
        "vturbulence" => {
            // vturbulence(lambda, omega, octaves, point): Sahne's noise (not POV-Ray's values),
            // the displacement a turbulence warp would move the point by
            let (lambda, omega, octaves) = (float(args, 0)?, float(args, 1)?, float(args, 2)?);
            let p = vec3(args, 3)?;
            let o = sahne_core::texture::noise::Octaves {
                octaves: octaves.clamp(1.0, 10.0) as u32,
                omega: omega as f32,
                lambda: lambda as f32,
            };
            let d = o.vector_turbulence(sahne_core::math::Vec3::new(
                p[0] as f32,
                p[1] as f32,
                p[2] as f32,
            ));
            Ok(Value::Vector(vec![d.x as f64, d.y as f64, d.z as f64]))
        }
        "str" => {
            // str(value, width, precision): at least `width` characters (negative: padded
            // with zeros), `precision` decimals (negative: 6).
            let (v, w, p) = (float(args, 0)?, float(args, 1)?, float(args, 2)?);
            let p = if p < 0.0 { 6 } else { p.min(20.0) as usize };
            let w = w.clamp(-64.0, 64.0);
            let s = if w < 0.0 {
                format!("{v:0width$.p$}", width = (-w) as usize)
            } else {
                format!("{v:width$.p$}", width = w as usize)
            };
            Ok(Value::Str(s))
        }
        "strlen" => f(string(args, 0)?.chars().count() as f64),
        "chr" => {
            let c = float(args, 0)?;
            char::from_u32(c as u32)
                .filter(|_| c >= 0.0)
                .map(|c| Value::Str(c.to_string()))
                .ok_or_else(|| format!("{c} is not a character code"))
        }
        "val" => {
            let s = string(args, 0)?;
            s.trim()
                .parse::<f64>()
                .map(Value::Float)
                .map_err(|_| format!("\"{s}\" is not a number"))
        }
        other => Err(format!("`{other}` is not a function")),
    }
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
