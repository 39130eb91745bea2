//! Evaluation of scripts over a blackboard scope.
//!
//! Values follow BehaviorTree.CPP 4.10: booleans are the numbers 1 and 0,
//! arithmetic is done on doubles, a string meets a number in a comparison
//! as the number it starts with. jamb keeps its own representation: `true`
//! and comparison results stay booleans, and arithmetic on integers whose
//! result is a (safe) integer stays an integer, so typed ports still read
//! them. Where BehaviorTree.CPP would produce infinity or NaN (a division by
//! zero), jamb reports an error: blackboard numbers are finite.

use std::collections::BTreeSet;

use crate::bt::blackboard::Blackboard;
use crate::bt::ports::Value;

use super::ast::{AssignOp, BinOp, CmpOp, Expr, UnaryOp};
use super::values::{
    condition, integer, join, leading_number, number, numeric, numeric_value, to_number, truthy,
};

/// Names that stand for themselves when no entry has that name: failure
/// reasons and statuses. Their value is their name as a string.
pub type Enums = BTreeSet<String>;

/// A run-time error: a type error, an undefined entry, a division by zero.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct ScriptError(pub String);

pub(super) fn err<T>(message: impl Into<String>) -> Result<T, ScriptError> {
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
        Expr::Unary(op, inner) => unary(*op, &eval(inner, bb, enums)?),
        // `&&` and `||` do not evaluate their right side when the left one
        // decides (BehaviorTree.CPP evaluates both).
        Expr::Binary(BinOp::And, a, b) => {
            if !condition(&eval(a, bb, enums)?, "&&")? {
                return Ok(Value::Bool(false));
            }
            Ok(Value::Bool(condition(&eval(b, bb, enums)?, "&&")?))
        }
        Expr::Binary(BinOp::Or, a, b) => {
            if condition(&eval(a, bb, enums)?, "||")? {
                return Ok(Value::Bool(true));
            }
            Ok(Value::Bool(condition(&eval(b, bb, enums)?, "||")?))
        }
        Expr::Binary(op, a, b) => {
            let left = eval(a, bb, enums)?;
            let right = eval(b, bb, enums)?;
            binary(*op, &left, &right)
        }
        Expr::Compare(first, rest) => {
            let mut left = eval(first, bb, enums)?;
            for (op, operand) in rest {
                let right = eval(operand, bb, enums)?;
                if !compare(*op, &left, &right)? {
                    return Ok(Value::Bool(false));
                }
                left = right;
            }
            Ok(Value::Bool(true))
        }
        Expr::Ternary(c, a, b) => {
            if ternary_condition(&eval(c, bb, enums)?)? {
                eval(a, bb, enums)
            } else {
                eval(b, bb, enums)
            }
        }
        Expr::Assign(op, name, value) => {
            let new = eval(value, bb, enums)?;
            let result = match op {
                AssignOp::Create => new,
                AssignOp::Set => match bb.get(name) {
                    Some(old) => convert_to(name, &old, new)?,
                    // An entry a port names exists, empty, from the build.
                    None if bb.exists(name) => new,
                    None => return err(format!("'{name}' does not exist; use ':=' to create it")),
                },
                AssignOp::Update(bin) => {
                    let Some(old) = bb.get(name) else {
                        return err(format!("'{name}' is not set"));
                    };
                    if old.is_null() {
                        return err(format!("'{name}' holds no value"));
                    }
                    let sum = binary(*bin, &old, &new)?;
                    if old.is_string() != sum.is_string() {
                        return err(format!(
                            "cannot assign {sum} to '{name}', which holds {old}"
                        ));
                    }
                    convert_to(name, &old, sum)?
                }
            };
            bb.set(name, result.clone())
                .map_err(|e| ScriptError(e.to_string()))?;
            Ok(result)
        }
    }
}

/// The value `new` becomes when assigned to an entry holding `old`: the
/// entry keeps its kind (BehaviorTree.CPP's `copyInto`). A number keeps
/// being an integer or a boolean when the new value is one exactly; a
/// string assigned to a number is read as one.
fn convert_to(name: &str, old: &Value, new: Value) -> Result<Value, ScriptError> {
    let refuse = |why: &str| {
        err(format!(
            "cannot assign {new} to '{name}', which holds {old}{why}"
        ))
    };
    if old.is_null() {
        return Ok(new);
    }
    if !numeric(old) {
        let same = std::mem::discriminant(old) == std::mem::discriminant(&new);
        return if same { Ok(new) } else { refuse("") };
    }
    let value = match &new {
        Value::String(s) => match to_number(s) {
            Some(f) => f,
            None => return refuse(": the text is not a number"),
        },
        v if numeric(v) => number(v)?,
        _ => return refuse(""),
    };
    match old {
        Value::Bool(_) if value == 0.0 || value == 1.0 => Ok(Value::Bool(value == 1.0)),
        Value::Bool(_) => refuse(": a boolean takes 0 or 1"),
        v if v.is_i64() || v.is_u64() => match integer(value) {
            Some(i) => Ok(Value::from(i)),
            None => refuse(": an integer takes a whole number"),
        },
        _ => numeric_value(value, false),
    }
}

fn unary(op: UnaryOp, v: &Value) -> Result<Value, ScriptError> {
    if !numeric(v) {
        let what = match op {
            UnaryOp::Not => "'!' needs true or false",
            UnaryOp::Neg => "'-' needs a number",
            UnaryOp::Complement => "'~' needs an integer",
        };
        return err(format!("{what}, got {v}"));
    }
    let x = number(v)?;
    match op {
        UnaryOp::Not => Ok(Value::Bool(!truthy(v).unwrap_or(false))),
        UnaryOp::Neg => numeric_value(-x, !v.is_f64()),
        UnaryOp::Complement => {
            // BehaviorTree.CPP truncates a real towards zero here.
            let Some(i) = integer(x.trunc()) else {
                return err(format!("'~' needs a number in the integer range, got {v}"));
            };
            numeric_value(!i as f64, true)
        }
    }
}

