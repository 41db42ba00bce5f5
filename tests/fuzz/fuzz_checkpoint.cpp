// libFuzzer harness: clang++ -fsanitize=fuzzer,address,undefined (see tests/fuzz/README.md).
#include "agent/torch_setup.h"
#include "fuzz_targets.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    seeker::useSingleThreadedMath();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    seeker::fuzz::checkpoint(std::string_view(reinterpret_cast<const char*>(data), size));
    return 0;
}
