#include "multigoal/core/version.h"

namespace multigoal {

const char* version() { return MULTIGOAL_VERSION; }

}  // namespace multigoal
