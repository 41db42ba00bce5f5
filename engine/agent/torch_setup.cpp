#include "agent/torch_setup.h"

#include <dlfcn.h>
#include <malloc.h>
#include <torch/torch.h>

namespace seeker {

void useSingleThreadedMath() {
    static bool done = false;
    if (done) return;
    done = true;
    at::set_num_threads(1);
    try {
        at::set_num_interop_threads(1);
    } catch (...) {
        // Already set once in this process (interop threads can be set only before first use).
    }
    // Keep freed tensor memory in the process: returning it to the system after every update
    // and faulting it back in costs more than the update's element-wise work.
    mallopt(M_MMAP_THRESHOLD, 64 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
    // OpenBLAS is linked by LibTorch, not by us: look its setter up at run time.
    using SetThreads = void (*)(int);
    if (auto f = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) f(1);
}

}  // namespace seeker
