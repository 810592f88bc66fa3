#pragma once
// A consumer's own library over multigoal's goal sets; its users see none of multigoal's headers.
#include <cstddef>
#include <string>

std::size_t cubicleGoalCount();  // of one UR5 pose under the cubicle profile
std::string multigoalData();     // the data directory multigoal reads
