# Colour words, e.g. of garments ("the person wearing a gray sweater"). rgb_hex is a typical
# shade, for drawing and for simulated people.
version: 1
categories:
  - name: color
    synonyms: [colour, colors, colours, hue, shade]
  - {name: black, parents: [color], plural: black, properties: {rgb_hex: "#000000"}}
  - {name: white, parents: [color], plural: white, properties: {rgb_hex: "#ffffff"}}
  - {name: gray, parents: [color], plural: gray, synonyms: [grey, greyish, grayish, silver grey], properties: {rgb_hex: "#808080"}}
  - {name: red, parents: [color], plural: red, synonyms: [reddish, crimson, scarlet], properties: {rgb_hex: "#d01010"}}
  - {name: orange, parents: [color], plural: orange, synonyms: [orangish], properties: {rgb_hex: "#ff8c00"}}
  - {name: yellow, parents: [color], plural: yellow, synonyms: [yellowish], properties: {rgb_hex: "#ffd700"}}
  - {name: green, parents: [color], plural: green, synonyms: [greenish], properties: {rgb_hex: "#228b22"}}
  - {name: blue, parents: [color], plural: blue, synonyms: [bluish, light blue], properties: {rgb_hex: "#1e50c8"}}
  - {name: navy, parents: [color], plural: navy, synonyms: [navy blue, dark blue], properties: {rgb_hex: "#000080"}}
  - {name: cyan, parents: [color], plural: cyan, synonyms: [turquoise, teal, aqua], properties: {rgb_hex: "#00b4b4"}}
  - {name: purple, parents: [color], plural: purple, synonyms: [violet, lilac, lavender, mauve], properties: {rgb_hex: "#800080"}}
  - {name: pink, parents: [color], plural: pink, synonyms: [pinkish, rose], properties: {rgb_hex: "#ff69b4"}}
  - {name: brown, parents: [color], plural: brown, synonyms: [brownish, chocolate], properties: {rgb_hex: "#8b4513"}}
  - {name: beige, parents: [color], plural: beige, synonyms: [cream, tan, khaki], properties: {rgb_hex: "#e1c699"}}
  - {name: gold, parents: [color], plural: gold, synonyms: [golden], properties: {rgb_hex: "#d4af37"}}
  - {name: silver, parents: [color], plural: silver, synonyms: [silvery], properties: {rgb_hex: "#c0c0c0"}}
