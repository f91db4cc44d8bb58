# A fork into two: domino 10 falls onto two dominoes standing side by side, each the start of a
# branch that curves away (left and right) and runs on straight.
description: fork into two branches
path:
  - straight: {count: 10}
  - fork:
      - offset: 0.0115
        path: [{arc: {radius: 0.4, angle: 25}}, {straight: {count: 12}}]
      - offset: -0.0115
        path: [{arc: {radius: 0.4, angle: -25}}, {straight: {count: 12}}]
