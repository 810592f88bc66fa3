#pragma once
// Number formatting shared by the comparison's files (internal).
#include <string>

namespace multigoal::comparison {

/// \brief The shortest text that reads back to the same double ("nan" never appears: callers
/// write empty fields instead).
std::string formatNumber(double value);

}  // namespace multigoal::comparison
