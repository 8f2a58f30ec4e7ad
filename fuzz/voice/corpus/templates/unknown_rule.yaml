spoken:
  command: ["{said}"]
  said: ["{thing} [and {nowhere}]"]
