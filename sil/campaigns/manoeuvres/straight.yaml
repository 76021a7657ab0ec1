# Campaign manoeuvre: IVBB straight drive at 3 cm/s (every wheel at
# 0.24 rad/s). No expectations: in a campaign the verdict is the safety rule
# (sil/campaigns/README.md), not the manoeuvre's own result.
name: campaign straight
rover: ivbb
duration_s: 12
commands:
  - {at: 0.0, enable: all}
  - {at: 0.5, manoeuvre: straight, speed_mps: 0.03}
