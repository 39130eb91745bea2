description: RetryUntilSuccessful fails after num_attempts failures.
inline:
  trees:
    Main:
      root:
        RetryUntilSuccessful: { num_attempts: 2, child: Grasp }
mocks:
  Grasp: [{failure: GraspMissed}]
expect:
  status: failure
  ticks: 2
  calls: { Grasp: 2 }
