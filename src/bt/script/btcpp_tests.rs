//! The values BehaviorTree.CPP 4.10's scripts compute, checked on jamb's
//! language (what its `tests/script_parser_test.cpp` asserts, and the rules
//! read from its operators), and where jamb deliberately differs.

use super::*;

fn run_on(code: &str, bb: &Blackboard) -> Result<Value, String> {
    Script::parse(code)
        .map_err(|e| e.to_string())?
        .run(bb, &Enums::new())
        .map_err(|e| e.to_string())
}

fn run(code: &str) -> Result<Value, String> {
    run_on(code, &Blackboard::new())
}

fn num(f: f64) -> Result<Value, String> {
    Ok(Value::from(f))
}

fn int(i: i64) -> Result<Value, String> {
    Ok(Value::from(i))
}

fn yes(code: &str) {
    assert_eq!(run(code), Ok(Value::Bool(true)), "{code}");
}

fn no(code: &str) {
    assert_eq!(run(code), Ok(Value::Bool(false)), "{code}");
}

fn fails(code: &str, part: &str) {
    match run(code) {
        Err(e) => assert!(e.contains(part), "{code}: {e}"),
        Ok(v) => panic!("{code} gave {v}"),
    }
}

#[test]
fn number_literals() {
    assert_eq!(run("628"), int(628));
    assert_eq!(run("-628"), int(-628));
    assert_eq!(run("0x100"), int(256));
    assert_eq!(run("0X100"), int(256));
    // (3.14 through a string: clippy takes the literal for a rough pi.)
    let pi_ish: f64 = "3.14".parse().unwrap();
    assert_eq!(run("3.14"), num(pi_ish));
    assert_eq!(run("-3.14"), num(-pi_ish));
    assert_eq!(run("3.14e2"), num(314.0));
    assert_eq!(run("3.14e-2"), num(0.0314));
    assert_eq!(run("3e2"), num(300.0));
    assert_eq!(run("3e-2"), num(0.03));
    assert_eq!(run("3E+2"), num(300.0));
    assert_eq!(run("'hello world '"), Ok(Value::from("hello world ")));
}

#[test]
fn malformed_numbers_do_not_parse() {
    for bad in [
        "0X100g", "0X100.", "3foo", "65.", "65.43foo", "0x", "0xG", "3e", "3e+", ".5", "'hello",
        "", "   ", "\t\n\r",
    ] {
        assert!(Script::parse(bad).is_err(), "{bad:?} parsed");
    }
    let e = Script::parse("x := 0xFFFFFFFFFFFFFFFFF").unwrap_err();
    assert!(e.message.contains("too large"), "{e}");
    let e = Script::parse("x := 99999999999999999999").unwrap_err();
    assert!(e.message.contains("too large"), "{e}");
}

#[test]
fn garbage_never_panics() {
    // BehaviorTree.CPP issue 923: long invalid scripts.
    let mut script = String::new();
    for _ in 0..10 {
        script += "+6e66>6666.6+66\r6>6;6e62=6+6e66>66666'; en';o';o'; en'; ";
        script += "\x7fn\x7fr;6.6+66.H>6+6\u{80}6\x1e;@e66";
    }
    assert!(Script::parse(&script).is_err());
}

#[test]
fn deep_nesting_is_a_syntax_error_not_a_stack_overflow() {
    for deep in [
        "(".repeat(100_000),
        "!".repeat(100_000) + "true",
        "1".to_string() + &" + 1".repeat(100_000),
        "x := ".repeat(100_000) + "1",
    ] {
        let e = Script::parse(&deep).unwrap_err();
        assert!(e.message.contains("nests too deeply"), "{e}");
    }
    let sum = "1".to_string() + &" + 1".repeat(200);
    assert_eq!(run(&sum), int(201));
}

#[test]
fn booleans_are_numbers() {
    yes("true == 1");
    yes("false == 0");
    yes("true + 1 == 2");
    assert_eq!(run("true + 1"), int(2));
    assert_eq!(run("true * 2.5"), num(2.5));
    assert_eq!(run("-true"), int(-1));
    yes("(1 < 2) == 1");
    yes("true > false");
    assert_eq!(run("true & 3"), int(1));
    assert_eq!(run("'n' .. true"), Ok(Value::from("n1.000000")));
}

