description: RetryUntilSuccessful retries an instantly failing child on the next tick (with an immediate wake-up).
inline:
  trees:
    Main:
      root:
        RetryUntilSuccessful:
          num_attempts: 3
          child: Grasp
mocks:
  Grasp: [{failure: GraspMissed}, {failure: GraspMissed}, success]
expect:
  status: success
  statuses: [running, running, success]
  calls: { Grasp: 3 }
