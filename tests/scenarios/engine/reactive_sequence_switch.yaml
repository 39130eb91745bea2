description: When an earlier child of a ReactiveSequence starts running, the later running child is halted.
inline:
  trees:
    Main:
      root:
        ReactiveSequence: [Guard, Act]
mocks:
  Guard: [success, {running: 1, then: success}]
  Act: [running]
expect:
  status: running
  ticks: 3
  halted: { Act: 1 }
  calls: { Act: 2 }
max_ticks: 3
