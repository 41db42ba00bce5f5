// libFuzzer harness: scenarios through the flight-plan export (tests/fuzz/README.md).
#include "fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    seeker::fuzz::flightExport(std::string_view(reinterpret_cast<const char*>(data), size));
    return 0;
}
