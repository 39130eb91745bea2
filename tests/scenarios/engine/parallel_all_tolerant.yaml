description: ParallelAll with max_failures above the failures succeeds once all finish.
inline:
  trees:
    Main:
      root:
        ParallelAll:
          max_failures: 3
          children: [A, B, C]
mocks:
  A: [failure]
  B: [{running: 1, then: success}]
  C: [failure]
expect:
  status: success
  ticks: 2
