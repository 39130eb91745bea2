description: The same retry over a plain Sequence starts over from the first child.
inline:
  trees:
    Main:
      root:
        RetryUntilSuccessful:
          num_attempts: 3
          child:
            Sequence: [A, B, C]
mocks:
  A: [success]
  B: [failure, success]
  C: [success]
expect:
  status: success
  calls: { A: 2, B: 2, C: 1 }
