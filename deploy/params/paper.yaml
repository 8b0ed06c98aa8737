# The paper's method as written (Li & Yang): the parameters `--method paper`
# runs with. Every shoal rule is off, and the open choices are read literally:
# Avr(i) averages over every robot within R_s (Algorithm 1) and no robot is an
# obstacle on another's maps (eq. 10 and 13 name robots only as +E sources).
# `--method shoal --params deploy/params/paper.yaml` runs the same controller.
# The numbers the paper leaves open (beta, dt, iterations, C_A, C_R, d_s, U)
# keep shoal's defaults (default.yaml): the paper gives no values for them.
forces:
  robot_obstacle_distance: 0
adaptive:
  average_over: 0
rules:
  remember_target: false
  search_when_cut_off: false
  full_memory_pull: false
  go_on_when_lost: false
  escape_no_return: false
  repulsion_bodies: false
  handoff_needs_no_threat: false
  new_threat_in_range_only: false
  skip_obstacle_cells: false
  inhibited_fallback: false
  inhibition_without_bodies: false
  escape_to_safe_ground: false
  escape_distance_grows: false
  flee_flight_origin: false
  escape_keeps_distance: false
  newest_escape_leads: false
  flee_alarm_places: false
  escape_towards_leader: false
