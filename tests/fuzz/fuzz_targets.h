#pragma once
// The loaders under fuzzing, each as one function of bytes, shared by the libFuzzer harnesses
// and by the corpus replay that runs in the normal test suite.
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace seeker::fuzz {

void scenario(std::string_view bytes);
void trajectories(std::string_view bytes);
void trainConfig(std::string_view bytes);
// In fuzz_target_checkpoint.cpp (needs LibTorch).
void checkpoint(std::string_view bytes);
// In fuzz_target_sweep.cpp (needs the sweep and geo libraries): a sweep file, a cell's
// done.json, a scenario's flight plans in every format, and a GIS file.
void sweepFile(std::string_view bytes);
void cellResult(std::string_view bytes);
void flightExport(std::string_view bytes);
// A GIS file (whatever GDAL reads) imported as a search mission: refused with the file named, or
// a valid, placed scenario.
void gisInput(std::string_view bytes);

}  // namespace seeker::fuzz
