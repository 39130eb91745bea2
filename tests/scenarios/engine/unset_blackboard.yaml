# UnsetBlackboard removes an entry: a script that reads it afterwards sees it unset, and a
# new write may give it another type.
description: "UnsetBlackboard removes an entry, which can then be written again with another type."
inline:
  trees:
    Main:
      root:
        Sequence:
          - SetBlackboard: { output_key: counter, value: 3 }
          - UnsetBlackboard: { key: counter }
          - Fallback:
              - ScriptCondition: { code: "counter == 3" }
              - Script: { code: "gone := 'yes'" }
          - SetBlackboard: { output_key: counter, value: "three" }
          - UnsetBlackboard: { key: "{never_set}" }
expect:
  status: success
  blackboard: { gone: "yes", counter: "three" }
