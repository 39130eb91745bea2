# Ported from BehaviorTree.CPP tests/gtest_enums.cpp, TEST(Enums, SwitchNodeWithEnum).
description: "A Switch4 over an entry holding an enum takes the case written with that enum's name."
enums: [Red, Blue, Green, Undefined]
inline:
  trees:
    Main:
      root:
        Sequence:
          - Script: { code: " my_color := Blue " }
          - Switch4:
              variable: "{my_color}"
              case_1: Red
              case_2: Blue
              case_3: Green
              case_4: Undefined
              children:
                - AlwaysFailure: { name: case_red }
                - AlwaysSuccess: { name: case_blue }
                - AlwaysFailure: { name: case_green }
                - AlwaysFailure: { name: case_undefined }
                - AlwaysFailure: { name: default_case }
expect:
  status: success
