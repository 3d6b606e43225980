//! `#fopen`, `#read`, `#write` and `#fclose` (POV-Ray 3.7 manual, 3.3.2.3, "File I/O
//! directives"). A file opened to `read` is found as an include is (beside the scene, then the
//! include folders) and its comma-separated numbers, vectors and strings are read into
//! identifiers; at its end the file's identifier is undefined, as POV-Ray does, so `#while
//! (defined(F))` loops stop. A file opened to `write` or `append` is never written to disk: a
//! scene converted by Sahne leaves no files behind (a server renders scenes it was sent), so
//! what `#write` writes is kept in memory, where a later `#fopen` of the same name to read
//! finds it (fileio.pov writes a file and reads it back); one warning says so.

use std::path::PathBuf;

use crate::error::{Loc, PovError};
use crate::lexer::{lex, Tok, Token};
use crate::reader::Reader;
use crate::value::Value;

/// An open file.
#[derive(Clone, Debug)]
pub(crate) enum OpenFile {
    /// Opened to write or append: the file's name and what is written so far.
    Write {
        /// The name it was opened with.
        file: String,
        /// Its text.
        text: String,
    },
    /// Opened to read: its tokens and how far they are read.
    Read {
        /// The file's tokens.
        tokens: Vec<Token>,
        /// The next token to read.
        pos: usize,
    },
}

