//! The scripting language of `Script`, `ScriptCondition` and the pre/post
//! conditions (BehaviorTree.CPP v4 semantics).
//!
//! Statements are separated by `;`. Expressions: numbers (`3`, `0x100`,
//! `3.14e-2`), strings (`'text'` or `"text"`), `true`/`false` (the numbers 1
//! and 0 to every operator), blackboard entries by name, named enums
//! (failure reasons and statuses, e.g. `GripperSlipped`, `SUCCESS`),
//! `:=` (create or overwrite an entry), `=` (assign an existing entry),
//! `+= -= *= /=`, `+ - * /` (`+` also joins strings), `..` (joins strings),
//! `& | ^ ~` (on integers), `== != < <= > >=` (chained: `1 < x < 3`),
//! `&& || !`, `cond ? a : b`, and parentheses. The values are
//! BehaviorTree.CPP 4.10's; see `eval` for where jamb's representation
//! differs.

mod ast;
#[cfg(test)]
mod btcpp_tests;
mod eval;
mod lexer;
mod parser;
mod values;

pub use ast::Expr;
pub use eval::{eval_script, Enums, ScriptError};
pub use parser::{parse_script, SyntaxError};

use std::sync::Arc;

use super::blackboard::Blackboard;
use super::ports::Value;

/// A parsed script ready to run against a blackboard scope.
#[derive(Debug, Clone)]
pub struct Script {
    pub source: String,
    statements: Arc<Vec<Expr>>,
}

/// Scripts are equal when their source is.
impl PartialEq for Script {
    fn eq(&self, other: &Self) -> bool {
        self.source == other.source
    }
}

impl Script {
    pub fn parse(source: &str) -> Result<Script, SyntaxError> {
        Ok(Script {
            source: source.to_string(),
            statements: Arc::new(parse_script(source)?),
        })
    }

    /// Runs every statement; the value of the last one is the result.
    pub fn run(&self, blackboard: &Blackboard, enums: &Enums) -> Result<Value, ScriptError> {
        eval_script(&self.statements, blackboard, enums)
    }

    /// Runs the script and reads its result as a condition.
    pub fn test(&self, blackboard: &Blackboard, enums: &Enums) -> Result<bool, ScriptError> {
        let value = self.run(blackboard, enums)?;
        values::truthy(&value)
            .ok_or_else(|| ScriptError(format!("'{}' is {value}, not true or false", self.source)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn enums() -> Enums {
        ["GripperSlipped", "SUCCESS"]
            .iter()
            .map(|s| s.to_string())
            .collect()
    }

    fn run(code: &str, bb: &Blackboard) -> Result<Value, String> {
        Script::parse(code)
            .map_err(|e| e.to_string())?
            .run(bb, &enums())
            .map_err(|e| e.to_string())
    }

    #[test]
    fn precedence_and_arithmetic() {
        let bb = Blackboard::new();
        assert_eq!(run("1 + 2 * 3", &bb), Ok(Value::from(7)));
        assert_eq!(run("(1 + 2) * 3", &bb), Ok(Value::from(9)));
        assert_eq!(run("7 / 2", &bb), Ok(Value::from(3.5)));
        assert_eq!(run("-2 - -3", &bb), Ok(Value::from(1)));
        assert_eq!(run("1 < 2 && 2 <= 2 || false", &bb), Ok(Value::Bool(true)));
        assert_eq!(run("!(1 == 1.0)", &bb), Ok(Value::Bool(false)));
        assert_eq!(run("3 > 2 ? 'big' : 'small'", &bb), Ok(Value::from("big")));
        assert_eq!(run("'door' + ' ' + 2", &bb), Ok(Value::from("door 2")));
        assert_eq!(
            run("true || undefined_entry", &bb),
            Ok(Value::Bool(true)),
            "|| is lazy"
        );
    }

    #[test]
    fn assignment() {
        let bb = Blackboard::new();
        assert_eq!(run("x := 1; x += 2; x *= 4; x", &bb), Ok(Value::from(12)));
        assert_eq!(run("x = 5; x -= 1", &bb), Ok(Value::from(4)));
        assert_eq!(bb.get("x"), Some(Value::from(4)));
        assert!(run("y = 1", &bb).unwrap_err().contains("use ':='"));
        // An entry created empty by a port that names it may be assigned.
        bb.declare("y", &crate::bt::ports::PortType::Int);
        assert_eq!(run("y = 1", &bb), Ok(Value::from(1)));
        assert!(run("y := 'one'", &bb)
            .unwrap_err()
            .contains("holds int values"));
        assert!(run("x = 'text'", &bb)
            .unwrap_err()
            .contains("cannot assign"));
    }

    #[test]
    fn enums_and_errors() {
        let bb = Blackboard::new();
        bb.set("last_failure", Value::from("GripperSlipped"))
            .unwrap();
        assert_eq!(
            run("last_failure == GripperSlipped", &bb),
            Ok(Value::Bool(true))
        );
        assert_eq!(run("last_failure != SUCCESS", &bb), Ok(Value::Bool(true)));
        assert!(run("last_failure == GriperSlipped", &bb)
            .unwrap_err()
            .contains("neither"));
        assert!(run("1 / 0", &bb).unwrap_err().contains("division by zero"));
        assert!(run("'a' < 1", &bb).unwrap_err().contains("cannot compare"));
        assert!(run("!'a'", &bb)
            .unwrap_err()
            .contains("needs true or false"));
        assert!(run("'a' * 2", &bb)
            .unwrap_err()
            .contains("arithmetic needs numbers"));
    }

    #[test]
    fn syntax_errors_have_offsets() {
        let e = Script::parse("x := (1 + ").unwrap_err();
        assert_eq!(e.offset, 10, "{e}");
        let e = Script::parse("x := 1 y := 2").unwrap_err();
        assert_eq!(e.offset, 7, "{e}");
        assert!(Script::parse("a ? b").is_err());
        assert!(Script::parse("'open").is_err());
        assert!(Script::parse("").is_err());
        assert!(Script::parse("x $ 1").is_err());
    }
}
