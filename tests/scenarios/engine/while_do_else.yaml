description: WhileDoElse re-checks its condition every tick and halts the running branch when it switches.
inline:
  trees:
    Main:
      root:
        WhileDoElse: [Holding, Pull, Regrasp]
mocks:
  Holding: [success, success, failure]
  Pull: [running]
  Regrasp: [success]
expect:
  status: success
  ticks: 3
  halted: { Pull: 1 }
  calls: { Pull: 1, Regrasp: 1 }
  order: [Pull, Regrasp]
