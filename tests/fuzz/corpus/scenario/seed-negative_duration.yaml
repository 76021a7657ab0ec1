name: negative duration
rover: ivbb
duration_s: -5
commands: []
