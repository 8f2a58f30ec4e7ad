spoken:
  command: ["go"]
  place: ["{room}"]
