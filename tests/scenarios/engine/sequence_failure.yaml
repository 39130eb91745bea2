description: A failing child fails the Sequence; later children never start.
inline:
  trees:
    Main:
      root:
        Sequence: [A, B, C]
mocks:
  A: [success]
  B: [{failure: GraspMissed}]
  C: [success]
expect:
  status: failure
  ticks: 1
  calls: { A: 1, B: 1, C: 0 }
