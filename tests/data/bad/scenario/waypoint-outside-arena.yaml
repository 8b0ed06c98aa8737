# bad: a waypoint outside the arena
arena: {width: 70, height: 70}
threats:
  - {position: [15, 15]}
robots:
  - {id: 1, position: [19, 20]}
  - {id: 2, position: [23, 21]}
obstacles:
  - box: {min: [40, 40], max: [42, 41]}
    path: {waypoints: [[50, 40], [80, 40]], speed: 1}
