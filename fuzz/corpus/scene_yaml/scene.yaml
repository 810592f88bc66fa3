name: fixture
objects:
  - {id: block, shape: box, size: [0.2, 0.3, 0.4], position: [0.5, 0, 0.2]}
  - {id: rod, shape: cylinder, radius: 0.01, from: [0.3, -0.5, 0.1], to: [0.3, 0.5, 0.1]}
  - {id: pill, shape: capsule, radius: 0.03, length: 0.2, position: [0, 0.5, 0.5], orientation: [0.7071067811865476, 0.7071067811865476, 0, 0]}
  - {id: ball, shape: sphere, radius: 0.05, position: [-0.4, 0, 0.3]}
