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
  # A yields after succeeding; B's first failure is retried in the same step
  # and B yields again after succeeding: three root ticks in one step.
  statuses: [running, running, success]
  steps: 1
  calls: { A: 1, B: 2, C: 1 }
