// The `multigoal` command: parses arguments, calls the library, reports. No algorithm here.
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>

#include <ompl/util/Console.h>
#include "arguments.h"
#include "commands.h"

#include "multigoal/core/data_paths.h"
#include "multigoal/core/errors.h"
#include "multigoal/core/version.h"

namespace {

// An error's text as one line: a newline or another control character from a file or the
// command line (a task named "a\nb") shows as '?', so that every error stays one line.
std::string line(const char* text) { return multigoal::messageText(text, 4000); }

}  // namespace

int main(int argc, char** argv) {
  using namespace multigoal::cli;
  CLI::App app{"multigoal: robot-arm motion planning to a goal set of configurations"};
  app.require_subcommand(1);
  std::map<std::string, Command> commands;
  commands["ik"] = addIkCommand(app);
  commands["goals"] = addGoalsCommand(app);
  commands["task"] = addTaskCommand(app);
  commands["check"] = addCheckCommand(app);
  commands["generate-task"] = addGenerateCommand(app);
  commands["import"] = addImportCommand(app);
  commands["time"] = addTimeCommand(app);
  commands["plan"] = addPlanCommand(app);
  commands["optimise"] = addOptimiseCommand(app);
  commands["compare"] = addCompareCommand(app);
  commands["report"] = addReportCommand(app);
  commands["merge"] = addMergeCommand(app);
  commands["view"] = addViewCommand(app);

  // `multigoal --version`: which build this is, and the data directory it reads.
  app.set_version_flag(
      "--version",
      [] {
        std::string data;
        try {
          data = multigoal::dataDirectory();
        } catch (const multigoal::DataError& e) {
          data = std::string("none (") + e.what() + ")";
        }
        return std::string("multigoal ") + multigoal::version() + "\ndata: " + line(data.c_str());
      },
      "Print the version and the data directory, and exit");

  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);  // OMPL's progress chatter off
  std::string name = "multigoal";
  try {
    app.parse(argc, argv);
    const CLI::App* sub = app.get_subcommands().front();
    name += " " + sub->get_name();
    // Print to a buffer first so that a failure leaves no partial output on stdout.
    std::ostringstream buffer;
    const int code = commands.at(sub->get_name())(buffer);
    std::cout << buffer.str() << std::flush;
    return code;
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    if (!app.get_subcommands().empty()) name += " " + app.get_subcommands().front()->get_name();
    std::cerr << name << ": error: " << line(e.what()) << " (see --help)\n";
    return kExitUsage;
  } catch (const UsageError& e) {
    std::cerr << name << ": error: " << line(e.what()) << '\n';
    return kExitUsage;
  } catch (const multigoal::InvalidArgument& e) {
    std::cerr << name << ": error: " << line(e.what()) << '\n';
    return kExitUsage;
  } catch (const multigoal::DataError& e) {
    std::cerr << name << ": error: " << line(e.what()) << '\n';
    return kExitData;
  } catch (const std::filesystem::filesystem_error& e) {
    // An output directory that cannot be made or a file that cannot be moved: what and why.
    const std::string path = e.path1().empty() ? "" : e.path1().string() + ": ";
    std::cerr << name << ": error: " << line((path + e.code().message()).c_str()) << '\n';
    return kExitData;
  } catch (const multigoal::Interrupted& e) {
    std::cerr << name << ": interrupted (signal " << e.signal()
              << "); every file written is complete, run it again to finish\n";
    return 128 + e.signal();
  } catch (const std::domain_error& e) {
    std::cerr << name << ": " << line(e.what()) << '\n';
    return kExitUnreachable;
  } catch (const std::exception& e) {
    std::cerr << name << ": internal error: " << line(e.what()) << '\n';
    return kExitInternal;
  }
}
