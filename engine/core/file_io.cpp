#include "core/file_io.h"

#include "core/hash.h"
#include "core/install_paths.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace seeker {

namespace {
std::string sizeText(double bytes) {
    char buf[64];
    if (bytes >= 1024.0 * 1024.0)
        std::snprintf(buf, sizeof buf, "%.1f MiB", bytes / (1024.0 * 1024.0));
    else
        std::snprintf(buf, sizeof buf, "%.0f KiB", bytes / 1024.0);
    return buf;
}
}  // namespace

namespace {
// Opens path for reading without blocking and checks it is a regular file within maxBytes; -1
// with a sentence otherwise.
int openRegular(const std::string& path, size_t maxBytes, struct stat& st, Status& status) {
    // Non-blocking, so a FIFO (or a device) given as input is refused instead of waiting for a writer.
    int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
    if (fd < 0) {
        status = Status::fromErrno("cannot open: ", errno);
        return -1;
    }
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        ::close(fd);
        status = Status::failure(S_ISDIR(st.st_mode)                          ? "is a directory, not a file"
                                 : S_ISFIFO(st.st_mode)                       ? "is a FIFO (named pipe), not a regular file"
                                 : S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode) ? "is a device, not a regular file"
                                 : S_ISSOCK(st.st_mode)                       ? "is a socket, not a regular file"
                                                                              : "not a regular file",
                                 ErrorKind::BadInput);
        return -1;
    }
    if (size_t(st.st_size) > maxBytes) {
        ::close(fd);
        status =
            Status::failure("file is " + sizeText(double(st.st_size)) + ", over the " + sizeText(double(maxBytes)) + " limit for this kind of file",
                            ErrorKind::BadInput);
        return -1;
    }
    return fd;
}
}  // namespace

Status checkRegularFile(const std::string& path, size_t maxBytes) {
    struct stat st {};
    Status status;
    const int fd = openRegular(path, maxBytes, st, status);
    if (fd >= 0) ::close(fd);
    return status;
}

InputFile::~InputFile() {
    if (fd_ >= 0) ::close(fd_);
}

Status InputFile::open(const std::string& path, size_t maxBytes) {
    if (fd_ >= 0) ::close(fd_);
    struct stat st {};
    Status status;
    fd_ = openRegular(path, maxBytes, st, status);
    size_ = fd_ >= 0 ? uint64_t(st.st_size) : 0;
    return status;
}

Status InputFile::readAt(uint64_t offset, size_t n, std::string& out) const {
    out.clear();
    if (fd_ < 0) return Status::failure("read failed: the file is not open", ErrorKind::Io);
    out.resize(n);
    size_t got = 0;
    while (got < n) {
        const ssize_t r = ::pread(fd_, &out[got], n - got, off_t(offset + got));
        if (r < 0 && errno == EINTR) continue;
        if (r < 0) return out.clear(), Status::fromErrno("read failed: ", errno);
        if (r == 0) break;
        got += size_t(r);
    }
    out.resize(got);
    return {};
}

Status readFileLimited(const std::string& path, size_t maxBytes, std::string& out) {
    InputFile f;
    if (Status st = f.open(path, maxBytes); !st) return st;
    return f.readAt(0, size_t(f.size()), out);
}

namespace {

Status writeAll(int fd, const std::string& content) {
    size_t done = 0;
    while (done < content.size()) {
        ssize_t n = ::write(fd, content.data() + done, content.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return Status::fromErrno("write failed: ", errno);
        done += size_t(n);
    }
    return {};
}

// Whether the file's mode lets this user write it, without the override root has: Seeker never
// uses root's rights to replace what its owner protected.
bool writableByMode(const struct stat& st) {
    if (st.st_uid == ::geteuid()) return st.st_mode & S_IWUSR;
    if (st.st_gid == ::getegid()) return st.st_mode & S_IWGRP;
    return st.st_mode & S_IWOTH;
}

}  // namespace

Status checkOutputFolder(const std::string& path) {
    const size_t slash = path.rfind('/');
    const std::string dir = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
    struct stat st {};
    if (::stat(dir.c_str(), &st) != 0) {
        const int err = errno;
        return Status::failure("its folder " + dir + " cannot be used (" + std::strerror(err) + ")", errnoKind(err));
    }
    if (!S_ISDIR(st.st_mode)) return Status::failure("its folder " + dir + " is not a folder", ErrorKind::NotFound);
    if (::faccessat(AT_FDCWD, dir.c_str(), W_OK | X_OK, AT_EACCESS) != 0) {
        const int err = errno;
        return Status::failure("its folder " + dir + " does not let you create files (" + std::strerror(err) + ")", errnoKind(err));
    }
    if (!writableByMode(st)) {
        char mode[8];
        std::snprintf(mode, sizeof mode, "%04o", unsigned(st.st_mode & 07777));
        return Status::failure("its folder " + dir + " is read-only (mode " + mode + "): not written, even with root's rights", ErrorKind::Denied);
    }
    return {};
}

Status resolveOutputPath(const std::string& path, std::string& target, unsigned& mode) {
    target = path;
    mode = 0644;
    struct stat st {};
    if (::lstat(path.c_str(), &st) != 0) return {};  // a new file
    if (S_ISLNK(st.st_mode)) {
        char* real = ::realpath(path.c_str(), nullptr);
        if (!real) {
            const int err = errno;
            return Status::failure("is a symbolic link to a missing file (" + std::string(std::strerror(err)) + "): not written", errnoKind(err));
        }
        target = real;
        std::free(real);
        if (::stat(target.c_str(), &st) != 0) return {};
    }
    const char* refusal = S_ISDIR(st.st_mode)    ? "is a directory: give a file name"
                          : S_ISFIFO(st.st_mode) ? "is a FIFO (named pipe): Seeker writes regular files (or - for standard output)"
                          : S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode) ? "is a device: Seeker writes regular files (or - for standard output)"
                          : S_ISSOCK(st.st_mode)                       ? "is a socket: Seeker writes regular files"
                          : !S_ISREG(st.st_mode)                       ? "is not a regular file"
                                                                       : nullptr;
    if (refusal) return Status::failure(refusal, ErrorKind::BadInput);
    if (!writableByMode(st)) return Status::failure("is not writable by you (its permissions protect it): not replaced", ErrorKind::Denied);
    mode = st.st_mode & 07777;
    return {};
}

