description: Inverter swaps success and failure; ForceSuccess and ForceFailure fix the result.
inline:
  trees:
    Main:
      root:
        Sequence:
          - Inverter: A
          - ForceSuccess: { child: B }
          - Inverter: { ForceFailure: C }
mocks:
  A: [failure]
  B: [failure]
  C: [success]
expect:
  status: success
  calls: { A: 1, B: 1, C: 1 }
