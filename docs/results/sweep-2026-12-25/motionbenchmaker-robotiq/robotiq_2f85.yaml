# The FT-300 sensor and Robotiq 2F-85 of MotionBenchMaker's UR5 (ur5_robotiq85.urdf, as published).
name: robotiq_2f85
urdf: {file: ur5/ur5_robotiq85.urdf, root: fts_robotside, flange: tool0}
tool_centre_point: {link: robotiq_85_base_link, position: [0, 0, 0.15]}
