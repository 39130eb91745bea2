# Ported from BehaviorTree.CPP tests/gtest_decorator.cpp, TEST(Decorator, DelayWithXML).
# The test allows 80 to 200 ms of wall time; here time is virtual, 10 ms a tick.
description: "Delay (delay_msec 100) runs without ticking its child until 100 ms have passed, then ticks it once."
inline:
  trees:
    Main:
      root:
        Delay: { delay_msec: 100, child: TestA }
mocks:
  TestA: [success]
expect:
  status: success
  ticks: { min: 10, max: 12 }
  ticked: { TestA: 1 }
