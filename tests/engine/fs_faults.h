#pragma once
// File-system faults on demand, for the tests that check a failed save keeps the old file.
// Both act on this process (or thread) only, so tests under ctest, each in its own process,
// do not disturb one another.
#include <csignal>
#include <cstddef>
#include <string>
#include <linux/capability.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace seeker::test {

// A full disk, as far as this process can tell: while it lives, no file may grow past `bytes`
// (RLIMIT_FSIZE), so a write that crosses it fails (EFBIG) the way a write to a full disk fails
// (ENOSPC). SIGXFSZ, which would otherwise kill the process, is ignored meanwhile.
class FileSizeCap {
public:
    explicit FileSizeCap(size_t bytes) {
        oldHandler_ = std::signal(SIGXFSZ, SIG_IGN);
        ::getrlimit(RLIMIT_FSIZE, &saved_);
        rlimit capped = saved_;
        capped.rlim_cur = rlim_t(bytes);
        ::setrlimit(RLIMIT_FSIZE, &capped);
    }
    ~FileSizeCap() {
        ::setrlimit(RLIMIT_FSIZE, &saved_);
        std::signal(SIGXFSZ, oldHandler_);
    }
    FileSizeCap(const FileSizeCap&) = delete;
    FileSizeCap& operator=(const FileSizeCap&) = delete;

private:
    rlimit saved_{};
    void (*oldHandler_)(int) = nullptr;
};

// A read-only directory, for root too: the directory is made 0555 and, because root writes
// through permissions, this thread gives up CAP_DAC_OVERRIDE and CAP_DAC_READ_SEARCH from its
// effective set (capabilities are per thread; they stay permitted and come back afterwards).
class ReadOnlyDir {
public:
    explicit ReadOnlyDir(std::string dir) : dir_(std::move(dir)) {
        ::chmod(dir_.c_str(), 0555);
        header_.version = _LINUX_CAPABILITY_VERSION_3;
        header_.pid = 0;
        if (::syscall(SYS_capget, &header_, saved_) != 0) return;
        __user_cap_data_struct lowered[2] = {saved_[0], saved_[1]};
        lowered[0].effective &= ~((1u << CAP_DAC_OVERRIDE) | (1u << CAP_DAC_READ_SEARCH));
        dropped_ = ::syscall(SYS_capset, &header_, lowered) == 0;
    }
    ~ReadOnlyDir() {
        if (dropped_) ::syscall(SYS_capset, &header_, saved_);
        ::chmod(dir_.c_str(), 0755);
    }
    ReadOnlyDir(const ReadOnlyDir&) = delete;
    ReadOnlyDir& operator=(const ReadOnlyDir&) = delete;

private:
    std::string dir_;
    __user_cap_header_struct header_{};
    __user_cap_data_struct saved_[2]{};
    bool dropped_ = false;
};

}  // namespace seeker::test
