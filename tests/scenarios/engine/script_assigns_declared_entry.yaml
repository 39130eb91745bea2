description: "An entry a port names exists, empty, from the build: `=` may assign it before any node wrote it; an entry nothing names needs `:=`."
inline:
  trees:
    Main:
      root:
        Sequence:
          - Script: { code: "target = 5" }
          - Inverter: { Script: { code: "stray = 1" } }
          - Report: { text: "{target}" }
mocks: { Report: [success] }
expect:
  status: success
  blackboard: { target: 5 }
