# The same kitchen in YAML: "on" stays the word, not YAML 1.1's true.
- label: water
  states: [cold]
  container: kettle
- label: stove
  states: [on]
- label: cup
  ingredients: [tea bag]
  container: null
