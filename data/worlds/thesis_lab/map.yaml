image: map.pgm
mode: trinary
resolution: 0.050000000000000003
origin: [-1, -1, 0]
negate: 0
occupied_thresh: 0.65000000000000002
free_thresh: 0.19600000000000001
