spoken:
  command:
    - "{nothing_here}"
