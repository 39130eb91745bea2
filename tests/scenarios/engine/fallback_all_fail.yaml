description: A Fallback whose children all fail fails.
inline:
  trees:
    Main:
      root:
        Fallback: [A, B]
mocks:
  A: [{failure: NoDoorFound}]
  B: [{failure: NoHandleFound}]
expect:
  status: failure
  calls: { A: 1, B: 1 }
