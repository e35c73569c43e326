# Training (system-spec Sec. IV, "Experimental Procedure"): move a bottle between two tables
# of different heights. World frame = odom; the robot starts at the origin facing +x.
name: training
summary: A bottle moved from a 0.75 m table (front left) to a 0.55 m table (front right).
robot_start: [0.0, 0.0, 0.0]
furniture:
  - {name: table_high, kind: box, center: [0.85, 0.45], size: [0.6, 0.6], bottom: 0.0, top: 0.75}
  - {name: table_low, kind: box, center: [0.85, -0.45], size: [0.6, 0.6], bottom: 0.0, top: 0.55,
     rgba: [0.45, 0.35, 0.25, 1.0]}
targets:
  - {name: table_low_top, center: [0.85, -0.45, 0.65], size: [0.6, 0.6, 0.2]}
objects:
  - {name: bottle, kind: bottle, position: [0.7, 0.3, 0.75], target: table_low_top}
