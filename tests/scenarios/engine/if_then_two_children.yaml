description: IfThenElse with two children fails when the condition fails.
inline:
  trees:
    Main:
      root:
        IfThenElse: [Cond, Then]
mocks:
  Cond: [failure]
  Then: [success]
expect:
  status: failure
  calls: { Then: 0 }
