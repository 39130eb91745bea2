//! Conversion of YAML nodes to JSON-like values with YAML 1.2 core-schema
//! typing of plain scalars.

use serde_json::{Map, Number, Value};

use super::node::{YamlKind, YamlNode};

impl YamlNode {
    /// The node as a value: plain scalars become null, booleans, integers or
    /// floats when they read as such; quoted scalars are always strings.
    pub fn to_value(&self) -> Value {
        match &self.kind {
            YamlKind::Scalar { text, plain: true } => plain_scalar_value(text),
            YamlKind::Scalar { text, plain: false } => Value::String(text.clone()),
            YamlKind::Seq(items) => Value::Array(items.iter().map(YamlNode::to_value).collect()),
            YamlKind::Map(entries) => {
                let mut map = Map::new();
                for (k, v) in entries {
                    let key = match k.to_value() {
                        Value::String(s) => s,
                        other => other.to_string(),
                    };
                    map.insert(key, v.to_value());
                }
                Value::Object(map)
            }
        }
    }
}

/// Types a plain scalar by the YAML 1.2 core schema. Infinities and NaN stay
/// text, since JSON values cannot hold them.
pub fn plain_scalar_value(text: &str) -> Value {
    match text {
        "" | "~" | "null" | "Null" | "NULL" => return Value::Null,
        "true" | "True" | "TRUE" => return Value::Bool(true),
        "false" | "False" | "FALSE" => return Value::Bool(false),
        _ => {}
    }
    if let Ok(i) = text.parse::<i64>() {
        return Value::Number(i.into());
    }
    if let Some(hex) = text.strip_prefix("0x") {
        if let Ok(i) = i64::from_str_radix(hex, 16) {
            return Value::Number(i.into());
        }
    }
    if looks_numeric(text) {
        if let Ok(f) = text.parse::<f64>() {
            if let Some(n) = Number::from_f64(f) {
                return Value::Number(n);
            }
        }
    }
    Value::String(text.to_string())
}

/// Rust's float parser accepts words like `inf` and `nan`; YAML does not.
fn looks_numeric(text: &str) -> bool {
    let t = text.strip_prefix(['-', '+']).unwrap_or(text);
    t.starts_with(|c: char| c.is_ascii_digit() || c == '.')
        && t.chars()
            .all(|c| c.is_ascii_digit() || matches!(c, '.' | 'e' | 'E' | '-' | '+'))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn core_schema() {
        assert_eq!(plain_scalar_value("3"), Value::from(3));
        assert_eq!(plain_scalar_value("-2.5"), Value::from(-2.5));
        assert_eq!(plain_scalar_value("true"), Value::from(true));
        assert_eq!(plain_scalar_value("~"), Value::Null);
        assert_eq!(plain_scalar_value("nan"), Value::from("nan"));
        assert_eq!(plain_scalar_value("1e3"), Value::from(1000.0));
        assert_eq!(plain_scalar_value("door"), Value::from("door"));
    }
}
