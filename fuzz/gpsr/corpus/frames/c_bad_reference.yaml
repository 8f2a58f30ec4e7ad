command:
  "{v_navigate} to the {place} then {there_next}": {type: x, frames: [{task: navigate, to: "{nowhere}"}]}
