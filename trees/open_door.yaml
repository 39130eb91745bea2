# Open a door of any class (thesis ch. 5 and 6): recall the door if it is known, grasp the
# handle, unlatch (which finds whether it is pulled or pushed; a known door is moved the
# stored way first), open in steps while learning the model, release, retreat and remember
# the door. Recovery is in the tree: a missed grasp re-estimates the pose (GraspHandle), a
# slip while unlatching re-grasps and unlatches again (recover_unlatch_slip), a
# model mismatch switches hypothesis (StepUntilOpen), a slip re-grasps where the door now
# is and resumes from the current opening (recover_slips), and so do steps the arm cannot
# reach from where the robot stands.
include: [lib/idioms.yaml]
main: OpenDoor
trees:
  OpenDoor:
    ports:
      door_class: { type: string, default: door, description: "door, cabinet door, refrigerator door or drawer" }
      target: { type: float, default: 1.4, description: "opening to reach: rad for hinged doors, m for drawers" }
      open_attempts: { type: int, default: 5, description: "attempts at the opening loop; each after the first starts by re-grasping (4 slips recovered)" }
      keep_open: { type: bool, default: true, description: "hold a door that closes by itself open at the end, the hand stiff on its handle (false: let it go and fail with DoorClosesByItself, as it shuts)" }
      walk_with_door: { type: bool, default: false, description: "the base walks with a hinged door, kept off the wall beside the doorway and the panel (for going through)" }
      model: { direction: output, type: KinematicModel, description: "the model learned" }
      opening: { direction: output, type: float, description: "the opening reached (rad or m)" }
      opens: { direction: output, type: string, description: "which way the door opened: pull or push" }
      hold: { direction: output, type: Hold, description: "the last grasp: its anchor is the handle frame when first grasped" }
      self_closing: { direction: output, type: bool, description: "the door closes by itself" }
      holding_open: { direction: output, type: bool, description: "the hand holds the door open at the end" }
    root:
      Sequence:
        # No failure yet: the recovery conditions below read `last_failure`; the door is not
        # known to close by itself until the wrist feels it, nor which way it opens until
        # the map or the wrist says.
        - Script: { code: "last_failure := 'None'; self_closing := false; holding_open := false; opens := ''" }
        - Fallback:
            - Sequence:
                - RecallDoor: { door_class: "{door_class}", door: "{known_door}", prior: "{prior}", handle_position: "{stored_handle}", opens: "{opens}" }
                - Script: { code: "known := true; unknown := false" }
            - Script: { code: "known := false; unknown := true" }
        # A known door's stored model is the first hypothesis.
        - ForceSuccess:
            Script: { code: "model := prior" }
        # An unknown door is searched for (ahead, then left and right) and approached.
        - ForceSuccess:
            FindDoor: { door_class: "{door_class}", _skipIf: "known" }
        - GraspHandle: { door_class: "{door_class}", near: "{stored_handle}", centre_door: "{unknown}", handle: "{handle}", handle_point: "{handle_point}", hold: "{hold}" }
        # A slip while unlatching re-grasps the handle where it was seen and unlatches again.
        - Fallback:
            name: recover_unlatch_slip
            children:
              - Unlatch: { hold: "{hold}", opens: "{opens}", turn: "{turn}", trajectory: "{trajectory}" }
              - Sequence:
                  _skipIf: "last_failure != GripperSlipped"
                  children:
                    - Regrasp: { door_class: "{door_class}", near: "{handle_point}", handle: "{handle}", hold: "{hold}" }
                    - Unlatch: { hold: "{hold}", opens: "{opens}", turn: "{turn}", trajectory: "{trajectory}" }
        - RetryUntilSuccessful:
            name: recover_slips
            num_attempts: "{open_attempts}"
            child:
              Sequence:
                # Still holding: go on stepping, unless the steps could not reach from this
                # stance; then let go and grasp again from a new one.
                - Fallback:
                    - IsHolding: { _skipIf: "last_failure == IkUnreachable" }
                    - Regrasp: { door_class: "{door_class}", near: "{handle_at}", handle: "{handle}", hold: "{hold}" }
                - StepUntilOpen:
                    door_class: "{door_class}"
                    target: "{target}"
                    prior: "{prior}"
                    model: "{model}"
                    opens: "{opens}"
                    walk_with_door: "{walk_with_door}"
                    trajectory: "{trajectory}"
                    opening: "{opening}"
                    handle_at: "{handle_at}"
                    hold: "{hold}"
        # A door that pulls itself shut is held open at the end (until a mission such as
        # `release_door` lets go); any other door is let go here.
        - FeelCloser: { hold: "{hold}", model: "{model}", opens: "{opens}", self_closing: "{self_closing}" }
        - Fallback:
            name: hold_or_let_go
            children:
              - Script: { code: "holding_open := true", _skipIf: "!self_closing || !keep_open" }
              - Sequence:
                  - Script: { code: "holding_open := false" }
                  - Release: {}
                  - Retreat: {}
        - RecordSemanticMap:
            door_class: "{door_class}"
            door: "{known_door}"
            hold: "{hold}"
            model: "{model}"
            trajectory: "{trajectory}"
            opening: "{opening}"
            self_closing: "{self_closing}"
            opens: "{opens}"
            door_id: "{door_id}"
        - Fail:
            _skipIf: "!self_closing || holding_open"
            reason: DoorClosesByItself
            message: "the door closes by itself and was let go (keep_open: false)"
