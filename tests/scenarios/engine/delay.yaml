description: Delay waits delay_msec of tree time before ticking its child.
tick_ms: 10
inline:
  trees:
    Main:
      root:
        Delay: { delay_msec: 30, child: Act }
mocks:
  Act: [success]
expect:
  status: success
  ticks: 4
  ticked: { Act: 1 }
