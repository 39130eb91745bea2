description: A ReactiveFallback re-ticks its first child and pre-empts the running fallback when it succeeds.
inline:
  trees:
    Main:
      root:
        ReactiveFallback: [Opened, Push]
mocks:
  Opened: [failure, failure, success]
  Push: [running]
expect:
  status: success
  ticks: 3
  ticked: { Opened: 3, Push: 2 }
  halted: { Push: 1 }
