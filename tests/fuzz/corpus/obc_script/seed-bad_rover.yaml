# expect: 2:8: rover 'marsupial'
rover: marsupial
duration_s: 10
commands: []
