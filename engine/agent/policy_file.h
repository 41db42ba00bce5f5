#pragma once
// The one way a trained policy's file is opened: told apart by its magic (within the larger of
// the two formats' limits), read (a generalist whole, a per-map checkpoint's header and policy
// only), checked once, then flown or described.
//   "SEEKGENL"  the generalist (agent/generalist_file.h): flies any map
//   "SEEKCKPT"  a per-map checkpoint (agent/checkpoint.h): flies the layout it was trained on
#include <memory>
#include <optional>
#include <string>

#include "agent/checkpoint.h"
#include "agent/generalist_file.h"

namespace seeker {

enum class PolicyFileKind { PerMap, Generalist };

struct PolicyFile {
    PolicyFileKind kind = PolicyFileKind::PerMap;
    std::optional<LoadedPolicy> perMap;          // kind PerMap
    std::unique_ptr<GeneralistFile> generalist;  // kind Generalist
};

// Null with "PATH: what is wrong" when the file cannot be read or is neither kind, sound; the
// kind says which: the file's own (not-found, denied, ...), damaged, unsupported (another
// version or observation layout) or bad-input (another kind of file).
std::unique_ptr<PolicyFile> readPolicyFile(const std::string& path, Status& error);

// A Policy flying the file's actor on env; null with "PATH: why" (bad-input) when it cannot fly it.
// uav: the UAV of a team it flies (a generalist only: a per-map policy reads the paper's
// observation, which is UAV 1's).
std::unique_ptr<Policy> makePolicy(const PolicyFile& file, const std::string& path, const Environment& env, Status& error, int uav = 0);
// The look-ahead planner guided by a generalist file's policy ("generalist-lookahead"); null with
// "PATH: why" for a per-map checkpoint or when it cannot fly env.
std::unique_ptr<Policy> makeGuidedSearch(const PolicyFile& file, const std::string& path, const Environment& env, Status& error, int uav = 0);

}  // namespace seeker
