description: Parallel fails at failure_count (default 1) failures and halts the rest.
inline:
  trees:
    Main:
      root:
        Parallel: [A, B]
mocks:
  A: [running]
  B: [{failure: Latched}]
expect:
  status: failure
  ticks: 1
  halted: { A: 1 }
