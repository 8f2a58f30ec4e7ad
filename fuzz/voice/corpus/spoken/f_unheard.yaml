verbs:
  follow: [follow, tail, trail]
  navigate: [go, walk]
unheard: [tail]
spoken:
  command:
    - "{v_follow} me to the {room}"
    - "{v_navigate} to the {room}"
