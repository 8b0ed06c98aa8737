# bad: 100 robots 3 m apart in a 20 m square, where about 30 fit: the message
# says how many (and a far larger request gives up within a work budget)
arena: {width: 70, height: 70}
threats:
  - {position: [15, 15]}
robots:
  random: {count: 100, min_spacing: 3, region: {min: [30, 30], max: [50, 50]}}
