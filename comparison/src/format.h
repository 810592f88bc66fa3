#pragma once
// Helpers shared by the comparison's sources (internal).
#include <optional>
#include <string>

namespace multigoal::comparison {

/// \brief The shortest text that reads back to the same double ("nan" never appears: callers
/// write empty fields instead).
std::string formatNumber(double value);

/// \brief Labels (task, planner, selection, N) reach file names, plot titles and OMPL logs, so
/// they hold letters, digits and _+*.#=- only; "" when `label` does, else why not.
std::string labelProblem(const std::string& label);

/// \brief `text` as a file name's stem: letters, digits and '-' kept, '*' as "star", anything
/// else '_' (no '/', no "..").
std::string fileStem(const std::string& text);

/// \brief `text` as a file name's stem that no other text shares (fileStem is not one-to-one):
/// letters, digits and '-' kept, '_' as "__", '*' "_star", '+' "_plus", '.' "_dot", '#' "_hash",
/// '=' "_eq", any other byte "_x" and two hex digits. Never holds '.', which can separate stems.
std::string uniqueFileStem(const std::string& text);

}  // namespace multigoal::comparison
