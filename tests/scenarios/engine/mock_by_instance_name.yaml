description: A mock keyed by instance name replaces only that instance; the kind key covers the others.
inline:
  trees:
    Main:
      root:
        Fallback:
          - Grasp: { name: first_try }
          - Grasp: { name: second_try }
mocks:
  first_try: [{failure: GraspMissed}]
  Grasp: [success]
expect:
  status: success
  calls: { first_try: 1, second_try: 1, Grasp: 2 }
  order: [first_try, second_try]
