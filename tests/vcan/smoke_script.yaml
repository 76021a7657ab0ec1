# The vcan smoke test's OBC script: ade-fw --realtime (L and R) against
# obc-emu --can on vcan0 for a few seconds: enable, a parameter read (answered
# by PARAM_RSP), steer for a point turn, stop.
rover: ivbb
duration_s: 4
obc_period_ms: 50
heartbeat_period_ms: 100
telemetry_timeout_ms: 200
commands:
  - {at: 0.0, enable: all}
  - {at: 0.2, param_read: {side: L, axis: 3, id: 8}}
  - {at: 0.5, manoeuvre: point-turn, rate_degps: 3}
  - {at: 3.0, manoeuvre: stop}
