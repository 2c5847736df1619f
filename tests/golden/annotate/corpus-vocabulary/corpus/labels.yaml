objects:
  strawberries: strawberry
