//! Evaluation of scripts over a blackboard scope.

use std::collections::BTreeSet;

use crate::bt::blackboard::Blackboard;
use crate::bt::ports::Value;

use super::ast::{AssignOp, BinOp, Expr};

/// Names that stand for themselves when no entry has that name: failure
/// reasons and statuses. Their value is their name as a string.
pub type Enums = BTreeSet<String>;

/// A run-time error: a type error, an undefined entry, a division by zero.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct ScriptError(pub String);

fn err<T>(message: impl Into<String>) -> Result<T, ScriptError> {
    Err(ScriptError(message.into()))
}

/// Runs statements in order; returns the last one's value.
pub fn eval_script(
    statements: &[Expr],
    bb: &Blackboard,
    enums: &Enums,
) -> Result<Value, ScriptError> {
    let mut last = Value::Null;
    for s in statements {
        last = eval(s, bb, enums)?;
    }
    Ok(last)
}

/// A value as a condition: booleans, and numbers (non-zero is true).
pub fn truthy(value: &Value) -> Option<bool> {
    match value {
        Value::Bool(b) => Some(*b),
        Value::Number(n) => n.as_f64().map(|f| f != 0.0),
        _ => None,
    }
}

fn eval(expr: &Expr, bb: &Blackboard, enums: &Enums) -> Result<Value, ScriptError> {
    match expr {
        Expr::Literal(v) => Ok(v.clone()),
        Expr::Name(name) => match bb.get(name) {
            Some(v) => Ok(v),
            None if enums.contains(name) => Ok(Value::String(name.clone())),
            None => err(format!(
                "'{name}' is neither a blackboard entry that is set nor a known enum"
            )),
        },
        Expr::Not(inner) => {
            let v = eval(inner, bb, enums)?;
            match truthy(&v) {
                Some(b) => Ok(Value::Bool(!b)),
                None => err(format!("'!' needs true or false, got {v}")),
            }
        }
        Expr::Neg(inner) => {
            let v = eval(inner, bb, enums)?;
            match (&v, number(&v)) {
                (Value::Number(n), _) if n.is_i64() => Ok(Value::from(-n.as_i64().unwrap_or(0))),
                (_, Some(f)) => Ok(Value::from(-f)),
                _ => err(format!("'-' needs a number, got {v}")),
            }
        }
        Expr::Binary(BinOp::And, a, b) => {
            let left = condition(&eval(a, bb, enums)?, "&&")?;
            if !left {
                return Ok(Value::Bool(false));
            }
            Ok(Value::Bool(condition(&eval(b, bb, enums)?, "&&")?))
        }
        Expr::Binary(BinOp::Or, a, b) => {
            let left = condition(&eval(a, bb, enums)?, "||")?;
            if left {
                return Ok(Value::Bool(true));
            }
            Ok(Value::Bool(condition(&eval(b, bb, enums)?, "||")?))
        }
        Expr::Binary(op, a, b) => {
            let left = eval(a, bb, enums)?;
            let right = eval(b, bb, enums)?;
            binary(*op, &left, &right)
        }
        Expr::Ternary(c, a, b) => {
            if condition(&eval(c, bb, enums)?, "?:")? {
                eval(a, bb, enums)
            } else {
                eval(b, bb, enums)
            }
        }
        Expr::Assign(op, name, value) => {
            let new = eval(value, bb, enums)?;
            let result = match op {
                AssignOp::Create => new,
                AssignOp::Set => {
                    let Some(old) = bb.get(name) else {
                        return err(format!("'{name}' is not set; use ':=' to create it"));
                    };
                    if !same_kind(&old, &new) {
                        return err(format!(
                            "cannot assign {new} to '{name}', which holds {old}"
                        ));
                    }
                    new
                }
                AssignOp::Update(bin) => {
                    let Some(old) = bb.get(name) else {
                        return err(format!("'{name}' is not set"));
                    };
                    binary(*bin, &old, &new)?
                }
            };
            bb.set(name, result.clone());
            Ok(result)
        }
    }
}

fn condition(value: &Value, op: &str) -> Result<bool, ScriptError> {
    truthy(value).ok_or_else(|| ScriptError(format!("'{op}' needs true or false, got {value}")))
}

fn number(v: &Value) -> Option<f64> {
    v.as_f64()
}

fn same_kind(a: &Value, b: &Value) -> bool {
    matches!(
        (a, b),
        (Value::Null, _)
            | (Value::Bool(_), Value::Bool(_))
            | (Value::Number(_), Value::Number(_))
            | (Value::String(_), Value::String(_))
    ) || std::mem::discriminant(a) == std::mem::discriminant(b)
}

fn binary(op: BinOp, a: &Value, b: &Value) -> Result<Value, ScriptError> {
    use BinOp::*;
    match op {
        Eq | Ne => {
            let equal = match (number(a), number(b)) {
                (Some(x), Some(y)) if a.is_number() && b.is_number() => x == y,
                _ => a == b,
            };
            Ok(Value::Bool(if op == Eq { equal } else { !equal }))
        }
        Lt | Le | Gt | Ge => {
            let ordering = match (a, b) {
                (Value::Number(_), Value::Number(_)) => number(a).partial_cmp(&number(b)),
                (Value::String(x), Value::String(y)) => Some(x.cmp(y)),
                _ => None,
            };
            let Some(ord) = ordering else {
                return err(format!("cannot compare {a} with {b}"));
            };
            let result = match op {
                Lt => ord.is_lt(),
                Le => ord.is_le(),
                Gt => ord.is_gt(),
                _ => ord.is_ge(),
            };
            Ok(Value::Bool(result))
        }
        Add if a.is_string() || b.is_string() => match (a, b) {
            (Value::String(x), Value::String(y)) => Ok(Value::String(format!("{x}{y}"))),
            (Value::String(x), Value::Number(y)) => Ok(Value::String(format!("{x}{y}"))),
            (Value::Number(x), Value::String(y)) => Ok(Value::String(format!("{x}{y}"))),
            _ => err(format!("cannot add {a} and {b}")),
        },
        Add | Sub | Mul | Div => {
            let (Some(x), Some(y)) = (number(a), number(b)) else {
                return err(format!("arithmetic needs numbers, got {a} and {b}"));
            };
            if op == Div && y == 0.0 {
                return err("division by zero");
            }
            let both_int = a.is_i64() && b.is_i64();
            if both_int && op != Div {
                let (x, y) = (a.as_i64().unwrap_or(0), b.as_i64().unwrap_or(0));
                let r = match op {
                    Add => x.checked_add(y),
                    Sub => x.checked_sub(y),
                    _ => x.checked_mul(y),
                };
                return r
                    .map(Value::from)
                    .ok_or_else(|| ScriptError("integer overflow".into()));
            }
            let r = match op {
                Add => x + y,
                Sub => x - y,
                Mul => x * y,
                _ => x / y,
            };
            serde_json::Number::from_f64(r)
                .map(Value::Number)
                .ok_or_else(|| ScriptError(format!("result {r} is not a finite number")))
        }
        And | Or => err("internal: logical operators are evaluated lazily"),
    }
}
