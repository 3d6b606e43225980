//! The lexer: SDL text to tokens, each located at `file:line:column`.
//!
//! Following the POV-Ray 3.7 manual (section 3.3.1, "Language basics"): identifiers and keywords
//! are words of ASCII letters, digits and `_` not starting with a digit (keywords are not told
//! apart here, the reader gives words their meaning); numbers are decimal with an optional
//! fraction and exponent (`1`, `1.`, `.5`, `2.5e-3`); strings are in double quotes with the
//! escapes `\" \\ \n \t \r \a \b \f \v \'` (another escape is kept as written, as POV-Ray keeps
//! it); comments are `//` to the end of the line and `/* */`, which nest. `#` followed by a
//! word (white space allowed between, as POV-Ray allows) is one directive token.

use std::rc::Rc;

use crate::error::{Loc, PovError};

/// What a token is.
#[derive(Clone, Debug, PartialEq)]
pub enum Tok {
    /// A word: a keyword or an identifier.
    Ident(String),
    /// A number literal.
    Number(f64),
    /// A string literal with its escapes resolved.
    Str(String),
    /// `#word`: a directive, the word without the `#`.
    Directive(String),
    /// Punctuation or an operator: one of `{ } < > ( ) [ ] , ; + - * / ! = ? : . & | # <= >= !=`.
    Sym(&'static str),
}

/// A token and where it starts.
#[derive(Clone, Debug, PartialEq)]
pub struct Token {
    /// What it is.
    pub tok: Tok,
    /// Where its first character is.
    pub loc: Loc,
}

const SINGLE: [&str; 21] = [
    "{", "}", "<", ">", "(", ")", "[", "]", ",", ";", "+", "-", "*", "/", "!", "=", "?", ":", ".",
    "&", "|",
];

/// Splits `text` (the contents of `file`) into tokens, or the first lexical error: a character
/// that starts no token, an unterminated string or comment.
pub fn lex(text: &str, file: &str) -> Result<Vec<Token>, PovError> {
    let file: Rc<str> = Rc::from(file);
    let chars: Vec<char> = text.trim_start_matches('\u{feff}').chars().collect();
    let mut lx = Lexer { chars: &chars, pos: 0, line: 1, col: 1, file };
    let mut out = Vec::new();
    while let Some(t) = lx.next()? {
        out.push(t);
    }
    Ok(out)
}

struct Lexer<'a> {
    chars: &'a [char],
    pos: usize,
    line: u32,
    col: u32,
    file: Rc<str>,
}

