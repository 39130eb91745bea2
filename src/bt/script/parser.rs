//! Recursive-descent parser. Precedence, lowest first, as in BehaviorTree.CPP
//! 4.10: assignment, `?:`, `||`, `&&`, comparisons (one level, chained),
//! `| ^`, `&`, `+ - ..`, `* /`, prefix `! - ~`.

use crate::bt::ports::Value;

use super::ast::{AssignOp, BinOp, CmpOp, Expr, UnaryOp};
use super::lexer::{lex, Token};

/// A syntax error at a character offset of the script.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("script syntax error at character {}: {message}", offset + 1)]
pub struct SyntaxError {
    pub offset: usize,
    pub message: String,
}

/// The level of [`Parser::binary`] that parses comparisons.
const COMPARISON: usize = 2;

struct Parser {
    tokens: Vec<(Token, usize)>,
    pos: usize,
    end: usize,
    /// How deeply the expression being parsed nests (parentheses, prefix
    /// operators, operator chains), bounded so that evaluating it cannot
    /// overflow the stack.
    depth: usize,
}

/// The deepest expression a script may hold.
const MAX_DEPTH: usize = 256;

/// Parses a script into its statements.
pub fn parse_script(source: &str) -> Result<Vec<Expr>, SyntaxError> {
    let tokens = lex(source).map_err(|(offset, message)| SyntaxError { offset, message })?;
    let mut p = Parser {
        tokens,
        pos: 0,
        end: source.chars().count(),
        depth: 0,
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

    /// One level deeper, or an error past [`MAX_DEPTH`].
    fn deeper(&mut self) -> Result<(), SyntaxError> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return Err(self.error("the expression nests too deeply"));
        }
        Ok(())
    }

    fn assignment(&mut self) -> Result<Expr, SyntaxError> {
        self.deeper()?;
        let expr = self.assignment_or_ternary()?;
        self.depth -= 1;
        Ok(expr)
    }

    fn assignment_or_ternary(&mut self) -> Result<Expr, SyntaxError> {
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
            &[("|", BinOp::BitOr), ("^", BinOp::BitXor)],
            &[("&", BinOp::BitAnd)],
            &[("+", BinOp::Add), ("-", BinOp::Sub), ("..", BinOp::Concat)],
            &[("*", BinOp::Mul), ("/", BinOp::Div)],
        ];
        // Comparisons sit between `&&` and the bitwise operators.
        if level == COMPARISON {
            return self.comparison();
        }
        let index = if level > COMPARISON { level - 1 } else { level };
        if index == LEVELS.len() {
            return self.unary();
        }
        let mut left = self.binary(level + 1)?;
        let mut chain = 0;
        loop {
            let ops: Vec<&'static str> = LEVELS[index].iter().map(|(o, _)| *o).collect();
            let Some(op) = self.eat_op(&ops) else {
                self.depth -= chain;
                return Ok(left);
            };
            let bin = LEVELS[index]
                .iter()
                .find(|(o, _)| *o == op)
                .map(|(_, b)| *b)
                .unwrap_or(BinOp::Add);
            let right = self.binary(level + 1)?;
            left = Expr::Binary(bin, Box::new(left), Box::new(right));
            chain += 1;
            self.deeper()?;
        }
    }

    /// `a == b`, `a < b < c`: one comparison or a chain of them.
    fn comparison(&mut self) -> Result<Expr, SyntaxError> {
        const OPS: [(&str, CmpOp); 6] = [
            ("==", CmpOp::Eq),
            ("!=", CmpOp::Ne),
            ("<", CmpOp::Lt),
            ("<=", CmpOp::Le),
            (">", CmpOp::Gt),
            (">=", CmpOp::Ge),
        ];
        let first = self.binary(COMPARISON + 1)?;
        let mut rest = Vec::new();
        let names: Vec<&'static str> = OPS.iter().map(|(o, _)| *o).collect();
        while let Some(op) = self.eat_op(&names) {
            let cmp = OPS
                .iter()
                .find(|(o, _)| *o == op)
                .map(|(_, c)| *c)
                .unwrap_or(CmpOp::Eq);
            rest.push((cmp, self.binary(COMPARISON + 1)?));
        }
        if rest.is_empty() {
            return Ok(first);
        }
        Ok(Expr::Compare(Box::new(first), rest))
    }

    fn unary(&mut self) -> Result<Expr, SyntaxError> {
        let op = match self.eat_op(&["!", "-", "~"]) {
            Some("!") => UnaryOp::Not,
            Some("-") => UnaryOp::Neg,
            Some(_) => UnaryOp::Complement,
            None => return self.primary(),
        };
        self.deeper()?;
        let inner = self.unary()?;
        self.depth -= 1;
        Ok(Expr::Unary(op, Box::new(inner)))
    }

    fn primary(&mut self) -> Result<Expr, SyntaxError> {
        let Some((token, _)) = self.tokens.get(self.pos).cloned() else {
            return Err(self.error("expected a value"));
        };
        let expr = match token {
            Token::Int(n) => Expr::Literal(Value::from(n)),
            Token::Real(f) => Expr::Literal(Value::from(f)),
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
        Token::Int(n) => format!("number {n}"),
        Token::Real(f) => format!("number {f}"),
        Token::Str(s) => format!("string '{s}'"),
        Token::Ident(i) => format!("'{i}'"),
        Token::Op(o) => format!("'{o}'"),
        Token::LParen => "'('".into(),
        Token::RParen => "')'".into(),
        Token::Semi => "';'".into(),
    }
}
