//! Expressions: floats, vectors, colours and strings, with POV-Ray's operators and built-in
//! functions (POV-Ray 3.7 manual, section 3.3.1, "Language basics": float, vector, colour and
//! string expressions).
//!
//! Precedence, loosest first: `?:`, `|`, `&`, comparisons (`< <= = != >= >`), `+ -`, `* /`,
//! unary `- + !`, then dot access (`.x .y .z .t .u .v .red .green .blue .filter .transmit`).
//! Inside `<..>` the signs `<` and `>` are not comparisons unless in parentheses. A bad
//! operation (division by zero, `sqrt` of a negative number, a non-finite result) is an error
//! at the operator or function, never a panic.

use crate::error::{Loc, PovError};
use crate::lexer::{Tok, Token};
use crate::reader::{describe, Reader};
use crate::value::{arith, Op, Value};

/// Most components of a `< .. >` list.
pub const MAX_COMPONENTS: usize = 120;

/// The words that begin an expression besides identifiers holding values.
pub(crate) fn starts_expression(word: &str) -> bool {
    matches!(
        word,
        "pi" | "tau"
            | "clock"
            | "clock_delta"
            | "version"
            | "true"
            | "false"
            | "yes"
            | "no"
            | "on"
            | "off"
            | "x"
            | "y"
            | "z"
            | "t"
            | "u"
            | "v"
            | "rgb"
            | "rgbf"
            | "rgbt"
            | "rgbft"
            | "srgb"
            | "srgbf"
            | "srgbt"
            | "srgbft"
            | "color"
            | "colour"
            | "image_width"
            | "image_height"
            | "clock_on"
            | "initial_clock"
            | "final_clock"
            | "frame_number"
            | "initial_frame"
            | "final_frame"
            | "array"
            | "function"
            | "seed"
            | "rand"
            | "dimensions"
            | "dimension_size"
            | "min_extent"
            | "max_extent"
            | "trace"
            | "inside"
            | "defined"
    ) || is_function(word)
}

fn is_function(word: &str) -> bool {
    matches!(
        word,
        "abs"
            | "sin"
            | "cos"
            | "tan"
            | "asin"
            | "acos"
            | "atan"
            | "atan2"
            | "sqrt"
            | "vrotate"
            | "vaxis_rotate"
            | "select"
            | "div"
            | "sinh"
            | "cosh"
            | "tanh"
            | "asinh"
            | "acosh"
            | "atanh"
            | "strupr"
            | "vstr"
            | "vturbulence"
            | "strlwr"
            | "asc"
            | "strcmp"
            | "substr"
            | "pow"
            | "exp"
            | "log"
            | "ln"
            | "min"
            | "max"
            | "mod"
            | "int"
            | "floor"
            | "ceil"
            | "radians"
            | "degrees"
            | "vlength"
            | "vnormalize"
            | "vdot"
            | "vcross"
            | "concat"
            | "str"
            | "strlen"
            | "chr"
            | "val"
    )
}

fn sym(t: &Option<Token>) -> Option<&'static str> {
    match t {
        Some(Token { tok: Tok::Sym(s), .. }) => Some(s),
        _ => None,
    }
}

