//! The values an SDL identifier can hold, and POV-Ray's arithmetic on them.
//!
//! As in the POV-Ray 3.7 manual (section 3.3.1.4, "Vector expressions" and 3.3.1.5, "Color
//! expressions"): a float combined with a vector or colour is promoted to a vector or colour
//! with that value in every component; a shorter vector combined with a longer one is padded
//! with zeros; a vector combined with a colour becomes a colour (red, green, blue, filter,
//! transmit). Operations act per component.

use std::rc::Rc;

use crate::block::Block;

/// An SDL value.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// A float.
    Float(f64),
    /// A vector of 2 to 5 components (`<x, y>` .. `<x, y, z, t, w>`).
    Vector(Vec<f64>),
    /// A colour: red, green, blue, filter, transmit (linear).
    Color([f64; 5]),
    /// A string.
    Str(String),
    /// An object, texture, pigment, finish or other block, read but not yet interpreted.
    Block(Rc<Block>),
    /// An array (`array[2][3] { .. }`): its dimensions and its elements in row-major order,
    /// `None` where nothing was assigned yet.
    Array(Rc<Array>),
    /// A user function (`function(a, b) { a * b }`): its parameters and body, evaluated with
    /// the expression reader when called.
    Function(Rc<Function>),
    /// A random number stream made by `seed(n)`: its index in the reader's streams.
    Stream(usize),
}

/// An SDL array.
#[derive(Clone, Debug, PartialEq)]
pub struct Array {
    /// The size of each dimension, outermost first (at least one, each at least 1).
    pub dims: Vec<usize>,
    /// `dims.iter().product()` elements, row-major.
    pub items: Vec<Option<Value>>,
    /// 1 + the deepest nesting of its elements (see `block::MAX_VALUE_DEPTH`).
    pub depth: u32,
}

/// A user function of SDL expressions.
#[derive(Clone, Debug, PartialEq)]
pub struct Function {
    /// Parameter names; `x, y, z` when the declaration names none.
    pub params: Vec<String>,
    /// The tokens between the braces.
    pub body: Rc<Vec<crate::lexer::Token>>,
    /// Where `function` was written.
    pub loc: crate::error::Loc,
}

/// A binary arithmetic operator.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Op {
    /// `+`
    Add,
    /// `-`
    Sub,
    /// `*`
    Mul,
    /// `/`
    Div,
}

impl Value {
    /// The kind's name, for messages.
    pub fn kind(&self) -> &'static str {
        match self {
            Value::Float(_) => "a float",
            Value::Vector(_) => "a vector",
            Value::Color(_) => "a colour",
            Value::Str(_) => "a string",
            Value::Block(_) => "an object or texture block",
            Value::Array(_) => "an array",
            Value::Function(_) => "a function",
            Value::Stream(_) => "a random number stream",
        }
    }

    /// How deep blocks and arrays nest in it (0 for a plain value).
    pub fn depth(&self) -> u32 {
        match self {
            Value::Block(b) => b.depth,
            Value::Array(a) => a.depth,
            _ => 0,
        }
    }

    /// The float, or what this is instead.
    pub fn float(&self) -> Result<f64, String> {
        match self {
            Value::Float(f) => Ok(*f),
            other => Err(format!("expected a float, found {}", other.kind())),
        }
    }

    /// The components of a float (one), vector or colour (five); else what this is instead.
    pub fn components(&self) -> Result<Vec<f64>, String> {
        match self {
            Value::Float(f) => Ok(vec![*f]),
            Value::Vector(v) => Ok(v.clone()),
            Value::Color(c) => Ok(c.to_vec()),
            other => Err(format!("expected a number or vector, found {}", other.kind())),
        }
    }

    /// A 3-vector: a float promoted to all three, a 2-vector padded with 0, a longer vector or
    /// a colour cut to its first three components.
    pub fn vec3(&self) -> Result<[f64; 3], String> {
        match self {
            Value::Float(f) => Ok([*f; 3]),
            Value::Vector(v) => Ok([v[0], v[1], v.get(2).copied().unwrap_or(0.0)]),
            Value::Color(c) => Ok([c[0], c[1], c[2]]),
            other => Err(format!("expected a vector, found {}", other.kind())),
        }
    }

    /// A colour: a float promoted to red, green and blue (filter and transmit 0), a vector's
    /// components in order (missing ones 0).
    pub fn color(&self) -> Result<[f64; 5], String> {
        match self {
            Value::Float(f) => Ok([*f, *f, *f, 0.0, 0.0]),
            Value::Vector(v) => {
                let mut c = [0.0; 5];
                for (o, x) in c.iter_mut().zip(v) {
                    *o = *x;
                }
                Ok(c)
            }
            Value::Color(c) => Ok(*c),
            other => Err(format!("expected a colour, found {}", other.kind())),
        }
    }

    /// Whether a condition holds: a float other than 0 (POV-Ray's rule for `#if`, `&`, `?:`).
    pub fn truth(&self) -> Result<bool, String> {
        Ok(self.float()? != 0.0)
    }
}

