description: _successIf true succeeds without ticking; _failureIf is checked first.
inline:
  trees:
    Main:
      root:
        Sequence:
          - A: { _successIf: "known" }
          - B: { _successIf: "known", _failureIf: "broken" }
blackboard: { known: true, broken: true }
mocks: { A: [failure], B: [success] }
expect:
  status: failure
  calls: { A: 0, B: 0 }
