description: A tree branches on the failure reason left in last_failure; a slip is recovered, a missed grasp is not.
inline:
  trees:
    Main:
      root:
        Sequence:
          - Fallback:
              - Pull
              - Sequence:
                  - ScriptCondition: { code: "last_failure == GripperSlipped" }
                  - Regrasp
          - Fallback:
              - Pull: { name: second_pull }
              - Sequence:
                  - ScriptCondition: { code: "last_failure == GripperSlipped" }
                  - Regrasp: { name: second_regrasp }
mocks:
  Pull: [{failure: GripperSlipped}]
  second_pull: [{failure: GraspMissed}]
  Regrasp: [success]
expect:
  status: failure
  calls: { Regrasp: 1, second_regrasp: 0 }
