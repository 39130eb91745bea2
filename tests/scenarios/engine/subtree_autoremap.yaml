description: With _autoremap every entry is shared with the parent.
inline:
  main: Main
  trees:
    Main:
      root:
        Sequence:
          - SetBlackboard: { output_key: "{door_class}", value: drawer }
          - SubTree: { id: Inner, _autoremap: true }
    Inner:
      root:
        SetBlackboard: { output_key: "{seen}", value: "{door_class}" }
expect:
  status: success
  blackboard: { seen: drawer }
