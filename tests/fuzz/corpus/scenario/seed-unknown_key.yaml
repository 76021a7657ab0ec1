name: unknown key
rover: ivbb
duration_s: 5
speed_of_light: 3e8
commands: []
