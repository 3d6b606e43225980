//! Blocks (`sphere { .. }`, `pigment { .. }`, `camera { .. }` ...) kept as a small tree: the
//! reader does not know what a block means, [`crate::scene`] does. Inside a block, a word
//! followed by `{` opens a nested block; an identifier holding a block stands for a copy of
//! it; a word that begins an expression, a number, a string, `<`, `(` or a sign begins a value;
//! any other word is a keyword; commas and semicolons only separate.

use std::rc::Rc;

use crate::error::{Loc, PovError};
use crate::expr::starts_expression;
use crate::lexer::{Tok, Token};
use crate::reader::{describe, Reader};
use crate::value::Value;

/// A block: its keyword, where it starts, and what it holds in order.
#[derive(Clone, Debug, PartialEq)]
pub struct Block {
    /// The word before `{` (`"scene"` for the file itself; `"["` for an entry of a map,
    /// `[0.5 color Red]`).
    pub kind: String,
    /// Where the word is.
    pub loc: Loc,
    /// What the block holds.
    pub items: Vec<Item>,
    /// How deep values nest in it: 1 for a block holding no block or array (see
    /// [`MAX_VALUE_DEPTH`]).
    pub depth: u32,
}

/// Deepest nesting of blocks and arrays in one value, through declared identifiers (`#declare
/// A = union { object { A } }` in a loop nests without bound): deeper is an error, not a
/// stack overflow when the value is dropped or converted.
pub const MAX_VALUE_DEPTH: u32 = 200;

/// One thing in a block.
#[derive(Clone, Debug, PartialEq)]
pub enum Item {
    /// A keyword, such as `translate` or `phong`.
    Word(String, Loc),
    /// A value, evaluated where it was read.
    Value(Value, Loc),
    /// A nested block (or a copy of a declared one).
    Block(Rc<Block>),
}

impl Item {
    /// How deep blocks and arrays nest in it (0 for a word or a plain value).
    pub fn depth(&self) -> u32 {
        match self {
            Item::Word(..) => 0,
            Item::Value(v, _) => v.depth(),
            Item::Block(b) => b.depth,
        }
    }

    /// Where the item was read.
    pub fn loc(&self) -> Loc {
        match self {
            Item::Word(_, l) | Item::Value(_, l) => l.clone(),
            Item::Block(b) => b.loc.clone(),
        }
    }
}

impl Reader<'_> {
    /// A value after `#declare X =` or as a macro argument: a block when a word and `{`
    /// follow, else an expression.
    pub(crate) fn value(&mut self) -> Result<Value, PovError> {
        // directives first: `#declare T = #if (C) union { .. } #else merge { .. } #end`
        if let Some(Token { tok: Tok::Ident(word), loc }) = self.peek_item()? {
            if !self.is_value(&word)
                && word != "function"
                && matches!(self.raw_peek2(), Some(Token { tok: Tok::Sym("{"), .. }))
            {
                self.advance();
                self.advance();
                let b = self.block_body(word, loc)?;
                return Ok(Value::Block(Rc::new(b)));
            }
        }
        self.expr()
    }

    /// The items of a block whose `{` has been read, through its `}`.
    pub(crate) fn block_body(&mut self, kind: String, loc: Loc) -> Result<Block, PovError> {
        self.block_until(&kind, loc, "}")
    }

    /// The items up to `close` (`}` of a block, `]` of a map entry).
    fn block_until(&mut self, kind: &str, loc: Loc, close: &str) -> Result<Block, PovError> {
        // in a block `<` starts a vector, even in a block that is a declared value
        let saved = std::mem::replace(&mut self.in_vector, 1);
        let b = self.nested(&loc.clone(), |r| r.block_items(kind, loc, close));
        self.in_vector = saved;
        b
    }

    fn block_items(&mut self, kind: &str, loc: Loc, close: &str) -> Result<Block, PovError> {
        let mut items = Vec::new();
        loop {
            match self.item()? {
                Some(i) => items.push(i),
                None => {
                    if self.eat(close)? {
                        let depth = 1 + items.iter().map(Item::depth).max().unwrap_or(0);
                        if depth > MAX_VALUE_DEPTH {
                            return Err(self.fail(
                                &loc,
                                format!("blocks nested deeper than {MAX_VALUE_DEPTH} (through declared identifiers)"),
                            ));
                        }
                        return Ok(Block { kind: kind.to_string(), loc, items, depth });
                    }
                    let what = self.peek_item()?;
                    let open = if close == "]" { "[" } else { "{" };
                    return Err(match what {
                        None => {
                            self.fail(&loc, format!("`{kind} {open}` has no closing `{close}`"))
                        }
                        Some(t) => self.fail(&t.loc, format!("unexpected {}", describe(&t.tok))),
                    });
                }
            }
        }
    }

    /// The items of the scene file, through its end.
    pub(crate) fn scene_items(&mut self) -> Result<Vec<Item>, PovError> {
        let mut items = Vec::new();
        loop {
            match self.item()? {
                Some(i) => items.push(i),
                None => match self.peek_item()? {
                    None => return Ok(items),
                    Some(t) => return Err(self.fail(&t.loc, "unexpected `}`")),
                },
            }
        }
    }

    /// The next item, or `None` at a `}` or the end (neither taken).
    fn item(&mut self) -> Result<Option<Item>, PovError> {
        loop {
            let next = self.peek_item()?;
            if let Some(i) = self.pending.iter().position(|(_, at)| *at == self.nesting) {
                return Ok(Some(Item::Block(self.pending.remove(i).0)));
            }
            let Some(t) = next else {
                return Ok(None);
            };
            match &t.tok {
                Tok::Sym("}" | "]") => return Ok(None),
                Tok::Sym("[") => {
                    // an entry of a map: `[0.5 color Red]`, `[0.2, 0.4 ..]`, `[1 Texture]`
                    self.advance();
                    let b = self.block_until("[", t.loc.clone(), "]")?;
                    return Ok(Some(Item::Block(Rc::new(b))));
                }
                Tok::Sym("," | ";") => {
                    self.advance();
                }
                Tok::Ident(word) => {
                    if let Some(Value::Block(b)) = self.lookup(word) {
                        let b = b.clone();
                        self.advance();
                        return Ok(Some(Item::Block(b)));
                    }
                    if !self.is_value(word)
                        && word != "function"
                        && matches!(self.raw_peek2(), Some(Token { tok: Tok::Sym("{"), .. }))
                    {
                        self.advance();
                        self.advance();
                        let b = self.block_body(word.clone(), t.loc.clone())?;
                        return Ok(Some(Item::Block(Rc::new(b))));
                    }
                    if self.is_value(word) || starts_expression(word) {
                        return Ok(Some(match self.expr()? {
                            // an array's element holding an object
                            Value::Block(b) => Item::Block(b),
                            v => Item::Value(v, t.loc),
                        }));
                    }
                    self.advance();
                    return Ok(Some(Item::Word(word.clone(), t.loc)));
                }
                Tok::Number(_) | Tok::Str(_) | Tok::Sym("<" | "(" | "-" | "+" | "!") => {
                    let v = self.expr()?;
                    return Ok(Some(Item::Value(v, t.loc)));
                }
                other => {
                    let msg = format!("unexpected {}", crate::reader::describe(other));
                    return Err(self.fail(&t.loc, msg));
                }
            }
        }
    }
}
