// libFuzzer harness: GIS files through the mission import (tests/fuzz/README.md).
#include "fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    seeker::fuzz::gisInput(std::string_view(reinterpret_cast<const char*>(data), size));
    return 0;
}
