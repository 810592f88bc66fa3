# A MotionPlanRequest with a joint goal, as MotionBenchMaker writes it: the start with a
# gripper joint after the arm's, joint constraints by name.
group_name: manipulator
allowed_planning_time: 1.0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint,
           wrist_3_joint, robotiq_85_left_knuckle_joint]
    position: [0.9, -1.6, 1.6, -1.57, -1.57, 0.0, 0.04]
goal_constraints:
- name: ''
  joint_constraints:
  - {joint_name: wrist_3_joint, position: 0.2, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: shoulder_pan_joint, position: 0.3, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: shoulder_lift_joint, position: -1.2, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: elbow_joint, position: 1.4, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: wrist_1_joint, position: -1.8, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: wrist_2_joint, position: -1.57, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  position_constraints: []
  orientation_constraints: []
