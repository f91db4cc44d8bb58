# A fork into three: the row grows by 1.2 per domino to a domino of 2.07 times the size,
# which falls onto three smaller dominoes (0.65 times) side by side: left, straight on, right.
description: fork into three branches after a growing run
path:
  - straight: {count: 6}
  - straight: {count: 4, growth: 1.2}
  - fork:
      - offset: 0.0165
        path: [{arc: {radius: 0.3, angle: 40, scale: 0.65}}, {straight: {count: 12}}]
      - offset: 0.0
        path: [{straight: {count: 16, scale: 0.65}}]
      - offset: -0.0165
        path: [{arc: {radius: 0.3, angle: -40, scale: 0.65}}, {straight: {count: 12}}]
