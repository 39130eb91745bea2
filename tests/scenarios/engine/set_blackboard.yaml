description: SetBlackboard writes literals and copies entries.
inline:
  trees:
    Main:
      root:
        Sequence:
          - SetBlackboard: { output_key: "{angle}", value: 80 }
          - SetBlackboard: { output_key: target, value: "{angle}" }
expect:
  status: success
  blackboard: { angle: 80, target: 80 }
