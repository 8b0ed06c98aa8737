# bad: a robot inside a rotated box (outside the box its corners would span unrotated)
arena: {width: 70, height: 70}
threats:
  - {position: [15, 15]}
robots:
  - {id: 1, position: [19, 20]}
  - {id: 2, position: [23, 21]}
obstacles:
  - box: {center: [23, 18], size: [8, 1], angle: 90}
