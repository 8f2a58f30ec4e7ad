image: "|\ufffe"
resolution: 1
origin: [0,0,0]
negate: 0
occupied_thresh: 0.6
free_thresh: 0.1
