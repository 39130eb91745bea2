# BehaviorTree.CPP applies a subtree model's port defaults only to a call that
# does not _autoremap (xml_parsing.cpp); jamb does the same.
description: "With _autoremap a subtree's port default is not applied: the subtree sees the caller's entry, or none."
inline:
  main: Main
  trees:
    Greet:
      ports: { greeting: { type: string, default: hello } }
      root: { ScriptCondition: { code: "greeting == 'hello'" } }
    Main:
      root:
        Sequence:
          # The caller has no `greeting`: reading it fails, so the Inverter succeeds.
          - Inverter: { SubTree: { id: Greet, name: auto_without_entry, _autoremap: true } }
          # Nor did the call write the default into the caller's scope.
          - Inverter: { ScriptCondition: { code: "greeting == greeting" } }
          # Without _autoremap the default applies.
          - SubTree: { id: Greet, name: with_default }
          # With _autoremap the caller's entry is the subtree's.
          - SetBlackboard: { output_key: greeting, value: hi }
          - Inverter: { SubTree: { id: Greet, name: auto_with_entry, _autoremap: true } }
          - Script: { code: "greeting := 'hello'" }
          - SubTree: { id: Greet, name: auto_with_hello, _autoremap: true }
expect:
  status: success
  blackboard: { greeting: hello }
