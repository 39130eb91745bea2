description: A Sequence whose children are all skipped by conditions is itself skipped, and so is its parent Sequence.
inline:
  trees:
    Main:
      root:
        Sequence:
          - Sequence:
              - A: { _skipIf: "true" }
              - B: { _while: "false" }
mocks: { A: [success], B: [success] }
expect:
  status: skipped
  calls: { A: 0, B: 0 }
