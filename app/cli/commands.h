#pragma once
#include <string>
#include <vector>

namespace seeker::cli {

using Argv = std::vector<std::string>;

int cmdScenario(const Argv& args);
int cmdRender(const Argv& args);
int cmdSimulate(const Argv& args);
int cmdDemo(const Argv& args);
int cmdEvaluate(const Argv& args);
int cmdRuns(const Argv& args);

// Prints "seeker-cli CMD: error: MSG" and the hint to use --help; returns kExitUsage.
int usageError(const std::string& command, const std::string& message);
bool wantsHelp(const Argv& args);

}  // namespace seeker::cli
