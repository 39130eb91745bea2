//! How script operators see blackboard values: as BehaviorTree.CPP 4.10's
//! numbers (doubles, with booleans as 1 and 0), strings read as numbers, and
//! numbers written into strings.

use crate::bt::ports::Value;

use super::eval::{err, ScriptError};

/// The largest integer a double holds exactly; BehaviorTree.CPP refuses to
/// compute with a larger one (it would lose precision).
const MAX_EXACT: f64 = 9_007_199_254_740_991.0;

/// Whether operators take the value as a number: numbers and booleans.
pub fn numeric(v: &Value) -> bool {
    v.is_number() || v.is_boolean()
}

/// A numeric value as the double BehaviorTree.CPP computes with.
pub fn number(v: &Value) -> Result<f64, ScriptError> {
    let too_large = || err(format!("{v} is too large to compute with exactly"));
    match v {
        Value::Bool(b) => Ok(if *b { 1.0 } else { 0.0 }),
        Value::Number(n) => match (n.as_i64(), n.as_u64(), n.as_f64()) {
            (Some(i), _, _) if (i as f64).abs() > MAX_EXACT => too_large(),
            (None, Some(_), _) => too_large(),
            (_, _, Some(f)) => Ok(f),
            _ => err(format!("{v} is not a number")),
        },
        _ => err(format!("{v} is not a number")),
    }
}

/// A double as an integer, when it is a whole number in the integer range.
pub fn integer(f: f64) -> Option<i64> {
    // -2^63 ..< 2^63, both exact as doubles.
    let bound = -(i64::MIN as f64);
    let in_range = (-bound..bound).contains(&f);
    (in_range && f.fract() == 0.0).then_some(f as i64)
}

/// A result as a blackboard value: an integer when it was computed from
/// integers and is one exactly, otherwise a real; never infinite or NaN.
pub fn numeric_value(r: f64, from_integers: bool) -> Result<Value, ScriptError> {
    if from_integers && r.fract() == 0.0 && r.abs() <= MAX_EXACT {
        return Ok(Value::from(r as i64));
    }
    serde_json::Number::from_f64(r)
        .map(Value::Number)
        .ok_or_else(|| ScriptError(format!("the result {r} is not a finite number")))
}

/// A value as a condition: booleans, and numbers (non-zero is true).
pub fn truthy(value: &Value) -> Option<bool> {
    match value {
        Value::Bool(b) => Some(*b),
        Value::Number(n) => n.as_f64().map(|f| f != 0.0),
        _ => None,
    }
}

/// [`truthy`], or an error naming the operator.
pub fn condition(value: &Value, op: &str) -> Result<bool, ScriptError> {
    truthy(value).ok_or_else(|| ScriptError(format!("'{op}' needs true or false, got {value}")))
}

/// A string compared with (or assigned to) a number: `true` and `false` are
/// 1 and 0, anything else is the number it starts with.
pub fn to_number(s: &str) -> Option<f64> {
    match s {
        "true" => Some(1.0),
        "false" => Some(0.0),
        _ => leading_number(s),
    }
}

/// The number a string starts with, as C++'s `from_chars` reads it: an
/// optional `-`, digits with an optional fraction and exponent, or `inf`
/// and `nan`; `"3 m"` is 3, `" 3"` and `"+3"` are not numbers.
pub fn leading_number(s: &str) -> Option<f64> {
    let b = s.as_bytes();
    let at = |i: usize| b.get(i).copied();
    let digits = |mut i: usize| {
        while at(i).is_some_and(|c| c.is_ascii_digit()) {
            i += 1;
        }
        i
    };
    let sign = usize::from(at(0) == Some(b'-'));
    let lower = s[sign..].to_ascii_lowercase();
    if lower.starts_with("inf") || lower.starts_with("nan") {
        let f = if lower.starts_with("nan") {
            f64::NAN
        } else {
            f64::INFINITY
        };
        return Some(if sign == 1 { -f } else { f });
    }
    let whole = digits(sign);
    let mut end = whole;
    if at(end) == Some(b'.') {
        end = digits(end + 1);
    }
    if end - sign - usize::from(end > whole) == 0 {
        return None;
    }
    if matches!(at(end), Some(b'e' | b'E')) {
        let mut j = end + 1;
        if matches!(at(j), Some(b'+' | b'-')) {
            j += 1;
        }
        let after = digits(j);
        if after > j {
            end = after;
        }
    }
    let f: f64 = s[..end].parse().ok()?;
    f.is_finite().then_some(f)
}

/// A value written into a string by `..`, as BehaviorTree.CPP writes it:
/// integers in full, reals with six decimals (`%f`), booleans as the reals
/// 1 and 0.
pub fn join(v: &Value) -> String {
    match v {
        Value::String(s) => s.clone(),
        Value::Bool(b) => format!("{:.6}", if *b { 1.0 } else { 0.0 }),
        Value::Number(n) if n.is_f64() => format!("{:.6}", n.as_f64().unwrap_or(0.0)),
        other => other.to_string(),
    }
}
