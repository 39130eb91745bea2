description: A negative success_count means all but n-1; -2 of three children needs two successes.
inline:
  trees:
    Main:
      root:
        Parallel:
          success_count: -2
          failure_count: 2
          children: [A, B, C]
mocks:
  A: [failure]
  B: [{running: 2, then: success}]
  C: [success]
expect:
  status: success
  ticks: 3
