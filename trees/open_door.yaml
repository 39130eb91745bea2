# Open a door of any class (thesis ch. 5 and 6): recall the door if it is
# known, grasp the handle, unlatch, open in steps while learning the model,
# release, retreat and remember the door. Slips re-grasp where the door now is
# and resume from the current opening.
include: [lib/idioms.yaml]
main: OpenDoor
trees:
  OpenDoor:
    ports:
      door_class: { type: string, default: door, description: "door, cabinet door, refrigerator door or drawer" }
      target: { type: float, default: 1.4, description: "opening to reach: rad for hinged doors, m for drawers" }
      recoveries: { type: int, default: 4, description: re-grasps allowed after slips }
    root:
      Sequence:
        - ForceSuccess:
            RecallDoor: { door_class: "{door_class}", door: "{known_door}", prior: "{prior}" }
        - GraspHandle: { door_class: "{door_class}", handle: "{handle}" }
        - Unlatch: { turn: "{turn}" }
        - RetryUntilSuccessful:
            name: recover_slips
            num_attempts: "{recoveries}"
            child:
              Sequence:
                - Fallback:
                    - IsHolding: {}
                    - GraspHandle: { door_class: "{door_class}", handle: "{handle}" }
                - StepUntilOpen:
                    door_class: "{door_class}"
                    target: "{target}"
                    prior: "{prior}"
                    model: "{model}"
                    trajectory: "{trajectory}"
                    opening: "{opening}"
        - Release: {}
        - Retreat: {}
        - RecordSemanticMap:
            door_class: "{door_class}"
            handle: "{handle}"
            model: "{model}"
            trajectory: "{trajectory}"
            opening: "{opening}"
