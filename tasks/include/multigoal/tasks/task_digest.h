#pragma once
/// \file
/// \brief A task's identity from its content: what the planner sees, not the file it came from.
///
/// Two sweeps, shards or plans are of the same task exactly when their digests are equal: a task
/// file and its copy under another name or path are the same task; a query moved, an object
/// shifted by a nanometre, another robot or tool file behind the same name are another task.
/// The digest covers the loaded robot (DH lengths, hardware, velocity and acceleration limits),
/// its bodies with the tool's (shape, link, pose, allowed pairs), the tool's frame and approach,
/// the joint-limit profile, every scene object and every query (scene, start, goal poses with
/// their branches, region, allowed contacts), each number as its exact binary value. It leaves
/// out the names that say nothing to the planner: the task's name, its generator line, the file
/// names of its parts and the scenes' names.

#include <string>

#include "multigoal/tasks/task.h"

namespace multigoal::tasks {

/// \brief The first 16 hex digits (64 bits) of the SHA-256 of taskCanonicalText().
std::string taskDigest(const Task& task, const TaskContext& context);

/// \brief The canonical text the digest is taken of: one line per value, floating-point numbers
/// in C's exact hexadecimal form (%a), strings quoted with their length.
std::string taskCanonicalText(const Task& task, const TaskContext& context);

}  // namespace multigoal::tasks
