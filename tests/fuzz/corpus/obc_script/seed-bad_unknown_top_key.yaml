# expect: 4:1: unknown key 'obc_rate_hz'
rover: ivbb
duration_s: 10
obc_rate_hz: 20
commands: []
