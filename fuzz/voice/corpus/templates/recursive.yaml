spoken:
  command: ["{said}"]
  said: ["{said_x} [please]", "go to the {room}"]
  said_x: ["{v_grab} the {object}", "{said}"]
