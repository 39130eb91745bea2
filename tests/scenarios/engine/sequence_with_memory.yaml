description: After a failure, SequenceWithMemory resumes at the failed child, not at the first.
inline:
  trees:
    Main:
      root:
        RetryUntilSuccessful:
          num_attempts: 3
          child:
            SequenceWithMemory: [A, B, C]
mocks:
  A: [success]
  B: [failure, success]
  C: [success]
expect:
  status: success
  statuses: [running, success]
  calls: { A: 1, B: 2, C: 1 }
