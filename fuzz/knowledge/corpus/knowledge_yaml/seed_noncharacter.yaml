version: 1
categories:
  - {name: "#\ufdd0", synonyms: ["#\ufdd0"]}
