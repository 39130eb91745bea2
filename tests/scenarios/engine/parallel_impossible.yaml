description: A Parallel whose success_count exceeds its children fails with a clear reason instead of running forever.
inline:
  trees:
    Main:
      root:
        Parallel: { success_count: 3, children: [A, B] }
mocks:
  A: [success]
  B: [success]
expect:
  status: failure
  calls: { A: 0 }
