name: unknown rover
rover: perseverance
duration_s: 5
commands: []
