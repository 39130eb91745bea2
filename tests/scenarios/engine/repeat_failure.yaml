description: Repeat fails as soon as its child fails.
inline:
  trees:
    Main:
      root:
        Repeat: { num_cycles: -1, child: Step }
mocks:
  Step: [success, success, {failure: ModelMismatch}]
expect:
  status: failure
  ticks: 3
  calls: { Step: 3 }
