#pragma once
// Where the files Seeker ships are: the scenarios, the shipped policies and the documentation.
// An installed Seeker finds them under <prefix>/share/seeker beside its executable; a build
// tree, in the source tree it was built from. One lookup for the CLI, the GUI and the tests.
#include <string>

namespace seeker {

enum class ShippedData { Scenarios, Policies, Docs };

// The directory (without a trailing slash): $SEEKER_SCENARIO_DIR for the scenarios when set,
// else <exe>/../share/seeker/{scenarios,policies,docs} when it exists, else the source tree's
// scenarios/, resources/policies/ or docs/.
std::string shippedDirectory(ShippedData what);

// The shipped generalist policy file (it may be missing in a source checkout without it).
std::string shippedGeneralistPolicy();

// Where the user's own files go (XDG Base Directory): the data folder, $XDG_DATA_HOME/seeker
// (else ~/.local/share/seeker: the results database, trained policies under policies/), and the
// cache, $XDG_CACHE_HOME/seeker-train (else ~/.cache/seeker-train: training checkpoints). A
// relative XDG variable is ignored, as the specification says. Nothing is created.
enum class UserFolder { Data, Policies, TrainingCache };
std::string userFolder(UserFolder which);

}  // namespace seeker
