# multigoal task file. Goal configurations are computed from the goal poses with the
# analytic IK (goalsets::computeGoalConfigurations), never stored.
name: cubicle
robot: ur5
tool: gripper
profile: cubicle
generator: "cubicle seed 1"
scenes:
  - name: shelf
    objects:
      - {id: shelf_board_0, shape: box, size: [0.37, 0.83, 0.02], position: [0.585, 0, -0.2], orientation: [1, 0, 0, 0]}
      - {id: shelf_board_1, shape: box, size: [0.37, 0.83, 0.02], position: [0.585, 0, 0.04], orientation: [1, 0, 0, 0]}
      - {id: shelf_board_2, shape: box, size: [0.37, 0.83, 0.02], position: [0.585, 0, 0.28], orientation: [1, 0, 0, 0]}
      - {id: shelf_board_3, shape: box, size: [0.37, 0.83, 0.02], position: [0.585, 0, 0.52], orientation: [1, 0, 0, 0]}
      - {id: shelf_board_4, shape: box, size: [0.37, 0.83, 0.02], position: [0.585, 0, 0.76], orientation: [1, 0, 0, 0]}
      - {id: shelf_wall_0, shape: box, size: [0.37, 0.02, 0.98], position: [0.585, -0.405, 0.28], orientation: [1, 0, 0, 0]}
      - {id: shelf_wall_1, shape: box, size: [0.37, 0.02, 0.98], position: [0.585, -0.135, 0.28], orientation: [1, 0, 0, 0]}
      - {id: shelf_wall_2, shape: box, size: [0.37, 0.02, 0.98], position: [0.585, 0.135, 0.28], orientation: [1, 0, 0, 0]}
      - {id: shelf_wall_3, shape: box, size: [0.37, 0.02, 0.98], position: [0.585, 0.405, 0.28], orientation: [1, 0, 0, 0]}
      - {id: shelf_back, shape: box, size: [0.02, 0.83, 0.98], position: [0.76, 0, 0.28], orientation: [1, 0, 0, 0]}
      - {id: pedestal, shape: box, size: [0.3, 0.3, 0.6], position: [0, 0, -0.301], orientation: [1, 0, 0, 0]}
queries:
  - id: "0:I->B"
    scene: 0
    start: [0.959131875, -2.219173262, -2.101649917, 1.179230525, 0.611664452, 1.570796327]
    goal:
      poses:
        - {position: [0.575, 0, 0.64], orientation: [0.707106781, 0, 0.707106781, 0]}
