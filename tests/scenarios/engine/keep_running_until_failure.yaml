description: KeepRunningUntilFailure restarts a succeeding child and fails when it fails.
inline:
  trees:
    Main:
      root:
        KeepRunningUntilFailure: Monitor
mocks:
  Monitor: [success, success, failure]
expect:
  status: failure
  statuses: [running, running, failure]
  calls: { Monitor: 3 }
