# From BehaviorTree.CPP 4.10, tests/gtest_ports.cpp, TEST(PortTest, Default_Issues_767).
# BehaviorTree.CPP declares ports of std::optional and shared_ptr types with an
# empty default (nullopt, nullptr). jamb has no such types; the closest is a
# `null` default, which means no default: the port's entry stays unset.
description: "Ports declared with a null default load, and a call that leaves them out finds them unset."
inline:
  main: Main
  trees:
    NodeWithEmptyDefaults:
      ports:
        opt_A: { type: Point2D, default: null }
        opt_B: { type: string, default: null }
        ptr_A: { type: Point2D, default: null }
        ptr_B: { type: string, default: null }
      root:
        Sequence:
          # Reading an unset entry is a script error: each read fails, so each
          # Inverter succeeds only if the port is unset.
          - Inverter: { ScriptCondition: { code: "opt_A == opt_A" } }
          - Inverter: { ScriptCondition: { code: "opt_B == opt_B" } }
          - Inverter: { ScriptCondition: { code: "ptr_A == ptr_A" } }
          - Inverter: { ScriptCondition: { code: "ptr_B == ptr_B" } }
    Main:
      root: NodeWithEmptyDefaults
expect:
  status: success
