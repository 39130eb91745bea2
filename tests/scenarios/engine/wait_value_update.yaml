description: WaitValueUpdate keeps running until a parallel branch writes the entry, then ticks its child once.
inline:
  trees:
    Main:
      root:
        Parallel:
          children:
            - Sequence:
                - Sleep: { msec: 30 }
                - Script: { code: "ready := true" }
            - WaitValueUpdate: { entry: "{ready}", child: Proceed }
mocks: { Proceed: [success] }
expect:
  status: success
  calls: { Proceed: 1 }
  ticks: { min: 3 }
  order: [Script, Proceed]
