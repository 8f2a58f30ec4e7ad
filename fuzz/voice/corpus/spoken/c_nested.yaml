spoken:
  command:
    - "[[go] [to [the {room}]]]"
