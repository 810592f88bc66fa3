#pragma once
/// \file
/// \brief The subcommands of `multigoal`. Each registers its options on the app and returns the
/// function that runs it; the functions print results to `out` and return an exit code.

#include <CLI/CLI.hpp>
#include <functional>
#include <iosfwd>

namespace multigoal::cli {

using Command = std::function<int(std::ostream& out)>;

Command addIkCommand(CLI::App& app);
Command addGoalsCommand(CLI::App& app);
Command addTaskCommand(CLI::App& app);
Command addCheckCommand(CLI::App& app);
Command addGenerateCommand(CLI::App& app);
Command addImportCommand(CLI::App& app);
Command addTimeCommand(CLI::App& app);
Command addPlanCommand(CLI::App& app);
Command addOptimiseCommand(CLI::App& app);
Command addCompareCommand(CLI::App& app);
Command addReportCommand(CLI::App& app);
Command addMergeCommand(CLI::App& app);
Command addViewCommand(CLI::App& app);

}  // namespace multigoal::cli
