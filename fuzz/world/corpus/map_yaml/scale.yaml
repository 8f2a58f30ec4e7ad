image: /maps/home.png
mode: scale
resolution: 0.1
origin: [1.5, 2.5, 0.7]
negate: true
occupied_thresh: 0.9
free_thresh: 0.1
