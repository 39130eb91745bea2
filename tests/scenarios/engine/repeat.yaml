description: Repeat runs a succeeding child num_cycles times, one cycle per tick for an instant child.
inline:
  trees:
    Main:
      root:
        Repeat: { num_cycles: 3, child: Step }
mocks:
  Step: [success]
expect:
  status: success
  statuses: [running, running, success]
  calls: { Step: 3 }
