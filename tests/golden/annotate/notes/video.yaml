# yaml-language-server: $schema=../../../../schemas/annotation.schema.json
video:
  id: tea
  source: https://example.org/tea
  notes: [filmed twice, "the second take: 0:40 on"]
units:
  - motion: boil
    notes: the kettle is electric
    inputs:
      - object: water
        states: [cold, {in: kettle}]
    outputs:
      - object: water
        states: [hot, {in: kettle}]
