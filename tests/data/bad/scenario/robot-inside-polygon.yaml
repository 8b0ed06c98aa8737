# bad: a robot inside a concave polygon (the L around its notch)
arena: {width: 70, height: 70}
threats:
  - {position: [15, 15]}
robots:
  - {id: 1, position: [19, 20]}
  - {id: 2, position: [23, 21]}
obstacles:
  - polygon: {vertices: [[18, 18], [24, 18], [24, 20], [20, 20], [20, 24], [18, 24]]}
