description: A subtree has its own scope; only remapped ports reach the parent, literals and defaults stay inside.
inline:
  main: Main
  trees:
    Main:
      root:
        Sequence:
          - Inner: { value_out: "{result}", input: 7 }
          - SubTree: { id: Inner, value_out: "{second}" }
    Inner:
      ports: { input: 3, value_out: null }
      root:
        Sequence:
          - SetBlackboard: { output_key: "{value_out}", value: "{input}" }
          - SetBlackboard: { output_key: "{private}", value: 1 }
expect:
  status: success
  blackboard: { result: 7, second: 3, private: null, input: null }
