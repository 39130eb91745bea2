# Ported from BehaviorTree.CPP tests/gtest_preconditions.cpp, TEST(Preconditions, Remapping).
description: "A _skipIf on a subtree call reads the calling tree's remapped port: true from an output, from a script and as a literal, so Sub2 runs three times."
inline:
  main: Main
  trees:
    Main:
      root:
        Sequence:
          - SimpleOutput: { output: "{param}" }
          - Script: { code: "value:=true" }
          - Sub1: { param: "{param}" }
          - Sub1: { param: "{value}" }
          - Sub1: { param: "true" }
          - TestA
    Sub1:
      ports:
        param: { type: bool }
      root:
        Sequence:
          - SubTree: { id: Sub2, _skipIf: "param != true" }
    Sub2:
      root: TestB
mocks:
  SimpleOutput: [{success: {outputs: {output: true}}}]
  TestA: [success]
  TestB: [success]
expect:
  status: success
  calls: { TestA: 1, TestB: 3 }
