description: A child that finishes in time passes its status through Timeout.
tick_ms: 10
inline:
  trees:
    Main:
      root:
        Timeout: { msec: 100, child: Reach }
mocks:
  Reach: [{running: 2, then: success}]
expect:
  status: success
  ticks: 3
  halted: { Reach: 0 }
