#pragma once
#include <string>

namespace seeker {

// Reads a whole file, refusing anything over maxBytes before reading it.
// On failure returns false and puts a sentence (without the file name) into error.
bool readFileLimited(const std::string& path, size_t maxBytes, std::string& out, std::string& error);

// The one writer of every output. "-" is standard output. Otherwise: a symbolic link is followed
// and its target replaced; a directory, FIFO, device or socket is refused, and so is a file whose
// permissions do not let this user write it (root's override is not used); the content goes to a
// temporary file beside the target, flushed to disk, then renamed over it with the replaced
// file's permissions, so a crash or a full disk mid-write leaves the previous file intact.
// On failure: false, and a sentence (without the file name) in error.
bool writeFileAtomic(const std::string& path, const std::string& content, std::string& error);

// Where writeFileAtomic would write path (a symbolic link resolved) and with which permissions;
// false with a sentence when it would refuse.
bool resolveOutputPath(const std::string& path, std::string& target, unsigned& mode, std::string& error);

// Whether writeFileAtomic could write path now: what resolveOutputPath checks, and that the
// folder it goes into exists and lets this user create files. For long jobs, before they start.
bool checkOutputWritable(const std::string& path, std::string& error);

}  // namespace seeker
