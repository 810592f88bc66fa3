// A user's program that needs goal sets only, built against the installed `goalsets` component
// through a static library of its own.
#include <cstdio>

#include "goal_counts.h"

int main() {
  const std::size_t goals = cubicleGoalCount();
  std::printf("goalsets consumer: %zu goals\ndata: %s\n", goals, multigoalData().c_str());
  return goals == 256 ? 0 : 1;
}
