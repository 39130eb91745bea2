# Small reusable subtrees shared by the door trees (py_trees-style idioms).
trees:
  # Look, detect, estimate the grasp pose, reach and close; a missed grasp
  # re-estimates the pose from a fresh frame.
  GraspHandle:
    ports:
      door_class: { type: string, default: door }
      attempts: { type: int, default: 3, description: grasp attempts before giving up }
      detections: { type: Detections, default: null }
      handle: { type: Handle, default: null }
    root:
      RetryUntilSuccessful:
        name: retry_grasp
        num_attempts: "{attempts}"
        child:
          Sequence:
            - LookAt: { target: null }
            - DetectDoor: { door_class: "{door_class}", detections: "{detections}" }
            - EstimateGrasp: { detections: "{detections}", grasp: "{grasp}", handle: "{handle}" }
            - ReachIK: { target: "{grasp}" }
            - Grasp: {}

  # One opening step along the current hypothesis, then a model update, until
  # the target opening is reached. A mismatch rules the hypothesis out and the
  # next step follows the next most probable one.
  StepUntilOpen:
    ports:
      door_class: { type: string, default: door }
      target: { type: float }
      max_steps: { type: int, default: 40 }
      model: { type: KinematicModel, default: null }
      prior: { type: KinematicModel, default: null }
      trajectory: { type: Trajectory, default: null }
      opening: { type: float, default: 0.0 }
    root:
      RetryUntilSuccessful:
        name: step
        num_attempts: "{max_steps}"
        child:
          Fallback:
            - IsDoorOpen: { opening: "{opening}", target: "{target}" }
            - Sequence:
                - IsHolding: {}
                - Fallback:
                    - OpenWithTSR: { model: "{model}", trajectory: "{trajectory}", opening: "{opening}" }
                    - Sequence:
                        name: revise_model
                        children:
                          - UpdateModel: { trajectory: "{trajectory}", door_class: "{door_class}", prior: "{prior}", mismatch: true, model: "{model}" }
                          - AlwaysFailure
                - UpdateModel: { trajectory: "{trajectory}", door_class: "{door_class}", prior: "{prior}", model: "{model}" }
                - IsDoorOpen: { opening: "{opening}", target: "{target}" }
