# bad: an obstacle with both a velocity and a path
arena: {width: 70, height: 70}
threats:
  - {position: [15, 15]}
robots:
  - {id: 1, position: [19, 20]}
  - {id: 2, position: [23, 21]}
obstacles:
  - circle: {center: [40, 40], radius: 1}
    velocity: [1, 0]
    path: {waypoints: [[50, 40]], speed: 1}
