#pragma once
// What the planners' tests plan on: cubicle query 12 to its 3 closest goal configurations, a
// query every family solves within a small iteration budget.

#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include <memory>

#include "multigoal/tasks/task.h"

namespace multigoal::planners {

class CubicleQuery : public ::testing::Test {
 protected:
  void SetUp() override {
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    task_ = tasks::task("cubicle");
    context_ = tasks::loadContext(task_);
    world_ =
        std::make_shared<collision::CollisionWorld>(tasks::collisionWorld(task_, context_, kQuery));
    start_ = task_.queries[kQuery].start;
    goals_ = tasks::goalSet(task_, context_, kQuery).closest(start_, 3);
  }
  static constexpr int kQuery = 12;
  tasks::Task task_;
  tasks::TaskContext context_;
  std::shared_ptr<collision::CollisionWorld> world_;
  kinematics::Configuration start_;
  goalsets::GoalSet goals_;
};

}  // namespace multigoal::planners
