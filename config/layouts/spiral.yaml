# An inward spiral: the radius of the path shrinks from 0.35 m to 0.08 m over two and a half turns.
description: inward spiral, 2.5 turns, radius 0.35 m -> 0.08 m
path:
  - straight: {count: 3}
  - spiral: {radius: 0.35, radius_end: 0.08, angle: 900}
