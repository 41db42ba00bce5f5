#pragma once
// Reading inputs and writing outputs safely. Every function returns a Status: its sentence says
// what went wrong without the file's name (callers add it with Status::at), its kind what sort of
// failure it is (not-found, denied, no-space, read-only, bad-input for a file of the wrong type
// or size, io).
#include <string>

#include "core/error.h"

namespace seeker {

// Reads a whole file, refusing anything over maxBytes before reading it.
Status readFileLimited(const std::string& path, size_t maxBytes, std::string& out);

// A regular file of at most maxBytes opened for reading (what readFileLimited checks), read in
// pieces: for containers whose parts are read only when needed (a policy out of a checkpoint
// that also holds its replay buffer).
class InputFile {
public:
    InputFile() = default;
    ~InputFile();
    InputFile(const InputFile&) = delete;
    InputFile& operator=(const InputFile&) = delete;
    Status open(const std::string& path, size_t maxBytes);
    uint64_t size() const { return size_; }
    // Up to n bytes from offset into out; fewer only where the file ends (it shrank since open).
    Status readAt(uint64_t offset, size_t n, std::string& out) const;

private:
    int fd_ = -1;
    uint64_t size_ = 0;
};

// Whether path is a regular file of at most maxBytes, checked without opening it for reading in a
// way that could block (for inputs read by a stream rather than readFileLimited).
Status checkRegularFile(const std::string& path, size_t maxBytes);

// The one writer of every output. "-" is standard output. Otherwise: a symbolic link is followed
// and its target replaced; a directory, FIFO, device or socket is refused, and so is a file whose
// permissions do not let this user write it (root's override is not used); the content goes to a
// temporary file beside the target, flushed to disk, then renamed over it with the replaced
// file's permissions, so a crash or a full disk mid-write leaves the previous file intact.
Status writeFileAtomic(const std::string& path, const std::string& content);

// writeFileAtomic in pieces, for outputs written as they are produced: open() checks and creates
// the temporary file, write() appends, commit() flushes and renames it over the target. An
// AtomicFile destroyed without commit() removes its temporary file and leaves the target as it
// was. "-" writes straight to standard output.
class AtomicFile {
public:
    AtomicFile() = default;
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;
    Status open(const std::string& path);
    Status write(const std::string& data);
    Status commit();

private:
    void discard();
    int fd_ = -1;
    bool stdout_ = false;
    unsigned mode_ = 0644;
    std::string target_, tmp_;
};

// Where writeFileAtomic would write path (a symbolic link resolved) and with which permissions;
// a failure when it would refuse.
Status resolveOutputPath(const std::string& path, std::string& target, unsigned& mode);

// Whether writeFileAtomic could write path now: what resolveOutputPath checks, and that the
// folder it goes into exists and lets this user create files. For long jobs, before they start.
Status checkOutputWritable(const std::string& path);
// An exclusive advisory lock (flock) on a lock file, held while the object lives. The kernel
// drops it when the process ends, however it ends, so a killed program never leaves it held.
// acquire fails with kind busy when another process (or another FileLock) holds it, and names
// what is locked with `what` ("the sweep's results folder ...").
class FileLock {
public:
    FileLock() = default;
    ~FileLock();
    FileLock(const FileLock&) = delete;
    FileLock& operator=(const FileLock&) = delete;
    Status acquire(const std::string& path, const std::string& what);
    bool held() const { return fd_ >= 0; }
    void release();

private:
    int fd_ = -1;
};

// The lock a long job (a training) holds on a file it will write again and again (its policy, its
// checkpoint), so that a second job given the same file is refused instead of the two overwriting
// each other's work. The lock file is named by the file's full path (symbolic links followed) in
// the user's training cache, userFolder(TrainingCache)/locks, so no file appears beside the
// user's; `what` names the file in the refusal ("the checkpoint g.gckpt ... is in use by another
// process (LOCK is locked): wait for that training to end, or train to another file"). Where that folder
// cannot be made (a read-only home) the job goes on unlocked: the lock is a guard, not a need.
Status lockOutputFile(const std::string& path, const std::string& what, FileLock& lock);

// Success when a file may be created in path's folder, else why not: a folder that is missing,
// not a folder, or not writable by its permissions, root included (Seeker does not use root's
// override to write where the owner made a folder read-only).
Status checkOutputFolder(const std::string& path);

}  // namespace seeker
