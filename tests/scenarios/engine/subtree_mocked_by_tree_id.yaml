description: "A mock keyed by a tree's name replaces every call of that tree, whatever the call's name, and writes the call's outputs to the caller's entries; other trees run."
inline:
  main: Main
  trees:
    Main:
      root:
        Sequence:
          - SubTree: { id: Pick, name: first_grasp, handle: "{h1}" }
          - Pick: { name: second_grasp, handle: "{h2}" }
          - ScriptCondition: { code: "h1 == 'lever' && h2 == 'lever'" }
    Pick:
      ports: { handle: { type: string, direction: output } }
      root: AlwaysFailure
mocks:
  Pick: [{ success: { outputs: { handle: lever } } }]
expect:
  status: success
  calls: { first_grasp: 1, second_grasp: 1 }
  blackboard: { h1: lever, h2: lever }
