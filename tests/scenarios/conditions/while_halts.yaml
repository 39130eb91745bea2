description: _while is checked every tick; turning false while running halts the node, runs _onHalted (not _post) and skips it.
inline:
  trees:
    Main:
      root:
        Parallel:
          - Act: { _while: "go", _onHalted: "halted := true", _post: "post_ran := true" }
          - Sequence:
              - Wait
              - Script: { code: "go = false" }
blackboard: { go: true }
mocks:
  Act: [running]
  Wait: [{running: 1, then: success}]
expect:
  status: success
  ticks: 3
  halted: { Act: 1 }
  blackboard: { halted: true, post_ran: null }
