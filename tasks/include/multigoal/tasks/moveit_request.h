#pragma once
/// \file
/// \brief MoveIt's inputs as a task: a MotionPlanRequest in YAML (moveit_msgs, as `rostopic
/// echo`, `ros2 topic echo` and MotionBenchMaker write it), the robot's base pose in the
/// scene's frame, and a MotionBenchMaker directory of scene and request pairs as one task.
///
/// Frames. Our world frame is the robot's DH base frame (kinematics/, collision/). MoveIt's
/// scenes and requests are in a world frame of their own, with the robot's URDF `base_link`
/// somewhere in it; `base_link` is the DH base turned by pi about z (REP-103 against the
/// controller's frame: at q = 0 the DH arm reaches along -x of the DH base, along +x of
/// base_link). Joint values are the same in both. So a scene and its poses are brought into
/// the DH frame by X_DW = (X_WB * Rz(pi))^-1 for a base_link pose X_WB, or X_WB^-1 for a DH one.

#include <optional>
#include <string>
#include <vector>

#include "multigoal/collision/robot_geometry.h"
#include "multigoal/collision/scene.h"
#include "multigoal/kinematics/ur_model.h"
#include "multigoal/tasks/task.h"

namespace multigoal::tasks {

/// \brief Which robot frame a base pose gives.
enum class BaseFrame {
  kDh,        ///< The DH (controller) base frame, ours.
  kBaseLink,  ///< The URDF's base_link: the DH base turned by pi about z.
};
/// \brief "dh" or "base_link"; nullopt otherwise.
std::optional<BaseFrame> parseBaseFrame(const std::string& text);

/// \brief X_WD, the DH base frame in the scene's frame, from the pose X_WB of `frame` there.
Pose dhBaseInScene(const Pose& X_WB, BaseFrame frame);

/// \brief The scene with every object's pose premultiplied by X_DW (the scene frame in the DH
/// frame): the same objects, seen from the robot's base.
collision::Scene sceneInFrame(const collision::Scene& scene, const Pose& X_DW);

/// \brief The frame a request's pose goal is given in (its constraints' header.frame_id).
enum class GoalFrame {
  kScene,     ///< The scene's (no frame_id, or one that is not the robot's).
  kBaseLink,  ///< The robot's URDF base_link.
  kDhBase,    ///< The robot's `base` frame: the DH and controller frame.
};

/// \brief A pose goal of a request: the flange's (tool0's) pose in `frame`.
struct FlangeGoal {
  Pose X = Pose::Identity();
  GoalFrame frame = GoalFrame::kScene;
};

/// \brief What a MotionPlanRequest asks for, in its own terms.
struct PlanRequest {
  Configuration start = Configuration::Zero();
  /// \brief One entry of goal_constraints[] each, in order (MoveIt takes any one of them):
  /// six joint values (joint_constraints naming every arm joint) or a flange pose
  /// (position_constraints and orientation_constraints).
  std::vector<Configuration> joint_goals;
  std::vector<FlangeGoal> flange_goals;
  /// \brief allowed_planning_time (s), 0 when the request leaves it unset (MoveIt's default
  /// message): the budget `plan --request` takes when none is given.
  double allowed_planning_time = 0.0;
  /// \brief max_velocity_scaling_factor and max_acceleration_scaling_factor, in (0, 1]: the
  /// fractions of the robot's joint limits the timed trajectory may use. 0 in the file (unset)
  /// is 1, as MoveIt takes it.
  double velocity_scaling = 1.0;
  double acceleration_scaling = 1.0;
  /// \brief Their lines in the file (0 when not given), for the caller's messages.
  int velocity_scaling_line = 0;
  int acceleration_scaling_line = 0;
  /// \brief Whether `start` is the scene's robot_state (the request named no arm joint).
  bool start_from_scene = false;
  /// \brief What comes before the arm's joint names in the file ("" or "ur5_"): the robot's
  /// link names carry it too.
  std::string joint_prefix;
};

/// \brief Reads a MotionPlanRequest (top level, or under `motion_plan_request` or `request`):
/// start_state.joint_state {name[], position[]} matched by name (the six UR joints,
/// shoulder_pan_joint ... wrist_3_joint, each name alone or after a prefix; other joints, a
/// gripper's, ignored), goal_constraints[], allowed_planning_time and the two scaling factors.
/// Where the request has no start_state, or one that names no arm joint, the start is the
/// robot_state.joint_state of the planning scene `scene` (a MoveIt scene YAML; MoveIt plans
/// from the scene's state with the request's applied over it); without a scene, or when it has
/// none either, that is an error. A start_state naming some arm joints but not all is refused
/// (say every arm joint). Joint values beyond 100 rad are refused (as on the command line). A
/// pose goal's header.frame_id (a ROS 1 leading '/' dropped) is the robot's base_link or base
/// (the DH frame) when it names them with the joints' prefix; any other robot frame is refused;
/// every other frame is taken as the scene's. Throws DataError "FILE:LINE: key: problem" for a
/// missing or repeated joint, a request with no goal, a goal with only some joints, a pose goal
/// on a link other than tool0, without an orientation or with a zero quaternion, a non-finite
/// number, a negative planning time or one beyond planners' longest budget (1e6 s), a scaling
/// factor outside [0, 1].
PlanRequest readMotionPlanRequest(const std::string& path, const std::string& scene = "");

/// \brief A query from a request: its start, and one goal pose of the tool centre point per
/// goal in the DH frame, every IK branch allowed (so a joint goal becomes its whole goal set:
/// its pose, by forward kinematics, reached every way the arm can). `X_DW` as sceneInFrame's.
Query requestQuery(const PlanRequest& request, const kinematics::UrModel& model,
                   const collision::Tool& tool, const Pose& X_DW);

/// \brief What a planning scene's allowed_collision_matrix allows here. Each body gets the name
/// MoveIt gives its link: an arm body the UR description's link (with `prefix`) of the DH frame
/// it moves with (base_link or base_link_inertia, whichever the matrix names; shoulder_link ...
/// wrist_3_link), a tool body the URDF link it comes from (LINK for LINK/2); each object its
/// MoveIt id (every primitive of a collision object). A body and an object the matrix allows
/// (AllowedCollisionMatrix::allows, MoveIt's rule) are an allowed contact, as a task's
/// allowed_contacts. Entries between two links are not applied: the robot's and the tool's
/// collision models name their own allowed pairs, for their own shapes (the matrix's were found
/// for the meshes MoveIt checked), so they stay checked here, the stricter choice.
struct MatrixContacts {
  std::vector<std::pair<std::string, std::string>> contacts;  ///< (body, object): their order
  std::size_t self_pairs = 0;  ///< True entries between two links with bodies: left checked.
  /// \brief Names in a true entry or a true default with no body's link and no object here,
  /// in the matrix's order.
  std::vector<std::string> unmatched;
};
MatrixContacts matrixContacts(const collision::AllowedCollisionMatrix& matrix,
                              const collision::RobotGeometry& robot, const collision::Tool& tool,
                              const collision::Scene& scene, const std::string& prefix);

/// \brief MotionBenchMaker's layout as one task: every `sceneNNNN.yaml` (or `.scene`) in `dir`
/// with its `requestNNNN.yaml`, in order of NNNN; query i has id NNNN and scene i. The robot,
/// tool and profile are names or files (kept as absolute paths, so that the task loads from
/// anywhere). Every query is checked as a task's are: the start valid in its scene, a goal
/// configuration within the limits, every object within collision::kMaxExtent of the base.
/// Throws DataError naming the file for a scene without its request (or the reverse), two
/// files of one number (scene1 and scene0001), an empty directory, a query that fails those
/// checks, or any error of the files themselves. Each scene's allowed_collision_matrix gives
/// its query's allowed contacts (matrixContacts); `notes`, where given, receives one line on
/// what the matrices held that was not applied.
Task importMotionBenchMaker(const std::string& dir, const std::string& robot,
                            const std::string& tool, const std::string& profile, const Pose& X_WB,
                            BaseFrame frame, std::vector<std::string>* notes = nullptr);

}  // namespace multigoal::tasks
