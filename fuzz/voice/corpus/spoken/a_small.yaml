spoken:
  command:
    - "{v_navigate} to the {place} then {next}"
  next:
    - "{v_find} {a} {object} [and {next}]"
  place: ["{room}", "{location}"]
  a: [a, an]