/// `a op b` with POV-Ray's promotion rules; division by a zero component is an error.
pub fn arith(op: Op, a: &Value, b: &Value) -> Result<Value, String> {
    let f = |x: f64, y: f64| -> Result<f64, String> {
        match op {
            Op::Add => Ok(x + y),
            Op::Sub => Ok(x - y),
            Op::Mul => Ok(x * y),
            Op::Div if y == 0.0 => Err("division by zero".to_string()),
            Op::Div => Ok(x / y),
        }
    };
    match (a, b) {
        (Value::Float(x), Value::Float(y)) => Ok(Value::Float(f(*x, *y)?)),
        (Value::Color(_), _) | (_, Value::Color(_)) => {
            let (x, y) = (a.color()?, b.color()?);
            let (x, y) = if matches!(a, Value::Float(_)) {
                ([x[0]; 5], y)
            } else if matches!(b, Value::Float(_)) {
                (x, [y[0]; 5])
            } else {
                (x, y)
            };
            let mut out = [0.0; 5];
            for i in 0..5 {
                out[i] = f(x[i], y[i])?;
            }
            Ok(Value::Color(out))
        }
        _ => {
            let (x, y) = (a.components()?, b.components()?);
            let n = x.len().max(y.len());
            let at = |v: &Vec<f64>, i: usize, scalar: bool| {
                if scalar {
                    v[0]
                } else {
                    v.get(i).copied().unwrap_or(0.0)
                }
            };
            let (sx, sy) = (matches!(a, Value::Float(_)), matches!(b, Value::Float(_)));
            let mut out = Vec::with_capacity(n);
            for i in 0..n {
                out.push(f(at(&x, i, sx), at(&y, i, sy))?);
            }
            Ok(Value::Vector(out))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(c: &[f64]) -> Value {
        Value::Vector(c.to_vec())
    }

    #[test]
    fn a_float_is_promoted_to_every_component_of_a_vector() {
        assert_eq!(
            arith(Op::Mul, &Value::Float(2.0), &v(&[1.0, 2.0, 3.0])),
            Ok(v(&[2.0, 4.0, 6.0]))
        );
        assert_eq!(
            arith(Op::Sub, &v(&[1.0, 2.0, 3.0]), &Value::Float(1.0)),
            Ok(v(&[0.0, 1.0, 2.0]))
        );
    }

    #[test]
    fn a_shorter_vector_is_padded_with_zeros() {
        assert_eq!(arith(Op::Add, &v(&[1.0, 2.0]), &v(&[1.0, 1.0, 1.0])), Ok(v(&[2.0, 3.0, 1.0])));
    }

    #[test]
    fn colour_arithmetic_acts_on_all_five_components() {
        let c = Value::Color([1.0, 0.5, 0.25, 0.0, 0.0]);
        assert_eq!(
            arith(Op::Mul, &c, &Value::Float(2.0)),
            Ok(Value::Color([2.0, 1.0, 0.5, 0.0, 0.0]))
        );
        assert_eq!(
            arith(Op::Add, &c, &v(&[0.0, 0.0, 0.0, 0.5])),
            Ok(Value::Color([1.0, 0.5, 0.25, 0.5, 0.0]))
        );
    }

    #[test]
    fn division_by_zero_is_an_error_in_any_component() {
        assert!(arith(Op::Div, &Value::Float(1.0), &Value::Float(0.0)).is_err());
        assert!(arith(Op::Div, &v(&[1.0, 1.0]), &v(&[1.0, 0.0])).is_err());
        assert_eq!(arith(Op::Div, &v(&[2.0, 4.0]), &Value::Float(2.0)), Ok(v(&[1.0, 2.0])));
    }

    #[test]
    fn strings_take_no_arithmetic() {
        assert!(arith(Op::Add, &Value::Str("a".into()), &Value::Float(1.0)).is_err());
    }
}
