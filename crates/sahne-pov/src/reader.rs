//! The reader's state: the stack of token frames (the scene, included files, macro bodies),
//! the identifier scopes, and the limits that keep any input from hanging or overflowing.
//!
//! Directives are interpreted as they are met (the `directive` module); expressions are
//! evaluated at once (the `expr` module); blocks are kept as a small tree ([`crate::block`]).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::rc::Rc;

use crate::error::{Loc, PovError, Warning};
use crate::lexer::{lex, Tok, Token};
use crate::value::Value;

/// The folder of a Debian POV-Ray 3.7's standard include files, searched last when present.
pub const SYSTEM_INCLUDE_DIR: &str = "/usr/share/povray-3.7/include";

/// Deepest nesting of `#include` files.
pub const MAX_INCLUDE_DEPTH: usize = 32;
/// Deepest nesting of macro calls (recursion included).
pub const MAX_MACRO_DEPTH: usize = 200;
/// Deepest nesting of blocks and expressions together (`sphere { pigment { ..`, `((..`,
/// `f(g(..`): deeper input is an error, not a stack overflow.
pub const MAX_NESTING: u32 = 128;
/// Most loop iterations (`#while`, `#for`) in one reading, all loops together.
pub const MAX_LOOP_STEPS: u64 = 1_000_000;

/// Where the reader finds files: the scene's includes.
pub trait Loader {
    /// The text of the file at `path`, or `None` when there is none.
    fn load(&self, path: &Path) -> Option<String>;

    /// The bytes of the file at `path` (a `text` object's TrueType font), or `None` when there
    /// is none; by default there are none.
    fn load_bytes(&self, path: &Path) -> Option<Vec<u8>> {
        let _ = path;
        None
    }
}

/// Files from the file system.
pub struct FsLoader;

impl Loader for FsLoader {
    fn load_bytes(&self, path: &Path) -> Option<Vec<u8>> {
        path.is_file().then(|| std::fs::read(path).ok()).flatten()
    }

    fn load(&self, path: &Path) -> Option<String> {
        if !path.is_file() {
            return None;
        }
        let bytes = std::fs::read(path).ok()?;
        // many scenes and includes are Latin-1 (makegrass.inc is): a byte that is not UTF-8
        // is read as the Latin-1 character of its value
        Some(match String::from_utf8(bytes) {
            Ok(s) => s,
            Err(e) => e.into_bytes().into_iter().map(char::from).collect(),
        })
    }
}

/// Files from memory, by path (for tests and the browser).
#[derive(Default)]
pub struct MemoryLoader(pub BTreeMap<PathBuf, String>);

impl Loader for MemoryLoader {
    fn load(&self, path: &Path) -> Option<String> {
        self.0.get(path).cloned()
    }
}

/// How to read: the include folders (POV-Ray's `+L`) and the value of `clock`.
#[derive(Clone, Debug, Default)]
pub struct Options {
    /// Searched in order after the including file's folder.
    pub include_dirs: Vec<PathBuf>,
    /// Whether to search [`SYSTEM_INCLUDE_DIR`] last (default false here; the CLI sets it).
    pub system_includes: bool,
    /// The value of `clock`, default 0.
    pub clock: f64,
    /// Most loop iterations; 0 (the default) means [`MAX_LOOP_STEPS`].
    pub max_loop_steps: u64,
    /// The picture's size in pixels, as `image_width` and `image_height` read it; `None`
    /// means POV-Ray's default, 800 x 600.
    pub image_size: Option<(u32, u32)>,
}

impl Options {
    /// `image_width` and `image_height`.
    pub fn image_size(&self) -> (u32, u32) {
        self.image_size.unwrap_or((800, 600))
    }
}

/// A user macro: its parameters and body.
#[derive(Debug)]
pub(crate) struct Macro {
    pub params: Vec<String>,
    /// How many of the first parameters must be given (the rest are `optional`).
    pub required: usize,
    pub body: Rc<Vec<Token>>,
    pub loc: Loc,
}

/// An open `#if`, loop or `#switch` in a frame.
#[derive(Debug)]
pub(crate) enum Ctl {
    If(Loc),
    While { at: usize, loc: Loc },
    For { var: String, end: f64, step: f64, body: usize, loc: Loc },
    Switch(Loc),
}

