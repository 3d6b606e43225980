//! Arrays, user functions and random number streams (POV-Ray 3.7 manual, sections 3.3.1.8,
//! "Array identifiers", 3.3.1.9, "Function identifiers" and 3.3.1.3.5, `seed` and `rand`).
//!
//! An array holds any values, row-major, with `None` for elements not yet assigned (reading
//! one is an error, `#ifdef (A[i])` tells). A function keeps its tokens and is evaluated by
//! the expression reader in a scope of its parameters, fenced so that its expression cannot
//! run on into the caller's tokens; POV-Ray's `internal(N)` functions are not available
//! (calling one is an error, declaring one is not). `rand` draws from a stream of Sahne's own
//! (SplitMix64, Steele, Lea and Flood, "Fast splittable pseudorandom number generators",
//! OOPSLA 2014): the numbers differ from POV-Ray's, and a warning says so once.

use std::rc::Rc;

use crate::block::MAX_VALUE_DEPTH;
use crate::error::{Loc, PovError};
use crate::lexer::{Tok, Token};
use crate::reader::{describe, Frame, FrameKind, Reader, MAX_MACRO_DEPTH};
use crate::value::{Array, Function, Value};

/// Most elements of one array.
pub const MAX_ARRAY: usize = 1 << 20;

impl Reader<'_> {
    /// After `array`: `[n]` one or more times, then an optional `{ .. }` of initial values.
    pub(crate) fn array_value(&mut self, loc: &Loc) -> Result<Value, PovError> {
        let mut dims = Vec::new();
        while self.eat("[")? {
            let v = self.expr()?;
            let n = v.float().map_err(|m| self.fail(loc, m))?;
            self.expect("]")?;
            if !(1.0..=MAX_ARRAY as f64).contains(&n) {
                return Err(self.fail(loc, format!("an array's size must be 1 to {MAX_ARRAY}")));
            }
            dims.push(n as usize);
        }
        if dims.is_empty() {
            return Err(self.fail(loc, "expected `[` and the array's size after `array`"));
        }
        let total =
            dims.iter().try_fold(1usize, |a, d| a.checked_mul(*d).filter(|t| *t <= MAX_ARRAY));
        let total = total.ok_or_else(|| {
            self.fail(loc, format!("an array holds at most {MAX_ARRAY} elements"))
        })?;
        let mut items = vec![None; total];
        if matches!(self.peek()?, Some(Token { tok: Tok::Sym("{"), .. })) {
            let mut at = 0;
            self.array_init(&dims, &mut items, &mut at)?;
        }
        let depth = 1 + items.iter().flatten().map(Value::depth).max().unwrap_or(0);
        if depth > MAX_VALUE_DEPTH {
            return Err(self.fail(loc, format!("values nested deeper than {MAX_VALUE_DEPTH}")));
        }
        Ok(Value::Array(Rc::new(Array { dims, items, depth })))
    }

    /// `{ v, v, .. }` for the dimensions `dims`, nested braces for the inner ones.
    fn array_init(
        &mut self,
        dims: &[usize],
        items: &mut [Option<Value>],
        at: &mut usize,
    ) -> Result<(), PovError> {
        let open = self.expect("{")?;
        let mut n = 0;
        loop {
            if self.eat("}")? {
                break;
            }
            if n == dims[0] {
                return Err(
                    self.fail(&open, format!("more than {} values for this array", dims[0]))
                );
            }
            if dims.len() > 1 {
                self.array_init(&dims[1..], items, at)?;
            } else {
                items[*at] = Some(self.value()?);
                *at += 1;
            }
            n += 1;
            // POV-Ray reads a missing comma between two values as one (`<1, 2> <3, 4>` and
            // `"A" "B"` in its sample scenes)
            if !self.eat(",")? && self.eat("}")? {
                break;
            }
        }
        if n < dims[0] && dims.len() > 1 {
            // rows not given keep their elements unassigned
            *at += (dims[0] - n) * dims[1..].iter().product::<usize>();
        } else if n < dims[0] {
            *at += dims[0] - n;
        }
        Ok(())
    }

    /// `[i][j]..` after an array: the flat index of the element, or of the first element of a
    /// sub-array, and the dimensions left.
    pub(crate) fn array_index(&mut self, a: &Array, loc: &Loc) -> Result<(usize, usize), PovError> {
        let mut flat = 0;
        let mut k = 0;
        while k < a.dims.len() && self.eat("[")? {
            let v = self.expr()?;
            self.expect("]")?;
            let i = v.float().map_err(|m| self.fail(loc, m))?;
            if !(i >= 0.0 && (i as usize) < a.dims[k]) {
                return Err(self.fail(
                    loc,
                    format!("index {i} is outside this array's 0 to {}", a.dims[k] - 1),
                ));
            }
            flat = flat * a.dims[k] + i as usize;
            k += 1;
        }
        let inner: usize = a.dims[k..].iter().product();
        Ok((flat * inner, k))
    }

    /// The element (or sub-array) `A[i]..` of `a`.
    pub(crate) fn index_value(&mut self, a: &Rc<Array>, loc: &Loc) -> Result<Value, PovError> {
        let (at, k) = self.array_index(a, loc)?;
        if k < a.dims.len() {
            let n: usize = a.dims[k..].iter().product();
            let items = a.items[at..at + n].to_vec();
            let depth = a.depth;
            return Ok(Value::Array(Rc::new(Array { dims: a.dims[k..].to_vec(), items, depth })));
        }
        a.items[at].clone().ok_or_else(|| self.fail(loc, "this array element was never assigned"))
    }

    /// `#declare A[i].. = value`: assigns one element of the array `name`.
    pub(crate) fn assign_element(&mut self, name: &str, loc: &Loc) -> Result<(), PovError> {
        let Some((scope, Value::Array(a))) = self
            .scopes
            .iter()
            .enumerate()
            .rev()
            .find_map(|(i, s)| s.get(name).map(|v| (i, v.clone())))
        else {
            return Err(self.fail(loc, format!("`{name}` is not an array")));
        };
        let (at, k) = self.array_index(&a, loc)?;
        if k < a.dims.len() {
            return Err(self.fail(loc, "an element of an array needs an index per dimension"));
        }
        self.expect("=")?;
        let v = self.value()?;
        self.eat(";")?;
        if v.depth() + 1 > MAX_VALUE_DEPTH {
            return Err(self.fail(loc, format!("values nested deeper than {MAX_VALUE_DEPTH}")));
        }
        if let Some(Value::Array(a)) = self.scopes[scope].get_mut(name) {
            let a = Rc::make_mut(a);
            a.depth = a.depth.max(v.depth() + 1);
            a.items[at] = Some(v);
        }
        // an array passed to the macro being read by its bare name is the caller's: POV-Ray's
        // by-reference parameters (arrays.inc's `Sort_Swap_Data` swaps the caller's elements)
        if let Some(changed) = self.scopes[scope].get(name).cloned() {
            self.assign_through_reference(name, &changed);
        }
        Ok(())
    }

    /// Whether `A[i]..` (after the name) is assigned, for `#ifdef`.
    pub(crate) fn element_defined(&mut self, a: &Rc<Array>, loc: &Loc) -> Result<bool, PovError> {
        let (at, k) = self.array_index(a, loc)?;
        Ok(k < a.dims.len() || a.items[at].is_some())
    }

    /// After `function`: optional `(params)`, then the body in braces, kept as tokens.
    pub(crate) fn function_value(&mut self, loc: &Loc) -> Result<Value, PovError> {
        let mut params = Vec::new();
        if self.eat("(")? {
            loop {
                let t = self.next()?;
                match t.tok {
                    Tok::Ident(p) => params.push(p),
                    Tok::Sym(")") if params.is_empty() => break,
                    other => {
                        return Err(self.fail(
                            &t.loc,
                            format!("expected a parameter name, found {}", describe(&other)),
                        ))
                    }
                }
                if self.eat(")")? {
                    break;
                }
                self.expect(",")?;
            }
        } else {
            params = vec!["x".into(), "y".into(), "z".into()];
            // a height field's `function W, H { .. }`: its resolution, read and passed over
            if !matches!(self.peek()?, Some(Token { tok: Tok::Sym("{"), .. })) {
                self.expr()?;
                self.eat(",")?;
                self.expr()?;
            }
        }
        self.expect("{")?;
        let mut depth = 1;
        let mut body = Vec::new();
        loop {
            let Some(t) = self.raw_peek()? else {
                return Err(self.fail(loc, "`function {` has no closing `}`"));
            };
            self.advance();
            match t.tok {
                Tok::Sym("{") => depth += 1,
                Tok::Sym("}") => {
                    depth -= 1;
                    if depth == 0 {
                        break;
                    }
                }
                _ => {}
            }
            body.push(t);
        }
        Ok(Value::Function(Rc::new(Function { params, body: Rc::new(body), loc: loc.clone() })))
    }

    /// Calls the function `f` (held by `name`) on the arguments that follow.
    pub(crate) fn call_function(
        &mut self,
        name: &str,
        f: &Function,
        at: &Loc,
    ) -> Result<Value, PovError> {
        let depth =
            self.frames.iter().filter(|f| matches!(f.kind, FrameKind::Macro { .. })).count();
        if depth >= MAX_MACRO_DEPTH {
            return Err(self.fail(at, format!("calls nested deeper than {MAX_MACRO_DEPTH}")));
        }
        self.step(at)?;
        let args = self.args()?;
        if args.len() != f.params.len() {
            return Err(self.fail(
                at,
                format!(
                    "function {name} (declared at {}) takes {} arguments, found {}",
                    f.loc,
                    f.params.len(),
                    args.len()
                ),
            ));
        }
        if let Some(Token { tok: Tok::Ident(w), loc }) = f.body.first() {
            if w == "internal" || w == "pigment" || w == "pattern" || w == "spline" {
                let what = if w == "internal" {
                    "POV-Ray's built-in functions"
                } else {
                    "functions of a pigment, pattern or spline"
                };
                return Err(self.fail(
                    loc,
                    format!("{what} are not evaluated; function {name} is called at {at}"),
                ));
            }
        }
        let scope = f.params.iter().cloned().zip(args.into_iter().map(|(v, _)| v)).collect();
        self.scopes.push(scope);
        self.frames.push(Frame {
            tokens: f.body.clone(),
            pos: 0,
            kind: FrameKind::Macro { name: name.to_string(), called_at: at.clone() },
            ctl: Vec::new(),
            fence: true,
            refs: Vec::new(),
        });
        let saved = std::mem::take(&mut self.in_vector);
        let v = self.expr();
        self.in_vector = saved;
        let v = v?;
        if let Some(t) = self.raw_peek()? {
            return Err(self.fail(&t.loc, format!("unexpected {} in a function", describe(&t.tok))));
        }
        self.frames.pop();
        self.scopes.pop();
        Ok(v)
    }

    /// `seed(n)`: a new random number stream.
    pub(crate) fn seed(&mut self, loc: &Loc) -> Result<Value, PovError> {
        let args = self.args()?;
        let [(v, _)] = args.as_slice() else {
            return Err(self.fail(loc, "seed takes 1 argument"));
        };
        let n = v.float().map_err(|m| self.fail(loc, m))?;
        if self.streams.is_empty() {
            self.warn(
                loc,
                "rand's numbers are Sahne's own, not POV-Ray's: random placements differ",
            );
        }
        self.streams.push(n.to_bits());
        Ok(Value::Stream(self.streams.len() - 1))
    }

    /// `rand(stream)`: the stream's next number in [0, 1).
    pub(crate) fn rand(&mut self, loc: &Loc) -> Result<Value, PovError> {
        let args = self.args()?;
        let [(Value::Stream(i), _)] = args.as_slice() else {
            return Err(self.fail(loc, "rand takes a stream made by seed"));
        };
        let Some(state) = self.streams.get_mut(*i) else {
            return Err(self.fail(loc, "rand takes a stream made by seed"));
        };
        // SplitMix64: a Weyl sequence through a mixing function
        *state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = *state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^= z >> 31;
        Ok(Value::Float((z >> 11) as f64 / (1u64 << 53) as f64))
    }

    /// `dimensions(A)` and `dimension_size(A, n)` (n counts from 1).
    pub(crate) fn array_function(&mut self, name: &str, loc: &Loc) -> Result<Value, PovError> {
        let args = self.args()?;
        let Some((Value::Array(a), _)) = args.first() else {
            return Err(self.fail(loc, format!("{name} takes an array")));
        };
        if name == "dimensions" {
            return Ok(Value::Float(a.dims.len() as f64));
        }
        let n = match args.get(1) {
            Some((v, _)) => v.float().map_err(|m| self.fail(loc, m))?,
            None => return Err(self.fail(loc, "dimension_size takes an array and a dimension")),
        };
        if !(n >= 1.0 && (n as usize) <= a.dims.len()) {
            return Err(self.fail(loc, format!("this array has no dimension {n}")));
        }
        Ok(Value::Float(a.dims[n as usize - 1] as f64))
    }
}

#[cfg(test)]
#[path = "compound_tests.rs"]
mod tests;
