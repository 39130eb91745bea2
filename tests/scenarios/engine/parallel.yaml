description: Parallel succeeds at success_count successes and halts the children still running.
inline:
  trees:
    Main:
      root:
        Parallel:
          success_count: 2
          children: [A, B, C]
mocks:
  A: [{running: 1, then: success}]
  B: [success]
  C: [running]
expect:
  status: success
  ticks: 2
  calls: { A: 1, B: 1, C: 1 }
  ticked: { B: 1 }
  halted: { C: 1 }
