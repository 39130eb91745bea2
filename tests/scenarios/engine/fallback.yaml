description: A Fallback resumes at its running child; earlier failed children are not re-ticked.
inline:
  trees:
    Main:
      root:
        Fallback: [A, B, C]
mocks:
  A: [failure]
  B: [{running: 1, then: success}]
  C: [success]
expect:
  status: success
  ticks: 2
  calls: { A: 1, B: 1, C: 0 }
  ticked: { A: 1, B: 2 }
