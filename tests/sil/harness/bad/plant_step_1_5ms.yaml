name: ODE step neither dividing 1 ms nor 2 ms
rover: ivbb
duration_s: 1
rates:
  plant_step_ms: 1.5
commands: []
