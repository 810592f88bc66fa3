# The bare flange: no tool body, the tool centre point at tool0 (the flange frame, z out of
# the flange). For a robot whose tool is part of its own description, or for planning the
# flange's pose itself; the arm's own bodies are still checked.
name: flange
bodies: []
tool_centre_point: {position: [0, 0, 0]}
