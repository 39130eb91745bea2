description: A Sequence resumes at its running child and does not re-tick finished ones.
inline:
  trees:
    Main:
      root:
        Sequence: [A, B, C]
mocks:
  A: [success]
  B: [{running: 2, then: success}]
  C: [success]
expect:
  status: success
  statuses: [running, running, success]
  ticks: 3
  calls: { A: 1, B: 1, C: 1 }
  ticked: { A: 1, B: 3, C: 1 }
  order: [A, B, C]
