# Ported from BehaviorTree.CPP tests/gtest_preconditions.cpp, TEST(PreconditionsDecorator, CanRunChildrenMultipleTimes).
description: "Inside a Repeat the condition is checked anew on each cycle: TestA runs on the first and third, not the second."
inline:
  trees:
    Main:
      root:
        ReactiveSequence:
          - Stepper
          - Sequence:
              - Script: { code: "A:=0" }
              - Script: { code: "B:=0" }
              - Script: { code: "C:=1" }
              - Repeat:
                  num_cycles: 3
                  child:
                    Sequence:
                      - Precondition: { if: " A==0 ", else: SUCCESS, child: TestA }
                      - KeepRunning: { _while: "C==0" }
                      - KeepRunning: { _while: "B==0" }
mocks:
  Stepper: [{script: "true"}, {script: "A := 1; B := 1; C := 0"}, {script: "A := 0; C := 1"}]
  KeepRunning: [running]
  TestA: [success]
expect:
  status: success
  statuses: [running, running, success]
  calls: { TestA: 2 }