#[test]
fn strings_compare_with_numbers_as_numbers() {
    yes("'3' == 3");
    yes("3 == '3'");
    yes("'3.5' > 3");
    yes("'true' == 1");
    yes("'false' == 0");
    // As C++'s from_chars: the number the text starts with.
    yes("'3 m' == 3");
    no("'4' != 4");
    fails("'abc' == 3", "cannot compare");
    fails("' 3' == 3", "is not a number");
    // Two strings compare as strings, bytewise.
    yes("'10' < '9'");
    yes("'hello' < 'world'");
    no("'hello' > 'world'");
    no("'3' == '3.0'");
}

#[test]
fn equality_has_a_float_tolerance() {
    yes("0.1 + 0.2 == 0.3");
    yes("1 == 1.00000001");
    no("1 == 1.001");
    yes("1 != 1.001");
    // NaN fails no ordering test, as BehaviorTree.CPP writes them.
    yes("'nan' < 1");
    yes("'nan' > 1");
    no("'nan' == 1");
}

#[test]
fn comparisons_chain() {
    yes("1 < 2 < 3");
    yes("3 > 2 > 1");
    no("1 < 2 > 3");
    yes("5 == 5 == 5");
    yes("5 == 5 != 3");
    yes("1 <= 2 <= 3");
    yes("3 >= 2 >= 1");
    // Not (1 < 2) < 3 as C would read it: 3 < 2 fails the chain.
    no("1 < 3 < 2");
    // A false link stops the chain: the rest is not evaluated.
    no("2 < 1 < undefined_entry");
    fails("1 < 2 < undefined_entry", "neither");
    // Arithmetic and bitwise operators bind tighter than comparisons.
    yes("1 + 1 == 2 == 2");
    yes("6 & 3 == 2");
}

#[test]
fn concatenation() {
    let bb = Blackboard::new();
    assert_eq!(
        run_on("A := 'hello'; B := ' world'; A .. B", &bb),
        Ok(Value::from("hello world"))
    );
    assert_eq!(
        run_on("A .. ' ' .. B", &bb),
        Ok(Value::from("hello  world"))
    );
    assert_eq!(
        run_on("A:='65'; B:='66'; A..B", &bb),
        Ok(Value::from("6566"))
    );
    assert_eq!(run("65..'x'"), Ok(Value::from("65x")));
    assert_eq!(run("'x' .. 0.5"), Ok(Value::from("x0.500000")));
    assert_eq!(run("'x' .. -3"), Ok(Value::from("x-3")));
    fails("1 .. 2", "joins strings");
    assert_eq!(run("'a' + 'b'"), Ok(Value::from("ab")));
}

#[test]
fn bitwise_operators() {
    let bb = Blackboard::new();
    run_on("x := 3; y := 5", &bb).unwrap();
    assert_eq!(run_on("y & x", &bb), int(5 & 3));
    assert_eq!(run_on("y | x", &bb), int(5 | 3));
    assert_eq!(run_on("y ^ x", &bb), int(5 ^ 3));
    fails("5 ^ 5.1", "needs integers");
    fails("'a' & 1", "needs integers");
    assert_eq!(run("6 | 3 & 5"), int(7));
    assert_eq!(run("6.0 & 3"), int(2));
    assert_eq!(run("~0"), int(-1));
    assert_eq!(run("~5"), int(!5));
    // BehaviorTree.CPP truncates a real before complementing it.
    assert_eq!(run("~1.5"), int(-2));
    fails("~'a'", "needs an integer");
    fails("~1e19", "integer range");
    fails("0x7fffffffffffffff & 1", "too large");
}

#[test]
fn precedence_follows_btcpp() {
    assert_eq!(run("true && (6 | 0)"), Ok(Value::Bool(true)));
    yes("false || true && true");
    yes("false && true || true");
    assert_eq!(run("(2 + 3) * 4"), int(20));
    assert_eq!(run("2 * (3 + 4)"), int(14));
    assert_eq!(run("5 - 2 + 1"), int(4));
    assert_eq!(run("10 - 3 - 2"), int(5));
    assert_eq!(run("12 / 3 / 2"), int(2));
    assert_eq!(run("12 / 3 * 2"), int(8));
    assert_eq!(run("2 + 3 * 4 - 1"), int(13));
    assert_eq!(run("-(3 + 2)"), int(-5));
    assert_eq!(run("10 + -3"), int(7));
    assert_eq!(run("!!true"), Ok(Value::Bool(true)));
    assert_eq!(run("false ? 10 : 2 + 3"), int(5));
}

