// The checkpoint loader under fuzzing: apart from fuzz_targets.cpp because it needs LibTorch.
#include <cmath>
#include <string>

#include <torch/torch.h>

#include "agent/checkpoint.h"
#include "fuzz_targets.h"

namespace seeker::fuzz {

void checkpoint(std::string_view bytes) {
    Status error;
    auto p = loadPolicyBytes(std::string(bytes), "fuzz.ckpt", error);
    if (!p) {
        if (error.error.rfind("fuzz.ckpt: ", 0) != 0) __builtin_trap();  // every refusal names the file
        return;
    }
    // A policy the loader accepts must fly: one forward pass of the right shape, every action in
    // tanh's [-1, 1]. NaN is allowed: weights within the loader's bound can still overflow in a
    // deep network, and the environment flies a non-finite action as "stay".
    Mlp::Cache cache;
    const torch::Tensor x = torch::zeros({1, p->observationSize});
    const torch::Tensor a = p->actor.forward(x, cache);
    if (a.dim() != 2 || a.size(0) != 1 || a.size(1) != 2) __builtin_trap();
    for (int k = 0; k < 2; ++k) {
        const float v = a[0][k].item<float>();
        if (!std::isnan(v) && std::fabs(v) > 1.0f) __builtin_trap();
    }
}

}  // namespace seeker::fuzz
