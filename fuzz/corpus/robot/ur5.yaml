# UR5 (CB3): kinematics and limits. Every value carries its source.
name: ur5
dh:
  source: "ros-industrial universal_robot, ur_kinematics/src/ur_kin.cpp (UR5_PARAMS); standard DH, alpha = [pi/2, 0, 0, pi/2, -pi/2, 0]"
  d1: 0.089159
  a2: -0.42500
  a3: -0.39225
  d4: 0.10915
  d5: 0.09465
  d6: 0.0823
joint_position_limits:
  source: "UR5 CB3 user manual: +-360 deg on every joint"
  lower: [-2*pi, -2*pi, -2*pi, -2*pi, -2*pi, -2*pi]
  upper: [2*pi, 2*pi, 2*pi, 2*pi, 2*pi, 2*pi]
joint_velocity_limits:
  source: "UR5 CB3 user manual, technical specifications (rad/s)"
  values: [pi, pi, pi, pi, pi, pi]
joint_acceleration_limits:
  source: "UR publishes no joint acceleration limit (torque limited). Our documented choice: 1.4 rad/s^2, the default joint acceleration of URScript movej; scale it with --acceleration-scale or edit this file"
  values: [1.4, 1.4, 1.4, 1.4, 1.4, 1.4]
