description: A ReactiveSequence re-checks its condition every tick and halts the running action when it fails.
inline:
  trees:
    Main:
      root:
        ReactiveSequence: [Grasped, Pull]
mocks:
  Grasped: [success, success, {failure: GripperSlipped}]
  Pull: [running]
expect:
  status: failure
  ticks: 3
  ticked: { Grasped: 3, Pull: 2 }
  calls: { Pull: 1 }
  halted: { Pull: 1 }