impl Lexer<'_> {
    fn peek(&self, ahead: usize) -> Option<char> {
        self.chars.get(self.pos + ahead).copied()
    }

    fn bump(&mut self) -> Option<char> {
        let c = self.peek(0)?;
        self.pos += 1;
        if c == '\n' {
            self.line += 1;
            self.col = 1;
        } else {
            self.col += 1;
        }
        Some(c)
    }

    fn loc(&self) -> Loc {
        Loc { file: self.file.clone(), line: self.line, col: self.col }
    }

    /// Skips white space and comments; an unterminated `/*` is an error at its start.
    fn skip_blank(&mut self) -> Result<(), PovError> {
        loop {
            match (self.peek(0), self.peek(1)) {
                (Some(c), _) if c.is_whitespace() => {
                    self.bump();
                }
                (Some('/'), Some('/')) => {
                    while let Some(c) = self.peek(0) {
                        if c == '\n' {
                            break;
                        }
                        self.bump();
                    }
                }
                (Some('/'), Some('*')) => {
                    let start = self.loc();
                    self.bump();
                    self.bump();
                    let mut depth = 1u32;
                    while depth > 0 {
                        match (self.peek(0), self.peek(1)) {
                            (None, _) => {
                                return Err(PovError::new(start, "unterminated comment `/*`"))
                            }
                            (Some('*'), Some('/')) => {
                                self.bump();
                                self.bump();
                                depth -= 1;
                            }
                            (Some('/'), Some('*')) => {
                                self.bump();
                                self.bump();
                                depth += 1;
                            }
                            _ => {
                                self.bump();
                            }
                        }
                    }
                }
                _ => return Ok(()),
            }
        }
    }

    fn word(&mut self) -> String {
        let mut s = String::new();
        while let Some(c) = self.peek(0) {
            if c.is_ascii_alphanumeric() || c == '_' {
                s.push(c);
                self.bump();
            } else {
                break;
            }
        }
        s
    }

    fn number(&mut self, loc: &Loc) -> Result<f64, PovError> {
        let mut s = String::new();
        while let Some(c) = self.peek(0).filter(char::is_ascii_digit) {
            s.push(c);
            self.bump();
        }
        if self.peek(0) == Some('.') {
            s.push('.');
            self.bump();
            while let Some(c) = self.peek(0).filter(char::is_ascii_digit) {
                s.push(c);
                self.bump();
            }
        }
        if matches!(self.peek(0), Some('e' | 'E')) {
            let digit_at = |k: usize| self.peek(k).is_some_and(|c| c.is_ascii_digit());
            let sign = matches!(self.peek(1), Some('+' | '-'));
            if digit_at(1) || (sign && digit_at(2)) {
                s.push('e');
                self.bump();
                if sign {
                    s.push(self.bump().unwrap_or('+'));
                }
                while let Some(c) = self.peek(0).filter(char::is_ascii_digit) {
                    s.push(c);
                    self.bump();
                }
            }
        }
        s.parse::<f64>().map_err(|_| PovError::new(loc.clone(), format!("bad number `{s}`")))
    }

    fn string(&mut self, loc: &Loc) -> Result<String, PovError> {
        self.bump();
        let mut s = String::new();
        loop {
            match self.bump() {
                // a string may span lines, as in POV-Ray (shapes3.inc has one)
                None => return Err(PovError::new(loc.clone(), "unterminated string")),
                Some('"') => return Ok(s),
                Some('\\') => match self.bump() {
                    None => return Err(PovError::new(loc.clone(), "unterminated string")),
                    Some(e) => match e {
                        '"' => s.push('"'),
                        '\\' => s.push('\\'),
                        '\'' => s.push('\''),
                        'n' => s.push('\n'),
                        't' => s.push('\t'),
                        'r' => s.push('\r'),
                        'a' => s.push('\u{7}'),
                        'b' => s.push('\u{8}'),
                        'f' => s.push('\u{c}'),
                        'v' => s.push('\u{b}'),
                        other => {
                            s.push('\\');
                            s.push(other);
                        }
                    },
                },
                Some(c) => s.push(c),
            }
        }
    }

    fn next(&mut self) -> Result<Option<Token>, PovError> {
        loop {
            match self.token()? {
                // a `#` that starts no directive is passed over, as POV-Ray passes it
                // (language/image_size.pov has `look_at <0,2,0>#`)
                Some(Token { tok: Tok::Sym("#"), .. }) => {}
                other => return Ok(other),
            }
        }
    }

    fn token(&mut self) -> Result<Option<Token>, PovError> {
        self.skip_blank()?;
        let loc = self.loc();
        let Some(c) = self.peek(0) else {
            return Ok(None);
        };
        let tok = if c.is_ascii_alphabetic() || c == '_' {
            Tok::Ident(self.word())
        } else if c.is_ascii_digit()
            || (c == '.' && self.peek(1).is_some_and(|d| d.is_ascii_digit()))
        {
            Tok::Number(self.number(&loc)?)
        } else if c == '"' {
            Tok::Str(self.string(&loc)?)
        } else if c == '#' {
            self.bump();
            while self.peek(0).is_some_and(|c| c == ' ' || c == '\t') {
                self.bump();
            }
            if self.peek(0).is_some_and(|c| c.is_ascii_alphabetic()) {
                Tok::Directive(self.word())
            } else {
                Tok::Sym("#")
            }
        } else {
            let two: Option<&'static str> = match (c, self.peek(1)) {
                ('<', Some('=')) => Some("<="),
                ('>', Some('=')) => Some(">="),
                ('!', Some('=')) => Some("!="),
                _ => None,
            };
            if let Some(op) = two {
                self.bump();
                self.bump();
                Tok::Sym(op)
            } else if let Some(p) = SINGLE.iter().find(|p| p.starts_with(c)) {
                self.bump();
                Tok::Sym(p)
            } else {
                return Err(PovError::new(loc, format!("unexpected character `{c}`")));
            }
        };
        Ok(Some(Token { tok, loc }))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn toks(text: &str) -> Vec<Tok> {
        lex(text, "t.pov").unwrap().into_iter().map(|t| t.tok).collect()
    }

    fn err(text: &str) -> String {
        lex(text, "t.pov").unwrap_err().to_string()
    }

    #[test]
    fn numbers_are_read_with_fractions_and_exponents() {
        let table: [(&str, f64); 8] = [
            ("1", 1.0),
            ("1.", 1.0),
            (".5", 0.5),
            ("2.25", 2.25),
            ("1e3", 1000.0),
            ("2.5E-2", 0.025),
            ("3e+1", 30.0),
            ("007", 7.0),
        ];
        for (text, value) in table {
            assert_eq!(toks(text), vec![Tok::Number(value)], "{text}");
        }
    }

    #[test]
    fn an_e_without_digits_is_not_an_exponent() {
        assert_eq!(toks("2e"), vec![Tok::Number(2.0), Tok::Ident("e".into())]);
    }

    #[test]
    fn words_punctuation_and_operators_are_split() {
        assert_eq!(
            toks("sphere{<0,1.5,-2>,x}a<=b!=c>=d"),
            vec![
                Tok::Ident("sphere".into()),
                Tok::Sym("{"),
                Tok::Sym("<"),
                Tok::Number(0.0),
                Tok::Sym(","),
                Tok::Number(1.5),
                Tok::Sym(","),
                Tok::Sym("-"),
                Tok::Number(2.0),
                Tok::Sym(">"),
                Tok::Sym(","),
                Tok::Ident("x".into()),
                Tok::Sym("}"),
                Tok::Ident("a".into()),
                Tok::Sym("<="),
                Tok::Ident("b".into()),
                Tok::Sym("!="),
                Tok::Ident("c".into()),
                Tok::Sym(">="),
                Tok::Ident("d".into()),
            ]
        );
    }

    #[test]
    fn every_single_punctuation_mark_is_a_token() {
        for p in SINGLE {
            assert_eq!(toks(p), vec![Tok::Sym(p)], "{p}");
        }
        // a `#` that starts no directive is passed over
        assert_eq!(toks("# 1 #\n}"), vec![Tok::Number(1.0), Tok::Sym("}")]);
    }

    #[test]
    fn dot_access_after_a_word_is_a_dot_and_a_word() {
        assert_eq!(
            toks("V.x"),
            vec![Tok::Ident("V".into()), Tok::Sym("."), Tok::Ident("x".into())]
        );
    }

    #[test]
    fn directives_are_words_after_a_hash_even_with_blanks_between() {
        assert_eq!(
            toks("#declare A=1; #  end"),
            vec![
                Tok::Directive("declare".into()),
                Tok::Ident("A".into()),
                Tok::Sym("="),
                Tok::Number(1.0),
                Tok::Sym(";"),
                Tok::Directive("end".into()),
            ]
        );
    }

    #[test]
    fn strings_resolve_their_escapes() {
        assert_eq!(toks(r#""a\"b\\c\nd\te\q""#), vec![Tok::Str("a\"b\\c\nd\te\\q".into())]);
    }

    #[test]
    fn comments_are_skipped_and_block_comments_nest() {
        assert_eq!(toks("1 // two\n/* 3 /* 4 */ 5 */ 6"), vec![Tok::Number(1.0), Tok::Number(6.0)]);
    }

    #[test]
    fn tokens_are_located_by_line_and_character_column() {
        let t = lex("a\n  /* é */ b\n\"x\"", "s.pov").unwrap();
        let at: Vec<String> = t.iter().map(|t| t.loc.to_string()).collect();
        assert_eq!(at, ["s.pov:1:1", "s.pov:2:11", "s.pov:3:1"]);
    }

    #[test]
    fn lexical_errors_are_located() {
        assert_eq!(err("a\n  $"), "t.pov:2:3: unexpected character `$`");
        assert_eq!(err("x \"abc"), "t.pov:1:3: unterminated string");
        assert_eq!(err("x \"ab\nc"), "t.pov:1:3: unterminated string");
        assert_eq!(err("1 /* a /* b */"), "t.pov:1:3: unterminated comment `/*`");
    }

    #[test]
    fn no_input_of_printable_ascii_panics() {
        // A deterministic sweep standing in for a property test: every pair and many triples of
        // the interesting characters either lex or give a located error.
        let alphabet: Vec<char> = "a1.e+-\"\\/*#<>=!{} \n$".chars().collect();
        for &a in &alphabet {
            for &b in &alphabet {
                for &c in &alphabet {
                    let s: String = [a, b, c].iter().collect();
                    if let Err(e) = lex(&s, "p.pov") {
                        // The error points at a character of the text.
                        let line = s.split('\n').nth(e.loc.line as usize - 1);
                        let len = line.map_or(0, |l| l.chars().count() as u32);
                        assert!(e.loc.col >= 1 && e.loc.col <= len, "{s:?}: {e}");
                    }
                }
            }
        }
    }
}
