description: _onSuccess, _onFailure and _post run after the node finishes; a counter counts attempts.
inline:
  trees:
    Main:
      root:
        RetryUntilSuccessful:
          num_attempts: 5
          child:
            Grasp: { _onSuccess: "grasped := true", _onFailure: "misses += 1", _post: "attempts += 1" }
blackboard: { misses: 0, attempts: 0 }
mocks: { Grasp: [{failure: GraspMissed}, {failure: GraspMissed}, success] }
expect:
  status: success
  blackboard: { grasped: true, misses: 2, attempts: 3 }
