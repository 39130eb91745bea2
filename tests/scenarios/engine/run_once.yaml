description: RunOnce runs its child once, then is skipped.
inline:
  trees:
    Main:
      root:
        Repeat:
          num_cycles: 2
          child:
            Sequence:
              - RunOnce: Init
              - Work
mocks:
  Init: [success]
  Work: [success]
expect:
  status: success
  calls: { Init: 1, Work: 2 }
