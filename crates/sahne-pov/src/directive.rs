//! Directives (POV-Ray 3.7 manual, section 3.3.2, "Language directives"): `#declare #local
//! #undef #if #elseif #else #ifdef #ifndef #while #for #switch #case #range #break #end #macro
//! #include #version #debug #warning #error`, and `#default` (read, not applied: a warning).
//!
//! They are run as the reader meets them. A false branch is skipped token by token, counting
//! the nesting of `#if #ifdef #ifndef #while #for #switch #macro` against `#end`. A loop
//! remembers where its body starts in its frame and goes back there at its `#end`; every pass
//! counts against [`MAX_LOOP_STEPS`]. `#case` and `#range` fall through to the next case until
//! a `#break`, as in POV-Ray.

use std::rc::Rc;

use crate::error::{Loc, PovError};
use crate::lexer::{Tok, Token};
use crate::reader::{describe, Ctl, Macro, Reader, MAX_LOOP_STEPS};
use crate::value::Value;

const OPENERS: [&str; 7] = ["if", "ifdef", "ifndef", "while", "for", "switch", "macro"];

impl Reader<'_> {
    /// Runs the directive `#word` at `loc` (the reader stands on its token).
    pub(crate) fn directive(&mut self, word: &str, loc: &Loc) -> Result<(), PovError> {
        self.settle();
        let at = self.frames.last().map_or(0, |f| f.pos);
        self.advance();
        match word {
            "declare" | "local" => self.declare(word == "local", loc),
            "undef" => {
                let name = self.raw_name()?;
                for s in self.scopes.iter_mut().rev() {
                    if s.remove(&name).is_some() {
                        break;
                    }
                }
                self.macros.remove(&name);
                Ok(())
            }
            "if" => {
                let c = self.condition(loc)?;
                self.branch(c, loc)
            }
            "ifdef" | "ifndef" => {
                self.expect("(")?;
                let name = self.raw_name()?;
                let defined = match self.lookup(&name).cloned() {
                    Some(Value::Array(a))
                        if matches!(self.raw_peek()?, Some(Token { tok: Tok::Sym("["), .. })) =>
                    {
                        self.element_defined(&a, loc)?
                    }
                    Some(_) => true,
                    None => self.macros.contains_key(&name),
                };
                self.expect(")")?;
                self.branch(defined == (word == "ifdef"), loc)
            }
            "elseif" | "else" => match self.top_ctl() {
                Some(Ctl::If(_)) => {
                    self.skip_to_end(1, loc)?;
                    self.pop_ctl();
                    Ok(())
                }
                Some(Ctl::Switch(_)) if word == "else" => Ok(()),
                _ => Err(self.fail(loc, format!("`#{word}` without `#if`"))),
            },
            "while" => {
                let c = self.condition(loc)?;
                if c {
                    self.push_ctl(Ctl::While { at, loc: loc.clone() });
                    Ok(())
                } else {
                    self.skip_to_end(1, loc)
                }
            }
            "for" => self.for_loop(loc),
            "switch" => self.switch(loc),
            "case" | "range" => match self.top_ctl() {
                // Falling through from the case above: read and ignore the label.
                Some(Ctl::Switch(_)) => {
                    self.directive_value()?;
                    Ok(())
                }
                _ => Err(self.fail(loc, format!("`#{word}` outside `#switch`"))),
            },
            "break" => self.break_out(loc),
            "end" => self.end(loc),
            "macro" => self.define_macro(loc),
            "include" => {
                let t = self.next()?;
                let Tok::Str(name) = t.tok else {
                    return Err(self.fail(&t.loc, "`#include` needs a file name in quotes"));
                };
                self.include(&name, loc)
            }
            "version" => {
                self.expr()?.float().map_err(|m| self.fail(loc, m))?;
                self.eat(";")?;
                Ok(())
            }
            "debug" | "warning" | "error" => {
                let v = self.expr()?;
                let Value::Str(text) = v else {
                    return Err(
                        self.fail(loc, format!("`#{word}` needs a string, found {}", v.kind()))
                    );
                };
                match word {
                    "debug" => self.messages.push(text),
                    "warning" => self.warn(loc, text),
                    _ => return Err(self.fail(loc, text)),
                }
                Ok(())
            }
            "default" => {
                // handed to the scene as an item (see `pending`), in its place among the objects
                self.expect("{")?;
                let b = self.block_body("#default".into(), loc.clone())?;
                self.pending.push((Rc::new(b), self.nesting));
                Ok(())
            }
            "fopen" => self.fopen(loc),
            "fclose" => self.fclose(),
            "write" => self.fwrite(loc),
            "read" => self.fread(loc),
            other => Err(self.fail(loc, format!("unknown or unsupported directive `#{other}`"))),
        }
    }

    /// A name right after a directive, never expanded as a macro call.
    pub(crate) fn raw_name(&mut self) -> Result<String, PovError> {
        match self.raw_peek()? {
            Some(Token { tok: Tok::Ident(w), .. }) => {
                self.advance();
                Ok(w)
            }
            Some(t) => {
                Err(self.fail(&t.loc, format!("expected a name, found {}", describe(&t.tok))))
            }
            None => Err(self.fail(&self.end_loc.clone(), "expected a name")),
        }
    }

    fn declare(&mut self, local: bool, loc: &Loc) -> Result<(), PovError> {
        let mut name = self.raw_name()?;
        if name == "deprecated" {
            // `#declare deprecated [once] "message" NAME = ..`: the message is for POV-Ray's
            // users of NAME; the declaration is an ordinary one
            if matches!(self.raw_peek()?, Some(Token { tok: Tok::Ident(ref w), .. }) if w == "once")
            {
                self.advance();
            }
            if matches!(self.raw_peek()?, Some(Token { tok: Tok::Str(_), .. })) {
                self.advance();
            }
            name = self.raw_name()?;
        }
        if matches!(self.raw_peek()?, Some(Token { tok: Tok::Sym("["), .. })) {
            return self.assign_element(&name, loc);
        }
        self.expect("=")?;
        // the scopes and frames open here: a macro whose value this is may still be open when
        // the value has been read (`Q;` then its `#end`), and its scope is not this one
        let (scopes, frames) = (self.scopes.len(), self.frames.len());
        // a declared value may compare without parentheses (`#declare B = A < 2;`)
        let saved = std::mem::take(&mut self.in_vector);
        let v = self.value();
        self.in_vector = saved;
        let mut v = v?;
        if let Value::Block(first) = &v {
            if first.kind == "texture" {
                // a layered texture, `texture { .. } texture { .. }`: the layers above the
                // first are kept as `texture layer` blocks inside it (the scene warns of them
                // where the texture is used)
                let mut layered = (**first).clone();
                while matches!(self.raw_peek()?, Some(Token { tok: Tok::Ident(ref w), .. }) if w == "texture")
                    && matches!(self.raw_peek2(), Some(Token { tok: Tok::Sym("{"), .. }))
                {
                    let at = self.next()?.loc;
                    self.expect("{")?;
                    let layer = self.block_body("texture layer".into(), at)?;
                    layered.items.push(crate::block::Item::Block(Rc::new(layer)));
                }
                v = Value::Block(Rc::new(layered));
            }
        }
        // the `;` is looked for among the raw tokens: a macro called on the next line must not
        // run before the identifier is declared (`#declare C = "" M(C)`)
        if matches!(self.raw_peek()?, Some(Token { tok: Tok::Sym(";"), .. })) {
            self.advance();
        }
        if !local && self.assign_through_reference_in(frames, &name, &v) {
            return Ok(());
        }
        // (a file that ended with the value may have closed its frame and scope meanwhile)
        let scope = if local { scopes.min(self.scopes.len()) - 1 } else { 0 };
        self.scopes[scope].insert(name, v);
        Ok(())
    }

    /// `#declare P = v` where P is a parameter of the macro being read that was passed a bare
    /// identifier: sets the parameter and the caller's identifier (POV-Ray's by-reference
    /// parameters), and on up while that identifier is itself such a parameter of its macro
    /// (an array passed down through macros, sorted in the innermost). False when P is no such
    /// parameter.
    pub(crate) fn assign_through_reference(&mut self, name: &str, v: &Value) -> bool {
        self.assign_through_reference_in(self.frames.len(), name, v)
    }

    /// As [`Reader::assign_through_reference`], for the macros among the first `frames`
    /// frames (those open where the assignment began).
    fn assign_through_reference_in(&mut self, frames: usize, name: &str, v: &Value) -> bool {
        // the innermost macro's frame, and its scope (frame i has scope i)
        let Some((fi, caller)) =
            self.frames[..frames.min(self.frames.len())].iter().enumerate().rev().find_map(
                |(i, f)| match f.kind {
                    crate::reader::FrameKind::Macro { .. } if !f.fence => {
                        Some((i, f.refs.iter().find(|(p, _)| p == name).map(|(_, c)| c.clone())))
                    }
                    _ => None,
                },
            )
        else {
            return false;
        };
        let Some(caller) = caller else { return false };
        if fi >= self.scopes.len() {
            return false;
        }
        self.scopes[fi].insert(name.to_string(), v.clone());
        let (mut fi, mut caller) = (fi, caller);
        loop {
            let target = (0..fi).rev().find(|&i| self.scopes[i].contains_key(&caller)).unwrap_or(0);
            self.scopes[target].insert(caller.clone(), v.clone());
            let up = match self.frames.get(target) {
                Some(f) if matches!(f.kind, crate::reader::FrameKind::Macro { .. }) && !f.fence => {
                    f.refs.iter().find(|(p, _)| *p == caller).map(|(_, c)| c.clone())
                }
                _ => None,
            };
            match up {
                Some(c) if target > 0 => (fi, caller) = (target, c),
                _ => return true,
            }
        }
    }

    fn condition(&mut self, loc: &Loc) -> Result<bool, PovError> {
        let v = self.directive_value()?;
        v.truth().map_err(|m| self.fail(loc, m))
    }

    /// The value a directive takes (`#if (..)`, `#while (..)`, `#switch (..)`, `#case (..)`):
    /// in parentheses it ends at the `)`, and nothing after it is looked at: the expression
    /// reader's look for an operator would otherwise expand a macro call that follows (in the
    /// branch's body) before the directive has opened its branch.
    fn directive_value(&mut self) -> Result<Value, PovError> {
        let saved = std::mem::take(&mut self.in_vector);
        let parens = matches!(self.raw_peek()?, Some(Token { tok: Tok::Sym("("), .. }));
        let v = (|| {
            if parens {
                self.expect("(")?;
            }
            let v = self.expr()?;
            if parens {
                self.expect(")")?;
            }
            Ok(v)
        })();
        self.in_vector = saved;
        v
    }

    fn top_ctl(&self) -> Option<&Ctl> {
        self.frames.last().and_then(|f| f.ctl.last())
    }

    fn push_ctl(&mut self, c: Ctl) {
        if let Some(f) = self.frames.last_mut() {
            f.ctl.push(c);
        }
    }

    fn pop_ctl(&mut self) -> Option<Ctl> {
        self.frames.last_mut().and_then(|f| f.ctl.pop())
    }

    /// After an `#if` or `#ifdef` whose condition is `cond`: reads on, or skips to the branch
    /// that holds.
    fn branch(&mut self, mut cond: bool, loc: &Loc) -> Result<(), PovError> {
        loop {
            if cond {
                self.push_ctl(Ctl::If(loc.clone()));
                return Ok(());
            }
            match self.skip_to(&["else", "elseif", "end"], loc)?.as_str() {
                "else" => cond = true,
                "elseif" => cond = self.condition(loc)?,
                _ => return Ok(()),
            }
        }
    }

    /// Skips raw tokens of the top frame to the next of `stops` at this nesting level and
    /// takes it; returns its word.
    fn skip_to(&mut self, stops: &[&str], open: &Loc) -> Result<String, PovError> {
        let mut depth = 0usize;
        loop {
            let frame =
                self.frames.last_mut().ok_or_else(|| PovError::new(open.clone(), "no input"))?;
            let Some(t) = frame.tokens.get(frame.pos) else {
                return Err(self.fail(open, "this directive has no `#end`"));
            };
            frame.pos += 1;
            if let Tok::Directive(w) = &t.tok {
                if depth == 0 && stops.contains(&w.as_str()) {
                    return Ok(w.clone());
                }
                if OPENERS.contains(&w.as_str()) {
                    depth += 1;
                } else if w == "end" {
                    depth = depth.saturating_sub(1);
                }
            }
        }
    }

    /// Skips past `levels` unmatched `#end`s.
    fn skip_to_end(&mut self, levels: usize, open: &Loc) -> Result<(), PovError> {
        for _ in 0..levels {
            self.skip_to(&["end"], open)?;
        }
        Ok(())
    }

    /// Counts one step of work that input can repeat (a loop's turn, a macro call, an
    /// include): past the limit the reading stops with an error, so that no input runs for
    /// ever (a macro that calls itself twice would otherwise take 2^depth calls).
    pub(crate) fn step(&mut self, loc: &Loc) -> Result<(), PovError> {
        self.steps += 1;
        let most = match self.opts.max_loop_steps {
            0 => MAX_LOOP_STEPS,
            n => n,
        };
        if self.steps > most {
            return Err(self
                .fail(loc, format!("loops, macro calls and includes ran more than {most} steps")));
        }
        Ok(())
    }

    fn for_loop(&mut self, loc: &Loc) -> Result<(), PovError> {
        self.expect("(")?;
        let var = self.raw_name()?;
        self.expect(",")?;
        let start = self.expr()?.float().map_err(|m| self.fail(loc, m))?;
        self.expect(",")?;
        let end = self.expr()?.float().map_err(|m| self.fail(loc, m))?;
        let step =
            if self.eat(",")? { self.expr()?.float().map_err(|m| self.fail(loc, m))? } else { 1.0 };
        self.expect(")")?;
        if step == 0.0 {
            return Err(self.fail(loc, "`#for` with a step of 0 never ends"));
        }
        let scope = self.scopes.len() - 1;
        self.scopes[scope].insert(var.clone(), Value::Float(start));
        if (step > 0.0 && start > end) || (step < 0.0 && start < end) {
            return self.skip_to_end(1, loc);
        }
        let body = self.frames.last().map_or(0, |f| f.pos);
        self.push_ctl(Ctl::For { var, end, step, body, loc: loc.clone() });
        Ok(())
    }

    fn switch(&mut self, loc: &Loc) -> Result<(), PovError> {
        let v = self.directive_value()?.float().map_err(|m| self.fail(loc, m))?;
        loop {
            match self.skip_to(&["case", "range", "else", "end"], loc)?.as_str() {
                "case" => {
                    let c = self.directive_value()?.float().map_err(|m| self.fail(loc, m))?;
                    if c == v {
                        break;
                    }
                }
                "range" => {
                    self.expect("(")?;
                    let lo = self.expr()?.float().map_err(|m| self.fail(loc, m))?;
                    self.expect(",")?;
                    let hi = self.expr()?.float().map_err(|m| self.fail(loc, m))?;
                    self.expect(")")?;
                    if lo <= v && v <= hi {
                        break;
                    }
                }
                "else" => break,
                _ => return Ok(()),
            }
        }
        self.push_ctl(Ctl::Switch(loc.clone()));
        Ok(())
    }

    fn break_out(&mut self, loc: &Loc) -> Result<(), PovError> {
        let mut levels = 0;
        loop {
            match self.pop_ctl() {
                Some(Ctl::If(_)) => levels += 1,
                Some(_) => return self.skip_to_end(levels + 1, loc),
                None => return Err(self.fail(loc, "`#break` outside `#switch` or a loop")),
            }
        }
    }

    fn end(&mut self, loc: &Loc) -> Result<(), PovError> {
        match self.pop_ctl() {
            None => Err(self.fail(loc, "`#end` without an opening directive")),
            Some(Ctl::If(_) | Ctl::Switch(_)) => Ok(()),
            Some(Ctl::While { at, .. }) => {
                self.step(loc)?;
                if let Some(f) = self.frames.last_mut() {
                    f.pos = at;
                }
                Ok(())
            }
            Some(Ctl::For { var, end, step, body, loc: open }) => {
                self.step(loc)?;
                let scope = self.scopes.len() - 1;
                let i = match self.scopes[scope].get(&var) {
                    Some(Value::Float(i)) => *i + step,
                    _ => {
                        return Err(self
                            .fail(loc, format!("the loop variable `{var}` is no longer a float")))
                    }
                };
                self.scopes[scope].insert(var.clone(), Value::Float(i));
                if (step > 0.0 && i <= end) || (step < 0.0 && i >= end) {
                    if let Some(f) = self.frames.last_mut() {
                        f.pos = body;
                    }
                    self.push_ctl(Ctl::For { var, end, step, body, loc: open });
                }
                Ok(())
            }
        }
    }

    fn define_macro(&mut self, loc: &Loc) -> Result<(), PovError> {
        let name = self.raw_name()?;
        self.expect("(")?;
        let mut params = Vec::new();
        let mut required = 0;
        // a trailing comma before `)` is allowed, as in POV-Ray (shapes3.inc has one)
        while !self.eat(")")? {
            let mut name = self.raw_name()?;
            if name == "optional" {
                name = self.raw_name()?;
            } else {
                required = params.len() + 1;
            }
            params.push(name);
            // POV-Ray also takes parameters without a comma between (shapes3.inc has them)
            self.eat(",")?;
        }
        let start = self.frames.last().map_or(0, |f| f.pos);
        self.skip_to(&["end"], loc)?;
        let frame = self.frames.last().ok_or_else(|| self.fail(loc, "no input"))?;
        let body: Vec<Token> = frame.tokens[start..frame.pos - 1].to_vec();
        self.macros.insert(
            name,
            Rc::new(Macro { params, required, body: Rc::new(body), loc: loc.clone() }),
        );
        Ok(())
    }
}

#[cfg(test)]
#[path = "directive_tests.rs"]
mod tests;
