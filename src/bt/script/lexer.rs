//! Tokens of the scripting language, with their character offsets.

#[derive(Debug, Clone, PartialEq)]
pub enum Token {
    Number(f64, bool),
    Str(String),
    Ident(String),
    Op(&'static str),
    LParen,
    RParen,
    Semi,
}

const OPS: [&str; 22] = [
    ":=", "+=", "-=", "*=", "/=", "==", "!=", "<=", ">=", "&&", "||", "=", "<", ">", "+", "-", "*",
    "/", "!", "?", ":", "%",
];

/// Splits a script into tokens; `Err((offset, message))` on a bad character.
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
        if c.is_ascii_digit() || (c == '.' && chars.get(i + 1).is_some_and(|d| d.is_ascii_digit()))
        {
            while i < chars.len()
                && (chars[i].is_ascii_alphanumeric() || chars[i] == '.' || chars[i] == '_')
            {
                i += 1;
            }
            let text: String = chars[start..i].iter().collect();
            let is_int = !text.contains(['.', 'e', 'E']);
            let value = text
                .parse::<f64>()
                .map_err(|_| (start, format!("'{text}' is not a number")))?;
            out.push((Token::Number(value, is_int), start));
            continue;
        }
        if c.is_alphabetic() || c == '_' || c == '@' {
            while i < chars.len()
                && (chars[i].is_alphanumeric()
                    || chars[i] == '_'
                    || chars[i] == '@'
                    || chars[i] == '.')
            {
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
                if *op == "%" {
                    return Err((start, "'%' is not supported".into()));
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
