name: bad syntax
rover: ivbb
duration_s: 5
commands: [ {at: 0.0, enable: all}
