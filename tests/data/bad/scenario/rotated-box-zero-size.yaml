# bad: a rotated box of zero width
arena: {width: 70, height: 70}
threats:
  - {position: [15, 15]}
robots:
  - {id: 1, position: [19, 20]}
  - {id: 2, position: [23, 21]}
obstacles:
  - box: {center: [40, 40], size: [0, 3], angle: 30}
