description: IfThenElse runs the else branch on a failed condition and does not re-check it while the branch runs.
inline:
  trees:
    Main:
      root:
        IfThenElse: [Known, UseStored, Detect]
mocks:
  Known: [failure]
  UseStored: [success]
  Detect: [{running: 1, then: success}]
expect:
  status: success
  ticks: 2
  ticked: { Known: 1 }
  calls: { UseStored: 0, Detect: 1 }
