description: Script assigns, computes and joins strings; a run-time type error fails with ScriptError.
inline:
  trees:
    Main:
      root:
        Sequence:
          - Script: { code: "angle := 0.5; angle *= 2; label := 'door ' + 3; ok := angle >= 1.0 ? true : false" }
          - ScriptCondition: { code: "ok && label == 'door 3'" }
          - Fallback:
              - Script: { code: "angle = 'wide'" }
              - ScriptCondition: { code: "last_failure == ScriptError" }
expect:
  status: success
  blackboard: { angle: 1.0, label: door 3, ok: true }
