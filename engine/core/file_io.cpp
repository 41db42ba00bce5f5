#include "core/file_io.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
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
int openRegular(const std::string& path, size_t maxBytes, struct stat& st, std::string& error) {
    // Non-blocking, so a FIFO (or a device) given as input is refused instead of waiting for a writer.
    int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
    if (fd < 0) {
        error = std::string("cannot open: ") + std::strerror(errno);
        return -1;
    }
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        ::close(fd);
        error = S_ISDIR(st.st_mode)                          ? "is a directory, not a file"
                : S_ISFIFO(st.st_mode)                       ? "is a FIFO (named pipe), not a regular file"
                : S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode) ? "is a device, not a regular file"
                : S_ISSOCK(st.st_mode)                       ? "is a socket, not a regular file"
                                                             : "not a regular file";
        return -1;
    }
    if (size_t(st.st_size) > maxBytes) {
        ::close(fd);
        error = "file is " + sizeText(double(st.st_size)) + ", over the " + sizeText(double(maxBytes)) + " limit for this kind of file";
        return -1;
    }
    return fd;
}
}  // namespace

bool checkRegularFile(const std::string& path, size_t maxBytes, std::string& error) {
    struct stat st {};
    const int fd = openRegular(path, maxBytes, st, error);
    if (fd < 0) return false;
    ::close(fd);
    return true;
}

bool readFileLimited(const std::string& path, size_t maxBytes, std::string& out, std::string& error) {
    struct stat st {};
    const int fd = openRegular(path, maxBytes, st, error);
    if (fd < 0) return false;
    out.clear();
    out.resize(size_t(st.st_size));
    size_t got = 0;
    while (got < out.size()) {
        ssize_t n = ::read(fd, &out[got], out.size() - got);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            error = std::string("read failed: ") + std::strerror(errno);
            ::close(fd);
            return false;
        }
        if (n == 0) break;
        got += size_t(n);
    }
    out.resize(got);
    ::close(fd);
    return true;
}

namespace {

bool writeAll(int fd, const std::string& content, std::string& error) {
    size_t done = 0;
    while (done < content.size()) {
        ssize_t n = ::write(fd, content.data() + done, content.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            error = std::string("write failed: ") + std::strerror(errno);
            return false;
        }
        done += size_t(n);
    }
    return true;
}

// Whether the file's mode lets this user write it, without the override root has: Seeker never
// uses root's rights to replace what its owner protected.
bool writableByMode(const struct stat& st) {
    if (st.st_uid == ::geteuid()) return st.st_mode & S_IWUSR;
    if (st.st_gid == ::getegid()) return st.st_mode & S_IWGRP;
    return st.st_mode & S_IWOTH;
}

}  // namespace

std::string outputFolderProblem(const std::string& path) {
    const size_t slash = path.rfind('/');
    const std::string dir = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
    struct stat st {};
    if (::stat(dir.c_str(), &st) != 0) return "its folder " + dir + " cannot be used (" + std::strerror(errno) + ")";
    if (!S_ISDIR(st.st_mode)) return "its folder " + dir + " is not a folder";
    if (::faccessat(AT_FDCWD, dir.c_str(), W_OK | X_OK, AT_EACCESS) != 0)
        return "its folder " + dir + " does not let you create files (" + std::strerror(errno) + ")";
    if (!writableByMode(st)) {
        char mode[8];
        std::snprintf(mode, sizeof mode, "%04o", unsigned(st.st_mode & 07777));
        return "its folder " + dir + " is read-only (mode " + mode + "): not written, even with root's rights";
    }
    return {};
}

bool resolveOutputPath(const std::string& path, std::string& target, unsigned& mode, std::string& error) {
    target = path;
    mode = 0644;
    struct stat st {};
    if (::lstat(path.c_str(), &st) != 0) return true;  // a new file
    if (S_ISLNK(st.st_mode)) {
        char* real = ::realpath(path.c_str(), nullptr);
        if (!real) {
            error = "is a symbolic link to a missing file (" + std::string(std::strerror(errno)) + "): not written";
            return false;
        }
        target = real;
        std::free(real);
        if (::stat(target.c_str(), &st) != 0) return true;
    }
    if (S_ISDIR(st.st_mode))
        error = "is a directory: give a file name";
    else if (S_ISFIFO(st.st_mode))
        error = "is a FIFO (named pipe): Seeker writes regular files (or - for standard output)";
    else if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode))
        error = "is a device: Seeker writes regular files (or - for standard output)";
    else if (S_ISSOCK(st.st_mode))
        error = "is a socket: Seeker writes regular files";
    else if (!S_ISREG(st.st_mode))
        error = "is not a regular file";
    else if (!writableByMode(st))
        error = "is not writable by you (its permissions protect it): not replaced";
    if (!error.empty()) return false;
    mode = st.st_mode & 07777;
    return true;
}

bool checkOutputWritable(const std::string& path, std::string& error) {
    if (path == "-") return true;
    std::string target;
    unsigned mode = 0644;
    if (!resolveOutputPath(path, target, mode, error)) return false;
    error = outputFolderProblem(target);
    return error.empty();
}

AtomicFile::~AtomicFile() { discard(); }

void AtomicFile::discard() {
    if (fd_ >= 0) {
        ::close(fd_);
        ::unlink(tmp_.c_str());
    }
    fd_ = -1;
}

bool AtomicFile::open(const std::string& path, std::string& error) {
    discard();
    stdout_ = path == "-";
    if (stdout_) return true;
    if (!resolveOutputPath(path, target_, mode_, error)) return false;
    if (error = outputFolderProblem(target_); !error.empty()) return false;
    tmp_ = target_ + ".tmp-" + std::to_string(::getpid());
    fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0600);
    if (fd_ < 0 && errno == EEXIST) {
        ::unlink(tmp_.c_str());  // left by an earlier process of the same id that died
        fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0600);
    }
    if (fd_ < 0) {
        error = "cannot create " + tmp_ + ": " + std::strerror(errno);
        return false;
    }
    return true;
}

bool AtomicFile::write(const std::string& data, std::string& error) {
    if (stdout_) return writeAll(STDOUT_FILENO, data, error);
    if (fd_ < 0) {
        error = "not open";
        return false;
    }
    if (writeAll(fd_, data, error)) return true;
    discard();
    return false;
}

bool AtomicFile::commit(std::string& error) {
    if (stdout_) return true;
    if (fd_ < 0) {
        error = "not open";
        return false;
    }
    ::fchmod(fd_, mode_t(mode_));  // the replaced file's permissions (0644 for a new one)
    if (::fsync(fd_) != 0) {
        error = std::string("flush to disk failed: ") + std::strerror(errno);
        discard();
        return false;
    }
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) {
        error = std::string("close failed: ") + std::strerror(errno);
        ::unlink(tmp_.c_str());
        return false;
    }
    if (::rename(tmp_.c_str(), target_.c_str()) != 0) {
        error = std::string("cannot replace the file: ") + std::strerror(errno);
        ::unlink(tmp_.c_str());
        return false;
    }
    // Make the rename itself durable.
    std::string dir = target_.find('/') == std::string::npos ? "." : target_.substr(0, target_.rfind('/'));
    if (dir.empty()) dir = "/";
    int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd >= 0) {
        ::fsync(dfd);
        ::close(dfd);
    }
    return true;
}

bool writeFileAtomic(const std::string& path, const std::string& content, std::string& error) {
    AtomicFile f;
    return f.open(path, error) && f.write(content, error) && f.commit(error);
}

}  // namespace seeker
