description: _failureIf is checked only while the node is idle; turning true while it runs does not stop it.
inline:
  trees:
    Main:
      root:
        Parallel:
          - A: { _failureIf: "stop" }
          - Script: { code: "stop = true" }
blackboard: { stop: false }
mocks: { A: [{running: 2, then: success}] }
expect:
  status: success
  ticks: 3
  halted: { A: 0 }
