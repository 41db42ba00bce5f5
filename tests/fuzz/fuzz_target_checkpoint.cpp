// The checkpoint loader under fuzzing: apart from fuzz_targets.cpp because it needs LibTorch.
#include <cmath>
#include <string>

#include <torch/torch.h>

#include "agent/checkpoint.h"
#include "fuzz_targets.h"

namespace seeker::fuzz {

void checkpoint(std::string_view bytes) {
    std::string error;
    auto p = loadPolicyBytes(std::string(bytes), "fuzz.ckpt", error);
    if (!p) {
        if (error.rfind("fuzz.ckpt: ", 0) != 0) __builtin_trap();  // every refusal names the file
        return;
    }
    // A policy the loader accepts must fly: one forward pass, finite actions in [-1, 1].
    Mlp::Cache cache;
    const torch::Tensor x = torch::zeros({1, p->observationSize});
    const torch::Tensor a = p->actor.forward(x, cache);
    if (a.size(1) != 2 || !torch::isfinite(a).all().item<bool>() || a.abs().max().item<float>() > 1.0f) __builtin_trap();
}

}  // namespace seeker::fuzz
