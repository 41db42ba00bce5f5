#pragma once
#include <string>

namespace seeker {

// Reads a whole file, refusing anything over maxBytes before reading it.
// On failure returns false and puts a sentence (without the file name) into error.
bool readFileLimited(const std::string& path, size_t maxBytes, std::string& out, std::string& error);

// Writes to a temporary file beside path, flushes it to disk, then renames it over path,
// so a crash or a full disk mid-write leaves the previous file intact.
bool writeFileAtomic(const std::string& path, const std::string& content, std::string& error);

}  // namespace seeker
