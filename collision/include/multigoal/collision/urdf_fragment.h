#pragma once
/// \file
/// \brief The collision bodies of a part of a URDF: a tool (a force-torque sensor, a gripper)
/// as its robot description gives it, read with urdfdom, meshes with assimp.
///
/// The fragment is the link `root` and every link below it. Its place on the arm comes from the
/// URDF too: the links between `flange` (the arm's tool0) and `root` must be joined by fixed
/// joints, so that the fragment is rigid on the flange. Joints inside the fragment (a gripper's
/// fingers) stand at the positions given, 0 for the others, mimic joints following theirs.

#include <map>
#include <string>
#include <vector>

#include "multigoal/collision/robot_geometry.h"

namespace multigoal::collision {

struct UrdfFragmentSource {
  std::string urdf;              ///< The URDF file.
  std::string flange = "tool0";  ///< The link at the arm's flange (DH frame 6).
  std::string root;              ///< The fragment's first link.
  /// \brief Where `package://P/R` is: `package_directory/P/R` ("": the URDF's directory).
  /// Other relative mesh names are relative to the URDF's directory.
  std::string package_directory;
  std::map<std::string, double> joints;  ///< Positions of the fragment's moving joints.
};

struct UrdfFragment {
  /// \brief One body per collision element, named after its link (`LINK`, then `LINK/2`, ...
  /// for a link's further elements), on link 6, posed in the flange frame.
  std::vector<Body> bodies;
  /// \brief Every link of the fragment and the flange itself: its frame in the flange frame.
  std::map<std::string, Pose> X_F_link;
};

/// \brief Throws DataError "URDF: ..." naming the file and the link, joint or mesh at fault:
/// a file urdfdom cannot parse, an unknown link or joint, a moving joint between flange and
/// root, a planar or floating joint, a joint position outside its limits, a missing or
/// unreadable mesh, a fragment with no collision geometry.
UrdfFragment readUrdfFragment(const UrdfFragmentSource& source);

}  // namespace multigoal::collision
