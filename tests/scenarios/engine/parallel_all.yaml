description: ParallelAll waits for every child, then fails if max_failures children failed.
inline:
  trees:
    Main:
      root:
        ParallelAll:
          max_failures: 2
          children: [A, B, C]
mocks:
  A: [failure]
  B: [{running: 2, then: success}]
  C: [failure]
expect:
  status: failure
  statuses: [running, running, failure]
  calls: { A: 1, C: 1 }
