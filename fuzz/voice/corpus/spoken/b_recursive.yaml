spoken:
  command:
    - "{command} go"
    - "go {command}"
