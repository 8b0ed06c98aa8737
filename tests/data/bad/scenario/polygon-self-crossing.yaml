# bad: a polygon whose edges cross (a bow tie)
arena: {width: 70, height: 70}
threats:
  - {position: [15, 15]}
robots:
  - {id: 1, position: [19, 20]}
  - {id: 2, position: [23, 21]}
obstacles:
  - polygon: {vertices: [[40, 40], [50, 50], [50, 40], [40, 50]]}
