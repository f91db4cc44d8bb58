# An S-curve: a straight start, a half turn left, a half turn right, a straight end.
description: S-curve of 0.15 m radius turns, s = 1.8
path:
  - straight: {count: 8}
  - arc: {radius: 0.15, angle: 180}
  - arc: {radius: 0.15, angle: -180}
  - straight: {count: 8}
