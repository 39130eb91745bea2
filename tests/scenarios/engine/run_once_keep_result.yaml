description: RunOnce with then_skip false returns the first result again without re-running the child.
inline:
  trees:
    Main:
      root:
        Repeat:
          num_cycles: 2
          child:
            Fallback:
              - RunOnce: { then_skip: false, child: Init }
              - Work
mocks:
  Init: [failure, success]
  Work: [success]
expect:
  status: success
  calls: { Init: 1, Work: 2 }
