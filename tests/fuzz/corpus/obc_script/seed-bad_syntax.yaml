# expect: 6:3: 
rover: ivbb
duration_s: 10
commands:
  - at: 0
  enable: [all