impl Reader<'_> {
    /// `#fopen F "name" read|write|append`.
    pub(crate) fn fopen(&mut self, loc: &Loc) -> Result<(), PovError> {
        let name = self.raw_name()?;
        let Value::Str(file) = self.expr()? else {
            return Err(self.fail(loc, "`#fopen` needs a file name (a string)"));
        };
        let mode = self.raw_name()?;
        let open = match mode.as_str() {
            "read" => {
                let Some((path, text)) = self.find_file(&file) else {
                    return Err(self.fail(loc, format!("file \"{file}\" not found")));
                };
                let shown = path.to_string_lossy().to_string();
                let tokens = lex(&text, &shown)?;
                OpenFile::Read { tokens, pos: 0 }
            }
            "write" | "append" => {
                if !self.files_warned {
                    self.files_warned = true;
                    let msg = format!("files are written to memory only, not to disk (\"{file}\")");
                    self.warn(loc, msg);
                }
                let text = match mode.as_str() {
                    "append" => self.written.get(&file).cloned().unwrap_or_default(),
                    _ => String::new(),
                };
                OpenFile::Write { file: file.clone(), text }
            }
            other => {
                return Err(
                    self.fail(loc, format!("`#fopen` opens to read, write or append, not {other}"))
                )
            }
        };
        self.files.insert(name.clone(), open);
        self.scopes[0].insert(name, Value::Str(file));
        Ok(())
    }

    /// `#fclose F`.
    pub(crate) fn fclose(&mut self) -> Result<(), PovError> {
        let name = self.raw_name()?;
        self.close_file(&name);
        Ok(())
    }

    /// `#write (F, values ..)`: strings as they are, numbers and vectors as POV-Ray writes
    /// them, onto the file's text.
    pub(crate) fn fwrite(&mut self, loc: &Loc) -> Result<(), PovError> {
        self.expect("(")?;
        let name = self.raw_name()?;
        if !matches!(self.files.get(&name), Some(OpenFile::Write { .. })) {
            return Err(self.fail(loc, format!("`{name}` is not a file open to write")));
        }
        let mut out = String::new();
        loop {
            if self.eat(")")? {
                break;
            }
            // POV-Ray's portfolio writes `#write(F Header1)`, without the comma
            self.eat(",")?;
            match self.expr()? {
                Value::Str(t) => out.push_str(&t),
                Value::Float(f) => out.push_str(&f.to_string()),
                v => {
                    let c = v.components().map_err(|m| self.fail(loc, m))?;
                    let c: Vec<String> = c.iter().map(f64::to_string).collect();
                    out.push_str(&format!("<{}>", c.join(",")));
                }
            }
        }
        if let Some(OpenFile::Write { text, .. }) = self.files.get_mut(&name) {
            if text.len() + out.len() > crate::functions::MAX_STRING {
                return Err(self.fail(loc, "a written file grows past 1 MiB"));
            }
            text.push_str(&out);
        }
        Ok(())
    }

    /// `#read (F, A, B ..)`: the file's next values into the identifiers; at the end of the file
    /// the file is closed and its identifier undefined.
    pub(crate) fn fread(&mut self, loc: &Loc) -> Result<(), PovError> {
        self.expect("(")?;
        let name = self.raw_name()?;
        if !matches!(self.files.get(&name), Some(OpenFile::Read { .. })) {
            return Err(self.fail(loc, format!("`{name}` is not a file open to read")));
        }
        while self.eat(",")? {
            let var = self.raw_name()?;
            match self.file_value(&name, loc)? {
                Some(v) => {
                    let scope = self.scopes.len() - 1;
                    match self.scopes.iter().rposition(|s| s.contains_key(&var)) {
                        Some(i) => self.scopes[i].insert(var, v),
                        None => self.scopes[scope].insert(var, v),
                    };
                }
                None => self.close_file(&name),
            }
        }
        self.expect(")")?;
        Ok(())
    }

    fn close_file(&mut self, name: &str) {
        if let Some(open) = self.files.remove(name) {
            if let OpenFile::Write { file, text } = open {
                self.written.insert(file, text);
            }
            for s in self.scopes.iter_mut().rev() {
                if s.remove(name).is_some() {
                    break;
                }
            }
        }
    }

    /// The next value of the file `name`: a number, a vector or a string, after a comma;
    /// `None` at its end.
    fn file_value(&mut self, name: &str, loc: &Loc) -> Result<Option<Value>, PovError> {
        let Some(OpenFile::Read { tokens, pos }) = self.files.get_mut(name) else {
            return Ok(None);
        };
        while matches!(tokens.get(*pos), Some(Token { tok: Tok::Sym(","), .. })) {
            *pos += 1;
        }
        let number = |tokens: &[Token], pos: &mut usize| -> Option<f64> {
            let sign = if matches!(tokens.get(*pos), Some(Token { tok: Tok::Sym("-"), .. })) {
                *pos += 1;
                -1.0
            } else {
                1.0
            };
            match tokens.get(*pos) {
                Some(Token { tok: Tok::Number(f), .. }) => {
                    *pos += 1;
                    Some(sign * f)
                }
                _ => None,
            }
        };
        let v = match tokens.get(*pos).map(|t| t.tok.clone()) {
            None => return Ok(None),
            Some(Tok::Str(s)) => {
                *pos += 1;
                Some(Value::Str(s))
            }
            Some(Tok::Sym("<")) => {
                *pos += 1;
                let mut c = Vec::new();
                loop {
                    match number(tokens, pos) {
                        Some(f) => c.push(f),
                        None => break None,
                    }
                    match tokens.get(*pos) {
                        Some(Token { tok: Tok::Sym(","), .. }) => *pos += 1,
                        Some(Token { tok: Tok::Sym(">"), .. }) => {
                            *pos += 1;
                            break Some(Value::Vector(c));
                        }
                        _ => break None,
                    }
                }
            }
            Some(_) => number(tokens, pos).map(Value::Float),
        };
        match v {
            Some(v) => Ok(Some(v)),
            None => {
                Err(self
                    .fail(loc, format!("the file of `{name}` holds something #read cannot read")))
            }
        }
    }

    /// The file `name` as an include would be found (or as this scene wrote it), and its text.
    fn find_file(&self, name: &str) -> Option<(PathBuf, String)> {
        if let Some(text) = self.written.get(name) {
            return Some((PathBuf::from(name), text.clone()));
        }
        self.include_dirs().into_iter().find_map(|dir| {
            let path = dir.join(name);
            self.loader.load(&path).map(|t| (path, t))
        })
    }
}