impl Reader<'_> {
    /// The next token where an operator may follow a value: an identifier is returned as it
    /// is, never expanded, since no operator is one (a macro called after a declared value, as
    /// in `#declare C = "" M(C)`, must not run before the declaration).
    fn peek_op(&mut self) -> Result<Option<Token>, PovError> {
        match self.raw_peek()? {
            t @ Some(Token { tok: Tok::Ident(_), .. }) => Ok(t),
            Some(Token { tok: Tok::Directive(_), .. }) => {
                // `#if (C) 1 #else 2 #end + 3`: the branch ends, and the expression goes on
                self.run_control_ends()?;
                match self.raw_peek()? {
                    Some(Token { tok: Tok::Directive(_), .. }) => self.raw_peek(),
                    _ => self.peek_op(),
                }
            }
            _ => self.peek(),
        }
    }

    /// An expression.
    pub(crate) fn expr(&mut self) -> Result<Value, PovError> {
        let loc = self.peek()?.map_or(self.end_loc.clone(), |t| t.loc);
        self.nested(&loc, Reader::expr_inner)
    }

    fn expr_inner(&mut self) -> Result<Value, PovError> {
        let c = self.or()?;
        if sym(&self.peek_op()?) == Some("?") {
            let loc = self.next()?.loc;
            let yes = self.expr()?;
            self.expect(":")?;
            let no = self.expr()?;
            let truth = c.truth().map_err(|m| self.fail(&loc, m))?;
            return Ok(if truth { yes } else { no });
        }
        Ok(c)
    }

    fn logic(&mut self, a: Value, b: Value, loc: &Loc, and: bool) -> Result<Value, PovError> {
        let (x, y) =
            (a.truth().map_err(|m| self.fail(loc, m))?, b.truth().map_err(|m| self.fail(loc, m))?);
        Ok(Value::Float(f64::from(u8::from(if and { x && y } else { x || y }))))
    }

    fn or(&mut self) -> Result<Value, PovError> {
        let mut a = self.and()?;
        while sym(&self.peek_op()?) == Some("|") {
            let loc = self.next()?.loc;
            let b = self.and()?;
            a = self.logic(a, b, &loc, false)?;
        }
        Ok(a)
    }

    fn and(&mut self) -> Result<Value, PovError> {
        let mut a = self.compare()?;
        while sym(&self.peek_op()?) == Some("&") {
            let loc = self.next()?.loc;
            let b = self.compare()?;
            a = self.logic(a, b, &loc, true)?;
        }
        Ok(a)
    }

    fn compare(&mut self) -> Result<Value, PovError> {
        let mut a = self.sum()?;
        loop {
            let op = match sym(&self.peek_op()?) {
                Some(s @ ("<=" | ">=" | "=" | "!=")) => s,
                // POV-Ray compares floats only: after a vector, `<` opens the next one
                // (`<1, 2> <3, 4>` in an array without its comma)
                Some(s @ ("<" | ">")) if self.in_vector == 0 && !matches!(a, Value::Vector(_)) => s,
                _ => return Ok(a),
            };
            let loc = self.next()?.loc;
            let b = self.sum()?;
            let (x, y) = (
                a.float().map_err(|m| self.fail(&loc, m))?,
                b.float().map_err(|m| self.fail(&loc, m))?,
            );
            let r = match op {
                "<" => x < y,
                "<=" => x <= y,
                "=" => x == y,
                "!=" => x != y,
                ">=" => x >= y,
                _ => x > y,
            };
            a = Value::Float(f64::from(u8::from(r)));
        }
    }

    fn sum(&mut self) -> Result<Value, PovError> {
        let mut a = self.product()?;
        loop {
            if matches!(a, Value::Block(_)) {
                // an object or texture takes no operator: a `-` or `+` after it begins the
                // next value (a macro's next argument, its comma left out)
                return Ok(a);
            }
            let op = match sym(&self.peek_op()?) {
                Some("+") => Op::Add,
                Some("-") => Op::Sub,
                _ => return Ok(a),
            };
            let loc = self.next()?.loc;
            let b = self.product()?;
            a = arith(op, &a, &b).map_err(|m| self.fail(&loc, m))?;
        }
    }

    fn product(&mut self) -> Result<Value, PovError> {
        let mut a = self.unary()?;
        loop {
            let op = match sym(&self.peek_op()?) {
                Some("*") => Op::Mul,
                Some("/") => Op::Div,
                _ => return Ok(a),
            };
            let loc = self.next()?.loc;
            let b = self.unary()?;
            a = arith(op, &a, &b).map_err(|m| self.fail(&loc, m))?;
        }
    }

    fn unary(&mut self) -> Result<Value, PovError> {
        match sym(&self.peek()?) {
            Some("-") => {
                let loc = self.next()?.loc;
                let a = self.nested(&loc, Reader::unary)?;
                arith(Op::Mul, &Value::Float(-1.0), &a).map_err(|m| self.fail(&loc, m))
            }
            Some("+") => {
                let loc = self.next()?.loc;
                self.nested(&loc, Reader::unary)
            }
            Some("!") => {
                let loc = self.next()?.loc;
                let a = self.nested(&loc, Reader::unary)?;
                let t = a.truth().map_err(|m| self.fail(&loc, m))?;
                Ok(Value::Float(f64::from(u8::from(!t))))
            }
            _ => self.postfix(),
        }
    }

    fn postfix(&mut self) -> Result<Value, PovError> {
        let mut a = self.primary()?;
        loop {
            if let Value::Array(arr) = &a {
                if sym(&self.peek_op()?) == Some("[") {
                    let arr = arr.clone();
                    let loc = self.peek()?.map_or(self.end_loc.clone(), |t| t.loc);
                    a = self.index_value(&arr, &loc)?;
                    continue;
                }
            }
            if sym(&self.peek_op()?) != Some(".") {
                break;
            }
            let loc = self.next()?.loc;
            let t = self.next()?;
            let Tok::Ident(word) = &t.tok else {
                return Err(self.fail(&t.loc, "expected a component name after `.`"));
            };
            a = self.component(&a, word, &loc)?;
        }
        Ok(a)
    }

    fn component(&self, a: &Value, word: &str, loc: &Loc) -> Result<Value, PovError> {
        let index = match word {
            "x" | "u" | "red" => 0,
            "y" | "v" | "green" => 1,
            "z" | "blue" => 2,
            "t" | "filter" => 3,
            "transmit" => 4,
            "gray" | "grey" => {
                // POV-Ray's grey of a colour: 0.297 red + 0.589 green + 0.114 blue (manual
                // 3.3.1.5.3, "Color operators").
                let c = a.color().map_err(|m| self.fail(loc, m))?;
                return Ok(Value::Float(0.297 * c[0] + 0.589 * c[1] + 0.114 * c[2]));
            }
            other => return Err(self.fail(loc, format!("unknown component `.{other}`"))),
        };
        let comps = match a {
            Value::Vector(v) => v.clone(),
            Value::Color(c) => c.to_vec(),
            other => {
                return Err(self.fail(
                    loc,
                    format!("`.{word}` needs a vector or colour, found {}", other.kind()),
                ))
            }
        };
        comps
            .get(index)
            .map(|c| Value::Float(*c))
            .ok_or_else(|| self.fail(loc, format!("this vector has no component `.{word}`")))
    }

    fn primary(&mut self) -> Result<Value, PovError> {
        let t = loop {
            match self.peek()? {
                Some(Token { tok: Tok::Directive(word), loc }) => self.directive(&word, &loc)?,
                _ => break self.next()?,
            }
        };
        match t.tok {
            Tok::Number(n) => Ok(Value::Float(n)),
            Tok::Str(s) => Ok(Value::Str(s)),
            Tok::Sym("(") => {
                let saved = std::mem::take(&mut self.in_vector);
                let v = self.expr();
                self.in_vector = saved;
                let v = v?;
                self.expect(")")?;
                Ok(v)
            }
            Tok::Sym("<") => {
                self.in_vector += 1;
                let v = self.vector_items();
                self.in_vector -= 1;
                let v = v?;
                // POV-Ray's vectors have 2 to 5 components; the coefficient lists of `quartic`
                // and `poly` (35 and up to 120) are written the same way
                if !(2..=MAX_COMPONENTS).contains(&v.len()) {
                    return Err(self.fail(
                        &t.loc,
                        format!("a vector has 2 to {MAX_COMPONENTS} components, found {}", v.len()),
                    ));
                }
                Ok(Value::Vector(v))
            }
            Tok::Ident(word) => self.word(&word, &t.loc),
            other => {
                Err(self.fail(&t.loc, format!("expected a value, found {}", describe(&other))))
            }
        }
    }

    fn vector_items(&mut self) -> Result<Vec<f64>, PovError> {
        let mut out = Vec::new();
        loop {
            let t = self.peek()?;
            let loc = t.as_ref().map_or(self.end_loc.clone(), |t| t.loc.clone());
            let f = self.expr()?.float().map_err(|m| self.fail(&loc, m))?;
            out.push(f);
            if self.eat(">")? {
                return Ok(out);
            }
            // POV-Ray reads `< -1 0 0 >` without commas too (woods.inc has one)
            if !self.eat(",")? && out.len() >= MAX_COMPONENTS {
                self.expect(",")?;
            }
            // and a comma before the `>`: `rgb <0.2, 0.1, 0.5,>`
            if self.eat(">")? {
                return Ok(out);
            }
        }
    }

    fn word(&mut self, word: &str, loc: &Loc) -> Result<Value, PovError> {
        if let Some(v) = self.lookup(word).cloned() {
            if let Value::Function(func) = &v {
                if sym(&self.peek()?) == Some("(") {
                    return self.call_function(word, func, loc);
                }
            }
            return Ok(v);
        }
        let f = |x: f64| Ok(Value::Float(x));
        let vector = |c: &[f64]| Ok(Value::Vector(c.to_vec()));
        let (width, height) = self.opts.image_size();
        match word {
            "image_width" => f(f64::from(width)),
            "image_height" => f(f64::from(height)),
            // a single frame, not an animation (POV-Ray's defaults)
            "clock_on" | "initial_clock" | "frame_number" | "initial_frame" | "final_frame" => {
                f(0.0)
            }
            "final_clock" => f(1.0),
            "array" => self.array_value(loc),
            "function" => self.function_value(loc),
            "seed" => self.seed(loc),
            "rand" => self.rand(loc),
            "dimensions" | "dimension_size" => self.array_function(word, loc),
            "min_extent" | "max_extent" => self.extent(word, loc),
            "trace" => self.trace(loc),
            "inside" => self.inside(loc),
            "defined" => {
                // `defined(NAME)`: whether NAME is declared (a file's identifier is undefined
                // at its end)
                // the name is read raw: a macro's name is not a call here
                self.expect("(")?;
                let name = self.raw_name()?;
                self.expect(")")?;
                f(f64::from(u8::from(self.is_value(&name) || self.macros.contains_key(&name))))
            }
            "pi" => f(std::f64::consts::PI),
            "tau" => f(std::f64::consts::TAU),
            "clock" => f(self.opts.clock),
            "clock_delta" => f(0.0),
            "version" => f(3.7),
            "true" | "yes" | "on" => f(1.0),
            "false" | "no" | "off" => f(0.0),
            "x" => vector(&[1.0, 0.0, 0.0]),
            "y" => vector(&[0.0, 1.0, 0.0]),
            "z" => vector(&[0.0, 0.0, 1.0]),
            "t" => vector(&[0.0, 0.0, 0.0, 1.0]),
            "u" => vector(&[1.0, 0.0]),
            "v" => vector(&[0.0, 1.0]),
            "rgb" | "rgbf" | "rgbt" | "rgbft" | "srgb" | "srgbf" | "srgbt" | "srgbft" => {
                let a = self.sum()?;
                self.rgb(word, &a, loc)
            }
            "color" | "colour" => self.color_body(loc),
            w if is_function(w) => self.call(w, loc),
            other => Err(self.fail(loc, format!("undeclared identifier `{other}`"))),
        }
    }

    /// `rgb`, `rgbf`, `rgbt`, `rgbft` (and the `srgb` forms, whose red, green and blue are
    /// sRGB-encoded and decoded here by the sRGB transfer function, IEC 61966-2-1) applied to
    /// a float (promoted to every named component) or a vector.
    fn rgb(&self, word: &str, a: &Value, loc: &Loc) -> Result<Value, PovError> {
        let spec = word.trim_start_matches('s');
        let slots: &[usize] = match spec {
            "rgb" => &[0, 1, 2],
            "rgbf" => &[0, 1, 2, 3],
            "rgbt" => &[0, 1, 2, 4],
            _ => &[0, 1, 2, 3, 4],
        };
        let comps = match a {
            Value::Float(x) => vec![*x; slots.len()],
            other => other.components().map_err(|m| self.fail(loc, m))?,
        };
        let mut c = [0.0; 5];
        for (i, slot) in slots.iter().enumerate() {
            c[*slot] = comps.get(i).copied().unwrap_or(0.0);
        }
        if word.starts_with('s') {
            for v in c.iter_mut().take(3) {
                *v = if *v <= 0.04045 { *v / 12.92 } else { ((*v + 0.055) / 1.055).powf(2.4) };
            }
        }
        Ok(Value::Color(c))
    }

    /// After `color`: component words (`red 1 green 0.5`) or a colour expression, which
    /// component words may then amend (`color Red filter 0.5`).
    fn color_body(&mut self, loc: &Loc) -> Result<Value, PovError> {
        let mut c = [0.0; 5];
        let starts_with_word = matches!(
            self.peek()?,
            Some(Token { tok: Tok::Ident(ref w), .. }) if color_slot(w).is_some()
        );
        if !starts_with_word {
            let a = self.sum()?;
            c = a.color().map_err(|m| self.fail(loc, m))?;
        }
        while let Some(Token { tok: Tok::Ident(w), loc: at }) = self.peek()? {
            let Some(slot) = color_slot(&w) else { break };
            self.advance();
            let v = self.sum()?.float().map_err(|m| self.fail(&at, m))?;
            match slot {
                5 => c[..3].fill(v),
                s => c[s] = v,
            }
        }
        Ok(Value::Color(c))
    }

    pub(crate) fn args(&mut self) -> Result<Vec<(Value, Loc)>, PovError> {
        self.expect("(")?;
        let saved = std::mem::take(&mut self.in_vector);
        let mut out = Vec::new();
        let r = (|| {
            if self.eat(")")? {
                return Ok(());
            }
            loop {
                let loc = self.peek()?.map_or(self.end_loc.clone(), |t| t.loc);
                out.push((self.expr()?, loc));
                if self.eat(")")? {
                    return Ok(());
                }
                self.expect(",")?;
            }
        })();
        self.in_vector = saved;
        r.map(|()| out)
    }

    fn call(&mut self, name: &str, loc: &Loc) -> Result<Value, PovError> {
        let args = self.args()?;
        if name == "vturbulence" && !self.turbulence_warned {
            self.turbulence_warned = true;
            self.warn(
                loc,
                "vturbulence is Sahne's own noise, not POV-Ray's: what it places differs",
            );
        }
        let r = crate::functions::call(name, &args);
        let v = r.map_err(|m| self.fail(loc, format!("{name}: {m}")))?;
        let finite = match &v {
            Value::Float(x) => x.is_finite(),
            Value::Vector(c) => c.iter().all(|x| x.is_finite()),
            _ => true,
        };
        if !finite {
            return Err(self.fail(loc, format!("{name}: the result is not a finite number")));
        }
        Ok(v)
    }
}

/// The colour component a word of `color red 1 ...` sets (5: `gray`, all three).
fn color_slot(word: &str) -> Option<usize> {
    match word {
        "red" => Some(0),
        "green" => Some(1),
        "blue" => Some(2),
        "filter" => Some(3),
        "transmit" => Some(4),
        "gray" | "grey" => Some(5),
        _ => None,
    }
}

#[cfg(test)]
#[path = "expr_tests.rs"]
mod tests;
