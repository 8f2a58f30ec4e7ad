timeouts:
  navigate: 1e400
  hear: .nan
