//! Tokens of the scripting language, with their character offsets.
//!
//! Numbers lex as BehaviorTree.CPP 4.10 lexes them: decimal integers, hex
//! integers (`0x100`), reals with a fraction and/or a signed exponent
//! (`3.14e-2`, `3e2`); a number glued to letters or a dot without digits
//! (`3foo`, `65.`, `0x1.`) is an error. `.` never belongs to a name, so
//! `A..B` is `A .. B` and `65..66` is `65 .. 66`.

#[derive(Debug, Clone, PartialEq)]
pub enum Token {
    Int(i64),
    Real(f64),
    Str(String),
    Ident(String),
    Op(&'static str),
    LParen,
    RParen,
    Semi,
}

/// Operators, two-character ones first so that they win over their prefixes.
const OPS: [&str; 28] = [
    ":=", "+=", "-=", "*=", "/=", "==", "!=", "<=", ">=", "&&", "||", "..", "=", "<", ">", "+",
    "-", "*", "/", "!", "?", ":", "&", "|", "^", "~", "%", ".",
];

fn ident_start(c: char) -> bool {
    c.is_alphabetic() || c == '_' || c == '@'
}

fn ident_char(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

/// Splits a script into tokens; `Err((offset, message))` on a bad character
/// or a malformed number.
pub fn lex(source: &str) -> Result<Vec<(Token, usize)>, (usize, String)> {
    let chars: Vec<char> = source.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        if c.is_whitespace() {
            i += 1;
            continue;
        }
        let start = i;
        if c.is_ascii_digit() {
            let (token, end) = number(&chars, start)?;
            out.push((token, start));
            i = end;
            continue;
        }
        if ident_start(c) {
            i += 1;
            while i < chars.len() && ident_char(chars[i]) {
                i += 1;
            }
            out.push((Token::Ident(chars[start..i].iter().collect()), start));
            continue;
        }
        if c == '\'' || c == '"' {
            i += 1;
            let mut text = String::new();
            while i < chars.len() && chars[i] != c {
                text.push(chars[i]);
                i += 1;
            }
            if i >= chars.len() {
                return Err((start, "unterminated string".into()));
            }
            i += 1;
            out.push((Token::Str(text), start));
            continue;
        }
        match c {
            '(' => out.push((Token::LParen, start)),
            ')' => out.push((Token::RParen, start)),
            ';' => out.push((Token::Semi, start)),
            _ => {
                let rest: String = chars[i..chars.len().min(i + 2)].iter().collect();
                let Some(op) = OPS.iter().find(|op| rest.starts_with(**op)) else {
                    return Err((start, format!("unexpected character '{c}'")));
                };
                match *op {
                    "%" => return Err((start, "'%' is not supported".into())),
                    "." => return Err((start, "a number starts with a digit".into())),
                    _ => {}
                }
                out.push((Token::Op(op), start));
                i += op.chars().count();
                continue;
            }
        }
        i += 1;
    }
    Ok(out)
}

/// Scans the number starting at `start` (a digit); returns it and the
/// offset after it.
fn number(chars: &[char], start: usize) -> Result<(Token, usize), (usize, String)> {
    let at = |i: usize| chars.get(i).copied();
    let digits = |mut i: usize, radix: u32| {
        while at(i).is_some_and(|c| c.is_digit(radix)) {
            i += 1;
        }
        i
    };
    // What is left of a malformed number, for the message.
    let garbage = |mut i: usize| {
        while at(i).is_some_and(|c| ident_char(c) || c == '.') {
            i += 1;
        }
        let text: String = chars[start..i].iter().collect();
        Err((start, format!("'{text}' is not a number")))
    };
    if at(start) == Some('0') && matches!(at(start + 1), Some('x' | 'X')) {
        let end = digits(start + 2, 16);
        if end == start + 2 || at(end).is_some_and(|c| ident_char(c) || c == '.') {
            return garbage(end);
        }
        let text: String = chars[start + 2..end].iter().collect();
        return i64::from_str_radix(&text, 16)
            .map(|n| (Token::Int(n), end))
            .map_err(|_| (start, format!("0x{text} is too large")));
    }
    let mut i = digits(start, 10);
    let mut real = false;
    if at(i) == Some('.') && at(i + 1) != Some('.') {
        if !at(i + 1).is_some_and(|c| c.is_ascii_digit()) {
            return garbage(i + 1);
        }
        real = true;
        i = digits(i + 1, 10);
    }
    if matches!(at(i), Some('e' | 'E')) {
        real = true;
        let mut j = i + 1;
        if matches!(at(j), Some('+' | '-')) {
            j += 1;
        }
        if !at(j).is_some_and(|c| c.is_ascii_digit()) {
            return garbage(j);
        }
        i = digits(j, 10);
    }
    if at(i).is_some_and(ident_start) {
        return garbage(i);
    }
    let text: String = chars[start..i].iter().collect();
    if real {
        match text.parse::<f64>() {
            Ok(f) if f.is_finite() => Ok((Token::Real(f), i)),
            _ => Err((start, format!("{text} is too large"))),
        }
    } else {
        text.parse::<i64>()
            .map(|n| (Token::Int(n), i))
            .map_err(|_| (start, format!("{text} is too large for an integer")))
    }
}
