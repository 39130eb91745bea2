//! Recursive-descent parser. Precedence, lowest first: assignment, `?:`,
//! `||`, `&&`, equality, comparison, `+ -`, `* /`, unary `! -`.

use crate::bt::ports::Value;

use super::ast::{AssignOp, BinOp, Expr};
use super::lexer::{lex, Token};

/// A syntax error at a character offset of the script.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("script syntax error at character {}: {message}", offset + 1)]
pub struct SyntaxError {
    pub offset: usize,
    pub message: String,
}

struct Parser {
    tokens: Vec<(Token, usize)>,
    pos: usize,
    end: usize,
}

/// Parses a script into its statements.
pub fn parse_script(source: &str) -> Result<Vec<Expr>, SyntaxError> {
    let tokens = lex(source).map_err(|(offset, message)| SyntaxError { offset, message })?;
    let mut p = Parser {
        tokens,
        pos: 0,
        end: source.chars().count(),
    };
    let mut statements = Vec::new();
    while p.pos < p.tokens.len() {
        if p.eat(&Token::Semi) {
            continue;
        }
        statements.push(p.assignment()?);
        if p.pos < p.tokens.len() && !p.eat(&Token::Semi) {
            return Err(p.error("expected ';' or the end of the script"));
        }
    }
    if statements.is_empty() {
        return Err(SyntaxError {
            offset: 0,
            message: "the script is empty".into(),
        });
    }
    Ok(statements)
}

impl Parser {
    fn peek(&self) -> Option<&Token> {
        self.tokens.get(self.pos).map(|(t, _)| t)
    }

    fn offset(&self) -> usize {
        self.tokens.get(self.pos).map_or(self.end, |(_, o)| *o)
    }

    fn error(&self, message: &str) -> SyntaxError {
        let found = match self.peek() {
            Some(t) => format!(", found {}", describe(t)),
            None => ", found the end".to_string(),
        };
        SyntaxError {
            offset: self.offset(),
            message: format!("{message}{found}"),
        }
    }

    fn eat(&mut self, token: &Token) -> bool {
        if self.peek() == Some(token) {
            self.pos += 1;
            true
        } else {
            false
        }
    }

    fn eat_op(&mut self, ops: &[&'static str]) -> Option<&'static str> {
        if let Some(Token::Op(op)) = self.peek() {
            if let Some(found) = ops.iter().find(|o| *o == op) {
                self.pos += 1;
                return Some(found);
            }
        }
        None
    }

    fn assignment(&mut self) -> Result<Expr, SyntaxError> {
        if let (Some((Token::Ident(name), _)), Some((Token::Op(op), _))) =
            (self.tokens.get(self.pos), self.tokens.get(self.pos + 1))
        {
            let kind = match *op {
                ":=" => Some(AssignOp::Create),
                "=" => Some(AssignOp::Set),
                "+=" => Some(AssignOp::Update(BinOp::Add)),
                "-=" => Some(AssignOp::Update(BinOp::Sub)),
                "*=" => Some(AssignOp::Update(BinOp::Mul)),
                "/=" => Some(AssignOp::Update(BinOp::Div)),
                _ => None,
            };
            if let Some(kind) = kind {
                let name = name.clone();
                self.pos += 2;
                let value = self.assignment()?;
                return Ok(Expr::Assign(kind, name, Box::new(value)));
            }
        }
        self.ternary()
    }

    fn ternary(&mut self) -> Result<Expr, SyntaxError> {
        let cond = self.binary(0)?;
        if self.eat_op(&["?"]).is_some() {
            let then = self.assignment()?;
            if self.eat_op(&[":"]).is_none() {
                return Err(self.error("expected ':' in 'cond ? a : b'"));
            }
            let otherwise = self.assignment()?;
            return Ok(Expr::Ternary(
                Box::new(cond),
                Box::new(then),
                Box::new(otherwise),
            ));
        }
        Ok(cond)
    }

    fn binary(&mut self, level: usize) -> Result<Expr, SyntaxError> {
        const LEVELS: [&[(&str, BinOp)]; 6] = [
            &[("||", BinOp::Or)],
            &[("&&", BinOp::And)],
            &[("==", BinOp::Eq), ("!=", BinOp::Ne)],
            &[
                ("<", BinOp::Lt),
                ("<=", BinOp::Le),
                (">", BinOp::Gt),
                (">=", BinOp::Ge),
            ],
            &[("+", BinOp::Add), ("-", BinOp::Sub)],
            &[("*", BinOp::Mul), ("/", BinOp::Div)],
        ];
        if level == LEVELS.len() {
            return self.unary();
        }
        let mut left = self.binary(level + 1)?;
        loop {
            let ops: Vec<&'static str> = LEVELS[level].iter().map(|(o, _)| *o).collect();
            let Some(op) = self.eat_op(&ops) else {
                return Ok(left);
            };
            let bin = LEVELS[level]
                .iter()
                .find(|(o, _)| *o == op)
                .map(|(_, b)| *b)
                .unwrap_or(BinOp::Add);
            let right = self.binary(level + 1)?;
            left = Expr::Binary(bin, Box::new(left), Box::new(right));
        }
    }

    fn unary(&mut self) -> Result<Expr, SyntaxError> {
        if self.eat_op(&["!"]).is_some() {
            return Ok(Expr::Not(Box::new(self.unary()?)));
        }
        if self.eat_op(&["-"]).is_some() {
            return Ok(Expr::Neg(Box::new(self.unary()?)));
        }
        self.primary()
    }

    fn primary(&mut self) -> Result<Expr, SyntaxError> {
        let Some((token, _)) = self.tokens.get(self.pos).cloned() else {
            return Err(self.error("expected a value"));
        };
        let expr = match token {
            Token::Number(n, true) if n.abs() < 9.0e15 => Expr::Literal(Value::from(n as i64)),
            Token::Number(n, _) => Expr::Literal(Value::from(n)),
            Token::Str(s) => Expr::Literal(Value::String(s)),
            Token::Ident(name) if name == "true" => Expr::Literal(Value::Bool(true)),
            Token::Ident(name) if name == "false" => Expr::Literal(Value::Bool(false)),
            Token::Ident(name) => Expr::Name(name),
            Token::LParen => {
                self.pos += 1;
                let inner = self.assignment()?;
                if !self.eat(&Token::RParen) {
                    return Err(self.error("expected ')'"));
                }
                return Ok(inner);
            }
            _ => return Err(self.error("expected a value")),
        };
        self.pos += 1;
        Ok(expr)
    }
}

fn describe(token: &Token) -> String {
    match token {
        Token::Number(n, _) => format!("number {n}"),
        Token::Str(s) => format!("string '{s}'"),
        Token::Ident(i) => format!("'{i}'"),
        Token::Op(o) => format!("'{o}'"),
        Token::LParen => "'('".into(),
        Token::RParen => "')'".into(),
        Token::Semi => "';'".into(),
    }
}
