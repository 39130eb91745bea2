description: Timeout halts a child still running after msec (virtual time, 10 ms a tick) and fails.
tick_ms: 10
inline:
  trees:
    Main:
      root:
        Timeout: { msec: 50, child: Reach }
mocks:
  Reach: [running]
expect:
  status: failure
  ticks: 6
  halted: { Reach: 1 }