Status checkOutputWritable(const std::string& path) {
    if (path == "-") return {};
    std::string target;
    unsigned mode = 0644;
    if (Status st = resolveOutputPath(path, target, mode); !st) return st;
    return checkOutputFolder(target);
}

FileLock::~FileLock() { release(); }

void FileLock::release() {
    if (fd_ >= 0) ::close(fd_);  // closing the descriptor drops the lock
    fd_ = -1;
}

Status FileLock::acquire(const std::string& path, const std::string& what) {
    release();
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
    if (fd < 0) return Status::fromErrno(path + ": cannot open the lock file: ", errno);
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
        const int err = errno;
        ::close(fd);
        if (err == EWOULDBLOCK) return Status::failure(what + " is in use by another process (" + path + " is locked)", ErrorKind::Busy);
        return Status::fromErrno(path + ": cannot lock: ", err);
    }
    fd_ = fd;
    return {};
}

Status lockOutputFile(const std::string& path, const std::string& what, FileLock& lock) {
    std::error_code ec;  // weakly_canonical follows symbolic links; the writer itself says what else is wrong with the path
    const std::filesystem::path absolute = std::filesystem::absolute(path, ec);
    std::filesystem::path full = std::filesystem::weakly_canonical(absolute, ec);
    if (ec || full.empty()) full = absolute.lexically_normal();  // unresolvable: still this file's own lock
    const std::string dir = userFolder(UserFolder::TrainingCache) + "/locks";
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir, ec)) return {};
    Fnv1a64 h;
    h.str(full.string());
    const Status st = lock.acquire(dir + "/" + full.filename().string().substr(0, 100) + "-" + h.hex() + ".lock", what);
    if (st.kind != ErrorKind::Busy) return {};
    return Status::failure(st.error + ": wait for that training to end, or train to another file", st.kind);
}

AtomicFile::~AtomicFile() { discard(); }

void AtomicFile::discard() {
    if (fd_ >= 0) {
        ::close(fd_);
        ::unlink(tmp_.c_str());
    }
    fd_ = -1;
}

Status AtomicFile::open(const std::string& path) {
    discard();
    stdout_ = path == "-";
    if (stdout_) return {};
    if (Status st = resolveOutputPath(path, target_, mode_); !st) return st;
    if (Status st = checkOutputFolder(target_); !st) return st;
    tmp_ = target_ + ".tmp-" + std::to_string(::getpid());
    fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0600);
    if (fd_ < 0 && errno == EEXIST) {
        ::unlink(tmp_.c_str());  // left by an earlier process of the same id that died
        fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0600);
    }
    if (fd_ < 0) return Status::fromErrno("cannot create " + tmp_ + ": ", errno);
    return {};
}

Status AtomicFile::write(const std::string& data) {
    if (stdout_) return writeAll(STDOUT_FILENO, data);
    if (fd_ < 0) return Status::failure("not open");
    Status st = writeAll(fd_, data);
    if (!st) discard();
    return st;
}

Status AtomicFile::commit() {
    if (stdout_) return {};
    if (fd_ < 0) return Status::failure("not open");
    ::fchmod(fd_, mode_t(mode_));  // the replaced file's permissions (0644 for a new one)
    if (::fsync(fd_) != 0) {
        Status st = Status::fromErrno("flush to disk failed: ", errno);
        discard();
        return st;
    }
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) {
        Status st = Status::fromErrno("close failed: ", errno);
        ::unlink(tmp_.c_str());
        return st;
    }
    if (::rename(tmp_.c_str(), target_.c_str()) != 0) {
        Status st = Status::fromErrno("cannot replace the file: ", errno);
        ::unlink(tmp_.c_str());
        return st;
    }
    // Make the rename itself durable.
    std::string dir = target_.find('/') == std::string::npos ? "." : target_.substr(0, target_.rfind('/'));
    if (dir.empty()) dir = "/";
    int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd >= 0) {
        ::fsync(dfd);
        ::close(dfd);
    }
    return {};
}

Status writeFileAtomic(const std::string& path, const std::string& content) {
    AtomicFile f;
    Status st = f.open(path);
    if (st) st = f.write(content);
    if (st) st = f.commit();
    return st;
}

}  // namespace seeker