impl Ctl {
    pub fn loc(&self) -> &Loc {
        match self {
            Ctl::If(l) | Ctl::Switch(l) => l,
            Ctl::While { loc, .. } | Ctl::For { loc, .. } => loc,
        }
    }
}

#[derive(Debug)]
pub(crate) enum FrameKind {
    File { dir: PathBuf, included_at: Option<Loc>, name: Rc<str> },
    Macro { name: String, called_at: Loc },
}

/// A stream of tokens being read.
#[derive(Debug)]
pub(crate) struct Frame {
    pub tokens: Rc<Vec<Token>>,
    pub pos: usize,
    pub kind: FrameKind,
    pub ctl: Vec<Ctl>,
    /// A function's body: reading stops at its end instead of going on in the caller.
    pub fence: bool,
    /// A macro's parameters passed a bare identifier, with that identifier: POV-Ray passes
    /// those by reference, so `#declare Param = ..` in the macro sets the caller's too.
    pub refs: Vec<(String, String)>,
}

/// The reader of one scene.
pub struct Reader<'a> {
    pub(crate) frames: Vec<Frame>,
    /// Innermost last; `[0]` holds `#declare`d identifiers.
    pub(crate) scopes: Vec<BTreeMap<String, Value>>,
    pub(crate) macros: BTreeMap<String, Rc<Macro>>,
    pub(crate) opts: &'a Options,
    pub(crate) loader: &'a dyn Loader,
    pub(crate) warnings: Vec<Warning>,
    pub(crate) messages: Vec<String>,
    pub(crate) steps: u64,
    pub(crate) end_loc: Loc,
    /// Nesting of `<..>` without parentheses between, plus one outside every parenthesis:
    /// `<` and `>` are comparisons only where this is 0: inside parentheses, function
    /// arguments and bodies, directives' conditions and `#declare`d values. In a block
    /// `8 <0, 1, 2>` is a number and a vector (bezier.pov) and `<0, 0> <1, 0>` two vectors
    /// (sor1.pov), as POV-Ray reads them.
    pub(crate) in_vector: u32,
    /// The states of the random number streams made by `seed`.
    pub(crate) streams: Vec<u64>,
    /// `vturbulence` was warned of.
    pub(crate) turbulence_warned: bool,
    /// The files `#fopen` opened, by identifier.
    pub(crate) files: BTreeMap<String, crate::fileio::OpenFile>,
    /// That files are not written was warned of.
    pub(crate) files_warned: bool,
    /// What the scene wrote to files, by the name it opened them with (kept in memory).
    pub(crate) written: BTreeMap<String, String>,
    /// `#default { .. }` blocks just read, each with the nesting it was read at: the next
    /// items of the block being read there (not of a block opened after it, as a
    /// `#declare Thing = box { .. }` that follows).
    pub(crate) pending: Vec<(Rc<crate::block::Block>, u32)>,
    /// The object `trace`, `inside` or an extent last built, and its geometry.
    pub(crate) geometry: Option<(Rc<crate::block::Block>, Rc<sahne_core::scene::Scene>)>,
    /// Blocks and expressions open now (see [`MAX_NESTING`]).
    pub(crate) nesting: u32,
}

