# A MotionPlanRequest with a pose goal on the flange (tool0) in the world frame: the flange
# pose of q = (0.3, -1.2, 1.4, -1.8, -1.57, 0.2) with base_link at (0, 0, 0.5) turned pi/2
# about z. Prefixed joint names, under motion_plan_request as some tools nest it.
motion_plan_request:
  start_state:
    joint_state:
      name: [ur5_shoulder_pan_joint, ur5_shoulder_lift_joint, ur5_elbow_joint,
             ur5_wrist_1_joint, ur5_wrist_2_joint, ur5_wrist_3_joint]
      position: [0.9, -1.6, 1.6, -1.57, -1.57, 0.0]
  goal_constraints:
  - position_constraints:
    - header: {frame_id: world}
      link_name: ur5_tool0
      target_point_offset: {x: 0, y: 0, z: 0}
      constraint_region:
        primitives:
        - {type: 2, dimensions: [0.001]}
        primitive_poses:
        - position: {x: -0.2921246986021109, y: 0.5747892781348168, z: 0.8278464198707929}
          orientation: {x: 0, y: 0, z: 0, w: 1}
    orientation_constraints:
    - header: {frame_id: world}
      link_name: ur5_tool0
      orientation: {x: -0.9986434189774871, y: -0.04997964372845626, z: 0.003998167853497859, w: 0.014048900296712529}
      absolute_x_axis_tolerance: 0.001
      absolute_y_axis_tolerance: 0.001
      absolute_z_axis_tolerance: 0.001
