description: Sleep runs for msec of tree time.
tick_ms: 10
inline:
  trees:
    Main:
      root:
        Sequence:
          - Sleep: { msec: 25 }
          - AlwaysSuccess
expect:
  status: success
  statuses: [running, running, running, success]
