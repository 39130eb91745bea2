description: A parameter may come from a blackboard entry, here a tree port with a default.
inline:
  trees:
    Main:
      ports: { attempts: 4 }
      root:
        RetryUntilSuccessful: { num_attempts: "{attempts}", child: Grasp }
mocks:
  Grasp: [failure]
expect:
  status: failure
  calls: { Grasp: 4 }
