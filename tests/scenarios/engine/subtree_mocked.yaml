description: A whole subtree can be mocked by its tree name, to test the parent's logic alone.
inline:
  main: Main
  trees:
    Main:
      root:
        RetryUntilSuccessful: { num_attempts: 3, child: GraspHandle }
    GraspHandle:
      root: AlwaysFailure
mocks:
  GraspHandle: [failure, success]
expect:
  status: success
  calls: { GraspHandle: 2, AlwaysFailure: 0 }
