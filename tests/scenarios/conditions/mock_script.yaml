description: A mock's outcome can be a script over the blackboard; a false result fails the mock.
inline:
  trees:
    Main:
      root:
        Sequence:
          - OpenStep: { name: step1 }
          - OpenStep: { name: step2 }
          - RetryUntilSuccessful:
              num_attempts: 10
              child: IsOpen
mocks:
  OpenStep: [{script: "angle += 0.5"}]
  IsOpen: [{script: "angle += 0.25; angle >= 1.5"}]
blackboard: { angle: 0.0 }
expect:
  status: success
  calls: { IsOpen: 2 }
  blackboard: { angle: 1.5 }
