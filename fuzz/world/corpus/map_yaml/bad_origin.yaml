image: a.pgm
resolution: 1
origin: [0, 0]
