# UR10e: kinematics and limits. Every value carries its source.
name: ur10e
dh:
  source: "Universal Robots support article 'DH parameters for calculations of kinematics and dynamics' (e-Series table); standard DH, alpha = [pi/2, 0, 0, pi/2, -pi/2, 0]"
  d1: 0.1807
  a2: -0.6127
  a3: -0.57155
  d4: 0.17415
  d5: 0.11985
  d6: 0.11655
joint_position_limits:
  source: "UR10e e-Series user manual: +-360 deg on every joint"
  lower: [-2*pi, -2*pi, -2*pi, -2*pi, -2*pi, -2*pi]
  upper: [2*pi, 2*pi, 2*pi, 2*pi, 2*pi, 2*pi]
joint_velocity_limits:
  source: "UR10e e-Series user manual, technical specifications (rad/s)"
  values: [2*pi/3, 2*pi/3, pi, pi, pi, pi]
joint_acceleration_limits:
  source: "UR publishes no joint acceleration limit (torque limited). Our documented choice: 1.4 rad/s^2, the default joint acceleration of URScript movej; scale it with --acceleration-scale or edit this file"
  values: [1.4, 1.4, 1.4, 1.4, 1.4, 1.4]
