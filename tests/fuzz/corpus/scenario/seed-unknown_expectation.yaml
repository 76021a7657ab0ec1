name: unknown expectation kind
rover: ivbb
duration_s: 5
commands: []
expect:
  - {kind: happiness, expected: 1, tolerance: 0}
