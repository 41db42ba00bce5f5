#pragma once

namespace seeker {

// Small MLPs are fastest single-threaded on this kind of machine (two intra-op threads were
// measured 40x slower). OpenBLAS ignores torch's thread setting, so it is told separately.
void useSingleThreadedMath();

}  // namespace seeker
