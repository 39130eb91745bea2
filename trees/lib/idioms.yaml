# Reusable subtrees shared by the door trees.
trees:
  # Look, detect, estimate the grasp pose, approach, reach and close. A missed grasp backs
  # the hand out and re-estimates the pose from a fresh frame, looking where the handle
  # was estimated. Later attempts accept weaker detections, which the point cloud still
  # has to confirm.
  GraspHandle:
    ports:
      door_class: { type: string, default: door }
      near: { type: Point, default: null, description: "where the handle should be (odom); null looks ahead" }
      attempts: { type: int, default: 4, description: grasp attempts before giving up }
      pregrasp_m: { type: float, default: 0.07, description: "approach distance in front of the grasp pose (thesis: 7 cm)" }
      min_score: { type: float, default: 0.25, description: detector confidence the first two attempts need }
      retry_min_score: { type: float, default: 0.12, description: "detector confidence later attempts need: weaker boxes are still checked by the point cloud (a handle must stand out of a door plane)" }
      handle: { type: Handle, default: null }
      handle_point: { type: Point, default: null, description: "where the handle was last estimated (odom)" }
      centre_door: { type: bool, default: true, description: "turn to the middle of the door before the handle is first estimated (false when `near` already says where the handle is)" }
      hold: { direction: inout, type: Hold, default: null, description: "the grasp Grasp leaves: wrench zero, palm point, grasp number, anchor frame (the hold it replaces in)" }
    root:
      Sequence:
        - Script: { code: "tries := 0; estimated := false" }
        - RetryUntilSuccessful:
            name: retry_grasp
            num_attempts: "{attempts}"
            child:
              Sequence:
                - ForceSuccess:
                    Retreat: { distance_m: 0.1, _skipIf: "tries == 0" }
                - Script: { code: "tries += 1; door_cut := false" }
                # Until a handle has been estimated, each attempt looks from another head
                # tilt, so a handle missed in one view (too low, too small, occluded) gets
                # another chance; after that it looks at the estimated handle.
                - Script: { code: "tilt := tries == 1 ? -0.35 : (tries == 2 ? -0.6 : (tries == 3 ? -0.15 : -0.85)); score := tries <= 2 ? min_score : retry_min_score" }
                - LookAt: { target: "{near}", tilt_default_rad: "{tilt}", _skipIf: "estimated" }
                - LookAt: { target: "{handle_point}", _skipIf: "!estimated" }
                - DetectDoor: { door_class: "{door_class}", detections: "{detections}", score_threshold: "{score}", need_handle: false, door_point: "{door_point}", door_cut: "{door_cut}" }
                # A wide door seen from near one edge runs out of the image, and may hide
                # its handle there: turn to the middle of the door and look again. When
                # the door is not recognised from there, look as before.
                - Fallback:
                    _skipIf: "estimated || !centre_door || !door_cut"
                    children:
                      - Sequence:
                          - LookAt: { target: "{door_point}", tilt_default_rad: "{tilt}", pan_only: true }
                          - DetectDoor: { door_class: "{door_class}", detections: "{detections}", score_threshold: "{score}", need_handle: false }
                      - Sequence:
                          - LookAt: { target: "{near}", tilt_default_rad: "{tilt}" }
                          - DetectDoor: { door_class: "{door_class}", detections: "{detections}", score_threshold: "{score}", need_handle: false }
                - EstimateGrasp: { detections: "{detections}", near: "{near}", grasp: "{grasp}", handle: "{handle}", handle_point: "{handle_point}" }
                - Script: { code: "estimated := true" }
                - Release: {}
                - ReachIK: { target: "{grasp}", standoff_m: "{pregrasp_m}" }
                - ReachIK: { target: "{grasp}" }
                - Grasp: { handle: "{handle}", hold: "{hold}" }

  # Find a door of the class: straight ahead first; else look to the left and to the right,
  # and drive in front of the first one seen there.
  FindDoor:
    ports:
      door_class: { type: string, default: door }
      left: { type: float, default: 1.5, description: head pan of the look to the left (rad) }
      right: { type: float, default: -1.7, description: head pan of the look to the right (rad) }
    root:
      Fallback:
        - Sequence:
            - LookAt: { pan_rad: 0.0 }
            - DetectDoor: { door_class: "{door_class}", any_door_class: false, need_handle: false, detections: "{seen}" }
        - Sequence:
            - LookAt: { pan_rad: "{left}" }
            - DetectDoor: { door_class: "{door_class}", any_door_class: false, need_handle: false, detections: "{seen}" }
            - ApproachDoor: { detections: "{seen}", goal: "{goal}" }
            - MoveBase: { goal: "{goal}" }
        - Sequence:
            - LookAt: { pan_rad: "{right}" }
            - DetectDoor: { door_class: "{door_class}", any_door_class: false, need_handle: false, detections: "{seen}" }
            - ApproachDoor: { detections: "{seen}", goal: "{goal}" }
            - MoveBase: { goal: "{goal}" }

  # After a slip: open the hand, back out, and grasp the handle again where the door is now.
  Regrasp:
    ports:
      door_class: { type: string, default: door }
      near: { type: Point, default: null, description: "the handle's last known position (odom)" }
      handle: { type: Handle, default: null }
      hold: { direction: inout, type: Hold, default: null, description: "the grasp, replaced by the new one" }
    root:
      Sequence:
        - Release: {}
        - ForceSuccess:
            Retreat: { distance_m: 0.12 }
        - GraspHandle: { door_class: "{door_class}", near: "{near}", handle: "{handle}", hold: "{hold}", centre_door: false }

  # One opening step along the current hypothesis, then a model update, until the target
  # opening is reached. A mismatch makes the learner rule that hypothesis out for the next
  # step, which follows the next most probable one. Losing the handle ends the loop at once.
  StepUntilOpen:
    ports:
      door_class: { type: string, default: door }
      target: { type: float }
      max_steps: { type: int, default: 40 }
      model: { type: KinematicModel, default: null }
      prior: { type: KinematicModel, default: null }
      opens: { type: string, default: null, description: "which way the door opens, pull or push (Unlatch); null: pull" }
      walk_with_door: { type: bool, default: false, description: "the base walks with a hinged door, off the wall and the panel (OpenWithTSR)" }
      trajectory: { type: Trajectory, default: null }
      opening: { type: float, default: 0.0 }
      handle_at: { type: Point, default: null }
      hold: { type: Hold, default: null, description: "the grasp the steps hold (its wrench zero, its anchor for the priors)" }
    root:
      ReactiveSequence:
        - IsHolding: {}
        - RetryUntilSuccessful:
            name: step
            num_attempts: "{max_steps}"
            child:
              Fallback:
                - IsDoorOpen: { opening: "{opening}", target: "{target}", model: "{model}", door_class: "{door_class}" }
                - Sequence:
                    - Fallback:
                        - OpenWithTSR: { hold: "{hold}", model: "{model}", opens: "{opens}", walk_with_door: "{walk_with_door}", trajectory: "{trajectory}", opening: "{opening}", handle_at: "{handle_at}" }
                        # Skipped for any other failure, which then keeps its own reason.
                        - Sequence:
                            name: revise_model
                            _skipIf: "last_failure != ModelMismatch"
                            children:
                              - UpdateModel: { hold: "{hold}", trajectory: "{trajectory}", door_class: "{door_class}", prior: "{prior}", mismatch: true, model: "{model}", opening: "{opening}" }
                              - AlwaysFailure: {}
                    - UpdateModel: { hold: "{hold}", trajectory: "{trajectory}", door_class: "{door_class}", prior: "{prior}", model: "{model}", opening: "{opening}" }
                    - IsDoorOpen: { opening: "{opening}", target: "{target}", model: "{model}", door_class: "{door_class}" }
