description: _while false on an idle node skips it without ticking.
inline:
  trees:
    Main:
      root:
        Fallback:
          - A: { _while: "door_closed" }
          - B
blackboard: { door_closed: false }
mocks: { A: [success], B: [success] }
expect:
  status: success
  calls: { A: 0, B: 1 }