/// A ternary's condition: a number (non-zero is true) or a string that
/// starts with one, as BehaviorTree.CPP reads it.
fn ternary_condition(v: &Value) -> Result<bool, ScriptError> {
    match v {
        Value::String(s) => match leading_number(s) {
            Some(f) => Ok(f != 0.0),
            None => err(format!("'?:' needs a condition, got {v}")),
        },
        _ => condition(v, "?:"),
    }
}

/// Compares two values as BehaviorTree.CPP does: numbers (booleans are 1
/// and 0) with a tolerance of a float's epsilon for `==` and `!=`, strings
/// bytewise, and a string with a number as the number the string reads as.
fn compare(op: CmpOp, a: &Value, b: &Value) -> Result<bool, ScriptError> {
    let cannot = |why: &str| ScriptError(format!("cannot compare {a} with {b}{why}"));
    let as_number =
        |s: &str| to_number(s).ok_or_else(|| cannot(&format!(": '{s}' is not a number")));
    if let (Value::String(x), Value::String(y)) = (a, b) {
        return Ok(holds(op, x.as_bytes(), y.as_bytes(), |p, q| p == q));
    }
    let (x, y) = match (a, b) {
        (x, y) if numeric(x) && numeric(y) => (number(x)?, number(y)?),
        (Value::String(s), y) if numeric(y) => (as_number(s)?, number(y)?),
        (x, Value::String(s)) if numeric(x) => (number(x)?, as_number(s)?),
        _ => return Err(cannot("")),
    };
    let epsilon = f64::from(f32::EPSILON);
    Ok(holds(op, &x, &y, |p, q| (p - q).abs() <= epsilon))
}

/// BehaviorTree.CPP's comparison: each operator fails on the opposite test
/// (so a NaN, read from the string `nan`, behaves as it does there).
fn holds<T: PartialOrd + ?Sized>(op: CmpOp, x: &T, y: &T, same: impl Fn(&T, &T) -> bool) -> bool {
    use std::cmp::Ordering::{Equal, Greater, Less};
    let order = x.partial_cmp(y);
    match op {
        CmpOp::Eq => same(x, y),
        CmpOp::Ne => !same(x, y),
        CmpOp::Lt => !matches!(order, Some(Greater | Equal)),
        CmpOp::Gt => !matches!(order, Some(Less | Equal)),
        CmpOp::Le => order != Some(Greater),
        CmpOp::Ge => order != Some(Less),
    }
}

fn binary(op: BinOp, a: &Value, b: &Value) -> Result<Value, ScriptError> {
    use BinOp::*;
    if a.is_null() || b.is_null() {
        return err(format!("an operand of {} holds no value", symbol(op)));
    }
    match op {
        Concat => match (a, b) {
            (Value::String(_), _) | (_, Value::String(_))
                if (a.is_string() || numeric(a)) && (b.is_string() || numeric(b)) =>
            {
                Ok(Value::String(format!("{}{}", join(a), join(b))))
            }
            _ => err(format!("'..' joins strings, got {a} and {b}")),
        },
        // jamb also joins a string and a number with `+` (BehaviorTree.CPP
        // only strings), writing the number as it is written in YAML.
        Add if a.is_string() || b.is_string() => match (a, b) {
            (Value::String(x), Value::String(y)) => Ok(Value::String(format!("{x}{y}"))),
            (Value::String(x), Value::Number(y)) => Ok(Value::String(format!("{x}{y}"))),
            (Value::Number(x), Value::String(y)) => Ok(Value::String(format!("{x}{y}"))),
            _ => err(format!("cannot add {a} and {b}")),
        },
        BitAnd | BitOr | BitXor => {
            if !numeric(a) || !numeric(b) {
                return err(format!("'{}' needs integers, got {a} and {b}", symbol(op)));
            }
            let (Some(x), Some(y)) = (integer(number(a)?), integer(number(b)?)) else {
                return err(format!(
                    "'{}' needs integers, got {a} and {b}: a bitwise operator is not allowed on \
                     a number that is not an integer",
                    symbol(op)
                ));
            };
            let r = match op {
                BitAnd => x & y,
                BitOr => x | y,
                _ => x ^ y,
            };
            numeric_value(r as f64, true)
        }
        Add | Sub | Mul | Div => {
            if !numeric(a) || !numeric(b) {
                return err(format!("arithmetic needs numbers, got {a} and {b}"));
            }
            let (x, y) = (number(a)?, number(b)?);
            if op == Div && y == 0.0 {
                return err("division by zero");
            }
            let r = match op {
                Add => x + y,
                Sub => x - y,
                Mul => x * y,
                _ => x / y,
            };
            numeric_value(r, !a.is_f64() && !b.is_f64())
        }
        And | Or => err("internal: logical operators are evaluated lazily"),
    }
}

fn symbol(op: BinOp) -> &'static str {
    match op {
        BinOp::Or => "||",
        BinOp::And => "&&",
        BinOp::BitOr => "|",
        BinOp::BitXor => "^",
        BinOp::BitAnd => "&",
        BinOp::Add => "+",
        BinOp::Sub => "-",
        BinOp::Concat => "..",
        BinOp::Mul => "*",
        BinOp::Div => "/",
    }
}
