# expect: 4:16: outside
rover: ivbb
duration_s: 10
obc_period_ms: 0
commands: []
