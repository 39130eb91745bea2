description: _skipIf true skips the node without ticking it.
inline:
  trees:
    Main:
      root:
        Sequence:
          - A: { _skipIf: "already_open" }
          - B
blackboard: { already_open: true }
mocks: { A: [success], B: [success] }
expect:
  status: success
  calls: { A: 0, B: 1 }