impl<'a> Reader<'a> {
    /// A reader of `text`, the scene file `file` (its folder is searched first for includes).
    pub fn new(
        text: &str,
        file: &Path,
        opts: &'a Options,
        loader: &'a dyn Loader,
    ) -> Result<Reader<'a>, PovError> {
        let name: Rc<str> = Rc::from(file.to_string_lossy().as_ref());
        let tokens = lex(text, &name)?;
        let end_loc =
            tokens.last().map_or(Loc { file: name.clone(), line: 1, col: 1 }, |t| t.loc.clone());
        let dir = file.parent().map(Path::to_path_buf).unwrap_or_default();
        Ok(Reader {
            frames: vec![Frame {
                tokens: Rc::new(tokens),
                pos: 0,
                kind: FrameKind::File { dir, included_at: None, name },
                ctl: Vec::new(),
                fence: false,
                refs: Vec::new(),
            }],
            scopes: vec![BTreeMap::new()],
            macros: BTreeMap::new(),
            opts,
            loader,
            warnings: Vec::new(),
            messages: Vec::new(),
            steps: 0,
            end_loc,
            in_vector: 1,
            streams: Vec::new(),
            turbulence_warned: false,
            files: BTreeMap::new(),
            files_warned: false,
            written: BTreeMap::new(),
            pending: Vec::new(),
            geometry: None,
            nesting: 0,
        })
    }

    /// Warnings so far (features read but not rendered, `#warning` texts).
    pub fn warnings(&self) -> &[Warning] {
        &self.warnings
    }

    /// The texts of `#debug` so far.
    pub fn messages(&self) -> &[String] {
        &self.messages
    }

    /// An error at `loc` carrying the chain of macro calls and includes being read.
    pub(crate) fn fail(&self, loc: &Loc, message: impl Into<String>) -> PovError {
        let mut e = PovError::new(loc.clone(), message);
        e.chain = self.chain();
        e
    }

    pub(crate) fn chain(&self) -> Vec<String> {
        let mut out = Vec::new();
        for f in self.frames.iter().rev() {
            match &f.kind {
                FrameKind::Macro { name, called_at } if f.fence => {
                    out.push(format!("in function {name} called at {called_at}"))
                }
                FrameKind::Macro { name, called_at } => {
                    out.push(format!("in macro {name} called at {called_at}"))
                }
                FrameKind::File { included_at: Some(at), name, .. } => {
                    out.push(format!("in file {name} included at {at}"))
                }
                FrameKind::File { .. } => {}
            }
        }
        out
    }

    /// Runs `f` one level of nesting deeper (see [`MAX_NESTING`]).
    pub(crate) fn nested<T>(
        &mut self,
        loc: &Loc,
        f: impl FnOnce(&mut Self) -> Result<T, PovError>,
    ) -> Result<T, PovError> {
        if self.nesting >= MAX_NESTING {
            return Err(
                self.fail(loc, format!("blocks and expressions nested deeper than {MAX_NESTING}"))
            );
        }
        self.nesting += 1;
        let r = f(self);
        self.nesting -= 1;
        r
    }

    pub(crate) fn warn(&mut self, loc: &Loc, message: impl Into<String>) {
        self.warnings.push(Warning { loc: loc.clone(), message: message.into() });
    }

    /// The next token without taking it. A finished frame stays on the stack until a token
    /// of a frame below is taken, so that an error in the last expression of a macro still
    /// names the macro; a finished frame with an open `#if` or loop is an error.
    pub(crate) fn raw_peek(&mut self) -> Result<Option<Token>, PovError> {
        for f in self.frames.iter().rev() {
            if let Some(t) = f.tokens.get(f.pos) {
                return Ok(Some(t.clone()));
            }
            if let Some(open) = f.ctl.last() {
                let loc = open.loc().clone();
                return Err(self.fail(&loc, "this directive has no `#end`"));
            }
            if f.fence {
                return Ok(None);
            }
        }
        Ok(None)
    }

    /// Drops the finished frames on top (their ends were checked by [`Reader::raw_peek`]).
    pub(crate) fn settle(&mut self) {
        while self.frames.len() > 1
            && self
                .frames
                .last()
                .is_some_and(|f| f.pos >= f.tokens.len() && f.ctl.is_empty() && !f.fence)
        {
            self.pop_frame();
        }
    }

    /// The token after the next one in the same frame, if any (to tell `word {` apart).
    pub(crate) fn raw_peek2(&mut self) -> Option<&Token> {
        self.settle();
        let top = self.frames.last()?;
        top.tokens.get(top.pos + 1)
    }

    pub(crate) fn pop_frame(&mut self) {
        if self.frames.pop().is_some() && self.scopes.len() > 1 {
            self.scopes.pop();
        }
    }

    pub(crate) fn advance(&mut self) {
        self.settle();
        if let Some(top) = self.frames.last_mut() {
            top.pos += 1;
        }
    }

    /// The next token for an expression or block: macro calls are expanded, a directive is
    /// returned as is (it ends an expression; [`Reader::peek_item`] runs it).
    pub(crate) fn peek(&mut self) -> Result<Option<Token>, PovError> {
        loop {
            let Some(t) = self.raw_peek()? else {
                return Ok(None);
            };
            if let Tok::Ident(name) = &t.tok {
                // a macro's name, unless a value of that name hides it (the macros are looked
                // up first: most names are none, and a value is looked for through every
                // scope open, as deep as the macros' recursion)
                if let Some(m) = self.macros.get(name) {
                    if !self.is_value(name) {
                        let m = m.clone();
                        self.advance();
                        self.call_macro(name, &m, &t.loc)?;
                        continue;
                    }
                }
            }
            return Ok(Some(t));
        }
    }

    /// Like [`Reader::peek`], but runs directives first: the next token of a block.
    pub(crate) fn peek_item(&mut self) -> Result<Option<Token>, PovError> {
        loop {
            match self.peek()? {
                Some(Token { tok: Tok::Directive(word), loc }) => {
                    self.directive(&word, &loc)?;
                }
                other => return Ok(other),
            }
        }
    }

    /// Takes the next token (see [`Reader::peek`]); the end of the input is an error.
    pub(crate) fn next(&mut self) -> Result<Token, PovError> {
        match self.peek()? {
            Some(t) => {
                self.advance();
                Ok(t)
            }
            None => Err(self.fail(&self.end_loc.clone(), "unexpected end of the scene")),
        }
    }

    /// Takes the symbol `sym` or fails naming it.
    pub(crate) fn expect(&mut self, sym: &str) -> Result<Loc, PovError> {
        let t = self.next()?;
        if t.tok == Tok::Sym(leak(sym)) {
            Ok(t.loc)
        } else {
            Err(self.fail(&t.loc, format!("expected `{sym}`, found {}", describe(&t.tok))))
        }
    }

    /// Takes the symbol `sym` when it is next.
    pub(crate) fn eat(&mut self, sym: &str) -> Result<bool, PovError> {
        self.run_control_ends()?;
        if matches!(self.peek()?, Some(Token { tok: Tok::Sym(s), .. }) if s == sym) {
            self.advance();
            return Ok(true);
        }
        Ok(false)
    }

    /// Runs the `#else`, `#elseif` and `#end` that come next: between two tokens of an
    /// expression they only end a branch or a loop (a macro whose `#if` gives one value of a
    /// vector, `<F(x), 2, 0>`), while any other directive waits for the statement before it to
    /// be done (`#declare A = 1` then `#declare B = A`).
    pub(crate) fn run_control_ends(&mut self) -> Result<(), PovError> {
        while let Some(Token { tok: Tok::Directive(word), loc }) = self.raw_peek()? {
            if !matches!(word.as_str(), "else" | "elseif" | "end") {
                break;
            }
            self.directive(&word, &loc)?;
        }
        Ok(())
    }

    pub(crate) fn lookup(&self, name: &str) -> Option<&Value> {
        self.scopes.iter().rev().find_map(|s| s.get(name))
    }

    pub(crate) fn is_value(&self, name: &str) -> bool {
        self.lookup(name).is_some()
    }

    /// Runs a macro: binds `params` to the arguments in a new scope and reads its body.
    pub(crate) fn call_macro(&mut self, name: &str, m: &Macro, at: &Loc) -> Result<(), PovError> {
        let depth =
            self.frames.iter().filter(|f| matches!(f.kind, FrameKind::Macro { .. })).count();
        if depth >= MAX_MACRO_DEPTH {
            return Err(self.fail(at, format!("macros nested deeper than {MAX_MACRO_DEPTH}")));
        }
        self.step(at)?;
        self.expect("(")?;
        // an optional argument may be left empty (`Foo(1, , 3)`) or out at the end
        let mut args: Vec<Option<Value>> = Vec::new();
        let mut refs = Vec::new();
        if !self.eat(")")? {
            loop {
                if matches!(self.peek()?, Some(Token { tok: Tok::Sym("," | ")"), .. })) {
                    args.push(None);
                } else {
                    if let Some(Token { tok: Tok::Ident(id), .. }) = self.raw_peek()? {
                        let bare = matches!(
                            self.raw_peek2(),
                            Some(Token { tok: Tok::Sym("," | ")"), .. })
                        );
                        if bare && self.is_value(&id) {
                            if let Some(p) = m.params.get(args.len()) {
                                refs.push((p.clone(), id));
                            }
                        }
                    }
                    args.push(Some(self.value()?));
                }
                if self.eat(")")? {
                    break;
                }
                // the comma is optional, as POV-Ray's: `Align_Object(Center_Object(O, x) -y,
                // ..)` (incdemo/shapes.pov) passes an object, then -y
                self.eat(",")?;
            }
        }
        let given = args.iter().take(m.required).filter(|a| a.is_some()).count();
        if given < m.required || args.len() > m.params.len() {
            let n = if m.required == m.params.len() {
                m.params.len().to_string()
            } else {
                format!("{} to {}", m.required, m.params.len())
            };
            return Err(self.fail(
                at,
                format!(
                    "macro {name} (declared at {}) takes {n} arguments, found {}",
                    m.loc,
                    args.len()
                ),
            ));
        }
        let scope =
            m.params.iter().cloned().zip(args).filter_map(|(p, a)| a.map(|a| (p, a))).collect();
        self.scopes.push(scope);
        self.frames.push(Frame {
            tokens: m.body.clone(),
            pos: 0,
            kind: FrameKind::Macro { name: name.to_string(), called_at: at.clone() },
            ctl: Vec::new(),
            fence: false,
            refs,
        });
        Ok(())
    }

    /// Reads the included file `name`, looked up beside the including file, then in each
    /// include folder, then in [`SYSTEM_INCLUDE_DIR`] when asked for and present.
    /// Where files are looked for: beside the file being read, then `--include` folders, then
    /// POV-Ray's include folder.
    pub(crate) fn include_dirs(&self) -> Vec<PathBuf> {
        let here = self.frames.iter().rev().find_map(|f| match &f.kind {
            FrameKind::File { dir, .. } => Some(dir.clone()),
            FrameKind::Macro { .. } => None,
        });
        let mut dirs: Vec<PathBuf> = here.into_iter().collect();
        dirs.extend(self.opts.include_dirs.iter().cloned());
        if self.opts.system_includes {
            dirs.push(PathBuf::from(SYSTEM_INCLUDE_DIR));
        }
        dirs
    }

    pub(crate) fn include(&mut self, name: &str, at: &Loc) -> Result<(), PovError> {
        let files = self.frames.iter().filter(|f| matches!(f.kind, FrameKind::File { .. })).count();
        if files > MAX_INCLUDE_DEPTH {
            return Err(self.fail(at, format!("includes nested deeper than {MAX_INCLUDE_DEPTH}")));
        }
        self.step(at)?;
        for dir in self.include_dirs() {
            let path = dir.join(name);
            if let Some(text) = self.loader.load(&path) {
                let shown: Rc<str> = Rc::from(path.to_string_lossy().as_ref());
                let tokens = lex(&text, &shown).map_err(|mut e| {
                    e.chain = self.chain();
                    e.chain.insert(0, format!("in file {shown} included at {at}"));
                    e
                })?;
                self.scopes.push(BTreeMap::new());
                self.frames.push(Frame {
                    tokens: Rc::new(tokens),
                    pos: 0,
                    kind: FrameKind::File {
                        dir: path.parent().map(Path::to_path_buf).unwrap_or_default(),
                        included_at: Some(at.clone()),
                        name: shown,
                    },
                    ctl: Vec::new(),
                    fence: false,
                    refs: Vec::new(),
                });
                return Ok(());
            }
        }
        Err(self.fail(at, format!("include file \"{name}\" not found")))
    }
}

/// The `&'static str` of a symbol the lexer knows (so that `expect` can compare).
fn leak(sym: &str) -> &'static str {
    const ALL: [&str; 25] = [
        "{", "}", "<", ">", "(", ")", "[", "]", ",", ";", "+", "-", "*", "/", "!", "=", "?", ":",
        ".", "#", "<=", ">=", "!=", "&", "|",
    ];
    ALL.iter().find(|s| **s == sym).copied().unwrap_or("")
}

/// A token as messages name it.
pub(crate) fn describe(t: &Tok) -> String {
    match t {
        Tok::Ident(w) => format!("`{w}`"),
        Tok::Number(n) => format!("the number {n}"),
        Tok::Str(s) => format!("the string \"{s}\""),
        Tok::Directive(d) => format!("`#{d}`"),
        Tok::Sym(s) => format!("`{s}`"),
    }
}
