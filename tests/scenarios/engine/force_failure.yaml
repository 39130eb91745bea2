description: ForceFailure fails even when its child succeeds.
inline:
  trees:
    Main:
      root:
        ForceFailure: A
mocks:
  A: [{running: 1, then: success}]
expect:
  status: failure
  statuses: [running, failure]
