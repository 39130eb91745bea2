# The door procedure of open_door.yaml with every recovery branch taken out, for comparison
# (`jamb bench mission --compare trees/variants/open_door_no_recovery.yaml`): one grasp
# attempt, no re-grasp after a slip, no switch of hypothesis after a mismatch. The first
# fault ends the mission, as in the thesis's runs.
main: OpenDoorNoRecovery
trees:
  OpenDoorNoRecovery:
    ports:
      door_class: { type: string, default: door }
      target: { type: float, default: 1.4 }
      max_steps: { type: int, default: 40 }
    root:
      Sequence:
        - Script: { code: "opens := ''" }
        - ForceSuccess:
            RecallDoor: { door_class: "{door_class}", door: "{known_door}", prior: "{prior}", handle_position: "{stored_handle}", opens: "{opens}" }
        - ForceSuccess:
            Script: { code: "model := prior" }
        - LookAt: { target: "{stored_handle}" }
        - DetectDoor: { door_class: "{door_class}", detections: "{detections}" }
        - EstimateGrasp: { detections: "{detections}", near: "{stored_handle}", grasp: "{grasp}", handle: "{handle}" }
        - Release: {}
        - ReachIK: { target: "{grasp}", standoff_m: 0.07 }
        - ReachIK: { target: "{grasp}" }
        - Grasp: { handle: "{handle}", hold: "{hold}" }
        - Unlatch: { hold: "{hold}", opens: "{opens}", turn: "{turn}", trajectory: "{trajectory}" }
        - Script: { code: "opening := 0.0" }
        # Step until open; any fault stops the steps, and the door is then not open.
        - ForceSuccess:
            Repeat:
              num_cycles: "{max_steps}"
              child:
                Sequence:
                  - OpenWithTSR: { hold: "{hold}", model: "{model}", opens: "{opens}", trajectory: "{trajectory}", opening: "{opening}", handle_at: "{handle_at}" }
                  - UpdateModel: { hold: "{hold}", trajectory: "{trajectory}", door_class: "{door_class}", prior: "{prior}", model: "{model}", opening: "{opening}" }
                  - Inverter:
                      IsDoorOpen: { opening: "{opening}", target: "{target}", model: "{model}", door_class: "{door_class}" }
        - IsDoorOpen: { opening: "{opening}", target: "{target}", model: "{model}", door_class: "{door_class}" }
        - Release: {}
        - Retreat: {}
        - RecordSemanticMap:
            door_class: "{door_class}"
            door: "{known_door}"
            hold: "{hold}"
            model: "{model}"
            trajectory: "{trajectory}"
            opening: "{opening}"
            opens: "{opens}"
            door_id: "{door_id}"
