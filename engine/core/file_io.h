#pragma once
#include <string>

namespace seeker {

// Reads a whole file, refusing anything over maxBytes before reading it.
// On failure returns false and puts a sentence (without the file name) into error.
bool readFileLimited(const std::string& path, size_t maxBytes, std::string& out, std::string& error);

// Whether path is a regular file of at most maxBytes, checked without opening it for reading in a
// way that could block (for inputs read by a stream rather than readFileLimited).
bool checkRegularFile(const std::string& path, size_t maxBytes, std::string& error);

// The one writer of every output. "-" is standard output. Otherwise: a symbolic link is followed
// and its target replaced; a directory, FIFO, device or socket is refused, and so is a file whose
// permissions do not let this user write it (root's override is not used); the content goes to a
// temporary file beside the target, flushed to disk, then renamed over it with the replaced
// file's permissions, so a crash or a full disk mid-write leaves the previous file intact.
// On failure: false, and a sentence (without the file name) in error.
bool writeFileAtomic(const std::string& path, const std::string& content, std::string& error);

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
    bool open(const std::string& path, std::string& error);
    bool write(const std::string& data, std::string& error);
    bool commit(std::string& error);

private:
    void discard();
    int fd_ = -1;
    bool stdout_ = false;
    unsigned mode_ = 0644;
    std::string target_, tmp_;
};

// Where writeFileAtomic would write path (a symbolic link resolved) and with which permissions;
// false with a sentence when it would refuse.
bool resolveOutputPath(const std::string& path, std::string& target, unsigned& mode, std::string& error);

// Whether writeFileAtomic could write path now: what resolveOutputPath checks, and that the
// folder it goes into exists and lets this user create files. For long jobs, before they start.
bool checkOutputWritable(const std::string& path, std::string& error);
// Empty when a file may be created in path's folder, else the sentence: a folder that is missing,
// not a folder, or not writable by its permissions, root included (Seeker does not use root's
// override to write where the owner made a folder read-only).
std::string outputFolderProblem(const std::string& path);

}  // namespace seeker
