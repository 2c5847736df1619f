# yaml-language-server: $schema=../../schemas/annotation.schema.json
video:
  id: sweet-tea
  title: Sweetening a cup of tea
  source: sweet-tea.webm
units:
  - motion: stir
    start: "0:05"
    end: "0:19"
    inputs:
      - object: tea
        states: [brewed, {in: cup}]
      - object: honey
        states: [{in: jar}]
    outputs:
      - object: tea
        states: [brewed, sweetened, {in: cup}]
        goal: true
