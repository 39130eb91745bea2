description: _failureIf true fails the node without ticking it; the failure reason reaches the tree.
inline:
  trees:
    Main:
      root:
        Fallback:
          - A: { _failureIf: "battery < 10" }
          - ScriptCondition: { code: "last_failure == FailureIf" }
blackboard: { battery: 5 }
mocks: { A: [success] }
expect:
  status: success
  calls: { A: 0 }
