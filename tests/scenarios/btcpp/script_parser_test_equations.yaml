# From BehaviorTree.CPP 4.10, tests/script_parser_test.cpp, TEST(ParserTest, Equations):
# arithmetic, updates, bitwise operators, strings, comparisons, booleans and a string compared
# with a number. Each ScriptCondition is one of that test's expectations.
# jamb differences: `'hello' = 'world'`, `'hello' = 2.0` and `3.0 = 2.0` are refused when the
# tree loads (a syntax error) where BehaviorTree.CPP throws when the script runs; jamb keeps
# true/false as booleans in the blackboard (v1, v2), which every operator reads as 1 and 0.
description: BehaviorTree.CPP's script equations compute the same values in jamb.
inline:
  trees:
    Main:
      root:
        Sequence:
          - Script: { code: "x:= 3; y:=5; sum := x+y" }
          - ScriptCondition: { code: "sum == 8 && x == 3 && y == 5" }
          - ScriptCondition: { code: "(x+=1) == 4 && x == 4" }
          - ScriptCondition: { code: "(x += 1) == 5 && x == 5" }
          - ScriptCondition: { code: "(x-=1) == 4 && x == 4" }
          - ScriptCondition: { code: "(x -= 1) == 3 && x == 3" }
          - ScriptCondition: { code: "(x*=2) == 6 && x == 6" }
          - ScriptCondition: { code: "-x == -6" }
          - ScriptCondition: { code: "(x/=2) == 3 && x == 3" }
          - ScriptCondition: { code: "y == 5 && y/2 == 2.5 && y*2 == 10 && y-x == 2" }
          - ScriptCondition: { code: "(y & x) == 1 && (y | x) == 7 && (y ^ x) == 6" }
          - Inverter: { Script: { code: "bad := y ^ 5.1" } }
          - Script: { code: "A:='hello'; B:=' '; C:='world'; joined := A+B+C" }
          - Script: { code: "A= '   right'; B= ' center '; C= 'left    '  " }
          - Inverter: { Script: { code: "x=A" } }
          - Inverter: { Script: { code: "x='msg'" } }
          - Inverter: { Script: { code: "A=1.0" } }
          - Inverter: { Script: { code: "new_var=69" } }
          - ScriptCondition: { code: "x < y && y > x && y != x && (y == x) == 0" }
          - ScriptCondition: { code: "'hello' == 'hello' && 'hello' != 'world' && 'hello' < 'world'" }
          - ScriptCondition: { code: "('hello' > 'world') == 0" }
          - ScriptCondition: { code: "(x > y) != 1 && (y < x) != 1 && (y == x) != 1" }
          - Script: { code: "t1 := y == x ? 'T' : 'F'; t2 := y != x ? 'T' : 'F'" }
          - ScriptCondition: { code: "(y == x) == 0 && (y == 5) == 1 && (x == 3) == 1" }
          - ScriptCondition: { code: "true == 1" }
          - Script: { code: "quoted := 'true'" }
          - Script: { code: "v1:= true; v2:= false" }
          - ScriptCondition: { code: "v1 == 1 && v2 == 0" }
          - ScriptCondition: { code: "(v2 = true) == 1 && (v2 = !false) == 1 && (v2 = !v2) == 0" }
          - ScriptCondition: { code: "(v1 && v2) == 0 && (v1 || v2) == 1" }
          - ScriptCondition: { code: "((y == x) && (x == 3)) == 0 && ((y == x) || (x == 3)) == 1" }
          - ScriptCondition: { code: "( y == x  &&  x == 3 ) == 0 && ( y == x  ||  x == 3 ) == 1" }
          - ScriptCondition: { code: " par1:='3'; par2:=3; par1==par2" }
          - ScriptCondition: { code: " par1:='3'; par2:=4; par1!=par2" }
expect:
  status: success
  blackboard:
    { x: 3, y: 5, A: "   right", B: " center ", C: "left    ", joined: hello world,
      t1: F, t2: T, quoted: "true", v1: true, v2: false, bad: ~, new_var: ~ }
