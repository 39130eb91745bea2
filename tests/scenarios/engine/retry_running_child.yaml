description: A child that was running and then fails is retried within the same tick.
inline:
  trees:
    Main:
      root:
        RetryUntilSuccessful: { num_attempts: 3, child: Open }
mocks:
  Open: [{running: 1, then: {failure: GripperSlipped}}, success]
expect:
  status: success
  ticks: 2
  calls: { Open: 2 }
