description: A Sequence whose children are all skipped is skipped; a Fallback over skipped children too.
inline:
  trees:
    Main:
      root:
        Sequence:
          - Fallback: [A, B]
          - C
mocks:
  A: [skipped]
  B: [skipped]
  C: [skipped]
expect:
  status: skipped
