- label: tea
  states: [brewed]
- label: coffee
