#pragma once
/// \file
/// \brief The library's version, as its CMake project and package give it.

namespace multigoal {

/// \brief "MAJOR.MINOR.PATCH" of this build (`multigoal --version`, Python's `__version__`).
const char* version();

}  // namespace multigoal