#[test]
fn arithmetic_is_on_doubles() {
    assert_eq!(run("7 / 2"), num(3.5));
    assert_eq!(run("6 / 3"), int(2));
    // A result past 2^53 is the double BehaviorTree.CPP computes.
    assert_eq!(run("9007199254740991 + 2"), num(9007199254740993.0));
    assert_eq!(run("4294967296 * 4294967296"), num(18446744073709551616.0));
    // An operand past 2^53 cannot be computed with exactly: an error there.
    fails("9007199254740993 + 0", "too large");
    fails("9007199254740993 == 0", "too large");
    // jamb's numbers are finite: no infinities, no NaN.
    fails("1 / 0", "division by zero");
    fails("0 / 0", "division by zero");
    fails("1e308 * 10", "not a finite number");
}

#[test]
fn assignment_keeps_the_entry_kind() {
    let bb = Blackboard::new();
    run_on("i := 1; f := 1.5; b := false; s := 'a'", &bb).unwrap();
    assert_eq!(run_on("i = true; i", &bb), int(1));
    assert_eq!(run_on("i = 4.0; i", &bb), int(4));
    fails_on("i = 2.5", &bb, "whole number");
    assert_eq!(run_on("i = '7'; i", &bb), int(7));
    fails_on("i = 'seven'", &bb, "cannot assign");
    assert_eq!(run_on("f = 2; f", &bb), num(2.0));
    assert_eq!(run_on("b = 1; b", &bb), Ok(Value::Bool(true)));
    assert_eq!(run_on("b = 'false'; b", &bb), Ok(Value::Bool(false)));
    fails_on("b = 2", &bb, "0 or 1");
    fails_on("s = 1.0", &bb, "cannot assign");
    fails_on("i = s", &bb, "cannot assign");
    assert_eq!(run_on("i += 1; i", &bb), int(8));
    fails_on("i /= 3", &bb, "whole number");
    assert_eq!(run_on("i /= 2; i", &bb), int(4));
    assert_eq!(run_on("f *= 2", &bb), num(4.0));
    assert_eq!(run_on("s += 'b'", &bb), Ok(Value::from("ab")));
    fails_on("s -= 'b'", &bb, "arithmetic needs numbers");
    fails_on("i += 'b'", &bb, "cannot assign");
    // `:=` replaces whatever the entry held.
    assert_eq!(run_on("s := 2; s", &bb), int(2));
}

fn fails_on(code: &str, bb: &Blackboard, part: &str) {
    match run_on(code, bb) {
        Err(e) => assert!(e.contains(part), "{code}: {e}"),
        Ok(v) => panic!("{code} gave {v}"),
    }
}

#[test]
fn an_entry_without_a_value_is_an_error() {
    let bb = Blackboard::new();
    bb.set("x", Value::Null).unwrap();
    for code in [
        "x < 0", "x == 0", "x > 0", "x + 1", "x += 1", "-x", "x .. 'a'",
    ] {
        assert!(run_on(code, &bb).is_err(), "{code}");
    }
}

#[test]
fn ternary_conditions() {
    assert_eq!(run("true ? 1 : 2"), int(1));
    assert_eq!(run("false ? 1 : 2"), int(2));
    assert_eq!(run("2 ? 1 : 2"), int(1));
    assert_eq!(run("'1' ? 'yes' : 'no'"), Ok(Value::from("yes")));
    assert_eq!(run("'0' ? 'yes' : 'no'"), Ok(Value::from("no")));
    fails("'yes' ? 1 : 2", "needs a condition");
}

#[test]
fn dots_are_not_part_of_names() {
    let bb = Blackboard::new();
    bb.set("A", Value::from("a")).unwrap();
    bb.set("B", Value::from("b")).unwrap();
    assert_eq!(run_on("A..B", &bb), Ok(Value::from("ab")));
    assert!(Script::parse("a.b").is_err());
    // Only a name can be assigned; jamb refuses the rest when it loads.
    for bad in [
        " 'hello' = 'world' ",
        " 'hello' = 2.0 ",
        " 3.0 = 2.0 ",
        "a + b := 1",
    ] {
        assert!(Script::parse(bad).is_err(), "{bad}");
    }
}

#[test]
fn empty_statements_are_skipped() {
    let bb = Blackboard::new();
    assert_eq!(run_on("a:=1;;; b:=2;;", &bb), int(2));
    assert_eq!(run_on("a:=10; b:=20; a+b", &bb), int(30));
}
